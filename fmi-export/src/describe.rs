//! The `main` of an FMU crate's describe binary: prints the FMU's
//! `modelDescription.xml` or `documentation/index.html`. The packaging
//! tool runs that binary instead of linking the FMU crate, whose shared
//! library exports nothing but the FMI functions.
//!
//! ```no_run
//! // src/bin/<package>-describe.rs of an FMU crate that invokes `export_fmu!`
//! // (here the reference FMU, `fmi-export-demo`):
//! fn main() -> std::process::ExitCode {
//!     fmi_export::describe::main(
//!         fmi_export_demo::model_description_xml,
//!         fmi_export_demo::documentation_html,
//!     )
//! }
//! ```

use std::io::Write;
use std::process::ExitCode;

use crate::CoSimModel;

/// The argument that prints `modelDescription.xml`.
pub const MODEL_DESCRIPTION: &str = "model-description";
/// The argument that prints `documentation/index.html`.
pub const DOCUMENTATION: &str = "documentation";

const USAGE: &str = "usage: <describe binary> <model-description | documentation>";

/// Prints the document the single command-line argument names, exactly as
/// generated (no trailing newline added).
pub fn main(xml: fn() -> String, docs: fn() -> String) -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match document(&args, xml, docs) {
        Ok(text) => {
            let mut out = std::io::stdout().lock();
            match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("cannot write the document: {e}");
                    ExitCode::FAILURE
                }
            }
        }
        Err(usage) => {
            eprintln!("{usage}");
            ExitCode::from(2)
        }
    }
}

/// [`main`] for a model type directly (a crate without `export_fmu!`'s
/// functions, e.g. a reference model).
pub fn main_of<M: CoSimModel>() -> ExitCode {
    main(
        crate::model_description_xml::<M>,
        crate::documentation_html::<M>,
    )
}

/// The document `args` asks for, or the usage text.
fn document(args: &[String], xml: fn() -> String, docs: fn() -> String) -> Result<String, String> {
    match args {
        [a] if a == MODEL_DESCRIPTION => Ok(xml()),
        [a] if a == DOCUMENTATION => Ok(docs()),
        _ => Err(USAGE.to_owned()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(a: &[&str]) -> Vec<String> {
        a.iter().map(|s| (*s).to_owned()).collect()
    }

    fn xml() -> String {
        "<fmiModelDescription/>".to_owned()
    }

    fn docs() -> String {
        "<html></html>".to_owned()
    }

    #[test]
    fn prints_the_requested_document() {
        assert_eq!(document(&args(&[MODEL_DESCRIPTION]), xml, docs), Ok(xml()));
        assert_eq!(document(&args(&[DOCUMENTATION]), xml, docs), Ok(docs()));
        for bad in [&[][..], &["xml"], &[MODEL_DESCRIPTION, DOCUMENTATION]] {
            assert_eq!(document(&args(bad), xml, docs), Err(USAGE.to_owned()));
        }
    }
}
