//! Scenario calibration (`hydroarm calibrate`): finds the free quantities of a scenario's
//! `[calibration]` table (plant and environment parameters, the baseline's impedance gains)
//! so that one controller preset (the conventional baseline, C0) reproduces the paper's
//! conventional column of Table 2 ([`crate::metrics::TABLE2`]).
//!
//! Objective: `J = sum_k ln(m_k / p_k)^2` over the five Table 2 metrics, `m_k` the mean over
//! the arms of the metric as the harness defines it ([`crate::metrics`]), `p_k` the paper's
//! conventional value. A metric within 10 % of the paper's value contributes at most
//! `ln(1.1)^2 = 0.0091`, so `J < 0.0091` is sufficient (not necessary) for all five to be
//! within 10 %; a metric that cannot be computed contributes [`UNAVAILABLE`], a failed run
//! `5 UNAVAILABLE`.
//!
//! Search: every free quantity is mapped onto `u` in `[0, 1]` (logarithmically when its
//! `scale` is `log`, the default for positive bounds). Stage 1 evaluates the start (the
//! values the scenario has, clamped into the bounds) and `samples - 1` seeded points of a
//! scrambled stratified (Latin hypercube) design; stage 2 runs Nelder-Mead (argmin) from the
//! `restarts` best points, `iterations` iterations each, all restarts in parallel. Every
//! point and every restart is a pure function of the seed and its index, and ties are broken
//! by index, so the result does not depend on the number of threads.

use crate::error::HarnessError;
use crate::metrics::{ArmMetrics, TABLE2};
use crate::scenario::{split_signal, ParamValue, Scenario, Value};
use crate::run::Fmus;
use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

pub use crate::scenario::calibration_spec::{check_spec, CalibratedParameter, CalibrationSpec, Scale};

/// Objective contribution of a metric that cannot be computed: as if it were off by a
/// factor 1000 (`ln(1000)^2`).
pub const UNAVAILABLE: f64 = 47.71708;


/// Checks the targets against the FMUs: each is a Real parameter (or input) of its component.
pub fn check_targets(spec: &CalibrationSpec, fmus: &Fmus) -> Result<(), HarnessError> {
    use hydroarm_fmi2_schema::Causality;
    for p in &spec.parameters {
        for t in p.targets() {
            let (comp, var) = split_signal(t).map_err(HarnessError::scenario)?;
            let v = fmus.get(comp)?.variable(var).map_err(|e| HarnessError::scenario(format!("calibration parameter \"{}\": {e}", p.name)))?;
            if v.kind.type_name() != "Real" {
                return Err(HarnessError::scenario(format!("calibration parameter \"{}\": {t} is {}, not Real", p.name, v.kind.type_name())));
            }
            if !matches!(v.causality, Causality::Parameter | Causality::Input) {
                return Err(HarnessError::scenario(format!("calibration parameter \"{}\": {t} is not a parameter or input ({:?})", p.name, v.causality)));
            }
        }
    }
    Ok(())
}

/// The scenario with the free quantities set to `values` (one per parameter, in order),
/// as `--write` will write them.
pub fn apply(scenario: &Scenario, spec: &CalibrationSpec, values: &[f64]) -> Scenario {
    let mut s = scenario.clone();
    for (p, &x) in spec.parameters.iter().zip(values) {
        let why = format!("calibrated: {}", p.why);
        for t in p.targets() {
            let (comp, var) = split_signal(t).expect("checked");
            let v = Value { value: ParamValue::Float(x), why: why.clone() };
            if p.presets.is_empty() {
                s.components.get_mut(comp).expect("checked").parameters.insert(var.to_string(), v);
            } else {
                for pr in &p.presets {
                    s.presets.get_mut(pr).expect("checked").parameters.insert(var.to_string(), v.clone());
                }
            }
        }
    }
    s
}

/// The value the matched preset's run uses for a free quantity's first target (scenario,
/// preset, FMU start value).
fn current_value(scenario: &Scenario, fmus: &Fmus, spec: &CalibrationSpec, p: &CalibratedParameter) -> Result<f64, HarnessError> {
    let (comp, var) = split_signal(&p.name).map_err(HarnessError::scenario)?;
    if let Some(x) = scenario.real(comp, Some(&spec.preset), var) {
        return Ok(x);
    }
    let v = fmus.get(comp)?.variable(var).map_err(HarnessError::scenario)?;
    v.kind.start().and_then(|s| s.trim().parse().ok()).ok_or_else(|| HarnessError::scenario(format!("{}: no numeric start value", p.name)))
}

