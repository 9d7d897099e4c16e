//! Scenario files: which FMUs, how they are coupled, every start value Table 2 depends on
//! (each with its reason), the controller presets and the comparisons of the report.
//!
//! The format is TOML; see `scenarios/table2.toml`, the default scenario, for every field.

use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// The default scenario, `scenarios/table2.toml`.
pub const TABLE2: &str = include_str!("../../../scenarios/table2.toml");

/// The scenario files shipped in `scenarios/`, by name.
pub const BUILTIN: &[(&str, &str)] = &[
    ("table2", TABLE2),
    ("fixed_base", include_str!("../../../scenarios/fixed_base.toml")),
    ("floating_base", include_str!("../../../scenarios/floating_base.toml")),
    ("no_gust", include_str!("../../../scenarios/no_gust.toml")),
    ("stiff_surface", include_str!("../../../scenarios/stiff_surface.toml")),
    ("three_links", include_str!("../../../scenarios/three_links.toml")),
    ("flexible_aluminium", include_str!("../../../scenarios/flexible_aluminium.toml")),
    ("flexible_soft", include_str!("../../../scenarios/flexible_soft.toml")),
];

/// A start value with the reason it was chosen.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Value {
    pub value: ParamValue,
    /// Why this value (source, standard, paper section, or "our choice" and why).
    pub why: String,
}

/// A start value as written in TOML; its FMI type is checked against the variable's.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(untagged)]
pub enum ParamValue {
    Bool(bool),
    Int(i64),
    Float(f64),
    Str(String),
}

impl std::fmt::Display for ParamValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ParamValue::Bool(b) => write!(f, "{b}"),
            ParamValue::Int(i) => write!(f, "{i}"),
            ParamValue::Float(x) => write!(f, "{x}"),
            ParamValue::Str(s) => write!(f, "\"{s}\""),
        }
    }
}

/// Master algorithm.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum Algorithm {
    /// Components stepped one after the other in `order`, each fed the newest outputs.
    GaussSeidel,
    /// Every component fed the outputs at `t_k`, then all stepped.
    Jacobi,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Experiment {
    pub start: f64,
    pub stop: f64,
    /// Communication step, s.
    pub step: f64,
    pub algorithm: Algorithm,
    /// Stepping order of the components (Gauss-Seidel), e.g. `["controller", "plant"]`.
    pub order: Vec<String>,
    /// Save every FMU's state at each communication point so that a step an FMU discards
    /// can be retried from `t_k` in sub-steps.
    #[serde(default = "yes")]
    pub save_states: bool,
    /// Retries after a discard: sub-steps 2, 4, ... 2^max_refinements.
    #[serde(default = "four")]
    pub max_refinements: u32,
    pub why: String,
}

fn outward() -> String {
    "outward".into()
}
fn yes() -> bool {
    true
}
fn four() -> u32 {
    4
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Component {
    /// File name of the FMU, relative to the FMU directory (`target/fmu` by default).
    pub fmu: String,
    pub why: String,
    /// Start values by variable name.
    #[serde(default)]
    pub parameters: BTreeMap<String, Value>,
}

/// An explicit connection `component.variable -> component.variable`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Connection {
    pub from: String,
    pub to: String,
    pub why: String,
}

/// A signal the harness itself feeds into an input: `value_before` until `at`, `value`
/// from then on.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Source {
    pub to: String,
    #[serde(default)]
    pub value_before: f64,
    pub at: f64,
    pub value: f64,
    pub why: String,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Coupling {
    /// Connect every output to every input of another component with the same name.
    pub by_name: bool,
    #[serde(default)]
    pub connections: Vec<Connection>,
    #[serde(default)]
    pub sources: Vec<Source>,
    pub why: String,
}

/// The initial postures: computed by the harness so that each tip starts `gap` above the
/// surface along its normal (hydroarm-plant's `posture_at_gap`), set as the plant's
/// `A.q_start[i]` and the controller's `A.q[i]` start inputs.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Posture {
    pub gap: f64,
    /// `"outward"`: each elbow away from the other arm (mirror images); `"upstream"`: both
    /// elbows towards -Y (the same shape, translated), so a horizontal current acts alike on both.
    #[serde(default = "outward")]
    pub elbows: String,
    pub why: String,
}

/// A controller preset: start values of the controller on top of `[controller]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Preset {
    pub description: String,
    /// Whether this preset is `conventional` or `hybrid` in the report.
    pub kind: ControllerKind,
    /// Another preset of the scenario whose parameters this one starts from (its own
    /// parameters replace the base's key by key), so shared gains and their reasons are
    /// written once. Resolved when the scenario is read (at most 8 levels).
    #[serde(default)]
    pub extends: Option<String>,
    #[serde(default)]
    pub parameters: BTreeMap<String, Value>,
}

