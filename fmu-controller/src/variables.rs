//! The variable table of CableRobotController, declared once: the single
//! source of truth for `modelDescription.xml`, the value store and the
//! handles the controller reads and writes.

use cable_robot::controller::{CommandLimits, Mode, ReferenceSource};
use cable_robot::model::{COORDINATES, INPUTS};
use cable_robot::observer::ObserverSettings;
use cable_robot::sensors::{SensorSigmas, SENSORS};
use cable_robot::{CableRobotParams, StartPose, Variant};
use fmi_export::{boolean, integer, real, Boolean, EnumType, Integer, Real, Reals, Table};
use mbs_fmu::{quantity, FieldBlock};
use mbs_numerics::quantity::{Coordinate, Quantity};

/// Scenario S3's weights, the defaults.
pub const Q_DEFAULT: [f64; 12] = [
    1.0, 1.0, 1.0, 10.0, 10.0, 10.0, 0.1, 0.1, 0.1, 1.0, 1.0, 1.0,
];
pub const R_DEFAULT: [f64; 3] = [1.0, 1.0, 1.0];

/// An FMI 2.0 selector: an Integer from the first to the last choice,
/// with the choices' numbers and names in its description. Not an
/// Enumeration: libcosim ignores FMI 2.0 enumerations and Ecos cannot set
/// them, so no mode but the default could be chosen there.
fn selector(name: &str, lead: &str, choices: &[(i32, &str)], start: i32) -> fmi_export::Variable {
    let min = choices.iter().map(|c| c.0).min().unwrap_or(0);
    let max = choices.iter().map(|c| c.0).max().unwrap_or(0);
    let names: Vec<String> = choices.iter().map(|(i, n)| format!("{i} = {n}")).collect();
    integer(name)
        .parameter()
        .start(start)
        .min(min)
        .max(max)
        .describe(format!("{lead}: {}", names.join(", ")))
}

/// The enumeration types of the controller's choices.
pub fn enumeration_types() -> [EnumType; 3] {
    let mut controller = EnumType::new(
        "Controller",
        "The feedback of the two-degree-of-freedom controller",
    );
    for (_, i, name, text) in Mode::ALL {
        controller = controller.item(name, i, text);
    }
    let mut variant = EnumType::new("ModelVariant", "The model the controller is designed on");
    for (_, i, name, text) in Variant::SELECTABLE {
        variant = variant.item(name, i, text);
    }
    let mut source = EnumType::new(
        "ReferenceSource",
        "Where the controller's reference comes from",
    );
    for (_, i, name, text) in ReferenceSource::ALL {
        source = source.item(name, i, text);
    }
    [controller, variant, source]
}

/// Handles of every variable of the controller.
#[derive(Clone, Debug)]
pub struct Vars {
    pub meas: Reals,
    pub manual: Reals,
    pub enable: Boolean,
    pub u: Reals,
    pub u_ff: Reals,
    pub y_est: Reals,
    pub yd_est: Reals,
    pub tensions_est: Reals,
    pub phi_est: Real,
    pub y_d: Reals,
    pub yd_d: Reals,
    pub active: Boolean,
    pub estimate_valid: Boolean,
    pub saturated: Boolean,
    pub ts: Real,
    pub t_on: Real,
    pub z_start: Reals,
    pub z_end: Reals,
    pub t_ref_start: Real,
    pub t_ref_duration: Real,
    pub ltv_horizon: Real,
    pub q_lqr: Reals,
    pub r_lqr: Reals,
    pub process_noise: Real,
    pub ukf_alpha: Real,
    pub ukf_beta: Real,
    pub ukf_kappa: Real,
    pub init_sigma_position: Real,
    pub init_sigma_velocity: Real,
    pub u_s_max: Real,
    pub u_l_max: Real,
    pub sigmas: FieldBlock<SensorSigmas>,
    pub model: FieldBlock<CableRobotParams>,
    pub start: FieldBlock<StartPose>,
    pub controller: Integer,
    pub model_variant: Integer,
    pub ukf_substeps: Integer,
    pub hold_at_on: Boolean,
    pub use_force_sensors: Boolean,
    pub init_from_readings: Boolean,
    pub reference_source: Integer,
    pub command_delay: Integer,
    pub target: Reals,
    pub moving: Boolean,
}