/// The mean over the arms of the preset's metrics in `scenario`.
pub fn preset_metrics(scenario: &Scenario, fmus: &Fmus, preset: &str) -> Result<ArmMetrics, HarnessError> {
    let run = crate::run::run_preset(scenario, fmus, preset, &[])?;
    let arms = crate::run::evaluate(scenario, fmus, &run.trace, preset, &[])?;
    Ok(ArmMetrics::mean(&arms))
}

/// `J` of a metric set (see the module docs).
pub fn objective_of(m: &ArmMetrics) -> f64 {
    TABLE2
        .iter()
        .map(|&(key, _, _, paper, _)| match m.get(key).value() {
            Some(v) => (v.max(1e-3 * paper) / paper).ln().powi(2),
            None => UNAVAILABLE,
        })
        .sum()
}

/// `J` of the scenario with `values`.
pub fn objective(scenario: &Scenario, fmus: &Fmus, spec: &CalibrationSpec, values: &[f64]) -> f64 {
    match preset_metrics(&apply(scenario, spec, values), fmus, &spec.preset) {
        Ok(m) => objective_of(&m),
        Err(_) => 5.0 * UNAVAILABLE,
    }
}

/// SplitMix64 of `x`: a well-mixed 64-bit hash.
fn mix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A uniform number in `[0, 1)` from a hash.
fn unit(h: u64) -> f64 {
    (h >> 11) as f64 / (1u64 << 53) as f64
}

/// Stage-1 design: `n` points in `[0, 1]^d`, a Latin hypercube (each coordinate has exactly
/// one point in each of the `n` strata, the strata permuted by a seeded shuffle) with a
/// seeded jitter inside each stratum. A pure function of `(seed, n, d)`.
pub fn design(seed: u64, n: usize, d: usize) -> Vec<Vec<f64>> {
    let mut pts = vec![vec![0.0; d]; n];
    for j in 0..d {
        let mut perm: Vec<usize> = (0..n).collect();
        // Fisher-Yates, each swap from its own hash.
        for i in (1..n).rev() {
            let k = (mix(seed ^ mix((j as u64) << 32 | i as u64)) % (i as u64 + 1)) as usize;
            perm.swap(i, k);
        }
        for (i, pt) in pts.iter_mut().enumerate() {
            let jitter = unit(mix(mix(seed.wrapping_add(0x5851_F42D_4C95_7F2D)) ^ mix((j as u64) << 32 | i as u64)));
            pt[j] = (perm[i] as f64 + jitter) / n as f64;
        }
    }
    pts
}

struct Problem<'a> {
    scenario: &'a Scenario,
    fmus: &'a Fmus,
    spec: &'a CalibrationSpec,
    bar: &'a ProgressBar,
}

impl Problem<'_> {
    fn values(&self, u: &[f64]) -> Vec<f64> {
        self.spec.parameters.iter().zip(u).map(|(p, &x)| p.at(x)).collect()
    }
    /// `J` at `u`, plus a penalty on the distance outside the unit box (the values are
    /// clamped, so that Nelder-Mead is steered back instead of walking on a plateau).
    fn cost_at(&self, u: &[f64]) -> f64 {
        let outside: f64 = u.iter().map(|&x| (x - x.clamp(0.0, 1.0)).powi(2)).sum();
        let j = objective(self.scenario, self.fmus, self.spec, &self.values(u)) + 10.0 * outside;
        self.bar.inc(1);
        j
    }
}

impl CostFunction for Problem<'_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, u: &Self::Param) -> Result<f64, argmin::core::Error> {
        Ok(self.cost_at(u))
    }
}

