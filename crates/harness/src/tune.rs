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
use crate::Fmus;
use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

/// Cost of a failed run or an arm that never touches.
pub const PENALTY: f64 = 1e6;

/// The ITAE objective of one preset with `overrides`.
pub fn objective(scenario: &Scenario, fmus: &Fmus, preset: &str, overrides: &[StartValue]) -> f64 {
    let Ok(run) = crate::run_preset(scenario, fmus, preset, overrides) else { return PENALTY };
    let Ok(arms) = crate::evaluate(scenario, fmus, &run.trace, preset, overrides) else { return PENALTY };
    let mut j = 0.0;
    for (arm, m) in scenario.metrics.arms.iter().zip(&arms) {
        let fd = crate::controller_real(scenario, fmus, preset, overrides, &format!("{arm}.{}", scenario.metrics.desired_force)).unwrap_or(1.0);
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
                .map_or_else(|| crate::controller_real(scenario, fmus, preset, &[], &p.name), Ok)?;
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
    params.iter().map(|p| Ok((p.name.clone(), crate::controller_real(scenario, fmus, preset, &[], &p.name)?))).collect()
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

#[cfg(test)]
mod tests {
    use super::*;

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
