//! Monte Carlo sweeps (`hydroarm sweep`, `hydroarm sweep-merge`): N draws of a scenario's
//! uncertain parameters, both controllers of every comparison on each draw, and the
//! distribution of every Table 2 metric and of the improvement.
//!
//! The scenario's `[sweep]` table states the draws (`seed`, `draws`) and the laws of the
//! parameters; each `[[sweep.parameters]]` entry is one random number applied to one or
//! more `component.variable` targets (`relative = true`: it multiplies each target's
//! nominal value). Model mismatch is written as the plant's value drawn while the
//! controller's `nominal.*` value stays, or as two entries drawn independently.
//!
//! Draw `i`'s numbers come from the ChaCha8 stream `i` of the key `seed`, in the order of
//! the parameters: they depend on neither the thread count nor the shard split, so a
//! sharded, resumed or distributed sweep gives the same draws as a local one. Shard
//! `j/k` runs the draws `i` with `i mod k = j`; every finished draw is appended to a
//! checkpoint file (`<out>.partial`, JSON lines) at once, and a restarted shard skips the
//! draws found there.

use crate::error::HarnessError;
use crate::metrics::{ArmMetrics, TABLE2};
use crate::scenario::{ParamValue, Scenario, Value};
use crate::Fmus;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::Distribution;
use serde::Deserialize;
use serde_json::{json, Value as Json};
use std::collections::{BTreeMap, BTreeSet};
use std::io::Write;
use std::path::Path;

/// The `[sweep]` table of a scenario.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSpec {
    /// Key of every draw's random stream and of the bootstrap.
    pub seed: u64,
    /// Number of draws.
    pub draws: u64,
    /// Comparisons run on every draw (by name); empty: all of the scenario's.
    #[serde(default)]
    pub comparisons: Vec<String>,
    /// Bootstrap resamples of the mean's confidence interval.
    #[serde(default = "bootstrap_default")]
    pub bootstrap: usize,
    /// How many of the draws where the hybrid loses most are listed per metric.
    #[serde(default = "worst_default")]
    pub worst: usize,
    pub parameters: Vec<SweepParameter>,
    pub why: String,
}

fn bootstrap_default() -> usize {
    2000
}
fn worst_default() -> usize {
    5
}

/// One random number of a draw and where it goes.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SweepParameter {
    /// Label in the report.
    pub name: String,
    /// `component.variable` start values that take the drawn number.
    pub targets: Vec<String>,
    pub law: Law,
    /// The number multiplies each target's nominal value (scenario value, else the FMU's
    /// start value) instead of replacing it.
    #[serde(default)]
    pub relative: bool,
    pub why: String,
}

/// The probability law of a parameter.
#[derive(Clone, Debug, Deserialize, PartialEq, serde::Serialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Law {
    Uniform { min: f64, max: f64 },
    Normal { mean: f64, std: f64 },
    /// `exp(N(ln median, sigma^2))`.
    Lognormal { median: f64, sigma: f64 },
    /// The normal law restricted to `[min, max]` (by rejection).
    TruncatedNormal { mean: f64, std: f64, min: f64, max: f64 },
    /// An integer uniform on `min..=max` (Integer variables, e.g. a noise seed).
    IntegerUniform { min: i64, max: i64 },
}

impl Law {
    fn check(&self) -> Result<(), String> {
        let finite = |x: &[f64]| x.iter().all(|v| v.is_finite());
        let ok = match *self {
            Law::Uniform { min, max } => finite(&[min, max]) && min < max,
            Law::Normal { mean, std } => finite(&[mean, std]) && std > 0.0,
            Law::Lognormal { median, sigma } => finite(&[median, sigma]) && median > 0.0 && sigma > 0.0,
            Law::TruncatedNormal { mean, std, min, max } => {
                // Rejection needs a reasonable acceptance rate: the interval must reach
                // within 3 standard deviations of the mean.
                finite(&[mean, std, min, max]) && std > 0.0 && min < max && max > mean - 3.0 * std && min < mean + 3.0 * std
            }
            Law::IntegerUniform { min, max } => min <= max,
        };
        if ok {
            Ok(())
        } else {
            Err(format!("invalid law {self:?} (need finite bounds, min < max, positive std/sigma/median; a truncation within 3 std of the mean)"))
        }
    }

    fn sample(&self, rng: &mut ChaCha8Rng) -> ParamValue {
        match *self {
            Law::Uniform { min, max } => ParamValue::Float(rng.gen_range(min..max)),
            Law::Normal { mean, std } => ParamValue::Float(rand_distr::Normal::new(mean, std).expect("checked").sample(rng)),
            Law::Lognormal { median, sigma } => ParamValue::Float(rand_distr::LogNormal::new(median.ln(), sigma).expect("checked").sample(rng)),
            Law::TruncatedNormal { mean, std, min, max } => {
                let n = rand_distr::Normal::new(mean, std).expect("checked");
                loop {
                    let x = n.sample(rng);
                    if (min..=max).contains(&x) {
                        break ParamValue::Float(x);
                    }
                }
            }
            Law::IntegerUniform { min, max } => ParamValue::Int(rng.gen_range(min..=max)),
        }
    }
}

