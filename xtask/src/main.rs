//! Project tasks (`cargo xtask <task>`):
//!
//! * `fmu [--demo] [--platform x86_64-linux,x86_64-windows,...]`: build
//!   every FMU crate (the packages with `[package.metadata.fmu]`) for each
//!   platform and package `target/fmu/<modelIdentifier>.fmu` (`--demo`: the
//!   export layer's reference FMU instead), with the platforms FMI 2.0 has
//!   folders for; every library also goes to
//!   `target/fmu/binaries/<tuple>/<modelIdentifier>.<ext>`. Default
//!   platforms on x86_64 Linux: x86_64-linux and aarch64-linux (glibc
//!   2.17), x86_64-windows, x86_64-darwin and aarch64-darwin; this
//!   machine's platform elsewhere.
//! * `xml`: write `modelDescription/<modelIdentifier>.xml` and
//!   `modelDescription/fmi3/<modelIdentifier>.xml` (and, for an FMU with
//!   terminals, `modelDescription/fmi3/<modelIdentifier>.terminalsAndIcons.xml`),
//!   the committed copies of the generated XML.
//! * `check-xml`: fail if the committed copies differ from the generated XML.
//! * `cross <platform> <cargo command> [args]`: run a cargo command (e.g.
//!   `build --release -p x`) with the toolchain that builds the FMUs for that
//!   platform.
//!
//! The XML and documentation come from each FMU's describe binary, built
//! for this machine; this tool links no FMU crate.

mod darwin;
mod describe;
mod exports;
mod fmus;
mod libraries;
mod package;
mod platform;
mod workspace;
mod xml_files;
mod zigbuild;

use std::path::PathBuf;
use std::process::ExitCode;

use fmus::FmuSet;
use package::Binary;
use platform::Platform;
use workspace::{run, Workspace};
use xml_files::Generated;

const USAGE: &str = "usage: cargo xtask <fmu [--demo] [--platform x86_64-linux,aarch64-linux,x86_64-windows,x86_64-darwin,aarch64-darwin] | xml | check-xml | cross <platform> <cargo command> [args]>";

struct FmuOptions {
    demo: bool,
    platforms: Vec<Platform>,
}

fn fmu_options(args: &[&str]) -> Result<FmuOptions, String> {
    let mut demo = false;
    let mut platforms = None;
    let mut rest = args.iter();
    while let Some(&a) = rest.next() {
        match a {
            "--demo" => demo = true,
            "--platform" => {
                let list = rest.next().ok_or(USAGE)?;
                platforms = Some(platform::parse_list(list)?);
            }
            _ => return Err(USAGE.to_owned()),
        }
    }
    Ok(FmuOptions {
        demo,
        platforms: match platforms {
            Some(p) => p,
            None => Platform::defaults()?,
        },
    })
}

/// Builds and runs the describe binaries of `set`.
fn describe_all(ws: &Workspace, set: &FmuSet) -> Result<Vec<describe::Description>, String> {
    let dir = describe::build(ws, set)?;
    set.fmus
        .iter()
        .map(|f| describe::describe(&dir, f))
        .collect()
}

/// `cargo xtask fmu`: returns the archives written.
fn package_all(ws: &Workspace, opts: &FmuOptions) -> Result<Vec<PathBuf>, String> {
    // Refuse a platform this machine cannot build before building anything.
    for p in &opts.platforms {
        p.toolchain()?;
    }
    let set = fmus::discover(None, opts.demo)?;
    if set.fmus.is_empty() {
        eprintln!("no package declares [package.metadata.fmu]");
    }
    let descriptions = describe_all(ws, &set)?;
    let mut binaries: Vec<Vec<Binary>> = set.fmus.iter().map(|_| Vec::new()).collect();
    for &p in &opts.platforms {
        let libs = libraries::build(ws, &set, p)?;
        for (list, path) in binaries.iter_mut().zip(libs) {
            list.push(Binary { platform: p, path });
        }
    }
    let mut out = Vec::new();
    for ((fmu, description), bins) in set.fmus.iter().zip(&descriptions).zip(&binaries) {
        let id = &fmu.model_identifier;
        let path = ws.target.join("fmu").join(format!("{id}.fmu"));
        package::write_fmu(&path, id, description, bins)?;
        let path3 = ws.target.join("fmu/fmi3").join(format!("{id}.fmu"));
        package::write_fmu3(&path3, id, description, bins)?;
        package::copy_binaries(&ws.target.join("fmu/binaries"), id, bins)?;
        out.push(path);
        out.push(path3);
    }
    Ok(out)
}

fn generated_xml(ws: &Workspace) -> Result<Vec<Generated>, String> {
    let set = fmus::discover(Some(&ws.path("Cargo.toml")), false)?;
    let descriptions = describe_all(ws, &set)?;
    Ok(set
        .fmus
        .iter()
        .zip(descriptions)
        .flat_map(|(f, d)| {
            [
                Generated {
                    identifier: f.model_identifier.clone(),
                    xml: d.xml,
                },
                Generated {
                    identifier: format!("fmi3/{}", f.model_identifier),
                    xml: d.xml3,
                },
                Generated {
                    identifier: format!("fmi3/{}.terminalsAndIcons", f.model_identifier),
                    xml: d.terminals,
                },
            ]
        })
        .filter(|g| !g.xml.is_empty())
        .collect())
}

/// `cargo xtask cross <platform> <cargo command> [args]`.
fn cross(ws: &Workspace, platform: &str, command: &str, args: &[&str]) -> Result<(), String> {
    let platform = Platform::parse(platform)?;
    let mut cmd = platform.toolchain()?.cargo(ws, command)?;
    cmd.args(args);
    run(cmd, &format!("cargo {command} for {}", platform.tuple()))
}

fn run_task(args: &[String]) -> Result<ExitCode, String> {
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let ws = Workspace::locate()?;
    match args.as_slice() {
        ["fmu", rest @ ..] => {
            let opts = fmu_options(rest)?;
            for path in package_all(&ws, &opts)? {
                println!("{}", path.display());
            }
            Ok(ExitCode::SUCCESS)
        }
        ["xml"] => {
            xml_files::write_all(&ws, &generated_xml(&ws)?)?;
            Ok(ExitCode::SUCCESS)
        }
        ["check-xml"] => {
            let problems = xml_files::check_all(&ws, &generated_xml(&ws)?);
            if problems.is_empty() {
                println!("modelDescription/: up to date");
                return Ok(ExitCode::SUCCESS);
            }
            for p in &problems {
                eprintln!("{p}");
            }
            eprintln!("run `cargo xtask xml` and commit the result");
            Ok(ExitCode::FAILURE)
        }
        ["cross", platform, command, rest @ ..] => {
            cross(&ws, platform, command, rest)?;
            Ok(ExitCode::SUCCESS)
        }
        _ => Err(USAGE.to_owned()),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run_task(&args) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fmu_arguments() {
        let o = fmu_options(&["--demo", "--platform", "win64,aarch64-linux"]).unwrap();
        assert!(o.demo);
        assert_eq!(
            o.platforms,
            vec![Platform::X86_64Windows, Platform::Aarch64Linux]
        );
        assert!(fmu_options(&["--platform"]).is_err());
        assert!(fmu_options(&["--release"]).is_err());
    }
}
