//! The variable table of CableRobotPlant: the single source of truth for
//! `modelDescription.xml`, the value store and the documentation.

use fmi_export::{boolean, integer, real, Variable};
use fmu_common::{ModelParameterBlock, SigmaBlock, StartPoseBlock};

// Real value references.
pub const U_S: u32 = 0;
pub const U_L1: u32 = 1;
pub const U_L2: u32 = 2;
/// First of the eight sensor outputs, in `SensorReadings` order.
pub const MEAS: u32 = 3;
/// First of `s, l1, l2, x_p, z_p, delta_p`.
pub const POS: u32 = 11;
/// First of `v_s, v_l1, v_l2, v_x_p, v_z_p, omega_p`.
pub const VEL: u32 = 17;
pub const F1: u32 = 23;
pub const F2: u32 = 24;
pub const PHI: u32 = 25;
pub const CONSTRAINT_RESIDUAL: u32 = 26;
pub const VELOCITY_RESIDUAL: u32 = 27;
pub const ACC_X: u32 = 28;
pub const ACC_Z: u32 = 29;
pub const ENERGY: u32 = 30;
pub const DRIVE_WORK: u32 = 31;
pub const MODEL: ModelParameterBlock = ModelParameterBlock { base: 32 };
pub const START: StartPoseBlock = StartPoseBlock {
    base: 32 + ModelParameterBlock::COUNT,
};
pub const SIGMAS: SigmaBlock = SigmaBlock {
    base: START.base + StartPoseBlock::COUNT,
};
pub const TENSION_MIN: u32 = SIGMAS.base + SigmaBlock::COUNT;
pub const REL_TOL: u32 = TENSION_MIN + 1;
pub const ABS_TOL: u32 = TENSION_MIN + 2;
pub const MAX_STEP: u32 = TENSION_MIN + 3;
pub const BAUMGARTE: u32 = TENSION_MIN + 4;
// Integer value references.
pub const NOISE_SEED: u32 = 0;
// Boolean value references.
pub const CABLE_SLACK: u32 = 0;

const INPUTS: [&str; 3] = ["u_s", "u_l1", "u_l2"];

