//! Unit definitions of the cable-robot FMUs (angles shown in degrees).

use fmi_export::Unit;

const DEG: f64 = 57.295_779_513_082_32;

/// Every unit the FMUs use, with SI base-unit exponents.
pub fn units() -> Vec<Unit> {
    vec![
        Unit::new("m").m(1),
        Unit::new("m/s").m(1).s(-1),
        Unit::new("m/s2").m(1).s(-2),
        Unit::new("rad").rad(1).display("deg", DEG, 0.0),
        Unit::new("rad/s").rad(1).s(-1).display("deg/s", DEG, 0.0),
        Unit::new("N").kg(1).m(1).s(-2),
        Unit::new("kg").kg(1),
        Unit::new("kg.m2").kg(1).m(2),
        Unit::new("N.s/m").kg(1).s(-1),
        Unit::new("N.m.s/rad").kg(1).m(2).s(-1).rad(-1),
        Unit::new("s").s(1),
        Unit::new("1/s").s(-1),
        Unit::new("J").kg(1).m(2).s(-2),
    ]
}

/// The model information both FMUs share: version, licence, tool, the
/// 10 ms default step and the units.
pub fn model_info(identifier: &str, description: &str) -> fmi_export::ModelInfo {
    fmi_export::ModelInfo::new(identifier, identifier)
        .describe(description)
        .version(env!("CARGO_PKG_VERSION"))
        .license("MIT OR Apache-2.0")
        .generation_tool(concat!("cable-robot-fmu ", env!("CARGO_PKG_VERSION")))
        .default_experiment(0.0, None, None, Some(0.01))
        .units(units())
}
