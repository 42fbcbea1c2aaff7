//! The committed `modelDescription/CableRobotController.xml` is the one the
//! variable table generates, and the table obeys the FMI 2.0 rules.

use fmi_export::{validate_model, CoSimModel};
use fmu_controller::controller::Controller;

#[test]
fn committed_xml_is_generated_from_the_table() {
    let committed = include_str!("../../modelDescription/CableRobotController.xml");
    assert!(
        committed == fmu_controller::model_description_xml(),
        "modelDescription/CableRobotController.xml is stale: run `cargo xtask xml`"
    );
}

#[test]
fn table_is_valid() {
    validate_model(&Controller::info(), &fmi_export::variables::<Controller>()).unwrap();
}

#[test]
fn outputs_have_no_direct_feedthrough() {
    let xml = fmu_controller::model_description_xml();
    let outputs = xml
        .split("<Outputs>")
        .nth(1)
        .and_then(|s| s.split("</Outputs>").next())
        .expect("an Outputs section");
    let unknowns = outputs.matches("<Unknown ").count();
    let independent = outputs.matches("dependencies=\"\"").count();
    let declared = fmi_export::variables::<Controller>()
        .iter()
        .filter(|v| v.causality == fmi_export::Causality::Output)
        .count();
    assert_eq!(unknowns, declared, "every output is listed");
    assert_eq!(
        unknowns, independent,
        "every output is held between samples"
    );
}

#[test]
fn choices_are_integers_and_initial_commands_follow_the_manual_inputs() {
    let xml = fmu_controller::model_description_xml();
    // FMI 2.0 Integers (every master can set them), the choices named in the description.
    assert!(xml.contains("<Integer min=\"0\" max=\"5\" start=\"1\"/>"));
    assert!(xml.contains("<Integer min=\"0\" max=\"2\" start=\"0\"/>"));
    assert!(xml.contains("2 (maggi_ltv)"));
    assert!(!xml.contains("<Enumeration"));
    let vars = fmi_export::variables::<Controller>();
    let index = |name: &str| vars.iter().position(|v| v.name == name).unwrap() + 1;
    let initial = &xml[xml.find("<InitialUnknowns>").unwrap()..];
    let deps = |name: &str| -> Vec<usize> {
        let key = format!("<Unknown index=\"{}\" dependencies=\"", index(name));
        let start = initial.find(&key).unwrap() + key.len();
        let end = start + initial[start..].find('"').unwrap();
        initial[start..end]
            .split_whitespace()
            .map(|s| s.parse().unwrap())
            .collect()
    };
    assert!(deps("u_s").contains(&index("u_s_manual")));
    for sensor in ["s_meas", "F1_meas", "omega_meas"] {
        for out in ["u_s", "u_l2", "x_p_est", "estimate_valid"] {
            assert!(
                !deps(out).contains(&index(sensor)),
                "the initial {out} does not depend on {sensor}"
            );
        }
    }
}
