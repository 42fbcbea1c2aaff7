//! The aarch64-linux libraries of the FMUs, run by the aarch64 build of
//! the test master under qemu-user, against the x86_64 (linux64)
//! libraries run by the same master built for this machine: scenario S1
//! (plant and controller), the plant accuracy run, a refused parameter
//! reported through the logger, and a panic contained in the library.
//!
//! Needs `cargo xtask fmu`, `cargo xtask fmu --demo` and the aarch64
//! master (`cargo xtask cross aarch64-linux build --release -p
//! fmu-test-master`); scripts/test.sh builds them. qemu-user emulates the
//! instructions exactly and Rust never contracts `a * b + c` into a fused
//! multiply-add on its own, so what could differ is the C library's
//! mathematical functions. With the same glibc release on both sides (as
//! Debian's `libc6` and `libc6-arm64-cross` are) they compute the same
//! bits, and the runs must agree exactly; across releases the tolerances
//! of the Windows comparison apply.

mod support;

use support::qemu::{aarch64, aarch64_fmu, glibc_releases};
use support::{
    differences, extracted, native, reference_inputs, table, Arg, CONTROLLER, DEMO, PLANT,
};

/// |aarch64 - x86_64| <= TOL * max(1, |x86_64|) when the two glibc
/// releases differ, as for Windows: the closed loop carries one-ulp
/// differences of libm on; the filter's estimates amplify them most.
const TOL: f64 = 1e-9;
const TOL_ESTIMATES: f64 = 1e-8;

/// The tolerance of a column: none with one glibc release on both sides.
fn tolerance(column: &str) -> f64 {
    let (native, arm) = glibc_releases();
    if native.is_some() && native == arm {
        0.0
    } else if column.ends_with("_est") {
        TOL_ESTIMATES
    } else {
        TOL
    }
}

fn title(run: &str) -> String {
    let (native, arm) = glibc_releases();
    let v = |r: Option<String>| r.unwrap_or_else(|| "?".into());
    format!(
        "{run}, aarch64 under qemu (glibc {}) against x86_64 (glibc {})",
        v(arm),
        v(native)
    )
}

fn native_args(args: &[Arg]) -> Vec<String> {
    args.iter()
        .map(|a| match a {
            Arg::Text(s) => (*s).to_owned(),
            Arg::Path(p) => p.display().to_string(),
        })
        .collect()
}

fn run_native(args: &[Arg]) -> String {
    let a = native_args(args);
    native(&a.iter().map(String::as_str).collect::<Vec<_>>())
}

#[test]
fn s1_closed_loop_on_aarch64_matches_x86_64() {
    let (plant, controller) = (extracted(PLANT), extracted(CONTROLLER));
    let (plant_a, controller_a) = (aarch64_fmu(PLANT), aarch64_fmu(CONTROLLER));
    let x86 = table(&run_native(&[
        Arg::Text("s1"),
        Arg::Path(&plant),
        Arg::Path(&controller),
        Arg::Text("90"),
    ]));
    let arm = table(&aarch64(&[
        Arg::Text("s1"),
        Arg::Path(&plant_a),
        Arg::Path(&controller_a),
        Arg::Text("90"),
    ]));
    assert_eq!(arm.rows.len(), 9000);
    let delta_p = arm.column("plant.delta_p").unwrap();
    let at_80 = delta_p[8000].to_degrees();
    assert!(
        (at_80 - 4.62).abs() < 0.05,
        "delta_p(80 s) = {at_80} deg on aarch64"
    );

    let diffs = differences(&x86, &arm);
    support::report(
        "aarch64_s1.txt",
        &support::describe(&diffs, &title("S1 closed loop")),
    );
    for d in &diffs {
        let tol = tolerance(&d.column);
        assert!(
            d.largest <= tol,
            "{}: differs by {:.2e} at t = {} s (tolerance {tol:e})",
            d.column,
            d.largest,
            d.at_time
        );
    }
}

#[test]
fn plant_accuracy_run_on_aarch64_matches_x86_64() {
    let inputs = reference_inputs();
    let x86 = table(&run_native(&[
        Arg::Text("accuracy"),
        Arg::Path(&extracted(PLANT)),
        Arg::Path(&inputs),
    ]));
    let arm = table(&aarch64(&[
        Arg::Text("accuracy"),
        Arg::Path(&aarch64_fmu(PLANT)),
        Arg::Path(&inputs),
    ]));
    // It is the accuracy run: the positions follow the SciPy reference.
    let reference = table(&std::fs::read_to_string(&inputs).unwrap());
    assert_eq!(arm.rows.len(), reference.rows.len());
    for name in ["s", "l1", "l2", "x_p", "z_p", "delta_p"] {
        let (fmu, refr) = (arm.column(name).unwrap(), reference.column(name).unwrap());
        let worst = fmu
            .iter()
            .zip(&refr)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            worst < 1e-6,
            "{name} is {worst:e} from the reference on aarch64"
        );
    }
    let diffs = differences(&x86, &arm);
    support::report(
        "aarch64_plant_accuracy.txt",
        &support::describe(&diffs, &title("plant accuracy run")),
    );
    for d in &diffs {
        let tol = tolerance(&d.column);
        assert!(
            d.largest <= tol,
            "{}: differs by {:.2e} at t = {} s (tolerance {tol:e})",
            d.column,
            d.largest,
            d.at_time
        );
    }
}

/// The variadic logger on AArch64's calling convention: a refused
/// parameter arrives as the same error message as on x86_64.
#[test]
fn refused_parameters_are_logged_on_aarch64() {
    for (id, name) in [(PLANT, "m_p"), (CONTROLLER, "R_LQR[1]")] {
        let x86 = run_native(&[
            Arg::Text("refuse"),
            Arg::Path(&extracted(id)),
            Arg::Text(name),
            Arg::Text("-1"),
        ]);
        let arm = aarch64(&[
            Arg::Text("refuse"),
            Arg::Path(&aarch64_fmu(id)),
            Arg::Text(name),
            Arg::Text("-1"),
        ]);
        assert_eq!(arm, x86, "{id}: the logs differ");
        assert!(
            arm.lines().any(|l| l == "exit\t3"),
            "{id}: {name} = -1 not refused with fmi2Error:\n{arm}"
        );
        let quoted = format!("'{name}'");
        assert!(
            arm.lines()
                .any(|l| l.starts_with("log\t3\tlogStatusError\ttrue\t") && l.contains(&quoted)),
            "{id}: no error message naming {quoted}:\n{arm}"
        );
    }
}

/// A panic in the model unwinds inside the aarch64 library (zig's
/// libunwind, linked in) to the export layer, which reports fmi2Error;
/// the master survives and a new instance steps.
#[test]
fn panics_are_contained_on_aarch64() {
    let args = |dir| {
        [
            Arg::Text("step"),
            Arg::Path(dir),
            Arg::Text("F"),
            Arg::Text("4242"),
        ]
    };
    let x86_dir = extracted(DEMO);
    let arm_dir = aarch64_fmu(DEMO);
    let x86 = run_native(&args(&x86_dir));
    let arm = aarch64(&args(&arm_dir));
    assert_eq!(arm, x86, "the two platforms report differently");
    let lines: Vec<&str> = arm.lines().collect();
    assert!(
        lines.contains(&"step\t3"),
        "the step was not refused:\n{arm}"
    );
    assert!(
        lines
            .iter()
            .any(|l| l.starts_with("log\t3\t") && l.contains("internal error (panic)")),
        "no panic reported:\n{arm}"
    );
    assert_eq!(lines.last(), Some(&"next instance\t0"), "{arm}");
}
