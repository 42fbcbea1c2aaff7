//! The FMI 3.0 FMUs driven by the `fmi` crate's FMI 3.0 importer: every
//! archive loads and its units resolve through the crate's schema; the
//! plant reproduces the SciPy reference of `tests/reference/` as the FMI
//! 2.0 plant does; plant and controller coupled as in docs/scenarios.md
//! give bit for bit the run of the FMI 2.0 pair; their terminals
//! (`terminalsAndIcons.xml`) resolve to their variables and plug together.
//!
//! The crate's FMI 3.0 API has no FMU-state calls (fmi 0.8), so rollback
//! through FMI 3.0 states is tested through fmpy (tests/test_fmi3.py).
//!
//! Needs `target/fmu/` and `target/fmu/fmi3/` (`cargo xtask fmu`).

mod common;

use common::{errors, fmu, reference, COMPARED, INPUTS, SENSORS, SIGMAS};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::schema::{resolve_terminals, Causality, Fmi3TerminalsAndIcons, TypeDefinition};
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use fmi::traits::FmiImport;

const MODELS: [&str; 3] = ["CableRobotPlant", "CableRobotController", "OverheadCrane"];

fn import3(model: &str) -> Fmi3Import {
    fmi::import::from_path(fmu(&format!("fmi3/{model}.fmu")))
        .unwrap_or_else(|e| panic!("the fmi crate imports the FMI 3.0 {model}: {e}"))
}

fn import2(model: &str) -> Fmi2Import {
    fmi::import::from_path(fmu(&format!("{model}.fmu"))).expect("the fmi crate imports the FMU")
}

fn vr3(imp: &Fmi3Import, name: &str) -> u32 {
    imp.model_description()
        .model_variables
        .float64()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no Float64 variable '{name}'"))
        .value_reference
}

fn vr2(imp: &Fmi2Import, name: &str) -> u32 {
    imp.model_description()
        .model_variables
        .variables
        .iter()
        .find(|v| v.name == name && format!("{:?}", v.elem).starts_with("Real"))
        .unwrap_or_else(|| panic!("no Real variable '{name}'"))
        .value_reference
}

fn vrs3(imp: &Fmi3Import, names: &[&str]) -> Vec<u32> {
    names.iter().map(|n| vr3(imp, n)).collect()
}

fn vrs2(imp: &Fmi2Import, names: &[&str]) -> Vec<u32> {
    names.iter().map(|n| vr2(imp, n)).collect()
}

fn step3(inst: &mut impl CoSimulation, t: f64, h: f64) {
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    inst.do_step(
        t,
        h,
        true,
        &mut event,
        &mut terminate,
        &mut early,
        &mut last,
    )
    .unwrap_or_else(|e| panic!("fmi3DoStep at t = {t}: {e}"));
    assert!(
        !early && !terminate && !event,
        "no early return, event or end asked"
    );
}

#[test]
fn every_fmi3_fmu_loads_and_its_units_resolve() {
    for model in MODELS {
        let imp = import3(model);
        let md = imp.model_description();
        assert_eq!(md.fmi_version, "3.0", "{model}");
        assert_ne!(
            md.instantiation_token,
            import2(model).model_description().guid,
            "{model}: token distinct from the FMI 2.0 GUID"
        );
        let types = &md
            .type_definitions
            .as_ref()
            .expect("type definitions")
            .type_definitions;
        let units: Vec<&str> = md
            .unit_definitions
            .as_ref()
            .expect("unit definitions")
            .units
            .iter()
            .map(|u| u.name.as_str())
            .collect();
        let mut with_unit = 0;
        for v in md.model_variables.float64() {
            let Some(name) = v.declared_type.as_deref() else {
                continue;
            };
            let t = types
                .iter()
                .find_map(|t| match t {
                    TypeDefinition::Float64(f) if f.name == name => Some(f),
                    _ => None,
                })
                .unwrap_or_else(|| panic!("{model}.{}: no Float64Type '{name}'", v.name));
            let unit = t.unit.as_deref().expect("a Float64Type carries a unit");
            assert!(
                units.contains(&unit),
                "{model}.{}: unit {unit} undefined",
                v.name
            );
            with_unit += 1;
        }
        assert!(
            with_unit > 10,
            "{model}: only {with_unit} variables with a unit"
        );
        // And an instance comes up and down.
        let mut inst = imp
            .instantiate_cs(model, false, true, false, false, &[])
            .unwrap();
        inst.enter_initialization_mode(None, 0.0, None).unwrap();
        inst.exit_initialization_mode().unwrap();
        step3(&mut inst, 0.0, 0.01);
        inst.terminate().unwrap();
    }
}

