//! `modelDescription.xml` (FMI 3.0) written from the [`ModelInfo`] and the
//! same variable table as the FMI 2.0 one, through the FMI 3.0 view
//! ([`ModelVariables`]): arrays with `<Dimension>`, enumerations as
//! `<EnumerationType>` and `<Enumeration>` variables, the independent
//! variable `time`, `<Output>`/`<InitialUnknown>` with value references.
//! Units reach the variables through `declaredType`: one `<Float64Type>`
//! per unit and display unit, which FMI 3.0 allows beside `unit` on the
//! variable itself and which importers that read units only from types
//! (the `fmi` crate) need.
//! Deterministic like the FMI 2.0 document; the instantiation token is the
//! FNV-1a 128 hash of the document written with an empty token, so it
//! differs from the FMI 2.0 GUID and changes exactly when the FMI 3.0
//! interface does.

use std::fmt::Write;

use super::model_variables::{Fmi3Variable, ModelVariables};
use crate::hash::guid_of;
use crate::model_info::ModelInfo;
use crate::variables::{Causality, Initial, VarType, Variable};
use crate::xml::{causality_str, escape, fmt_f64, initial_str, variability_str};

fn attr(out: &mut String, name: &str, value: Option<&str>) {
    if let Some(v) = value {
        let _ = write!(out, " {name}=\"{}\"", escape(v));
    }
}

fn bool_str(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

/// What `fmi3InstantiateCoSimulation` compares `instantiationToken` with.
pub fn instantiation_token(info: &ModelInfo, vars: &[Variable], view: &ModelVariables) -> String {
    guid_of(&write_document(info, vars, view, ""))
}

/// The complete FMI 3.0 `modelDescription.xml`.
pub fn model_description(info: &ModelInfo, vars: &[Variable], view: &ModelVariables) -> String {
    write_document(info, vars, view, &instantiation_token(info, vars, view))
}

fn write_document(
    info: &ModelInfo,
    vars: &[Variable],
    view: &ModelVariables,
    token: &str,
) -> String {
    let mut o = String::with_capacity(4096 + 300 * view.vars.len());
    o.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription");
    attr(&mut o, "fmiVersion", Some("3.0"));
    attr(&mut o, "modelName", Some(&info.model_name));
    attr(&mut o, "instantiationToken", Some(token));
    attr(&mut o, "description", info.description.as_deref());
    attr(&mut o, "author", info.author.as_deref());
    attr(&mut o, "version", info.version.as_deref());
    attr(&mut o, "copyright", info.copyright.as_deref());
    attr(&mut o, "license", info.license.as_deref());
    attr(&mut o, "generationTool", Some(&info.generation_tool));
    attr(&mut o, "variableNamingConvention", Some("structured"));
    o.push_str(">\n");

    // Capability flags: what the FMI 3.0 layer implements.
    o.push_str("  <CoSimulation");
    attr(&mut o, "modelIdentifier", Some(&info.model_identifier));
    for (flag, value) in [
        ("needsExecutionTool", false),
        ("canBeInstantiatedOnlyOncePerProcess", false),
        ("canGetAndSetFMUState", true),
        ("canSerializeFMUState", true),
        ("providesDirectionalDerivatives", false),
        ("providesAdjointDerivatives", false),
        ("providesPerElementDependencies", false),
        ("canHandleVariableCommunicationStepSize", true),
        ("providesIntermediateUpdate", false),
        ("mightReturnEarlyFromDoStep", false),
        ("canReturnEarlyAfterIntermediateUpdate", false),
        ("hasEventMode", false),
        ("providesEvaluateDiscreteStates", false),
    ] {
        attr(&mut o, flag, Some(bool_str(value)));
    }
    attr(&mut o, "maxOutputDerivativeOrder", Some("0"));
    o.push_str("/>\n");

    write_units(&mut o, info);
    let float_types = float_types(vars, view);
    if !info.type_definitions.is_empty() || !float_types.is_empty() {
        o.push_str("  <TypeDefinitions>\n");
        for t in &float_types {
            o.push_str("    <Float64Type");
            attr(&mut o, "name", Some(&t.name));
            attr(&mut o, "unit", Some(&t.unit));
            attr(&mut o, "displayUnit", t.display_unit.as_deref());
            o.push_str("/>\n");
        }
        for t in &info.type_definitions {
            o.push_str("    <EnumerationType");
            attr(&mut o, "name", Some(&t.name));
            attr(&mut o, "description", Some(&t.description));
            o.push_str(">\n");
            for it in &t.items {
                o.push_str("      <Item");
                attr(&mut o, "name", Some(&it.name));
                attr(&mut o, "value", Some(&it.value.to_string()));
                attr(&mut o, "description", Some(&it.description));
                o.push_str("/>\n");
            }
            o.push_str("    </EnumerationType>\n");
        }
        o.push_str("  </TypeDefinitions>\n");
    }
    if !info.log_categories.is_empty() {
        o.push_str("  <LogCategories>\n");
        for c in &info.log_categories {
            o.push_str("    <Category");
            attr(&mut o, "name", Some(&c.name));
            // The layer's categories name FMI 2.0's statuses.
            attr(
                &mut o,
                "description",
                Some(&c.description.replace("fmi2", "fmi3")),
            );
            o.push_str("/>\n");
        }
        o.push_str("  </LogCategories>\n");
    }
    if let Some(e) = &info.default_experiment {
        o.push_str("  <DefaultExperiment");
        attr(&mut o, "startTime", Some(&fmt_f64(e.start_time)));
        attr(&mut o, "stopTime", e.stop_time.map(fmt_f64).as_deref());
        attr(&mut o, "tolerance", e.tolerance.map(fmt_f64).as_deref());
        attr(&mut o, "stepSize", e.step_size.map(fmt_f64).as_deref());
        o.push_str("/>\n");
    }
    o.push_str("  <ModelVariables>\n");
    for v in &view.vars {
        write_variable(&mut o, vars, v);
    }
    o.push_str("  </ModelVariables>\n");
    write_model_structure(&mut o, vars, view);
    o.push_str("</fmiModelDescription>\n");
    o
}

/// A `<Float64Type>`: a unit with its display unit.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FloatType {
    pub name: String,
    pub unit: String,
    pub display_unit: Option<String>,
}