#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ControllerKind {
    Conventional,
    Hybrid,
}

/// One Table 2 comparison: a conventional and a hybrid preset.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Comparison {
    pub name: String,
    pub description: String,
    pub conventional: String,
    pub hybrid: String,
}

/// What the metrics read.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Metrics {
    /// Arm prefixes, e.g. `["arm_left", "arm_right"]`.
    pub arms: Vec<String>,
    /// Plant output of the normal force, relative to the arm: `tip.F_n` (true force).
    pub force: String,
    /// Controller output of the tangential position error, relative to the arm: `error.s`.
    pub tangential_error: String,
    /// Controller parameter of the desired force, relative to the arm: `reference.F_d`.
    pub desired_force: String,
    /// Plant parameter of the disturbance onset (`gust.onset`) and of its size
    /// (`gust.speed`; 0 means no disturbance).
    pub disturbance_onset: String,
    pub disturbance_size: String,
    /// Scale of the tangential position error in the tuning objective, m.
    pub itae_position_scale: f64,
    pub why: String,
}

/// ITAE tuning settings of `hydroarm tune`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tuning {
    pub seed: u64,
    /// Nelder-Mead restarts (run in parallel), each from a seeded perturbation of the start.
    pub restarts: usize,
    /// Nelder-Mead iterations per restart.
    pub iterations: u64,
    /// Tuned parameters of the hybrid's PIDs (log-scale search between bounds).
    pub hybrid_pid: Vec<TunedParameter>,
    /// Tuned impedance parameters of the conventional controller (equal-effort comparison).
    pub impedance: Vec<TunedParameter>,
    pub why: String,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TunedParameter {
    pub name: String,
    pub min: f64,
    pub max: f64,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub name: String,
    pub description: String,
    pub experiment: Experiment,
    pub posture: Option<Posture>,
    pub coupling: Coupling,
    /// Components by instance name (`plant`, `controller`).
    pub components: BTreeMap<String, Component>,
    /// Signals recorded besides every connected one, `component.variable`.
    #[serde(default)]
    pub record: Vec<String>,
    pub presets: BTreeMap<String, Preset>,
    pub comparisons: Vec<Comparison>,
    pub metrics: Metrics,
    pub tuning: Option<Tuning>,
    /// Monte Carlo sweep of `hydroarm sweep` (laws of the uncertain parameters).
    #[serde(default)]
    pub sweep: Option<crate::sweep::SweepSpec>,
    /// The ablation study of `hydroarm compare` and `hydroarm ablation` (docs/ablation.md).
    #[serde(default)]
    pub ablation: Option<crate::ablation::AblationSpec>,
}

impl Scenario {
    /// Parses a scenario and checks what can be checked without the FMUs.
    ///
    /// A file may start with `extends = "<built-in name>"`: its tables are then merged
    /// into the built-in scenario's (values replaced key by key, arrays replaced whole); the
    /// built-in scenario may extend another in turn.
    pub fn from_toml(text: &str) -> Result<Scenario, String> {
        let value = resolve_extends(toml::from_str(text).map_err(|e| e.to_string())?, 0)?;
        let mut s: Scenario = toml::Value::Table(value).try_into().map_err(|e: toml::de::Error| e.to_string())?;
        resolve_preset_extends(&mut s.presets)?;
        s.check()?;
        Ok(s)
    }

