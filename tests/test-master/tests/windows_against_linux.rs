//! The win64 DLLs of the packaged FMUs, run by the Windows build of the
//! test master under Wine, against the linux64 libraries run by the same
//! master built for Linux: scenario S1 (plant and controller), the plant
//! accuracy run, a refused parameter reported through the logger, and a
//! panic contained in the DLL.
//!
//! Needs `cargo xtask fmu`, `cargo xtask fmu --demo` and the Windows master
//! (`cargo xtask cross win64 build --release -p fmu-test-master`); scripts/test.sh
//! builds both.

mod support;

use support::{
    both, differences, extracted, reference_inputs, table, Arg, CONTROLLER, DEMO, PLANT,
};

/// Plant outputs, commands and references: |windows - linux| <= TOL *
/// max(1, |linux|). The two C runtimes' libm (glibc; Wine's ucrtbase)
/// differ by one ulp in sin, cos, exp, ln and atan2 for a few per cent of
/// the arguments, nothing else differs.
const TOL: f64 = 1e-9;
/// The controller's estimates (`*_est`): the unscented Kalman filter
/// amplifies those one-ulp differences most in the platform velocity
/// v_x_p_est (measured: 4e-9 m/s, in its first 0.3 s).
const TOL_ESTIMATES: f64 = 1e-8;

#[test]
fn s1_closed_loop_under_wine_matches_linux() {
    let (plant, controller) = (extracted(PLANT), extracted(CONTROLLER));
    let args = [
        Arg::Text("s1"),
        Arg::Path(&plant),
        Arg::Path(&controller),
        Arg::Text("90"),
    ];
    let (linux, windows) = both(&args);
    let (linux, windows) = (table(&linux), table(&windows));
    assert_eq!(linux.rows.len(), 9000);

    // It is scenario S1: the platform tilts towards 5 deg (4.62 deg at 80 s).
    let delta_p = linux.column("plant.delta_p").unwrap();
    let at_80 = delta_p[8000].to_degrees();
    assert!((at_80 - 4.62).abs() < 0.05, "delta_p(80 s) = {at_80} deg");

    let diffs = differences(&linux, &windows);
    support::report(
        "windows_s1.txt",
        &support::describe(&diffs, "S1 closed loop, Wine against Linux"),
    );
    for d in &diffs {
        let tol = if d.column.ends_with("_est") {
            TOL_ESTIMATES
        } else {
            TOL
        };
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
fn plant_accuracy_run_under_wine_matches_linux() {
    let plant = extracted(PLANT);
    let inputs = reference_inputs();
    let args = [Arg::Text("accuracy"), Arg::Path(&plant), Arg::Path(&inputs)];
    let (linux, windows) = both(&args);
    let (linux, windows) = (table(&linux), table(&windows));

    // It is the accuracy run: the positions follow the SciPy reference.
    let reference = table(&std::fs::read_to_string(&inputs).unwrap());
    assert_eq!(linux.rows.len(), reference.rows.len());
    for name in ["s", "l1", "l2", "x_p", "z_p", "delta_p"] {
        let (fmu, refr) = (linux.column(name).unwrap(), reference.column(name).unwrap());
        let worst = fmu
            .iter()
            .zip(&refr)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-6, "{name} is {worst:e} from the reference");
    }

    let diffs = differences(&linux, &windows);
    support::report(
        "windows_plant_accuracy.txt",
        &support::describe(&diffs, "plant accuracy run, Wine against Linux"),
    );
    for d in &diffs {
        assert!(
            d.largest <= TOL,
            "{}: differs by {:.2e} at t = {} s",
            d.column,
            d.largest,
            d.at_time
        );
    }
}

/// The variadic logger works on Windows: a refused parameter produces an
/// error message naming it, passed as `"%s"` and one argument, with the
/// same text on both platforms.
#[test]
fn refused_parameters_are_logged_under_wine() {
    for (id, name) in [(PLANT, "m_p"), (CONTROLLER, "R_LQR[1]")] {
        let dir = extracted(id);
        let args = [
            Arg::Text("refuse"),
            Arg::Path(&dir),
            Arg::Text(name),
            Arg::Text("-1"),
        ];
        let (linux, windows) = both(&args);
        assert_eq!(windows, linux, "{id}: the logs differ");
        assert!(
            windows.lines().any(|l| l == "exit\t3"),
            "{id}: {name} = -1 not refused with fmi2Error:\n{windows}"
        );
        let quoted = format!("'{name}'");
        assert!(
            windows
                .lines()
                .any(|l| l.starts_with("log\t3\tlogStatusError\ttrue\t") && l.contains(&quoted)),
            "{id}: no error message naming {quoted} (format \"%s\"):\n{windows}"
        );
    }
}

/// A panic in the model unwinds inside the DLL (through the MinGW-w64
/// runtime zig links) to the export layer, which reports fmi2Error; the
/// master survives and a new instance steps. The demo FMU panics on
/// F = 4242 (its test hook).
#[test]
fn panics_are_contained_in_the_dll_under_wine() {
    let dir = extracted(DEMO);
    let args = [
        Arg::Text("step"),
        Arg::Path(&dir),
        Arg::Text("F"),
        Arg::Text("4242"),
    ];
    let (linux, windows) = both(&args);
    assert_eq!(windows, linux, "the two platforms report differently");
    let lines: Vec<&str> = windows.lines().collect();
    assert!(
        lines.contains(&"step\t3"),
        "the step was not refused:\n{windows}"
    );
    assert!(
        lines
            .iter()
            .any(|l| l.starts_with("log\t3\t") && l.contains("internal error (panic)")),
        "no panic reported:\n{windows}"
    );
    assert_eq!(lines.last(), Some(&"next instance\t0"), "{windows}");
}
