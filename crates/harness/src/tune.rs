//! ITAE tuning (paper Eq. 7): Nelder-Mead (argmin) on the logarithms of the gains,
//! restarted from seeded perturbations of the starting gains, the restarts in parallel.
//!
//! Objective, summed over the arms: `ITAE_F / F_d + ITAE_s / s_0`, the ITAE of the normal
//! force error and of the tangential position error over `[t_c, T]`, made dimensionless
//! by the desired force and the scenario's position scale `s_0`. A run that fails, or an
//! arm without contact, costs [`PENALTY`]. Every restart is independent and seeded, so the
//! result does not depend on the number of threads.

use crate::error::HarnessError;
use crate::master::StartValue;
use crate::scenario::{ParamValue, Scenario, TunedParameter};
use crate::run::Fmus;

pub use crate::scenario::ablation_spec::CostWeights;
use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

/// Cost of a failed run or an arm that never touches.
pub const PENALTY: f64 = 1e6;

/// The ITAE objective of one preset with `overrides`.
pub fn objective(scenario: &Scenario, fmus: &Fmus, preset: &str, overrides: &[StartValue]) -> f64 {
    let Ok(run) = crate::run::run_preset(scenario, fmus, preset, overrides) else { return PENALTY };
    let Ok(arms) = crate::run::evaluate(scenario, fmus, &run.trace, preset, overrides) else { return PENALTY };
    let mut j = 0.0;
    for (arm, m) in scenario.metrics.arms.iter().zip(&arms) {
        let fd = crate::run::controller_real(scenario, fmus, preset, overrides, &format!("{arm}.{}", scenario.metrics.desired_force)).unwrap_or(1.0);
        match (m.itae_force.value(), m.itae_position.value()) {
            (Some(f), Some(s)) => j += f / fd + s / scenario.metrics.itae_position_scale,
            _ => return PENALTY,
        }
    }
    j
}

struct Problem<'a> {
    scenario: &'a Scenario,
    fmus: &'a Fmus,
    preset: &'a str,
    base: &'a [StartValue],
    params: &'a [TunedParameter],
    bar: &'a ProgressBar,
}

impl Problem<'_> {
    /// Gains from log10 coordinates, clamped to the bounds.
    fn gains(&self, x: &[f64]) -> Vec<f64> {
        self.params.iter().zip(x).map(|(p, &v)| 10f64.powf(v).clamp(p.min, p.max)).collect()
    }
    fn overrides(&self, gains: &[f64]) -> Vec<StartValue> {
        let mut o = self.base.to_vec();
        o.extend(self.params.iter().zip(gains).map(|(p, &g)| ("controller".to_string(), p.name.clone(), ParamValue::Float(g))));
        o
    }
}

impl CostFunction for Problem<'_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, x: &Self::Param) -> Result<f64, argmin::core::Error> {
        let j = objective(self.scenario, self.fmus, self.preset, &self.overrides(&self.gains(x)));
        self.bar.inc(1);
        Ok(j)
    }
}

/// SplitMix64, the seeded generator of the restart points.
fn splitmix(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
}

/// A tuning result.
#[derive(Clone, Debug)]
pub struct Tuned {
    pub preset: String,
    pub gains: Vec<(String, f64)>,
    pub cost: f64,
    pub start_cost: f64,
    pub evaluations: u64,
}

