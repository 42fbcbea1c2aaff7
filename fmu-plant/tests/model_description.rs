//! The committed `modelDescription/CableRobotPlant.xml` is the one the
//! variable table generates, and the table obeys the FMI 2.0 rules.

use fmi_export::{validate_model, CoSimModel};
use fmu_plant::Model;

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
    validate_model(&Model::info(), &fmi_export::variables::<Model>()).unwrap();
}

#[test]
fn feedthrough_outputs_are_declared() {
    let xml = fmu_plant::model_description_xml();
    let vars = fmi_export::variables::<Model>();
    let index = |name: &str| vars.iter().position(|v| v.name == name).unwrap() + 1;
    let inputs = format!("{} {} {}", index("u_s"), index("u_l1"), index("u_l2"));
    let outputs = &xml[xml.find("<Outputs>").unwrap()..xml.find("</Outputs>").unwrap()];
    for name in ["F1", "F2", "F1_meas", "F2_meas", "acc_x_meas", "acc_z_meas"] {
        let line = format!(
            "<Unknown index=\"{}\" dependencies=\"{inputs}\"/>",
            index(name)
        );
        assert!(
            outputs.contains(&line),
            "{name} must depend on the inputs: {line}"
        );
    }
    for name in ["s_meas", "x_p", "phi", "omega_meas"] {
        let line = format!("<Unknown index=\"{}\" dependencies=\"\"/>", index(name));
        assert!(outputs.contains(&line), "{name} has no direct feedthrough");
    }
}

#[test]
fn initial_sensor_readings_depend_on_the_inputs() {
    // The initial F*_meas and acc_* follow the drive commands set before
    // initialisation ends; the encoders do not.
    let xml = fmu_plant::model_description_xml();
    let vars = fmi_export::variables::<Model>();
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
    for name in ["F1_meas", "acc_z_meas"] {
        assert!(deps(name).contains(&index("u_l1")), "{name}");
    }
    assert!(!deps("s_meas").contains(&index("u_s")));
    assert!(
        deps("s_meas").contains(&index("m_p")),
        "parameters are knowns"
    );
}