/// The numbers of draw `index`, one per parameter, in the order of the file.
pub fn draw(spec: &SweepSpec, index: u64) -> Vec<ParamValue> {
    let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
    rng.set_stream(index);
    spec.parameters.iter().map(|p| p.law.sample(&mut rng)).collect()
}

fn number(v: &ParamValue) -> Json {
    match v {
        ParamValue::Float(x) => json!(x),
        ParamValue::Int(i) => json!(i),
        ParamValue::Bool(b) => json!(b),
        ParamValue::Str(s) => json!(s),
    }
}

/// A sweep of one scenario: its spec after the command line's overrides, and which
/// comparisons and presets run on every draw.
pub struct Sweep<'a> {
    pub scenario: &'a Scenario,
    pub fmus: &'a Fmus,
    pub spec: SweepSpec,
    /// (name, conventional preset, hybrid preset).
    pub comparisons: Vec<(String, String, String)>,
    pub presets: Vec<String>,
}

impl<'a> Sweep<'a> {
    /// Checks the spec against the scenario and the FMUs (unknown comparisons, targets or
    /// variables, invalid laws are errors before anything runs).
    pub fn new(scenario: &'a Scenario, fmus: &'a Fmus, draws: Option<u64>, seed: Option<u64>) -> Result<Sweep<'a>, HarnessError> {
        let mut spec = scenario.sweep.clone().ok_or_else(|| HarnessError::scenario(format!("scenario {} has no [sweep] table", scenario.name)))?;
        if let Some(n) = draws {
            spec.draws = n;
        }
        if let Some(s) = seed {
            spec.seed = s;
        }
        if spec.draws == 0 {
            return Err(HarnessError::scenario("sweep: draws must be at least 1"));
        }
        let mut names = BTreeSet::new();
        for p in &spec.parameters {
            let bad = |m: String| HarnessError::scenario(format!("sweep parameter \"{}\": {m}", p.name));
            if !names.insert(p.name.clone()) {
                return Err(bad("the name is used twice".into()));
            }
            p.law.check().map_err(bad)?;
            if p.why.trim().is_empty() {
                return Err(bad("every law needs a reason (why = \"...\")".into()));
            }
            if p.targets.is_empty() {
                return Err(bad("no targets".into()));
            }
            for t in &p.targets {
                let (c, v) = crate::scenario::split_signal(t).map_err(bad)?;
                let var = fmus.get(c).map_err(|e| bad(e.message))?.variable(v).map_err(bad)?;
                let real = matches!(var.kind, hydroarm_fmi2_schema::VariableKind::Real(_));
                use hydroarm_fmi2_schema::{Causality, Variability};
                if !matches!(var.causality, Causality::Parameter | Causality::Input) || var.variability == Variability::Constant {
                    return Err(bad(format!("{t} is not a parameter or input that takes a start value")));
                }
                if matches!(p.law, Law::IntegerUniform { .. }) {
                    if p.relative {
                        return Err(bad("an integer law cannot be relative".into()));
                    }
                } else if !real {
                    return Err(bad(format!("{t} is a {} variable: a real law needs a Real one", var.kind.type_name())));
                }
            }
        }
        let mut comparisons = Vec::new();
        let mut presets: Vec<String> = Vec::new();
        for c in &scenario.comparisons {
            if spec.comparisons.is_empty() || spec.comparisons.contains(&c.name) {
                comparisons.push((c.name.clone(), c.conventional.clone(), c.hybrid.clone()));
                for p in [&c.conventional, &c.hybrid] {
                    if !presets.contains(p) {
                        presets.push(p.clone());
                    }
                }
            }
        }
        for n in &spec.comparisons {
            if !scenario.comparisons.iter().any(|c| &c.name == n) {
                return Err(HarnessError::scenario(format!("sweep.comparisons: no comparison named \"{n}\"")));
            }
        }
        if comparisons.is_empty() {
            return Err(HarnessError::scenario("sweep: the scenario has no comparison to run"));
        }
        Ok(Sweep { scenario, fmus, spec, comparisons, presets })
    }

    /// The scenario with draw `values` set: every target's start value replaced (in the
    /// component's parameters and in every preset that sets it), so the postures and the
    /// metrics see the drawn values too.
    pub fn drawn_scenario(&self, index: u64, values: &[ParamValue]) -> Result<Scenario, HarnessError> {
        let mut s = self.scenario.clone();
        for (p, v) in self.spec.parameters.iter().zip(values) {
            for t in &p.targets {
                let (c, name) = crate::scenario::split_signal(t).map_err(HarnessError::scenario)?;
                let value = match (v, p.relative) {
                    (ParamValue::Float(x), true) => {
                        let nominal = match self.scenario.real(c, None, name) {
                            Some(n) => n,
                            None => {
                                let var = self.fmus.get(c)?.variable(name).map_err(HarnessError::scenario)?;
                                var.kind.start().and_then(|s| s.trim().parse::<f64>().ok()).ok_or_else(|| HarnessError::scenario(format!("{t} has no numeric start value to scale")))?
                            }
                        };
                        ParamValue::Float(nominal * x)
                    }
                    (v, _) => v.clone(),
                };
                let why = format!("sweep draw {index}: {} = {v}", p.name);
                let entry = Value { value: value.clone(), why };
                let comp = s.components.get_mut(c).ok_or_else(|| HarnessError::scenario(format!("{t}: no component \"{c}\"")))?;
                comp.parameters.insert(name.to_string(), entry.clone());
                if c == "controller" {
                    for preset in s.presets.values_mut() {
                        if let Some(slot) = preset.parameters.get_mut(name) {
                            *slot = entry.clone();
                        }
                    }
                }
            }
        }
        Ok(s)
    }

    /// Runs every preset on draw `index`; an FMU or scenario error is a failed draw with
    /// the preset, the message and the parameters, never an error of the sweep.
    pub fn run_draw(&self, index: u64) -> Json {
        let values = draw(&self.spec, index);
        let parameters: serde_json::Map<String, Json> = self.spec.parameters.iter().zip(&values).map(|(p, v)| (p.name.clone(), number(v))).collect();
        let mut presets = serde_json::Map::new();
        let result = self.drawn_scenario(index, &values).map_err(|e| ("(draw)".to_string(), e)).and_then(|s| {
            for p in &self.presets {
                let run = crate::run_preset(&s, self.fmus, p, &[]).map_err(|e| (p.clone(), e))?;
                let arms = crate::evaluate(&s, self.fmus, &run.trace, p, &[]).map_err(|e| (p.clone(), e))?;
                let mean = ArmMetrics::mean(&arms);
                let m: serde_json::Map<String, Json> = METRICS.iter().map(|k| (k.to_string(), mean.get(k).value().map_or(Json::Null, |x| json!(x)))).collect();
                // Each arm's values too (the mean hides an arm that does worse).
                let per_arm: serde_json::Map<String, Json> = s
                    .metrics
                    .arms
                    .iter()
                    .zip(&arms)
                    .map(|(a, am)| (a.clone(), Json::Object(METRICS.iter().map(|k| (k.to_string(), am.get(k).value().map_or(Json::Null, |x| json!(x)))).collect())))
                    .collect();
                presets.insert(p.clone(), json!({"metrics": m, "arms": per_arm, "retried_steps": run.retries.len()}));
            }
            Ok(())
        });
        match result {
            Ok(()) => json!({"index": index, "parameters": parameters, "status": "ok", "presets": presets}),
            Err((preset, e)) => {
                // The FMUs by file name, so the message does not depend on where a worker keeps them.
                let mut message = e.message.clone();
                for f in self.fmus.by_name.values() {
                    if let Some(name) = f.path.file_name() {
                        message = message.replace(&f.path.display().to_string(), &name.to_string_lossy());
                    }
                }
                json!({"index": index, "parameters": parameters, "status": "failed", "preset": preset, "message": message, "exit_code": e.kind.exit_code()})
            }
        }
    }

    /// What every shard of this sweep shares; shards merge only when it is equal.
    pub fn header(&self) -> Json {
        let params: Vec<Json> = self
            .spec
            .parameters
            .iter()
            .map(|p| json!({"name": p.name, "targets": p.targets, "law": p.law, "relative": p.relative, "why": p.why}))
            .collect();
        let comparisons: Vec<Json> = self.comparisons.iter().map(|(n, c, h)| json!({"name": n, "conventional": c, "hybrid": h})).collect();
        let fmus: BTreeMap<&String, Json> = self
            .fmus
            .by_name
            .iter()
            .map(|(n, f)| (n, json!({"guid": f.model_description.guid, "fnv1a64": std::fs::read(&f.path).map_or(Json::Null, |b| json!(fnv1a(&b)))})))
            .collect();
        json!({
            "format": FORMAT,
            "scenario": self.scenario.name,
            "scenario_fingerprint": fingerprint(self.scenario),
            "fmus": fmus,
            "seed": self.spec.seed,
            "draws": self.spec.draws,
            "bootstrap": self.spec.bootstrap,
            "worst": self.spec.worst,
            "parameters": params,
            "comparisons": comparisons,
        })
    }

    /// Runs the draws of shard `shard` (`(j, k)`: the draws `i mod k = j`) on the current
    /// rayon pool, resuming from and appending to `checkpoint`; returns the shard's
    /// results sorted by draw and how many of them came from the checkpoint.
    pub fn run_shard(&self, shard: (u64, u64), checkpoint: &Path, progress: bool) -> Result<(Vec<Json>, usize), HarnessError> {
        use rayon::prelude::*;
        let header = json!({"header": self.header(), "shard": [shard.0, shard.1]});
        let mut done: BTreeMap<u64, Json> = BTreeMap::new();
        let io = |e: std::io::Error| HarnessError::io(format!("checkpoint {}: {e}", checkpoint.display()));
        if let Ok(text) = std::fs::read_to_string(checkpoint) {
            let mut lines = text.lines();
            let first: Option<Json> = lines.next().and_then(|l| serde_json::from_str(l).ok());
            if first.as_ref() != Some(&header) {
                return Err(HarnessError::io(format!(
                    "{} is the checkpoint of another sweep (scenario, FMUs, seed, draws, parameters or shard differ): remove it to start afresh",
                    checkpoint.display()
                )));
            }
            // A line cut short by a kill is not JSON: that draw runs again.
            for line in lines {
                if let Ok(v) = serde_json::from_str::<Json>(line) {
                    if let Some(i) = v["index"].as_u64() {
                        done.insert(i, v);
                    }
                }
            }
        }
        // (Re)written with the header and the complete lines only, so appends start on a new line.
        if let Some(dir) = checkpoint.parent() {
            std::fs::create_dir_all(dir).map_err(io)?;
        }
        let mut text = format!("{header}\n");
        for v in done.values() {
            text += &format!("{v}\n");
        }
        std::fs::write(checkpoint, text).map_err(io)?;
        let mine: Vec<u64> = (0..self.spec.draws).filter(|i| i % shard.1 == shard.0).collect();
        done.retain(|i, _| mine.contains(i));
        let todo: Vec<u64> = mine.iter().copied().filter(|i| !done.contains_key(i)).collect();
        let file = std::fs::OpenOptions::new().append(true).open(checkpoint).map_err(|e| HarnessError::io(format!("cannot append to {}: {e}", checkpoint.display())))?;
        let file = std::sync::Mutex::new(file);
        let bar = if progress { indicatif::ProgressBar::new(mine.len() as u64) } else { indicatif::ProgressBar::hidden() };
        bar.set_style(
            indicatif::ProgressStyle::with_template("sweep {prefix} [{bar:30}] {pos}/{len} draws {elapsed_precise} (eta {eta}, {per_sec})")
                .expect("a valid template")
                .progress_chars("=> "),
        );
        bar.set_prefix(format!("{} shard {}/{}", self.scenario.name, shard.0, shard.1));
        bar.set_position(done.len() as u64);
        let resumed = done.len();
        bar.reset_eta();
        let fresh: Vec<Json> = todo
            .par_iter()
            .map(|&i| {
                let r = self.run_draw(i);
                let line = format!("{r}\n");
                let mut f = file.lock().unwrap_or_else(|p| p.into_inner());
                f.write_all(line.as_bytes()).and_then(|()| f.flush()).map_err(|e| HarnessError::io(format!("cannot append to {}: {e}", checkpoint.display())))?;
                drop(f);
                bar.inc(1);
                Ok(r)
            })
            .collect::<Result<_, HarnessError>>()?;
        bar.finish_and_clear();
        for r in fresh {
            done.insert(r["index"].as_u64().expect("an index"), r);
        }
        Ok((done.into_values().collect(), resumed))
    }
}