/// Every variable of the plant.
pub fn table() -> Vec<Variable> {
    let mut v = vec![
        real("u_s", U_S)
            .input()
            .unit("m/s")
            .start(0.0)
            .describe("Trolley setpoint velocity"),
        real("u_l1", U_L1)
            .input()
            .unit("m/s")
            .start(0.0)
            .describe("Setpoint velocity of winch 1 (left cable)"),
        real("u_l2", U_L2)
            .input()
            .unit("m/s")
            .start(0.0)
            .describe("Setpoint velocity of winch 2 (right cable)"),
    ];
    let sensors: [(&str, &str, bool, &str); 8] = [
        ("s_meas", "m", false, "Trolley encoder"),
        ("l1_meas", "m", false, "Winch 1 encoder (cable length)"),
        ("l2_meas", "m", false, "Winch 2 encoder (cable length)"),
        ("F1_meas", "N", true, "Force sensor of cable 1"),
        ("F2_meas", "N", true, "Force sensor of cable 2"),
        (
            "acc_x_meas",
            "m/s2",
            true,
            "IMU specific force along the platform",
        ),
        (
            "acc_z_meas",
            "m/s2",
            true,
            "IMU specific force normal to the platform (up)",
        ),
        ("omega_meas", "rad/s", false, "IMU rate (gyro)"),
    ];
    for (i, (name, unit, feedthrough, text)) in sensors.iter().enumerate() {
        v.push(output(
            name,
            MEAS + i as u32,
            unit,
            *feedthrough,
            &format!("{text}, with noise"),
        ));
    }
    let coords = [
        ("s", "m", "Trolley position"),
        ("l1", "m", "Free length of cable 1"),
        ("l2", "m", "Free length of cable 2"),
        ("x_p", "m", "Platform centre of gravity, x"),
        ("z_p", "m", "Platform centre of gravity, z (down)"),
        ("delta_p", "rad", "Platform rotation"),
    ];
    for (i, (name, unit, text)) in coords.iter().enumerate() {
        v.push(output(name, POS + i as u32, unit, false, text));
    }
    let vels = [
        ("v_s", "m/s", "Trolley velocity"),
        ("v_l1", "m/s", "Rate of cable length 1"),
        ("v_l2", "m/s", "Rate of cable length 2"),
        ("v_x_p", "m/s", "Platform velocity, x"),
        ("v_z_p", "m/s", "Platform velocity, z"),
        ("omega_p", "rad/s", "Platform rotation rate"),
    ];
    for (i, (name, unit, text)) in vels.iter().enumerate() {
        v.push(output(name, VEL + i as u32, unit, false, text));
    }
    v.extend([
        output("F1", F1, "N", true, "Tension of cable 1 (paper Eq. 19)"),
        output("F2", F2, "N", true, "Tension of cable 2 (paper Eq. 19)"),
        output(
            "phi",
            PHI,
            "rad",
            false,
            "Sway angle: trolley midpoint to attachment midpoint, from the vertical, positive towards +x",
        ),
        output(
            "constraint_residual",
            CONSTRAINT_RESIDUAL,
            "m",
            false,
            "Largest |c_i(y)| of the cable constraints",
        ),
        output(
            "velocity_residual",
            VELOCITY_RESIDUAL,
            "m/s",
            false,
            "Largest |(C y')_i| of the constraints on velocity level",
        ),
        output(
            "acc_x",
            ACC_X,
            "m/s2",
            true,
            "Exact IMU specific force along the platform",
        ),
        output(
            "acc_z",
            ACC_Z,
            "m/s2",
            true,
            "Exact IMU specific force normal to the platform (up)",
        ),
        output(
            "energy",
            ENERGY,
            "J",
            false,
            "Kinetic plus potential energy (drive masses included)",
        ),
        output(
            "drive_work",
            DRIVE_WORK,
            "J",
            false,
            "Work done by the drive forces k (u - v) since the start",
        ),
    ]);
    v.extend(MODEL.variables());
    v.extend(START.variables());
    v.extend(SIGMAS.variables("plant sensor noise"));
    v.extend([
        real("tension_min", TENSION_MIN)
            .parameter()
            .unit("N")
            .start(1.0)
            .describe("Below this tension a cable counts as slack"),
        real("rel_tol", REL_TOL)
            .parameter()
            .start(1e-10)
            .describe("Relative tolerance of the Dormand-Prince 5(4) integrator"),
        real("abs_tol", ABS_TOL)
            .parameter()
            .start(1e-12)
            .describe("Absolute tolerance of the integrator"),
        real("max_step", MAX_STEP)
            .parameter()
            .unit("s")
            .start(0.01)
            .describe("Largest internal integration step"),
        real("baumgarte_alpha", BAUMGARTE)
            .parameter()
            .unit("1/s")
            .start(0.0)
            .describe("Baumgarte stabilisation rate of the constraints (0: off; end-of-step projection is always on)"),
        integer("noise_seed", NOISE_SEED)
            .parameter()
            .start(1)
            .describe("Seed of the sensor noise: the same seed gives the same run"),
        boolean("cable_slack", CABLE_SLACK)
            .output()
            .describe("A tension fell below tension_min: the model is no longer valid"),
    ]);
    v
}

fn output(name: &str, vr: u32, unit: &str, feedthrough: bool, text: &str) -> Variable {
    let v = real(name, vr).output().unit(unit).describe(text);
    let v = match unit {
        "rad" => v.display_unit("deg"),
        "rad/s" => v.display_unit("deg/s"),
        _ => v,
    };
    if feedthrough {
        v.depends_on(&INPUTS)
    } else {
        v
    }
}