/// A calibration result.
#[derive(Clone, Debug, PartialEq)]
pub struct Calibrated {
    /// The free quantities' names and calibrated values, in the table's order.
    pub values: Vec<(String, f64)>,
    pub objective: f64,
    /// The objective at the start (the scenario's own values, clamped into the bounds).
    pub start_objective: f64,
    /// The scenario's own values (before clamping).
    pub start_values: Vec<(String, f64)>,
    /// Runs (objective evaluations).
    pub evaluations: u64,
    /// The matched preset's five metrics at the calibrated values: (key, ours, paper's).
    pub metrics: Vec<(String, Option<f64>, f64)>,
}

/// Options of one calibration.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Worker threads (0: rayon's default); the result does not depend on it.
    pub threads: usize,
    /// Overrides of the table's budget (tests, quick looks).
    pub samples: Option<usize>,
    pub restarts: Option<usize>,
    pub iterations: Option<u64>,
    /// No progress bar.
    pub quiet: bool,
}

/// The five metrics of a metric set beside the paper's conventional column.
pub fn against_paper(m: &ArmMetrics) -> Vec<(String, Option<f64>, f64)> {
    TABLE2.iter().map(|&(key, _, _, paper, _)| (key.to_string(), m.get(key).value(), paper)).collect()
}

/// Calibrates the scenario's `[calibration]` table.
pub fn calibrate(scenario: &Scenario, fmus: &Fmus, opts: &Options) -> Result<Calibrated, HarnessError> {
    let spec0 = scenario.calibration.as_ref().ok_or_else(|| HarnessError::scenario("the scenario has no [calibration] table"))?;
    let mut spec = spec0.clone();
    if let Some(n) = opts.samples {
        spec.samples = n;
    }
    if let Some(r) = opts.restarts {
        spec.restarts = r;
    }
    if let Some(i) = opts.iterations {
        spec.iterations = i;
    }
    check_spec(scenario, &spec).map_err(HarnessError::scenario)?;
    check_targets(&spec, fmus)?;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(opts.threads).build().map_err(|e| HarnessError::io(format!("cannot start the worker threads: {e}")))?;
    pool.install(|| run(scenario, fmus, &spec, opts.quiet))
}

fn run(scenario: &Scenario, fmus: &Fmus, spec: &CalibrationSpec, quiet: bool) -> Result<Calibrated, HarnessError> {
    let d = spec.parameters.len();
    let start_x: Vec<f64> = spec.parameters.iter().map(|p| current_value(scenario, fmus, spec, p)).collect::<Result<_, _>>()?;
    let start: Vec<f64> = spec.parameters.iter().zip(&start_x).map(|(p, &x)| p.coordinate(x)).collect();
    let mut points = vec![start.clone()];
    points.extend(design(spec.seed, spec.samples - 1, d));
    // Nelder-Mead: about 1.5 runs per iteration plus the d + 1 of the first simplex.
    let estimate = spec.samples as u64 + spec.restarts as u64 * (spec.iterations * 3 / 2 + d as u64 + 1);
    let bar = if quiet { ProgressBar::hidden() } else { ProgressBar::new(estimate) };
    bar.set_style(ProgressStyle::with_template("{prefix:>12} [{bar:30}] {pos}/{len} runs {elapsed_precise} (eta {eta}) {msg}").unwrap().progress_chars("=> "));
    bar.set_prefix("calibrate");
    let problem = Problem { scenario, fmus, spec, bar: &bar };
    bar.set_message("stage 1: design");
    let costs: Vec<f64> = points.par_iter().map(|u| problem.cost_at(u)).collect();
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(|&a, &b| costs[a].total_cmp(&costs[b]).then(a.cmp(&b)));
    bar.set_message("stage 2: Nelder-Mead");
    let results: Vec<(Vec<f64>, f64, u64)> = order[..spec.restarts]
        .par_iter()
        .map(|&i| {
            let centre = points[i].clone();
            let mut simplex = vec![centre.clone()];
            for k in 0..d {
                let mut p = centre.clone();
                // A step of 0.15 of the range, inwards from the nearer bound.
                p[k] += if p[k] > 0.5 { -0.15 } else { 0.15 };
                simplex.push(p);
            }
            let solver = NelderMead::new(simplex).with_sd_tolerance(1e-6).expect("a positive tolerance");
            let problem = Problem { scenario, fmus, spec, bar: &bar };
            match Executor::new(problem, solver).configure(|s| s.max_iters(spec.iterations)).run() {
                Ok(res) => {
                    let st = res.state();
                    let best = st.get_best_param().cloned().unwrap_or_else(|| centre.clone());
                    let cost = st.get_best_cost();
                    let n = st.get_func_counts().get("cost_count").copied().unwrap_or(0);
                    if cost < costs[i] {
                        (best, cost, n)
                    } else {
                        (centre, costs[i], n)
                    }
                }
                Err(_) => (centre, costs[i], 0),
            }
        })
        .collect();
    bar.finish_and_clear();
    // The best restart; ties to the earlier one (the better stage-1 point).
    let (best_u, best_cost, _) = results.iter().fold(None::<&(Vec<f64>, f64, u64)>, |acc, r| match acc {
        Some(a) if a.1 <= r.1 => Some(a),
        _ => Some(r),
    }).expect("at least one restart").clone();
    let evaluations = points.len() as u64 + results.iter().map(|r| r.2).sum::<u64>();
    let values = problem.values(&best_u);
    let m = preset_metrics(&apply(scenario, spec, &values), fmus, &spec.preset)?;
    let names = || spec.parameters.iter().map(|p| p.name.clone());
    Ok(Calibrated {
        values: names().zip(values).collect(),
        objective: best_cost,
        start_objective: costs[0],
        start_values: names().zip(start_x).collect(),
        evaluations,
        metrics: against_paper(&m),
    })
}

