//! Every FMU crate defines the same `fmi2*` C symbols (FMI requires the
//! plain names in a shared library). This tool links several FMU crates as
//! rlib libraries only to call their `model_description_xml()` and
//! `documentation_html()`, and never calls an `fmi2*` symbol, so duplicate
//! definitions are harmless here: let the linker keep the first one.
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-link-arg-bins=-Wl,--allow-multiple-definition");
    }
}
