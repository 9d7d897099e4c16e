//! What the command line adds to a scenario: the lookup of a scenario by built-in name or
//! file (the same for every subcommand), the listing of the built-in scenarios, and the
//! `--set COMPONENT.VAR=VALUE`, `--stop` and `--step` overrides.

use crate::error::HarnessError;
use crate::scenario::{split_signal, ParamValue, Scenario, Value, BUILTIN};
use crate::run::Fmus;
use hydroarm_fmi2_schema::{Causality, Variability, VariableKind};
use std::path::{Path, PathBuf};

/// The names of the built-in scenarios, comma-separated (for `--help` and error messages).
pub fn builtin_names() -> String {
    BUILTIN.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
}

/// Where a scenario came from.
#[derive(Clone, Debug, PartialEq)]
pub enum Source {
    /// A scenario compiled into the binary (`scenario::BUILTIN`), by name.
    Builtin(&'static str),
    /// A TOML file.
    File(PathBuf),
}

/// The scenario `name`: a built-in name first, else a file path. An unknown name that is
/// not a file either lists the built-in names.
pub fn lookup(name: &str) -> Result<(Scenario, Source, String), HarnessError> {
    if let Some((n, text)) = BUILTIN.iter().find(|(n, _)| *n == name) {
        let s = Scenario::from_toml(text).map_err(|e| HarnessError::scenario(format!("built-in scenario {n}: {e}")))?;
        return Ok((s, Source::Builtin(n), text.to_string()));
    }
    let path = Path::new(name);
    if !path.is_file() {
        return Err(HarnessError::scenario(format!(
            "no built-in scenario named \"{name}\" and no file {name} (built-in scenarios: {}; `hydroarm scenarios` lists them)",
            builtin_names()
        )));
    }
    let text = std::fs::read_to_string(path).map_err(|e| HarnessError::io(format!("cannot read {}: {e}", path.display())))?;
    let s = Scenario::from_toml(&text).map_err(|e| HarnessError::scenario(format!("{}: {e}", path.display())))?;
    Ok((s, Source::File(path.to_path_buf()), text))
}

/// `hydroarm scenarios`: every built-in scenario with its description, FMUs, experiment,
/// presets and comparisons.
pub fn listing() -> Result<String, HarnessError> {
    let mut out = String::new();
    for (name, text) in BUILTIN {
        let s = Scenario::from_toml(text).map_err(|e| HarnessError::scenario(format!("built-in scenario {name}: {e}")))?;
        out += &format!("{name}\n  {}\n", one_line(&s.description));
        let fmus: Vec<String> = s.components.iter().map(|(c, comp)| format!("{c} = {}", comp.fmu)).collect();
        let e = &s.experiment;
        out += &format!("  FMUs: {}; {} s to {} s in steps of {} s\n", fmus.join(", "), e.start, e.stop, e.step);
        out += "  presets:\n";
        for (p, preset) in &s.presets {
            let kind = match preset.kind {
                crate::scenario::ControllerKind::Conventional => "conventional",
                crate::scenario::ControllerKind::Hybrid => "hybrid",
            };
            out += &format!("    {p} ({kind}): {}\n", one_line(&preset.description));
        }
        out += "  comparisons:\n";
        for c in &s.comparisons {
            out += &format!("    \"{}\": {} against {}\n", c.name, c.conventional, c.hybrid);
        }
        out += &format!("  sweep: {}; tuning: {}\n\n", if s.sweep.is_some() { "yes" } else { "no" }, if s.tuning.is_some() { "yes" } else { "no" });
    }
    out += "Use one with -s NAME, or pass a scenario file (TOML) with -s FILE; `extends = \"NAME\"` in a file starts from a built-in scenario.\n";
    Ok(out)
}

fn one_line(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The command line's changes to a scenario.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Overrides {
    /// `COMPONENT.VAR=VALUE`, as given.
    pub set: Vec<String>,
    pub stop: Option<f64>,
    pub step: Option<f64>,
}

/// Splits `COMPONENT.VAR=VALUE`.
pub fn split_set(arg: &str) -> Result<(&str, &str, &str), HarnessError> {
    let bad = || HarnessError::scenario(format!("--set {arg}: expected COMPONENT.VARIABLE=VALUE, e.g. --set plant.contact.K_e=2e4"));
    let (lhs, value) = arg.split_once('=').ok_or_else(bad)?;
    let (c, v) = split_signal(lhs.trim()).map_err(|_| bad())?;
    if c.is_empty() || v.is_empty() || value.trim().is_empty() {
        return Err(bad());
    }
    Ok((c, v, value.trim()))
}

/// `text` as a value of the FMI type of `var` (a Real: any finite number; an Integer or
/// Enumeration: a whole number in 32 bits; a Boolean: true or false; a String: the text).
pub fn typed_value(what: &str, kind: &VariableKind, text: &str) -> Result<ParamValue, HarnessError> {
    let bad = |m: String| HarnessError::scenario(format!("{what}: {m}"));
    match kind {
        VariableKind::Real(_) => {
            let x: f64 = text.parse().map_err(|_| bad(format!("\"{text}\" is not a number (the variable is a Real)")))?;
            if !x.is_finite() {
                return Err(bad(format!("{text} is not a finite number")));
            }
            Ok(ParamValue::Float(x))
        }
        VariableKind::Integer(_) | VariableKind::Enumeration(_) => {
            let i: i64 = text.parse().map_err(|_| bad(format!("\"{text}\" is not a whole number (the variable is an {})", kind.type_name())))?;
            if i32::try_from(i).is_err() {
                return Err(bad(format!("{i} does not fit a 32-bit Integer")));
            }
            Ok(ParamValue::Int(i))
        }
        VariableKind::Boolean(_) => match text {
            "true" => Ok(ParamValue::Bool(true)),
            "false" => Ok(ParamValue::Bool(false)),
            _ => Err(bad(format!("\"{text}\" is not true or false (the variable is a Boolean)"))),
        },
        VariableKind::String(_) => Ok(ParamValue::Str(text.trim_matches('"').to_string())),
    }
}

/// Applies `o` to `scenario`: `--stop` and `--step` replace the experiment's (then every
/// check of the scenario runs again); each `--set` is checked against the component's FMU
/// (the variable exists, takes start values, and the value has its type) and becomes the
/// component's start value, above every preset's for the controller. Returns one line per
/// change for the command's output.
pub fn apply(scenario: &mut Scenario, fmus: &Fmus, o: &Overrides) -> Result<Vec<String>, HarnessError> {
    let mut lines = Vec::new();
    if let Some(stop) = o.stop {
        lines.push(format!("--stop: experiment.stop = {stop} s (scenario {} s)", scenario.experiment.stop));
        scenario.experiment.stop = stop;
    }
    if let Some(step) = o.step {
        lines.push(format!("--step: experiment.step = {step} s (scenario {} s)", scenario.experiment.step));
        scenario.experiment.step = step;
    }
    if o.stop.is_some() || o.step.is_some() {
        scenario.validate().map_err(|e| HarnessError::scenario(format!("after --stop/--step: {e}")))?;
    }
    for arg in &o.set {
        let (c, v, text) = split_set(arg)?;
        let names: Vec<&str> = scenario.components.keys().map(String::as_str).collect();
        if !scenario.components.contains_key(c) {
            return Err(HarnessError::scenario(format!("--set {arg}: no component \"{c}\" (components: {})", names.join(", "))));
        }
        let fmu = fmus.get(c)?;
        let var = fmu.variable(v).map_err(|e| HarnessError::scenario(format!("--set {arg}: {e}")))?;
        if !matches!(var.causality, Causality::Parameter | Causality::Input) || var.variability == Variability::Constant {
            return Err(HarnessError::scenario(format!(
                "--set {arg}: {c}.{v} is {} {}: only parameters and inputs take start values",
                format!("{:?}", var.variability).to_lowercase(),
                format!("{:?}", var.causality).to_lowercase()
            )));
        }
        let value = typed_value(&format!("--set {arg}"), &var.kind, text)?;
        let entry = Value { value, why: "set on the command line (--set)".into() };
        lines.push(format!("--set: {c}.{v} = {}", entry.value));
        if c == "controller" {
            for p in scenario.presets.values_mut() {
                if p.parameters.contains_key(v) {
                    p.parameters.insert(v.to_string(), entry.clone());
                }
            }
        }
        scenario.components.get_mut(c).expect("checked").parameters.insert(v.to_string(), entry);
    }
    Ok(lines)
}

/// The metrics `hydroarm run` prints, with their units (`1`: dimensionless, relative to F_d).
pub const RUN_METRICS: [(&str, &str); 8] = [
    ("first_contact", "s"),
    ("settling_time", "s"),
    ("force_error", "N"),
    ("overshoot", "%"),
    ("trajectory_error", "m"),
    ("disturbance_response", "1"),
    ("itae_force", "N s^2"),
    ("itae_position", "m s^2"),
];

/// A value with 6 significant digits (never `0.000000` for a small value).
pub fn significant(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if (1e-3..1e6).contains(&a) {
        let decimals = (5 - a.log10().floor() as i32).max(0) as usize;
        format!("{v:.decimals$}")
    } else {
        format!("{v:.5e}")
    }
}

/// The text of `hydroarm run`'s metrics: one line per arm and metric, value and unit.
pub fn metrics_text(arms: &[String], metrics: &[crate::metrics::ArmMetrics]) -> String {
    let mut s = String::new();
    for (arm, m) in arms.iter().zip(metrics) {
        s += &format!("{arm}:\n");
        for (key, unit) in RUN_METRICS {
            let v = match m.get(key) {
                crate::metrics::Metric::Value { value } => format!("{} {unit}", significant(*value)),
                crate::metrics::Metric::Unavailable { reason, .. } => format!("n/a ({reason})"),
            };
            s += &format!("  {key:<22} {v}\n");
        }
    }
    s
}

/// `hydroarm run --json`: the metrics per arm with their units.
pub fn metrics_json(scenario: &Scenario, preset: &str, arms: &[String], metrics: &[crate::metrics::ArmMetrics]) -> String {
    let mut per_arm = serde_json::Map::new();
    for (arm, m) in arms.iter().zip(metrics) {
        let mut o = serde_json::Map::new();
        for (key, unit) in RUN_METRICS {
            let v = match m.get(key) {
                crate::metrics::Metric::Value { value } => serde_json::json!({"value": value, "unit": unit}),
                crate::metrics::Metric::Unavailable { reason, .. } => serde_json::json!({"value": null, "unit": unit, "reason": reason}),
            };
            o.insert(key.to_string(), v);
        }
        per_arm.insert(arm.clone(), serde_json::Value::Object(o));
    }
    let e = &scenario.experiment;
    serde_json::to_string_pretty(&serde_json::json!({
        "scenario": scenario.name,
        "preset": preset,
        "experiment": {"start": e.start, "stop": e.stop, "step": e.step},
        "arms": per_arm,
    }))
    .expect("the metrics serialize")
}
