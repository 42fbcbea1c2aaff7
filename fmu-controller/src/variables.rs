//! The variable table of CableRobotController: the single source of truth
//! for `modelDescription.xml`, the value store and the documentation.

use fmi_export::{boolean, integer, real, Variable};
use fmu_common::{ModelParameterBlock, SigmaBlock, StartPoseBlock};

// Real value references.
/// First of the eight sensor inputs, in the plant's `*_meas` order.
pub const MEAS: u32 = 0;
/// `u_s_manual, u_l1_manual, u_l2_manual`.
pub const MANUAL: u32 = 8;
/// `u_s, u_l1, u_l2`.
pub const U: u32 = 11;
/// `u_s_ff, u_l1_ff, u_l2_ff`.
pub const U_FF: u32 = 14;
/// `s_est ... delta_p_est`, then `v_s_est ... omega_p_est`.
pub const Y_EST: u32 = 17;
pub const YD_EST: u32 = 23;
pub const F1_EST: u32 = 29;
pub const F2_EST: u32 = 30;
pub const PHI_EST: u32 = 31;
/// `s_d ... delta_p_d`, then `v_s_d ... omega_p_d`.
pub const Y_D: u32 = 32;
pub const YD_D: u32 = 38;
pub const TS: u32 = 44;
pub const T_ON: u32 = 45;
/// `x_p_d_start, z_p_d_start, delta_p_d_start`.
pub const Z_START: u32 = 46;
/// `x_p_d_end, z_p_d_end, delta_p_d_end`.
pub const Z_END: u32 = 49;
pub const T_REF_START: u32 = 52;
pub const T_REF_DURATION: u32 = 53;
pub const LTV_HORIZON: u32 = 54;
/// `Q_LQR[1..12]`.
pub const Q_LQR: u32 = 55;
/// `R_LQR[1..3]`.
pub const R_LQR: u32 = 67;
pub const PROCESS_NOISE: u32 = 70;
pub const UKF_ALPHA: u32 = 71;
pub const UKF_BETA: u32 = 72;
pub const UKF_KAPPA: u32 = 73;
pub const INIT_SIGMA_POSITION: u32 = 74;
pub const INIT_SIGMA_VELOCITY: u32 = 75;
pub const SIGMAS: SigmaBlock = SigmaBlock { base: 76 };
pub const MODEL: ModelParameterBlock = ModelParameterBlock {
    base: SIGMAS.base + SigmaBlock::COUNT,
};
pub const START: StartPoseBlock = StartPoseBlock {
    base: MODEL.base + ModelParameterBlock::COUNT,
};
// Integer value references.
pub const CONTROLLER: u32 = 0;
pub const MODEL_VARIANT: u32 = 1;
pub const UKF_SUBSTEPS: u32 = 2;
// Boolean value references.
pub const ENABLE: u32 = 0;
pub const HOLD_AT_ON: u32 = 1;
pub const USE_FORCE_SENSORS: u32 = 2;
pub const ACTIVE: u32 = 3;

/// Scenario S3's weights, the defaults.
pub const Q_DEFAULT: [f64; 12] = [
    1.0, 1.0, 1.0, 10.0, 10.0, 10.0, 0.1, 0.1, 0.1, 1.0, 1.0, 1.0,
];
pub const R_DEFAULT: [f64; 3] = [1.0, 1.0, 1.0];

const COORDS: [(&str, &str, &str); 6] = [
    ("s", "m", "trolley position"),
    ("l1", "m", "free length of cable 1"),
    ("l2", "m", "free length of cable 2"),
    ("x_p", "m", "platform centre of gravity, x"),
    ("z_p", "m", "platform centre of gravity, z (down)"),
    ("delta_p", "rad", "platform rotation"),
];
const VELS: [(&str, &str, &str); 6] = [
    ("v_s", "m/s", "trolley velocity"),
    ("v_l1", "m/s", "rate of cable length 1"),
    ("v_l2", "m/s", "rate of cable length 2"),
    ("v_x_p", "m/s", "platform velocity, x"),
    ("v_z_p", "m/s", "platform velocity, z"),
    ("omega_p", "rad/s", "platform rotation rate"),
];

