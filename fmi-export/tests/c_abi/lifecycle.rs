//! Instantiation, the state machine, reset, NULL pointers, unsupported calls.

use std::ffi::CStr;

use crate::host::*;

#[test]
fn version_and_platform() {
    assert_eq!(
        // SAFETY: the layer returns a static NUL-terminated string.
        unsafe { CStr::from_ptr(fmi2GetVersion()) }
            .to_str()
            .unwrap(),
        "2.0"
    );
    assert_eq!(
        // SAFETY: the layer returns a static NUL-terminated string.
        unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) }
            .to_str()
            .unwrap(),
        "default"
    );
}

#[test]
fn a_full_run_matches_the_analytic_solution() {
    let h = Host::new();
    assert!(!h.c.is_null());
    h.init();
    assert_eq!(h.real(demo::X), 1.0);
    assert_eq!(h.real(demo::OMEGA0), 2.0);
    // Undamped: x = cos(2 t).
    assert_eq!(h.set_real(demo::C, 0.0), fmi2OK);
    let dt = 0.01;
    for k in 0..100 {
        assert_eq!(h.step(k as f64 * dt, dt), fmi2OK);
    }
    assert!(
        (h.real(demo::X) - 2f64.cos()).abs() < 1e-8,
        "{}",
        h.real(demo::X)
    );
    assert!((h.real(demo::V) + 2.0 * 2f64.sin()).abs() < 1e-8);
    assert_eq!(h.int(demo::STEPS), 100);
    assert_eq!(h.string(demo::SUMMARY), "demo: step 100");
    assert!((h.time() - 1.0).abs() < 1e-12);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2Terminate(h.c) }, fmi2OK);
    // Values can still be inspected after termination.
    assert_eq!(h.int(demo::STEPS), 100);
}

#[test]
fn wrong_guid_refused() {
    let h = Host::with(Options {
        guid: Some(c"{00000000-0000-0000-0000-000000000000}".into()),
        ..Options::default()
    });
    assert!(h.c.is_null());
    h.assert_error_logged(
        "fmi2Instantiate: fmuGUID {00000000-0000-0000-0000-000000000000} does not match",
    );
    let h = Host::with(Options {
        guid: None,
        ..Options::default()
    });
    assert!(h.c.is_null());
    h.assert_error_logged("fmuGUID is NULL");
}

#[test]
fn model_exchange_refused() {
    let h = Host::with(Options {
        fmu_type: fmi2ModelExchange,
        ..Options::default()
    });
    assert!(h.c.is_null());
    h.assert_error_logged("supports Co-Simulation only");
    let h = Host::with(Options {
        fmu_type: 7,
        ..Options::default()
    });
    assert!(h.c.is_null());
}

#[test]
fn null_arguments_of_instantiate() {
    let h = Host::with(Options {
        name: None,
        ..Options::default()
    });
    assert!(h.c.is_null());
    h.assert_error_logged("instanceName is NULL");
    // No callbacks at all: refused without crashing.
    let g = guid();
    // SAFETY: NUL-terminated strings and deliberately no callback struct
    // (NULL), which the layer refuses before reading anything else.
    let c = unsafe {
        fmi2Instantiate(
            c"x".as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        )
    };
    assert!(c.is_null());
}

#[test]
fn null_logger_and_null_resource_location_work() {
    let h = Host::with(Options {
        with_logger: false,
        resources: None,
        logging_on: true,
        ..Options::default()
    });
    assert!(!h.c.is_null());
    h.init();
    assert_eq!(h.step(0.0, 0.1), fmi2OK);
    // Errors with no logger: nothing to log through, still refused.
    assert_eq!(h.step(5.0, 0.1), fmi2Error);
    assert!(h.logs().is_empty());
}

#[test]
fn panic_in_instantiate_is_contained() {
    let h = Host::named("panic in instantiate");
    assert!(h.c.is_null());
    h.assert_error_logged("fmi2Instantiate: internal error (panic): demo model panics");
}

