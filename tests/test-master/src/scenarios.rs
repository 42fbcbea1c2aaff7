//! The runs the master performs.
//!
//! * [`s1`]: scenario S1 (scenarios/s1_orientation.py): the controller on
//!   the fixed-trolley variant with the Maggi/QR LQR, reference
//!   delta_p,d = 5 deg and z_p,d = 5.53 m, the weights of paper Eqs.
//!   (22)-(23), plant noise seed 1; at every 10 ms communication point the
//!   controller gets the plant's sensors and steps first, then the plant
//!   gets its commands and steps (`cablerobot.cosim.cosimulate`).
//! * [`plant_accuracy`]: the plant alone with the sensor noise off, driven
//!   by the inputs of tests/reference/data/plant_accuracy.csv held over each
//!   step, outputs read after the inputs are set (tests/test_plant_accuracy.py).
//! * [`refused_parameter`]: a parameter value the FMU must refuse, and the
//!   messages its logger received.
//! * [`step_with_input`]: one step with an input value the FMU fails on
//!   (e.g. the demo FMU's panic hook), then a step of a new instance.

use crate::fmu::{Fmu, Instance};
use crate::table::Table;

pub const H: f64 = 0.01;

const SENSORS: [&str; 8] = [
    "s_meas",
    "l1_meas",
    "l2_meas",
    "F1_meas",
    "F2_meas",
    "acc_x_meas",
    "acc_z_meas",
    "omega_meas",
];
const COMMANDS: [&str; 3] = ["u_s", "u_l1", "u_l2"];
const SIGMAS: [&str; 4] = ["sigma_encoder", "sigma_force", "sigma_acc", "sigma_gyro"];

/// Paper Eqs. (22)-(23): Q on [l1, l2, x_p, z_p, delta_p, and their rates], R.
const S1_Q: [f64; 10] = [1.87, 7.95, 6.03, 2.58, 2.03, 0.20, 1.59, 6.15, 2.68, 1.23];
const S1_R: [f64; 2] = [8000.0, 8000.0];

fn s1_controller_parameters() -> Vec<(String, f64)> {
    let mut p = vec![
        ("model_variant".to_owned(), 1.0),
        ("controller".to_owned(), 1.0),
        ("delta_p_d_end".to_owned(), 5f64.to_radians()),
        ("z_p_d_end".to_owned(), 5.53),
    ];
    p.extend(
        S1_Q.iter()
            .enumerate()
            .map(|(i, &q)| (format!("Q_LQR[{}]", i + 1), q)),
    );
    p.extend(
        S1_R.iter()
            .enumerate()
            .map(|(i, &r)| (format!("R_LQR[{}]", i + 1), r)),
    );
    p
}

/// The Real outputs of an instance: their names (with a prefix) and refs.
fn outputs(inst: &Instance, prefix: &str) -> (Vec<String>, Vec<u32>) {
    inst.fmu
        .md
        .real_outputs()
        .iter()
        .map(|v| (format!("{prefix}{}", v.name), v.value_reference))
        .unzip()
}

fn as_refs(p: &[(String, f64)]) -> Vec<(&str, f64)> {
    p.iter().map(|(n, v)| (n.as_str(), *v)).collect()
}

/// Scenario S1 from 0 to `t_end`; columns `t`, `plant.<output>`,
/// `controller.<output>` for every Real output.
pub fn s1(plant_fmu: &Fmu, controller_fmu: &Fmu, t_end: f64) -> Result<Table, String> {
    let plant = plant_fmu.instantiate("plant")?;
    plant.initialize(&[("noise_seed", 1.0)])?;
    let controller = controller_fmu.instantiate("controller")?;
    controller.initialize(&as_refs(&s1_controller_parameters()))?;

    let meas_p = plant.real_refs(&SENSORS)?;
    let meas_c = controller.real_refs(&SENSORS)?;
    let cmd_c = controller.real_refs(&COMMANDS)?;
    let cmd_p = plant.real_refs(&COMMANDS)?;
    let (p_names, p_refs) = outputs(&plant, "plant.");
    let (c_names, c_refs) = outputs(&controller, "controller.");
    let mut table = Table::new(
        std::iter::once("t".to_owned())
            .chain(p_names)
            .chain(c_names)
            .collect(),
    );
    let (mut meas, mut cmd) = ([0.0; 8], [0.0; 3]);
    let mut p_out = vec![0.0; p_refs.len()];
    let mut c_out = vec![0.0; c_refs.len()];
    let n = (t_end / H).round() as usize;
    for k in 0..n {
        let t = k as f64 * H;
        plant.get_reals(&meas_p, &mut meas)?;
        controller.set_reals(&meas_c, &meas)?;
        controller.do_step(t, H)?;
        controller.get_reals(&cmd_c, &mut cmd)?;
        controller.get_reals(&c_refs, &mut c_out)?;
        plant.set_reals(&cmd_p, &cmd)?;
        plant.get_reals(&p_refs, &mut p_out)?;
        plant.do_step(t, H)?;
        let mut row = Vec::with_capacity(table.columns.len());
        row.push(t);
        row.extend_from_slice(&p_out);
        row.extend_from_slice(&c_out);
        table.rows.push(row);
    }
    Ok(table)
}

