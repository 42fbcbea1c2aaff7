//! Building the FMUs' shared libraries for one platform.

use std::path::PathBuf;

use crate::exports;
use crate::fmus::{FmuCrate, FmuSet};
use crate::platform::{Platform, Toolchain};
use crate::workspace::{run, Workspace};

/// Builds the cdylib of every FMU of `set` for `platform` (release) and
/// returns their paths, in the order of `set.fmus`.
pub fn build(ws: &Workspace, set: &FmuSet, platform: Platform) -> Result<Vec<PathBuf>, String> {
    let toolchain = platform.toolchain()?;
    let dir = platform.release_dir(&ws.target)?;
    let mut libraries = Vec::new();
    // `cargo rustc` passes the link arguments to the FMU crate alone, so
    // the dependencies compiled for a target are shared by all FMUs.
    for fmu in &set.fmus {
        let link_args = match toolchain {
            Toolchain::Native => Vec::new(),
            _ => exports::rustc_args(&ws.target, platform, &fmu.model_identifier)?,
        };
        let mut cmd = toolchain.cargo(ws, "rustc")?;
        cmd.args(["--release", "--lib", "--manifest-path"])
            .arg(&set.manifest)
            .args(["-p", &fmu.package, "--target-dir"])
            .arg(&ws.target);
        if !link_args.is_empty() {
            cmd.arg("--").args(&link_args);
        }
        run(cmd, &what(fmu, platform, toolchain))?;
        libraries.push(dir.join(platform.cargo_library_file(&fmu.lib_name)));
    }
    Ok(libraries)
}

fn what(fmu: &FmuCrate, platform: Platform, toolchain: Toolchain) -> String {
    let p = platform.tuple();
    match toolchain {
        Toolchain::Zig(target) => {
            format!(
                "building {} for {p} (cargo zigbuild, {target})",
                fmu.package
            )
        }
        Toolchain::Lld(target) => format!("building {} for {p} (rust-lld, {target})", fmu.package),
        Toolchain::Native => format!("building {} for {p}", fmu.package),
    }
}
