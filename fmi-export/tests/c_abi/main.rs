//! The demo FMU driven through its C ABI, as a host would: the `fmi2*`
//! symbols the `fmi-export-demo` crate exports with `export_fmu!`, linked
//! into this test binary.
#![cfg(all(
    target_os = "linux",
    any(target_arch = "x86_64", target_arch = "aarch64")
))]

mod host;

mod concurrency;
mod fmu_state;
mod lifecycle;
mod logging;
mod set_get;
mod stepping;