/// The plant accuracy run with the inputs of `inputs` (columns `u_s`,
/// `u_l1`, `u_l2`, one row per communication point from t = 0).
pub fn plant_accuracy(plant_fmu: &Fmu, inputs: &Table) -> Result<Table, String> {
    let columns: Vec<Vec<f64>> = COMMANDS
        .iter()
        .map(|c| inputs.column(c).ok_or(format!("the inputs have no {c}")))
        .collect::<Result<_, _>>()?;
    let u: Vec<[f64; 3]> = (0..inputs.rows.len())
        .map(|k| [columns[0][k], columns[1][k], columns[2][k]])
        .collect();
    let plant = plant_fmu.instantiate("accuracy")?;
    let no_noise: Vec<(&str, f64)> = SIGMAS.iter().map(|&s| (s, 0.0)).collect();
    plant.initialize(&no_noise)?;
    let u_refs = plant.real_refs(&COMMANDS)?;
    let (names, refs) = outputs(&plant, "");
    let mut table = Table::new(std::iter::once("t".to_owned()).chain(names).collect());
    let mut out = vec![0.0; refs.len()];
    for (k, u_k) in u.iter().enumerate() {
        let t = k as f64 * H;
        plant.set_reals(&u_refs, u_k)?;
        plant.get_reals(&refs, &mut out)?;
        let mut row = vec![t];
        row.extend_from_slice(&out);
        table.rows.push(row);
        if k + 1 < u.len() {
            plant.do_step(t, H)?;
        }
    }
    Ok(table)
}

/// Sets `name = value` in initialisation mode and leaves it; returns the
/// two statuses (set, exit) and the log as lines `status<TAB>category<TAB>
/// format-was-%s<TAB>message`.
pub fn refused_parameter(fmu: &Fmu, name: &str, value: f64) -> Result<Vec<String>, String> {
    let inst = fmu.instantiate("refusal")?;
    inst.setup()?;
    inst.enter_initialization()?;
    let set = inst.set_by_name(name, value)?;
    let exit = inst.exit_initialization_status();
    let mut lines = vec![format!("set\t{set}"), format!("exit\t{exit}")];
    for r in inst.log() {
        lines.push(format!(
            "log\t{}\t{}\t{}\t{}",
            r.status, r.category, r.format_was_s, r.message
        ));
    }
    Ok(lines)
}

/// One `fmi2DoStep(0, H)` after setting the input `name = value`; then a
/// fresh instance steps once. Returns `step<TAB>status`, the log lines (as
/// in [`refused_parameter`]) and `next instance<TAB>status`.
pub fn step_with_input(fmu: &Fmu, name: &str, value: f64) -> Result<Vec<String>, String> {
    let mut lines = Vec::new();
    {
        let inst = fmu.instantiate("failing")?;
        inst.initialize(&[])?;
        let set = inst.set_by_name(name, value)?;
        lines.push(format!("set\t{set}"));
        lines.push(format!("step\t{}", inst.do_step_status(0.0, H)));
        for r in inst.log() {
            lines.push(format!(
                "log\t{}\t{}\t{}\t{}",
                r.status, r.category, r.format_was_s, r.message
            ));
        }
    }
    let next = fmu.instantiate("next")?;
    next.initialize(&[])?;
    lines.push(format!("next instance\t{}", next.do_step_status(0.0, H)));
    Ok(lines)
}
