//! Where things are (the workspace root and target directory, from
//! `cargo metadata`) and running cargo.

use std::path::{Path, PathBuf};
use std::process::Command;

use cargo_metadata::{Metadata, MetadataCommand};

pub struct Workspace {
    pub root: PathBuf,
    pub target: PathBuf,
}

pub fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

/// `cargo metadata --no-deps` of a manifest (`None`: the current workspace).
pub fn metadata(manifest: Option<&Path>) -> Result<Metadata, String> {
    let mut cmd = MetadataCommand::new();
    cmd.no_deps();
    if let Some(m) = manifest {
        cmd.manifest_path(m);
    }
    cmd.exec()
        .map_err(|e| format!("cargo metadata failed: {e}"))
}

impl Workspace {
    pub fn locate() -> Result<Workspace, String> {
        let meta = metadata(None)?;
        // Cargo reports CARGO_TARGET_DIR here when it is set.
        Ok(Workspace {
            root: meta.workspace_root.into_std_path_buf(),
            target: meta.target_directory.into_std_path_buf(),
        })
    }

    pub fn path(&self, rel: &str) -> PathBuf {
        self.root.join(rel)
    }
}

/// Runs a prepared cargo (or cargo-zigbuild) command.
pub fn run(mut cmd: Command, what: &str) -> Result<(), String> {
    eprintln!("{what}");
    let status = cmd
        .status()
        .map_err(|e| format!("{what}: cannot run {:?}: {e}", cmd.get_program()))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{what}: failed ({status})"))
    }
}

pub fn write(path: &Path, content: &[u8]) -> Result<(), String> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    std::fs::write(path, content).map_err(|e| format!("cannot write {}: {e}", path.display()))
}
