//! The `[calibration]` table of a scenario (docs/calibration.md): the free quantities, their
//! bounds and scales, and its checks. Running the calibration is the `calibrate` module; this
//! module is data.

use super::{split_signal, Scenario};
use serde::Deserialize;

/// The `[calibration]` table of a scenario.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CalibrationSpec {
    /// The controller preset whose metrics are matched to the paper's conventional column.
    pub preset: String,
    /// Seed of the stage-1 design and of nothing else (stage 2 is deterministic).
    pub seed: u64,
    /// Stage-1 points, the start included (at least 1).
    pub samples: usize,
    /// Nelder-Mead restarts from the best stage-1 points (at least 1, at most `samples`).
    pub restarts: usize,
    /// Nelder-Mead iterations per restart.
    pub iterations: u64,
    /// Reason for the budget.
    pub why: String,
    /// The free quantities.
    pub parameters: Vec<CalibratedParameter>,
}

/// Scale of a free quantity's search.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Scale {
    Log,
    Linear,
}

/// One free quantity.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CalibratedParameter {
    /// `component.variable`, e.g. `plant.contact.K_e` or `controller.impedance.K_p.n`.
    pub name: String,
    /// More `component.variable` targets set to the same value (e.g. the other arm's copy).
    #[serde(default)]
    pub also: Vec<String>,
    /// Controller presets the value is written into (instead of the component's table):
    /// for gains the presets set themselves, e.g. the baseline's impedance gains, which the
    /// paper protocol's hybrid presets share.
    #[serde(default)]
    pub presets: Vec<String>,
    pub min: f64,
    pub max: f64,
    /// `log` (default when `min > 0`) or `linear`.
    pub scale: Option<Scale>,
    /// The physical reason for the bounds.
    pub why: String,
}

impl CalibratedParameter {
    pub fn scale(&self) -> Scale {
        self.scale.unwrap_or(if self.min > 0.0 { Scale::Log } else { Scale::Linear })
    }
    /// The value at `u` in `[0, 1]` (clamped).
    pub fn at(&self, u: f64) -> f64 {
        // The bounds exactly at the ends (exp(ln x) is not always x).
        if !(u > 0.0) {
            return self.min;
        }
        if u >= 1.0 {
            return self.max;
        }
        match self.scale() {
            Scale::Log => (self.min.ln() + u * (self.max.ln() - self.min.ln())).exp().clamp(self.min, self.max),
            Scale::Linear => self.min + u * (self.max - self.min),
        }
    }
    /// The `u` of a value (clamped into the bounds).
    pub fn coordinate(&self, x: f64) -> f64 {
        let x = x.clamp(self.min, self.max);
        match self.scale() {
            Scale::Log => (x.ln() - self.min.ln()) / (self.max.ln() - self.min.ln()),
            Scale::Linear => (x - self.min) / (self.max - self.min),
        }
    }
    /// Every target, `name` first.
    pub fn targets(&self) -> impl Iterator<Item = &String> {
        std::iter::once(&self.name).chain(&self.also)
    }
}

/// Checks what can be checked without the FMUs: a known preset, a positive budget, finite
/// bounds with `min < max` (and `min > 0` on a log scale), targets of the form
/// `component.variable` naming a component of the scenario, each target free only once,
/// presets that exist, and no target that the matched preset would shadow.
pub fn check_spec(scenario: &Scenario, c: &CalibrationSpec) -> Result<(), String> {
    if !scenario.presets.contains_key(&c.preset) {
        return Err(format!("calibration.preset: no preset named \"{}\"", c.preset));
    }
    if c.samples == 0 || c.restarts == 0 || c.restarts > c.samples {
        return Err(format!("calibration: need samples >= restarts >= 1 (samples {}, restarts {})", c.samples, c.restarts));
    }
    if c.parameters.is_empty() {
        return Err("calibration: no parameters".into());
    }
    let mut seen: Vec<&str> = Vec::new();
    for p in &c.parameters {
        let what = format!("calibration parameter \"{}\"", p.name);
        if !(p.min.is_finite() && p.max.is_finite()) {
            return Err(format!("{what}: bounds must be finite (min {}, max {})", p.min, p.max));
        }
        if !(p.min < p.max) {
            return Err(format!("{what}: need min < max (min {}, max {})", p.min, p.max));
        }
        if p.scale() == Scale::Log && !(p.min > 0.0) {
            return Err(format!("{what}: a log scale needs min > 0 (min {})", p.min));
        }
        if p.why.trim().is_empty() {
            return Err(format!("{what}: every free quantity needs a reason (why = \"...\")"));
        }
        for t in p.targets() {
            let (comp, var) = split_signal(t)?;
            if !scenario.components.contains_key(comp) {
                return Err(format!("{what}: target \"{t}\": the scenario has no component \"{comp}\""));
            }
            if seen.contains(&t.as_str()) {
                return Err(format!("{what}: target \"{t}\" is free twice"));
            }
            seen.push(t);
            if p.presets.is_empty() {
                if comp == "controller" && scenario.presets[&c.preset].parameters.contains_key(var) {
                    return Err(format!("{what}: target \"{t}\" is set by preset \"{}\", which would shadow the component's value: list the presets to write it into (presets = [...])", c.preset));
                }
            } else if comp != "controller" {
                return Err(format!("{what}: target \"{t}\": only controller values can go into presets"));
            }
        }
        for pr in &p.presets {
            if !scenario.presets.contains_key(pr) {
                return Err(format!("{what}: no preset named \"{pr}\""));
            }
        }
        if !p.presets.is_empty() && !p.presets.contains(&c.preset) {
            return Err(format!("{what}: presets must include the matched preset \"{}\"", c.preset));
        }
    }
    Ok(())
}
