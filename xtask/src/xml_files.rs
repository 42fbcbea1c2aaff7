//! The committed copies `modelDescription/<modelIdentifier>.xml`.

use std::path::PathBuf;

use crate::workspace::{write, Workspace};

pub const DIR: &str = "modelDescription";

/// A generated modelDescription.xml and its FMU's identifier.
pub struct Generated {
    pub identifier: String,
    pub xml: String,
}

fn committed_path(ws: &Workspace, identifier: &str) -> PathBuf {
    ws.path(DIR).join(format!("{identifier}.xml"))
}

/// `cargo xtask xml`.
pub fn write_all(ws: &Workspace, generated: &[Generated]) -> Result<(), String> {
    for g in generated {
        let path = committed_path(ws, &g.identifier);
        write(&path, g.xml.as_bytes())?;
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
pub fn check_all(ws: &Workspace, generated: &[Generated]) -> Vec<String> {
    let mut problems = Vec::new();
    let mut expected_files = Vec::new();
    for g in generated {
        let path = committed_path(ws, &g.identifier);
        expected_files.push(path.clone());
        match std::fs::read_to_string(&path) {
            Err(e) => problems.push(format!("{}: cannot read ({e})", path.display())),
            Ok(committed) => {
                if let Some(diff) = first_difference(&committed, &g.xml) {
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
    problems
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

    #[test]
    fn check_reports_stale_missing_and_orphan_files() {
        let root = std::env::temp_dir().join(format!("xtask-xml-{}", std::process::id()));
        let ws = Workspace {
            root: root.clone(),
            target: root.join("target"),
        };
        let gen = |id: &str, xml: &str| Generated {
            identifier: id.into(),
            xml: xml.into(),
        };
        write_all(&ws, &[gen("A", "<a/>\n"), gen("Old", "<o/>\n")]).unwrap();
        assert!(check_all(&ws, &[gen("A", "<a/>\n"), gen("Old", "<o/>\n")]).is_empty());
        let problems = check_all(&ws, &[gen("A", "<A/>\n"), gen("B", "<b/>\n")]);
        assert_eq!(problems.len(), 3, "{problems:?}");
        assert!(problems[0].contains("A.xml differs"), "{problems:?}");
        assert!(problems[1].contains("B.xml: cannot read"), "{problems:?}");
        assert!(
            problems[2].contains("Old.xml: no FMU generates"),
            "{problems:?}"
        );
        std::fs::remove_dir_all(&root).unwrap();
    }
}
