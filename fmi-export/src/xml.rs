//! `modelDescription.xml` (FMI 2.0) written from the [`ModelInfo`] and the
//! variable table. The output is deterministic (no generation date), and the
//! GUID is the FNV-1a 128 hash of the document written with an empty GUID,
//! so it changes exactly when the interface does.

use std::fmt::Write;

use crate::hash::guid_of;
use crate::model_info::ModelInfo;
use crate::variables::{Causality, Initial, VarType, Variability, Variable};

/// XML-escapes text for attribute values and content.
pub fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            '\n' => o.push_str("&#10;"),
            '\r' => o.push_str("&#13;"),
            '\t' => o.push_str("&#9;"),
            // Not representable in XML 1.0 at all.
            c if (c as u32) < 0x20 => o.push('\u{fffd}'),
            c => o.push(c),
        }
    }
    o
}

/// Shortest representation that reads back to the same bits, as xs:double.
pub fn fmt_f64(x: f64) -> String {
    if x.is_nan() {
        "NaN".to_owned()
    } else if x.is_infinite() {
        if x > 0.0 { "INF" } else { "-INF" }.to_owned()
    } else {
        format!("{x:?}")
    }
}

fn bool_str(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

pub fn causality_str(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

pub fn variability_str(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub fn initial_str(i: Initial) -> Option<&'static str> {
    match i {
        Initial::Exact => Some("exact"),
        Initial::Approx => Some("approx"),
        Initial::Calculated => Some("calculated"),
        Initial::None => None,
    }
}

/// The GUID of a model (what `fmi2Instantiate` compares `fmuGUID` with).
pub fn guid(info: &ModelInfo, vars: &[Variable]) -> String {
    guid_of(&write_document(info, vars, ""))
}

/// The complete `modelDescription.xml`.
pub fn model_description(info: &ModelInfo, vars: &[Variable]) -> String {
    write_document(info, vars, &guid(info, vars))
}

fn attr(out: &mut String, name: &str, value: Option<&str>) {
    if let Some(v) = value {
        let _ = write!(out, " {name}=\"{}\"", escape(v));
    }
}

fn write_document(info: &ModelInfo, vars: &[Variable], guid: &str) -> String {
    let mut o = String::with_capacity(4096 + 300 * vars.len());
    o.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription");
    attr(&mut o, "fmiVersion", Some("2.0"));
    attr(&mut o, "modelName", Some(&info.model_name));
    attr(&mut o, "guid", Some(guid));
    attr(&mut o, "description", info.description.as_deref());
    attr(&mut o, "author", info.author.as_deref());
    attr(&mut o, "version", info.version.as_deref());
    attr(&mut o, "copyright", info.copyright.as_deref());
    attr(&mut o, "license", info.license.as_deref());
    attr(&mut o, "generationTool", Some(&info.generation_tool));
    attr(&mut o, "variableNamingConvention", Some("structured"));
    attr(&mut o, "numberOfEventIndicators", Some("0"));
    o.push_str(">\n");

    // Capability flags: what the layer implements (all honoured).
    o.push_str("  <CoSimulation");
    attr(&mut o, "modelIdentifier", Some(&info.model_identifier));
    for (flag, value) in [
        ("needsExecutionTool", false),
        ("canHandleVariableCommunicationStepSize", true),
        ("canInterpolateInputs", false),
        ("canRunAsynchronuously", false),
        ("canBeInstantiatedOnlyOncePerProcess", false),
        ("canNotUseMemoryManagementFunctions", true),
        ("canGetAndSetFMUstate", true),
        ("canSerializeFMUstate", true),
        ("providesDirectionalDerivative", false),
    ] {
        attr(&mut o, flag, Some(bool_str(value)));
    }
    attr(&mut o, "maxOutputDerivativeOrder", Some("0"));
    o.push_str("/>\n");

    if !info.unit_definitions.is_empty() {
        o.push_str("  <UnitDefinitions>\n");
        for u in &info.unit_definitions {
            o.push_str("    <Unit");
            attr(&mut o, "name", Some(&u.name));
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
                        attr(&mut o, n, Some(&e.to_string()));
                    }
                }
                if b.factor != 1.0 {
                    attr(&mut o, "factor", Some(&fmt_f64(b.factor)));
                }
                if b.offset != 0.0 {
                    attr(&mut o, "offset", Some(&fmt_f64(b.offset)));
                }
                o.push_str("/>\n");
            }
            for d in &u.display_units {
                o.push_str("      <DisplayUnit");
                attr(&mut o, "name", Some(&d.name));
                attr(&mut o, "factor", Some(&fmt_f64(d.factor)));
                attr(&mut o, "offset", Some(&fmt_f64(d.offset)));
                o.push_str("/>\n");
            }
            o.push_str("    </Unit>\n");
        }
        o.push_str("  </UnitDefinitions>\n");
    }

    // No TypeDefinitions: the model's enumeration types are its only type
    // definitions, and FMI 2.0 gets their variables as Integers (below).

    if !info.log_categories.is_empty() {
        o.push_str("  <LogCategories>\n");
        for c in &info.log_categories {
            o.push_str("    <Category");
            attr(&mut o, "name", Some(&c.name));
            attr(&mut o, "description", Some(&c.description));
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
    for (i, v) in vars.iter().enumerate() {
        let _ = writeln!(o, "    <!-- index {} -->", i + 1);
        write_variable(&mut o, info, v);
    }
    o.push_str("  </ModelVariables>\n");

    write_model_structure(&mut o, vars);
    o.push_str("</fmiModelDescription>\n");
    o
}

fn write_variable(o: &mut String, info: &ModelInfo, v: &Variable) {
    o.push_str("    <ScalarVariable");
    attr(o, "name", Some(&v.name));
    attr(o, "valueReference", Some(&v.vr.to_string()));
    attr(o, "description", v.description.as_deref());
    attr(o, "causality", Some(causality_str(v.causality)));
    attr(o, "variability", Some(variability_str(v.variability)));
    attr(o, "initial", initial_str(v.effective_initial()));
    o.push_str(">\n      ");
    match &v.ty {
        VarType::Real {
            start,
            unit,
            display_unit,
            min,
            max,
            nominal,
        } => {
            o.push_str("<Real");
            attr(o, "unit", unit.as_deref());
            attr(o, "displayUnit", display_unit.as_deref());
            attr(o, "min", min.map(fmt_f64).as_deref());
            attr(o, "max", max.map(fmt_f64).as_deref());
            attr(o, "nominal", nominal.map(fmt_f64).as_deref());
            attr(o, "start", start.map(fmt_f64).as_deref());
        }
        VarType::Integer { start, min, max } => {
            o.push_str("<Integer");
            attr(o, "min", min.map(|x| x.to_string()).as_deref());
            attr(o, "max", max.map(|x| x.to_string()).as_deref());
            attr(o, "start", start.map(|x| x.to_string()).as_deref());
        }
        // An enumeration as an Integer over its items' values: libcosim
        // ignores FMI 2.0 Enumeration variables and Ecos cannot set them, so
        // only the default item could be chosen there. The items' names are
        // in the variable's description; FMI 3.0 keeps the Enumeration.
        VarType::Enumeration {
            declared_type,
            start,
        } => {
            let values = info
                .enum_type(declared_type)
                .map(|t| t.items.iter().map(|i| i.value).collect::<Vec<_>>())
                .unwrap_or_default();
            o.push_str("<Integer");
            attr(
                o,
                "min",
                values.iter().min().map(|x| x.to_string()).as_deref(),
            );
            attr(
                o,
                "max",
                values.iter().max().map(|x| x.to_string()).as_deref(),
            );
            attr(o, "start", start.map(|x| x.to_string()).as_deref());
        }
        VarType::Boolean { start } => {
            o.push_str("<Boolean");
            attr(o, "start", start.map(bool_str));
        }
        VarType::String { start } => {
            o.push_str("<String");
            attr(o, "start", start.as_deref());
        }
    }
    o.push_str("/>\n    </ScalarVariable>\n");
}

/// 1-based indices into ModelVariables of the outputs and the initial
/// unknowns (outputs with initial approx/calculated, calculated
/// parameters), with their dependencies:
///
/// - at communication points, an output depends on the inputs it declares
///   with `depends_on` (none: no direct feedthrough);
/// - at the end of initialisation, on those, on the inputs it declares with
///   `initially_depends_on`, and on every parameter (the model reads them
///   all at `fmi2ExitInitializationMode`). FMI 2.0 reads a missing
///   `dependencies` attribute as "depends on every known", which makes
///   masters see algebraic loops that are not there.
fn write_model_structure(o: &mut String, vars: &[Variable]) {
    let index_of = |name: &str| vars.iter().position(|v| v.name == name).map(|i| i + 1);
    let list = |mut deps: Vec<usize>| {
        deps.sort_unstable();
        deps.dedup();
        deps.iter()
            .map(usize::to_string)
            .collect::<Vec<_>>()
            .join(" ")
    };
    let direct = |v: &Variable| -> Vec<usize> {
        v.depends_on
            .iter()
            .flatten()
            .filter_map(|n| index_of(n))
            .collect()
    };
    let parameters: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Parameter)
        .map(|(i, _)| i + 1)
        .collect();
    let outputs: Vec<(usize, &Variable)> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| (i + 1, v))
        .collect();
    let initial_unknowns: Vec<(usize, &Variable)> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            (v.causality == Causality::Output
                && matches!(v.effective_initial(), Initial::Approx | Initial::Calculated))
                || v.causality == Causality::CalculatedParameter
        })
        .map(|(i, v)| (i + 1, v))
        .collect();

    o.push_str("  <ModelStructure>\n");
    if !outputs.is_empty() {
        o.push_str("    <Outputs>\n");
        for (i, v) in outputs {
            let _ = writeln!(
                o,
                "      <Unknown index=\"{i}\" dependencies=\"{}\"/>",
                list(direct(v))
            );
        }
        o.push_str("    </Outputs>\n");
    }
    if !initial_unknowns.is_empty() {
        o.push_str("    <InitialUnknowns>\n");
        for (i, v) in initial_unknowns {
            let mut deps = direct(v);
            deps.extend(v.initially_depends_on.iter().filter_map(|n| index_of(n)));
            deps.extend(&parameters);
            let _ = writeln!(
                o,
                "      <Unknown index=\"{i}\" dependencies=\"{}\"/>",
                list(deps)
            );
        }
        o.push_str("    </InitialUnknowns>\n");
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
            .describe("a \"quoted\" model")
            .default_experiment(0.0, Some(1.0), None, Some(0.01))
            .unit(
                Unit::new("rad")
                    .rad(1)
                    .display("deg", 57.29577951308232, 0.0),
            )
            .unit(Unit::new("1"))
            .enumeration_type(
                EnumType::new("Mode", "How to run")
                    .item("off", 0, "Switched off")
                    .item("on", 1, "Running"),
            );
        let mut t = Table::new();
        t.real(real("u").input().start(0.0).unit("rad").display_unit("deg"));
        t.real(real("y").output().depends_on(&["u"]));
        t.real(real("z").output());
        t.real(real("p").parameter().start(0.1));
        t.real(real("q").calculated_parameter());
        t.real(real("w").output().exact().start(1e-300));
        t.integer(integer("mode").parameter().start(1).min(0).max(3));
        t.boolean(boolean("flag").output().describe("tab\there"));
        t.string(string("s").parameter().start("<a&b>"));
        t.integer(enumeration("how", "Mode").parameter().start(1));
        t.boolean(boolean("go").input().start(false));
        t.real(real("cmd").output().initially_depends_on(&["go"]));
        (info, t.into_variables())
    }

    #[test]
    fn floats_round_trip() {
        for x in [
            0.1,
            1.0 / 3.0,
            1e-300,
            -2.5e20,
            57.29577951308232,
            5e-324,
            f64::MAX,
            0.0,
            -0.0,
        ] {
            let s = fmt_f64(x);
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{s}");
        }
        assert_eq!(fmt_f64(f64::INFINITY), "INF");
        assert_eq!(fmt_f64(f64::NEG_INFINITY), "-INF");
        assert_eq!(fmt_f64(f64::NAN), "NaN");
    }

    #[test]
    fn document_content() {
        let (info, vars) = sample();
        validate_table(&vars).unwrap();
        crate::validate_model(&info, &vars).unwrap();
        let x = model_description(&info, &vars);
        assert!(x.contains("modelName=\"M &amp; &lt;N&gt;\""));
        assert!(x.contains("description=\"a &quot;quoted&quot; model\""));
        assert!(
            x.contains("<DisplayUnit name=\"deg\" factor=\"57.29577951308232\" offset=\"0.0\"/>")
        );
        assert!(x.contains("<BaseUnit rad=\"1\"/>"));
        assert!(
            x.contains("<DefaultExperiment startTime=\"0.0\" stopTime=\"1.0\" stepSize=\"0.01\"/>")
        );
        assert!(x.contains("canGetAndSetFMUstate=\"true\""));
        assert!(x.contains("canBeInstantiatedOnlyOncePerProcess=\"false\""));
        assert!(x.contains("start=\"&lt;a&amp;b&gt;\""));
        assert!(x.contains("description=\"tab&#9;here\""));
        assert!(x.contains("<Integer min=\"0\" max=\"3\" start=\"1\"/>"));
        // An enumeration variable as an Integer over its type's items, no
        // type definitions (FMI 2.0 masters that ignore enumerations set it).
        assert!(!x.contains("<TypeDefinitions>"));
        assert!(!x.contains("<Enumeration"));
        let mode = &x[x.find("name=\"how\"").expect("the enumeration variable")..];
        assert!(
            mode[..mode.find("</ScalarVariable>").unwrap()]
                .contains("<Integer min=\"0\" max=\"1\" start=\"1\"/>"),
            "{mode}"
        );
        // Inputs carry no initial attribute; parameters are exact.
        assert!(x.contains(
            "name=\"u\" valueReference=\"0\" causality=\"input\" variability=\"continuous\">"
        ));
        assert!(x.contains("name=\"p\" valueReference=\"3\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\">"));
        // Outputs y (2, depends on u = 1), z (3, none), w (6), flag (8), cmd (12).
        assert!(x.contains("<Unknown index=\"2\" dependencies=\"1\"/>"));
        assert!(x.contains("<Unknown index=\"3\" dependencies=\"\"/>"));
        assert!(x.contains("<Unknown index=\"6\" dependencies=\"\"/>"));
        assert!(x.contains("<Unknown index=\"12\" dependencies=\"\"/>"));
        // Initial unknowns: y, z, q (calculated parameter), flag, cmd; not w
        // (exact). They depend on the parameters p, mode, s, how (4 7 9 10),
        // y on u and cmd on go (11) too.
        let iu = &x[x.find("<InitialUnknowns>").unwrap()..];
        for line in [
            "<Unknown index=\"2\" dependencies=\"1 4 7 9 10\"/>",
            "<Unknown index=\"3\" dependencies=\"4 7 9 10\"/>",
            "<Unknown index=\"5\" dependencies=\"4 7 9 10\"/>",
            "<Unknown index=\"8\" dependencies=\"4 7 9 10\"/>",
            "<Unknown index=\"12\" dependencies=\"4 7 9 10 11\"/>",
        ] {
            assert!(iu.contains(line), "{line} missing in\n{iu}");
        }
        assert_eq!(iu.matches("<Unknown").count(), 5);
    }

    #[test]
    fn guid_is_deterministic_and_tracks_the_interface() {
        let (info, mut vars) = sample();
        let g1 = guid(&info, &vars);
        assert_eq!(g1, guid(&info, &vars));
        assert!(model_description(&info, &vars).contains(&format!("guid=\"{g1}\"")));
        vars[0] = real("u").input().start(1.0).unit("rad");
        assert_ne!(g1, guid(&info, &vars));
    }

    #[test]
    fn empty_sections_omitted() {
        let mut info = ModelInfo::new("E", "E");
        info.log_categories.clear();
        let vars = vec![real("p").parameter().start(1.0)];
        let x = model_description(&info, &vars);
        for s in [
            "<UnitDefinitions",
            "<TypeDefinitions",
            "<LogCategories",
            "<Outputs",
            "<InitialUnknowns",
            "<DefaultExperiment",
        ] {
            assert!(!x.contains(s), "{s}");
        }
        assert!(x.contains("<ModelStructure>\n  </ModelStructure>"));
    }
}
