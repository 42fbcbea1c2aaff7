//! `documentation/index.html`: a short page listing the variables, written
//! from the same table as the XML.

use std::fmt::Write;

use crate::model_info::ModelInfo;
use crate::variables::{VarType, Variable};
use crate::xml::{causality_str, escape, fmt_f64, variability_str};

fn start_str(v: &Variable) -> String {
    match &v.ty {
        VarType::Real { start, .. } => start.map(fmt_f64),
        VarType::Integer { start, .. } | VarType::Enumeration { start, .. } => {
            start.map(|x| x.to_string())
        }
        VarType::Boolean { start } => start.map(|b| b.to_string()),
        VarType::String { start } => start.as_ref().map(|s| format!("\"{s}\"")),
    }
    .unwrap_or_default()
}

fn type_str(v: &Variable) -> &'static str {
    match v.ty {
        VarType::Real { .. } => "Real",
        VarType::Integer { .. } => "Integer",
        VarType::Enumeration { .. } => "Enumeration",
        VarType::Boolean { .. } => "Boolean",
        VarType::String { .. } => "String",
    }
}

/// The HTML page.
pub fn documentation(info: &ModelInfo, vars: &[Variable]) -> String {
    let mut o = String::new();
    let title = escape(&info.model_name);
    let _ = writeln!(
        o,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{title}</title>\n\
         <style>body{{font-family:sans-serif}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #999;padding:2px 6px;text-align:left}}</style>\n</head>\n<body>\n<h1>{title}</h1>"
    );
    if let Some(d) = &info.description {
        let _ = writeln!(o, "<p>{}</p>", escape(d));
    }
    let _ = writeln!(
        o,
        "<p>FMI 2.0 Co-Simulation FMU, model identifier <code>{}</code>.</p>",
        escape(&info.model_identifier)
    );
    if let Some(e) = &info.default_experiment {
        let _ = write!(
            o,
            "<p>Default experiment: start {} s",
            fmt_f64(e.start_time)
        );
        if let Some(t) = e.stop_time {
            let _ = write!(o, ", stop {} s", fmt_f64(t));
        }
        if let Some(h) = e.step_size {
            let _ = write!(o, ", communication step {} s", fmt_f64(h));
        }
        o.push_str(".</p>\n");
    }
    o.push_str(
        "<table>\n<tr><th>Name</th><th>Type</th><th>Causality</th><th>Variability</th>\
         <th>Unit</th><th>Start</th><th>Description</th></tr>\n",
    );
    for v in vars {
        let unit = match &v.ty {
            VarType::Real { unit, .. } => unit.clone().unwrap_or_default(),
            _ => String::new(),
        };
        let _ = writeln!(
            o,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&v.name),
            type_str(v),
            causality_str(v.causality),
            variability_str(v.variability),
            escape(&unit),
            escape(&start_str(v)),
            escape(v.description.as_deref().unwrap_or("")),
        );
    }
    o.push_str("</table>\n</body>\n</html>\n");
    o
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::*;

    #[test]
    fn lists_every_variable() {
        let info = ModelInfo::new("Demo <1>", "Demo");
        let vars = vec![
            real("u_s")
                .input()
                .unit("m/s")
                .start(0.0)
                .describe("Trolley setpoint velocity"),
            boolean("slack").output(),
        ];
        let h = documentation(&info, &vars);
        assert!(h.contains("<title>Demo &lt;1&gt;</title>"));
        assert!(h.contains(
            "<tr><td><code>u_s</code></td><td>Real</td><td>input</td><td>continuous</td><td>m/s</td><td>0.0</td><td>Trolley setpoint velocity</td></tr>"
        ));
        assert!(h.contains("<code>slack</code></td><td>Boolean</td><td>output</td>"));
    }
}