#[test]
fn null_component_is_an_error_everywhere() {
    let n = std::ptr::null_mut();
    let mut x = 0.0;
    let mut i = 0;
    let vr = 0u32;
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    // Every call gets the NULL component, which the layer refuses before it
    // reads any other argument (the others are valid locals anyway).
    assert_eq!(
        // SAFETY: NULL component, refused.
        unsafe { fmi2SetupExperiment(n, 0, 0.0, 0.0, 0, 0.0) },
        fmi2Error
    );
    // SAFETY: NULL component, refused.
    assert_eq!(unsafe { fmi2EnterInitializationMode(n) }, fmi2Error);
    // SAFETY: NULL component, refused.
    assert_eq!(unsafe { fmi2ExitInitializationMode(n) }, fmi2Error);
    // SAFETY: NULL component, refused.
    assert_eq!(unsafe { fmi2DoStep(n, 0.0, 0.1, 0) }, fmi2Error);
    // SAFETY: NULL component, refused.
    assert_eq!(unsafe { fmi2GetReal(n, &vr, 1, &mut x) }, fmi2Error);
    // SAFETY: NULL component, refused.
    assert_eq!(unsafe { fmi2SetReal(n, &vr, 1, &x) }, fmi2Error);
    // SAFETY: NULL component, refused.
    assert_eq!(unsafe { fmi2GetInteger(n, &vr, 1, &mut i) }, fmi2Error);
    // SAFETY: NULL component, refused.
    assert_eq!(unsafe { fmi2GetFMUstate(n, &mut s) }, fmi2Error);
    // SAFETY: NULL component, refused.
    assert_eq!(unsafe { fmi2Terminate(n) }, fmi2Error);
    // SAFETY: NULL component, refused.
    assert_eq!(unsafe { fmi2Reset(n) }, fmi2Error);
    assert_eq!(
        // SAFETY: NULL component, refused.
        unsafe { fmi2GetRealStatus(n, fmi2LastSuccessfulTime, &mut x) },
        fmi2Error
    );
    // SAFETY: NULL component, refused.
    assert_eq!(unsafe { fmi2EnterEventMode(n) }, fmi2Error);
    assert_eq!(
        // SAFETY: NULL component, refused.
        unsafe { fmi2SetDebugLogging(n, 1, 0, std::ptr::null()) },
        fmi2Error
    );
    // SAFETY: NULL component, ignored.
    unsafe { fmi2FreeInstance(n) };
}

#[test]
fn illegal_call_sequences_refused_and_lead_to_the_error_state() {
    let h = Host::new();
    assert_eq!(h.step(0.0, 0.1), fmi2Error);
    h.assert_error_logged("fmi2DoStep: not allowed in state Instantiated");
    // Now in Error: stepping and initialising are refused, inspecting works.
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2EnterInitializationMode(h.c) }, fmi2Error);
    h.assert_error_logged("fmi2EnterInitializationMode: not allowed in state Error");
    assert_eq!(h.real(demo::M), 1.0);
    // Reset brings it back.
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    h.init();
    assert_eq!(h.step(0.0, 0.1), fmi2OK);

    let h = Host::new();
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2Error);
    h.assert_error_logged("fmi2ExitInitializationMode: not allowed in state Instantiated");

    let h = Host::new();
    let mut x = 0.0;
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2GetReal(h.c, &demo::X, 1, &mut x) }, fmi2Error);
    h.assert_error_logged("fmi2GetReal: not allowed in state Instantiated");

    let h = Host::new();
    h.init();
    assert_eq!(h.setup(None), fmi2Error);
    h.assert_error_logged("fmi2SetupExperiment: not allowed in state StepComplete");

    let h = Host::new();
    h.init();
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2Terminate(h.c) }, fmi2OK);
    assert_eq!(h.step(0.0, 0.1), fmi2Error);
    h.assert_error_logged("fmi2DoStep: not allowed in state Terminated");
    assert_eq!(h.set_real(demo::F, 1.0), fmi2Error);
}

