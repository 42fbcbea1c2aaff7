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
    validate_model(&Controller::info(), &Controller::variables()).unwrap();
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
    let declared = Controller::variables()
        .iter()
        .filter(|v| v.causality == fmi_export::Causality::Output)
        .count();
    assert_eq!(unknowns, declared, "every output is listed");
    assert_eq!(
        unknowns, independent,
        "every output is held between samples"
    );
}