/// The marker lines of the block `--write` replaces.
pub const BEGIN: &str = "# BEGIN calibrated";
pub const END: &str = "# END calibrated";

/// The scenario file `text` with the block between [`BEGIN`] and [`END`] replaced by the
/// calibrated values (as TOML tables: the components' and the presets' parameters) and the
/// command and objective that produced them. The block must be the last thing in the file
/// that opens those tables.
pub fn write_into(text: &str, spec: &CalibrationSpec, result: &Calibrated, command: &str) -> Result<String, HarnessError> {
    let a = text.find(BEGIN).ok_or_else(|| HarnessError::scenario(format!("the scenario file has no line \"{BEGIN}\"")))?;
    let b = text[a..].find(END).map(|i| a + i).ok_or_else(|| HarnessError::scenario(format!("the scenario file has no line \"{END}\" after \"{BEGIN}\"")))?;
    let mut block = format!("{BEGIN}\n# Written by `{command}`: objective sum ln(ours/paper)^2 = {:.6} (start {:.6}), {} runs.\n", result.objective, result.start_objective, result.evaluations);
    block += &format!("# {} against the paper's conventional column:", spec.preset);
    for (k, ours, paper) in &result.metrics {
        block += &match ours {
            Some(v) => format!(" {k} {v:.4} ({paper})"),
            None => format!(" {k} n/a ({paper})"),
        };
        block += ";";
    }
    block.pop();
    block += "\n";
    // Tables in a fixed order: components, then presets, each by name.
    let mut tables: std::collections::BTreeMap<(u8, String), Vec<String>> = Default::default();
    for (p, (_, x)) in spec.parameters.iter().zip(&result.values) {
        let why = format!("calibrated to the paper's conventional column by `{command}`, free in [{}, {}]: {}", p.min, p.max, p.why).replace('\\', "\\\\").replace('"', "\\\"");
        for t in p.targets() {
            let (comp, var) = split_signal(t).map_err(HarnessError::scenario)?;
            let line = format!("\"{var}\" = {{ value = {x:?}, why = \"{why}\" }}");
            if p.presets.is_empty() {
                tables.entry((0, format!("components.{comp}.parameters"))).or_default().push(line);
            } else {
                for pr in &p.presets {
                    tables.entry((1, format!("presets.{pr}.parameters"))).or_default().push(line.clone());
                }
            }
        }
    }
    for ((_, t), lines) in tables {
        block += &format!("[{t}]\n");
        for l in lines {
            block += &l;
            block += "\n";
        }
    }
    Ok(format!("{}{}{}", &text[..a], block, &text[b..]))
}

