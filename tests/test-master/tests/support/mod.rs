//! What the platform tests need: the packaged FMUs extracted, the native
//! master (this crate's binary), the Windows master run under Wine next to
//! the `bcryptprimitives.dll` stub, and the aarch64 master under qemu
//! ([`qemu`]). Each test binary uses part of it.
#![allow(dead_code)]

pub mod qemu;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::{Mutex, OnceLock};
use std::time::SystemTime;

use fmu_test_master::table::Table;

pub const PLANT: &str = "CableRobotPlant";
pub const CONTROLLER: &str = "CableRobotController";
/// The export layer's reference FMU (`cargo xtask fmu --demo`).
pub const DEMO: &str = "DemoOscillator";

/// The Windows build of this master, relative to the target directory.
const WINDOWS_EXE: &str = "x86_64-pc-windows-gnu/release/fmu-test-master.exe";
const BUILD_WINDOWS: &str = "cargo xtask cross win64 build --release -p fmu-test-master";

pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn scratch() -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("windows-against-linux")
}

fn target_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .expect("CARGO_TARGET_TMPDIR is <target>/tmp")
        .to_owned()
}

pub fn reference_inputs() -> PathBuf {
    root().join("tests/reference/data/plant_accuracy.csv")
}

/// `target/fmu/<id>.fmu` extracted (once per test process).
pub fn extracted(id: &str) -> PathBuf {
    static DIRS: Mutex<BTreeMap<String, PathBuf>> = Mutex::new(BTreeMap::new());
    let mut dirs = DIRS.lock().unwrap_or_else(|e| e.into_inner());
    dirs.entry(id.to_owned())
        .or_insert_with(|| extract(id))
        .clone()
}

fn extract(id: &str) -> PathBuf {
    let fmu = root().join("target/fmu").join(format!("{id}.fmu"));
    let file = std::fs::File::open(&fmu)
        .unwrap_or_else(|e| panic!("{}: {e} (build it with `cargo xtask fmu`)", fmu.display()));
    let dir = scratch().join(id);
    let _ = std::fs::remove_dir_all(&dir);
    zip::ZipArchive::new(file)
        .and_then(|mut z| z.extract(&dir))
        .unwrap_or_else(|e| panic!("cannot extract {}: {e}", fmu.display()));
    dir
}

fn checked(what: &str, out: Output) -> String {
    assert!(
        out.status.success(),
        "{what} failed ({}):\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("UTF-8 output")
}

/// The master built for this machine.
pub fn native(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_fmu-test-master"))
        .args(args)
        .output()
        .expect("run the native master");
    checked(&format!("native master {args:?}"), out)
}

/// Wine, its prefix (kept in the target directory) and the directory with
/// the Windows master and the stub DLL.
struct Wine {
    program: PathBuf,
    prefix: PathBuf,
    exe: PathBuf,
}

fn wine() -> &'static Wine {
    static WINE: OnceLock<Wine> = OnceLock::new();
    WINE.get_or_init(|| {
        let built = target_dir().join(WINDOWS_EXE);
        assert!(
            built.is_file(),
            "{} is missing: build it with `{BUILD_WINDOWS}`",
            built.display()
        );
        assert!(
            modified(&built) >= newest_source(),
            "{} is older than the master's sources: rebuild it with `{BUILD_WINDOWS}`",
            built.display()
        );
        let dir = scratch().join("windows");
        std::fs::create_dir_all(&dir).unwrap();
        let exe = dir.join("fmu-test-master.exe");
        std::fs::copy(&built, &exe).unwrap();
        build_stub(&dir);
        let w = Wine {
            program: find_wine(),
            prefix: target_dir().join("wine-prefix"),
            exe,
        };
        // Creates the prefix on first use, before the tests run in parallel.
        let version = w.run(&["version", &windows_path(&extracted(PLANT))]);
        assert_eq!(version.trim(), "2.0");
        w
    })
}

fn modified(p: &Path) -> SystemTime {
    std::fs::metadata(p).and_then(|m| m.modified()).unwrap()
}

fn newest_source() -> SystemTime {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    std::fs::read_dir(src)
        .unwrap()
        .map(|e| modified(&e.unwrap().path()))
        .max()
        .unwrap()
}

fn find_wine() -> PathBuf {
    if let Some(w) = std::env::var_os("WINE") {
        return w.into();
    }
    let path = std::env::var_os("PATH").unwrap_or_default();
    for name in ["wine64", "wine"] {
        if let Some(p) = std::env::split_paths(&path)
            .map(|d| d.join(name))
            .find(|p| p.is_file())
        {
            return p;
        }
    }
    let debian = PathBuf::from("/usr/lib/wine/wine64");
    assert!(
        debian.is_file(),
        "Wine not found (wine64 or wine on PATH, or WINE=...): run scripts/setup.sh"
    );
    debian
}

