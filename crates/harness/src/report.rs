//! The Table 2 report: both controllers of each comparison, per arm and as the mean of the
//! arms, beside the paper's values, as text and as JSON; and the regression check of a
//! report against a committed baseline.

use crate::error::HarnessError;
use crate::metrics::{ArmMetrics, Metric, TABLE2};
use serde::Serialize;
use std::collections::BTreeMap;

/// One controller's run in a comparison.
#[derive(Clone, Debug, Serialize)]
pub struct ControllerResult {
    pub preset: String,
    pub description: String,
    /// Per arm, by prefix (serialized as keys of this object beside `mean`).
    #[serde(flatten)]
    pub arms: BTreeMap<String, ArmMetrics>,
    pub mean: ArmMetrics,
    /// Steps an FMU discarded and the master retried in sub-steps.
    pub retried_steps: usize,
}

/// One row of Table 2 (means of the arms).
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    pub metric: String,
    pub name: String,
    pub unit: String,
    pub paper_conventional: f64,
    pub paper_hybrid: f64,
    /// `(conventional - hybrid) / conventional`.
    pub paper_improvement: f64,
    pub conventional: Metric,
    pub hybrid: Metric,
    pub improvement: Metric,
    /// Whether the paper's claim (the hybrid is better on this metric) holds here.
    pub reproduced: Option<bool>,
    pub verdict: String,
}

