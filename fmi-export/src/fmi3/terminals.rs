//! `terminalsAndIcons/terminalsAndIcons.xml` (FMI 3.0): the model's
//! [`Terminal`]s, each a group of variables a system tool can connect in
//! one go to a terminal of the same `terminalKind` on another FMU (the
//! plant's sensors to the controller's measurements). Members are matched
//! by name (`matchingRule="plug"`), every member a `signal`; each must be
//! an FMI 3.0 variable whose causality a signal allows.

use std::fmt::Write;

use super::model_variables::ModelVariables;
use crate::model_info::{ModelInfo, Terminal};
use crate::variables::{Causality, Variable};
use crate::xml::escape;

/// Causalities FMI 3.0 allows for a `signal` member.
fn signal_causality(c: Causality) -> bool {
    matches!(
        c,
        Causality::Input
            | Causality::Output
            | Causality::Parameter
            | Causality::CalculatedParameter
    )
}

fn check(t: &Terminal, vars: &[Variable], view: &ModelVariables) -> Result<(), String> {
    if t.members.is_empty() {
        return Err(format!("terminal '{}' has no members", t.name));
    }
    for m in &t.members {
        let v = view
            .by_name(m)
            .ok_or_else(|| format!("terminal '{}': '{m}' is not an FMI 3.0 variable", t.name))?;
        let first = v.elements.clone().map(|r| &vars[r.start]);
        if !first.is_some_and(|f| signal_causality(f.causality)) {
            return Err(format!(
                "terminal '{}': '{m}' is neither an input, an output nor a parameter",
                t.name
            ));
        }
    }
    Ok(())
}

/// The document, or `None` for a model without terminals.
pub fn terminals_and_icons(
    info: &ModelInfo,
    vars: &[Variable],
    view: &ModelVariables,
) -> Result<Option<String>, String> {
    if info.terminals.is_empty() {
        return Ok(None);
    }
    let mut o = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiTerminalsAndIcons fmiVersion=\"3.0\">\n  <Terminals>\n",
    );
    for t in &info.terminals {
        check(t, vars, view)?;
        let _ = writeln!(
            o,
            "    <Terminal name=\"{}\" matchingRule=\"plug\" terminalKind=\"{}\" description=\"{}\">",
            escape(&t.name),
            escape(&t.kind),
            escape(&t.description)
        );
        for m in &t.members {
            let _ = writeln!(
                o,
                "      <TerminalMemberVariable variableName=\"{0}\" memberName=\"{0}\" variableKind=\"signal\"/>",
                escape(m)
            );
        }
        o.push_str("    </Terminal>\n");
    }
    o.push_str("  </Terminals>\n</fmiTerminalsAndIcons>\n");
    Ok(Some(o))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::Table;
    use crate::variables::*;

    fn table() -> (Vec<Variable>, ModelVariables) {
        let mut t = Table::new();
        t.real(real("u").input().start(0.0));
        t.real(real("y_meas").output());
        t.real(real("x").output());
        t.real(real("inner"));
        let vars = t.into_variables();
        let view = ModelVariables::of_table(&vars).unwrap();
        (vars, view)
    }

    #[test]
    fn members_are_plugged_signals_of_existing_variables() {
        let (vars, view) = table();
        let info = ModelInfo::new("M", "M").terminal(
            Terminal::new("sensors", "_M.Sensors", "What <M> measures").members(["y_meas", "x"]),
        );
        let x = terminals_and_icons(&info, &vars, &view).unwrap().unwrap();
        assert!(x.starts_with(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiTerminalsAndIcons fmiVersion=\"3.0\">"
        ));
        assert!(x.contains("<Terminal name=\"sensors\" matchingRule=\"plug\" terminalKind=\"_M.Sensors\" description=\"What &lt;M&gt; measures\">\n      <TerminalMemberVariable variableName=\"y_meas\" memberName=\"y_meas\" variableKind=\"signal\"/>\n      <TerminalMemberVariable variableName=\"x\""), "{x}");
        assert_eq!(
            terminals_and_icons(&ModelInfo::new("M", "M"), &vars, &view),
            Ok(None)
        );
    }

    #[test]
    fn unknown_and_local_members_are_refused() {
        let (vars, view) = table();
        let bad = |m: &str| {
            let info =
                ModelInfo::new("M", "M").terminal(Terminal::new("t", "_M.T", "").members([m]));
            terminals_and_icons(&info, &vars, &view).unwrap_err()
        };
        assert_eq!(
            bad("nope"),
            "terminal 't': 'nope' is not an FMI 3.0 variable"
        );
        assert!(bad("inner").contains("'inner' is neither an input"));
        assert!(bad("time").contains("'time' is neither"));
    }
}
