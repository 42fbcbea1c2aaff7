//! What the master reads from an FMU's modelDescription.xml: the GUID, the
//! model identifier and the variables (name, value reference, type,
//! causality), so that nothing is hard-coded but the names.

use std::collections::HashMap;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub ty: VarType,
    pub causality: String,
}

pub struct ModelDescription {
    pub guid: String,
    pub model_identifier: String,
    pub variables: Vec<Variable>,
    by_name: HashMap<String, usize>,
}

impl ModelDescription {
    pub fn parse(xml: &str) -> Result<ModelDescription, String> {
        let doc = roxmltree::Document::parse(xml).map_err(|e| e.to_string())?;
        let root = doc.root_element();
        let guid = root.attribute("guid").ok_or("no guid")?.to_owned();
        let model_identifier = root
            .descendants()
            .find(|n| n.has_tag_name("CoSimulation"))
            .and_then(|n| n.attribute("modelIdentifier"))
            .ok_or("no CoSimulation modelIdentifier")?
            .to_owned();
        let mut variables = Vec::new();
        for sv in root
            .descendants()
            .filter(|n| n.has_tag_name("ScalarVariable"))
        {
            let name = sv.attribute("name").ok_or("variable without name")?;
            let vr = sv
                .attribute("valueReference")
                .and_then(|v| v.parse().ok())
                .ok_or_else(|| format!("{name}: no valueReference"))?;
            let ty = sv
                .children()
                .filter(|c| c.is_element())
                .find_map(|c| match c.tag_name().name() {
                    "Real" => Some(VarType::Real),
                    "Integer" => Some(VarType::Integer),
                    "Boolean" => Some(VarType::Boolean),
                    "String" => Some(VarType::String),
                    "Enumeration" => Some(VarType::Enumeration),
                    _ => None,
                })
                .ok_or_else(|| format!("{name}: no type element"))?;
            variables.push(Variable {
                name: name.to_owned(),
                value_reference: vr,
                ty,
                causality: sv.attribute("causality").unwrap_or("local").to_owned(),
            });
        }
        let by_name = variables
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        Ok(ModelDescription {
            guid,
            model_identifier,
            variables,
            by_name,
        })
    }

    pub fn variable(&self, name: &str) -> Result<&Variable, String> {
        self.by_name
            .get(name)
            .map(|&i| &self.variables[i])
            .ok_or_else(|| format!("{} has no variable '{name}'", self.model_identifier))
    }

    /// The Real outputs, in the order of the XML.
    pub fn real_outputs(&self) -> Vec<&Variable> {
        self.variables
            .iter()
            .filter(|v| v.causality == "output" && v.ty == VarType::Real)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}">
  <CoSimulation modelIdentifier="M"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="3" causality="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="n" valueReference="2" causality="parameter"><Integer start="1"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    #[test]
    fn reads_names_references_and_types() {
        let md = ModelDescription::parse(XML).unwrap();
        assert_eq!(md.guid, "{g}");
        assert_eq!(md.model_identifier, "M");
        assert_eq!(md.variable("u").unwrap().value_reference, 3);
        assert_eq!(md.variable("n").unwrap().ty, VarType::Integer);
        let outs: Vec<&str> = md.real_outputs().iter().map(|v| v.name.as_str()).collect();
        assert_eq!(outs, ["y"]);
        assert!(md.variable("nope").unwrap_err().contains("'nope'"));
    }
}
