//! fmi2SetXXX / fmi2GetXXX: legality per variable and state, value checks,
//! NULL arrays.

use crate::host::*;

#[test]
fn unknown_value_reference_refused() {
    let h = Host::new();
    h.init();
    assert_eq!(h.set_real(999, 1.0), fmi2Error);
    h.assert_error_logged(
        "fmi2SetReal: value reference 999 is not a Real variable of DemoOscillator",
    );
    let h = Host::new();
    h.init();
    let mut x = 0.0;
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2GetReal(h.c, &999, 1, &mut x) }, fmi2Error);
    h.assert_error_logged("fmi2GetReal: value reference 999 is not a Real variable");
    let h = Host::new();
    h.init();
    assert_eq!(h.set_int(4, 1), fmi2Error);
    h.assert_error_logged("value reference 4 is not a Integer variable");
}

#[test]
fn non_finite_reals_refused() {
    for (v, shown) in [
        (f64::NAN, "NaN"),
        (f64::INFINITY, "inf"),
        (f64::NEG_INFINITY, "-inf"),
    ] {
        let h = Host::new();
        h.init();
        assert_eq!(h.set_real(demo::F, v), fmi2Error);
        h.assert_error_logged(&format!(
            "fmi2SetReal: 'F' = {shown} is not a finite number"
        ));
        assert_eq!(h.real(demo::F), 0.0, "the refused value was not stored");
    }
}

#[test]
fn a_refused_element_refuses_the_whole_call() {
    let h = Host::new();
    h.init();
    let vrs = [demo::F, demo::X];
    let vals = [5.0, 1.0];
    assert_eq!(
        // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
        unsafe { fmi2SetReal(h.c, vrs.as_ptr(), 2, vals.as_ptr()) },
        fmi2Error
    );
    assert_eq!(h.real(demo::F), 0.0);
}

#[test]
fn outputs_and_calculated_parameters_cannot_be_set() {
    let h = Host::new();
    h.init();
    assert_eq!(h.set_real(demo::X, 1.0), fmi2Error);
    h.assert_error_logged("fmi2SetReal: 'x' is an output and cannot be set");
    let h = Host::new();
    assert_eq!(
        h.set_real(demo::A, 1.0),
        fmi2Error,
        "not even before initialisation"
    );
    let h = Host::new();
    assert_eq!(h.set_real(demo::OMEGA0, 1.0), fmi2Error);
    h.assert_error_logged(
        "'omega0' (calculatedParameter variable, initial calculated) cannot be set",
    );
    let h = Host::new();
    assert_eq!(h.set_bool(demo::MOVING, true), fmi2Error);
    h.assert_error_logged("fmi2SetBoolean: 'moving' is an output");
}

#[test]
fn fixed_parameters_only_before_initialisation_end() {
    let h = Host::new();
    assert_eq!(h.set_real(demo::M, 2.0), fmi2OK, "Instantiated");
    assert_eq!(h.setup(None), fmi2OK);
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2EnterInitializationMode(h.c) }, fmi2OK);
    assert_eq!(h.set_real(demo::M, 4.0), fmi2OK, "InitializationMode");
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2ExitInitializationMode(h.c) }, fmi2OK);
    assert_eq!(h.real(demo::OMEGA0), 1.0);
    assert_eq!(h.set_real(demo::M, 1.0), fmi2Error);
    h.assert_error_logged(
        "fmi2SetReal: 'm' is a fixed parameter and cannot be set after initialisation",
    );
    let h = Host::new();
    h.init();
    assert_eq!(h.set_int(demo::SEED, 1), fmi2Error);
    h.assert_error_logged("fmi2SetInteger: 'seed' is a fixed parameter");
    let h = Host::new();
    h.init();
    assert_eq!(h.set_string(demo::LABEL, "x"), fmi2Error);
    h.assert_error_logged("fmi2SetString: 'label' is a fixed parameter");
}

#[test]
fn tunable_parameters_and_inputs_after_initialisation() {
    let h = Host::new();
    h.init();
    assert_eq!(h.set_real(demo::C, 3.0), fmi2OK);
    assert_eq!(h.set_int(demo::MODE, 2), fmi2OK);
    assert_eq!(h.set_real(demo::F, 1.0), fmi2OK);
    assert_eq!(h.set_bool(demo::BRAKE, true), fmi2OK);
    assert_eq!(h.step(0.0, 0.1), fmi2OK);
    assert_eq!(
        (h.real(demo::C), h.int(demo::MODE), h.real(demo::F)),
        (3.0, 2, 1.0)
    );
}

