//! The `.fmu` archive: modelDescription.xml, the shared library under
//! `binaries/<platform>/`, documentation/index.html.

use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::fmus::Fmu;
use crate::workspace::{build_release, Workspace};

/// FMI 2.0 platform folder of the running platform.
pub fn platform() -> Result<&'static str, String> {
    use std::env::consts::{ARCH, OS};
    match (OS, ARCH) {
        ("linux", "x86_64") => Ok("linux64"),
        ("linux", "x86") => Ok("linux32"),
        ("windows", "x86_64") => Ok("win64"),
        ("macos", "x86_64") => Ok("darwin64"),
        (os, arch) => Err(format!(
            "FMI 2.0 defines no binaries folder for {os}/{arch}"
        )),
    }
}

/// Writes `<out>` from already generated parts. Timestamps are fixed so the
/// archive depends on its content only.
pub fn write_fmu(
    out: &Path,
    xml: &str,
    library: &Path,
    identifier: &str,
    docs: &str,
) -> Result<(), String> {
    let lib =
        std::fs::read(library).map_err(|e| format!("cannot read {}: {e}", library.display()))?;
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    let file =
        std::fs::File::create(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let mut zip = ZipWriter::new(file);
    let opts = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default());
    let ext = std::env::consts::DLL_SUFFIX;
    let entries: [(String, &[u8], u32); 3] = [
        ("modelDescription.xml".into(), xml.as_bytes(), 0o644),
        (
            format!("binaries/{}/{identifier}{ext}", platform()?),
            &lib,
            0o755,
        ),
        ("documentation/index.html".into(), docs.as_bytes(), 0o644),
    ];
    for (name, data, mode) in entries {
        zip.start_file(name.as_str(), opts.unix_permissions(mode))
            .map_err(|e| format!("zip {name}: {e}"))?;
        zip.write_all(data)
            .map_err(|e| format!("zip {name}: {e}"))?;
    }
    zip.finish()
        .map_err(|e| format!("zip {}: {e}", out.display()))?;
    Ok(())
}

/// Builds and packages one FMU; returns the archive's path.
pub fn package(ws: &Workspace, fmu: &Fmu) -> Result<PathBuf, String> {
    let id = fmu.model_identifier()?;
    build_release(ws, fmu.package, fmu.manifest)?;
    let library = ws.target.join("release").join(fmu.library_file());
    let out = ws.target.join("fmu").join(format!("{id}.fmu"));
    write_fmu(&out, &(fmu.xml)(), &library, &id, &(fmu.docs)())?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    #[test]
    fn archive_layout() {
        let dir = std::env::temp_dir().join(format!("xtask-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let lib = dir.join("libx.so");
        std::fs::write(&lib, b"\x7fELF fake").unwrap();
        let out = dir.join("fmu/X.fmu");
        if platform().is_err() {
            return assert!(write_fmu(&out, "<xml/>", &lib, "X", "<html/>").is_err());
        }
        write_fmu(&out, "<xml/>", &lib, "X", "<html/>").unwrap();
        let mut z = zip::ZipArchive::new(std::fs::File::open(&out).unwrap()).unwrap();
        let mut names: Vec<String> = z.file_names().map(|n| n.unwrap().into_owned()).collect();
        names.sort();
        let so = format!(
            "binaries/{}/X{}",
            platform().unwrap(),
            std::env::consts::DLL_SUFFIX
        );
        assert_eq!(
            names,
            vec![
                so.clone(),
                "documentation/index.html".into(),
                "modelDescription.xml".into()
            ]
        );
        let mut s = String::new();
        z.by_name("modelDescription.xml")
            .unwrap()
            .read_to_string(&mut s)
            .unwrap();
        assert_eq!(s, "<xml/>");
        let mut b = Vec::new();
        z.by_name(&so).unwrap().read_to_end(&mut b).unwrap();
        assert_eq!(b, b"\x7fELF fake");
        // Same input, same bytes.
        let first = std::fs::read(&out).unwrap();
        write_fmu(&out, "<xml/>", &lib, "X", "<html/>").unwrap();
        assert_eq!(std::fs::read(&out).unwrap(), first);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