impl FloatType {
    fn new(unit: &str, display_unit: Option<&str>) -> Self {
        let name = match display_unit {
            Some(d) => format!("{unit} ({d})"),
            None => unit.to_owned(),
        };
        FloatType {
            name,
            unit: unit.to_owned(),
            display_unit: display_unit.map(str::to_owned),
        }
    }
}

/// The unit of `time` first, then every other (unit, display unit) pair of
/// a Float64 variable in the order of first use.
pub fn float_types(vars: &[Variable], view: &ModelVariables) -> Vec<FloatType> {
    let mut out = vec![FloatType::new("s", None)];
    for v in &view.vars {
        let Some(r) = v.elements.clone() else {
            continue;
        };
        if let VarType::Real {
            unit: Some(u),
            display_unit,
            ..
        } = &vars[r.start].ty
        {
            let t = FloatType::new(u, display_unit.as_deref());
            if !out.contains(&t) {
                out.push(t);
            }
        }
    }
    out
}

fn write_units(o: &mut String, info: &ModelInfo) {
    if info.unit_definitions.is_empty() {
        return;
    }
    o.push_str("  <UnitDefinitions>\n");
    for u in &info.unit_definitions {
        o.push_str("    <Unit");
        attr(o, "name", Some(&u.name));
        o.push_str(">\n");
        let b = &u.base;
        if !b.is_default() {
            o.push_str("      <BaseUnit");
            for (n, e) in [
                ("kg", b.kg),
                ("m", b.m),
                ("s", b.s),
                ("A", b.a),
                ("K", b.k),
                ("mol", b.mol),
                ("cd", b.cd),
                ("rad", b.rad),
            ] {
                if e != 0 {
                    attr(o, n, Some(&e.to_string()));
                }
            }
            if b.factor != 1.0 {
                attr(o, "factor", Some(&fmt_f64(b.factor)));
            }
            if b.offset != 0.0 {
                attr(o, "offset", Some(&fmt_f64(b.offset)));
            }
            o.push_str("/>\n");
        }
        for d in &u.display_units {
            o.push_str("      <DisplayUnit");
            attr(o, "name", Some(&d.name));
            attr(o, "factor", Some(&fmt_f64(d.factor)));
            attr(o, "offset", Some(&fmt_f64(d.offset)));
            o.push_str("/>\n");
        }
        o.push_str("    </Unit>\n");
    }
    o.push_str("  </UnitDefinitions>\n");
}