/// Tunes `params` of `preset` (starting from the values the run would use, with `base`
/// overrides applied) by Nelder-Mead restarts in parallel.
pub fn tune(scenario: &Scenario, fmus: &Fmus, preset: &str, base: &[StartValue], params: &[TunedParameter], label: &str) -> Result<Tuned, HarnessError> {
    let t = scenario.tuning.as_ref().ok_or_else(|| HarnessError::scenario("the scenario has no [tuning] section"))?;
    let start: Vec<f64> = params
        .iter()
        .map(|p| {
            let v = base
                .iter()
                .rev()
                .find(|(c, n, _)| c == "controller" && *n == p.name)
                .and_then(|(_, _, v)| if let ParamValue::Float(x) = v { Some(*x) } else { None })
                .map_or_else(|| crate::run::controller_real(scenario, fmus, preset, &[], &p.name), Ok)?;
            if !(v > 0.0) {
                return Err(HarnessError::scenario(format!("tuning {}: the start value {v} must be positive (log-scale search)", p.name)));
            }
            Ok(v.clamp(p.min, p.max).log10())
        })
        .collect::<Result<_, _>>()?;
    let n = params.len();
    let estimate = t.restarts as u64 * (t.iterations * 2 + n as u64 + 1);
    let bar = ProgressBar::new(estimate);
    bar.set_style(ProgressStyle::with_template("{prefix:>22} [{bar:30}] {pos}/{len} runs {elapsed_precise} (eta {eta})").unwrap().progress_chars("=> "));
    bar.set_prefix(label.to_string());
    let problem_for = || Problem { scenario, fmus, preset, base, params, bar: &bar };
    let start_cost = objective(scenario, fmus, preset, &problem_for().overrides(&problem_for().gains(&start)));
    let results: Vec<(Vec<f64>, f64, u64)> = (0..t.restarts)
        .into_par_iter()
        .map(|r| {
            let mut rng = t.seed ^ ((r as u64 + 1) * 0xA24B_AED4_963E_E407);
            // Restart 0 starts at the given gains; the others up to a factor 3 away.
            let centre: Vec<f64> = start.iter().map(|&x| if r == 0 { x } else { x + 0.477 * (2.0 * splitmix(&mut rng) - 1.0) }).collect();
            let mut simplex = vec![centre.clone()];
            for i in 0..n {
                let mut p = centre.clone();
                p[i] += 0.3;
                simplex.push(p);
            }
            let solver = NelderMead::new(simplex).with_sd_tolerance(1e-4).expect("a positive tolerance");
            let res = Executor::new(problem_for(), solver).configure(|s| s.max_iters(t.iterations)).run();
            match res {
                Ok(res) => {
                    let state = res.state();
                    let best = state.get_best_param().cloned().unwrap_or(centre);
                    (best, state.get_best_cost(), state.get_func_counts().get("cost_count").copied().unwrap_or(0))
                }
                Err(_) => (centre, PENALTY, 0),
            }
        })
        .collect();
    bar.finish();
    let (best, cost, _) = results.iter().min_by(|a, b| a.1.total_cmp(&b.1)).cloned().expect("at least one restart");
    let evaluations = results.iter().map(|r| r.2).sum::<u64>() + 1;
    let problem = problem_for();
    let (best, cost) = if cost < start_cost { (problem.gains(&best), cost) } else { (problem.gains(&start), start_cost) };
    Ok(Tuned { preset: preset.into(), gains: params.iter().map(|p| p.name.clone()).zip(best).collect(), cost, start_cost, evaluations })
}

/// The presets `hydroarm tune` can tune, in the order it tunes them: the paper protocol's
/// hybrid (its PIDs on the documented impedance), then the equal-effort conventional
/// controller (its impedance gains) and the equal-effort hybrid (its PIDs on those).
pub const PRESETS: [&str; 3] = ["hybrid_itae", "conventional_itae", "hybrid_equal_effort"];

/// The presets of [`PRESETS`] that have a `# BEGIN tuned <preset>` line in the scenario
/// file `text`: the ones `hydroarm tune` tunes and `--write` rewrites. A file that extends
/// another scenario inherits the other presets' gains unchanged.
pub fn presets_with_blocks(text: &str) -> Vec<&'static str> {
    PRESETS.into_iter().filter(|p| text.lines().any(|l| l.trim_end() == format!("# BEGIN tuned {p}"))).collect()
}

/// The values `preset` runs with for `params` (the scenario's preset, its components, the
/// FMU's start values).
pub fn preset_values(scenario: &Scenario, fmus: &Fmus, preset: &str, params: &[TunedParameter]) -> Result<Vec<(String, f64)>, HarnessError> {
    params.iter().map(|p| Ok((p.name.clone(), crate::run::controller_real(scenario, fmus, preset, &[], &p.name)?))).collect()
}

