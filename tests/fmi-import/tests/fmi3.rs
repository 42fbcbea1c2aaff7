//! The packaged FMI 3.0 FMUs (`target/fmu/fmi3/<id>.fmu`) driven by the
//! `fmi` crate's FMI 3.0 importer: it must accept the model descriptions,
//! the plant must reproduce the SciPy reference of `tests/reference/` as
//! the FMI 2.0 FMU does, and the controller's weight arrays must come back
//! whole.
//!
//! Needs `cargo xtask fmu`.

use std::path::PathBuf;

use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation, Common, GetSet};
use fmi::schema::fmi3::AbstractVariableTrait;
use fmi::traits::FmiImport;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn import(id: &str) -> Fmi3Import {
    let path = root().join(format!("target/fmu/fmi3/{id}.fmu"));
    assert!(
        path.exists(),
        "{} is missing: run `cargo xtask fmu` first",
        path.display()
    );
    fmi::import::from_path(&path).expect("the fmi crate imports the FMI 3.0 FMU")
}

fn vr(import: &Fmi3Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variables
        .iter_abstract()
        .find(|v| v.name() == name)
        .unwrap_or_else(|| panic!("no variable '{name}'"))
        .value_reference()
}

fn reference() -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(root().join("tests/reference/data/plant_accuracy.csv"))
        .expect("reference data");
    let mut lines = text.lines();
    let header = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse::<f64>().unwrap()).collect())
        .collect();
    (header, rows)
}

#[test]
fn the_fmi3_plant_reproduces_the_reference_solution() {
    let imp = import("CableRobotPlant");
    assert_eq!(imp.model_description().fmi_version, "3.0");
    let (header, rows) = reference();
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    let inputs: Vec<u32> = ["u_s", "u_l1", "u_l2"]
        .iter()
        .map(|n| vr(&imp, n))
        .collect();
    let sigmas: Vec<u32> = ["sigma_encoder", "sigma_force", "sigma_acc", "sigma_gyro"]
        .iter()
        .map(|n| vr(&imp, n))
        .collect();
    let names = ["s", "l1", "l2", "x_p", "z_p", "delta_p", "F1", "F2"];
    let outs: Vec<u32> = names.iter().map(|n| vr(&imp, n)).collect();
    let time = vr(&imp, "time");

    let mut inst = imp
        .instantiate_cs("plant", false, true, false, false, &[])
        .unwrap();
    inst.enter_initialization_mode(None, 0.0, None).unwrap();
    inst.set_float64(&sigmas, &[0.0; 4]).unwrap();
    inst.exit_initialization_mode().unwrap();

    let (mut worst_pos, mut worst_force) = (0.0f64, 0.0f64);
    let mut values = vec![0.0; outs.len()];
    for (k, row) in rows.iter().enumerate() {
        let t = k as f64 * 0.01;
        inst.set_float64(
            &inputs,
            &[row[col("u_s")], row[col("u_l1")], row[col("u_l2")]],
        )
        .unwrap();
        inst.get_float64(&outs, &mut values).unwrap();
        for (i, n) in names.iter().enumerate() {
            let err = (values[i] - row[col(n)]).abs();
            if n.starts_with('F') {
                worst_force = worst_force.max(err);
            } else {
                worst_pos = worst_pos.max(err);
            }
        }
        if k + 1 < rows.len() {
            let (mut event, mut stop, mut early, mut last) = (true, true, true, 0.0);
            inst.do_step(t, 0.01, true, &mut event, &mut stop, &mut early, &mut last)
                .unwrap();
            assert!(!event && !stop && !early, "t = {t}");
            assert!(
                (last - (t + 0.01)).abs() < 1e-12,
                "lastSuccessfulTime {last}"
            );
            let mut now = [0.0];
            inst.get_float64(&[time], &mut now).unwrap();
            assert_eq!(now[0], last);
        }
    }
    println!(
        "fmi crate, FMI 3.0: worst position error {worst_pos:.3e} m, tension {worst_force:.3e} N"
    );
    assert!(worst_pos < 1e-6, "positions off by {worst_pos}");
    assert!(worst_force < 1e-3, "tensions off by {worst_force}");
    inst.terminate().unwrap();
}

#[test]
fn the_fmi3_controller_exchanges_its_weights_as_arrays() {
    let imp = import("CableRobotController");
    let q = vr(&imp, "Q_LQR");
    let mut inst = imp
        .instantiate_cs("controller", false, true, false, false, &[])
        .unwrap();
    // Start values are readable before initialisation in FMI 3.0.
    let mut weights = [0.0; 12];
    inst.get_float64(&[q], &mut weights).unwrap();
    assert_eq!(
        weights,
        [1.0, 1.0, 1.0, 10.0, 10.0, 10.0, 0.1, 0.1, 0.1, 1.0, 1.0, 1.0]
    );
    // A short array is refused (nValues must be the array's length).
    let mut short = [0.0; 3];
    assert!(inst.get_float64(&[q], &mut short).is_err());
    inst.reset().unwrap();
    inst.enter_initialization_mode(None, 0.0, None).unwrap();
    weights[4] = 20.0;
    inst.set_float64(&[q], &weights).unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut back = [0.0; 12];
    inst.get_float64(&[q], &mut back).unwrap();
    assert_eq!(back, weights);
    inst.terminate().unwrap();
}
