//! The packaged CableRobotPlant.fmu driven by the `fmi` crate's importer,
//! a master written independently of this project: it must load the
//! archive, accept the model description, reproduce the SciPy reference of
//! `tests/reference/` and roll back through FMU states.
//!
//! Needs `target/fmu/CableRobotPlant.fmu` (`cargo xtask fmu`).

mod common;

use common::{errors, fmu, reference, COMPARED, INPUTS, SIGMAS};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiImport, FmiStatus};

fn import() -> Fmi2Import {
    fmi::import::from_path(fmu("CableRobotPlant.fmu")).expect("the fmi crate imports the FMU")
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

#[test]
fn reproduces_the_reference_solution() {
    let imp = import();
    let md = imp.model_description();
    assert_eq!(md.fmi_version, "2.0");
    let (header, rows) = reference();
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    let inputs: Vec<u32> = INPUTS.iter().map(|n| real_vr(&imp, n)).collect();
    let sigmas: Vec<u32> = SIGMAS.iter().map(|n| real_vr(&imp, n)).collect();
    let outs: Vec<u32> = COMPARED.iter().map(|n| real_vr(&imp, n)).collect();
    let residual = real_vr(&imp, "constraint_residual");

    let mut inst = imp.instantiate_cs("plant", false, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.set_real(&sigmas, &[0.0; 4]).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();

    let mut worst = (0.0, 0.0);
    let mut values = vec![0.0; outs.len()];
    for (k, row) in rows.iter().enumerate() {
        let t = k as f64 * 0.01;
        inst.set_real(
            &inputs,
            &[row[col("u_s")], row[col("u_l1")], row[col("u_l2")]],
        )
        .unwrap();
        inst.get_real(&outs, &mut values).unwrap();
        errors(&header, row, &values, &mut worst);
        let mut res = [0.0];
        inst.get_real(&[residual], &mut res).unwrap();
        assert!(res[0] < 1e-9, "constraint residual {} at t = {t}", res[0]);
        if k + 1 < rows.len() {
            inst.do_step(t, 0.01, true).unwrap();
        }
    }
    let (worst_pos, worst_force) = worst;
    println!(
        "fmi crate master, FMI 2.0: worst position error {worst_pos:.3e} m, tension {worst_force:.3e} N"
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