/// The JSON format of shard files and results.
pub const FORMAT: &str = "hydroarm-sweep/1";

/// The metrics recorded per preset and draw (mean over the arms).
pub const METRICS: [&str; 8] = ["first_contact", "settling_time", "force_error", "overshoot", "trajectory_error", "disturbance_response", "itae_force", "itae_position"];

/// FNV-1a (64 bit), hex: identifies the scenario (its debug form: every value, in a fixed
/// order) and the FMU files, so that shards and checkpoints of another scenario or another
/// build do not merge.
fn fnv1a(bytes: &[u8]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}")
}

fn fingerprint(s: &Scenario) -> String {
    fnv1a(format!("{s:?}").as_bytes())
}

/// A shard file: the header, the shard and its results.
pub fn shard_document(header: &Json, shard: (u64, u64), results: Vec<Json>) -> Json {
    json!({"header": header, "shard": [shard.0, shard.1], "results": results})
}

/// Merges shard documents into the sweep's results (sorted by draw): the headers must be
/// equal and every draw `0..draws` present exactly once.
pub fn merge(shards: &[Json]) -> Result<(Json, Vec<Json>), HarnessError> {
    let first = shards.first().ok_or_else(|| HarnessError::io("sweep-merge: no shard file"))?;
    let header = first["header"].clone();
    if header["format"] != FORMAT {
        return Err(HarnessError::io(format!("not a {FORMAT} shard (format {})", header["format"])));
    }
    let mut by_index: BTreeMap<u64, Json> = BTreeMap::new();
    for (k, s) in shards.iter().enumerate() {
        if s["header"] != header {
            return Err(HarnessError::io(format!("shard file {} belongs to another sweep than the first (scenario, FMUs, seed, draws or parameters differ)", k + 1)));
        }
        for r in s["results"].as_array().into_iter().flatten() {
            let i = r["index"].as_u64().ok_or_else(|| HarnessError::io("a result without an index"))?;
            if by_index.insert(i, r.clone()).is_some() {
                return Err(HarnessError::io(format!("draw {i} is in two shard files")));
            }
        }
    }
    let n = header["draws"].as_u64().unwrap_or(0);
    let missing: Vec<u64> = (0..n).filter(|i| !by_index.contains_key(i)).collect();
    if !missing.is_empty() {
        let shown: Vec<String> = missing.iter().take(10).map(|i| i.to_string()).collect();
        return Err(HarnessError::io(format!("{} of {n} draws are missing (first: {}): merge every shard", missing.len(), shown.join(", "))));
    }
    if let Some(extra) = by_index.keys().find(|&&i| i >= n) {
        return Err(HarnessError::io(format!("draw {extra} is beyond the sweep's {n} draws")));
    }
    Ok((header, by_index.into_values().collect()))
}

