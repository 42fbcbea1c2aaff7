//! A PE (Windows) DLL's interface: the names in its export table and the
//! DLLs it imports from.

use object::pe;
use object::read::pe::PeFile64;
use object::Object;

pub struct PeLibrary {
    pub machine: u16,
    pub is_dll: bool,
    pub exports: Vec<String>,
    /// Imported DLL names, as written in the import table, each once.
    pub imported_dlls: Vec<String>,
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

impl PeLibrary {
    pub fn parse(data: &[u8]) -> Result<PeLibrary, String> {
        let e = |err: object::Error| err.to_string();
        let file = PeFile64::parse(data).map_err(e)?;
        let header = &file.nt_headers().file_header;
        let characteristics = header.characteristics.get(object::LittleEndian);
        let exports = file
            .exports()
            .map_err(e)?
            .iter()
            .map(|x| text(x.name()))
            .collect();
        let mut imported_dlls: Vec<String> = Vec::new();
        for import in file.imports().map_err(e)? {
            let dll = text(import.library());
            if !imported_dlls.contains(&dll) {
                imported_dlls.push(dll);
            }
        }
        Ok(PeLibrary {
            machine: header.machine.get(object::LittleEndian),
            is_dll: characteristics & pe::IMAGE_FILE_DLL != 0,
            exports,
            imported_dlls,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_what_is_not_a_pe_file() {
        assert!(PeLibrary::parse(b"\x7fELF not a PE file").is_err());
    }
}
