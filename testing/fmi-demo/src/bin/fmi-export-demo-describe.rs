//! Prints the demo FMU's modelDescription.xml or documentation (for `cargo xtask`).
fn main() -> std::process::ExitCode {
    fmi_export::describe::main_of::<fmi_export_demo::Oscillator>()
}
