//! The FMUs' modelDescription.xml and documentation, printed by their
//! describe binaries (built for this machine).
//!
//! On a machine whose platform the FMUs ship for (x86_64 Linux), the
//! describe binaries are built with that platform's FMU toolchain, into
//! the same target folder as its libraries: one compilation of the
//! dependencies serves both, where a plain `cargo build` would compile them
//! a second time for the host triple.

use std::path::{Path, PathBuf};
use std::process::Command;

use fmi_export::describe::{
    DOCUMENTATION, MODEL_DESCRIPTION, MODEL_DESCRIPTION_FMI3, TERMINALS_AND_ICONS,
};

use crate::fmus::{FmuCrate, FmuSet};
use crate::platform::{Platform, Toolchain};
use crate::workspace::{cargo, run, Workspace};
use crate::zigbuild;

/// What an FMU's describe binary prints.
pub struct Description {
    pub xml: String,
    /// The FMI 3.0 modelDescription.xml.
    pub xml3: String,
    /// The FMI 3.0 terminalsAndIcons.xml (empty: the FMU has no terminals).
    pub terminals: String,
    pub docs: String,
}

/// The platform whose FMU toolchain builds the describe binaries: the
/// host's when it is a Linux the FMUs ship for and zig is installed (its
/// binaries run here); `None`, plain cargo for this machine, otherwise, so
/// that a machine without zig can still write the XML.
fn shared_platform(ws: &Workspace) -> Option<Platform> {
    Platform::host()
        .filter(|p| matches!(p.toolchain(), Ok(Toolchain::Zig(_))) && zigbuild::available(&ws.root))
}

/// Builds every describe binary of `set` (release, one cargo run) and
/// returns the folder they are in.
pub fn build(ws: &Workspace, set: &FmuSet) -> Result<PathBuf, String> {
    let (mut cmd, dir) = match shared_platform(ws) {
        Some(p) => (
            p.toolchain()?.cargo(ws, "build")?,
            p.release_dir(&ws.target)?,
        ),
        None => {
            let mut c = cargo();
            c.current_dir(&ws.root).arg("build");
            (c, ws.target.join("release"))
        }
    };
    if set.fmus.is_empty() {
        return Ok(dir);
    }
    cmd.args(["--release", "--manifest-path"])
        .arg(&set.manifest)
        .arg("--target-dir")
        .arg(&ws.target);
    for fmu in &set.fmus {
        cmd.args(["-p", &fmu.package, "--bin", &fmu.describe_bin]);
    }
    run(cmd, "building the describe binaries (release)")?;
    Ok(dir)
}

fn binary(dir: &Path, fmu: &FmuCrate) -> PathBuf {
    dir.join(format!(
        "{}{}",
        fmu.describe_bin,
        std::env::consts::EXE_SUFFIX
    ))
}

fn print(dir: &Path, fmu: &FmuCrate, what: &str) -> Result<String, String> {
    let bin = binary(dir, fmu);
    let out = Command::new(&bin)
        .arg(what)
        .output()
        .map_err(|e| format!("cannot run {}: {e}", bin.display()))?;
    if !out.status.success() {
        return Err(format!(
            "{} {what} failed ({}): {}",
            bin.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    String::from_utf8(out.stdout).map_err(|e| format!("{} {what}: not UTF-8: {e}", bin.display()))
}

/// Runs the (built) describe binary of `fmu`; checks that its XML names
/// the model identifier its metadata declares.
pub fn describe(dir: &Path, fmu: &FmuCrate) -> Result<Description, String> {
    let xml = print(dir, fmu, MODEL_DESCRIPTION)?;
    let declared = model_identifier(&xml)
        .map_err(|e| format!("{}: its modelDescription.xml: {e}", fmu.package))?;
    if declared != fmu.model_identifier {
        return Err(format!(
            "{}: [package.metadata.fmu] says model-identifier = \"{}\", its modelDescription.xml says \"{declared}\"",
            fmu.package, fmu.model_identifier
        ));
    }
    let xml3 = print(dir, fmu, MODEL_DESCRIPTION_FMI3)?;
    if model_identifier(&xml3).ok().as_deref() != Some(fmu.model_identifier.as_str()) {
        return Err(format!(
            "{}: its FMI 3.0 modelDescription.xml does not name {}",
            fmu.package, fmu.model_identifier
        ));
    }
    let terminals = print(dir, fmu, TERMINALS_AND_ICONS)?;
    let docs = print(dir, fmu, DOCUMENTATION)?;
    Ok(Description {
        xml,
        xml3,
        terminals,
        docs,
    })
}

/// `CoSimulation/@modelIdentifier` of a modelDescription.xml.
pub fn model_identifier(xml: &str) -> Result<String, String> {
    let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
    doc.descendants()
        .find(|n| n.has_tag_name("CoSimulation"))
        .and_then(|n| n.attribute("modelIdentifier"))
        .map(str::to_owned)
        .ok_or_else(|| "no CoSimulation modelIdentifier".to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identifier_from_the_xml() {
        let xml = fmi_export_demo::model_description_xml();
        assert_eq!(model_identifier(&xml).unwrap(), "DemoOscillator");
        assert!(model_identifier("<fmiModelDescription/>").is_err());
        assert!(model_identifier("not xml").is_err());
    }
}
