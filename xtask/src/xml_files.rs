//! The committed copies `modelDescription/<modelIdentifier>.xml`.

use std::path::PathBuf;

use crate::fmus::Fmu;
use crate::workspace::{write, Workspace};

pub const DIR: &str = "modelDescription";

fn committed_path(ws: &Workspace, fmu: &Fmu) -> Result<PathBuf, String> {
    Ok(ws
        .path(DIR)
        .join(format!("{}.xml", fmu.model_identifier()?)))
}

/// `cargo xtask xml`.
pub fn write_all(ws: &Workspace, fmus: &[Fmu]) -> Result<(), String> {
    for fmu in fmus {
        let path = committed_path(ws, fmu)?;
        write(&path, (fmu.xml)().as_bytes())?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

/// The first difference of two texts, as a short report.
pub fn first_difference(committed: &str, generated: &str) -> Option<String> {
    if committed == generated {
        return None;
    }
    let (a, b): (Vec<&str>, Vec<&str>) = (committed.lines().collect(), generated.lines().collect());
    let i = a
        .iter()
        .zip(&b)
        .position(|(x, y)| x != y)
        .unwrap_or(a.len().min(b.len()));
    let show = |l: &[&str]| {
        l.get(i)
            .map_or("(end of file)".to_owned(), |s| s.trim().to_owned())
    };
    Some(format!(
        "first difference at line {}:\n  - committed: {}\n  + generated: {}\n  ({} lines committed, {} generated)",
        i + 1,
        show(&a),
        show(&b),
        a.len(),
        b.len()
    ))
}

/// `cargo xtask check-xml`: the list of problems (empty: all up to date).
pub fn check_all(ws: &Workspace, fmus: &[Fmu]) -> Result<Vec<String>, String> {
    let mut problems = Vec::new();
    let mut expected_files = Vec::new();
    for fmu in fmus {
        let path = committed_path(ws, fmu)?;
        expected_files.push(path.clone());
        let generated = (fmu.xml)();
        match std::fs::read_to_string(&path) {
            Err(e) => problems.push(format!("{}: cannot read ({e})", path.display())),
            Ok(committed) => {
                if let Some(diff) = first_difference(&committed, &generated) {
                    problems.push(format!(
                        "{} differs from the generated XML; {diff}",
                        path.display()
                    ));
                }
            }
        }
    }
    if let Ok(entries) = std::fs::read_dir(ws.path(DIR)) {
        for e in entries.flatten() {
            let p = e.path();
            if p.extension().is_some_and(|x| x == "xml") && !expected_files.contains(&p) {
                problems.push(format!("{}: no FMU generates this file", p.display()));
            }
        }
    }
    Ok(problems)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn differences() {
        assert_eq!(first_difference("a\nb\n", "a\nb\n"), None);
        let d = first_difference("a\nb\nc\n", "a\nB\nc\n").unwrap();
        assert!(
            d.contains("line 2") && d.contains("- committed: b") && d.contains("+ generated: B"),
            "{d}"
        );
        let d = first_difference("a\n", "a\nb\n").unwrap();
        assert!(d.contains("line 2") && d.contains("(end of file)"), "{d}");
    }
}