#[test]
fn bounds_checked() {
    let h = Host::new();
    h.init();
    assert_eq!(h.set_int(demo::MODE, 3), fmi2Error);
    h.assert_error_logged(
        "fmi2SetInteger: 'mode' = 3 is not one of its choices (0 as_given, 1 doubled, 2 ignored)",
    );
    let h = Host::new();
    h.init();
    assert_eq!(h.set_int(demo::MODE, -1), fmi2Error);
    let h = Host::new();
    h.init();
    assert_eq!(h.set_real(demo::C, -0.5), fmi2Error);
    h.assert_error_logged("'c' = -0.5 is outside its range [0, -]");
    let h = Host::new();
    assert_eq!(h.set_int(demo::SUBSTEPS, 1001), fmi2Error);
    h.assert_error_logged("'substeps' = 1001 is outside its range [1, 1000]");
}

#[test]
fn any_non_zero_boolean_is_true() {
    let h = Host::new();
    h.init();
    let v = 7;
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2SetBoolean(h.c, &demo::BRAKE, 1, &v) }, fmi2OK);
    assert_eq!(h.bool(demo::BRAKE), fmi2True);
    assert_eq!(h.set_bool(demo::BRAKE, false), fmi2OK);
    assert_eq!(h.bool(demo::BRAKE), fmi2False);
}

#[test]
fn strings_round_trip() {
    let h = Host::new();
    assert_eq!(h.set_string(demo::LABEL, "osc ünï"), fmi2OK);
    h.init();
    assert_eq!(h.string(demo::LABEL), "osc ünï");
    assert_eq!(h.step(0.0, 0.1), fmi2OK);
    assert_eq!(h.string(demo::SUMMARY), "osc ünï: step 1");
    // Several at once; the pointers stay valid until the next call.
    let vrs = [demo::LABEL, demo::SUMMARY];
    let mut out: [fmi2String; 2] = [std::ptr::null(); 2];
    assert_eq!(
        // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
        unsafe { fmi2GetString(h.c, vrs.as_ptr(), 2, out.as_mut_ptr()) },
        fmi2OK
    );
    let s: Vec<String> = out
        .iter()
        .map(|p| {
            // SAFETY: fmi2GetString returned NUL-terminated strings, valid until the next call.
            unsafe { std::ffi::CStr::from_ptr(*p) }
                .to_str()
                .unwrap()
                .to_owned()
        })
        .collect();
    assert_eq!(s, ["osc ünï", "osc ünï: step 1"]);
    let p: fmi2String = std::ptr::null();
    let h = Host::new();
    assert_eq!(
        // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
        unsafe { fmi2SetString(h.c, &demo::LABEL, 1, &p) },
        fmi2Error
    );
    h.assert_error_logged("fmi2SetString: value[0] is NULL");
}

#[test]
fn null_arrays() {
    let h = Host::new();
    h.init();
    let mut x = 0.0;
    // nvr = 0: nothing to read, NULL is fine.
    assert_eq!(
        // SAFETY: a live instance; NULL arrays, refused unless empty.
        unsafe { fmi2GetReal(h.c, std::ptr::null(), 0, std::ptr::null_mut()) },
        fmi2OK
    );
    assert_eq!(
        // SAFETY: a live instance; NULL arrays, refused unless empty.
        unsafe { fmi2SetReal(h.c, std::ptr::null(), 0, std::ptr::null()) },
        fmi2OK
    );
    assert_eq!(
        // SAFETY: a live instance; NULL arrays, refused unless empty.
        unsafe { fmi2GetReal(h.c, std::ptr::null(), 1, &mut x) },
        fmi2Error
    );
    h.assert_error_logged("fmi2GetReal: vr is NULL (length 1)");
    let h = Host::new();
    h.init();
    assert_eq!(
        // SAFETY: a live instance; NULL arrays, refused unless empty.
        unsafe { fmi2GetReal(h.c, &demo::X, 1, std::ptr::null_mut()) },
        fmi2Error
    );
    h.assert_error_logged("fmi2GetReal: value is NULL");
    let h = Host::new();
    h.init();
    assert_eq!(
        // SAFETY: a live instance; NULL arrays, refused unless empty.
        unsafe { fmi2SetInteger(h.c, &demo::MODE, 1, std::ptr::null()) },
        fmi2Error
    );
    h.assert_error_logged("fmi2SetInteger: value is NULL");
    let h = Host::new();
    h.init();
    assert_eq!(
        // SAFETY: a live instance; NULL arrays, refused unless empty.
        unsafe { fmi2GetBoolean(h.c, std::ptr::null(), 2, std::ptr::null_mut()) },
        fmi2Error
    );
}

#[test]
fn wrong_type_refused() {
    let h = Host::new();
    h.init();
    // SEED is Integer 1; Real 1 is 'x', an output; Boolean 5 does not exist.
    let v = 1;
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    assert_eq!(unsafe { fmi2SetBoolean(h.c, &5, 1, &v) }, fmi2Error);
    h.assert_error_logged(
        "fmi2SetBoolean: value reference 5 is not a Boolean variable of DemoOscillator",
    );
}
