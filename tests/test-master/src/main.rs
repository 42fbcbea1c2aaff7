//! `fmu-test-master <run> ...` (directories are extracted `.fmu` files):
//!
//! * `s1 <plant dir> <controller dir> <t_end>`: scenario S1, CSV on stdout;
//! * `accuracy <plant dir> <inputs.csv>`: the plant accuracy run, CSV;
//! * `refuse <fmu dir> <parameter> <value>`: statuses and log lines;
//! * `step <fmu dir> <input> <value>`: one step with that input, statuses
//!   and log lines, then a step of a new instance;
//! * `version <fmu dir>`: `fmi2GetVersion`;
//! * `fuzz <fmu dir> <parameter> <value> [plant|shared-plant|controller
//!   <dir>]`: one case of the parameter fuzz (`fuzz` module), with a
//!   partner in closed loop too: the controller with that plant (at its
//!   defaults, or with the same parameter), the plant with that controller.

use std::io::Write;
use std::path::Path;
use std::process::ExitCode;

use fmu_test_master::fmu::Fmu;
use fmu_test_master::fuzz::{self, Partner};
use fmu_test_master::scenarios;
use fmu_test_master::table::Table;

const USAGE: &str = "usage: fmu-test-master <s1 <plant dir> <controller dir> <t_end> | accuracy <plant dir> <inputs.csv> | refuse <fmu dir> <parameter> <value> | step <fmu dir> <input> <value> | version <fmu dir> | fuzz <fmu dir> <parameter> <value> [plant|shared-plant|controller <dir>]>";

fn number(s: &str) -> Result<f64, String> {
    s.parse().map_err(|e| format!("'{s}': {e}"))
}

fn run(args: &[String]) -> Result<String, String> {
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let mut out = Vec::new();
    match args.as_slice() {
        ["s1", plant, controller, t_end] => {
            let (p, c) = (
                Fmu::load(Path::new(plant))?,
                Fmu::load(Path::new(controller))?,
            );
            scenarios::s1(&p, &c, number(t_end)?)?
                .write(&mut out)
                .map_err(|e| e.to_string())?;
        }
        ["accuracy", plant, inputs] => {
            let text = std::fs::read_to_string(inputs).map_err(|e| format!("{inputs}: {e}"))?;
            let p = Fmu::load(Path::new(plant))?;
            scenarios::plant_accuracy(&p, &Table::parse(&text)?)?
                .write(&mut out)
                .map_err(|e| e.to_string())?;
        }
        ["refuse", dir, name, value] => {
            let f = Fmu::load(Path::new(dir))?;
            for line in scenarios::refused_parameter(&f, name, number(value)?)? {
                writeln!(out, "{line}").map_err(|e| e.to_string())?;
            }
        }
        ["step", dir, name, value] => {
            let f = Fmu::load(Path::new(dir))?;
            for line in scenarios::step_with_input(&f, name, number(value)?)? {
                writeln!(out, "{line}").map_err(|e| e.to_string())?;
            }
        }
        ["fuzz", dir, name, value, partner @ ..] if matches!(partner.len(), 0 | 2) => {
            let f = Fmu::load(Path::new(dir))?;
            let other = partner
                .get(1)
                .map(|d| Fmu::load(Path::new(d)))
                .transpose()?;
            let partner = match (partner.first(), other.as_ref()) {
                (None, _) => None,
                (Some(&"plant"), Some(fmu)) => Some(Partner::Plant { fmu, shared: false }),
                (Some(&"shared-plant"), Some(fmu)) => Some(Partner::Plant { fmu, shared: true }),
                (Some(&"controller"), Some(fmu)) => Some(Partner::Controller(fmu)),
                _ => return Err(USAGE.to_owned()),
            };
            for line in fuzz::case(&f, name, number(value)?, partner)? {
                writeln!(out, "{line}").map_err(|e| e.to_string())?;
            }
        }
        ["version", dir] => {
            writeln!(out, "{}", Fmu::load(Path::new(dir))?.version()?)
                .map_err(|e| e.to_string())?;
        }
        _ => return Err(USAGE.to_owned()),
    }
    String::from_utf8(out).map_err(|e| e.to_string())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(text) => {
            let mut stdout = std::io::stdout().lock();
            if stdout
                .write_all(text.as_bytes())
                .and_then(|()| stdout.flush())
                .is_err()
            {
                return ExitCode::FAILURE;
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fmu-test-master: {e}");
            ExitCode::FAILURE
        }
    }
}
