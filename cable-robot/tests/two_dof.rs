//! The sampled two-degree-of-freedom controller (observer, feedforward,
//! feedback) closed around the simulated robot with noisy sensors.

use cable_robot::controller::{
    ControllerConfig, Finding, Mode, ReferenceSource, ReferenceSpec, TwoDofController,
};
use cable_robot::observer::Restart;
use cable_robot::sensors::{exact_readings, SensorNoise, SensorReadings, SensorSigmas};
use cable_robot::{consistent_state, CableRobot, StartPose, Variant};
use mbs_numerics::simulate::{SimSettings, Simulator};
use nalgebra::SVector;

fn s3_config(mode: Mode) -> ControllerConfig {
    ControllerConfig {
        mode,
        variant: Variant::Full,
        ts: 0.01,
        reference: ReferenceSpec::new([4.0, 4.0, 0.0], [6.0, 6.0, 0.0], 0.0, 10.0),
        reference_source: ReferenceSource::Parameters,
        start: StartPose {
            s: 4.0,
            x_p: 4.0,
            z_p: 4.0,
            ..StartPose::default()
        },
        ..ControllerConfig::default()
    }
}

/// Largest platform position error over 15-20 s of scenario S3.
fn s3_error(mode: Mode) -> f64 {
    let cfg = s3_config(mode);
    let mut ctrl = TwoDofController::new(cfg.clone()).unwrap();
    let model = CableRobot::new(cfg.params);
    let pose = StartPose {
        v_x_p: -0.5,
        ..cfg.start
    };
    let (y, yd) = consistent_state(&model, &pose).unwrap();
    let mut sim = Simulator::new(model, SimSettings::default(), 0.0, y, yd);
    let mut noise = SensorNoise::new(SensorSigmas::default(), 1);
    let mut u = SVector::<f64, 3>::zeros();
    let mut worst: f64 = 0.0;
    for k in 0..2000 {
        let t = k as f64 * 0.01;
        let r = sim.evaluate(&u);
        let exact = exact_readings(&model.p, &sim.y, &sim.yd, &r.ydd, &r.lambda).to_array();
        let n = noise.sample();
        let z = SensorReadings::from_array(std::array::from_fn(|i| exact[i] + n[i]));
        ctrl.sample(t, Some(&z), true, [0.0; 3], &[0.0; 3]).unwrap();
        let out = ctrl.outputs();
        u = SVector::from(out.u);
        if t >= 15.0 {
            let e = ((sim.y[3] - out.y_d[3]).powi(2) + (sim.y[4] - out.y_d[4]).powi(2)).sqrt();
            worst = worst.max(e);
        }
        sim.advance(&u, 0.01).unwrap();
    }
    worst
}

#[test]
fn s3_feedback_damps_what_feedforward_alone_cannot() {
    let ff = s3_error(Mode::FeedforwardOnly);
    let lti = s3_error(Mode::MaggiLti);
    let ltv = s3_error(Mode::MaggiLtv);
    println!("S3 largest error over 15-20 s: ff {ff:.4} m, LTI {lti:.5} m, LTV {ltv:.5} m");
    assert!(ff > 0.05, "feedforward alone keeps swinging");
    assert!(lti < 5e-3 && ltv < 5e-3);
}

#[test]
fn configuration_round_trips_through_serde() {
    let mut cfg = s3_config(Mode::Descriptor);
    cfg.hold_at_on = true;
    cfg.variant = Variant::Synchronous;
    let bytes = postcard::to_stdvec(&cfg).unwrap();
    let back: ControllerConfig = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(back, cfg);
    assert!(postcard::from_bytes::<ControllerConfig>(&bytes[..bytes.len() - 1]).is_err());
}

#[test]
fn impossible_configurations_name_the_parameter() {
    let mut cfg = s3_config(Mode::OdeMinimal);
    let e = TwoDofController::new(cfg.clone()).unwrap_err();
    assert_eq!(e.name, "controller");
    cfg.mode = Mode::MaggiLti;
    cfg.q[1] = -1.0;
    assert_eq!(
        TwoDofController::new(cfg.clone()).unwrap_err().name,
        "Q_LQR[2]"
    );
    cfg.q[1] = 1.0;
    cfg.r[0] = 0.0;
    assert_eq!(
        TwoDofController::new(cfg.clone()).unwrap_err().name,
        "R_LQR[1]"
    );
    cfg.r[0] = 1.0;
    cfg.reference.z_p_end = -3.0;
    let e = TwoDofController::new(cfg).unwrap_err();
    assert!(e.name.contains("z_p_d_end"), "{e}");
}

#[test]
fn unconnected_sensors_reading_zero_are_never_taken() {
    // A master that has not propagated the plant's outputs feeds zeros,
    // sample after sample.
    let cfg = s3_config(Mode::MaggiLti);
    let mut ctrl = TwoDofController::new(cfg).unwrap();
    let zeros = SensorReadings::default();
    for k in 0..1000 {
        ctrl.sample(k as f64 * 0.01, Some(&zeros), true, [0.0; 3], &[0.0; 3])
            .unwrap();
        let why = ctrl.report().assessment.implausible.as_deref();
        assert!(why.is_some_and(|w| w.contains("l1_meas = 0")), "{why:?}");
        let out = ctrl.outputs();
        assert!(!out.estimate_valid);
        assert_eq!(out.u, [0.0; 3], "the drives are held");
        assert!(ctrl.estimator().estimate().is_none());
    }
}