/// The start values of the elements, space-separated (`None` if the first
/// element has none: the elements agree in having one).
fn starts(elements: &[Variable]) -> Option<String> {
    let one = |v: &Variable| -> Option<String> {
        match &v.ty {
            // The same bits, unsigned.
            VarType::Integer { start, .. } if v.seed => start.map(|x| (x as u32).to_string()),
            VarType::Real { start, .. } => start.map(fmt_f64),
            VarType::Integer { start, .. } | VarType::Enumeration { start, .. } => {
                start.map(|x| x.to_string())
            }
            VarType::Boolean { start } => start.map(|b| bool_str(b).to_owned()),
            VarType::String { .. } => None,
        }
    };
    let all: Option<Vec<String>> = elements.iter().map(one).collect();
    all.map(|a| a.join(" "))
}

fn write_variable(o: &mut String, vars: &[Variable], v: &Fmi3Variable) {
    let Some(range) = v.elements.clone() else {
        // The independent variable.
        o.push_str("    <Float64");
        attr(o, "name", Some(&v.name));
        attr(o, "valueReference", Some(&v.value_reference.to_string()));
        attr(o, "description", Some("Simulation time"));
        attr(o, "causality", Some("independent"));
        attr(o, "variability", Some("continuous"));
        attr(o, "declaredType", Some(&FloatType::new("s", None).name));
        o.push_str("/>\n");
        return;
    };
    let elements = &vars[range];
    let first = &elements[0];
    let _ = write!(o, "    <{}", v.ty.element());
    attr(o, "name", Some(&v.name));
    attr(o, "valueReference", Some(&v.value_reference.to_string()));
    attr(o, "description", first.description.as_deref());
    attr(o, "causality", Some(causality_str(first.causality)));
    attr(o, "variability", Some(variability_str(first.variability)));
    attr(o, "initial", initial_str(first.effective_initial()));
    match &first.ty {
        VarType::Real {
            unit,
            display_unit,
            min,
            max,
            nominal,
            ..
        } => {
            if let Some(u) = unit {
                let t = FloatType::new(u, display_unit.as_deref());
                attr(o, "declaredType", Some(&t.name));
            }
            attr(o, "min", min.map(fmt_f64).as_deref());
            attr(o, "max", max.map(fmt_f64).as_deref());
            attr(o, "nominal", nominal.map(fmt_f64).as_deref());
        }
        VarType::Integer { .. } if first.seed => {
            attr(o, "min", Some("0"));
            attr(o, "max", Some(&u32::MAX.to_string()));
        }
        VarType::Integer { min, max, .. } => {
            attr(o, "min", min.map(|x| x.to_string()).as_deref());
            attr(o, "max", max.map(|x| x.to_string()).as_deref());
        }
        VarType::Enumeration { declared_type, .. } => {
            attr(o, "declaredType", Some(declared_type));
        }
        VarType::Boolean { .. } | VarType::String { .. } => {}
    }
    attr(o, "start", starts(elements).as_deref());
    let string_starts: Vec<&str> = elements
        .iter()
        .filter_map(|e| match &e.ty {
            VarType::String { start } => start.as_deref(),
            _ => None,
        })
        .collect();
    if !v.array && string_starts.is_empty() {
        o.push_str("/>\n");
        return;
    }
    o.push_str(">\n");
    if v.array {
        let _ = writeln!(o, "      <Dimension start=\"{}\"/>", elements.len());
    }
    for s in string_starts {
        o.push_str("      <Start");
        attr(o, "value", Some(s));
        o.push_str("/>\n");
    }
    let _ = writeln!(o, "    </{}>", v.ty.element());
}