/// The scenario file `text` with the calibrated block emptied (its marker lines kept): what
/// `hydroarm calibrate` starts from, so that rerunning the command that wrote a block gives
/// the same values again.
pub fn without_block(text: &str) -> String {
    match (text.find(BEGIN), text.find(END)) {
        (Some(a), Some(b)) if a < b => format!("{}{BEGIN}\n{}", &text[..a], &text[b..]),
        _ => text.to_string(),
    }
}

/// The calibrated values as the matched preset's run sees them in `scenario`, for a check
/// after `--write` that nothing shadows them.
pub fn values_in(scenario: &Scenario, spec: &CalibrationSpec) -> Vec<(String, Option<f64>)> {
    let mut out = Vec::new();
    for p in &spec.parameters {
        for t in p.targets() {
            let Ok((comp, var)) = split_signal(t) else { continue };
            out.push((t.clone(), scenario.real(comp, Some(&spec.preset), var)));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn param(min: f64, max: f64, scale: Option<Scale>) -> CalibratedParameter {
        CalibratedParameter { name: "plant.contact.K_e".into(), also: vec![], presets: vec![], min, max, scale, why: "x".into() }
    }

    #[test]
    fn coordinates_map_onto_the_bounds() {
        let p = param(100.0, 10000.0, None);
        assert_eq!(p.scale(), Scale::Log);
        assert!((p.at(0.5) - 1000.0).abs() < 1e-9, "{}", p.at(0.5));
        assert_eq!(p.at(-1.0), 100.0);
        assert_eq!(p.at(2.0), 10000.0);
        assert!((p.coordinate(1000.0) - 0.5).abs() < 1e-12);
        let q = param(-1.0, 1.0, None);
        assert_eq!(q.scale(), Scale::Linear);
        assert_eq!(q.at(0.75), 0.5);
        assert_eq!(q.coordinate(5.0), 1.0);
    }

    #[test]
    fn the_design_is_a_latin_hypercube_and_a_function_of_the_seed() {
        let (n, d) = (17, 4);
        let a = design(7, n, d);
        assert_eq!(a, design(7, n, d));
        assert_ne!(a, design(8, n, d));
        for j in 0..d {
            let mut strata: Vec<usize> = a.iter().map(|p| (p[j] * n as f64).floor() as usize).collect();
            strata.sort();
            assert_eq!(strata, (0..n).collect::<Vec<_>>(), "coordinate {j}: one point per stratum");
        }
    }

    #[test]
    fn the_objective_is_the_sum_of_squared_log_ratios() {
        use crate::metrics::Metric;
        let mut m = ArmMetrics {
            first_contact: Metric::of(0.5),
            settling_time: Metric::of(2.0),
            force_error: Metric::of(0.25),
            overshoot: Metric::of(12.0),
            trajectory_error: Metric::of(0.040),
            disturbance_response: Metric::of(0.65),
            itae_force: Metric::of(1.0),
            itae_position: Metric::of(1.0),
            reference_settling_time: Metric::none("not used by the objective"),
            settling_time_vs_reference: Metric::none("not used by the objective"),
            overshoot_after_reference: Metric::none("not used by the objective"),
            impact_peak: Metric::none("not used by the objective"),
            impact_peak_percent_of_reference: Metric::none("not used by the objective"),
            disturbance_response_gust: Metric::none("not used by the objective"),
            recovery_time: Metric::none("not used by the objective"),
            force_error_rms_gust: Metric::none("not used by the objective"),
        };
        assert!(objective_of(&m).abs() < 1e-24);
        m.settling_time = Metric::of(4.0);
        m.overshoot = Metric::of(6.0);
        let ln2 = std::f64::consts::LN_2;
        assert!((objective_of(&m) - 2.0 * ln2 * ln2).abs() < 1e-12, "{}", objective_of(&m));
        m.overshoot = Metric::of(0.0);
        assert!((objective_of(&m) - ln2 * ln2 - 1000f64.ln().powi(2)).abs() < 1e-9, "0 % overshoot counts as 1/1000 of the paper's");
        m.overshoot = Metric::none("x");
        assert!((objective_of(&m) - ln2 * ln2 - UNAVAILABLE).abs() < 1e-12);
        assert!((UNAVAILABLE - 1000f64.ln().powi(2)).abs() < 1e-4);
    }
}