fn with_display(v: Variable, unit: &str) -> Variable {
    match unit {
        "rad" => v.display_unit("deg"),
        "rad/s" => v.display_unit("deg/s"),
        _ => v,
    }
}

fn output(name: String, vr: u32, unit: &str, text: String) -> Variable {
    // Outputs change only at samples: discrete, no direct feedthrough.
    with_display(
        real(name, vr).output().discrete().unit(unit).describe(text),
        unit,
    )
}

fn param(name: &str, vr: u32, unit: &str, start: f64, text: &str) -> Variable {
    let v = real(name, vr).parameter().start(start).describe(text);
    if unit.is_empty() {
        v
    } else {
        with_display(v.unit(unit), unit)
    }
}

/// Every variable of the controller.
pub fn table() -> Vec<Variable> {
    let sensors: [(&str, &str); 8] = [
        ("s_meas", "m"),
        ("l1_meas", "m"),
        ("l2_meas", "m"),
        ("F1_meas", "N"),
        ("F2_meas", "N"),
        ("acc_x_meas", "m/s2"),
        ("acc_z_meas", "m/s2"),
        ("omega_meas", "rad/s"),
    ];
    let mut v: Vec<Variable> = sensors
        .iter()
        .enumerate()
        .map(|(i, (name, unit))| {
            with_display(
                real(*name, MEAS + i as u32)
                    .input()
                    .unit(*unit)
                    .start(0.0)
                    .describe(format!("Sensor signal {name} of the plant")),
                unit,
            )
        })
        .collect();
    for (i, n) in ["u_s", "u_l1", "u_l2"].iter().enumerate() {
        v.push(
            real(format!("{n}_manual"), MANUAL + i as u32)
                .input()
                .unit("m/s")
                .start(0.0)
                .describe(format!(
                    "Command {n} applied while the controller is not active"
                )),
        );
    }
    for (i, n) in ["u_s", "u_l1", "u_l2"].iter().enumerate() {
        v.push(output(
            n.to_string(),
            U + i as u32,
            "m/s",
            format!("Command {n} actually sent (held between samples)"),
        ));
    }
    for (i, n) in ["u_s", "u_l1", "u_l2"].iter().enumerate() {
        v.push(output(
            format!("{n}_ff"),
            U_FF + i as u32,
            "m/s",
            format!("Feedforward part u_d of {n} (servo-constraint inverse model)"),
        ));
    }
    for (i, (n, unit, text)) in COORDS.iter().enumerate() {
        v.push(output(
            format!("{n}_est"),
            Y_EST + i as u32,
            unit,
            format!("Estimated {text}"),
        ));
    }
    for (i, (n, unit, text)) in VELS.iter().enumerate() {
        let name = if *n == "omega_p" {
            "omega_p_est".to_string()
        } else {
            format!("{n}_est")
        };
        v.push(output(
            name,
            YD_EST + i as u32,
            unit,
            format!("Estimated {text}"),
        ));
    }
    v.push(output(
        "F1_est".into(),
        F1_EST,
        "N",
        "Estimated tension of cable 1 (Eq. 19)".into(),
    ));
    v.push(output(
        "F2_est".into(),
        F2_EST,
        "N",
        "Estimated tension of cable 2 (Eq. 19)".into(),
    ));
    v.push(output(
        "phi_est".into(),
        PHI_EST,
        "rad",
        "Estimated sway angle".into(),
    ));
    for (i, (n, unit, text)) in COORDS.iter().enumerate() {
        v.push(output(
            format!("{n}_d"),
            Y_D + i as u32,
            unit,
            format!("Desired {text} (inverse model)"),
        ));
    }
    for (i, (n, unit, text)) in VELS.iter().enumerate() {
        v.push(output(
            format!("{n}_d"),
            YD_D + i as u32,
            unit,
            format!("Desired {text} (inverse model)"),
        ));
    }
    v.extend([
        param("Ts", TS, "s", 0.01, "Sample time; samples at t = k Ts"),
        param("t_on", T_ON, "s", 0.0, "The controller is active when enable is true and t >= t_on"),
        param("x_p_d_start", Z_START, "m", 16.0, "Reference start: platform x"),
        param("z_p_d_start", Z_START + 1, "m", 5.53, "Reference start: platform z"),
        param("delta_p_d_start", Z_START + 2, "rad", 0.0, "Reference start: platform rotation"),
        param("x_p_d_end", Z_END, "m", 16.0, "Reference end: platform x"),
        param("z_p_d_end", Z_END + 1, "m", 5.53, "Reference end: platform z"),
        param("delta_p_d_end", Z_END + 2, "rad", 0.0, "Reference end: platform rotation"),
        param("t_ref_start", T_REF_START, "s", 0.0, "Start of the rest-to-rest motion"),
        param(
            "t_ref_duration",
            T_REF_DURATION,
            "s",
            0.0,
            "Duration of the degree-9 rest-to-rest law; 0: constant reference at the end values",
        ),
        param(
            "ltv_horizon",
            LTV_HORIZON,
            "s",
            20.0,
            "controller = 2: the differential Riccati equation is solved backwards from here (at least the end of the motion); the gain is held after it",
        ),
    ]);
    for i in 0..12 {
        v.push(param(
            &format!("Q_LQR[{}]", i + 1),
            Q_LQR + i,
            "",
            Q_DEFAULT[i as usize],
            "Diagonal state weight on [y, y'] of the chosen variant (the first 2 len(y) are used; controller 4: [s, l, phi, s', l', phi'])",
        ));
    }
    for i in 0..3 {
        v.push(param(
            &format!("R_LQR[{}]", i + 1),
            R_LQR + i,
            "",
            R_DEFAULT[i as usize],
            "Diagonal input weight (the first len(u) are used)",
        ));
    }
    v.extend([
        param(
            "process_noise",
            PROCESS_NOISE,
            "",
            1e-3,
            "UKF process noise: spectral density of white acceleration noise per tangent coordinate (m2/s3)",
        ),
        param("ukf_alpha", UKF_ALPHA, "", 1.0, "Unscented transform: sigma-point spread alpha"),
        param("ukf_beta", UKF_BETA, "", 2.0, "Unscented transform: beta (2 for Gaussian)"),
        param("ukf_kappa", UKF_KAPPA, "", 0.0, "Unscented transform: secondary scaling kappa"),
        param(
            "init_sigma_position",
            INIT_SIGMA_POSITION,
            "m",
            0.1,
            "Initial standard deviation of the estimate, tangent positions",
        ),
        param(
            "init_sigma_velocity",
            INIT_SIGMA_VELOCITY,
            "m/s",
            0.1,
            "Initial standard deviation of the estimate, tangent velocities",
        ),
    ]);
    v.extend(SIGMAS.variables("measurement noise model of the observer"));
    v.extend(MODEL.variables());
    v.extend(START.variables());
    v.extend([
        integer("controller", CONTROLLER)
            .parameter()
            .start(1)
            .min(0)
            .max(4)
            .describe("0 feedforward only; 1 Maggi/QR LQR, LTI; 2 Maggi/QR LQR, LTV; 3 descriptor LQR (Bender and Laub), LTI; 4 ODE LQR in minimal coordinates (synchronous cables only)"),
        integer("model_variant", MODEL_VARIANT)
            .parameter()
            .start(0)
            .min(0)
            .max(2)
            .describe("0 full model; 1 fixed trolley; 2 synchronous cables"),
        integer("ukf_substeps", UKF_SUBSTEPS)
            .parameter()
            .start(1)
            .min(1)
            .max(100)
            .describe("RK4 steps of the UKF prediction per sample"),
        boolean("enable", ENABLE)
            .input()
            .start(true)
            .describe("The controller may act (with t >= t_on); otherwise the manual inputs are applied"),
        boolean("hold_at_on", HOLD_AT_ON)
            .parameter()
            .start(false)
            .describe("Latch the estimated position at t_on as a constant reference (platform at rest below the trolley)"),
        boolean("use_force_sensors", USE_FORCE_SENSORS)
            .parameter()
            .start(true)
            .describe("The observer uses the cable force measurements (algebraic variables)"),
        boolean("active", ACTIVE)
            .output()
            .describe("The controller, not the manual input, set the current command"),
    ]);
    v
}