/// Distribution of one series: median, 5th and 95th percentiles (linear interpolation
/// between order statistics, `x_(h)` with `h = p (n - 1)`), the mean and its percentile
/// bootstrap 95 % confidence interval.
#[derive(Clone, Debug, PartialEq)]
pub struct Stats {
    pub n: usize,
    pub median: f64,
    pub p5: f64,
    pub p95: f64,
    pub mean: f64,
    pub mean_ci95: (f64, f64),
}

/// The `p`-quantile of sorted values, `x_(floor h) + (h - floor h) (x_(floor h + 1) - x_(floor h))`, `h = p (n - 1)`
/// (type 7; one implementation, in [`crate::stats`]).
pub use crate::stats::quantile;

/// [`Stats`] of `values` (`None` if empty); the bootstrap draws `resamples` resamples of
/// size n with replacement from `rng`.
pub fn stats(values: &[f64], resamples: usize, rng: &mut ChaCha8Rng) -> Option<Stats> {
    if values.is_empty() {
        return None;
    }
    let n = values.len();
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let mean = values.iter().sum::<f64>() / n as f64;
    let mut means = crate::stats::bootstrap(n, resamples, |n| rng.gen_range(0..n), |idx| idx.iter().fold(0.0, |s, &i| s + values[i]) / n as f64);
    let ci = if means.is_empty() { (mean, mean) } else { let [lo, hi] = crate::stats::percentile_interval(&mut means); (lo, hi) };
    Some(Stats { n, median: quantile(&sorted, 0.5), p5: quantile(&sorted, 0.05), p95: quantile(&sorted, 0.95), mean, mean_ci95: ci })
}

