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

/// Writes `path` through a temporary file beside it and a rename, so that a
/// reader (a master loading an `.fmu`, a process with the library mapped)
/// sees the old file or the new one, never a half-written one: the quick
/// start repacks the FMUs while its scenarios run.
pub fn write(path: &Path, content: &[u8]) -> Result<(), String> {
    write_with(path, |file| {
        use std::io::Write;
        file.write_all(content).map_err(|e| e.to_string())
    })
}

/// [`write`] with the content written by `fill`.
pub fn write_with(
    path: &Path,
    fill: impl FnOnce(&mut std::fs::File) -> Result<(), String>,
) -> Result<(), String> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let mut partial = path.as_os_str().to_owned();
    partial.push(".partial");
    let partial = PathBuf::from(partial);
    let mut file = std::fs::File::create(&partial)
        .map_err(|e| format!("cannot create {}: {e}", partial.display()))?;
    let filled = fill(&mut file).map_err(|e| format!("cannot write {}: {e}", path.display()));
    drop(file);
    if let Err(e) = filled {
        let _ = std::fs::remove_file(&partial);
        return Err(e);
    }
    std::fs::rename(&partial, path).map_err(|e| {
        format!(
            "cannot rename {} to {}: {e}",
            partial.display(),
            path.display()
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn write_replaces_the_file_whole_and_leaves_no_partial() {
        let dir = std::env::temp_dir().join(format!("xtask-write-{}", std::process::id()));
        let path = dir.join("sub/a.fmu");
        write(&path, b"old").unwrap();
        write(&path, b"new").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new");
        // A failing writer keeps the old file and removes its partial one.
        let e = write_with(&path, |_| Err("disk full".into())).unwrap_err();
        assert!(e.contains("disk full") && e.contains("a.fmu"), "{e}");
        assert_eq!(std::fs::read(&path).unwrap(), b"new");
        let names: Vec<_> = std::fs::read_dir(dir.join("sub"))
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, ["a.fmu"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