/// Replaces the text between `# BEGIN tuned <preset>` and `# END tuned <preset>` in a
/// scenario file with the tuned gains and the command that produced them.
pub fn write_into(text: &str, tuned: &Tuned, command: &str) -> Result<String, HarnessError> {
    let begin = format!("# BEGIN tuned {}", tuned.preset);
    let end = format!("# END tuned {}", tuned.preset);
    let a = text.find(&begin).ok_or_else(|| HarnessError::scenario(format!("the scenario file has no line \"{begin}\"")))?;
    let b = text[a..].find(&end).map(|i| a + i).ok_or_else(|| HarnessError::scenario(format!("the scenario file has no line \"{end}\"")))?;
    let mut block = format!("{begin}\n# Written by `{command}`: ITAE objective {:.6} (start {:.6}), {} runs.\n", tuned.cost, tuned.start_cost, tuned.evaluations);
    for (name, g) in &tuned.gains {
        block += &format!("\"{name}\" = {{ value = {g:?}, why = \"ITAE-tuned (paper Eq. 7) by `{command}`\" }}\n");
    }
    Ok(format!("{}{}{}", &text[..a], block, &text[b..]))
}

// ---- The ablation study's cost (docs/ablation.md, "The cost") ----

/// The terms of the ablation cost of one run, summed over the arms.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct CostTerms {
    /// The paper's Eq. 7 objective: `sum ITAE_F / F_d + ITAE_s / s_0` (today's objective).
    pub itae: f64,
    /// Sum over arms of `max(0, 100 (max F_n - F_d) / F_d)` over the samples after the
    /// controller's reference `F_ref.n` first reaches F_d and before the disturbance, %.
    pub overshoot: f64,
    /// `sum_arms sum_joints sum_k |tau_(k+1) - tau_k| / (t_end - t_0)`, N m/s.
    pub torque_variation: f64,
    /// Sum over arms of the time with `saturation_scale < 1`, s (sample count x step).
    pub saturation_time: f64,
}

impl CostTerms {
    /// `itae + w_o overshoot + w_e torque_variation + w_s saturation_time`.
    pub fn total(&self, w: &CostWeights) -> f64 {
        self.itae + w.overshoot * self.overshoot + w.effort * self.torque_variation + w.saturation * self.saturation_time
    }
}

/// The commanded torque columns `controller.<arm>.tau[i]` of a trace, in order.
fn torque_columns(trace: &hydroarm_trace::Trace, arm: &str) -> Vec<usize> {
    let prefix = format!("controller.{arm}.tau[");
    trace.signals.iter().enumerate().filter(|(_, s)| s.name.starts_with(&prefix) && s.name.ends_with(']')).map(|(j, _)| j).collect()
}

/// The overshoot term of one arm on sampled signals (see [`CostTerms::overshoot`]): `t`
/// the sample times, `f` the true normal force, `f_ref` the controller's force reference,
/// `end` the end of the window (the disturbance onset), exclusive.
pub fn overshoot_after_reference_term(t: &[f64], f: &[f64], f_ref: &[f64], fd: f64, end: f64) -> f64 {
    let Some(k0) = (0..t.len()).find(|&k| f_ref[k] >= fd) else { return 0.0 };
    let max = (k0..t.len()).filter(|&k| t[k] < end).map(|k| f[k]).fold(f64::NEG_INFINITY, f64::max);
    if max.is_finite() {
        (100.0 * (max - fd) / fd).max(0.0)
    } else {
        0.0
    }
}

/// Total variation of a sampled signal: `sum_k |x_(k+1) - x_k|`.
pub fn total_variation(x: &[f64]) -> f64 {
    x.windows(2).map(|w| (w[1] - w[0]).abs()).sum()
}