#[test]
fn setup_experiment_arguments_checked() {
    let h = Host::new();
    assert_eq!(
        // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
        unsafe { fmi2SetupExperiment(h.c, 0, 0.0, 2.0, 1, 1.0) },
        fmi2Error
    );
    h.assert_error_logged("stopTime = 1 must be finite and not before startTime = 2");
    let h = Host::new();
    assert_eq!(
        // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
        unsafe { fmi2SetupExperiment(h.c, 1, -1.0, 0.0, 0, 0.0) },
        fmi2Error
    );
    h.assert_error_logged("tolerance = -1 must be positive");
    let h = Host::new();
    assert_eq!(
        // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
        unsafe { fmi2SetupExperiment(h.c, 0, 0.0, f64::NAN, 0, 0.0) },
        fmi2Error
    );
    h.assert_error_logged("startTime = NaN");
}

#[test]
fn start_time_is_honoured() {
    let h = Host::new();
    assert_eq!(
        // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
        unsafe { fmi2SetupExperiment(h.c, 0, 0.0, 3.5, 0, 0.0) },
        fmi2OK
    );
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2EnterInitializationMode(h.c) }, fmi2OK);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2OK);
    assert_eq!(h.time(), 3.5);
    assert_eq!(h.step(0.0, 0.1), fmi2Error);
    let h = Host::new();
    assert_eq!(
        // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
        unsafe { fmi2SetupExperiment(h.c, 0, 0.0, 3.5, 0, 0.0) },
        fmi2OK
    );
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2EnterInitializationMode(h.c) }, fmi2OK);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2OK);
    assert_eq!(h.step(3.5, 0.1), fmi2OK);
}

#[test]
fn exit_initialization_refuses_bad_parameters_naming_them() {
    let h = Host::new();
    assert_eq!(h.setup(None), fmi2OK);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2EnterInitializationMode(h.c) }, fmi2OK);
    assert_eq!(h.set_real(demo::M, -1.0), fmi2OK);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2Error);
    h.assert_error_logged("fmi2ExitInitializationMode: 'm' = -1 must be positive");
    assert_eq!(
        h.step(0.0, 0.1),
        fmi2Error,
        "an instance that failed to initialise cannot step"
    );
}

#[test]
fn calculated_values_are_consistent_in_initialization_mode() {
    let h = Host::new();
    assert_eq!(h.setup(None), fmi2OK);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2EnterInitializationMode(h.c) }, fmi2OK);
    assert_eq!(h.set_real(demo::X0, 2.5), fmi2OK);
    assert_eq!(h.set_real(demo::K, 9.0), fmi2OK);
    assert_eq!(h.real(demo::X), 2.5);
    assert_eq!(h.real(demo::OMEGA0), 3.0);
    assert_eq!(h.real(demo::A), -22.5);
    assert_eq!(h.set_real(demo::F, 2.5), fmi2OK);
    assert_eq!(h.real(demo::A), -20.0, "a follows F directly");
}

#[test]
fn reset_returns_to_start_values() {
    let h = Host::new();
    h.init();
    assert_eq!(h.set_real(demo::C, 2.0), fmi2OK);
    assert_eq!(h.set_real(demo::F, 3.0), fmi2OK);
    for k in 0..10 {
        assert_eq!(h.step(k as f64 * 0.1, 0.1), fmi2OK);
    }
    let first_run = h.outputs();
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    // Instantiated again: values not readable, start values back after init.
    let mut x = 0.0;
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2GetReal(h.c, &demo::C, 1, &mut x) }, fmi2Error);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2Reset(h.c) }, fmi2OK);
    h.init();
    assert_eq!(h.real(demo::C), 0.5);
    assert_eq!(h.real(demo::F), 0.0);
    assert_eq!(h.int(demo::STEPS), 0);
    assert_eq!(h.time(), 0.0);
    assert_eq!(h.set_real(demo::C, 2.0), fmi2OK);
    assert_eq!(h.set_real(demo::F, 3.0), fmi2OK);
    for k in 0..10 {
        assert_eq!(h.step(k as f64 * 0.1, 0.1), fmi2OK);
    }
    assert_eq!(
        h.outputs(),
        first_run,
        "the run after reset repeats the first one"
    );
}

