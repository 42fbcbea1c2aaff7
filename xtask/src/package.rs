//! The `.fmu` archive: modelDescription.xml, one shared library per
//! platform under `binaries/<platform>/`, documentation/index.html; and
//! `target/fmu/binaries/<tuple>/`, every library built, by platform tuple.

use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::describe::Description;
use crate::platform::Platform;

/// A built library and the platform folder it goes into.
pub struct Binary {
    pub platform: Platform,
    pub path: PathBuf,
}

/// The archive's entries: (name, content, unix mode). A library of a
/// platform FMI 2.0 has no folder for (aarch64) is left out.
fn entries(
    identifier: &str,
    description: &Description,
    binaries: &[Binary],
) -> Result<Vec<(String, Vec<u8>, u32)>, String> {
    let mut out = vec![(
        "modelDescription.xml".to_owned(),
        description.xml.as_bytes().to_vec(),
        0o644,
    )];
    for b in binaries {
        let Some(folder) = b.platform.fmi2_folder() else {
            continue;
        };
        let data =
            std::fs::read(&b.path).map_err(|e| format!("cannot read {}: {e}", b.path.display()))?;
        let name = format!(
            "binaries/{folder}/{identifier}{}",
            b.platform.library_suffix()
        );
        out.push((name, data, 0o755));
    }
    out.push((
        "documentation/index.html".to_owned(),
        description.docs.as_bytes().to_vec(),
        0o644,
    ));
    Ok(out)
}

/// The FMI 3.0 archive's entries: its modelDescription.xml, its
/// `terminalsAndIcons/terminalsAndIcons.xml` if it has terminals, and
/// every library under `binaries/<tuple>/`.
fn entries3(
    identifier: &str,
    description: &Description,
    binaries: &[Binary],
) -> Result<Vec<(String, Vec<u8>, u32)>, String> {
    let mut out = vec![(
        "modelDescription.xml".to_owned(),
        description.xml3.as_bytes().to_vec(),
        0o644,
    )];
    if !description.terminals.is_empty() {
        out.push((
            "terminalsAndIcons/terminalsAndIcons.xml".to_owned(),
            description.terminals.as_bytes().to_vec(),
            0o644,
        ));
    }
    for b in binaries {
        let data =
            std::fs::read(&b.path).map_err(|e| format!("cannot read {}: {e}", b.path.display()))?;
        let name = format!(
            "binaries/{}/{identifier}{}",
            b.platform.tuple(),
            b.platform.library_suffix()
        );
        out.push((name, data, 0o755));
    }
    out.push((
        "documentation/index.html".to_owned(),
        description.docs.as_bytes().to_vec(),
        0o644,
    ));
    Ok(out)
}

/// Writes the FMI 2.0 archive `<out>`. Timestamps are fixed so the
/// archive depends on its content only.
pub fn write_fmu(
    out: &Path,
    identifier: &str,
    description: &Description,
    binaries: &[Binary],
) -> Result<(), String> {
    write_zip(out, entries(identifier, description, binaries)?)
}

/// Writes the FMI 3.0 archive `<out>` (same libraries, every platform by
/// its tuple).
pub fn write_fmu3(
    out: &Path,
    identifier: &str,
    description: &Description,
    binaries: &[Binary],
) -> Result<(), String> {
    write_zip(out, entries3(identifier, description, binaries)?)
}

fn write_zip(out: &Path, entries: Vec<(String, Vec<u8>, u32)>) -> Result<(), String> {
    crate::workspace::write_with(out, |file| {
        let mut zip = ZipWriter::new(file);
        let opts = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default());
        for (name, data, mode) in entries {
            zip.start_file(name.as_str(), opts.unix_permissions(mode))
                .map_err(|e| format!("zip {name}: {e}"))?;
            zip.write_all(&data)
                .map_err(|e| format!("zip {name}: {e}"))?;
        }
        zip.finish().map_err(|e| format!("zip: {e}"))?;
        Ok(())
    })
}

