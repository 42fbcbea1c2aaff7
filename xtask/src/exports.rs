//! The export lists handed to the linker, so that an FMU's shared library
//! exports the FMI 2.0 functions and nothing else (no Rust internals).
//! rustc writes such a list itself, but cargo-zigbuild drops it for
//! Windows, where the linker would then export every symbol.

use std::path::{Path, PathBuf};

use fmi_export::FMI2_FUNCTIONS;

use crate::platform::Platform;
use crate::workspace::write;

/// GNU/LLVM version script for ELF: the FMI functions global, all else local.
pub fn version_script() -> String {
    let mut s = String::from("{\n  global:\n");
    for f in FMI2_FUNCTIONS {
        s.push_str(&format!("    {f};\n"));
    }
    s.push_str("  local:\n    *;\n};\n");
    s
}

/// Module-definition file for a Windows DLL.
pub fn module_definition() -> String {
    let mut s = String::from("EXPORTS\n");
    for f in FMI2_FUNCTIONS {
        s.push_str(&format!("    {f}\n"));
    }
    s
}

/// Writes the list for a zig build for `platform` under
/// `<target>/fmu-link/` and returns the rustc arguments that pass it to the
/// linker. (Native builds keep rustc's own list, which their linkers take.)
pub fn rustc_args(target: &Path, platform: Platform) -> Result<Vec<String>, String> {
    let dir = target.join("fmu-link");
    let file = |name: &str, text: String| -> Result<PathBuf, String> {
        let path = dir.join(name);
        write(&path, text.as_bytes())?;
        Ok(path)
    };
    Ok(match platform {
        Platform::Linux64 => {
            let map = file("fmi2-exports.map", version_script())?;
            vec![
                "-C".into(),
                format!("link-arg=-Wl,--version-script={}", map.display()),
            ]
        }
        // A .def file among the inputs, as zig cc and MinGW's ld take it.
        Platform::Win64 => {
            let def = file("fmi2-exports.def", module_definition())?;
            vec!["-C".into(), format!("link-arg={}", def.display())]
        }
        Platform::Darwin64 => Vec::new(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_name_every_fmi_function_once() {
        let map = version_script();
        let def = module_definition();
        for f in FMI2_FUNCTIONS {
            assert_eq!(map.matches(&format!(" {f};\n")).count(), 1, "{f}");
            assert_eq!(def.matches(&format!(" {f}\n")).count(), 1, "{f}");
        }
        assert!(map.trim_end().ends_with("local:\n    *;\n};"), "{map}");
        assert!(def.starts_with("EXPORTS\n"));
        assert_eq!(def.lines().count(), FMI2_FUNCTIONS.len() + 1);
    }
}