#[test]
fn unsupported_functions_refuse_naming_themselves() {
    let h = Host::new();
    h.init();
    let vr = 0u32;
    let order = 1;
    let mut x = 0.0;
    let mut b = 0;
    let mut ev = fmi2EventInfo {
        newDiscreteStatesNeeded: 0,
        terminateSimulation: 0,
        nominalsOfContinuousStatesChanged: 0,
        valuesOfContinuousStatesChanged: 0,
        nextEventTimeDefined: 0,
        nextEventTime: 0.0,
    };
    let (xp, bp, evp): (*mut f64, *mut i32, *mut fmi2EventInfo) = (&mut x, &mut b, &mut ev);
    type Call = Box<dyn Fn() -> fmi2Status>;
    let c = h.c;
    // Each call: a live instance of this test and local variables for the
    // pointers; the layer refuses the functions without reading them.
    let calls: Vec<(&str, Call)> = {
        vec![
            (
                "fmi2GetDirectionalDerivative",
                Box::new(move || {
                    // SAFETY: see above.
                    unsafe { fmi2GetDirectionalDerivative(c, &vr, 1, &vr, 1, xp, xp) }
                }),
            ),
            (
                "fmi2EnterEventMode",
                Box::new(move || {
                    // SAFETY: see above.
                    unsafe { fmi2EnterEventMode(c) }
                }),
            ),
            (
                "fmi2NewDiscreteStates",
                Box::new(move || {
                    // SAFETY: see above.
                    unsafe { fmi2NewDiscreteStates(c, evp) }
                }),
            ),
            (
                "fmi2EnterContinuousTimeMode",
                Box::new(move || {
                    // SAFETY: see above.
                    unsafe { fmi2EnterContinuousTimeMode(c) }
                }),
            ),
            (
                "fmi2CompletedIntegratorStep",
                Box::new(move || {
                    // SAFETY: see above.
                    unsafe { fmi2CompletedIntegratorStep(c, 0, bp, bp) }
                }),
            ),
            (
                "fmi2SetTime",
                Box::new(move || {
                    // SAFETY: see above.
                    unsafe { fmi2SetTime(c, 1.0) }
                }),
            ),
            (
                "fmi2SetContinuousStates",
                Box::new(move || {
                    // SAFETY: see above.
                    unsafe { fmi2SetContinuousStates(c, xp, 1) }
                }),
            ),
            (
                "fmi2GetDerivatives",
                Box::new(move || {
                    // SAFETY: see above.
                    unsafe { fmi2GetDerivatives(c, xp, 1) }
                }),
            ),
            (
                "fmi2GetEventIndicators",
                Box::new(move || {
                    // SAFETY: see above.
                    unsafe { fmi2GetEventIndicators(c, xp, 1) }
                }),
            ),
            (
                "fmi2GetContinuousStates",
                Box::new(move || {
                    // SAFETY: see above.
                    unsafe { fmi2GetContinuousStates(c, xp, 1) }
                }),
            ),
            (
                "fmi2GetNominalsOfContinuousStates",
                Box::new(move || {
                    // SAFETY: see above.
                    unsafe { fmi2GetNominalsOfContinuousStates(c, xp, 1) }
                }),
            ),
            (
                "fmi2SetRealInputDerivatives",
                Box::new(move || {
                    // SAFETY: see above.
                    unsafe { fmi2SetRealInputDerivatives(c, &vr, 1, &order, xp) }
                }),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                Box::new(move || {
                    // SAFETY: see above.
                    unsafe { fmi2GetRealOutputDerivatives(c, &vr, 1, &order, xp) }
                }),
            ),
            (
                "fmi2CancelStep",
                Box::new(move || {
                    // SAFETY: see above.
                    unsafe { fmi2CancelStep(c) }
                }),
            ),
        ]
    };
    for (name, call) in calls {
        h.clear_log();
        assert_eq!(call(), fmi2Error, "{name}");
        h.assert_error_logged(&format!("{name}: not supported"));
    }
}

