//! The platforms an FMU carries binaries for, their folder names in each
//! standard, and the toolchain that builds each one.
//!
//! FMI 3.0 names a binaries folder by its platform tuple
//! (`<arch>-<sys>`); FMI 2.0 has names for x86 only (`linux64`, `win64`,
//! `darwin64`, where "64" means 64-bit x86), so an aarch64 library has no
//! FMI 2.0 folder and goes into the FMI 3.0 archives only.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::workspace::{cargo, Workspace};
use crate::zigbuild;

/// A machine an FMU's shared library runs on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Platform {
    X86_64Linux,
    X86_64Windows,
    Aarch64Linux,
    X86_64Darwin,
    Aarch64Darwin,
}

/// How a platform's libraries are built on this machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Toolchain {
    /// `cargo zigbuild --target <target>`; a Linux target may end in a
    /// glibc version (`.2.17`), the oldest glibc the library loads on.
    Zig(&'static str),
    /// Plain cargo with `--target <target>` and rustc's own `rust-lld` in
    /// its ld64 flavour, against the `libSystem` stub that zig ships (see
    /// [`crate::darwin`]): no Apple SDK needed.
    Lld(&'static str),
    /// Plain cargo for this machine.
    Native,
}

/// x86_64-linux: linked against glibc 2.17 (CentOS/RHEL 7), the oldest
/// glibc the libraries load on.
pub const LINUX_ZIG_TARGET: &str = "x86_64-unknown-linux-gnu.2.17";
/// aarch64-linux: glibc 2.17 too, the first glibc release with aarch64.
pub const AARCH64_LINUX_ZIG_TARGET: &str = "aarch64-unknown-linux-gnu.2.17";
/// x86_64-windows when cross-building (MinGW-w64 ABI, UCRT).
pub const WINDOWS_ZIG_TARGET: &str = "x86_64-pc-windows-gnu";
pub const X86_64_DARWIN_TARGET: &str = "x86_64-apple-darwin";
pub const AARCH64_DARWIN_TARGET: &str = "aarch64-apple-darwin";

impl Toolchain {
    /// `cargo <subcommand>` run by this toolchain (with `--target` unless
    /// native).
    pub fn cargo(self, ws: &Workspace, subcommand: &str) -> Result<Command, String> {
        let mut extra_flags = Vec::new();
        let mut cmd = match self {
            Toolchain::Zig(target) => {
                let mut c = zigbuild::command(&ws.root, &ws.target, subcommand)?;
                c.args(["--target", target]);
                c
            }
            Toolchain::Lld(target) => {
                extra_flags = crate::darwin::rustflags(ws)?;
                let mut c = cargo();
                c.args([subcommand, "--target", target]);
                c.env(
                    "MACOSX_DEPLOYMENT_TARGET",
                    crate::darwin::deployment_target(target),
                );
                c
            }
            Toolchain::Native => {
                let mut c = cargo();
                c.arg(subcommand);
                c
            }
        };
        cmd.current_dir(&ws.root);
        set_rustflags(&mut cmd, &ws.root, extra_flags);
        Ok(cmd)
    }
}

/// The shipped binaries name source files in their panic messages: the
/// workspace's as `fmu/...` and the dependencies' (in cargo's registry and
/// git folders) as `crates/...`, never this machine's folders. Added, with
/// the toolchain's own `extra` flags, to whatever flags the caller's
/// environment already sets.
fn set_rustflags(cmd: &mut Command, root: &Path, extra: Vec<String>) {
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
    flags.extend(extra);
    cmd.env("CARGO_ENCODED_RUSTFLAGS", flags.join("\x1f"));
    cmd.env_remove("RUSTFLAGS");
}

impl Platform {
    pub const ALL: [Platform; 5] = [
        Platform::X86_64Linux,
        Platform::X86_64Windows,
        Platform::Aarch64Linux,
        Platform::X86_64Darwin,
        Platform::Aarch64Darwin,
    ];

    /// The FMI 3.0 platform tuple: `binaries/<tuple>/` in an FMI 3.0 FMU.
    pub fn tuple(self) -> &'static str {
        match self {
            Platform::X86_64Linux => "x86_64-linux",
            Platform::X86_64Windows => "x86_64-windows",
            Platform::Aarch64Linux => "aarch64-linux",
            Platform::X86_64Darwin => "x86_64-darwin",
            Platform::Aarch64Darwin => "aarch64-darwin",
        }
    }

    /// The FMI 2.0 folder, if the standard names one: `linux64`, `win64`,
    /// `darwin64` are 64-bit x86 by its definition.
    pub fn fmi2_folder(self) -> Option<&'static str> {
        match self {
            Platform::X86_64Linux => Some("linux64"),
            Platform::X86_64Windows => Some("win64"),
            Platform::X86_64Darwin => Some("darwin64"),
            Platform::Aarch64Linux | Platform::Aarch64Darwin => None,
        }
    }

    /// By its tuple or by its FMI 2.0 folder name.
    pub fn parse(name: &str) -> Result<Platform, String> {
        Platform::ALL
            .into_iter()
            .find(|p| p.tuple() == name || p.fmi2_folder() == Some(name))
            .ok_or_else(|| {
                let names: Vec<&str> = Platform::ALL.iter().map(|p| p.tuple()).collect();
                format!(
                    "unknown platform '{name}' ({}; or linux64, win64, darwin64)",
                    names.join(", ")
                )
            })
    }

    /// The platform of the running machine, if it is one of ours.
    pub fn host() -> Option<Platform> {
        use std::env::consts::{ARCH, OS};
        match (OS, ARCH) {
            ("linux", "x86_64") => Some(Platform::X86_64Linux),
            ("linux", "aarch64") => Some(Platform::Aarch64Linux),
            ("windows", "x86_64") => Some(Platform::X86_64Windows),
            ("macos", "x86_64") => Some(Platform::X86_64Darwin),
            ("macos", "aarch64") => Some(Platform::Aarch64Darwin),
            _ => None,
        }
    }

    /// `cargo xtask fmu` without `--platform`: on x86_64 Linux every
    /// platform (cross builds); elsewhere this machine's platform.
    pub fn defaults() -> Result<Vec<Platform>, String> {
        match Platform::host() {
            Some(Platform::X86_64Linux) => Ok(Platform::ALL.to_vec()),
            Some(p) => Ok(vec![p]),
            None => Err(format!(
                "no FMU platform for {}/{}; pass --platform",
                std::env::consts::OS,
                std::env::consts::ARCH
            )),
        }
    }

    /// Linux is always built by zig, for its glibc floor; Windows too
    /// except on Windows itself; macOS by rust-lld except on a Mac.
    pub fn toolchain(self) -> Result<Toolchain, String> {
        if Platform::host() == Some(self) && !self.is_linux() {
            return Ok(Toolchain::Native);
        }
        Ok(match self {
            Platform::X86_64Linux => Toolchain::Zig(LINUX_ZIG_TARGET),
            Platform::Aarch64Linux => Toolchain::Zig(AARCH64_LINUX_ZIG_TARGET),
            Platform::X86_64Windows => Toolchain::Zig(WINDOWS_ZIG_TARGET),
            Platform::X86_64Darwin => Toolchain::Lld(X86_64_DARWIN_TARGET),
            Platform::Aarch64Darwin => Toolchain::Lld(AARCH64_DARWIN_TARGET),
        })
    }

    fn is_linux(self) -> bool {
        matches!(self, Platform::X86_64Linux | Platform::Aarch64Linux)
    }

    pub fn is_darwin(self) -> bool {
        matches!(self, Platform::X86_64Darwin | Platform::Aarch64Darwin)
    }

    pub fn is_windows(self) -> bool {
        self == Platform::X86_64Windows
    }

    /// The extension the standards give the library on this platform.
    pub fn library_suffix(self) -> &'static str {
        if self.is_windows() {
            ".dll"
        } else if self.is_darwin() {
            ".dylib"
        } else {
            ".so"
        }
    }

    /// The file cargo writes for a cdylib named `lib_name`.
    pub fn cargo_library_file(self, lib_name: &str) -> String {
        let prefix = if self.is_windows() { "" } else { "lib" };
        format!("{prefix}{lib_name}{}", self.library_suffix())
    }

    /// Where cargo writes the release artifacts for this platform.
    pub fn release_dir(self, target: &Path) -> Result<PathBuf, String> {
        Ok(match self.toolchain()? {
            Toolchain::Zig(t) | Toolchain::Lld(t) => target.join(rust_target(t)).join("release"),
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

/// `--platform x86_64-linux,win64`.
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
            assert_eq!(Platform::parse(p.tuple()), Ok(p));
            if let Some(f) = p.fmi2_folder() {
                assert_eq!(Platform::parse(f), Ok(p));
            }
        }
        assert_eq!(Platform::Aarch64Linux.fmi2_folder(), None);
        assert_eq!(Platform::X86_64Darwin.fmi2_folder(), Some("darwin64"));
        assert!(Platform::parse("linux32").is_err());
        assert_eq!(
            Platform::X86_64Linux.cargo_library_file("fmu_plant"),
            "libfmu_plant.so"
        );
        assert_eq!(
            Platform::X86_64Windows.cargo_library_file("fmu_plant"),
            "fmu_plant.dll"
        );
        assert_eq!(
            Platform::Aarch64Darwin.cargo_library_file("fmu_plant"),
            "libfmu_plant.dylib"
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
            parse_list("win64,linux64,x86_64-windows"),
            Ok(vec![Platform::X86_64Windows, Platform::X86_64Linux])
        );
        assert!(parse_list("").is_err());
        assert!(parse_list("linux64,amiga").is_err());
    }

    #[test]
    fn linux_is_built_for_the_old_glibc() {
        assert_eq!(
            Platform::X86_64Linux.toolchain(),
            Ok(Toolchain::Zig("x86_64-unknown-linux-gnu.2.17"))
        );
        assert_eq!(
            Platform::Aarch64Linux.toolchain(),
            Ok(Toolchain::Zig("aarch64-unknown-linux-gnu.2.17"))
        );
        if Platform::host() == Some(Platform::X86_64Linux) {
            assert_eq!(Platform::defaults().unwrap(), Platform::ALL.to_vec());
            assert_eq!(
                Platform::Aarch64Darwin.toolchain(),
                Ok(Toolchain::Lld("aarch64-apple-darwin"))
            );
        }
    }
}
