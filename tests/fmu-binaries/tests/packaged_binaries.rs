//! The binaries in the packaged FMUs (`target/fmu/<id>.fmu`, one per
//! committed `modelDescription/<id>.xml`), read from their ELF and PE
//! headers:
//!
//! * each archive holds `binaries/linux64/<id>.so`,
//!   `binaries/win64/<id>.dll`, `binaries/darwin64/<id>.dylib` when the
//!   macOS libraries were built (`cargo xtask fmu` without `--platform`;
//!   the test command leaves them out for time), the committed
//!   modelDescription.xml, and no aarch64 library (FMI 2.0 has no folder
//!   for one); the aarch64 and arm64 libraries are read from
//!   `target/fmu/binaries/<tuple>/`;
//! * each FMI 3.0 archive (`target/fmu/fmi3/<id>.fmu`) holds the
//!   committed `modelDescription/fmi3/<id>.xml` and every library built,
//!   by its platform tuple, byte for byte the FMI 2.0 archive's;
//! * every library exports exactly the FMI 2.0 and the FMI 3.0 functions;
//! * the Linux libraries (x86_64, aarch64) bind no symbol to a glibc
//!   version newer than 2.17 and need only glibc's libraries (and
//!   libgcc_s), with no run path;
//! * the win64 DLL imports only system DLLs of Windows 10 and later;
//! * the macOS libraries (x86_64, arm64), where built, load libSystem alone, are known
//!   as `@rpath/<id>.dylib`, say macOS 10.12 (x86_64) and 11.0 (arm64),
//!   the oldest Rust supports, and the arm64 one carries the ad-hoc code
//!   signature Apple silicon requires. They were not run on a Mac;
//! * none names a folder of the machine that built it (source paths in
//!   panic messages are remapped to `fmu/...` and `crates/...`).
//!
//! Needs `cargo xtask fmu`. Writes what it found to
//! `target/test-reports/binaries_*.txt`.

use std::collections::BTreeSet;
use std::io::Read;
use std::path::{Path, PathBuf};

use fmi_export::{FMI2_FUNCTIONS, FMI3_FUNCTIONS};
use fmu_binary_checks::elf::ElfLibrary;
use fmu_binary_checks::glibc;
use fmu_binary_checks::macho::MachOLibrary;
use fmu_binary_checks::pe::PeLibrary;

/// The oldest glibc the linux64 libraries must load on (CentOS/RHEL 7).
const GLIBC_FLOOR: &str = "2.17";

/// What a Linux library may need: glibc's own libraries (the dynamic
/// loader of either architecture) and libgcc_s.
const LINUX_SYSTEM_LIBRARIES: [&str; 8] = [
    "libc.so.6",
    "libm.so.6",
    "libpthread.so.0",
    "libdl.so.2",
    "librt.so.1",
    "ld-linux-x86-64.so.2",
    "ld-linux-aarch64.so.1",
    "libgcc_s.so.1",
];

/// The Linux libraries: (folder, where it comes from, ELF machine).
const LINUX: [(&str, Source, u16); 2] = [
    ("linux64", Source::Archive, object::elf::EM_X86_64),
    ("aarch64-linux", Source::Built, object::elf::EM_AARCH64),
];

/// A macOS version (major, minor, patch).
type MacOs = (u32, u32, u32);

/// The macOS libraries: (folder, where it comes from, CPU type, minimum
/// macOS).
const DARWIN: [(&str, Source, u32, MacOs); 2] = [
    (
        "darwin64",
        Source::Archive,
        object::macho::CPU_TYPE_X86_64,
        (10, 12, 0),
    ),
    (
        "aarch64-darwin",
        Source::Built,
        object::macho::CPU_TYPE_ARM64,
        (11, 0, 0),
    ),
];

/// A library in the FMI 2.0 archive, or one FMI 2.0 has no folder for,
/// as `cargo xtask fmu` leaves it in `target/fmu/binaries/<tuple>/`.
#[derive(Clone, Copy)]
enum Source {
    Archive,
    Built,
}