#[test]
fn status_queries() {
    let h = Host::new();
    h.init();
    assert_eq!(h.step(0.0, 0.25), fmi2OK);
    let mut t = 0.0;
    let mut b = 7;
    let mut i = 7;
    let mut s: fmi2String = std::ptr::null();
    let mut st = 0;
    assert_eq!(
        // SAFETY: a live instance; the out-parameters are locals (or NULL, refused).
        unsafe { fmi2GetRealStatus(h.c, fmi2LastSuccessfulTime, &mut t) },
        fmi2OK
    );
    assert_eq!(t, 0.25);
    assert_eq!(
        // SAFETY: a live instance; the out-parameters are locals (or NULL, refused).
        unsafe { fmi2GetBooleanStatus(h.c, fmi2Terminated, &mut b) },
        fmi2OK
    );
    assert_eq!(b, fmi2False);
    assert_eq!(
        // SAFETY: a live instance; the out-parameters are locals (or NULL, refused).
        unsafe { fmi2GetStatus(h.c, fmi2DoStepStatus, &mut st) },
        fmi2Discard
    );
    assert_eq!(
        // SAFETY: a live instance; the out-parameters are locals (or NULL, refused).
        unsafe { fmi2GetIntegerStatus(h.c, fmi2DoStepStatus, &mut i) },
        fmi2Discard
    );
    assert_eq!(
        // SAFETY: a live instance; the out-parameters are locals (or NULL, refused).
        unsafe { fmi2GetStringStatus(h.c, fmi2PendingStatus, &mut s) },
        fmi2Discard
    );
    assert_eq!(
        // SAFETY: a live instance; the out-parameters are locals (or NULL, refused).
        unsafe { fmi2GetRealStatus(h.c, fmi2Terminated, &mut t) },
        fmi2Discard
    );
    // Discard does not break the instance.
    assert_eq!(h.step(0.25, 0.25), fmi2OK);
    assert_eq!(
        // SAFETY: a live instance; the out-parameters are locals (or NULL, refused).
        unsafe { fmi2GetRealStatus(h.c, fmi2LastSuccessfulTime, std::ptr::null_mut()) },
        fmi2Error
    );
    h.assert_error_logged("fmi2GetRealStatus: value is NULL");
    let h = Host::new();
    h.init();
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2GetBooleanStatus(h.c, 42, &mut b) }, fmi2Error);
    h.assert_error_logged("42 is not an fmi2StatusKind");
}

#[test]
fn direct_feedthrough_outputs_follow_inputs_at_a_communication_point() {
    let h = Host::new();
    h.init();
    assert_eq!(h.step(0.0, 0.1), fmi2OK);
    let (x, v) = (h.real(demo::X), h.real(demo::V));
    assert_eq!(h.set_real(demo::F, 2.0), fmi2OK);
    assert_eq!(
        h.real(demo::A),
        2.0 - 0.5 * v - 4.0 * x,
        "a uses the F just set"
    );
    assert_eq!(
        (h.real(demo::X), h.real(demo::V)),
        (x, v),
        "the state did not move"
    );
    assert_eq!(h.set_bool(demo::BRAKE, true), fmi2OK);
    assert_eq!(h.real(demo::A), 2.0 - 10.5 * v - 4.0 * x);
    assert_eq!(h.step(0.1, 0.1), fmi2OK);
}
