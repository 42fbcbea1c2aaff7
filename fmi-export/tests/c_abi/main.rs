//! The demo FMU driven through its C ABI, as a host would.
#![cfg(all(
    target_os = "linux",
    any(target_arch = "x86_64", target_arch = "aarch64")
))]

fmi_export::export_fmu!(fmi_export::demo::Oscillator);

mod host;

mod concurrency;
mod fmu_state;
mod lifecycle;
mod logging;
mod set_get;
mod stepping;
