//! The variable tables of an FMU's `README.md`, generated from its [`Interface`]: a parameter
//! table (name, default, unit, description, and where a `source` function is given, the
//! source of the default) and an input/output table, spliced between the
//! `<!-- parameters:begin -->` / `<!-- parameters:end -->` and
//! `<!-- variables:begin -->` / `<!-- variables:end -->` markers. Every FMU's `tests/readme.rs`
//! checks its README with [`check_readme`] and rewrites it when `UPDATE_README` is set.

use crate::schema::{Causality, Variability};
use crate::variables::TypeSpec;
use crate::Interface;

/// The parameter and the input/output tables (Markdown). `source` gives, per parameter
/// name, where its default comes from; it must not be empty for any parameter.
pub fn tables(iface: &Interface, source: Option<&dyn Fn(&str) -> &'static str>) -> Result<(String, String), String> {
    let mut params = match source {
        Some(_) => String::from("| name | default | unit | description | source of the default |\n| --- | --- | --- | --- | --- |\n"),
        None => String::from("| name | default | unit | description |\n| --- | --- | --- | --- |\n"),
    };
    let mut io = String::from("| name | causality | type | unit | description |\n| --- | --- | --- | --- | --- |\n");
    for v in &iface.table.vars {
        let (ty, default, unit) = match &v.ty {
            TypeSpec::Real { start, unit, .. } => ("Real", start.map(|x| format!("{x}")).unwrap_or_default(), unit.unwrap_or("")),
            TypeSpec::Integer { start, .. } => ("Integer", start.map(|s| s.to_string()).unwrap_or_default(), ""),
            TypeSpec::Enumeration { start, declared_type } => {
                let item = iface
                    .enumerations
                    .iter()
                    .find(|t| t.name == *declared_type)
                    .and_then(|t| t.enumeration.items.iter().find(|i| Some(i.value) == *start))
                    .map(|i| format!("{} ({})", i.value, i.name))
                    .unwrap_or_default();
                ("Enumeration", item, "")
            }
            TypeSpec::Boolean { start } => ("Boolean", start.map(|s| s.to_string()).unwrap_or_default(), ""),
            TypeSpec::String { start } => ("String", start.clone().unwrap_or_default(), ""),
        };
        match v.causality {
            Causality::Parameter => {
                let tunable = if v.variability == Variability::Tunable { " (tunable)" } else { "" };
                match source {
                    Some(f) => {
                        let src = f(&v.name);
                        if src.is_empty() {
                            return Err(format!("no source for {}", v.name));
                        }
                        params.push_str(&format!("| `{}` | {default} | {unit} | {}{tunable} | {src} |\n", v.name, v.description));
                    }
                    None => params.push_str(&format!("| `{}` | {default} | {unit} | {}{tunable} |\n", v.name, v.description)),
                }
            }
            Causality::Input | Causality::Output => {
                let c = if v.causality == Causality::Input { "input" } else { "output" };
                io.push_str(&format!("| `{}` | {c} | {ty} | {unit} | {} |\n", v.name, v.description));
            }
            _ => {}
        }
    }
    Ok((params, io))
}

/// `text` with the part between the `<!-- {marker}:begin -->` line and `<!-- {marker}:end -->`
/// replaced by `table`.
pub fn splice(text: &str, marker: &str, table: &str) -> Result<String, String> {
    let begin = format!("<!-- {marker}:begin -->\n");
    let end = format!("<!-- {marker}:end -->");
    let i = text.find(&begin).ok_or_else(|| format!("README has no {begin:?}"))? + begin.len();
    let j = text.find(&end).ok_or_else(|| format!("README has no {end:?}"))?;
    if j < i {
        return Err(format!("README: {end:?} before {begin:?}"));
    }
    Ok(format!("{}{}{}", &text[..i], table, &text[j..]))
}

/// Checks that the README at `path` carries the current tables of `iface`; with `update`
/// it rewrites them instead. The error says what is stale and how to regenerate.
pub fn check_readme(path: &std::path::Path, iface: &Interface, source: Option<&dyn Fn(&str) -> &'static str>, update: bool) -> Result<(), String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let (params, io) = tables(iface, source)?;
    let fresh = splice(&splice(&text, "parameters", &params)?, "variables", &io)?;
    if update {
        if fresh != text {
            std::fs::write(path, &fresh).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        }
        Ok(())
    } else if fresh == text {
        Ok(())
    } else {
        Err(format!("{}: the variable tables are stale: rerun its readme test with UPDATE_README=1", path.display()))
    }
}
