//! The committed `modelDescription/CableRobotPlant.xml` is the one the
//! variable table generates, and the table obeys the FMI 2.0 rules.

use fmi_export::{validate_model, CoSimModel};
use fmu_plant::plant::Plant;

#[test]
fn committed_xml_is_generated_from_the_table() {
    let committed = include_str!("../../modelDescription/CableRobotPlant.xml");
    let generated = fmu_plant::model_description_xml();
    assert!(
        committed == generated,
        "modelDescription/CableRobotPlant.xml is stale: run `cargo xtask xml`"
    );
}

#[test]
fn table_is_valid() {
    validate_model(&Plant::info(), &Plant::variables()).unwrap();
}

#[test]
fn feedthrough_outputs_are_declared() {
    let xml = fmu_plant::model_description_xml();
    let vars = Plant::variables();
    let index = |name: &str| vars.iter().position(|v| v.name == name).unwrap() + 1;
    let inputs = format!("{} {} {}", index("u_s"), index("u_l1"), index("u_l2"));
    for name in ["F1", "F2", "F1_meas", "F2_meas", "acc_x_meas", "acc_z_meas"] {
        let line = format!(
            "<Unknown index=\"{}\" dependencies=\"{inputs}\"/>",
            index(name)
        );
        assert!(
            xml.contains(&line),
            "{name} must depend on the inputs: {line}"
        );
    }
    for name in ["s_meas", "x_p", "phi", "omega_meas"] {
        let line = format!("<Unknown index=\"{}\" dependencies=\"\"/>", index(name));
        assert!(xml.contains(&line), "{name} has no direct feedthrough");
    }
}
