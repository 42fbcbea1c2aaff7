//! fmi2DoStep: argument checks, stop time, model errors, panics.

use crate::host::*;

#[test]
fn step_size_must_be_positive_and_finite() {
    for (h_bad, shown) in [
        (0.0, "0"),
        (-0.01, "-0.01"),
        (f64::NAN, "NaN"),
        (f64::INFINITY, "inf"),
    ] {
        let h = Host::new();
        h.init();
        assert_eq!(h.step(0.0, h_bad), fmi2Error, "h = {h_bad}");
        h.assert_error_logged(&format!(
            "fmi2DoStep: communicationStepSize = {shown} must be positive and finite"
        ));
        assert_eq!(h.time(), 0.0);
    }
}

#[test]
fn communication_point_must_match() {
    let h = Host::new();
    h.init();
    assert_eq!(h.step(0.0, 0.01), fmi2OK);
    assert_eq!(h.step(0.5, 0.01), fmi2Error);
    h.assert_error_logged(
        "fmi2DoStep: currentCommunicationPoint = 0.5 does not match the current time 0.01",
    );
    // Within round-off is fine: 0.1 + 0.2 != 0.3 exactly.
    let h = Host::new();
    h.init();
    assert_eq!(h.step(0.0, 0.1), fmi2OK);
    assert_eq!(h.step(0.1, 0.2), fmi2OK);
    assert_eq!(h.step(0.30000000000000004 - 1e-15, 0.1), fmi2OK);
}

#[test]
fn variable_step_sizes() {
    let h = Host::new();
    h.init();
    let mut t = 0.0;
    for dt in [0.1, 0.01, 0.3, 0.001, 0.25] {
        assert_eq!(h.step(t, dt), fmi2OK);
        t += dt;
    }
    assert!((h.time() - t).abs() < 1e-15);
}

#[test]
fn stop_time_is_honoured() {
    let h = Host::new();
    assert_eq!(h.setup(Some(0.05)), fmi2OK);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2EnterInitializationMode(h.c) }, fmi2OK);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2OK);
    for k in 0..5 {
        assert_eq!(h.step(k as f64 * 0.01, 0.01), fmi2OK, "step {k}");
    }
    assert_eq!(h.step(0.05, 0.01), fmi2Error);
    h.assert_error_logged("fmi2DoStep: a step to t = 0.06 would pass stopTime = 0.05");
}

#[test]
fn discard_leaves_the_instance_in_step_failed() {
    let h = Host::new();
    h.init();
    assert_eq!(h.step(0.0, 0.1), fmi2OK);
    assert_eq!(h.set_real(demo::F, 777.0), fmi2OK);
    let before = h.outputs();
    assert_eq!(h.step(0.1, 0.1), fmi2Discard);
    assert_eq!(h.time(), 0.1, "time not advanced");
    assert_eq!(h.outputs(), before);
    assert_eq!(h.step(0.1, 0.1), fmi2Error);
    h.assert_error_logged("fmi2DoStep: not allowed in state StepFailed");
    let h = Host::new();
    h.init();
    assert_eq!(h.set_real(demo::F, 777.0), fmi2OK);
    assert_eq!(h.step(0.0, 0.1), fmi2Discard);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2Terminate(h.c) }, fmi2OK);
}

#[test]
fn model_error_leads_to_the_error_state() {
    let h = Host::new();
    h.init();
    assert_eq!(h.set_real(demo::F, 555.0), fmi2OK);
    assert_eq!(h.step(0.0, 0.1), fmi2Error);
    h.assert_error_logged("fmi2DoStep: F = 555: model error (test hook)");
    assert_eq!(h.set_real(demo::F, 0.0), fmi2Error);
    h.assert_error_logged("fmi2SetReal: not allowed in state Error");
}

#[test]
fn non_finite_model_output_refused() {
    let h = Host::new();
    h.init();
    assert_eq!(h.step(0.0, 0.1), fmi2OK);
    assert_eq!(h.set_real(demo::F, 666.0), fmi2OK);
    assert_eq!(h.step(0.1, 0.1), fmi2Error);
    h.assert_error_logged("the model left a non-finite value in the step from t = 0.1: 'a' = NaN");
    assert_eq!(h.time(), 0.1, "time not advanced");
}

#[test]
fn warning_still_advances() {
    let h = Host::new();
    h.init();
    assert_eq!(h.set_real(demo::F, 111.0), fmi2OK);
    assert_eq!(h.step(0.0, 0.1), fmi2Warning);
    assert_eq!(h.time(), 0.1);
    assert!(h
        .logs()
        .iter()
        .any(|r| r.status == fmi2Warning as i32 && r.message.contains("F = 111")));
    assert_eq!(h.set_real(demo::F, 0.0), fmi2OK);
    assert_eq!(h.step(0.1, 0.1), fmi2OK);
}

#[test]
fn panic_in_the_model_is_caught_and_reset_recovers() {
    let h = Host::new();
    h.init();
    assert_eq!(h.set_real(demo::F, 4242.0), fmi2OK);
    assert_eq!(h.step(0.0, 0.1), fmi2Error);
    h.assert_error_logged("fmi2DoStep: internal error (panic): demo model panics on F = 4242");
    assert_eq!(
        h.step(0.0, 0.1),
        fmi2Error,
        "the instance is in the Error state"
    );
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    h.init();
    assert_eq!(h.step(0.0, 0.1), fmi2OK);
    let fresh = Host::new();
    fresh.init();
    assert_eq!(fresh.step(0.0, 0.1), fmi2OK);
    assert_eq!(
        h.outputs(),
        fresh.outputs(),
        "after reset the instance behaves like a new one"
    );
}