fn stats_json(s: Option<Stats>) -> Json {
    match s {
        Some(s) => json!({"n": s.n, "median": s.median, "p5": s.p5, "p95": s.p95, "mean": s.mean, "mean_ci95": [s.mean_ci95.0, s.mean_ci95.1]}),
        None => Json::Null,
    }
}

/// The sweep's result document: the header, per comparison and Table 2 metric the
/// distributions of both controllers and of the improvement `(c - h) / c`, the fraction of
/// draws the hybrid wins (`h < c`, among the draws where both values exist), the draws
/// where it loses most, the failed draws, and every draw's results.
pub fn summarize(header: &Json, results: Vec<Json>) -> Json {
    let seed = header["seed"].as_u64().unwrap_or(0);
    let resamples = header["bootstrap"].as_u64().unwrap_or(0) as usize;
    let worst_n = header["worst"].as_u64().unwrap_or(0) as usize;
    let failed: Vec<Json> = results.iter().filter(|r| r["status"] != "ok").cloned().collect();
    let ok: Vec<&Json> = results.iter().filter(|r| r["status"] == "ok").collect();
    let mut comparisons = Vec::new();
    for (ci, c) in header["comparisons"].as_array().into_iter().flatten().enumerate() {
        let (conv, hyb) = (c["conventional"].as_str().unwrap_or(""), c["hybrid"].as_str().unwrap_or(""));
        let mut metrics = Vec::new();
        for (mi, (key, name, unit, pc, ph)) in TABLE2.iter().enumerate() {
            let get = |r: &Json, p: &str| r["presets"][p]["metrics"][*key].as_f64();
            let cs: Vec<f64> = ok.iter().filter_map(|r| get(r, conv)).collect();
            let hs: Vec<f64> = ok.iter().filter_map(|r| get(r, hyb)).collect();
            // (draw, conventional, hybrid) where both exist.
            let pairs: Vec<(&Json, f64, f64)> = ok.iter().filter_map(|r| Some((*r, get(r, conv)?, get(r, hyb)?))).collect();
            let imp: Vec<(&Json, f64)> = pairs.iter().filter(|p| p.1 != 0.0).map(|p| (p.0, (p.1 - p.2) / p.1)).collect();
            let wins = pairs.iter().filter(|p| p.2 < p.1).count();
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let stream = |series: u64| ((ci as u64) << 16) | ((mi as u64) << 4) | series;
            rng.set_stream(u64::MAX - stream(0));
            let sc = stats(&cs, resamples, &mut rng);
            rng.set_stream(u64::MAX - stream(1));
            let sh = stats(&hs, resamples, &mut rng);
            rng.set_stream(u64::MAX - stream(2));
            let si = stats(&imp.iter().map(|p| p.1).collect::<Vec<_>>(), resamples, &mut rng);
            let mut by_loss = imp.clone();
            by_loss.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0["index"].as_u64().cmp(&b.0["index"].as_u64())));
            let worst: Vec<Json> = by_loss
                .iter()
                .take(worst_n)
                .filter(|p| p.1 < 0.0)
                .map(|(r, i)| json!({"index": r["index"], "improvement": i, "conventional": get(r, conv), "hybrid": get(r, hyb), "parameters": r["parameters"]}))
                .collect();
            let fraction = if pairs.is_empty() { Json::Null } else { json!(wins as f64 / pairs.len() as f64) };
            metrics.push(json!({
                "metric": key, "name": name, "unit": unit,
                "paper": {"conventional": pc, "hybrid": ph, "improvement": (pc - ph) / pc},
                "conventional": stats_json(sc), "hybrid": stats_json(sh), "improvement": stats_json(si),
                "compared": pairs.len(), "hybrid_wins": wins, "win_fraction": fraction,
                "worst": worst,
            }));
        }
        comparisons.push(json!({"name": c["name"], "conventional": conv, "hybrid": hyb, "metrics": metrics}));
    }
    json!({
        "header": header,
        "summary": {"draws": results.len(), "ok": ok.len(), "failed": failed.len(), "comparisons": comparisons},
        "failed": failed,
        "results": results,
    })
}

