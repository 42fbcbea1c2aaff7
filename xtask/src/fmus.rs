//! The FMUs of a workspace: every package with a `[package.metadata.fmu]`
//! table, e.g.
//!
//! ```toml
//! [package.metadata.fmu]
//! model-identifier = "CableRobotPlant"
//! describe = "fmu-plant-describe"   # bin target printing the XML and docs
//! ```
//!
//! The package's `cdylib` is the FMU's shared library. `demo = true` marks
//! the export layer's reference FMU (`fmi-export-demo`): packaged only by
//! `cargo xtask fmu --demo`, without committed XML.

use std::path::{Path, PathBuf};

use cargo_metadata::{Metadata, Package, TargetKind};

use crate::workspace::metadata;

/// One FMU crate.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FmuCrate {
    pub package: String,
    /// The library target's name (the shared library's file stem).
    pub lib_name: String,
    pub model_identifier: String,
    pub describe_bin: String,
    /// The reference FMU of the export layer, not one of the project's.
    pub demo: bool,
}

/// The FMU crates of one workspace and that workspace's manifest, which the
/// builds are run against.
pub struct FmuSet {
    pub manifest: PathBuf,
    pub fmus: Vec<FmuCrate>,
}

/// The FMU crates of the workspace of `manifest` (`None`: the current one):
/// the project's, or (`demo`) the export layer's reference FMU.
pub fn discover(manifest: Option<&Path>, demo: bool) -> Result<FmuSet, String> {
    let meta = metadata(manifest)?;
    let mut fmus = from_metadata(&meta)?;
    fmus.retain(|f| f.demo == demo);
    Ok(FmuSet {
        manifest: meta.workspace_root.join("Cargo.toml").into_std_path_buf(),
        fmus,
    })
}

fn from_metadata(meta: &Metadata) -> Result<Vec<FmuCrate>, String> {
    let mut fmus = Vec::new();
    for id in &meta.workspace_members {
        let package = &meta[id];
        if let Some(fmu) = from_package(package)? {
            fmus.push(fmu);
        }
    }
    Ok(fmus)
}

/// The FMU a package declares, if it declares one.
pub fn from_package(package: &Package) -> Result<Option<FmuCrate>, String> {
    let Some(table) = package.metadata.get("fmu") else {
        return Ok(None);
    };
    let name = &package.name;
    let field = |key: &str| {
        table
            .get(key)
            .and_then(|v| v.as_str())
            .map(str::to_owned)
            .ok_or_else(|| format!("{name}: [package.metadata.fmu] needs {key} = \"...\""))
    };
    let model_identifier = field("model-identifier")?;
    let describe_bin = field("describe")?;
    let demo = match table.get("demo") {
        None => false,
        Some(v) => v
            .as_bool()
            .ok_or_else(|| format!("{name}: [package.metadata.fmu] demo must be true or false"))?,
    };
    let lib = package
        .targets
        .iter()
        .find(|t| t.kind.contains(&TargetKind::CDyLib))
        .ok_or_else(|| format!("{name}: an FMU crate needs crate-type \"cdylib\""))?;
    if !package
        .targets
        .iter()
        .any(|t| t.kind.contains(&TargetKind::Bin) && t.name == describe_bin)
    {
        return Err(format!(
            "{name}: no bin target '{describe_bin}' (src/bin/{describe_bin}.rs)"
        ));
    }
    Ok(Some(FmuCrate {
        package: name.to_string(),
        lib_name: lib.name.replace('-', "_"),
        model_identifier,
        describe_bin,
        demo,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn this_workspace_declares_its_fmus() {
        let set = discover(None, false).unwrap();
        let ids: Vec<&str> = set
            .fmus
            .iter()
            .map(|f| f.model_identifier.as_str())
            .collect();
        assert!(ids.contains(&"CableRobotPlant"), "{ids:?}");
        assert!(ids.contains(&"CableRobotController"), "{ids:?}");
        assert!(!ids.contains(&"DemoOscillator"), "{ids:?}");
        let plant = set.fmus.iter().find(|f| f.package == "fmu-plant").unwrap();
        assert_eq!(plant.lib_name, "fmu_plant");
        assert_eq!(plant.describe_bin, "fmu-plant-describe");
        assert!(set.manifest.ends_with("Cargo.toml") && set.manifest.is_file());
    }

    #[test]
    fn the_demo_is_apart_from_the_projects_fmus() {
        let set = discover(None, true).unwrap();
        assert_eq!(set.fmus.len(), 1);
        assert_eq!(set.fmus[0].model_identifier, "DemoOscillator");
        assert_eq!(set.fmus[0].lib_name, "fmi_export_demo");
        assert!(set.fmus[0].demo);
    }

    fn plant_package() -> Package {
        let meta = metadata(None).unwrap();
        meta.packages
            .into_iter()
            .find(|p| p.name.as_str() == "fmu-plant")
            .unwrap()
    }

    #[test]
    fn metadata_errors_name_the_package_and_the_key() {
        let mut no_fmu = plant_package();
        no_fmu.metadata = Default::default();
        assert_eq!(from_package(&no_fmu).unwrap(), None);

        let mut no_id = plant_package();
        no_id.metadata["fmu"]
            .as_object_mut()
            .unwrap()
            .remove("model-identifier");
        let e = from_package(&no_id).unwrap_err();
        assert!(
            e.contains("fmu-plant") && e.contains("model-identifier"),
            "{e}"
        );

        let mut no_bin = plant_package();
        no_bin
            .targets
            .retain(|t| !t.kind.contains(&TargetKind::Bin));
        let e = from_package(&no_bin).unwrap_err();
        assert!(e.contains("no bin target 'fmu-plant-describe'"), "{e}");

        let mut bad_demo = plant_package();
        bad_demo.metadata["fmu"]
            .as_object_mut()
            .unwrap()
            .insert("demo".into(), "yes".into());
        let e = from_package(&bad_demo).unwrap_err();
        assert!(e.contains("demo must be true or false"), "{e}");

        let mut no_cdylib = plant_package();
        no_cdylib
            .targets
            .retain(|t| !t.kind.contains(&TargetKind::CDyLib));
        let e = from_package(&no_cdylib).unwrap_err();
        assert!(e.contains("cdylib"), "{e}");
    }
}