/// The ablation cost's terms of one run from its trace and metrics. Errors name the
/// missing signal (the torques and `saturation_scale`, `F_ref.n` must be recorded).
pub fn cost_terms(scenario: &Scenario, fmus: &Fmus, trace: &hydroarm_trace::Trace, arms: &[crate::metrics::ArmMetrics], preset: &str, overrides: &[StartValue]) -> Result<CostTerms, HarnessError> {
    let mut c = CostTerms::default();
    let plant = fmus.get("plant")?;
    let onset = crate::geometry::plant_real(scenario, plant, &scenario.metrics.disturbance_onset)?;
    let size = crate::geometry::plant_real(scenario, plant, &scenario.metrics.disturbance_size)?;
    let end = if size != 0.0 { onset } else { f64::INFINITY };
    let time: Vec<f64> = trace.time.iter().map(|t| t - scenario.experiment.start).collect();
    let end = end - scenario.experiment.start;
    let span = time.last().copied().unwrap_or(0.0) - time.first().copied().unwrap_or(0.0);
    let col = |name: String| trace.column(&name).ok_or_else(|| HarnessError::scenario(format!("the ablation cost needs the signal {name}: add it to `record`")));
    for (arm, m) in scenario.metrics.arms.iter().zip(arms) {
        let fd = crate::run::controller_real(scenario, fmus, preset, overrides, &format!("{arm}.{}", scenario.metrics.desired_force))?;
        let (Some(itf), Some(its)) = (m.itae_force.value(), m.itae_position.value()) else {
            return Err(HarnessError::scenario(format!("{arm}: no contact, so no ITAE")));
        };
        c.itae += itf / fd + its / scenario.metrics.itae_position_scale;
        let f = col(format!("plant.{arm}.{}", scenario.metrics.force))?;
        let f_ref = col(format!("controller.{arm}.F_ref.n"))?;
        c.overshoot += overshoot_after_reference_term(&time, &f, &f_ref, fd, end);
        let taus = torque_columns(trace, arm);
        if taus.is_empty() {
            return Err(HarnessError::scenario(format!("the ablation cost needs the torques controller.{arm}.tau[i] in the trace")));
        }
        for j in taus {
            let x: Vec<f64> = trace.rows.iter().map(|r| r[j]).collect();
            c.torque_variation += total_variation(&x) / span.max(f64::MIN_POSITIVE);
        }
        let sat = col(format!("controller.{arm}.saturation_scale"))?;
        c.saturation_time += sat.iter().filter(|&&s| s < 1.0).count() as f64 * scenario.experiment.step;
    }
    Ok(c)
}