/// The summary as text: per comparison and metric, the paper's improvement beside the
/// sweep's distribution and the hybrid's win fraction.
pub fn summary_text(doc: &Json) -> String {
    let h = &doc["header"];
    let s = &doc["summary"];
    let mut t = format!(
        "hydroarm sweep, scenario \"{}\": {} draws (seed {}), {} ok, {} failed\n",
        h["scenario"].as_str().unwrap_or(""),
        s["draws"],
        h["seed"],
        s["ok"],
        s["failed"]
    );
    let pct = |v: &Json| v.as_f64().map_or("n/a".to_string(), |x| format!("{:.1} %", 100.0 * x));
    for c in s["comparisons"].as_array().into_iter().flatten() {
        t += &format!("\n== {} == (conventional: {}, hybrid: {})\n", c["name"].as_str().unwrap_or(""), c["conventional"].as_str().unwrap_or(""), c["hybrid"].as_str().unwrap_or(""));
        t += &format!("{:<27} {:>8} | {:>9} {:>21} {:>29} | {:>11}\n", "metric", "paper", "median", "5-95 %", "mean [95 % CI]", "hybrid wins");
        t += &format!("{}\n", "-".repeat(116));
        for m in c["metrics"].as_array().into_iter().flatten() {
            let i = &m["improvement"];
            let range = if i.is_null() { "n/a".to_string() } else { format!("[{}, {}]", pct(&i["p5"]), pct(&i["p95"])) };
            let mean = if i.is_null() { "n/a".to_string() } else { format!("{} [{}, {}]", pct(&i["mean"]), pct(&i["mean_ci95"][0]), pct(&i["mean_ci95"][1])) };
            t += &format!(
                "{:<27} {:>8} | {:>9} {:>21} {:>29} | {:>7} ({}/{})\n",
                m["name"].as_str().unwrap_or(""),
                pct(&m["paper"]["improvement"]),
                if i.is_null() { "n/a".to_string() } else { pct(&i["median"]) },
                range,
                mean,
                pct(&m["win_fraction"]),
                m["hybrid_wins"],
                m["compared"]
            );
        }
    }
    for f in doc["failed"].as_array().into_iter().flatten().take(10) {
        t += &format!("\nfailed draw {} ({}): {}\n  parameters: {}\n", f["index"], f["preset"].as_str().unwrap_or(""), f["message"].as_str().unwrap_or(""), f["parameters"]);
    }
    t += "\nimprovement = (conventional - hybrid) / conventional per draw; the hybrid wins a draw when its value is lower.\n";
    t
}

/// What `hydroarm sweep` was asked for.
pub struct Options {
    pub draws: Option<u64>,
    pub seed: Option<u64>,
    /// Worker threads (0: one per core).
    pub threads: usize,
    /// `(j, k)`: run shard j of k and write a shard file instead of the result.
    pub shard: Option<(u64, u64)>,
    pub out: Option<std::path::PathBuf>,
    pub plots: Option<std::path::PathBuf>,
    pub no_plots: bool,
    /// Rerun this one draw and print its parameters and metrics.
    pub draw: Option<u64>,
}

/// Parses `j/k` (0 <= j < k).
pub fn parse_shard(s: &str) -> Result<(u64, u64), String> {
    let (j, k) = s.split_once('/').ok_or_else(|| format!("--shard {s}: expected j/k, e.g. 0/4"))?;
    let (j, k): (u64, u64) = (j.trim().parse().map_err(|e| format!("--shard {s}: {e}"))?, k.trim().parse().map_err(|e| format!("--shard {s}: {e}"))?);
    if k == 0 || j >= k {
        return Err(format!("--shard {s}: need 0 <= j < k"));
    }
    Ok((j, k))
}

fn write_file(path: &Path, text: &str) -> Result<(), HarnessError> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| HarnessError::io(format!("cannot create {}: {e}", dir.display())))?;
    }
    std::fs::write(path, text).map_err(|e| HarnessError::io(format!("cannot write {}: {e}", path.display())))
}

/// Writes the result document, its figures, and prints the summary.
fn finish(doc: &Json, out: &Path, plots: Option<&Path>) -> Result<(), HarnessError> {
    write_file(out, &serde_json::to_string_pretty(doc).expect("JSON"))?;
    print!("{}", summary_text(doc));
    println!("\nresult: {}", out.display());
    if let Some(dir) = plots {
        let files = crate::sweep_plots::draw_sweep(dir, doc).map_err(HarnessError::io)?;
        println!("figures: {} files in {}", files.len(), dir.display());
    }
    Ok(())
}