#[derive(Clone, Debug, Serialize)]
pub struct ComparisonResult {
    pub name: String,
    pub description: String,
    pub conventional: ControllerResult,
    pub hybrid: ControllerResult,
    pub table: Vec<Row>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Report {
    pub scenario: String,
    pub description: String,
    pub comparisons: Vec<ComparisonResult>,
    pub notes: Vec<String>,
    /// What every metric key of the arms means (window, unit, definition).
    pub metric_definitions: Vec<crate::metrics::Definition>,
}

/// `(conventional - hybrid) / conventional` (the paper's Table 2 improvement; its Eq. 18
/// prints 41.67 % for the overshoot, which is (12 - 7) / 12, while writing a division by 7).
pub fn improvement(conventional: &Metric, hybrid: &Metric) -> Metric {
    match (conventional.value(), hybrid.value()) {
        (Some(c), Some(h)) if c != 0.0 => Metric::of((c - h) / c),
        (Some(_), Some(_)) => Metric::none("the conventional value is 0"),
        (None, _) => Metric::none("the conventional value is not available"),
        (_, None) => Metric::none("the hybrid value is not available"),
    }
}

pub fn table(conventional: &ControllerResult, hybrid: &ControllerResult) -> Vec<Row> {
    TABLE2
        .iter()
        .map(|&(key, name, unit, pc, ph)| {
            let c = conventional.mean.get(key).clone();
            let h = hybrid.mean.get(key).clone();
            let imp = improvement(&c, &h);
            let paper_imp = (pc - ph) / pc;
            let (reproduced, verdict) = match imp.value() {
                None => (None, format!("cannot be checked: {}", reason(&imp))),
                Some(i) if i.abs() < 5e-4 => (Some(false), format!("not reproduced: no difference (within 0.05 %; paper: better by {:.1} %)", 100.0 * paper_imp)),
                Some(i) if i > 0.0 => (
                    Some(true),
                    format!("reproduced in direction: the hybrid is better by {:.1} % (paper {:.1} %)", 100.0 * i, 100.0 * paper_imp),
                ),
                Some(i) => (Some(false), format!("not reproduced: the hybrid is worse by {:.1} % (paper: better by {:.1} %)", -100.0 * i, 100.0 * paper_imp)),
            };
            Row { metric: key.into(), name: name.into(), unit: unit.into(), paper_conventional: pc, paper_hybrid: ph, paper_improvement: paper_imp, conventional: c, hybrid: h, improvement: imp, reproduced, verdict }
        })
        .collect()
}

fn reason(m: &Metric) -> String {
    match m {
        Metric::Unavailable { reason, .. } => reason.clone(),
        Metric::Value { .. } => String::new(),
    }
}

fn cell(m: &Metric, digits: usize) -> String {
    match m.value() {
        Some(v) => fixed_or_scientific(v, digits),
        None => "n/a".into(),
    }
}

/// `v` with `digits` decimals when that shows at least 2 significant digits, else in
/// scientific notation with 3 (4.68e-5 m, not 0.0000).
pub fn fixed_or_scientific(v: f64, digits: usize) -> String {
    if v != 0.0 && v.is_finite() && v.abs() < 0.95 * 10f64.powi(1 - digits as i32) {
        format!("{v:.2e}")
    } else {
        format!("{v:.digits$}")
    }
}

fn digits(unit: &str) -> usize {
    match unit {
        "m" => 4,
        "%" => 2,
        _ => 3,
    }
}

impl Report {
    /// The text tables, one per comparison, with a line per paper claim.
    pub fn text(&self) -> String {
        let mut s = format!("hydroarm Table 2, scenario \"{}\"\n{}\n", self.scenario, self.description.trim());
        for c in &self.comparisons {
            s += &format!("\n== {} ==\n{}\n", c.name, c.description.trim());
            s += &format!("  conventional: preset \"{}\"; hybrid: preset \"{}\"\n\n", c.conventional.preset, c.hybrid.preset);
            s += &format!(
                "{:<28} {:>5} | {:>9} {:>9} {:>7} | {:>9} {:>9} {:>8}\n",
                "metric (mean of the arms)", "unit", "paper", "paper", "paper", "ours", "ours", "ours"
            );
            s += &format!("{:<28} {:>5} | {:>9} {:>9} {:>7} | {:>9} {:>9} {:>8}\n", "", "", "conv.", "hybrid", "impr.", "conv.", "hybrid", "impr.");
            s += &format!("{}\n", "-".repeat(96));
            for r in &c.table {
                let d = digits(&r.unit);
                let imp = r.improvement.value().map_or("n/a".to_string(), |v| format!("{:.1} %", 100.0 * v));
                s += &format!(
                    "{:<28} {:>5} | {:>9.*} {:>9.*} {:>5.1} % | {:>9} {:>9} {:>8}\n",
                    r.name,
                    r.unit,
                    d,
                    r.paper_conventional,
                    d,
                    r.paper_hybrid,
                    100.0 * r.paper_improvement,
                    cell(&r.conventional, d),
                    cell(&r.hybrid, d),
                    imp
                );
            }
            s += "\nper arm (conventional / hybrid):\n";
            for arm in c.conventional.arms.keys() {
                let (a, b) = (&c.conventional.arms[arm], &c.hybrid.arms[arm]);
                let mut line = format!("  {arm:<10} contact {} / {} s", cell(&a.first_contact, 3), cell(&b.first_contact, 3));
                for &(key, _, unit, _, _) in TABLE2.iter() {
                    line += &format!("; {key} {} / {}", cell(a.get(key), digits(unit)), cell(b.get(key), digits(unit)));
                }
                s += &line;
                s += "\n";
            }
            s += "\npaper claims (the hybrid improves each metric):\n";
            for r in &c.table {
                s += &format!("  {:<28} {}\n", r.name, r.verdict);
            }
            for (who, cr) in [("conventional", &c.conventional), ("hybrid", &c.hybrid)] {
                for (arm, m) in &cr.arms {
                    for &(key, name, _, _, _) in TABLE2.iter() {
                        if let Metric::Unavailable { reason, .. } = m.get(key) {
                            s += &format!("  note: {who} {arm} {name}: {reason}\n");
                        }
                    }
                }
                if cr.retried_steps > 0 {
                    s += &format!("  note: {who}: {} discarded steps retried in sub-steps\n", cr.retried_steps);
                }
            }
        }
        for n in &self.notes {
            s += &format!("\nnote: {n}\n");
        }
        s
    }