/// What a win64 DLL may import: DLLs every Windows 10 has (the Universal
/// CRT and the API sets by prefix).
const WINDOWS_SYSTEM_DLLS: [&str; 7] = [
    "kernel32.dll",
    "ntdll.dll",
    "advapi32.dll",
    "bcryptprimitives.dll",
    "userenv.dll",
    "ws2_32.dll",
    "ucrtbase.dll",
];
const WINDOWS_API_SET_PREFIXES: [&str; 2] = ["api-ms-win-crt-", "api-ms-win-core-"];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The identifiers of the committed modelDescription/*.xml.
fn identifiers() -> Vec<String> {
    let mut ids: Vec<String> = std::fs::read_dir(root().join("modelDescription"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "xml"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    ids.sort();
    assert!(!ids.is_empty(), "no modelDescription/*.xml");
    ids
}

fn archive(id: &str) -> zip::ZipArchive<std::fs::File> {
    let path = root().join("target/fmu").join(format!("{id}.fmu"));
    let file = std::fs::File::open(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (build it with `cargo xtask fmu`)", path.display()));
    zip::ZipArchive::new(file).unwrap()
}

fn entry(id: &str, name: &str) -> Vec<u8> {
    let mut z = archive(id);
    let mut f = z
        .by_name(name)
        .unwrap_or_else(|e| panic!("{id}.fmu has no {name}: {e}"));
    let mut data = Vec::new();
    f.read_to_end(&mut data).unwrap();
    data
}

fn library(id: &str, folder: &str, source: Source, ext: &str) -> Vec<u8> {
    match source {
        Source::Archive => entry(id, &format!("binaries/{folder}/{id}.{ext}")),
        Source::Built => {
            let path = root()
                .join("target/fmu/binaries")
                .join(folder)
                .join(format!("{id}.{ext}"));
            std::fs::read(&path).unwrap_or_else(|e| {
                panic!("{}: {e} (build it with `cargo xtask fmu`)", path.display())
            })
        }
    }
}

fn elf(id: &str, folder: &str, source: Source) -> ElfLibrary {
    ElfLibrary::parse(&library(id, folder, source, "so")).unwrap()
}

fn macho(id: &str, folder: &str, source: Source) -> MachOLibrary {
    MachOLibrary::parse(&library(id, folder, source, "dylib")).unwrap()
}

fn win64(id: &str) -> PeLibrary {
    PeLibrary::parse(&entry(id, &format!("binaries/win64/{id}.dll"))).unwrap()
}

fn fmi_functions() -> BTreeSet<String> {
    FMI2_FUNCTIONS
        .iter()
        .chain(FMI3_FUNCTIONS.iter())
        .map(|s| (*s).to_owned())
        .collect()
}

/// Whether the macOS libraries of `id` were built (a release build by
/// `cargo xtask fmu`; the test command builds the other platforms only).
fn darwin_built(id: &str) -> bool {
    let built = |tuple: &str| {
        root()
            .join("target/fmu/binaries")
            .join(tuple)
            .join(format!("{id}.dylib"))
            .is_file()
    };
    let (x86, arm) = (built("x86_64-darwin"), built("aarch64-darwin"));
    assert_eq!(x86, arm, "{id}: one macOS library without the other");
    x86
}

fn fmi3_archive(id: &str) -> zip::ZipArchive<std::fs::File> {
    let path = root().join("target/fmu/fmi3").join(format!("{id}.fmu"));
    let file = std::fs::File::open(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (build it with `cargo xtask fmu`)", path.display()));
    zip::ZipArchive::new(file).unwrap()
}

fn read_entry(z: &mut zip::ZipArchive<std::fs::File>, name: &str) -> Vec<u8> {
    let mut f = z.by_name(name).unwrap_or_else(|e| panic!("no {name}: {e}"));
    let mut data = Vec::new();
    f.read_to_end(&mut data).unwrap();
    data
}

#[test]
fn fmi3_archives_carry_every_library_by_tuple_and_the_committed_xml() {
    for id in identifiers() {
        let mut z = fmi3_archive(&id);
        let names: BTreeSet<String> = z.file_names().map(|n| n.unwrap().into_owned()).collect();
        let mut expected: BTreeSet<String> = [
            "modelDescription.xml".to_owned(),
            "documentation/index.html".to_owned(),
            format!("binaries/x86_64-linux/{id}.so"),
            format!("binaries/aarch64-linux/{id}.so"),
            format!("binaries/x86_64-windows/{id}.dll"),
        ]
        .into();
        if darwin_built(&id) {
            expected.insert(format!("binaries/x86_64-darwin/{id}.dylib"));
            expected.insert(format!("binaries/aarch64-darwin/{id}.dylib"));
        }
        // Terminals where the FMU declares them, as committed.
        let terminals = root().join(format!("modelDescription/fmi3/{id}.terminalsAndIcons.xml"));
        if terminals.exists() {
            expected.insert("terminalsAndIcons/terminalsAndIcons.xml".to_owned());
        }
        assert_eq!(names, expected, "fmi3/{id}.fmu");
        if terminals.exists() {
            assert!(
                read_entry(&mut z, "terminalsAndIcons/terminalsAndIcons.xml")
                    == std::fs::read(&terminals).unwrap(),
                "fmi3/{id}.fmu: its terminalsAndIcons.xml is not the committed one"
            );
        }
        let committed =
            std::fs::read(root().join(format!("modelDescription/fmi3/{id}.xml"))).unwrap();
        assert!(
            read_entry(&mut z, "modelDescription.xml") == committed,
            "fmi3/{id}.fmu: its modelDescription.xml is not the committed one"
        );
        // One library for both standards.
        for (fmi2, fmi3) in [
            (
                format!("binaries/linux64/{id}.so"),
                format!("binaries/x86_64-linux/{id}.so"),
            ),
            (
                format!("binaries/win64/{id}.dll"),
                format!("binaries/x86_64-windows/{id}.dll"),
            ),
        ] {
            assert!(
                entry(&id, &fmi2) == read_entry(&mut z, &fmi3),
                "{id}: {fmi3} is not the FMI 2.0 archive's {fmi2}"
            );
        }
    }
}

/// The exported names, each once, as a set.
fn exported_set(id: &str, platform: &str, exports: &[String]) -> BTreeSet<String> {
    let set: BTreeSet<String> = exports.iter().cloned().collect();
    assert_eq!(
        set.len(),
        exports.len(),
        "{id} {platform}: an export appears twice"
    );
    set
}

#[test]
fn archives_carry_linux64_win64_darwin64_and_the_committed_xml() {
    for id in identifiers() {
        let names: BTreeSet<String> = archive(&id)
            .file_names()
            .map(|n| n.unwrap().into_owned())
            .collect();
        let expected: BTreeSet<String> = [
            "modelDescription.xml".to_owned(),
            "documentation/index.html".to_owned(),
            format!("binaries/linux64/{id}.so"),
            format!("binaries/win64/{id}.dll"),
        ]
        .into();
        let mut expected = expected;
        if darwin_built(&id) {
            expected.insert(format!("binaries/darwin64/{id}.dylib"));
        }
        assert_eq!(names, expected, "{id}.fmu");
        let committed = std::fs::read(root().join(format!("modelDescription/{id}.xml"))).unwrap();
        assert!(
            entry(&id, "modelDescription.xml") == committed,
            "{id}.fmu: its modelDescription.xml is not the committed one"
        );
    }
}

#[test]
fn linux_libraries_export_exactly_the_fmi_functions() {
    for id in identifiers() {
        for (folder, source, machine) in LINUX {
            let lib = elf(&id, folder, source);
            assert_eq!(lib.machine, machine, "{id} {folder}: other machine");
            assert_eq!(
                lib.file_type,
                object::elf::ET_DYN,
                "{id} {folder}: not a shared object"
            );
            assert_eq!(
                exported_set(&id, folder, &lib.exports),
                fmi_functions(),
                "{id} {folder}"
            );
        }
    }
}

#[test]
fn darwin_libraries_export_the_fmi_functions_and_load_libsystem_alone() {
    let mut report = String::new();
    for id in identifiers() {
        if !darwin_built(&id) {
            report.push_str(&format!(
                "{id}: macOS libraries not built (the test command leaves them out; `cargo xtask fmu` builds them)\n"
            ));
            continue;
        }
        for (folder, source, cpu, minimum) in DARWIN {
            let lib = macho(&id, folder, source);
            assert_eq!(lib.cpu_type, cpu, "{id} {folder}: other CPU");
            assert_eq!(
                lib.file_type,
                object::macho::MH_DYLIB,
                "{id} {folder}: not a dynamic library"
            );
            assert_eq!(
                exported_set(&id, folder, &lib.exports),
                fmi_functions(),
                "{id} {folder}"
            );
            assert_eq!(
                lib.loaded_dylibs,
                ["/usr/lib/libSystem.B.dylib"],
                "{id} {folder}"
            );
            assert_eq!(
                lib.install_name.as_deref(),
                Some(format!("@rpath/{id}.dylib").as_str()),
                "{id} {folder}: install name"
            );
            assert!(lib.run_paths.is_empty(), "{id} {folder}: run path");
            assert_eq!(
                lib.minimum_os,
                Some(minimum),
                "{id} {folder}: minimum macOS"
            );
            // Apple silicon runs no unsigned code; x86_64 needs none.
            assert_eq!(
                lib.code_signature,
                cpu == object::macho::CPU_TYPE_ARM64,
                "{id} {folder}: code signature"
            );
            let (major, minor, _) = minimum;
            report.push_str(&format!(
                "{id}.dylib ({folder}): loads {}; macOS {major}.{minor} or later; signed {}\n",
                lib.loaded_dylibs.join(", "),
                lib.code_signature
            ));
        }
    }
    write_report("binaries_darwin.txt", &report);
}

#[test]
fn win64_dlls_export_exactly_the_fmi_functions() {
    for id in identifiers() {
        let dll = win64(&id);
        assert_eq!(
            dll.machine,
            object::pe::IMAGE_FILE_MACHINE_AMD64,
            "{id}: not x64"
        );
        assert!(dll.is_dll, "{id}: not a DLL");
        assert_eq!(
            exported_set(&id, "win64", &dll.exports),
            fmi_functions(),
            "{id}"
        );
    }
}

#[test]
fn linux_libraries_need_glibc_2_17_and_system_libraries_only() {
    let floor = glibc::parse(GLIBC_FLOOR);
    let mut report = String::new();
    for (id, folder, source) in identifiers()
        .into_iter()
        .flat_map(|id| LINUX.map(|(f, s, _)| (id.clone(), f, s)))
    {
        let lib = elf(&id, folder, source);
        for n in &lib.needed {
            assert!(
                LINUX_SYSTEM_LIBRARIES.contains(&n.as_str()),
                "{id}: needs {n}, not a system library"
            );
        }
        assert!(
            lib.run_paths.is_empty(),
            "{id}: run path {:?}",
            lib.run_paths
        );
        let mut newest: Option<(Vec<u32>, String)> = None;
        for (symbol, version) in &lib.versioned_imports {
            if let Some(v) = glibc::version(version) {
                assert!(
                    v <= floor,
                    "{id}: {symbol}@{version} is newer than glibc {GLIBC_FLOOR}"
                );
                if newest.as_ref().is_none_or(|(n, _)| v > *n) {
                    newest = Some((v, format!("{symbol}@{version}")));
                }
            } else {
                assert!(
                    version.starts_with("GCC_"),
                    "{id}: {symbol}@{version} is neither glibc nor libgcc"
                );
            }
        }
        let (_, newest) = newest.unwrap_or_else(|| panic!("{id}: no glibc-versioned symbol"));
        report.push_str(&format!(
            "{id}.so ({folder}): needs {}; newest glibc symbol {newest}\n",
            lib.needed.join(", ")
        ));
    }
    write_report("binaries_linux.txt", &report);
}

#[test]
fn win64_dlls_import_system_dlls_only() {
    let mut report = String::new();
    for id in identifiers() {
        let dll = win64(&id);
        assert!(!dll.imported_dlls.is_empty(), "{id}: imports nothing?");
        for name in &dll.imported_dlls {
            let lower = name.to_ascii_lowercase();
            assert!(
                WINDOWS_SYSTEM_DLLS.contains(&lower.as_str())
                    || WINDOWS_API_SET_PREFIXES
                        .iter()
                        .any(|p| lower.starts_with(p)),
                "{id}: imports {name}, not a system DLL"
            );
        }
        report.push_str(&format!(
            "{id}.dll imports {}\n",
            dll.imported_dlls.join(", ")
        ));
    }
    write_report("binaries_win64.txt", &report);
}

/// Whether `needle` occurs in `haystack`.
fn contains(haystack: &[u8], needle: &[u8]) -> bool {
    !needle.is_empty() && haystack.windows(needle.len()).any(|w| w == needle)
}

#[test]
fn binaries_name_no_folder_of_the_build_machine() {
    let root = std::fs::canonicalize(root()).unwrap();
    let mut folders = vec![root.display().to_string()];
    if let Some(home) = std::env::var_os("CARGO_HOME")
        .or_else(|| std::env::var_os("HOME").map(|h| Path::new(&h).join(".cargo").into_os_string()))
    {
        folders.push(Path::new(&home).join("registry").display().to_string());
    }
    for id in identifiers() {
        for (platform, source, ext) in [
            ("linux64", Source::Archive, "so"),
            ("win64", Source::Archive, "dll"),
            ("darwin64", Source::Archive, "dylib"),
            ("aarch64-linux", Source::Built, "so"),
            ("aarch64-darwin", Source::Built, "dylib"),
        ] {
            if ext == "dylib" && !darwin_built(&id) {
                continue;
            }
            let bytes = library(&id, platform, source, ext);
            for folder in &folders {
                assert!(
                    !contains(&bytes, folder.as_bytes()),
                    "{id} {platform}: the binary names the build folder {folder}"
                );
            }
            // The remapped names are there: the check above looks at the
            // right thing.
            assert!(
                contains(&bytes, b"crates/"),
                "{id} {platform}: no remapped dependency path"
            );
        }
    }
}

fn write_report(name: &str, text: &str) {
    let dir = root().join("target/test-reports");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(name), text).unwrap();
    println!("{text}");
}
