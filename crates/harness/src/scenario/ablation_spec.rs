//! The `[ablation]` table of a scenario (docs/ablation.md): the ladder, the draw sets, the
//! budget, the cost weights, the bounds and the judged metrics. Running the study is
//! the `ablation` module of the crate; this module is data.

use serde::Deserialize;

/// The `[ablation]` table of a scenario.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AblationSpec {
    /// The scenario (by name) whose `hydroarm compare` runs the study. A scenario that
    /// extends this one inherits the table but not the name, so it runs the study only
    /// if it names itself here.
    pub scenario: String,
    /// Further scenarios (built-in names or files) whose own study `hydroarm compare`
    /// runs after this one's, printing the paper's claims on every scenario side by side
    /// (table2 names paper_calibrated; paper_calibrated, which inherits this table, sets
    /// `also = []`).
    #[serde(default)]
    pub also: Vec<String>,
    /// Stop time of the study's runs, s.
    pub stop: f64,
    pub stop_why: String,
    /// The preset whose values are every tuned rung's start (the documented impedance gains
    /// and the hand-set PID gains).
    pub start: String,
    pub rungs: Vec<Rung>,
    /// The presets every other rung is compared with.
    pub baselines: Vec<String>,
    /// Further comparisons that isolate one component (baseline -> candidate).
    pub attributions: Vec<Attribution>,
    pub training: DrawSet,
    pub heldout: DrawSet,
    /// Held-out draws of `hydroarm compare` (fewer than the committed study's; it says so).
    pub main_draws: u64,
    /// Bootstrap resamples of every interval.
    pub bootstrap: usize,
    /// Seed of the bootstrap (each comparison its own stream of it).
    pub bootstrap_seed: u64,
    /// Nelder-Mead restarts per tuned rung; restart 0 from the start, the others from a
    /// seeded perturbation of up to a factor 3 per gain.
    pub restarts: usize,
    /// Objective evaluations per restart (each one run per training draw).
    pub evaluations: usize,
    pub tuning_seed: u64,
    pub tuning_why: String,
    pub cost: CostWeights,
    /// Search bounds of every gain any rung tunes (log-scale search between them).
    pub bounds: Vec<Bound>,
    /// The metrics judged, with their practical resolutions.
    pub metrics: Vec<StudyMetric>,
    pub why: String,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rung {
    /// The preset (also the rung's label).
    pub preset: String,
    /// Whether `hydroarm ablation tune` tunes its gains (C0 keeps the documented ones).
    pub tuned: bool,
    /// Which components it has, in words.
    pub what: String,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Attribution {
    /// The component the difference isolates, in words.
    pub component: String,
    pub baseline: String,
    pub candidate: String,
}

#[derive(Clone, Debug, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct DrawSet {
    pub seed: u64,
    pub draws: u64,
    pub why: String,
}

#[derive(Clone, Debug, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct Bound {
    pub name: String,
    pub min: f64,
    pub max: f64,
    /// Why a gain may end on this bound (a physical limit), or absent: the bound is only
    /// the search box, and a tuned gain on it is a defect (widen the bound).
    #[serde(default)]
    pub physical: Option<String>,
    pub why: String,
}

#[derive(Clone, Debug, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct StudyMetric {
    /// A key of [`ArmMetrics`] (the mean of the arms) or of the cost terms
    /// (`torque_variation`, `saturation_time`, `cost`, summed over the arms).
    pub key: String,
    pub name: String,
    pub unit: String,
    /// The smallest median improvement that counts, in `unit`.
    pub resolution: f64,
    /// The paper's claim this metric judges (its fixed definition), if any.
    #[serde(default)]
    pub claim: Option<String>,
    pub why: String,
}


/// Weights of the ablation cost's penalties (the scenario's `[ablation.cost]`).
#[derive(Clone, Debug, serde::Deserialize, serde::Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct CostWeights {
    /// Per percent of overshoot after the reference has reached F_d, per arm.
    pub overshoot: f64,
    /// Per N m/s of the commanded torques' total variation (summed over joints and arms,
    /// divided by the run's length).
    pub effort: f64,
    /// Per second of torque saturation (`saturation_scale < 1`), summed over arms.
    pub saturation: f64,
    pub why: String,
}