/// Nelder-Mead (reflection 1, expansion 2, contraction 1/2, shrink 1/2) on `f` from the
/// simplex `start + step e_i` that spends exactly `budget` evaluations of `f` (at least
/// `n + 1`): whenever the simplex has collapsed (the spread of its values below `tol` and
/// its size below `tol`) it starts again around its best point, so every caller with the
/// same budget pays the same number of runs. `clamp` keeps every point inside the box.
/// Returns the best point, its value and the number of evaluations (= budget).
pub fn nelder_mead_budget(f: &mut dyn FnMut(&[f64]) -> f64, start: &[f64], step: f64, lo: &[f64], hi: &[f64], budget: usize, tol: f64) -> (Vec<f64>, f64, usize) {
    let n = start.len();
    let clamp = |x: &mut Vec<f64>| {
        for i in 0..n {
            x[i] = x[i].clamp(lo[i], hi[i]);
        }
    };
    let mut evals = 0usize;
    let mut best: (Vec<f64>, f64) = (start.to_vec(), f64::INFINITY);
    let mut centre = start.to_vec();
    clamp(&mut centre);
    'outer: while evals < budget {
        // A fresh simplex around `centre` (a step towards the inside where a bound is near).
        let mut simplex: Vec<(Vec<f64>, f64)> = Vec::with_capacity(n + 1);
        for i in 0..=n {
            let mut p = centre.clone();
            if i > 0 {
                let k = i - 1;
                p[k] = if p[k] + step <= hi[k] { p[k] + step } else { p[k] - step };
                clamp(&mut p);
            }
            if evals >= budget {
                break 'outer;
            }
            let v = f(&p);
            evals += 1;
            if v < best.1 {
                best = (p.clone(), v);
            }
            simplex.push((p, v));
        }
        loop {
            simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
            let spread = simplex[n].1 - simplex[0].1;
            let size = simplex.iter().skip(1).map(|(p, _)| p.iter().zip(&simplex[0].0).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max)).fold(0.0, f64::max);
            if spread.abs() <= tol && size <= tol {
                centre = best.0.clone();
                continue 'outer;
            }
            let mut eval = |p: &Vec<f64>, evals: &mut usize, best: &mut (Vec<f64>, f64)| -> Option<f64> {
                if *evals >= budget {
                    return None;
                }
                let v = f(p);
                *evals += 1;
                if v < best.1 {
                    *best = (p.clone(), v);
                }
                Some(v)
            };
            let centroid: Vec<f64> = (0..n).map(|i| simplex[..n].iter().map(|(p, _)| p[i]).sum::<f64>() / n as f64).collect();
            let along = |t: f64| -> Vec<f64> {
                let mut p: Vec<f64> = (0..n).map(|i| centroid[i] + t * (simplex[n].0[i] - centroid[i])).collect();
                clamp(&mut p);
                p
            };
            let r = along(-1.0);
            let Some(fr) = eval(&r, &mut evals, &mut best) else { break 'outer };
            if fr < simplex[0].1 {
                let e = along(-2.0);
                let Some(fe) = eval(&e, &mut evals, &mut best) else { break 'outer };
                simplex[n] = if fe < fr { (e, fe) } else { (r, fr) };
            } else if fr < simplex[n - 1].1 {
                simplex[n] = (r, fr);
            } else {
                let (c, outside) = if fr < simplex[n].1 { (along(-0.5), true) } else { (along(0.5), false) };
                let Some(fc) = eval(&c, &mut evals, &mut best) else { break 'outer };
                if (outside && fc <= fr) || (!outside && fc < simplex[n].1) {
                    simplex[n] = (c, fc);
                } else {
                    let b = simplex[0].0.clone();
                    for s in simplex.iter_mut().skip(1) {
                        let mut p: Vec<f64> = (0..n).map(|i| b[i] + 0.5 * (s.0[i] - b[i])).collect();
                        clamp(&mut p);
                        let Some(v) = eval(&p, &mut evals, &mut best) else { break 'outer };
                        *s = (p, v);
                    }
                }
            }
        }
    }
    (best.0, best.1, evals)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nelder_mead_spends_its_budget_and_finds_a_quadratic_minimum() {
        // f = (x - 1)^2 + 10 (y + 0.5)^2, minimum 0 at (1, -0.5), inside the box [-3, 3]^2.
        let mut calls = 0;
        let mut f = |x: &[f64]| {
            calls += 1;
            (x[0] - 1.0).powi(2) + 10.0 * (x[1] + 0.5).powi(2)
        };
        let (x, v, n) = nelder_mead_budget(&mut f, &[-2.0, 2.0], 0.3, &[-3.0, -3.0], &[3.0, 3.0], 200, 1e-10);
        println!("x {x:?} v {v} evaluations {n} calls {calls}");
        assert_eq!((n, calls), (200, 200), "exactly the budget");
        assert!((x[0] - 1.0).abs() < 1e-4 && (x[1] + 0.5).abs() < 1e-4 && v < 1e-7, "{x:?} {v}");
        // A minimum outside the box ends on the bound: x = 3 is the constrained optimum of (x - 5)^2.
        let mut g = |x: &[f64]| (x[0] - 5.0).powi(2);
        let (x, v, n) = nelder_mead_budget(&mut g, &[0.0], 0.3, &[-3.0], &[3.0], 57, 1e-12);
        assert_eq!(n, 57);
        assert!((x[0] - 3.0).abs() < 1e-9 && (v - 4.0).abs() < 1e-8, "{x:?} {v}");
        // Deterministic: the same inputs, the same bits.
        let q = |x: &[f64]| (x[0] - 1.0).powi(2) + 10.0 * (x[1] + 0.5).powi(2);
        let one = nelder_mead_budget(&mut { q }, &[-2.0, 2.0], 0.3, &[-3.0, -3.0], &[3.0, 3.0], 200, 1e-10);
        let two = nelder_mead_budget(&mut { q }, &[-2.0, 2.0], 0.3, &[-3.0, -3.0], &[3.0, 3.0], 200, 1e-10);
        assert_eq!(one.0.iter().map(|v| v.to_bits()).collect::<Vec<_>>(), two.0.iter().map(|v| v.to_bits()).collect::<Vec<_>>());
    }

    #[test]
    fn cost_terms_by_hand() {
        // Reference reaches F_d = 10 at t = 0.3 (sample 3); the force peaks at 12 N at
        // t = 0.1 (before: the impact, not counted) and 10.5 N at t = 0.5: 5 %. The window
        // ends at 0.6 (the disturbance): the 20 N at t = 0.7 does not count.
        let t: Vec<f64> = (0..8).map(|k| k as f64 * 0.1).collect();
        let f = [0.0, 12.0, 8.0, 9.0, 10.0, 10.5, 10.0, 20.0];
        let r = [0.0, 3.0, 6.0, 10.0, 10.0, 10.0, 10.0, 10.0];
        assert!((overshoot_after_reference_term(&t, &f, &r, 10.0, 0.6) - 5.0).abs() < 1e-12);
        assert_eq!(overshoot_after_reference_term(&t, &[9.0; 8], &r, 10.0, 0.6), 0.0, "never above F_d");
        assert_eq!(overshoot_after_reference_term(&t, &f, &[1.0; 8], 10.0, 0.6), 0.0, "the reference never reaches F_d");
        assert_eq!(total_variation(&[0.0, 1.0, -1.0, -1.0, 2.0]), 1.0 + 2.0 + 0.0 + 3.0);
        let w = CostWeights { overshoot: 0.5, effort: 0.25, saturation: 2.0, why: String::new() };
        let c = CostTerms { itae: 1.0, overshoot: 2.0, torque_variation: 4.0, saturation_time: 0.5 };
        assert_eq!(c.total(&w), 1.0 + 1.0 + 1.0 + 1.0);
    }

    #[test]
    fn the_cost_overshoot_term_is_the_metric_overshoot_after_reference() {
        // A ramp to F_d = 10 N over [0.5, 0.8] s, the force following it with an impact of
        // 13 N at 0.52 s (before the reference reaches F_d) and a 10.8 N bump at 1.2 s,
        // the gust at 3 s with 14 N at 3.5 s: both give 8 % (the bump), neither the impact
        // nor the gust.
        let t: Vec<f64> = (0..=5000).map(|k| k as f64 * 1e-3).collect();
        let r: Vec<f64> = t.iter().map(|&t| if t < 0.5 { 0.0 } else { (10.0 * (t - 0.5) / 0.3).min(10.0) }).collect();
        let f: Vec<f64> = t
            .iter()
            .zip(&r)
            .map(|(&t, &r)| if (t - 0.52).abs() < 5e-4 { 13.0 } else if (t - 1.2).abs() < 5e-4 { 10.8 } else if (t - 3.5).abs() < 5e-4 { 14.0 } else { r.max(if t >= 0.5 { 0.1 } else { 0.0 }) })
            .collect();
        let e = vec![0.0; t.len()];
        let m = crate::metrics::arm_metrics(&crate::metrics::ArmSignals { time: &t, force: &f, tangential_error: &e, desired_force: 10.0, disturbance_onset: Some(3.0), reference_force: Some(&r), disturbance_end: Some(5.0) });
        let term = overshoot_after_reference_term(&t, &f, &r, 10.0, 3.0);
        println!("term {term}, metric {:?}", m.overshoot_after_reference);
        assert!((term - 8.0).abs() < 1e-9, "{term}");
        assert!((m.overshoot_after_reference.value().unwrap() - term).abs() < 1e-12);
    }

    #[test]
    fn tunes_the_presets_whose_blocks_the_file_has() {
        let table2 = presets_with_blocks(crate::scenario::TABLE2);
        let aluminium = presets_with_blocks(include_str!("../../../scenarios/flexible_aluminium.toml"));
        let soft = presets_with_blocks(include_str!("../../../scenarios/flexible_soft.toml"));
        let three = presets_with_blocks(include_str!("../../../scenarios/three_links.toml"));
        let only = presets_with_blocks("# BEGIN tuned hybrid_equal_effort\n# END tuned hybrid_equal_effort\n# BEGIN tuned hybrid_itae_x\n");
        println!("table2 {table2:?}, flexible_aluminium {aluminium:?}, flexible_soft {soft:?}, three_links {three:?}, one block {only:?}");
        assert_eq!(table2, PRESETS);
        assert_eq!(aluminium, ["conventional_itae", "hybrid_equal_effort"]);
        assert_eq!(soft, ["conventional_itae", "hybrid_equal_effort"]);
        assert!(three.is_empty());
        assert_eq!(only, ["hybrid_equal_effort"]);
    }
}