/// `hydroarm sweep`.
pub fn command(scenario: &Scenario, fmus: &Fmus, o: &Options) -> Result<(), HarnessError> {
    let sweep = Sweep::new(scenario, fmus, o.draws, o.seed)?;
    if let Some(i) = o.draw {
        if i >= sweep.spec.draws {
            return Err(HarnessError::scenario(format!("--draw {i}: the sweep has draws 0..{}", sweep.spec.draws)));
        }
        let r = sweep.run_draw(i);
        println!("{}", serde_json::to_string_pretty(&r).expect("JSON"));
        return Ok(());
    }
    let pool = rayon::ThreadPoolBuilder::new().num_threads(o.threads).build().map_err(|e| HarnessError::io(format!("thread pool: {e}")))?;
    let dir = Path::new("target/hydroarm/sweep");
    let shard = o.shard.unwrap_or((0, 1));
    let out = o.out.clone().unwrap_or_else(|| match o.shard {
        Some((j, k)) => dir.join(format!("{}.shard-{j}-of-{k}.json", scenario.name)),
        None => dir.join(format!("{}.json", scenario.name)),
    });
    let checkpoint = std::path::PathBuf::from(format!("{}.partial", out.display()));
    let wall = std::time::Instant::now();
    let (results, resumed) = pool.install(|| sweep.run_shard(shard, &checkpoint, true))?;
    let ran = results.len() - resumed;
    let secs = wall.elapsed().as_secs_f64();
    if o.shard.is_some() {
        let n = results.len();
        write_file(&out, &serde_json::to_string(&shard_document(&sweep.header(), shard, results)).expect("JSON"))?;
        println!("shard {}/{}: {n} draws, file {}", shard.0, shard.1, out.display());
    } else {
        let doc = summarize(&sweep.header(), results);
        let plots = (!o.no_plots).then(|| o.plots.clone().unwrap_or_else(|| dir.join(&scenario.name)));
        finish(&doc, &out, plots.as_deref())?;
    }
    let _ = std::fs::remove_file(&checkpoint);
    // Wall time on stdout only: the files do not depend on it.
    println!(
        "ran {ran} draws ({} coupled runs), {resumed} resumed from the checkpoint; wall time {secs:.2} s on {} threads",
        ran * sweep.presets.len(),
        pool.current_num_threads()
    );
    Ok(())
}

