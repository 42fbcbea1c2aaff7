//! Project tasks (`cargo xtask <task>`):
//!
//! * `fmu [--demo]`: build every shipped FMU crate in release and package
//!   `target/fmu/<modelIdentifier>.fmu` (`--demo`: the export layer's
//!   reference FMU instead).
//! * `xml`: write `modelDescription/<modelIdentifier>.xml`, the committed
//!   copies of the generated XML.
//! * `check-xml`: fail if the committed copies differ from the generated XML.

mod fmus;
mod package;
mod workspace;
mod xml_files;

use std::process::ExitCode;

use workspace::Workspace;

const USAGE: &str = "usage: cargo xtask <fmu [--demo] | xml | check-xml>";

fn run(args: &[String]) -> Result<ExitCode, String> {
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let ws = Workspace::locate()?;
    match args.as_slice() {
        ["fmu", rest @ ..] => {
            let list = match rest {
                [] => fmus::shipped(),
                ["--demo"] => vec![fmus::demo()],
                _ => return Err(USAGE.to_owned()),
            };
            if list.is_empty() {
                eprintln!("no FMU is listed in xtask/src/fmus.rs yet");
            }
            for fmu in &list {
                let out = package::package(&ws, fmu)?;
                println!("{}", out.display());
            }
            Ok(ExitCode::SUCCESS)
        }
        ["xml"] => {
            xml_files::write_all(&ws, &fmus::shipped())?;
            Ok(ExitCode::SUCCESS)
        }
        ["check-xml"] => {
            let problems = xml_files::check_all(&ws, &fmus::shipped())?;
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
        _ => Err(USAGE.to_owned()),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}
