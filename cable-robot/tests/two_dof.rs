//! The sampled two-degree-of-freedom controller (observer, feedforward,
//! feedback) closed around the simulated robot with noisy sensors.

use cable_robot::controller::{
    ControllerConfig, Mode, ReferenceSource, ReferenceSpec, TwoDofController,
};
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
