//! A small FMI 2.0 co-simulation master for checking the packaged FMUs on
//! each platform: the same source runs natively on Linux against the
//! `linux64` libraries and, built for Windows, under Wine against the
//! `win64` DLLs; the integration test compares the two.
//!
//! It reads value references and types from each FMU's
//! modelDescription.xml and sets parameters by name.

pub mod ffi;
pub mod fmu;
pub mod fuzz;
pub mod log;
pub mod model_description;
pub mod scenarios;
pub mod table;
