//! The `main` of an FMU crate's describe binary: prints the FMU's
//! `modelDescription.xml` (FMI 2.0 or FMI 3.0), its FMI 3.0
//! `terminalsAndIcons.xml` or `documentation/index.html`. The packaging
//! tool runs that binary instead of linking the FMU crate, whose shared
//! library exports nothing but the FMI functions.
//!
//! ```no_run
//! // src/bin/<package>-describe.rs of an FMU crate that invokes `export_fmu!`
//! // (here the reference FMU, `fmi-export-demo`):
//! fn main() -> std::process::ExitCode {
//!     fmi_export::describe::main(
//!         fmi_export_demo::model_description_xml,
//!         fmi_export_demo::model_description_xml3,
//!         fmi_export_demo::terminals_and_icons_xml,
//!         fmi_export_demo::documentation_html,
//!     )
//! }
//! ```

use std::io::Write;
use std::process::ExitCode;

use crate::CoSimModel;

/// The argument that prints `modelDescription.xml`.
pub const MODEL_DESCRIPTION: &str = "model-description";
/// The argument that prints the FMI 3.0 `modelDescription.xml`.
pub const MODEL_DESCRIPTION_FMI3: &str = "model-description-fmi3";
/// The argument that prints the FMI 3.0 `terminalsAndIcons.xml` (nothing
/// for a model without terminals).
pub const TERMINALS_AND_ICONS: &str = "terminals-and-icons";
/// The argument that prints `documentation/index.html`.
pub const DOCUMENTATION: &str = "documentation";

const USAGE: &str =
    "usage: <describe binary> <model-description | model-description-fmi3 | terminals-and-icons | documentation>";

/// Prints the document the single command-line argument names, exactly as
/// generated (no trailing newline added).
pub fn main(
    xml: fn() -> String,
    xml3: fn() -> String,
    terminals: fn() -> String,
    docs: fn() -> String,
) -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match document(&args, [xml, xml3, terminals, docs]) {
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
        || crate::fmi3::model_description_xml::<M>().unwrap_or_else(|e| panic!("{e}")),
        || {
            crate::fmi3::terminals_and_icons_xml::<M>()
                .unwrap_or_else(|e| panic!("{e}"))
                .unwrap_or_default()
        },
        crate::documentation_html::<M>,
    )
}

/// The document `args` asks for, or the usage text.
fn document(
    args: &[String],
    [xml, xml3, terminals, docs]: [fn() -> String; 4],
) -> Result<String, String> {
    match args {
        [a] if a == MODEL_DESCRIPTION => Ok(xml()),
        [a] if a == MODEL_DESCRIPTION_FMI3 => Ok(xml3()),
        [a] if a == TERMINALS_AND_ICONS => Ok(terminals()),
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

    fn xml3() -> String {
        "<fmiModelDescription fmiVersion=\"3.0\"/>".to_owned()
    }

    fn terminals() -> String {
        "<fmiTerminalsAndIcons/>".to_owned()
    }

    fn docs() -> String {
        "<html></html>".to_owned()
    }

    #[test]
    fn prints_the_requested_document() {
        let all = [xml, xml3, terminals, docs];
        assert_eq!(document(&args(&[MODEL_DESCRIPTION]), all), Ok(xml()));
        assert_eq!(document(&args(&[MODEL_DESCRIPTION_FMI3]), all), Ok(xml3()));
        assert_eq!(document(&args(&[DOCUMENTATION]), all), Ok(docs()));
        assert_eq!(
            document(&args(&[TERMINALS_AND_ICONS]), all),
            Ok(terminals())
        );
        for bad in [&[][..], &["xml"], &[MODEL_DESCRIPTION, DOCUMENTATION]] {
            assert_eq!(document(&args(bad), all), Err(USAGE.to_owned()));
        }
    }
}
