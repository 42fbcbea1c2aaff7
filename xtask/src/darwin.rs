//! macOS libraries without Apple's SDK.
//!
//! zig's own Mach-O linker cannot restrict a library's exports (it refuses
//! `-exported_symbols_list`), so the libraries would export every Rust
//! symbol. rustc's bundled `rust-lld`, in its ld64 flavour, takes rustc's
//! export list; what it lacks is the SDK's `libSystem` stub, and zig ships
//! one (`lib/libc/darwin/libSystem.tbd`). rustc also asks for `-lc` and
//! `-lm`, which on macOS are the same library, so the stub is linked under
//! those names too: every library then loads `/usr/lib/libSystem.B.dylib`
//! alone. The `libc` crate also asks for `-liconv`, whose functions no
//! code here calls; the stub under that name resolves none of them, so a
//! call would fail at link time rather than load a library by surprise.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::workspace::{write, Workspace};

/// Oldest macOS the libraries load on: the oldest Rust's standard library
/// supports on each architecture.
pub fn deployment_target(target: &str) -> &'static str {
    if target.starts_with("aarch64") {
        "11.0"
    } else {
        "10.12"
    }
}

/// The rustc flags of a macOS build: rust-lld against the stub folder.
pub fn rustflags(ws: &Workspace) -> Result<Vec<String>, String> {
    let sysroot = sysroot(ws)?;
    Ok([
        "-C",
        "linker=rust-lld",
        "-C",
        "linker-flavor=ld64.lld",
        "-C",
        "link-arg=-syslibroot",
        "-C",
    ]
    .iter()
    .map(|s| (*s).to_owned())
    .chain([format!("link-arg={}", sysroot.display())])
    .collect())
}

/// `<target>/fmu-link/darwin-sysroot/usr/lib/{libSystem,libc,libm,libiconv}.tbd`.
fn sysroot(ws: &Workspace) -> Result<PathBuf, String> {
    let stub = zig_lib_dir(ws)?.join("libc/darwin/libSystem.tbd");
    let text = std::fs::read(&stub)
        .map_err(|e| format!("cannot read zig's libSystem stub {}: {e}", stub.display()))?;
    let root = ws.target.join("fmu-link/darwin-sysroot");
    for name in ["libSystem.tbd", "libc.tbd", "libm.tbd", "libiconv.tbd"] {
        write(&root.join("usr/lib").join(name), &text)?;
    }
    Ok(root)
}

/// zig's `lib` folder, from `zig env` (the project venv's zig, or `zig`
/// on PATH).
fn zig_lib_dir(ws: &Workspace) -> Result<PathBuf, String> {
    let python = ws.path(".venv/bin/python");
    let mut cmd = if python.is_file() {
        let mut c = Command::new(python);
        c.args(["-m", "ziglang"]);
        c
    } else {
        Command::new("zig")
    };
    let out = cmd
        .arg("env")
        .current_dir(&ws.root)
        .output()
        .map_err(|e| format!("cannot run zig env (scripts/setup.sh installs zig): {e}"))?;
    let text = String::from_utf8_lossy(&out.stdout);
    let dir = lib_dir_of(&text).ok_or_else(|| format!("zig env printed no lib_dir:\n{text}"))?;
    Ok(ws.root.join(Path::new(&dir)))
}

/// `lib_dir` from `zig env`: `.lib_dir = "..."` (zig 0.15) or
/// `"lib_dir": "..."` (older, JSON).
fn lib_dir_of(env: &str) -> Option<String> {
    env.lines().find_map(|l| {
        let rest = l.trim().trim_start_matches(['.', '"']);
        let rest = rest.strip_prefix("lib_dir")?;
        let value = rest.trim_start_matches(['"', ' ', '=', ':']);
        let end = value.find('"')?;
        Some(value[..end].to_owned())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lib_dir_from_both_formats() {
        assert_eq!(
            lib_dir_of(".{\n    .zig_exe = \"/z/zig\",\n    .lib_dir = \"z/lib\",\n"),
            Some("z/lib".into())
        );
        assert_eq!(
            lib_dir_of("{\n \"zig_exe\": \"/z/zig\",\n \"lib_dir\": \"/z/lib\",\n"),
            Some("/z/lib".into())
        );
        assert_eq!(lib_dir_of(".{ .zig_exe = \"z\" }"), None);
        assert_eq!(deployment_target("aarch64-apple-darwin"), "11.0");
        assert_eq!(deployment_target("x86_64-apple-darwin"), "10.12");
    }
}