/// Copies every library to `<dir>/<tuple>/<identifier><suffix>`, the
/// layout of an FMI 3.0 FMU's `binaries/` folder.
pub fn copy_binaries(dir: &Path, identifier: &str, binaries: &[Binary]) -> Result<(), String> {
    for b in binaries {
        let to = dir
            .join(b.platform.tuple())
            .join(format!("{identifier}{}", b.platform.library_suffix()));
        let data =
            std::fs::read(&b.path).map_err(|e| format!("cannot read {}: {e}", b.path.display()))?;
        crate::workspace::write(&to, &data)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    #[test]
    fn archive_layout() {
        let dir = std::env::temp_dir().join(format!("xtask-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let so = dir.join("libx.so");
        let dll = dir.join("x.dll");
        let arm = dir.join("arm/libx.so");
        std::fs::create_dir_all(dir.join("arm")).unwrap();
        std::fs::write(&arm, b"\x7fELF arm").unwrap();
        std::fs::write(&so, b"\x7fELF fake").unwrap();
        std::fs::write(&dll, b"MZ fake").unwrap();
        let out = dir.join("fmu/X.fmu");
        let description = Description {
            xml: "<xml/>".into(),
            xml3: "<xml3/>".into(),
            terminals: "<terminals/>".into(),
            docs: "<html/>".into(),
        };
        let binaries = [
            Binary {
                platform: Platform::X86_64Linux,
                path: so,
            },
            Binary {
                platform: Platform::X86_64Windows,
                path: dll,
            },
            // FMI 2.0 has no folder for it: left out of the archive.
            Binary {
                platform: Platform::Aarch64Linux,
                path: arm,
            },
        ];
        write_fmu(&out, "X", &description, &binaries).unwrap();
        let mut z = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
        let mut names: Vec<String> = z.file_names().map(|n| n.unwrap().into_owned()).collect();
        names.sort();
        assert_eq!(
            names,
            [
                "binaries/linux64/X.so",
                "binaries/win64/X.dll",
                "documentation/index.html",
                "modelDescription.xml"
            ]
        );
        let mut s = String::new();
        z.by_name("modelDescription.xml")
            .unwrap()
            .read_to_string(&mut s)
            .unwrap();
        assert_eq!(s, "<xml/>");
        for (name, content) in [
            ("binaries/linux64/X.so", &b"\x7fELF fake"[..]),
            ("binaries/win64/X.dll", b"MZ fake"),
        ] {
            let mut b = Vec::new();
            z.by_name(name).unwrap().read_to_end(&mut b).unwrap();
            assert_eq!(b, content, "{name}");
        }
        // FMI 3.0: every library by its tuple, the FMI 3.0 XML.
        let out3 = dir.join("fmu/fmi3/X.fmu");
        write_fmu3(&out3, "X", &description, &binaries).unwrap();
        let mut z3 = zip::ZipArchive::new(std::fs::File::open(&out3).unwrap()).unwrap();
        let mut names3: Vec<String> = z3.file_names().map(|n| n.unwrap().into_owned()).collect();
        names3.sort();
        assert_eq!(
            names3,
            [
                "binaries/aarch64-linux/X.so",
                "binaries/x86_64-linux/X.so",
                "binaries/x86_64-windows/X.dll",
                "documentation/index.html",
                "modelDescription.xml",
                "terminalsAndIcons/terminalsAndIcons.xml"
            ]
        );
        let mut s3 = String::new();
        z3.by_name("modelDescription.xml")
            .unwrap()
            .read_to_string(&mut s3)
            .unwrap();
        assert_eq!(s3, "<xml3/>");
        // Without terminals: no terminalsAndIcons folder.
        let none = Description {
            xml: description.xml.clone(),
            xml3: description.xml3.clone(),
            terminals: String::new(),
            docs: description.docs.clone(),
        };
        write_fmu3(&out3, "X", &none, &binaries).unwrap();
        let z3 = zip::ZipArchive::new(std::fs::File::open(&out3).unwrap()).unwrap();
        assert!(!z3
            .file_names()
            .any(|n| n.unwrap().starts_with("terminalsAndIcons")));
        // Every library by its tuple.
        let all = dir.join("binaries");
        copy_binaries(&all, "X", &binaries).unwrap();
        assert_eq!(
            std::fs::read(all.join("aarch64-linux/X.so")).unwrap(),
            b"\x7fELF arm"
        );
        assert_eq!(
            std::fs::read(all.join("x86_64-windows/X.dll")).unwrap(),
            b"MZ fake"
        );
        // Same input, same bytes.
        let first = std::fs::read(&out).unwrap();
        write_fmu(&out, "X", &description, &binaries).unwrap();
        assert_eq!(std::fs::read(&out).unwrap(), first);
        // A missing library is an error naming it.
        let missing = [Binary {
            platform: Platform::X86_64Windows,
            path: dir.join("missing.dll"),
        }];
        let e = write_fmu(&out, "X", &description, &missing).unwrap_err();
        assert!(e.contains("missing.dll"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