/// `<Output>` for every output and `<InitialUnknown>` for the outputs with
/// initial approx/calculated and the calculated parameters, with the same
/// dependencies as the FMI 2.0 document (direct feedthrough declared with
/// `depends_on`; at the end of initialisation also `initially_depends_on`
/// and every parameter), as FMI 3.0 value references. An empty list says
/// "depends on nothing"; a missing one would say "on everything".
fn write_model_structure(o: &mut String, vars: &[Variable], view: &ModelVariables) {
    let vr = |name: &String| view.vr_of_table_name(vars, name);
    let list = |mut deps: Vec<u32>| {
        deps.sort_unstable();
        deps.dedup();
        deps.iter()
            .map(u32::to_string)
            .collect::<Vec<_>>()
            .join(" ")
    };
    let first_of = |v: &Fmi3Variable| v.elements.clone().map(|r| &vars[r.start]);
    let parameters: Vec<u32> = view
        .vars
        .iter()
        .filter(|v| first_of(v).is_some_and(|f| f.causality == Causality::Parameter))
        .map(|v| v.value_reference)
        .collect();
    o.push_str("  <ModelStructure>\n");
    for v in &view.vars {
        let Some(f) = first_of(v) else { continue };
        if f.causality == Causality::Output {
            let deps: Vec<u32> = f.depends_on.iter().flatten().filter_map(vr).collect();
            let _ = writeln!(
                o,
                "    <Output valueReference=\"{}\" dependencies=\"{}\"/>",
                v.value_reference,
                list(deps)
            );
        }
    }
    for v in &view.vars {
        let Some(f) = first_of(v) else { continue };
        let unknown = (f.causality == Causality::Output
            && matches!(f.effective_initial(), Initial::Approx | Initial::Calculated))
            || f.causality == Causality::CalculatedParameter;
        if unknown {
            let mut deps: Vec<u32> = f.depends_on.iter().flatten().filter_map(vr).collect();
            deps.extend(f.initially_depends_on.iter().filter_map(vr));
            deps.extend(&parameters);
            let _ = writeln!(
                o,
                "    <InitialUnknown valueReference=\"{}\" dependencies=\"{}\"/>",
                v.value_reference,
                list(deps)
            );
        }
    }
    o.push_str("  </ModelStructure>\n");
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model_info::{EnumType, Unit};
    use crate::table::Table;
    use crate::variables::*;

    fn sample() -> (ModelInfo, Vec<Variable>) {
        let info = ModelInfo::new("M & <N>", "M")
            .default_experiment(0.0, Some(1.0), None, Some(0.01))
            .unit(
                Unit::new("rad")
                    .rad(1)
                    .display("deg", 57.29577951308232, 0.0),
            )
            .enumeration_type(
                EnumType::new("Mode", "How to run")
                    .item("off", 0, "Switched off")
                    .item("on", 1, "Running"),
            );
        let mut t = Table::new();
        t.real(real("u").input().start(0.0).unit("rad").display_unit("deg"));
        for (k, q) in [1.5, 2.0, 1e-300].iter().enumerate() {
            t.real(
                real(format!("Q[{}]", k + 1))
                    .parameter()
                    .start(*q)
                    .min(0.0)
                    .element_of("Q"),
            );
        }
        t.real(real("y").output().depends_on(&["u"]));
        t.real(real("z").output());
        t.integer(integer("n").parameter().start(1).min(0).max(3));
        t.integer(enumeration("how", "Mode").parameter().start(1));
        t.boolean(boolean("go").input().start(false));
        t.string(string("s").parameter().start("<a&b>"));
        t.real(real("cmd").output().initially_depends_on(&["go"]));
        t.integer(seed("seed").parameter().start(-1));
        (info, t.into_variables())
    }

    #[test]
    fn document_content() {
        let (info, vars) = sample();
        let view = ModelVariables::of_table(&vars).unwrap();
        let x = model_description(&info, &vars, &view);
        assert!(x.contains("fmiVersion=\"3.0\""));
        assert!(x.contains(
            "<Float64 name=\"time\" valueReference=\"0\" description=\"Simulation time\" causality=\"independent\" variability=\"continuous\" declaredType=\"s\"/>"
        ));
        // Units through one type per (unit, display unit), none on variables.
        assert!(x.contains("<TypeDefinitions>\n    <Float64Type name=\"s\" unit=\"s\"/>\n    <Float64Type name=\"rad (deg)\" unit=\"rad\" displayUnit=\"deg\"/>\n    <EnumerationType"), "{x}");
        assert!(x.contains("<Float64 name=\"u\" valueReference=\"1\" causality=\"input\" variability=\"continuous\" declaredType=\"rad (deg)\" start=\"0.0\"/>"), "{x}");
        assert!(!x.contains(" unit=\"rad\" start") && !x.contains("<Float64 name=\"u\" valueReference=\"1\" causality=\"input\" variability=\"continuous\" unit"));
        // One array variable for Q[1..3], start values in one list.
        assert!(
            x.contains("<Float64 name=\"Q\" valueReference=\"2\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\" min=\"0.0\" start=\"1.5 2.0 1e-300\">\n      <Dimension start=\"3\"/>\n    </Float64>"),
            "{x}"
        );
        assert!(!x.contains("Q[1]"));
        assert!(x.contains("description=\"Messages with status fmi3Warning\""));
        assert!(!x.contains("fmi2"));
        assert!(x.contains("<Int32 name=\"n\" valueReference=\"5\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\" min=\"0\" max=\"3\" start=\"1\"/>"), "{x}");
        assert!(x.contains("<Enumeration name=\"how\" valueReference=\"6\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\" declaredType=\"Mode\" start=\"1\"/>"));
        assert!(x.contains("<EnumerationType name=\"Mode\" description=\"How to run\">\n      <Item name=\"off\" value=\"0\" description=\"Switched off\"/>"));
        assert!(x.contains("<Boolean name=\"go\" valueReference=\"7\" causality=\"input\" variability=\"discrete\" start=\"false\"/>"), "{x}");
        assert!(x.contains("<String name=\"s\" valueReference=\"8\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\">\n      <Start value=\"&lt;a&amp;b&gt;\"/>\n    </String>"));
        // Outputs and initial unknowns by value reference: y feeds through
        // u (1); cmd starts from go (7) and every parameter (Q, n, how, s).
        assert!(x.contains("<Output valueReference=\"3\" dependencies=\"1\"/>"));
        assert!(x.contains("<Output valueReference=\"4\" dependencies=\"\"/>"));
        assert!(
            x.contains("<InitialUnknown valueReference=\"9\" dependencies=\"2 5 6 7 8 10\"/>"),
            "{x}"
        );
        // A seed: the Integer's 32 bits as an unsigned 64-bit variable.
        assert!(x.contains("<UInt64 name=\"seed\" valueReference=\"10\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\" min=\"0\" max=\"4294967295\" start=\"4294967295\"/>"), "{x}");
        let outputs = x.find("<Output").unwrap();
        assert!(x.rfind("<Output").unwrap() < x.find("<InitialUnknown").unwrap());
        assert!(x.find("<ModelVariables>").unwrap() < outputs);
    }

    #[test]
    fn token_differs_from_the_fmi2_guid_and_follows_the_interface() {
        let (info, vars) = sample();
        let view = ModelVariables::of_table(&vars).unwrap();
        let token = instantiation_token(&info, &vars, &view);
        assert!(token.starts_with('{') && token.ends_with('}'), "{token}");
        assert_ne!(token, crate::xml::guid(&info, &vars));
        let doc = model_description(&info, &vars, &view);
        assert!(doc.contains(&format!("instantiationToken=\"{token}\"")));
        assert_eq!(doc, model_description(&info, &vars, &view), "deterministic");
        let mut changed = vars.clone();
        changed[0].description = Some("other".into());
        let view2 = ModelVariables::of_table(&changed).unwrap();
        assert_ne!(instantiation_token(&info, &changed, &view2), token);
    }
}
