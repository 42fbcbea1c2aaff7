//! The FMI 2.0 platforms an FMU carries binaries for, and the toolchain
//! that builds each one.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::workspace::{cargo, Workspace};
use crate::zigbuild;

/// An FMI 2.0 `binaries/<platform>/` folder.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Platform {
    Linux64,
    Win64,
    Darwin64,
}

/// How a platform's libraries are built on this machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Toolchain {
    /// `cargo zigbuild --target <target>`; a Linux target may end in a
    /// glibc version (`.2.17`), the oldest glibc the library loads on.
    Zig(&'static str),
    /// Plain cargo for this machine.
    Native,
}

/// The linux64 target: linked against glibc 2.17 (CentOS/RHEL 7), the
/// oldest glibc the libraries load on.
pub const LINUX_ZIG_TARGET: &str = "x86_64-unknown-linux-gnu.2.17";
/// The win64 target when cross-building (MinGW-w64 ABI, UCRT).
pub const WINDOWS_ZIG_TARGET: &str = "x86_64-pc-windows-gnu";

impl Toolchain {
    /// `cargo <subcommand>` run by this toolchain (with `--target` for zig).
    pub fn cargo(self, ws: &Workspace, subcommand: &str) -> Result<Command, String> {
        let mut cmd = match self {
            Toolchain::Zig(target) => {
                let mut c = zigbuild::command(&ws.root, &ws.target, subcommand)?;
                c.args(["--target", target]);
                c
            }
            Toolchain::Native => {
                let mut c = cargo();
                c.arg(subcommand);
                c
            }
        };
        cmd.current_dir(&ws.root);
        remap_source_paths(&mut cmd, &ws.root);
        Ok(cmd)
    }
}

/// The shipped binaries name source files in their panic messages: the
/// workspace's as `fmu/...` and the dependencies' (in cargo's registry and
/// git folders) as `crates/...`, never this machine's folders. Added to
/// whatever flags the caller's environment already sets.
fn remap_source_paths(cmd: &mut Command, root: &Path) {
    let mut flags: Vec<String> = match std::env::var("CARGO_ENCODED_RUSTFLAGS") {
        Ok(f) if !f.is_empty() => f.split('\x1f').map(String::from).collect(),
        _ => std::env::var("RUSTFLAGS")
            .map(|f| f.split_whitespace().map(String::from).collect())
            .unwrap_or_default(),
    };
    let mut remap = |from: &Path, to: &str| {
        flags.push(format!("--remap-path-prefix={}={to}", from.display()));
    };
    let cargo_home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")));
    if let Some(home) = cargo_home {
        // One folder per registry index, named after it.
        for sub in ["registry/src", "git/checkouts"] {
            if let Ok(dirs) = std::fs::read_dir(home.join(sub)) {
                for d in dirs.flatten() {
                    remap(&d.path(), "crates");
                }
            }
        }
    }
    remap(root, "fmu");
    cmd.env("CARGO_ENCODED_RUSTFLAGS", flags.join("\x1f"));
    cmd.env_remove("RUSTFLAGS");
}

impl Platform {
    pub const ALL: [Platform; 3] = [Platform::Linux64, Platform::Win64, Platform::Darwin64];