#[test]
fn plant_reproduces_the_reference_solution_as_in_fmi2() {
    let imp = import3("CableRobotPlant");
    let (header, rows) = reference();
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    let inputs = vrs3(&imp, &INPUTS);
    let outs = vrs3(&imp, &COMPARED);
    let residual = vr3(&imp, "constraint_residual");
    let mut inst = imp
        .instantiate_cs("plant", false, true, false, false, &[])
        .unwrap();
    inst.set_float64(&vrs3(&imp, &SIGMAS), &[0.0; 4]).unwrap();
    inst.enter_initialization_mode(None, 0.0, None).unwrap();
    inst.exit_initialization_mode().unwrap();

    // The FMI 2.0 plant beside it, through the crate's FMI 2.0 API.
    use fmi::fmi2::instance::{CoSimulation as _, Common as _};
    let imp2 = import2("CableRobotPlant");
    let (inputs2, outs2) = (vrs2(&imp2, &INPUTS), vrs2(&imp2, &COMPARED));
    let mut inst2 = imp2.instantiate_cs("plant2", false, true).unwrap();
    inst2.setup_experiment(None, 0.0, None).unwrap();
    inst2.set_real(&vrs2(&imp2, &SIGMAS), &[0.0; 4]).unwrap();
    inst2.enter_initialization_mode().unwrap();
    inst2.exit_initialization_mode().unwrap();

    let mut worst = (0.0, 0.0);
    let mut values = vec![0.0; outs.len()];
    let mut values2 = vec![0.0; outs.len()];
    for (k, row) in rows.iter().enumerate() {
        let t = k as f64 * 0.01;
        let u = [row[col("u_s")], row[col("u_l1")], row[col("u_l2")]];
        inst.set_float64(&inputs, &u).unwrap();
        inst.get_float64(&outs, &mut values).unwrap();
        errors(&header, row, &values, &mut worst);
        let mut res = [0.0];
        inst.get_float64(&[residual], &mut res).unwrap();
        assert!(res[0] < 1e-9, "constraint residual {} at t = {t}", res[0]);
        inst2.set_real(&inputs2, &u).unwrap();
        inst2.get_real(&outs2, &mut values2).unwrap();
        assert_eq!(
            values, values2,
            "FMI 3.0 and FMI 2.0 plant differ at t = {t}"
        );
        if k + 1 < rows.len() {
            step3(&mut inst, t, 0.01);
            inst2.do_step(t, 0.01, true).unwrap();
        }
    }
    let (worst_pos, worst_force) = worst;
    println!(
        "fmi crate master, FMI 3.0: worst position error {worst_pos:.3e} m, tension {worst_force:.3e} N"
    );
    assert!(worst_pos < 1e-6, "positions off by {worst_pos}");
    assert!(worst_force < 1e-3, "tensions off by {worst_force}");
    inst.terminate().unwrap();
}

/// 10 s of plant and controller at their defaults (noise on, seed 1),
/// coupled as in docs/scenarios.md: (x_p, z_p, delta_p) and the three
/// commands at every step.
const STEPS: usize = 1000;
const H: f64 = 0.01;
const RECORDED: [&str; 3] = ["x_p", "z_p", "delta_p"];

fn closed_loop_fmi3() -> Vec<[f64; 6]> {
    let (pi, ci) = (import3("CableRobotPlant"), import3("CableRobotController"));
    let mut plant = pi
        .instantiate_cs("plant", false, true, false, false, &[])
        .unwrap();
    let mut ctrl = ci
        .instantiate_cs("controller", false, true, false, false, &[])
        .unwrap();
    let (meas_p, meas_c) = (vrs3(&pi, &SENSORS), vrs3(&ci, &SENSORS));
    let (cmd_c, cmd_p) = (vrs3(&ci, &INPUTS), vrs3(&pi, &INPUTS));
    let rec = vrs3(&pi, &RECORDED);
    for inst in [&mut plant, &mut ctrl] {
        inst.enter_initialization_mode(None, 0.0, None).unwrap();
        inst.exit_initialization_mode().unwrap();
    }
    let (mut meas, mut cmd, mut out) = ([0.0; 8], [0.0; 3], [0.0; 3]);
    let mut run = Vec::with_capacity(STEPS);
    for k in 0..STEPS {
        let t = k as f64 * H;
        plant.get_float64(&meas_p, &mut meas).unwrap();
        ctrl.set_float64(&meas_c, &meas).unwrap();
        step3(&mut ctrl, t, H);
        ctrl.get_float64(&cmd_c, &mut cmd).unwrap();
        plant.set_float64(&cmd_p, &cmd).unwrap();
        plant.get_float64(&rec, &mut out).unwrap();
        run.push([out[0], out[1], out[2], cmd[0], cmd[1], cmd[2]]);
        step3(&mut plant, t, H);
    }
    run
}