/// An output that changes only at samples: discrete, no direct feedthrough.
fn output(name: String, unit: &str, text: String) -> fmi_export::Variable {
    quantity(real(name).output().discrete().describe(text), unit)
}

fn param(t: &mut Table, name: &str, unit: &str, start: f64, text: &str) -> Real {
    t.real(quantity(
        real(name).parameter().start(start).describe(text),
        unit,
    ))
}

fn flag(t: &mut Table, name: &str, start: bool, text: &str) -> Boolean {
    t.boolean(boolean(name).parameter().start(start).describe(text))
}

/// Declares every variable of the controller.
pub fn declare(t: &mut Table) -> Vars {
    let meas = t.reals(SENSORS.iter().map(|s| {
        quantity(
            real(s.name)
                .input()
                .start(0.0)
                .describe(format!("Sensor signal {} of the plant", s.name)),
            s.unit,
        )
    }));
    let manual = t.reals(INPUTS.iter().map(|q| {
        quantity(
            real(format!("{}_manual", q.name))
                .input()
                .start(0.0)
                .describe(format!(
                    "Command {} applied while the controller is not active",
                    q.name
                )),
            q.unit,
        )
    }));
    let enable = t.boolean(boolean("enable").input().start(true).describe(
        "The controller may act (with t >= t_on); otherwise the manual inputs are applied",
    ));
    // Before the first sample the command is the manual one.
    let u = t.reals(INPUTS.iter().map(|q| {
        let manual = format!("{}_manual", q.name);
        output(
            q.name.to_owned(),
            q.unit,
            format!(
                "Command {} actually sent (held between samples, within its limit)",
                q.name
            ),
        )
        .initially_depends_on(&[&manual])
    }));
    let u_ff = t.reals(INPUTS.iter().map(|q| {
        output(
            format!("{}_ff", q.name),
            q.unit,
            format!(
                "Feedforward part u_d of {} (servo-constraint inverse model)",
                q.name
            ),
        )
    }));
    let estimated = |t: &mut Table, pick: fn(&Coordinate) -> Quantity| {
        t.reals(COORDINATES.iter().map(|c| {
            let q = pick(c);
            output(
                format!("{}_est", q.name),
                q.unit,
                format!(
                    "Estimated {} (0 until the observer has started)",
                    q.description.to_lowercase()
                ),
            )
        }))
    };
    let y_est = estimated(t, |c| c.position);
    let yd_est = estimated(t, |c| c.velocity);
    let tensions_est = t.reals((1..=2).map(|i| {
        output(
            format!("F{i}_est"),
            "N",
            format!("Estimated tension of cable {i} (Eq. 19)"),
        )
    }));
    let phi_est = t.real(output(
        "phi_est".into(),
        "rad",
        "Estimated sway angle".into(),
    ));
    let desired = |t: &mut Table, pick: fn(&Coordinate) -> Quantity| {
        t.reals(COORDINATES.iter().map(|c| {
            let q = pick(c);
            output(
                format!("{}_d", q.name),
                q.unit,
                format!("Desired {} (inverse model)", q.description.to_lowercase()),
            )
        }))
    };
    let y_d = desired(t, |c| c.position);
    let yd_d = desired(t, |c| c.velocity);
    let active = t.boolean(
        boolean("active")
            .output()
            .describe("The controller, not the manual input, set the current command"),
    );
    let estimate_valid = t.boolean(boolean("estimate_valid").output().describe(
        "The estimate can be acted on: the observer has settled on plausible readings; \
         while false an active controller commands 0 (drives hold)",
    ));
    let saturated = t.boolean(
        boolean("saturated")
            .output()
            .describe("A component of the command was clipped to u_s_max or u_l_max"),
    );
    let ts = param(t, "Ts", "s", 0.01, "Sample time; samples at t = k Ts");
    let t_on = param(
        t,
        "t_on",
        "s",
        0.0,
        "The controller is active when enable is true and t >= t_on",
    );
    let home = StartPose::default();
    let z_start = t.reals([
        quantity(
            real("x_p_d_start")
                .parameter()
                .start(home.x_p)
                .describe("Reference start: platform x"),
            "m",
        ),
        quantity(
            real("z_p_d_start")
                .parameter()
                .start(home.z_p)
                .describe("Reference start: platform z"),
            "m",
        ),
        quantity(
            real("delta_p_d_start")
                .parameter()
                .start(home.delta_p)
                .describe("Reference start: platform rotation"),
            "rad",
        ),
    ]);
    let z_end = t.reals([
        quantity(
            real("x_p_d_end")
                .parameter()
                .start(home.x_p)
                .describe("Reference end: platform x"),
            "m",
        ),
        quantity(
            real("z_p_d_end")
                .parameter()
                .start(home.z_p)
                .describe("Reference end: platform z"),
            "m",
        ),
        quantity(
            real("delta_p_d_end")
                .parameter()
                .start(home.delta_p)
                .describe("Reference end: platform rotation"),
            "rad",
        ),
    ]);
    let t_ref_start = param(
        t,
        "t_ref_start",
        "s",
        0.0,
        "Start of the rest-to-rest motion",
    );
    let t_ref_duration = param(
        t,
        "t_ref_duration",
        "s",
        0.0,
        "Duration of the degree-9 rest-to-rest law; 0: constant reference at the end values",
    );
    let ltv_horizon = param(
        t,
        "ltv_horizon",
        "s",
        20.0,
        "controller = 2: the differential Riccati equation is solved backwards from here (at least the end of the motion); the gain is held after it",
    );
    let q_lqr = t.reals(Q_DEFAULT.iter().enumerate().map(|(i, &q)| {
        real(format!("Q_LQR[{}]", i + 1)).parameter().start(q).describe(
            "Diagonal state weight on [y, y'] of the chosen variant (the first 2 len(y) are used; controller 4: [s, l, phi, s', l', phi'])",
        )
    }));
    let r_lqr = t.reals(R_DEFAULT.iter().enumerate().map(|(i, &r)| {
        real(format!("R_LQR[{}]", i + 1))
            .parameter()
            .start(r)
            .describe("Diagonal input weight (the first len(u) are used)")
    }));
    let o = ObserverSettings::default();
    let process_noise = param(
        t,
        "process_noise",
        "",
        o.process_noise,
        "UKF process noise: spectral density of white acceleration noise per tangent coordinate (m2/s3)",
    );
    let ukf_alpha = param(
        t,
        "ukf_alpha",
        "",
        o.alpha,
        "Unscented transform: sigma-point spread alpha",
    );
    let ukf_beta = param(
        t,
        "ukf_beta",
        "",
        o.beta,
        "Unscented transform: beta (2 for Gaussian)",
    );
    let ukf_kappa = param(
        t,
        "ukf_kappa",
        "",
        o.kappa,
        "Unscented transform: secondary scaling kappa",
    );
    let init_sigma_position = param(
        t,
        "init_sigma_position",
        "m",
        o.init_sigma_position,
        "Initial standard deviation of the estimate, tangent positions",
    );
    let init_sigma_velocity = param(
        t,
        "init_sigma_velocity",
        "m/s",
        o.init_sigma_velocity,
        "Initial standard deviation of the estimate, tangent velocities (the observer starts at rest)",
    );
    let limits = CommandLimits::default();
    let u_s_max = param(
        t,
        "u_s_max",
        "m/s",
        limits.u_s_max,
        "Largest trolley command; every command is clipped to it",
    );
    let u_l_max = param(
        t,
        "u_l_max",
        "m/s",
        limits.u_l_max,
        "Largest winch command; every command is clipped to it",
    );
    let sigmas = FieldBlock::declare(
        t,
        &SensorSigmas::default(),
        "measurement noise model of the observer",
    );
    let model = FieldBlock::declare(t, &CableRobotParams::default(), "the controller's model");
    let start = FieldBlock::declare(
        t,
        &StartPose::default(),
        "used only when init_from_readings is false",
    );
    Vars {
        meas,
        manual,
        enable,
        u,
        u_ff,
        y_est,
        yd_est,
        tensions_est,
        phi_est,
        y_d,
        yd_d,
        active,
        estimate_valid,
        saturated,
        ts,
        t_on,
        z_start,
        z_end,
        t_ref_start,
        t_ref_duration,
        ltv_horizon,
        q_lqr,
        r_lqr,
        process_noise,
        ukf_alpha,
        ukf_beta,
        ukf_kappa,
        init_sigma_position,
        init_sigma_velocity,
        u_s_max,
        u_l_max,
        sigmas,
        model,
        start,
        controller: t.integer(selector(
            "controller",
            "The feedback (feedforward alone, or with Maggi/QR LQR LTI or LTV, descriptor LQR, ODE LQR on the synchronous cables, Maggi/QR LQR designed online at every sample)",
            &Mode::ALL.map(|m| (m.1, m.2)),
            Mode::MaggiLti.index(),
        )),
        model_variant: t.integer(selector(
            "model_variant",
            "The design model",
            &Variant::SELECTABLE.map(|v| (v.1, v.2)),
            0,
        )),
        ukf_substeps: t.integer(
            integer("ukf_substeps")
                .parameter()
                .start(1)
                .min(1)
                .max(100)
                .describe("RK4 steps of the UKF prediction per sample"),
        ),
        hold_at_on: flag(
            t,
            "hold_at_on",
            false,
            "Latch the estimated position at t_on as a constant reference (platform at rest below the trolley)",
        ),
        use_force_sensors: flag(
            t,
            "use_force_sensors",
            true,
            "The observer uses the cable force measurements (algebraic variables)",
        ),
        init_from_readings: flag(
            t,
            "init_from_readings",
            true,
            "The observer starts from the state the first plausible readings imply (platform at rest below the measured cables); false: from the *_start parameters",
        ),
        reference_source: t.integer(selector(
            "reference_source",
            "Where the reference comes from (parameters: one move from *_d_start to *_d_end; inputs: each new target x_p_target, z_p_target, delta_p_target starts a move of t_ref_duration from the current desired output)",
            &ReferenceSource::ALL.map(|r| (r.1, r.2)),
            0,
        )),
        command_delay: t.integer(
            integer("command_delay")
                .parameter()
                .start(0)
                .min(0)
                .max(1)
                .describe("Communication steps until a command reaches the plant, for the observer's prediction: 0 the master passes the command on before the plant steps (controller first, then plant); 1 it steps both and exchanges afterwards (Jacobi: SSP readers, libcosim, Ecos, OMSimulator)"),
        ),
        target: t.reals([
            ("x_p_target", "m", home.x_p, "platform x"),
            ("z_p_target", "m", home.z_p, "platform z"),
            ("delta_p_target", "rad", home.delta_p, "platform rotation"),
        ]
        .map(|(name, unit, start, what)| {
            quantity(
                real(name).input().start(start).describe(format!(
                    "Target {what} (reference_source = 1): a new value starts a move to it; a target the robot cannot hold is refused with a warning"
                )),
                unit,
            )
        })),
        moving: t.boolean(
            boolean("moving")
                .output()
                .describe("A move of the reference is under way"),
        ),
    }
}
