//! A Mach-O (macOS) dynamic library's interface: what it exports, the
//! libraries it loads, its install name, the oldest macOS it says it runs
//! on and whether it is code-signed.

use object::macho;
use object::read::macho::{LoadCommandVariant, MachOFile64};
use object::{Endianness, Object, ObjectSymbol};

pub struct MachOLibrary {
    pub cpu_type: u32,
    pub file_type: u32,
    /// Exported names without the leading underscore of C symbols.
    pub exports: Vec<String>,
    /// LC_LOAD_DYLIB (and weak, re-export, ...) names.
    pub loaded_dylibs: Vec<String>,
    /// LC_ID_DYLIB.
    pub install_name: Option<String>,
    pub run_paths: Vec<String>,
    /// From LC_BUILD_VERSION or LC_VERSION_MIN_MACOSX: (major, minor, patch).
    pub minimum_os: Option<(u32, u32, u32)>,
    pub code_signature: bool,
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// `xxxx.yy.zz` packed in nibbles, as Mach-O writes versions.
fn version(v: u32) -> (u32, u32, u32) {
    (v >> 16, (v >> 8) & 0xff, v & 0xff)
}

impl MachOLibrary {
    pub fn parse(data: &[u8]) -> Result<MachOLibrary, String> {
        let e = |err: object::Error| err.to_string();
        let file = MachOFile64::<Endianness>::parse(data).map_err(e)?;
        let endian = file.endian();
        let header = file.macho_header();
        let mut lib = MachOLibrary {
            cpu_type: header.cputype.get(endian),
            file_type: header.filetype.get(endian),
            exports: Vec::new(),
            loaded_dylibs: Vec::new(),
            install_name: None,
            run_paths: Vec::new(),
            minimum_os: None,
            code_signature: false,
        };
        for symbol in file.symbols() {
            if symbol.is_global() && symbol.is_definition() {
                let name = symbol.name().map_err(e)?;
                lib.exports
                    .push(name.strip_prefix('_').unwrap_or(name).to_owned());
            }
        }
        let mut commands = file.macho_load_commands().map_err(e)?;
        while let Some(command) = commands.next().map_err(e)? {
            match command.variant().map_err(e)? {
                LoadCommandVariant::Dylib(d) => lib
                    .loaded_dylibs
                    .push(text(command.string(endian, d.dylib.name).map_err(e)?)),
                LoadCommandVariant::IdDylib(d) => {
                    lib.install_name = Some(text(command.string(endian, d.dylib.name).map_err(e)?))
                }
                LoadCommandVariant::Rpath(r) => lib
                    .run_paths
                    .push(text(command.string(endian, r.path).map_err(e)?)),
                LoadCommandVariant::BuildVersion(b)
                    if b.platform.get(endian) == macho::PLATFORM_MACOS =>
                {
                    lib.minimum_os = Some(version(b.minos.get(endian)))
                }
                LoadCommandVariant::VersionMin(v)
                    if command.cmd() == macho::LC_VERSION_MIN_MACOSX =>
                {
                    lib.minimum_os = Some(version(v.version.get(endian)))
                }
                LoadCommandVariant::LinkeditData(_)
                    if command.cmd() == macho::LC_CODE_SIGNATURE =>
                {
                    lib.code_signature = true
                }
                _ => {}
            }
        }
        Ok(lib)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_what_is_not_a_macho_file() {
        assert!(MachOLibrary::parse(b"\x7fELF not a Mach-O file").is_err());
    }

    #[test]
    fn versions_unpack() {
        assert_eq!(version(0x000a_0c00), (10, 12, 0));
        assert_eq!(version(0x000b_0000), (11, 0, 0));
    }
}
