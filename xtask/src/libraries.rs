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
    let link_args = match toolchain {
        Toolchain::Zig(_) => exports::rustc_args(&ws.target, platform)?,
        Toolchain::Native => Vec::new(),
    };
    let dir = platform.release_dir(&ws.target)?;
    let mut libraries = Vec::new();
    // `cargo rustc` passes the link arguments to the FMU crate alone, so
    // the dependencies compiled for a target are shared by all FMUs.
    for fmu in &set.fmus {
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
    match toolchain {
        Toolchain::Zig(target) => format!(
            "building {} for {} (cargo zigbuild, {target})",
            fmu.package,
            platform.folder()
        ),
        Toolchain::Native => format!("building {} for {}", fmu.package, platform.folder()),
    }
}
