//! The export lists handed to the linker, so that an FMU's shared library
//! exports the FMI functions and nothing else (no Rust internals).
//! rustc writes such a list itself, but cargo-zigbuild drops it for
//! Windows, where the linker would then export every symbol. Linux builds
//! keep rustc's version script (zig's linker takes it; the packaged-binary
//! tests check that exactly the FMI functions are exported), so their
//! libraries are built with the same rustc arguments as the describe
//! binaries that share their target folder. macOS builds keep rustc's list
//! too (rust-lld takes it) and get their install name here.

use std::path::{Path, PathBuf};

use fmi_export::{FMI2_FUNCTIONS, FMI3_FUNCTIONS};

use crate::platform::Platform;
use crate::workspace::write;

/// Every C function an FMU's library exports: the FMI 2.0 and the FMI 3.0
/// ones (one library serves both standards).
pub fn functions() -> impl Iterator<Item = &'static str> {
    FMI2_FUNCTIONS.iter().chain(FMI3_FUNCTIONS.iter()).copied()
}

/// Module-definition file for a Windows DLL.
pub fn module_definition() -> String {
    let mut s = String::from("EXPORTS\n");
    for f in functions() {
        s.push_str(&format!("    {f}\n"));
    }
    s
}

/// The rustc arguments of a cross build of the FMU `identifier` for
/// `platform`; the lists are written under `<target>/fmu-link/`. (Native
/// builds keep rustc's own list, which their linkers take.)
pub fn rustc_args(
    target: &Path,
    platform: Platform,
    identifier: &str,
) -> Result<Vec<String>, String> {
    let dir = target.join("fmu-link");
    let file = |name: &str, text: String| -> Result<PathBuf, String> {
        let path = dir.join(name);
        write(&path, text.as_bytes())?;
        Ok(path)
    };
    let link_arg = |a: String| vec!["-C".to_owned(), format!("link-arg={a}")];
    Ok(match platform {
        Platform::X86_64Linux | Platform::Aarch64Linux => Vec::new(),
        // A .def file among the inputs, as zig cc and MinGW's ld take it.
        Platform::X86_64Windows => {
            let def = file("fmi-exports.def", module_definition())?;
            link_arg(def.display().to_string())
        }
        // The name the library is known by once loaded: its own file name
        // in the FMU, not the build folder's path.
        Platform::X86_64Darwin | Platform::Aarch64Darwin => {
            let mut a = link_arg("-install_name".into());
            a.extend(link_arg(format!("@rpath/{identifier}.dylib")));
            a
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_name_every_fmi_function_once() {
        let def = module_definition();
        for f in functions() {
            assert_eq!(def.matches(&format!(" {f}\n")).count(), 1, "{f}");
        }
        assert!(def.starts_with("EXPORTS\n"));
        assert_eq!(def.lines().count(), functions().count() + 1);
    }

    #[test]
    fn darwin_libraries_are_named_after_the_fmu() {
        let dir = std::env::temp_dir().join(format!("xtask-exports-{}", std::process::id()));
        let a = rustc_args(&dir, Platform::Aarch64Darwin, "Plant").unwrap();
        assert_eq!(
            a,
            [
                "-C",
                "link-arg=-install_name",
                "-C",
                "link-arg=@rpath/Plant.dylib"
            ]
        );
        // Linux keeps rustc's own arguments: the describe binaries share
        // the libraries' compilation.
        assert!(rustc_args(&dir, Platform::Aarch64Linux, "Plant")
            .unwrap()
            .is_empty());
        let w = rustc_args(&dir, Platform::X86_64Windows, "Plant").unwrap();
        assert!(w[1].ends_with("fmi-exports.def"), "{w:?}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
