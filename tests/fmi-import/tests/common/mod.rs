#![allow(dead_code)] // each test binary uses a part of it

//! What the FMI 2.0 and FMI 3.0 checks share: where the FMUs are and the
//! SciPy reference of `tests/reference/`.

use std::path::PathBuf;

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// `target/fmu/<rel>`, which `cargo xtask fmu` packs.
pub fn fmu(rel: &str) -> PathBuf {
    let path = root().join("target/fmu").join(rel);
    assert!(
        path.exists(),
        "{} is missing: run `cargo xtask fmu` first",
        path.display()
    );
    path
}

/// Rows of the reference CSV as (header, values).
pub fn reference() -> (Vec<String>, Vec<Vec<f64>>) {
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

/// The plant's inputs, the noise levels switched off for the reference run,
/// and the outputs compared with the reference.
pub const INPUTS: [&str; 3] = ["u_s", "u_l1", "u_l2"];
pub const SIGMAS: [&str; 4] = ["sigma_encoder", "sigma_force", "sigma_acc", "sigma_gyro"];
pub const COMPARED: [&str; 8] = ["s", "l1", "l2", "x_p", "z_p", "delta_p", "F1", "F2"];

/// The wiring of docs/scenarios.md: plant sensors to the controller's
/// inputs of the same names, controller commands to the plant.
pub const SENSORS: [&str; 8] = [
    "s_meas",
    "l1_meas",
    "l2_meas",
    "F1_meas",
    "F2_meas",
    "acc_x_meas",
    "acc_z_meas",
    "omega_meas",
];

/// Worst errors (positions in m, tensions in N) of one row of outputs.
pub fn errors(header: &[String], row: &[f64], values: &[f64], worst: &mut (f64, f64)) {
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    for (i, n) in COMPARED.iter().enumerate() {
        let err = (values[i] - row[col(n)]).abs();
        if n.starts_with('F') {
            worst.1 = worst.1.max(err);
        } else {
            worst.0 = worst.0.max(err);
        }
    }
}