    pub fn json(&self) -> String {
        serde_json::to_string_pretty(self).expect("the report serializes")
    }
}

/// Relative tolerance of the regression check (plus an absolute floor of
/// [`BASELINE_ABS_TOLERANCE`]): the runs are deterministic, so this only absorbs
/// differences of the platform's floating-point library.
pub const BASELINE_REL_TOLERANCE: f64 = 1e-6;
pub const BASELINE_ABS_TOLERANCE: f64 = 1e-9;

/// Compares every metric of `report` (per comparison, controller, arm and mean) with the
/// baseline JSON. Returns the number of values checked and the largest relative deviation,
/// or an error listing each failing metric with its value and the baseline's.
pub fn check_baseline(report: &Report, baseline_json: &str) -> Result<(usize, f64), HarnessError> {
    let base: serde_json::Value = serde_json::from_str(baseline_json).map_err(|e| HarnessError::io(format!("baseline is not JSON: {e}")))?;
    let ours: serde_json::Value = serde_json::from_str(&report.json()).expect("own JSON");
    let mut failures = Vec::new();
    let (mut checked, mut worst) = (0usize, 0.0f64);
    let comps = |v: &serde_json::Value| v["comparisons"].as_array().cloned().unwrap_or_default();
    let (bc, oc) = (comps(&base), comps(&ours));
    if bc.len() != oc.len() {
        failures.push(format!("the baseline has {} comparisons, the report {}", bc.len(), oc.len()));
    }
    for (b, o) in bc.iter().zip(&oc) {
        let cname = o["name"].as_str().unwrap_or("?");
        for who in ["conventional", "hybrid"] {
            let mut groups: Vec<(String, &serde_json::Value, &serde_json::Value)> = Vec::new();
            if let Some(fields) = o[who].as_object() {
                for (group, v) in fields.iter().filter(|(_, v)| v.get("settling_time").is_some()) {
                    groups.push((group.clone(), &b[who][group], v));
                }
            }
            for (group, bm, om) in groups {
                let Some(keys) = om.as_object() else { continue };
                // A metric the baseline does not know yet (added since it was written) is not
                // checked; one the baseline has and the report lacks is a failure.
                if let Some(bkeys) = bm.as_object() {
                    for key in bkeys.keys().filter(|k| !keys.contains_key(*k)) {
                        failures.push(format!("{cname} / {who} / {group} / {key}: in the baseline, missing from the report"));
                    }
                }
                for (key, ov) in keys {
                    if bm.get(key).is_none() {
                        continue;
                    }
                    let bv = &bm[key]["value"];
                    let ovv = &ov["value"];
                    let label = format!("{cname} / {who} / {group} / {key}");
                    checked += 1;
                    match (bv.as_f64(), ovv.as_f64()) {
                        (Some(x), Some(y)) => {
                            let dev = (y - x).abs();
                            let rel = dev / x.abs().max(1e-300);
                            if dev > BASELINE_ABS_TOLERANCE + BASELINE_REL_TOLERANCE * x.abs() {
                                failures.push(format!("{label}: value {y} differs from the baseline {x} (relative {rel:.2e} > {BASELINE_REL_TOLERANCE:.0e})"));
                            } else if dev > 0.0 {
                                worst = worst.max(rel);
                            }
                        }
                        (None, None) => {}
                        (Some(x), None) => failures.push(format!("{label}: not computed ({}) but the baseline has {x}", ov["reason"].as_str().unwrap_or("?"))),
                        (None, Some(y)) => failures.push(format!("{label}: value {y}, the baseline has none ({})", bm[key]["reason"].as_str().unwrap_or("missing"))),
                    }
                }
            }
        }
    }
    if failures.is_empty() {
        Ok((checked, worst))
    } else {
        Err(HarnessError::regression(format!(
            "{} of {checked} metrics differ from the baseline (tolerance {BASELINE_REL_TOLERANCE:.0e} relative + {BASELINE_ABS_TOLERANCE:.0e}):\n  {}\n(if the change is intended, regenerate the baseline: scripts/baseline.sh)",
            failures.len(),
            failures.join("\n  ")
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::fixed_or_scientific;

    #[test]
    fn small_values_keep_their_significant_digits() {
        // the hybrid's trajectory error (m, 4 decimals) and a small force error (N, 3 decimals)
        assert_eq!(fixed_or_scientific(4.67789e-5, 4), "4.68e-5");
        assert_eq!(fixed_or_scientific(0.00326991, 3), "3.27e-3");
        // values with 2 or more significant digits at the column's decimals stay fixed
        assert_eq!(fixed_or_scientific(0.0123, 4), "0.0123");
        assert_eq!(fixed_or_scientific(0.0191354, 3), "0.019");
        assert_eq!(fixed_or_scientific(0.253, 3), "0.253");
        assert_eq!(fixed_or_scientific(2.64908, 2), "2.65");
        assert_eq!(fixed_or_scientific(0.0, 4), "0.0000");
        assert_eq!(fixed_or_scientific(-4.67789e-5, 4), "-4.68e-5");
    }
}
