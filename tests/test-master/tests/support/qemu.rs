//! The aarch64 build of the master under qemu-user, against the
//! aarch64-linux libraries of the FMUs.
//!
//! FMI 2.0 names no folder for aarch64, so the FMI 2.0 archives do not
//! carry these libraries; `cargo xtask fmu` leaves them in
//! `target/fmu/binaries/aarch64-linux/`, and the test lays them next to
//! the archive's modelDescription.xml as an FMI 3.0 FMU holds them.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::Command;
use std::sync::{Mutex, OnceLock};

use super::{checked, extracted, modified, newest_source, root, scratch, target_dir, Arg};

/// The aarch64 build of this master, relative to the target directory.
const AARCH64_EXE: &str = "aarch64-unknown-linux-gnu/release/fmu-test-master";
const BUILD_AARCH64: &str = "cargo xtask cross aarch64-linux build --release -p fmu-test-master";
/// Debian's aarch64 glibc (package libc6-arm64-cross), where qemu finds
/// the dynamic loader and libc; QEMU_LD_PREFIX overrides it.
const DEBIAN_SYSROOT: &str = "/usr/aarch64-linux-gnu";

struct Qemu {
    program: PathBuf,
    sysroot: PathBuf,
    exe: PathBuf,
}

fn find_on_path(names: &[&str]) -> Option<PathBuf> {
    let path = std::env::var_os("PATH").unwrap_or_default();
    names.iter().find_map(|n| {
        std::env::split_paths(&path)
            .map(|d| d.join(n))
            .find(|p| p.is_file())
    })
}

fn qemu() -> &'static Qemu {
    static QEMU: OnceLock<Qemu> = OnceLock::new();
    QEMU.get_or_init(|| {
        let exe = target_dir().join(AARCH64_EXE);
        assert!(
            exe.is_file(),
            "{} is missing: build it with `{BUILD_AARCH64}`",
            exe.display()
        );
        assert!(
            modified(&exe) >= newest_source(),
            "{} is older than the master's sources: rebuild it with `{BUILD_AARCH64}`",
            exe.display()
        );
        let program = std::env::var_os("QEMU_AARCH64")
            .map(PathBuf::from)
            .or_else(|| find_on_path(&["qemu-aarch64", "qemu-aarch64-static"]))
            .expect("qemu-aarch64 not found (Debian's qemu-user): run scripts/setup.sh");
        let sysroot = std::env::var_os("QEMU_LD_PREFIX")
            .map(PathBuf::from)
            .unwrap_or_else(|| PathBuf::from(DEBIAN_SYSROOT));
        assert!(
            sysroot.join("lib/ld-linux-aarch64.so.1").is_file(),
            "no aarch64 glibc in {} (Debian's libc6-arm64-cross): run scripts/setup.sh",
            sysroot.display()
        );
        Qemu {
            program,
            sysroot,
            exe,
        }
    })
}

/// The FMU `id` laid out for the aarch64 master: its modelDescription.xml
/// and `binaries/aarch64-linux/<id>.so` (once per test process: a library
/// rewritten while another test's master has it mapped would crash that
/// master).
pub fn aarch64_fmu(id: &str) -> PathBuf {
    static DIRS: Mutex<BTreeMap<String, PathBuf>> = Mutex::new(BTreeMap::new());
    let mut dirs = DIRS.lock().unwrap_or_else(|e| e.into_inner());
    dirs.entry(id.to_owned())
        .or_insert_with(|| lay_out(id))
        .clone()
}

fn lay_out(id: &str) -> PathBuf {
    let lib = root()
        .join("target/fmu/binaries/aarch64-linux")
        .join(format!("{id}.so"));
    assert!(
        lib.is_file(),
        "{} is missing (build it with `cargo xtask fmu`)",
        lib.display()
    );
    let dir = scratch().join("aarch64").join(id);
    let _ = std::fs::remove_dir_all(&dir);
    let bin = dir.join("binaries/aarch64-linux");
    std::fs::create_dir_all(&bin).unwrap();
    std::fs::copy(
        extracted(id).join("modelDescription.xml"),
        dir.join("modelDescription.xml"),
    )
    .unwrap();
    std::fs::copy(&lib, bin.join(format!("{id}.so"))).unwrap();
    dir
}

fn run(q: &Qemu, args: &[String]) -> String {
    let out = Command::new(&q.program)
        .arg("-L")
        .arg(&q.sysroot)
        .arg(&q.exe)
        .args(args)
        .output()
        .expect("run qemu-aarch64");
    checked(&format!("aarch64 master under qemu {args:?}"), out)
}

/// The aarch64 master under qemu; `Arg::Path` arguments are FMU
/// directories laid out by [`aarch64_fmu`] or other files, as given.
pub fn aarch64(args: &[Arg]) -> String {
    let args: Vec<String> = args
        .iter()
        .map(|a| match a {
            Arg::Text(s) => (*s).to_owned(),
            Arg::Path(p) => p.display().to_string(),
        })
        .collect();
    run(qemu(), &args)
}

/// `2.36` of `GNU C Library (...) stable release version 2.36.` in a libc.
fn glibc_release(libc: &std::path::Path) -> Option<String> {
    let bytes = std::fs::read(libc).ok()?;
    let key = b"release version ";
    let at = bytes.windows(key.len()).position(|w| w == key)? + key.len();
    let version: Vec<u8> = bytes[at..]
        .iter()
        .take_while(|b| b.is_ascii_digit() || **b == b'.')
        .copied()
        .collect();
    Some(
        String::from_utf8_lossy(&version)
            .trim_end_matches('.')
            .to_owned(),
    )
}

/// The glibc releases of this process (x86_64) and of the aarch64 sysroot.
/// Since glibc 2.28 the `exp`, `log`, `pow`, `sin` and `cos` of every
/// architecture are the same C code, so one release computes the same
/// bits on both: the runs must then agree exactly.
pub fn glibc_releases() -> (Option<String>, Option<String>) {
    let maps = std::fs::read_to_string("/proc/self/maps").unwrap_or_default();
    let native = maps
        .lines()
        .filter_map(|l| l.split_whitespace().nth(5))
        .find(|p| p.ends_with("/libc.so.6"))
        .and_then(|p| glibc_release(std::path::Path::new(p)));
    let arm = glibc_release(&qemu().sysroot.join("lib/libc.so.6"));
    (native, arm)
}