/// How a master couples the controller and the plant.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Coupling {
    /// Controller first, its command to the plant, then the plant
    /// (Gauss-Seidel, the project's own master).
    Sequential,
    /// Both step with the values of the last exchange (Jacobi).
    Jacobi,
    /// Jacobi, and the plant's outputs read again after its new inputs
    /// are set: the readings' direct-feedthrough part (forces, IMU)
    /// belongs to the new command (OMSimulator).
    JacobiReread,
}

/// S3 (LTV) for 3 s under `coupling` with `command_delay`: the samples
/// whose readings had outliers or were refused, and those taken with the
/// command just passed on.
fn s3_start(coupling: Coupling, command_delay: u32) -> (Vec<f64>, usize) {
    s3_start_seeded(coupling, command_delay, 1)
}

/// [`s3_start`] with the sensor noise of `seed`.
fn s3_start_seeded(coupling: Coupling, command_delay: u32, seed: u64) -> (Vec<f64>, usize) {
    let cfg = ControllerConfig {
        command_delay,
        ..s3_config(Mode::MaggiLtv)
    };
    let mut ctrl = TwoDofController::new(cfg.clone()).unwrap();
    let model = CableRobot::new(cfg.params);
    let pose = StartPose {
        v_x_p: -0.5,
        ..cfg.start
    };
    let (y, yd) = consistent_state(&model, &pose).unwrap();
    let mut sim = Simulator::new(model, SimSettings::default(), 0.0, y, yd);
    let mut noise = SensorNoise::new(SensorSigmas::default(), seed);
    // What the plant applies over the current step, and the controller's
    // last command.
    let (mut applied, mut sent) = (SVector::<f64, 3>::zeros(), SVector::<f64, 3>::zeros());
    let (mut surprises, mut next) = (Vec::new(), 0);
    for k in 0..300 {
        let t = k as f64 * 0.01;
        let feed = if coupling == Coupling::JacobiReread {
            sent
        } else {
            applied
        };
        let r = sim.evaluate(&feed);
        let exact = exact_readings(&model.p, &sim.y, &sim.yd, &r.ydd, &r.lambda).to_array();
        let n = noise.sample();
        let z = SensorReadings::from_array(std::array::from_fn(|i| exact[i] + n[i]));
        ctrl.sample(t, Some(&z), true, [0.0; 3], &[0.0; 3]).unwrap();
        let a = &ctrl.report().assessment;
        if a.outliers != 0
            || a.refused
            || matches!(a.restart, Some(Restart::Refused | Restart::Failure(_)))
        {
            surprises.push(t);
        }
        next += ctrl.report().feedthrough_next as usize;
        let command = SVector::from(ctrl.outputs().u);
        applied = if coupling == Coupling::Sequential {
            command
        } else {
            sent
        };
        sent = command;
        sim.advance(&applied, 0.01).unwrap();
    }
    (surprises, next)
}

#[test]
fn the_observer_predicts_with_the_command_the_plant_applies() {
    // The cause of the start-up warnings under Jacobi coupling: the plant
    // applies each command one step after the observer assumed it.
    let (seq, _) = s3_start(Coupling::Sequential, 0);
    let (jacobi, _) = s3_start(Coupling::Jacobi, 0);
    assert!(seq.is_empty(), "sequential, delay 0: {seq:?}");
    assert!(!jacobi.is_empty(), "Jacobi, delay 0 shows the cause");
    let (jacobi, next) = s3_start(Coupling::Jacobi, 1);
    assert!(jacobi.is_empty(), "Jacobi, delay 1: {jacobi:?}");
    assert_eq!(next, 0, "plain Jacobi readings fit the applied command");
    let (seq, _) = s3_start(Coupling::Sequential, 1);
    assert!(!seq.is_empty(), "a wrong setting shows");
    // Readings re-read after the new command is set: their feedthrough
    // part fits the new command, and they are taken with it. Whether a
    // sample needs that depends on the noise, so several seeds: none gives
    // a warning, and the re-read readings are taken with the new command
    // in at least one of them.
    let mut taken = 0;
    for seed in 1..=6 {
        let (reread, next) = s3_start_seeded(Coupling::JacobiReread, 1, seed);
        assert!(
            reread.is_empty(),
            "re-read Jacobi, delay 1, seed {seed}: {reread:?}"
        );
        taken += next;
    }
    assert!(
        taken >= 1,
        "the re-read readings were never taken with the new command"
    );
}

#[test]
fn readings_all_zero_at_the_first_sample_are_not_implausible() {
    // A master that exchanges only after the first step (fmpy's SSP
    // master) has not set them yet.
    let mut ctrl = TwoDofController::new(s3_config(Mode::MaggiLti)).unwrap();
    let zeros = SensorReadings::default();
    ctrl.sample(0.0, Some(&zeros), true, [0.0; 3], &[0.0; 3])
        .unwrap();
    assert!(ctrl.report().unset && !ctrl.report().shows(Finding::Implausible));
    ctrl.sample(0.01, Some(&zeros), true, [0.0; 3], &[0.0; 3])
        .unwrap();
    assert!(!ctrl.report().unset && ctrl.report().shows(Finding::Implausible));
}
