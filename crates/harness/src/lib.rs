//! # hydroarm (the harness)
//!
//! Couples FMI 2.0 Co-Simulation FMUs by a scenario file ([`scenario`]), steps them with a
//! fixed-step master ([`master`]), computes the paper's Table 2 metrics ([`metrics`]) for
//! both controllers, prints them beside the paper's ([`report`]), checks them against a
//! committed baseline, tunes gains by ITAE ([`tune`]) and runs Monte Carlo sweeps
//! ([`sweep`], figures in [`sweep_plots`]).

pub mod ablation;
pub mod ablation_plots;
pub mod error;
pub mod geometry;
pub mod master;
pub mod metrics;
pub mod outputs;
pub mod report;
pub mod scenario;
pub mod stats;
pub mod sweep;
pub mod sweep_plots;
pub mod tune;

use error::HarnessError;
use hydroarm_fmi2_import::Fmu;
use master::{Plan, RunResult, StartValue};
use metrics::{arm_metrics, ArmMetrics, ArmSignals};
use scenario::{ParamValue, Scenario};
use std::collections::BTreeMap;
use std::path::Path;

/// The scenario's FMUs, unpacked, by component name.
pub struct Fmus {
    pub by_name: BTreeMap<String, Fmu>,
}

impl Fmus {
    /// Opens every component's FMU from `dir`.
    pub fn open(scenario: &Scenario, dir: &Path) -> Result<Fmus, HarnessError> {
        let mut by_name = BTreeMap::new();
        for (name, c) in &scenario.components {
            let path = dir.join(&c.fmu);
            by_name.insert(name.clone(), Fmu::open_temp(&path).map_err(HarnessError::fmu)?);
        }
        Ok(Fmus { by_name })
    }

    pub fn get(&self, name: &str) -> Result<&Fmu, HarnessError> {
        self.by_name.get(name).ok_or_else(|| HarnessError::scenario(format!("the scenario has no component \"{name}\"")))
    }

    fn refs(&self) -> BTreeMap<String, &Fmu> {
        self.by_name.iter().map(|(k, v)| (k.clone(), v)).collect()
    }
}

/// The start values of a controller preset plus `overrides` (tuning), after the postures.
pub fn start_values(scenario: &Scenario, fmus: &Fmus, preset: &str, overrides: &[StartValue]) -> Result<Vec<StartValue>, HarnessError> {
    let p = scenario.presets.get(preset).ok_or_else(|| HarnessError::scenario(format!("no preset named \"{preset}\"")))?;
    let mut extra = geometry::posture_starts(scenario, fmus.get("plant")?, fmus.get("controller")?)?;
    for (n, v) in &p.parameters {
        extra.push(("controller".into(), n.clone(), v.value.clone()));
    }
    extra.extend(overrides.iter().cloned());
    Ok(extra)
}

/// The resolved plan of one preset (for repeated runs and benchmarks).
pub fn plan<'f>(scenario: &Scenario, fmus: &'f Fmus, preset: &str, overrides: &[StartValue]) -> Result<Plan<'f>, HarnessError> {
    let extra = start_values(scenario, fmus, preset, overrides)?;
    Plan::new(scenario, &fmus.refs(), &extra)
}

/// Runs the scenario with one controller preset.
pub fn run_preset(scenario: &Scenario, fmus: &Fmus, preset: &str, overrides: &[StartValue]) -> Result<RunResult, HarnessError> {
    let extra = start_values(scenario, fmus, preset, overrides)?;
    let mut plan = Plan::new(scenario, &fmus.refs(), &extra)?;
    plan.run()
}

/// A start value of the controller as the run will see it (preset, overrides, scenario,
/// FMU start value).
fn controller_real(scenario: &Scenario, fmus: &Fmus, preset: &str, overrides: &[StartValue], name: &str) -> Result<f64, HarnessError> {
    if let Some((_, _, v)) = overrides.iter().rev().find(|(c, n, _)| c == "controller" && n == name) {
        if let ParamValue::Float(x) = v {
            return Ok(*x);
        }
    }
    if let Some(x) = scenario.real("controller", Some(preset), name) {
        return Ok(x);
    }
    let v = fmus.get("controller")?.variable(name).map_err(HarnessError::scenario)?;
    v.kind.start().and_then(|s| s.parse().ok()).ok_or_else(|| HarnessError::scenario(format!("controller.{name} has no numeric start value")))
}

fn column(trace: &hydroarm_trace::Trace, name: &str) -> Result<Vec<f64>, HarnessError> {
    trace.column(name).ok_or_else(|| HarnessError::scenario(format!("the metrics need the signal {name}: add it to `record`")))
}

