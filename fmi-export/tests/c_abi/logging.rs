//! What reaches the host's logger, and when.

use std::ffi::CString;

use crate::host::*;

const CATEGORIES: &[&str] = &[
    "logStatusWarning",
    "logStatusDiscard",
    "logStatusError",
    "logStatusFatal",
    "logCalls",
    "logAll",
];

#[test]
fn messages_are_passed_as_data_with_our_own_name_copy() {
    let h = Host::named("name with %s and %n");
    h.init();
    assert_eq!(h.set_real(999, 1.0), fmi2Error);
    let logs = h.logs();
    assert!(!logs.is_empty());
    for r in &logs {
        assert_eq!(r.format, "%s", "format string");
        assert_eq!(r.instance, "name with %s and %n");
        assert_ne!(
            r.instance_ptr,
            h.name.as_ptr() as usize,
            "the instance name must be the FMU's own copy"
        );
        let cat = r.category.as_deref().expect("category is never NULL");
        assert!(CATEGORIES.contains(&cat), "undeclared category {cat}");
    }
    assert_eq!(
        logs.last().unwrap().category.as_deref(),
        Some("logStatusError")
    );
}

#[test]
fn the_name_copy_outlives_the_hosts_string() {
    let name = CString::new("short-lived").unwrap();
    let h = Host::with(Options {
        name: Some(name.to_str().unwrap()),
        ..Options::default()
    });
    drop(name);
    h.init();
    assert_eq!(h.step(0.0, -1.0), fmi2Error);
    assert_eq!(h.logs().last().unwrap().instance, "short-lived");
}

#[test]
fn logging_off_passes_warnings_and_errors_only() {
    let h = Host::new(); // loggingOn = false
    h.init();
    assert_eq!(h.step(0.0, 0.1), fmi2OK);
    assert!(
        h.logs().is_empty(),
        "no debug messages with logging off: {}",
        h.log_text()
    );
    assert_eq!(h.set_real(demo::F, 111.0), fmi2OK);
    assert_eq!(h.step(0.1, 0.1), fmi2Warning);
    assert!(!h.logs().is_empty(), "warnings always go through");
    assert!(h.logs().iter().all(|r| r.status == fmi2Warning as i32));
    h.clear_log();
    assert_eq!(h.step(0.0, 0.1), fmi2Error);
    assert_eq!(h.logs().len(), 1, "errors always go through");
}

#[test]
fn logging_on_enables_every_category() {
    let h = Host::with(Options {
        logging_on: true,
        ..Options::default()
    });
    h.init();
    assert_eq!(h.step(0.0, 0.1), fmi2OK);
    let calls: Vec<_> = h
        .logs()
        .into_iter()
        .filter(|r| r.category.as_deref() == Some("logCalls"))
        .collect();
    assert!(
        calls
            .iter()
            .any(|r| r.message == "fmi2DoStep(t = 0, h = 0.1)"),
        "{}",
        h.log_text()
    );
    assert!(calls
        .iter()
        .any(|r| r.message == "fmi2ExitInitializationMode"));
    assert!(calls.iter().all(|r| r.status == fmi2OK as i32));
}

fn set_debug(h: &Host, on: bool, cats: &[&str]) -> fmi2Status {
    let owned: Vec<CString> = cats.iter().map(|c| CString::new(*c).unwrap()).collect();
    let ptrs: Vec<fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
    // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
    unsafe { fmi2SetDebugLogging(h.c, i32::from(on), ptrs.len(), ptrs.as_ptr()) }
}

#[test]
fn set_debug_logging_selects_categories() {
    let h = Host::new();
    assert_eq!(set_debug(&h, true, &["logCalls"]), fmi2OK);
    h.init();
    assert!(h
        .logs()
        .iter()
        .any(|r| r.category.as_deref() == Some("logCalls")));
    assert_eq!(set_debug(&h, false, &[]), fmi2OK);
    h.clear_log();
    assert_eq!(h.step(0.0, 0.1), fmi2OK);
    assert!(h.logs().is_empty());
    assert_eq!(set_debug(&h, true, &["logStatusWarning"]), fmi2OK);
    assert_eq!(h.step(0.1, 0.1), fmi2OK);
    assert!(
        h.logs().is_empty(),
        "logCalls is off again: {}",
        h.log_text()
    );
    assert_eq!(set_debug(&h, true, &["logAll"]), fmi2OK);
    assert_eq!(h.step(0.2, 0.1), fmi2OK);
    assert!(
        h.logs()
            .iter()
            .any(|r| r.category.as_deref() == Some("logCalls")),
        "logAll enables logCalls"
    );
}

#[test]
fn unknown_debug_category_refused() {
    let h = Host::new();
    assert_eq!(set_debug(&h, true, &["logNonsense"]), fmi2Error);
    h.assert_error_logged("fmi2SetDebugLogging: unknown log category 'logNonsense'");
    let h = Host::new();
    assert_eq!(
        // SAFETY: a live instance (or NULL, which the layer refuses); NULL arrays where the test wants them, refused unless empty.
        unsafe { fmi2SetDebugLogging(h.c, 1, 2, std::ptr::null()) },
        fmi2Error
    );
    h.assert_error_logged("categories is NULL");
}

#[test]
fn the_environment_pointer_identifies_the_instance() {
    let a = Host::named("a");
    let b = Host::named("b");
    a.init();
    b.init();
    assert_eq!(a.step(1.0, 0.1), fmi2Error);
    assert_eq!(b.step(2.0, 0.1), fmi2Error);
    assert!(a.logs().iter().all(|r| r.instance == "a"));
    assert!(b.logs().iter().all(|r| r.instance == "b"));
    assert_eq!((a.logs().len(), b.logs().len()), (1, 1));
}

#[test]
fn warnings_of_a_category_switched_off_by_name_are_dropped() {
    let h = Host::new();
    h.init();
    let cat = CString::new("logStatusWarning").unwrap();
    let cats = [cat.as_ptr()];
    assert_eq!(
        // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
        unsafe { fmi2SetDebugLogging(h.c, fmi2False, 1, cats.as_ptr()) },
        fmi2OK
    );
    assert_eq!(h.set_real(demo::F, 111.0), fmi2OK);
    assert_eq!(h.step(0.0, 0.1), fmi2Warning, "the status still says so");
    assert!(
        h.logs().is_empty(),
        "muted warnings logged: {}",
        h.log_text()
    );
    // Switched on again by name, the warning comes back.
    assert_eq!(
        // SAFETY: a live instance of this test; the pointers are locals of the lengths passed.
        unsafe { fmi2SetDebugLogging(h.c, fmi2True, 1, cats.as_ptr()) },
        fmi2OK
    );
    assert_eq!(h.step(0.1, 0.1), fmi2Warning);
    assert!(h.log_text().contains("F = 111"), "{}", h.log_text());
    // Errors are never muted.
    assert_eq!(
        // SAFETY: a live instance (or NULL, which the layer refuses); NULL arrays where the test wants them, refused unless empty.
        unsafe { fmi2SetDebugLogging(h.c, fmi2False, 0, std::ptr::null()) },
        fmi2OK
    );
    h.clear_log();
    assert_eq!(h.step(0.0, 0.1), fmi2Error);
    h.assert_error_logged("does not match the current time");
}
