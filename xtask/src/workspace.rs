//! Where things are: the workspace root and target directory (from
//! `cargo metadata`, or `CARGO_TARGET_DIR`), and running cargo.

use std::path::{Path, PathBuf};
use std::process::Command;

pub struct Workspace {
    pub root: PathBuf,
    pub target: PathBuf,
}

pub fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

/// A string field of cargo's JSON output (no JSON crate needed for two
/// path fields).
fn json_string(json: &str, field: &str) -> Option<String> {
    let key = format!("\"{field}\":\"");
    let start = json.find(&key)? + key.len();
    let mut out = String::new();
    let mut chars = json[start..].chars();
    while let Some(c) = chars.next() {
        match c {
            '"' => return Some(out),
            '\\' => match chars.next()? {
                'n' => out.push('\n'),
                't' => out.push('\t'),
                'u' => {
                    let hex: String = chars.by_ref().take(4).collect();
                    out.push(char::from_u32(u32::from_str_radix(&hex, 16).ok()?)?);
                }
                other => out.push(other),
            },
            c => out.push(c),
        }
    }
    None
}

impl Workspace {
    pub fn locate() -> Result<Workspace, String> {
        let out = cargo()
            .args(["metadata", "--format-version", "1", "--no-deps"])
            .output()
            .map_err(|e| format!("cannot run cargo metadata: {e}"))?;
        if !out.status.success() {
            return Err(format!(
                "cargo metadata failed:\n{}",
                String::from_utf8_lossy(&out.stderr)
            ));
        }
        let json = String::from_utf8_lossy(&out.stdout);
        let root = PathBuf::from(
            json_string(&json, "workspace_root").ok_or("no workspace_root in cargo metadata")?,
        );
        // Cargo reports CARGO_TARGET_DIR here too when it is set.
        let target = match std::env::var_os("CARGO_TARGET_DIR") {
            Some(t) => std::env::current_dir().map_err(|e| e.to_string())?.join(t),
            None => PathBuf::from(
                json_string(&json, "target_directory")
                    .ok_or("no target_directory in cargo metadata")?,
            ),
        };
        Ok(Workspace { root, target })
    }

    pub fn path(&self, rel: &str) -> PathBuf {
        self.root.join(rel)
    }
}

/// `cargo build --release` of one package into the workspace's target dir.
pub fn build_release(ws: &Workspace, package: &str, manifest: Option<&str>) -> Result<(), String> {
    let mut cmd = cargo();
    cmd.current_dir(&ws.root).args(["build", "--release"]);
    match manifest {
        Some(m) => cmd.arg("--manifest-path").arg(ws.path(m)),
        None => cmd.args(["-p", package]),
    };
    cmd.arg("--target-dir").arg(&ws.target);
    eprintln!("building {package} (release)");
    let status = cmd.status().map_err(|e| format!("cannot run cargo: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "cargo build --release of {package} failed ({status})"
        ))
    }
}

pub fn write(path: &Path, content: &[u8]) -> Result<(), String> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    std::fs::write(path, content).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_fields() {
        let j = r#"{"packages":[],"target_directory":"/a/b \"c\"\\d","workspace_root":"/a\u00e9"}"#;
        assert_eq!(
            json_string(j, "target_directory").as_deref(),
            Some("/a/b \"c\"\\d")
        );
        assert_eq!(json_string(j, "workspace_root").as_deref(), Some("/aé"));
        assert_eq!(json_string(j, "nope"), None);
    }
}