    pub fn load(path: &Path) -> Result<Scenario, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Self::from_toml(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// A built-in scenario by name, or a file path.
    pub fn named_or_file(name: &str) -> Result<Scenario, String> {
        match BUILTIN.iter().find(|(n, _)| *n == name) {
            Some((n, text)) => Self::from_toml(text).map_err(|e| format!("built-in scenario {n}: {e}")),
            None => Self::load(Path::new(name)),
        }
    }

    fn check(&self) -> Result<(), String> {
        let e = &self.experiment;
        if !(e.step > 0.0 && e.step.is_finite() && e.stop > e.start && e.start.is_finite() && e.stop.is_finite()) {
            return Err(format!("experiment: need a positive finite step and stop > start (start {}, stop {}, step {})", e.start, e.stop, e.step));
        }
        let steps = (e.stop - e.start) / e.step;
        if (steps - steps.round()).abs() > 1e-6 * steps.max(1.0) {
            return Err(format!("experiment: (stop - start) / step = {steps} is not a whole number of steps"));
        }
        let mut order = e.order.clone();
        order.sort();
        let names: Vec<String> = self.components.keys().cloned().collect();
        if order != names {
            return Err(format!("experiment.order {:?} must list every component exactly once ({names:?})", e.order));
        }
        for c in &self.comparisons {
            for (role, preset, kind) in [("conventional", &c.conventional, ControllerKind::Conventional), ("hybrid", &c.hybrid, ControllerKind::Hybrid)] {
                match self.presets.get(preset) {
                    None => return Err(format!("comparison \"{}\": unknown {role} preset \"{preset}\"", c.name)),
                    Some(p) if p.kind != kind => return Err(format!("comparison \"{}\": preset \"{preset}\" is {:?}, not {role}", c.name, p.kind)),
                    _ => {}
                }
            }
        }
        if !self.components.contains_key("controller") {
            return Err("presets set the component named \"controller\", which the scenario lacks".into());
        }
        for (what, v) in self.all_values() {
            if v.why.trim().is_empty() {
                return Err(format!("{what}: every value needs a reason (why = \"...\")"));
            }
        }
        Ok(())
    }

    /// Every start value with where it is set, for checks and listings.
    pub fn all_values(&self) -> Vec<(String, &Value)> {
        let mut out = Vec::new();
        for (c, comp) in &self.components {
            for (n, v) in &comp.parameters {
                out.push((format!("components.{c}.parameters.\"{n}\""), v));
            }
        }
        for (p, preset) in &self.presets {
            for (n, v) in &preset.parameters {
                out.push((format!("presets.{p}.parameters.\"{n}\""), v));
            }
        }
        out
    }

    /// A real start value of a component (preset first, then the component).
    pub fn real(&self, component: &str, preset: Option<&str>, name: &str) -> Option<f64> {
        let from_preset = (component == "controller")
            .then(|| preset.and_then(|p| self.presets.get(p)).and_then(|p| p.parameters.get(name)))
            .flatten();
        let v = from_preset.or_else(|| self.components.get(component)?.parameters.get(name))?;
        match v.value {
            ParamValue::Float(x) => Some(x),
            ParamValue::Int(i) => Some(i as f64),
            _ => None,
        }
    }
}

/// `value` merged into the built-in scenario it extends, that one resolved first (at most
/// 8 levels, so that a cycle is an error).
fn resolve_extends(mut value: toml::Table, depth: usize) -> Result<toml::Table, String> {
    let Some(base) = value.remove("extends") else { return Ok(value) };
    let base = base.as_str().ok_or("extends: expected the name of a built-in scenario")?.to_string();
    if depth >= 8 {
        return Err(format!("extends: more than 8 levels (a cycle through \"{base}\"?)"));
    }
    let (_, base_text) = BUILTIN.iter().find(|(n, _)| *n == base).ok_or_else(|| format!("extends: no built-in scenario named \"{base}\""))?;
    let mut merged = resolve_extends(toml::from_str(base_text).map_err(|e| format!("{base}: {e}"))?, depth + 1)?;
    merge(&mut merged, value);
    Ok(merged)
}

fn merge(into: &mut toml::Table, from: toml::Table) {
    for (k, v) in from {
        match (into.get_mut(&k), v) {
            (Some(toml::Value::Table(a)), toml::Value::Table(b)) => merge(a, b),
            (_, v) => {
                into.insert(k, v);
            }
        }
    }
}

/// Every preset's `extends` resolved: its parameters are the base's (itself resolved first)
/// with its own on top; `extends` is then `None`. Unknown bases and cycles are errors.
fn resolve_preset_extends(presets: &mut BTreeMap<String, Preset>) -> Result<(), String> {
    let names: Vec<String> = presets.keys().cloned().collect();
    for name in names {
        let mut chain = vec![name.clone()];
        let mut params = presets[&name].parameters.clone();
        let mut base = presets[&name].extends.clone();
        while let Some(b) = base {
            if chain.len() > 8 || chain.contains(&b) {
                return Err(format!("presets.{name}: extends goes round in a cycle or more than 8 levels ({} -> {b})", chain.join(" -> ")));
            }
            let p = presets.get(&b).ok_or_else(|| format!("presets.{name}: extends = \"{b}\", but the scenario has no preset named \"{b}\""))?;
            for (k, v) in &p.parameters {
                params.entry(k.clone()).or_insert_with(|| v.clone());
            }
            chain.push(b);
            base = p.extends.clone();
        }
        let p = presets.get_mut(&name).expect("listed");
        p.parameters = params;
        p.extends = None;
    }
    Ok(())
}

/// Splits `component.variable` at the first dot.
pub fn split_signal(s: &str) -> Result<(&str, &str), String> {
    s.split_once('.').ok_or_else(|| format!("\"{s}\": expected <component>.<variable>"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_scenario_parses_and_every_value_has_a_reason() {
        for (name, text) in BUILTIN {
            let s = Scenario::from_toml(text).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(&s.name, name);
            assert!(s.all_values().iter().all(|(_, v)| !v.why.trim().is_empty()));
        }
        let t = Scenario::from_toml(TABLE2).unwrap();
        println!("table2: {} start values with reasons", t.all_values().len());
        assert!(t.all_values().len() > 100);
    }

    #[test]
    fn a_value_without_a_reason_or_a_bad_experiment_is_rejected() {
        let e = Scenario::from_toml("extends = \"table2\"\n[components.plant.parameters]\n\"contact.K_e\" = { value = 1e5, why = \" \" }\n").unwrap_err();
        assert!(e.contains("every value needs a reason") && e.contains("contact.K_e"), "{e}");
        // A new value without `why` (nothing to inherit it from).
        let e = Scenario::from_toml("extends = \"table2\"\n[components.plant.parameters]\n\"contact.mu\" = 0.5\n").unwrap_err();
        assert!(e.contains("contact.mu") || e.contains("invalid type"), "{e}");
        let e = Scenario::from_toml("extends = \"table2\"\n[experiment]\nstep = 0.0007\n").unwrap_err();
        assert!(e.contains("whole number of steps"), "{e}");
        let e = Scenario::from_toml("extends = \"table2\"\n[[comparisons]]\nname = \"x\"\ndescription = \"x\"\nconventional = \"hybrid\"\nhybrid = \"hybrid\"\n").unwrap_err();
        assert!(e.contains("is Hybrid, not conventional"), "{e}");
    }

    #[test]
    fn a_preset_extends_another_key_by_key() {
        let base = "extends = \"table2\"\n";
        let s = Scenario::from_toml(&format!("{base}[presets.x]\ndescription = \"x\"\nkind = \"hybrid\"\nextends = \"hybrid_itae\"\n[presets.x.parameters]\n\"impedance.K_p.n\" = {{ value = 123.0, why = \"mine\" }}\n[presets.y]\ndescription = \"y\"\nkind = \"hybrid\"\nextends = \"x\"\n")).unwrap();
        let (x, y, itae) = (&s.presets["x"], &s.presets["y"], &s.presets["hybrid_itae"]);
        assert_eq!(x.parameters["impedance.K_p.n"].value, ParamValue::Float(123.0), "its own value wins");
        assert_eq!(x.parameters["hybrid.force_pid.K_I"], itae.parameters["hybrid.force_pid.K_I"], "the base's value and reason");
        assert_eq!(x.parameters.len(), itae.parameters.len(), "nothing but the base's keys and its own (K_p.n is one of them)");
        assert_eq!(y.parameters, x.parameters, "two levels");
        assert!(x.extends.is_none() && y.extends.is_none());
        let e = Scenario::from_toml(&format!("{base}[presets.x]\ndescription = \"x\"\nkind = \"hybrid\"\nextends = \"nope\"\n")).unwrap_err();
        assert!(e.contains("no preset named \"nope\""), "{e}");
        let e = Scenario::from_toml(&format!("{base}[presets.x]\ndescription = \"x\"\nkind = \"hybrid\"\nextends = \"y\"\n[presets.y]\ndescription = \"y\"\nkind = \"hybrid\"\nextends = \"x\"\n")).unwrap_err();
        assert!(e.contains("cycle"), "{e}");
    }

    #[test]
    fn extends_resolves_through_a_built_in_that_extends_another() {
        // scenarios/flexible_soft_unfiltered.toml -> flexible_soft -> table2
        let s = Scenario::from_toml(include_str!("../../../scenarios/flexible_soft_unfiltered.toml")).unwrap();
        assert_eq!(s.components["plant"].fmu, "DualArmDynamicsFlexible.fmu", "flexible_soft's plant");
        assert!(s.components["plant"].parameters.contains_key("arm_left.link[1].EI"), "flexible_soft's beams");
        assert!(s.components["controller"].parameters.contains_key("surface.tilt"), "table2's controller values");
        let f = &s.components["controller"].parameters["rate_filter.cutoff"];
        assert_eq!(f.value, ParamValue::Float(0.0), "the file's own value wins over flexible_soft's 20 Hz");
        let e = Scenario::from_toml("extends = \"nothing\"\n").unwrap_err();
        assert!(e.contains("no built-in scenario named \"nothing\""), "{e}");
    }
}