/// Wine 8 lacks bcryptprimitives.dll (see wine/bcryptprimitives.c); the
/// stub is compiled with zig (the project venv's, or `zig` on PATH), which
/// shares the MinGW-w64 runtime it built for `cargo xtask` in
/// `<target>/zig-cache`.
fn build_stub(dir: &Path) {
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("wine/bcryptprimitives.c");
    let venv_python = root().join(".venv/bin/python");
    let mut cmd = if venv_python.is_file() {
        let mut c = Command::new(venv_python);
        c.args(["-m", "ziglang"]);
        c
    } else {
        Command::new("zig")
    };
    if std::env::var_os("ZIG_GLOBAL_CACHE_DIR").is_none() {
        cmd.env("ZIG_GLOBAL_CACHE_DIR", target_dir().join("zig-cache"));
    }
    cmd.args(["cc", "-target", "x86_64-windows-gnu", "-shared", "-o"])
        .arg(dir.join("bcryptprimitives.dll"))
        .arg(&source)
        .arg("-ladvapi32");
    let out = cmd
        .output()
        .expect("run zig (scripts/setup.sh installs it into .venv)");
    checked("zig cc of the bcryptprimitives stub", out);
}

/// A Linux path as the Windows master sees it (Wine maps Z: to /).
pub fn windows_path(p: &Path) -> String {
    let abs = std::fs::canonicalize(p).unwrap();
    format!("Z:{}", abs.display())
}

impl Wine {
    fn run(&self, args: &[&str]) -> String {
        let out = Command::new(&self.program)
            .arg(&self.exe)
            .args(args)
            .env("WINEPREFIX", &self.prefix)
            .env("WINEARCH", "win64")
            .env("WINEDEBUG", "-all")
            // No Mono or Gecko installation prompts when the prefix is made.
            .env("WINEDLLOVERRIDES", "mscoree,mshtml=")
            .output()
            .expect("run wine");
        checked(&format!("Windows master under Wine {args:?}"), out)
    }
}

/// The Windows master under Wine; path arguments given as Linux paths.
pub fn windows(args: &[Arg]) -> String {
    let w = wine();
    let args: Vec<String> = args
        .iter()
        .map(|a| match a {
            Arg::Text(s) => (*s).to_owned(),
            Arg::Path(p) => windows_path(p),
        })
        .collect();
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    w.run(&refs)
}

pub enum Arg<'a> {
    Text(&'a str),
    Path(&'a Path),
}

/// Runs the same master arguments natively and under Wine.
pub fn both(args: &[Arg]) -> (String, String) {
    let native_args: Vec<String> = args
        .iter()
        .map(|a| match a {
            Arg::Text(s) => (*s).to_owned(),
            Arg::Path(p) => p.display().to_string(),
        })
        .collect();
    let refs: Vec<&str> = native_args.iter().map(String::as_str).collect();
    (native(&refs), windows(args))
}

pub fn table(text: &str) -> Table {
    Table::parse(text).expect("a result table")
}

/// The largest difference of each column, relative to max(1, |linux|).
pub struct ColumnDifference {
    pub column: String,
    pub largest: f64,
    pub at_time: f64,
}

pub fn differences(linux: &Table, windows: &Table) -> Vec<ColumnDifference> {
    assert_eq!(
        linux.columns, windows.columns,
        "the two runs have other columns"
    );
    assert_eq!(
        linux.rows.len(),
        windows.rows.len(),
        "the two runs have other lengths"
    );
    let mut out: Vec<ColumnDifference> = linux
        .columns
        .iter()
        .enumerate()
        .map(|(j, name)| {
            let (mut largest, mut at_time) = (0.0_f64, 0.0);
            for (a, b) in linux.rows.iter().zip(&windows.rows) {
                assert!(a[j].is_finite() && b[j].is_finite(), "{name} is not finite");
                let d = (a[j] - b[j]).abs() / a[j].abs().max(1.0);
                if d > largest {
                    (largest, at_time) = (d, a[0]);
                }
            }
            ColumnDifference {
                column: name.clone(),
                largest,
                at_time,
            }
        })
        .collect();
    out.sort_by(|a, b| b.largest.total_cmp(&a.largest));
    out
}

/// Writes `target/test-reports/<name>` and prints it.
pub fn report(name: &str, text: &str) {
    let dir = root().join("target/test-reports");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(name), text).unwrap();
    println!("{text}");
}

pub fn describe(diffs: &[ColumnDifference], title: &str) -> String {
    let identical = diffs.iter().filter(|d| d.largest == 0.0).count();
    let mut s = format!(
        "{title}: largest difference / max(1, |reference|) per column ({identical} of {} columns bit-identical)\n",
        diffs.len()
    );
    for d in diffs.iter().take(12) {
        s.push_str(&format!(
            "  {:<28} {:.2e} at t = {:.2} s\n",
            d.column, d.largest, d.at_time
        ));
    }
    s
}