    pub fn folder(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
            Platform::Darwin64 => "darwin64",
        }
    }

    pub fn parse(name: &str) -> Result<Platform, String> {
        Platform::ALL
            .into_iter()
            .find(|p| p.folder() == name)
            .ok_or_else(|| format!("unknown platform '{name}' (linux64, win64, darwin64)"))
    }

    /// The platform of the running machine, if FMI 2.0 has a folder for it.
    pub fn host() -> Option<Platform> {
        use std::env::consts::{ARCH, OS};
        match (OS, ARCH) {
            ("linux", "x86_64") => Some(Platform::Linux64),
            ("windows", "x86_64") => Some(Platform::Win64),
            ("macos", _) => Some(Platform::Darwin64),
            _ => None,
        }
    }

    /// `cargo xtask fmu` without `--platform`: on Linux both shipped
    /// platforms (cross builds); elsewhere this machine's platform.
    pub fn defaults() -> Result<Vec<Platform>, String> {
        match Platform::host() {
            Some(Platform::Linux64) => Ok(vec![Platform::Linux64, Platform::Win64]),
            Some(p) => Ok(vec![p]),
            None => Err(format!(
                "FMI 2.0 defines no binaries folder for {}/{}; pass --platform",
                std::env::consts::OS,
                std::env::consts::ARCH
            )),
        }
    }

    /// linux64 is always built by zig, for its glibc floor; win64 too
    /// except on Windows itself; darwin64 needs Apple's SDK, so a Mac.
    pub fn toolchain(self) -> Result<Toolchain, String> {
        let host = Platform::host();
        match self {
            Platform::Linux64 => Ok(Toolchain::Zig(LINUX_ZIG_TARGET)),
            Platform::Win64 if host == Some(Platform::Win64) => Ok(Toolchain::Native),
            Platform::Win64 => Ok(Toolchain::Zig(WINDOWS_ZIG_TARGET)),
            Platform::Darwin64 if host == Some(Platform::Darwin64) => Ok(Toolchain::Native),
            Platform::Darwin64 => Err(
                "darwin64 is built on a Mac (`cargo xtask fmu` there): it needs Apple's SDK"
                    .to_owned(),
            ),
        }
    }

    /// The extension FMI 2.0 gives the library in this folder.
    pub fn library_suffix(self) -> &'static str {
        match self {
            Platform::Linux64 => ".so",
            Platform::Win64 => ".dll",
            Platform::Darwin64 => ".dylib",
        }
    }

    /// The file cargo writes for a cdylib named `lib_name`.
    pub fn cargo_library_file(self, lib_name: &str) -> String {
        let prefix = if self == Platform::Win64 { "" } else { "lib" };
        format!("{prefix}{lib_name}{}", self.library_suffix())
    }

    /// Where cargo writes the release artifacts for this platform.
    pub fn release_dir(self, target: &Path) -> Result<PathBuf, String> {
        Ok(match self.toolchain()? {
            Toolchain::Zig(t) => target.join(rust_target(t)).join("release"),
            Toolchain::Native => target.join("release"),
        })
    }
}

/// The rustc target of a zig target (`x86_64-unknown-linux-gnu.2.17` ->
/// `x86_64-unknown-linux-gnu`).
pub fn rust_target(zig_target: &str) -> &str {
    match zig_target.split_once('.') {
        Some((t, _)) => t,
        None => zig_target,
    }
}

/// `--platform linux64,win64`.
pub fn parse_list(list: &str) -> Result<Vec<Platform>, String> {
    let mut out = Vec::new();
    for name in list.split(',').filter(|s| !s.is_empty()) {
        let p = Platform::parse(name)?;
        if !out.contains(&p) {
            out.push(p);
        }
    }
    if out.is_empty() {
        return Err("--platform needs at least one platform".to_owned());
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_files() {
        for p in Platform::ALL {
            assert_eq!(Platform::parse(p.folder()), Ok(p));
        }
        assert!(Platform::parse("linux32").is_err());
        assert_eq!(
            Platform::Linux64.cargo_library_file("fmu_plant"),
            "libfmu_plant.so"
        );
        assert_eq!(
            Platform::Win64.cargo_library_file("fmu_plant"),
            "fmu_plant.dll"
        );
        assert_eq!(
            rust_target("x86_64-unknown-linux-gnu.2.17"),
            "x86_64-unknown-linux-gnu"
        );
        assert_eq!(
            rust_target("x86_64-pc-windows-gnu"),
            "x86_64-pc-windows-gnu"
        );
        assert_eq!(
            parse_list("win64,linux64,win64"),
            Ok(vec![Platform::Win64, Platform::Linux64])
        );
        assert!(parse_list("").is_err());
        assert!(parse_list("linux64,amiga").is_err());
    }

    #[test]
    fn linux_is_built_for_the_old_glibc() {
        assert_eq!(
            Platform::Linux64.toolchain(),
            Ok(Toolchain::Zig("x86_64-unknown-linux-gnu.2.17"))
        );
        if Platform::host() == Some(Platform::Linux64) {
            assert_eq!(
                Platform::defaults().unwrap(),
                vec![Platform::Linux64, Platform::Win64]
            );
            assert!(Platform::Darwin64.toolchain().is_err());
        }
    }
}
