//! Prints this FMU's modelDescription.xml or documentation (for `cargo xtask`).
fn main() -> std::process::ExitCode {
    fmi_export::describe::main(
        crane_fmu::model_description_xml,
        crane_fmu::model_description_xml3,
        crane_fmu::terminals_and_icons_xml,
        crane_fmu::documentation_html,
    )
}
