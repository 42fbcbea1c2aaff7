//! Units of the multibody FMUs: SI units with their base-unit exponents,
//! angles shown in degrees, and the model information they share.

use fmi_export::{ModelInfo, Unit, Variable};

const DEG: f64 = 57.295_779_513_082_32;

/// The display unit a unit is shown in, if any: the one place where angles
/// become degrees.
pub fn display_unit(unit: &str) -> Option<&'static str> {
    match unit {
        "rad" => Some("deg"),
        "rad/s" => Some("deg/s"),
        _ => None,
    }
}

/// `v` with `unit` (none for `""`) and its display unit.
pub fn quantity(v: Variable, unit: &str) -> Variable {
    if unit.is_empty() {
        return v;
    }
    let v = v.unit(unit);
    match display_unit(unit) {
        Some(d) => v.display_unit(d),
        None => v,
    }
}

/// The units of mechanics the FMUs use.
pub fn si_units() -> Vec<Unit> {
    let with_display = |u: Unit| match display_unit(&u.name) {
        Some(d) => u.display(d, DEG, 0.0),
        None => u,
    };
    [
        Unit::new("m").m(1),
        Unit::new("m/s").m(1).s(-1),
        Unit::new("m/s2").m(1).s(-2),
        Unit::new("rad").rad(1),
        Unit::new("rad/s").rad(1).s(-1),
        Unit::new("N").kg(1).m(1).s(-2),
        Unit::new("kg").kg(1),
        Unit::new("kg.m2").kg(1).m(2),
        Unit::new("N.s/m").kg(1).s(-1),
        Unit::new("N.m.s/rad").kg(1).m(2).s(-1).rad(-1),
        Unit::new("s").s(1),
        Unit::new("1/s").s(-1),
        Unit::new("J").kg(1).m(2).s(-2),
    ]
    .into_iter()
    .map(with_display)
    .collect()
}

/// Model information with the crate version, the licence, the 10 ms
/// default step over 20 s and the units.
pub fn model_info(identifier: &str, description: &str, version: &str) -> ModelInfo {
    ModelInfo::new(identifier, identifier)
        .describe(description)
        .version(version)
        .license("MIT OR Apache-2.0")
        .generation_tool(concat!("mbs-fmu ", env!("CARGO_PKG_VERSION")))
        .default_experiment(0.0, Some(20.0), None, Some(0.01))
        .units(si_units())
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_export::{real, VarType};

    #[test]
    fn angles_display_in_degrees() {
        let v = quantity(real("phi").output(), "rad");
        match v.ty {
            VarType::Real {
                unit, display_unit, ..
            } => {
                assert_eq!(unit.as_deref(), Some("rad"));
                assert_eq!(display_unit.as_deref(), Some("deg"));
            }
            _ => panic!("not Real"),
        }
        let units = si_units();
        let rad = units.iter().find(|u| u.name == "rad/s").unwrap();
        assert_eq!(rad.display_units[0].name, "deg/s");
        assert!((rad.display_units[0].factor - 180.0 / std::f64::consts::PI).abs() < 1e-12);
        assert!(units
            .iter()
            .find(|u| u.name == "m")
            .unwrap()
            .display_units
            .is_empty());
    }
}
