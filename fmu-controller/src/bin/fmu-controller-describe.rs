//! Prints this FMU's modelDescription.xml or documentation (for `cargo xtask`).
fn main() -> std::process::ExitCode {
    fmi_export::describe::main(
        fmu_controller::model_description_xml,
        fmu_controller::model_description_xml3,
        fmu_controller::terminals_and_icons_xml,
        fmu_controller::documentation_html,
    )
}