fn closed_loop_fmi2() -> Vec<[f64; 6]> {
    use fmi::fmi2::instance::{CoSimulation as _, Common as _};
    let (pi, ci) = (import2("CableRobotPlant"), import2("CableRobotController"));
    let mut plant = pi.instantiate_cs("plant", false, true).unwrap();
    let mut ctrl = ci.instantiate_cs("controller", false, true).unwrap();
    let (meas_p, meas_c) = (vrs2(&pi, &SENSORS), vrs2(&ci, &SENSORS));
    let (cmd_c, cmd_p) = (vrs2(&ci, &INPUTS), vrs2(&pi, &INPUTS));
    let rec = vrs2(&pi, &RECORDED);
    for inst in [&mut plant, &mut ctrl] {
        inst.setup_experiment(None, 0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
    }
    let (mut meas, mut cmd, mut out) = ([0.0; 8], [0.0; 3], [0.0; 3]);
    let mut run = Vec::with_capacity(STEPS);
    for k in 0..STEPS {
        let t = k as f64 * H;
        plant.get_real(&meas_p, &mut meas).unwrap();
        ctrl.set_real(&meas_c, &meas).unwrap();
        ctrl.do_step(t, H, true).unwrap();
        ctrl.get_real(&cmd_c, &mut cmd).unwrap();
        plant.set_real(&cmd_p, &cmd).unwrap();
        plant.get_real(&rec, &mut out).unwrap();
        run.push([out[0], out[1], out[2], cmd[0], cmd[1], cmd[2]]);
        plant.do_step(t, H, true).unwrap();
    }
    run
}

#[test]
fn closed_loop_is_bit_identical_to_fmi2() {
    let (three, two) = (closed_loop_fmi3(), closed_loop_fmi2());
    for (k, (a, b)) in three.iter().zip(&two).enumerate() {
        assert_eq!(a, b, "step {k}: FMI 3.0 {a:?} vs FMI 2.0 {b:?}");
    }
    let moved = three
        .iter()
        .map(|r| (r[0] - three[0][0]).abs())
        .fold(0.0, f64::max);
    let commanded = three
        .iter()
        .map(|r| r[3].abs().max(r[4].abs()))
        .fold(0.0, f64::max);
    let last = three[STEPS - 1];
    println!(
        "closed loop through the fmi crate, FMI 3.0 = FMI 2.0 over {STEPS} steps: \
         x_p moved {moved:.4} m, largest command {commanded:.4}, at 10 s x_p = {:.5} m, \
         z_p = {:.5} m, delta_p = {:.3e} rad",
        last[0], last[1], last[2]
    );
    assert!(three.iter().flatten().all(|x| x.is_finite()));
    assert!(commanded > 0.0, "the controller commanded nothing");
}

/// (terminalKind, member names, the members' causalities) of each terminal.
type TerminalSummary = Vec<(String, Vec<String>, Vec<Causality>)>;

fn terminals(model: &str) -> TerminalSummary {
    let imp = import3(model);
    let path = imp
        .archive_path()
        .join("terminalsAndIcons/terminalsAndIcons.xml");
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{model}: no {}: {e}", path.display()));
    let doc: Fmi3TerminalsAndIcons =
        fmi::schema::deserialize(&text).unwrap_or_else(|e| panic!("{model}: {e}"));
    assert_eq!(doc.fmi_version, "3.0");
    let resolved = resolve_terminals(&doc, imp.model_description())
        .unwrap_or_else(|e| panic!("{model}: a member names no variable: {e:?}"));
    resolved
        .terminals
        .iter()
        .map(|t| {
            t.terminal.validate_matching_rule().unwrap();
            (
                t.terminal.terminal_kind.clone().expect("a terminalKind"),
                t.members
                    .iter()
                    .map(|m| m.member.member_name.clone().expect("a memberName"))
                    .collect(),
                t.members.iter().map(|m| m.variable.causality()).collect(),
            )
        })
        .collect()
}

#[test]
fn plant_and_controller_terminals_plug_together() {
    let (plant, ctrl) = (
        terminals("CableRobotPlant"),
        terminals("CableRobotController"),
    );
    assert_eq!(plant.len(), 2);
    assert_eq!(ctrl.len(), 2);
    for (kind, members, causalities) in &plant {
        let (_, theirs, their_causalities) = ctrl
            .iter()
            .find(|t| &t.0 == kind)
            .unwrap_or_else(|| panic!("the controller has no {kind} terminal"));
        assert_eq!(members, theirs, "{kind}: the same members");
        // What one side puts out, the other takes in.
        for (a, b) in causalities.iter().zip(their_causalities) {
            assert!(
                matches!(
                    (a, b),
                    (Causality::Output, Causality::Input) | (Causality::Input, Causality::Output)
                ),
                "{kind}: {a:?} against {b:?}"
            );
        }
    }
    assert_eq!(plant[1].1, SENSORS, "the plant's sensors in their order");
}
