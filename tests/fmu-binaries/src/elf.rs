//! An ELF shared library's dynamic interface: the symbols it exports, the
//! libraries it needs (`DT_NEEDED`), its run paths, and the version each
//! imported symbol is bound to.

use object::elf;
use object::read::elf::{ElfFile64, FileHeader, Sym};
use object::{Endianness, Object};

pub struct ElfLibrary {
    pub machine: u16,
    pub file_type: u16,
    pub exports: Vec<String>,
    pub needed: Vec<String>,
    pub run_paths: Vec<String>,
    /// (symbol, version) of every imported symbol bound to a version.
    pub versioned_imports: Vec<(String, String)>,
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

impl ElfLibrary {
    pub fn parse(data: &[u8]) -> Result<ElfLibrary, String> {
        let e = |err: object::Error| err.to_string();
        let file = ElfFile64::<Endianness>::parse(data).map_err(e)?;
        let endian = file.endian();
        let header = file.elf_header();
        let exports = file
            .exports()
            .map_err(e)?
            .iter()
            .map(|x| text(x.name()))
            .collect();

        let sections = file.elf_section_table();
        let dynamic = sections.dynamic_table(endian, data).map_err(e)?;
        let (mut needed, mut run_paths) = (Vec::new(), Vec::new());
        for d in dynamic.iter() {
            let list = match d.tag {
                elf::DT_NEEDED => &mut needed,
                elf::DT_RPATH | elf::DT_RUNPATH => &mut run_paths,
                _ => continue,
            };
            list.push(text(dynamic.string(d).map_err(e)?));
        }

        let mut versioned_imports = Vec::new();
        if let Some(versions) = sections.versions(endian, data).map_err(e)? {
            let symbols = file.elf_dynamic_symbol_table();
            for (index, sym) in symbols.enumerate() {
                if !sym.is_undefined(endian) {
                    continue;
                }
                let name = text(sym.name(endian, symbols.strings()).map_err(e)?);
                let v = versions.version_index(endian, index);
                if let Some(version) = versions.version(v).map_err(e)? {
                    versioned_imports.push((name, text(version.name())));
                }
            }
        }
        Ok(ElfLibrary {
            machine: header.e_machine(endian),
            file_type: header.e_type(endian),
            exports,
            needed,
            run_paths,
            versioned_imports,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// This test binary is itself a glibc ELF file.
    #[test]
    fn reads_this_test_binary() {
        if !cfg!(all(
            target_os = "linux",
            target_arch = "x86_64",
            target_env = "gnu"
        )) {
            return;
        }
        let data = std::fs::read(std::env::current_exe().unwrap()).unwrap();
        let lib = ElfLibrary::parse(&data).unwrap();
        assert_eq!(lib.machine, elf::EM_X86_64);
        assert!(
            lib.needed.iter().any(|n| n == "libc.so.6"),
            "{:?}",
            lib.needed
        );
        assert!(
            lib.versioned_imports
                .iter()
                .any(|(_, v)| v.starts_with("GLIBC_2.")),
            "{:?}",
            lib.versioned_imports
        );
        assert!(ElfLibrary::parse(b"MZ not an ELF file").is_err());
    }
}