/// `hydroarm sweep-merge`.
pub fn merge_command(files: &[std::path::PathBuf], out: &Path, plots: Option<&Path>) -> Result<(), HarnessError> {
    let mut shards = Vec::new();
    for f in files {
        let text = std::fs::read_to_string(f).map_err(|e| HarnessError::io(format!("cannot read {}: {e}", f.display())))?;
        shards.push(serde_json::from_str::<Json>(&text).map_err(|e| HarnessError::io(format!("{}: not JSON: {e}", f.display())))?);
    }
    let (header, results) = merge(&shards)?;
    finish(&summarize(&header, results), out, plots)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_by_hand() {
        // h = p (n - 1) on [1, 2, 3, 4, 10]: median x_(2) = 3; p5: h = 0.2 -> 1.2; p95: h = 3.8 -> 4 + 0.8 * 6 = 8.8.
        let x = [10.0, 1.0, 3.0, 2.0, 4.0];
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let s = stats(&x, 0, &mut rng).unwrap();
        println!("{s:?}");
        assert_eq!(s.median, 3.0);
        assert!((s.p5 - 1.2).abs() < 1e-15 && (s.p95 - 8.8).abs() < 1e-14, "{s:?}");
        assert_eq!(s.mean, 4.0);
        assert_eq!(quantile(&[5.0], 0.3), 5.0);
    }

    #[test]
    fn bootstrap_interval_matches_the_standard_error() {
        // The percentile bootstrap of the mean of n values approaches mean +- 1.96 s / sqrt(n)
        // (s the population-style standard deviation); 0..100: s = 28.87, half-width 5.66.
        let x: Vec<f64> = (0..100).map(f64::from).collect();
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let s = stats(&x, 4000, &mut rng).unwrap();
        let sd = (x.iter().map(|v| (v - 49.5).powi(2)).sum::<f64>() / 100.0).sqrt();
        let half = 1.96 * sd / 10.0;
        println!("CI {:?}, expected 49.5 -+ {half:.3}", s.mean_ci95);
        assert!((s.mean_ci95.0 - (49.5 - half)).abs() < 0.5 && (s.mean_ci95.1 - (49.5 + half)).abs() < 0.5, "{s:?}");
    }

    #[test]
    fn laws_have_their_moments_and_bounds() {
        let spec = |law: Law| SweepSpec {
            seed: 3,
            draws: 0,
            comparisons: vec![],
            bootstrap: 0,
            worst: 0,
            parameters: vec![SweepParameter { name: "x".into(), targets: vec![], law, relative: false, why: String::new() }],
            why: String::new(),
        };
        let sample = |law: Law| -> Vec<f64> {
            let s = spec(law);
            (0..20000).map(|i| if let ParamValue::Float(x) = draw(&s, i)[0] { x } else { panic!() }).collect()
        };
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        let sd = |v: &[f64]| (v.iter().map(|x| (x - mean(v)).powi(2)).sum::<f64>() / v.len() as f64).sqrt();
        // 20000 samples: the standard error of the mean is sd / 141.
        let u = sample(Law::Uniform { min: 2.0, max: 4.0 });
        println!("uniform mean {} sd {} (3, {})", mean(&u), sd(&u), 1.0 / 3f64.sqrt());
        assert!(u.iter().all(|x| (2.0..4.0).contains(x)) && (mean(&u) - 3.0).abs() < 0.02 && (sd(&u) - 1.0 / 3f64.sqrt()).abs() < 0.01);
        let n = sample(Law::Normal { mean: 1.0, std: 0.1 });
        println!("normal mean {} sd {}", mean(&n), sd(&n));
        assert!((mean(&n) - 1.0).abs() < 0.003 && (sd(&n) - 0.1).abs() < 0.002);
        let l = sample(Law::Lognormal { median: 2.0, sigma: 0.3 });
        let ln: Vec<f64> = l.iter().map(|x| x.ln()).collect();
        println!("lognormal: ln mean {} (ln 2 = {}), ln sd {}", mean(&ln), 2f64.ln(), sd(&ln));
        assert!((mean(&ln) - 2f64.ln()).abs() < 0.01 && (sd(&ln) - 0.3).abs() < 0.006);
        // Normal(0, 1) on [0, 1]: mean (phi(0) - phi(1)) / (Phi(1) - Phi(0)) = 0.4599.
        let t = sample(Law::TruncatedNormal { mean: 0.0, std: 1.0, min: 0.0, max: 1.0 });
        println!("truncated mean {} (0.4599)", mean(&t));
        assert!(t.iter().all(|x| (0.0..=1.0).contains(x)) && (mean(&t) - 0.4599).abs() < 0.005);
        let s = spec(Law::IntegerUniform { min: -1, max: 1 });
        let k: Vec<i64> = (0..3000).map(|i| if let ParamValue::Int(k) = draw(&s, i)[0] { k } else { panic!() }).collect();
        for v in -1..=1 {
            let f = k.iter().filter(|&&x| x == v).count() as f64 / 3000.0;
            println!("integer {v}: {f}");
            assert!((f - 1.0 / 3.0).abs() < 0.03);
        }
        assert!(Law::TruncatedNormal { mean: 0.0, std: 1.0, min: 5.0, max: 6.0 }.check().is_err());
        assert!(Law::Uniform { min: 1.0, max: 1.0 }.check().is_err());
        assert!(Law::Lognormal { median: 0.0, sigma: 1.0 }.check().is_err());
    }

    #[test]
    fn a_draw_depends_on_seed_and_index_only() {
        let s = SweepSpec {
            seed: 11,
            draws: 0,
            comparisons: vec![],
            bootstrap: 0,
            worst: 0,
            parameters: vec![
                SweepParameter { name: "a".into(), targets: vec![], law: Law::Normal { mean: 0.0, std: 1.0 }, relative: false, why: String::new() },
                SweepParameter { name: "b".into(), targets: vec![], law: Law::Uniform { min: 0.0, max: 1.0 }, relative: false, why: String::new() },
            ],
            why: String::new(),
        };
        let d5 = draw(&s, 5);
        assert_eq!(d5, draw(&s, 5));
        assert_ne!(d5, draw(&s, 6));
        assert_ne!(d5, draw(&SweepSpec { seed: 12, ..s.clone() }, 5));
    }

    #[test]
    fn summary_by_hand() {
        // Three ok draws and one failed: conventional 2, 4, 1; hybrid 1, 5, 0.5.
        // Improvements 0.5, -0.25, 0.5; the hybrid wins 2 of 3; the worst draw is 1.
        let header = json!({"seed": 1, "bootstrap": 10, "worst": 2, "comparisons": [{"name": "c", "conventional": "a", "hybrid": "b"}]});
        let r = |i: u64, c: f64, h: f64| json!({"index": i, "parameters": {"x": i}, "status": "ok", "presets": {"a": {"metrics": {"settling_time": c}}, "b": {"metrics": {"settling_time": h}}}});
        let results = vec![r(0, 2.0, 1.0), r(1, 4.0, 5.0), json!({"index": 2, "parameters": {"x": 2}, "status": "failed", "preset": "a", "message": "boom"}), r(3, 1.0, 0.5)];
        let doc = summarize(&header, results);
        let m = &doc["summary"]["comparisons"][0]["metrics"][0];
        println!("{m:#}");
        assert_eq!(m["metric"], "settling_time");
        assert_eq!(m["win_fraction"].as_f64().unwrap(), 2.0 / 3.0);
        assert_eq!(m["improvement"]["median"].as_f64().unwrap(), 0.5);
        assert_eq!(m["improvement"]["mean"].as_f64().unwrap(), 0.25);
        assert_eq!(m["conventional"]["median"].as_f64().unwrap(), 2.0);
        assert_eq!(m["worst"].as_array().unwrap().len(), 1);
        assert_eq!(m["worst"][0]["index"], 1);
        assert_eq!(m["worst"][0]["parameters"]["x"], 1);
        assert_eq!(doc["summary"]["failed"], 1);
        assert_eq!(doc["failed"][0]["message"], "boom");
        // A metric no draw has.
        assert!(doc["summary"]["comparisons"][0]["metrics"][1]["improvement"].is_null());
    }
}
