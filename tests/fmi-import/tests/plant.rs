//! The packaged CableRobotPlant.fmu driven by the `fmi` crate's importer,
//! a master written independently of this project: it must load the
//! archive, accept the model description, reproduce the SciPy reference of
//! `tests/reference/` and roll back through FMU states.
//!
//! Needs `target/fmu/CableRobotPlant.fmu` (`cargo xtask fmu`).

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiImport, FmiStatus};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn import() -> Fmi2Import {
    let path = root().join("target/fmu/CableRobotPlant.fmu");
    assert!(
        path.exists(),
        "{} is missing: run `cargo xtask fmu` first",
        path.display()
    );
    fmi::import::from_path(&path).expect("the fmi crate imports the FMU")
}

fn real_vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variables
        .variables
        .iter()
        .find(|v| v.name == name && format!("{:?}", v.elem).starts_with("Real"))
        .unwrap_or_else(|| panic!("no Real variable '{name}'"))
        .value_reference
}

/// Rows of the reference CSV as (header, values).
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
fn reproduces_the_reference_solution() {
    let imp = import();
    let md = imp.model_description();
    assert_eq!(md.fmi_version, "2.0");
    let (header, rows) = reference();
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    let inputs: Vec<u32> = ["u_s", "u_l1", "u_l2"]
        .iter()
        .map(|n| real_vr(&imp, n))
        .collect();
    let sigmas: Vec<u32> = ["sigma_encoder", "sigma_force", "sigma_acc", "sigma_gyro"]
        .iter()
        .map(|n| real_vr(&imp, n))
        .collect();
    let names = ["s", "l1", "l2", "x_p", "z_p", "delta_p", "F1", "F2"];
    let outs: Vec<u32> = names.iter().map(|n| real_vr(&imp, n)).collect();
    let residual = real_vr(&imp, "constraint_residual");

    let mut inst = imp.instantiate_cs("plant", false, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.set_real(&sigmas, &[0.0; 4]).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();

    let mut worst_pos: f64 = 0.0;
    let mut worst_force: f64 = 0.0;
    let mut values = vec![0.0; outs.len()];
    for (k, row) in rows.iter().enumerate() {
        let t = k as f64 * 0.01;
        inst.set_real(
            &inputs,
            &[row[col("u_s")], row[col("u_l1")], row[col("u_l2")]],
        )
        .unwrap();
        inst.get_real(&outs, &mut values).unwrap();
        for (i, n) in names.iter().enumerate() {
            let err = (values[i] - row[col(n)]).abs();
            if n.starts_with('F') {
                worst_force = worst_force.max(err);
            } else {
                worst_pos = worst_pos.max(err);
            }
        }
        let mut res = [0.0];
        inst.get_real(&[residual], &mut res).unwrap();
        assert!(res[0] < 1e-9, "constraint residual {} at t = {t}", res[0]);
        if k + 1 < rows.len() {
            inst.do_step(t, 0.01, true).unwrap();
        }
    }
    println!(
        "fmi crate master: worst position error {worst_pos:.3e} m, tension {worst_force:.3e} N"
    );
    assert!(worst_pos < 1e-6, "positions off by {worst_pos}");
    assert!(worst_force < 1e-3, "tensions off by {worst_force}");
    inst.terminate().unwrap();
}

#[test]
fn rollback_through_fmu_states_is_exact() {
    let imp = import();
    let u_s = real_vr(&imp, "u_s");
    let x_p = real_vr(&imp, "x_p");
    let f1 = real_vr(&imp, "F1_meas");
    let mut inst = imp.instantiate_cs("plant", false, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.set_real(&[u_s], &[0.3]).unwrap();
    for k in 0..50 {
        inst.do_step(k as f64 * 0.01, 0.01, true).unwrap();
    }
    let state = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&state).unwrap();
    macro_rules! run {
        () => {{
            let mut out = Vec::new();
            for k in 50..100 {
                inst.do_step(k as f64 * 0.01, 0.01, true).unwrap();
                let mut v = [0.0; 2];
                inst.get_real(&[x_p, f1], &mut v).unwrap();
                out.push(v);
            }
            out
        }};
    }
    let first = run!();
    assert!(!inst.set_fmu_state(&state).is_error());
    let again = run!();
    assert_eq!(first, again, "rollback reproduces the run bit for bit");
    let restored = inst.deserialize_fmu_state(&bytes).unwrap();
    assert!(!inst.set_fmu_state(&restored).is_error());
    let third = run!();
    assert_eq!(first, third, "a serialised state reproduces the run");
    assert!(
        inst.deserialize_fmu_state(&bytes[..bytes.len() / 2])
            .is_err(),
        "truncated bytes are refused"
    );
}