/// The metrics of every arm of the scenario from a run's trace.
///
/// The tangential position error is the controller's own `A.error.s = s_ref - s` (its
/// measured tip position along the surface, from the measured joint angles and its nominal
/// kinematics), as recorded; the force is the plant's true normal force. The metrics beside
/// the paper's use the controller's `<arm>.F_ref.n` if the scenario records it and the
/// gust's end `gust.onset + gust.duration` of the plant.
pub fn evaluate(scenario: &Scenario, fmus: &Fmus, trace: &hydroarm_trace::Trace, preset: &str, overrides: &[StartValue]) -> Result<Vec<ArmMetrics>, HarnessError> {
    let plant = fmus.get("plant")?;
    let onset = geometry::plant_real(scenario, plant, &scenario.metrics.disturbance_onset)?;
    let size = geometry::plant_real(scenario, plant, &scenario.metrics.disturbance_size)?;
    let onset = (size != 0.0).then_some(onset - scenario.experiment.start);
    // The gust's end for the whole-gust metrics: the plant's `gust.duration` after the onset
    // (`None` if the plant has no such parameter).
    let end = onset.and_then(|o| geometry::plant_real(scenario, plant, "gust.duration").ok().map(|d| o + d));
    let mut out = Vec::new();
    for arm in &scenario.metrics.arms {
        let f = column(trace, &format!("plant.{arm}.{}", scenario.metrics.force))?;
        let e = column(trace, &format!("controller.{arm}.{}", scenario.metrics.tangential_error))?;
        let fd = controller_real(scenario, fmus, preset, overrides, &format!("{arm}.{}", scenario.metrics.desired_force))?;
        // The controller's force reference, if recorded (the reference-based metrics).
        let r = trace.column(&format!("controller.{arm}.F_ref.n"));
        let time: Vec<f64> = trace.time.iter().map(|t| t - scenario.experiment.start).collect();
        out.push(arm_metrics(&ArmSignals { time: &time, force: &f, tangential_error: &e, desired_force: fd, disturbance_onset: onset, reference_force: r.as_deref(), disturbance_end: end }));
    }
    Ok(out)
}

/// One preset's run and its metrics.
pub struct PresetRun {
    pub preset: String,
    pub run: RunResult,
    pub arms: Vec<ArmMetrics>,
}

/// Runs every preset the comparisons use (in parallel, one thread per preset) and builds
/// the report.
pub fn compare(scenario: &Scenario, fmus: &Fmus) -> Result<(report::Report, Vec<PresetRun>), HarnessError> {
    use rayon::prelude::*;
    let mut presets: Vec<String> = Vec::new();
    for c in &scenario.comparisons {
        for p in [&c.conventional, &c.hybrid] {
            if !presets.contains(p) {
                presets.push(p.clone());
            }
        }
    }
    let runs: Vec<PresetRun> = presets
        .par_iter()
        .map(|p| {
            let run = run_preset(scenario, fmus, p, &[])?;
            let arms = evaluate(scenario, fmus, &run.trace, p, &[])?;
            Ok(PresetRun { preset: p.clone(), run, arms })
        })
        .collect::<Result<_, HarnessError>>()?;
    let result = |p: &str| {
        let r = runs.iter().find(|r| r.preset == p).expect("every preset ran");
        report::ControllerResult {
            preset: p.into(),
            description: scenario.presets[p].description.clone(),
            arms: scenario.metrics.arms.iter().cloned().zip(r.arms.iter().cloned()).collect(),
            mean: ArmMetrics::mean(&r.arms),
            retried_steps: r.run.retries.len(),
        }
    };
    let comparisons = scenario
        .comparisons
        .iter()
        .map(|c| {
            let (conv, hyb) = (result(&c.conventional), result(&c.hybrid));
            let table = report::table(&conv, &hyb);
            report::ComparisonResult { name: c.name.clone(), description: c.description.clone(), conventional: conv, hybrid: hyb, table }
        })
        .collect();
    let notes = vec![
        "improvement = (conventional - hybrid) / conventional, as in the paper's Table 2. The paper's Eq. (18) writes the overshoot improvement as a division by 7 but prints 41.67 %, which is (12 - 7) / 12; its abstract's 18.5 % and 19 % disagree with Table 2's 20 %.".to_string(),
        "a claim counts as reproduced in direction when the hybrid's mean over both arms is lower than the conventional's; the size of the improvement is printed beside the paper's.".to_string(),
    ];
    Ok((report::Report { scenario: scenario.name.clone(), description: scenario.description.clone(), comparisons, notes, metric_definitions: metrics::DEFINITIONS.to_vec() }, runs))
}
