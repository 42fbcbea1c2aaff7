//! `cargo-zigbuild`: cargo with zig as the C toolchain and linker, which
//! links against an old glibc and cross-links Windows DLLs.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Searched after PATH: where scripts/setup.sh installs cargo-zigbuild and
/// zig (the `ziglang` package).
const VENV_BIN: &str = ".venv/bin";

const EXE: &str = "cargo-zigbuild";

const ZIG_CACHE: &str = "ZIG_GLOBAL_CACHE_DIR";

/// PATH with the project's venv in front, so that cargo-zigbuild also
/// finds zig there (`python3 -m ziglang`).
fn search_path(root: &Path) -> OsString {
    let venv = root.join(VENV_BIN);
    let rest = std::env::var_os("PATH").unwrap_or_default();
    let dirs = venv
        .is_dir()
        .then_some(venv)
        .into_iter()
        .chain(std::env::split_paths(&rest));
    std::env::join_paths(dirs).unwrap_or(rest)
}

fn find(path: &OsString) -> Option<PathBuf> {
    std::env::split_paths(path)
        .map(|d| d.join(format!("{EXE}{}", std::env::consts::EXE_SUFFIX)))
        .find(|p| p.is_file())
}

/// Whether cargo-zigbuild is installed (on PATH or in the venv).
pub fn available(root: &Path) -> bool {
    find(&search_path(root)).is_some()
}

/// `cargo-zigbuild <subcommand>` (e.g. `rustc`, `build`) ready to run.
/// zig keeps the C runtimes it compiles for each target (glibc stubs,
/// MinGW-w64) in `<target>/zig-cache`, next to cargo's own artifacts,
/// unless ZIG_GLOBAL_CACHE_DIR says otherwise.
pub fn command(root: &Path, target: &Path, subcommand: &str) -> Result<Command, String> {
    let path = search_path(root);
    let exe = find(&path).ok_or_else(|| {
        format!("{EXE} not found on PATH or in {VENV_BIN}: run scripts/setup.sh (or pip install ziglang cargo-zigbuild)")
    })?;
    let mut cmd = Command::new(exe);
    cmd.env("PATH", path).arg(subcommand);
    if std::env::var_os(ZIG_CACHE).is_none() {
        cmd.env(ZIG_CACHE, target.join("zig-cache"));
    }
    Ok(cmd)
}
