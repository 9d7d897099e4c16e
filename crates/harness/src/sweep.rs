//! Monte Carlo sweeps (`hydroarm sweep`, `hydroarm sweep-merge`): N draws of a scenario's
//! uncertain parameters, both controllers of every comparison on each draw, and the
//! distribution of every Table 2 metric and of the improvement.
//!
//! The scenario's `[sweep]` table states the draws (`seed`, `draws`) and the laws of the
//! parameters; each `[[sweep.parameters]]` entry is one random number applied to one or
//! more `component.variable` targets (`relative = true`: it multiplies each target's
//! nominal value; `additive = true`: it is added to it), or to the scenario's own
//! `posture.gap` and `experiment.step` ([`SCENARIO_TARGETS`]). Model mismatch is written as the plant's value drawn while the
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
use crate::run::Fmus;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde_json::{json, Value as Json};
use std::collections::{BTreeMap, BTreeSet};
use std::io::Write;
use std::path::Path;

pub(crate) use crate::scenario::sweep_spec::scenario_number;
pub use crate::scenario::sweep_spec::{draw, drawn_parameters, is_scenario_target, normal_mass, Law, SweepParameter, SweepSpec, SCENARIO_TARGETS};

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
        spec.validate().map_err(|e| HarnessError::scenario(if draws.is_some() { format!("{e} (sweep.draws from --draws)") } else { e }))?;
        for p in &spec.parameters {
            let bad = |m: String| HarnessError::scenario(format!("sweep parameter \"{}\": {m}", p.name));
            for t in &p.targets {
                if is_scenario_target(t) {
                    if matches!(p.law, Law::IntegerUniform { .. }) {
                        return Err(bad(format!("{t} is a real number of the scenario: a real law needs it")));
                    }
                    if scenario_number(&mut scenario.clone(), t).is_none() {
                        return Err(bad(format!("{t}: the scenario has no such value (posture.gap needs a [posture] table)")));
                    }
                    continue;
                }
                let (c, v) = crate::scenario::split_signal(t).map_err(bad)?;
                if (c == "posture" || c == "experiment") && !scenario.components.contains_key(c) {
                    return Err(bad(format!("{t} is not a scenario number a sweep can draw (those are {})", SCENARIO_TARGETS.join(", "))));
                }
                let var = fmus.get(c).map_err(|e| bad(e.message))?.variable(v).map_err(bad)?;
                let real = matches!(var.kind, hydroarm_fmi2_schema::VariableKind::Real(_));
                use hydroarm_fmi2_schema::{Causality, Variability};
                if !matches!(var.causality, Causality::Parameter | Causality::Input) || var.variability == Variability::Constant {
                    return Err(bad(format!("{t} is not a parameter or input that takes a start value")));
                }
                if let Law::IntegerUniform { min, max } = p.law {
                    if p.relative || p.additive {
                        return Err(bad("an integer law cannot be relative or additive".into()));
                    }
                    if !real && (i32::try_from(min).is_err() || i32::try_from(max).is_err()) {
                        return Err(bad(format!("{t} is a 32-bit Integer: the law's bounds {min}..={max} must fit it")));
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
        let mut scenario_values = false;
        for (p, v) in self.spec.parameters.iter().zip(values) {
            for t in &p.targets {
                if is_scenario_target(t) {
                    let ParamValue::Float(x) = *v else { return Err(HarnessError::scenario(format!("{t}: a real number is needed (got {v})"))) };
                    let slot = scenario_number(&mut s, t).ok_or_else(|| HarnessError::scenario(format!("{t}: the scenario has no such value")))?;
                    *slot = if p.relative {
                        *slot * x
                    } else if p.additive {
                        *slot + x
                    } else {
                        x
                    };
                    scenario_values = true;
                    continue;
                }
                let (c, name) = crate::scenario::split_signal(t).map_err(HarnessError::scenario)?;
                let nominal = || -> Result<f64, HarnessError> {
                    match self.scenario.real(c, None, name) {
                        Some(n) => Ok(n),
                        None => {
                            let var = self.fmus.get(c)?.variable(name).map_err(HarnessError::scenario)?;
                            var.kind.start().and_then(|s| s.trim().parse::<f64>().ok()).ok_or_else(|| HarnessError::scenario(format!("{t} has no numeric start value to scale or add to")))
                        }
                    }
                };
                let value = match v {
                    ParamValue::Float(x) if p.relative => ParamValue::Float(nominal()? * x),
                    ParamValue::Float(x) if p.additive => ParamValue::Float(nominal()? + x),
                    v => v.clone(),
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
        if scenario_values {
            // A drawn step or gap is checked like the file's own (a step must divide the run).
            s.check_values().map_err(|e| HarnessError::scenario(format!("sweep draw {index}: {e}")))?;
        }
        Ok(s)
    }

    /// Runs every preset on draw `index`; an FMU or scenario error is a failed draw with
    /// the preset, the message and the parameters, never an error of the sweep.
    pub fn run_draw(&self, index: u64) -> Json {
        let values = draw(&self.spec, index);
        let parameters = drawn_parameters(&self.spec, &values);
        let mut presets = serde_json::Map::new();
        let result = self.drawn_scenario(index, &values).map_err(|e| ("(draw)".to_string(), e)).and_then(|s| {
            for p in &self.presets {
                let run = crate::run::run_preset(&s, self.fmus, p, &[]).map_err(|e| (p.clone(), e))?;
                let arms = crate::run::evaluate(&s, self.fmus, &run.trace, p, &[]).map_err(|e| (p.clone(), e))?;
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
            .map(|p| json!({"name": p.name, "targets": p.targets, "law": p.law, "relative": p.relative, "additive": p.additive, "why": p.why}))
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
            "harness": harness_build(),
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
    /// results (each with its `checksum`) sorted by draw and how many of them came from
    /// the checkpoint. Every record found in the checkpoint is checked ([`check_record`]);
    /// only an incomplete last line (a killed run) is dropped and its draw run again.
    pub fn run_shard(&self, shard: (u64, u64), checkpoint: &Path, progress: bool) -> Result<(Vec<Json>, usize), HarnessError> {
        use rayon::prelude::*;
        let header = json!({"header": self.header(), "shard": [shard.0, shard.1]});
        let header_line = header.to_string();
        let io = |e: std::io::Error| HarnessError::io(format!("checkpoint {}: {e}", checkpoint.display()));
        let mut done: BTreeMap<u64, Json> = BTreeMap::new();
        let mut lines: Vec<String> = Vec::new();
        match std::fs::read(checkpoint) {
            Ok(bytes) => {
                let cp = read_checkpoint(&bytes, &header, &header_line, &self.spec, shard).map_err(|e| HarnessError::io(format!("checkpoint {}: {e}", checkpoint.display())))?;
                if let Some(note) = cp.note {
                    eprintln!("hydroarm: checkpoint {}: {note}", checkpoint.display());
                }
                done = cp.records;
                lines = cp.lines;
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => return Err(io(e)),
        }
        // Rewritten with the header and the complete, checked lines only (verbatim), so appends
        // start on a new line; through a temporary file and a rename, so a kill while
        // rewriting leaves either the old or the new checkpoint, never half of one.
        if let Some(dir) = checkpoint.parent() {
            std::fs::create_dir_all(dir).map_err(io)?;
        }
        let mut text = format!("{header_line}\n");
        for l in &lines {
            text += l;
            text.push('\n');
        }
        write_atomic(checkpoint, text.as_bytes()).map_err(|e| HarnessError::io(format!("checkpoint {}: {e}", checkpoint.display())))?;
        let mine: Vec<u64> = (0..self.spec.draws).filter(|i| i % shard.1 == shard.0).collect();
        // (Every record read is of this shard and in range: check_record.)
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
                let r = with_checksum(self.run_draw(i));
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

/// The harness build in the header: the package version and, when the build was given one,
/// the git commit (`HYDROARM_GIT_COMMIT=$(git rev-parse HEAD) cargo build ...`; read at
/// compile time, so the same sources and variable give the same binary).
pub fn harness_build() -> Json {
    json!({"version": env!("CARGO_PKG_VERSION"), "commit": option_env!("HYDROARM_GIT_COMMIT")})
}

/// The checksum of a record: FNV-1a (64 bit, hex) of its canonical JSON line without the
/// `checksum` field (serde_json's compact form, keys in sorted order, floats in their
/// shortest round-trip form), so any field a record gains is covered without change.
pub fn record_checksum(record: &Json) -> String {
    let mut r = record.clone();
    if let Some(m) = r.as_object_mut() {
        m.remove("checksum");
    }
    fnv1a(canonical(&r).as_bytes())
}

/// Compact JSON with every object's keys sorted (whatever the map's order).
fn canonical(v: &Json) -> String {
    match v {
        Json::Object(m) => {
            let mut keys: Vec<&String> = m.keys().collect();
            keys.sort();
            let fields: Vec<String> = keys.iter().map(|k| format!("{}:{}", Json::String((*k).clone()), canonical(&m[k.as_str()]))).collect();
            format!("{{{}}}", fields.join(","))
        }
        Json::Array(a) => format!("[{}]", a.iter().map(canonical).collect::<Vec<_>>().join(",")),
        other => other.to_string(),
    }
}

/// `record` with its `checksum` field set.
pub fn with_checksum(mut record: Json) -> Json {
    let c = record_checksum(&record);
    if let Some(m) = record.as_object_mut() {
        m.insert("checksum".into(), json!(c));
    }
    record
}

/// `record` without its `checksum` field (the result document's form).
pub fn without_checksum(mut record: Json) -> Json {
    if let Some(m) = record.as_object_mut() {
        m.remove("checksum");
    }
    record
}

/// Checks one record of a checkpoint or shard of `spec` (shard `(j, k)`): its checksum, its
/// index (in `0..draws`, of the shard) and its drawn parameters, which must equal bit for
/// bit what the index reproduces from the seed. Returns the index.
pub fn check_record(record: &Json, spec: &SweepSpec, shard: (u64, u64)) -> Result<u64, String> {
    let stored = record.get("checksum").and_then(Json::as_str).ok_or("the record has no checksum")?;
    let actual = record_checksum(record);
    if stored != actual {
        return Err(format!("checksum mismatch (stored {stored}, content {actual}): the record was edited or damaged"));
    }
    let i = record.get("index").and_then(Json::as_u64).ok_or("the record has no index")?;
    if i >= spec.draws {
        return Err(format!("draw {i} is beyond the sweep's {} draws", spec.draws));
    }
    if i % shard.1 != shard.0 {
        return Err(format!("draw {i} does not belong to shard {}/{} (i mod {} = {})", shard.0, shard.1, shard.1, i % shard.1));
    }
    let expected = Json::Object(drawn_parameters(spec, &draw(spec, i)));
    if record.get("parameters").map(canonical) != Some(canonical(&expected)) {
        return Err(format!("draw {i}'s parameters {} are not what draw {i} of seed {} gives ({expected}): the record was moved to another index or edited", record["parameters"], spec.seed));
    }
    Ok(i)
}

/// The records of a checkpoint found valid, their lines verbatim, and a note on what was
/// dropped.
#[derive(Debug)]
pub struct Checkpoint {
    pub records: BTreeMap<u64, Json>,
    pub lines: Vec<String>,
    pub note: Option<String>,
}

/// The top-level fields in which two headers differ (or "the format" if either is no object).
fn header_diff(found: &Json, expected: &Json) -> String {
    let mut keys = BTreeSet::new();
    for h in [found, expected] {
        if let Some(m) = h.get("header").and_then(Json::as_object) {
            keys.extend(m.keys().cloned());
        }
    }
    let mut diff: Vec<String> = keys.into_iter().filter(|k| found["header"].get(k) != expected["header"].get(k)).collect();
    if found.get("shard") != expected.get("shard") {
        diff.push("shard".into());
    }
    if diff.is_empty() || found.get("header").and_then(Json::as_object).is_none() {
        "its header is not a hydroarm sweep header".into()
    } else {
        format!("{} differ", diff.join(", "))
    }
}

/// Reads a checkpoint: the first line must be this sweep's header; every complete record
/// line must be valid UTF-8 and JSON and pass [`check_record`], each index once. Only what a
/// kill leaves is recovered: an incomplete last line (no newline) is dropped and its draw
/// runs again, and a file that ends inside the header (a kill before any draw finished,
/// the text a prefix of this sweep's header) starts afresh. Anything else is refused.
pub fn read_checkpoint(bytes: &[u8], header: &Json, header_line: &str, spec: &SweepSpec, shard: (u64, u64)) -> Result<Checkpoint, String> {
    let mut note = None;
    let complete_end = bytes.iter().rposition(|&b| b == b'\n').map_or(0, |p| p + 1);
    let (complete, tail) = bytes.split_at(complete_end);
    let mut parts = complete.split(|&b| b == b'\n');
    let first = parts.next().filter(|_| complete_end > 0);
    let Some(first) = first else {
        // No complete line: at most the beginning of a header.
        if header_line.as_bytes().starts_with(tail) {
            return Ok(Checkpoint { records: BTreeMap::new(), lines: Vec::new(), note: (!tail.is_empty()).then(|| "the header was cut short by a kill before any draw finished; starting afresh".to_string()) });
        }
        return Err("the file ends inside its first line, which is not the start of this sweep's header (a truncated header of another sweep, or not a checkpoint): remove it to start afresh".into());
    };
    let first = std::str::from_utf8(first).map_err(|e| format!("line 1 (the header) is not valid UTF-8 ({e}): remove the file to start afresh"))?;
    let found: Json = serde_json::from_str(first).map_err(|e| format!("line 1 (the header) is damaged, not JSON ({e}): remove the file to start afresh"))?;
    if &found != header {
        return Err(format!("is the checkpoint of another sweep ({}; scenario, FMUs, harness build, seed, draws, parameters or shard): remove it to start afresh", header_diff(&found, header)));
    }
    let mut records = BTreeMap::new();
    let mut lines = Vec::new();
    for (k, line) in parts.enumerate() {
        let n = k + 2;
        if line.is_empty() {
            continue;
        }
        let text = std::str::from_utf8(line).map_err(|e| format!("line {n} is not valid UTF-8 ({e}): the file is damaged; remove that line (its draw then runs again) or the file"))?;
        let v: Json = serde_json::from_str(text).map_err(|e| format!("line {n} is complete but not JSON ({e}): the file is damaged; remove that line (its draw then runs again) or the file"))?;
        let i = check_record(&v, spec, shard).map_err(|e| format!("line {n}: {e}; remove that line (its draw then runs again) or the file"))?;
        if records.insert(i, v).is_some() {
            return Err(format!("line {n}: draw {i} is in the checkpoint twice: the file is damaged (or was written by two sweeps); remove the file"));
        }
        lines.push(text.to_string());
    }
    if !tail.is_empty() {
        note = Some(format!("dropped an incomplete last line of {} bytes (a killed run); its draw runs again", tail.len()));
    }
    Ok(Checkpoint { records, lines, note })
}

/// Writes `bytes` to `path` through `<path>.tmp` and a rename (a kill leaves the old file
/// or the new one).
fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let tmp = std::path::PathBuf::from(format!("{}.tmp", path.display()));
    {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
    }
    std::fs::rename(&tmp, path)
}

/// An advisory lock (`flock`) on `<out>.lock`, held while a sweep runs; dropped (and the
/// file removed) when the sweep ends. A second sweep on the same `--out` is refused at once.
pub struct OutLock {
    path: std::path::PathBuf,
    #[allow(dead_code)]
    file: std::fs::File,
}

impl OutLock {
    pub fn acquire(out: &Path) -> Result<OutLock, HarnessError> {
        let path = std::path::PathBuf::from(format!("{}.lock", out.display()));
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| HarnessError::io(format!("cannot create {}: {e}", dir.display())))?;
        }
        // A lock file removed by its holder between our open and our flock is not the lock
        // any more: check that the path still names the locked file, else open it again.
        for _ in 0..16 {
            let mut file = std::fs::OpenOptions::new()
                .read(true)
                .write(true)
                .create(true)
                .truncate(false)
                .open(&path)
                .map_err(|e| HarnessError::io(format!("cannot open the lock file {}: {e}", path.display())))?;
            if !try_lock(&file) {
                let holder = std::fs::read_to_string(&path).unwrap_or_default();
                return Err(HarnessError::io(format!(
                    "another sweep holds the lock {} ({}): it writes {} and its checkpoint; wait for it or give another --out",
                    path.display(),
                    holder.trim(),
                    out.display()
                )));
            }
            if same_file(&file, &path) {
                use std::io::Seek;
                let _ = file.set_len(0);
                let _ = file.seek(std::io::SeekFrom::Start(0));
                let _ = writeln!(file, "pid {}", std::process::id());
                let _ = file.flush();
                return Ok(OutLock { path, file });
            }
        }
        Err(HarnessError::io(format!("cannot lock {}: it keeps being replaced", path.display())))
    }
}

impl Drop for OutLock {
    fn drop(&mut self) {
        // Removed while held: a sweep that opened it meanwhile sees that it is stale.
        let _ = std::fs::remove_file(&self.path);
    }
}

#[cfg(unix)]
fn try_lock(file: &std::fs::File) -> bool {
    use std::os::unix::io::AsRawFd;
    // SAFETY: flock on a file descriptor we own; no memory is passed.
    unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) == 0 }
}

#[cfg(not(unix))]
fn try_lock(_file: &std::fs::File) -> bool {
    true
}

#[cfg(unix)]
fn same_file(file: &std::fs::File, path: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (file.metadata(), std::fs::metadata(path)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

#[cfg(not(unix))]
fn same_file(_file: &std::fs::File, _path: &Path) -> bool {
    true
}

/// The sweep spec a header describes (what [`check_record`] needs: seed, draws, laws).
pub fn spec_from_header(header: &Json) -> Result<SweepSpec, String> {
    let seed = header["seed"].as_u64().ok_or("the header has no seed")?;
    let draws = header["draws"].as_u64().ok_or("the header has no draws")?;
    let mut parameters = Vec::new();
    for p in header["parameters"].as_array().ok_or("the header has no parameters")? {
        parameters.push(SweepParameter {
            name: p["name"].as_str().ok_or("a header parameter has no name")?.to_string(),
            targets: serde_json::from_value(p["targets"].clone()).map_err(|e| format!("header parameter targets: {e}"))?,
            law: serde_json::from_value(p["law"].clone()).map_err(|e| format!("header parameter law: {e}"))?,
            relative: p["relative"].as_bool().unwrap_or(false),
            additive: p["additive"].as_bool().unwrap_or(false),
            why: p["why"].as_str().unwrap_or("").to_string(),
        });
    }
    Ok(SweepSpec { seed, draws, comparisons: vec![], bootstrap: 0, worst: 0, parameters, why: String::new() })
}

/// A shard file: the header, the shard and its results.
pub fn shard_document(header: &Json, shard: (u64, u64), results: Vec<Json>) -> Json {
    json!({"header": header, "shard": [shard.0, shard.1], "results": results})
}

/// Merges shard documents into the sweep's results (sorted by draw, without their
/// checksums): the headers must be equal, every record must pass [`check_record`] for the
/// shard its file names, and every draw `0..draws` be present exactly once.
pub fn merge(shards: &[Json]) -> Result<(Json, Vec<Json>), HarnessError> {
    let first = shards.first().ok_or_else(|| HarnessError::io("sweep-merge: no shard file"))?;
    let header = first["header"].clone();
    if header["format"] != FORMAT {
        return Err(HarnessError::io(format!("not a {FORMAT} shard (format {})", header["format"])));
    }
    let spec = spec_from_header(&header).map_err(|e| HarnessError::io(format!("shard file 1: {e}")))?;
    let mut by_index: BTreeMap<u64, Json> = BTreeMap::new();
    for (k, s) in shards.iter().enumerate() {
        if s["header"] != header {
            let d = header_diff(&json!({"header": s["header"]}), &json!({"header": header}));
            return Err(HarnessError::io(format!("shard file {} belongs to another sweep than the first ({d}; scenario, FMUs, harness build, seed, draws or parameters)", k + 1)));
        }
        let shard = match (s["shard"][0].as_u64(), s["shard"][1].as_u64()) {
            (Some(j), Some(n)) if n > 0 && j < n => (j, n),
            _ => return Err(HarnessError::io(format!("shard file {}: no valid \"shard\": [j, k]", k + 1))),
        };
        for (n, r) in s["results"].as_array().into_iter().flatten().enumerate() {
            let i = check_record(r, &spec, shard).map_err(|e| HarnessError::io(format!("shard file {} (shard {}/{}), result {}: {e}", k + 1, shard.0, shard.1, n + 1)))?;
            if by_index.insert(i, without_checksum(r.clone())).is_some() {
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
    write_atomic(path, text.as_bytes()).map_err(|e| HarnessError::io(format!("cannot write {}: {e}", path.display())))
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
    // One sweep per --out: the lock is held until the result is written and the checkpoint removed.
    let _lock = OutLock::acquire(&out)?;
    let wall = std::time::Instant::now();
    let (results, resumed) = pool.install(|| sweep.run_shard(shard, &checkpoint, true))?;
    let ran = results.len() - resumed;
    let secs = wall.elapsed().as_secs_f64();
    let failed = results.iter().filter(|r| r["status"] != "ok").count();
    let first_failed = results.iter().find(|r| r["status"] != "ok").cloned();
    let total = results.len();
    if o.shard.is_some() {
        write_file(&out, &serde_json::to_string(&shard_document(&sweep.header(), shard, results)).expect("JSON"))?;
        println!("shard {}/{}: {total} draws ({failed} failed), file {}", shard.0, shard.1, out.display());
    } else {
        let doc = summarize(&sweep.header(), results.into_iter().map(without_checksum).collect());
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
    if o.shard.is_none() {
        every_draw_failed(total, failed, first_failed.as_ref(), &out)?;
    }
    Ok(())
}

/// A sweep whose every draw failed has no statistics: an error (the result file, written,
/// lists the failures); the exit code of the first failed draw's error.
fn every_draw_failed(total: usize, failed: usize, first: Option<&Json>, out: &Path) -> Result<(), HarnessError> {
    if total == 0 || failed < total {
        return Ok(());
    }
    let f = first.expect("a failed draw");
    let message = format!(
        "every one of the {total} draws failed (first: draw {}, preset {}: {}); the failures are listed in {}",
        f["index"],
        f["preset"].as_str().unwrap_or(""),
        f["message"].as_str().unwrap_or(""),
        out.display()
    );
    Err(match f["exit_code"].as_u64() {
        Some(2) => HarnessError::scenario(message),
        Some(1) => HarnessError::io(message),
        _ => HarnessError::fmu(message),
    })
}

/// `hydroarm sweep-merge`.
pub fn merge_command(files: &[std::path::PathBuf], out: &Path, plots: Option<&Path>) -> Result<(), HarnessError> {
    let mut shards = Vec::new();
    for f in files {
        let bytes = std::fs::read(f).map_err(|e| HarnessError::io(format!("cannot read {}: {e}", f.display())))?;
        let text = std::str::from_utf8(&bytes).map_err(|e| HarnessError::io(format!("{}: not valid UTF-8 ({e}): the shard file is damaged; run its shard again", f.display())))?;
        shards.push(serde_json::from_str::<Json>(text).map_err(|e| {
            let what = if e.is_eof() { "truncated (it ends inside the document)" } else { "damaged, not JSON" };
            HarnessError::io(format!("{}: {what}: {e}; run its shard again", f.display()))
        })?);
    }
    let (header, results) = merge(&shards).map_err(|mut e| {
        // Name the file: "shard file k" is the k-th argument.
        for (k, f) in files.iter().enumerate() {
            e.message = e.message.replace(&format!("shard file {} ", k + 1), &format!("shard file {} ", f.display()));
        }
        e
    })?;
    let total = results.len();
    let failed = results.iter().filter(|r| r["status"] != "ok").count();
    let first = results.iter().find(|r| r["status"] != "ok").cloned();
    finish(&summarize(&header, results), out, plots)?;
    every_draw_failed(total, failed, first.as_ref(), out)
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
            parameters: vec![SweepParameter { name: "x".into(), targets: vec![], law, relative: false, additive: false, why: String::new() }],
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
                SweepParameter { name: "a".into(), targets: vec![], law: Law::Normal { mean: 0.0, std: 1.0 }, relative: false, additive: false, why: String::new() },
                SweepParameter { name: "b".into(), targets: vec![], law: Law::Uniform { min: 0.0, max: 1.0 }, relative: false, additive: false, why: String::new() },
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

    /// A spec of two laws and draws 0..6, and its records as a sweep writes them (fake
    /// metrics, the real drawn parameters), with checksums.
    fn integrity_fixture() -> (SweepSpec, Json, String, Vec<String>) {
        let spec = SweepSpec {
            seed: 7,
            draws: 6,
            comparisons: vec![],
            bootstrap: 10,
            worst: 1,
            parameters: vec![
                SweepParameter { name: "a".into(), targets: vec!["plant.x".into()], law: Law::Normal { mean: 1.0, std: 0.1 }, relative: false, additive: false, why: "t".into() },
                SweepParameter { name: "b".into(), targets: vec!["plant.y".into()], law: Law::Uniform { min: 0.0, max: 1.0 }, relative: false, additive: false, why: "t".into() },
            ],
            why: "t".into(),
        };
        let header = json!({"header": {"format": FORMAT, "seed": 7, "draws": 6, "harness": harness_build()}, "shard": [0, 1]});
        let header_line = header.to_string();
        let lines = (0..6u64)
            .map(|i| {
                let parameters = Json::Object(drawn_parameters(&spec, &draw(&spec, i)));
                let r = json!({"index": i, "parameters": parameters, "status": "ok", "presets": {"c": {"metrics": {"overshoot": 0.923 + i as f64 * 0.01}}}});
                with_checksum(r).to_string()
            })
            .collect();
        (spec, header, header_line, lines)
    }

    fn file(header_line: &str, lines: &[String]) -> Vec<u8> {
        let mut t = format!("{header_line}\n");
        for l in lines {
            t += l;
            t.push('\n');
        }
        t.into_bytes()
    }

    #[test]
    fn an_intact_checkpoint_is_read_whole_and_a_cut_last_line_is_dropped() {
        let (spec, header, hl, lines) = integrity_fixture();
        let cp = read_checkpoint(&file(&hl, &lines), &header, &hl, &spec, (0, 1)).unwrap();
        assert_eq!(cp.records.keys().copied().collect::<Vec<_>>(), vec![0, 1, 2, 3, 4, 5]);
        assert_eq!(cp.lines, lines, "lines kept verbatim");
        assert!(cp.note.is_none());
        // A kill in the middle of the last line (also in the middle of a UTF-8 character).
        let mut bytes = file(&hl, &lines[..4]);
        bytes.extend_from_slice(&lines[4].as_bytes()[..20]);
        bytes.extend_from_slice(&[0xce]);
        let cp = read_checkpoint(&bytes, &header, &hl, &spec, (0, 1)).unwrap();
        assert_eq!(cp.records.keys().copied().collect::<Vec<_>>(), vec![0, 1, 2, 3]);
        assert!(cp.note.unwrap().contains("dropped an incomplete last line of 21 bytes"));
        // A kill while the header was being written: nothing to lose, start afresh.
        for cut in [0, 1, 25, hl.len()] {
            let cp = read_checkpoint(&hl.as_bytes()[..cut], &header, &hl, &spec, (0, 1)).unwrap();
            assert!(cp.records.is_empty() && cp.lines.is_empty(), "cut {cut}");
        }
    }

    #[test]
    fn every_damaged_record_or_header_is_refused_with_its_line() {
        let (spec, header, hl, lines) = integrity_fixture();
        let read = |bytes: &[u8]| read_checkpoint(bytes, &header, &hl, &spec, (0, 1)).err().unwrap_or_else(|| panic!("accepted"));
        // One digit of a metric edited (0.943 -> 0.948).
        let mut l = lines.clone();
        assert!(l[2].contains("0.943"));
        l[2] = l[2].replace("0.943", "0.948");
        let e = read(&file(&hl, &l));
        println!("{e}");
        assert!(e.starts_with("line 4: checksum mismatch") && e.contains("edited or damaged"), "{e}");
        // An index changed: without the checksum recomputed, then with it (the parameters
        // then are not those of the new index).
        let mut l = lines.clone();
        l[5] = l[5].replace("\"index\":5", "\"index\":4");
        assert!(read(&file(&hl, &l)).contains("checksum mismatch"));
        let mut moved: Json = serde_json::from_str(&lines[5]).unwrap();
        moved["index"] = json!(4);
        let mut l = lines.clone();
        l[4] = with_checksum(moved).to_string();
        l.truncate(5);
        let e = read(&file(&hl, &l));
        println!("{e}");
        assert!(e.starts_with("line 6: draw 4's parameters") && e.contains("not what draw 4 of seed 7 gives"), "{e}");
        // A record duplicated under another index (checksum recomputed), and verbatim.
        let mut dup: Json = serde_json::from_str(&lines[1]).unwrap();
        dup["index"] = json!(3);
        let mut l = lines.clone();
        l[3] = with_checksum(dup).to_string();
        assert!(read(&file(&hl, &l)).starts_with("line 5: draw 3's parameters"));
        let mut l = lines.clone();
        l[3] = l[1].clone();
        let e = read(&file(&hl, &l));
        assert!(e.starts_with("line 5: draw 1 is in the checkpoint twice"), "{e}");
        // An index beyond the draws, and one of another shard.
        let mut far: Json = serde_json::from_str(&lines[0]).unwrap();
        far["index"] = json!(6);
        assert!(read(&file(&hl, &[with_checksum(far).to_string()])).contains("draw 6 is beyond the sweep's 6 draws"));
        let h2 = json!({"header": header["header"], "shard": [1, 2]});
        let e = read_checkpoint(&file(&h2.to_string(), &lines[..1]), &h2, &h2.to_string(), &spec, (1, 2)).unwrap_err();
        assert!(e.contains("draw 0 does not belong to shard 1/2"), "{e}");
        // An invalid UTF-8 byte in a complete line: refused, not silently rerun.
        let mut bytes = file(&hl, &lines);
        let at = hl.len() + 1 + lines[0].len() + 1 + 10;
        bytes[at] = 0xff;
        let e = read(&bytes);
        println!("{e}");
        assert!(e.starts_with("line 3 is not valid UTF-8"), "{e}");
        // A complete line that is not JSON (damage, not a kill).
        let mut l = lines.clone();
        l[0] = l[0][..30].to_string();
        assert!(read(&file(&hl, &l)).starts_with("line 2 is complete but not JSON"));
        // A header of another build or another scenario, named.
        let mut other = header.clone();
        other["header"]["harness"]["version"] = json!("0.0.0");
        let e = read(&file(&other.to_string(), &lines));
        println!("{e}");
        assert!(e.contains("is the checkpoint of another sweep (harness differ"), "{e}");
        let mut other = header.clone();
        other["header"]["scenario_fingerprint"] = json!("0123");
        assert!(read(&file(&other.to_string(), &lines)).contains("(scenario_fingerprint differ"));
        // A truncated header: a prefix of another sweep's header is refused, a damaged
        // complete header line too.
        let mut other = header.clone();
        other["header"]["seed"] = json!(8);
        let ol = other.to_string();
        let e = read(&ol.as_bytes()[..ol.len() - 3]);
        println!("{e}");
        assert!(e.contains("ends inside its first line, which is not the start of this sweep's header"), "{e}");
        let e = read(&file(&hl[..hl.len() - 3], &lines));
        assert!(e.starts_with("line 1 (the header) is damaged, not JSON"), "{e}");
        // A record without a checksum (an older format) is refused too.
        let mut bare: Json = serde_json::from_str(&lines[0]).unwrap();
        bare.as_object_mut().unwrap().remove("checksum");
        assert!(read(&file(&hl, &[bare.to_string()])).contains("the record has no checksum"));
    }

    #[test]
    fn the_checksum_covers_any_field_and_ignores_key_order() {
        let r = json!({"index": 1, "parameters": {"a": 0.1}, "status": "ok"});
        let c = record_checksum(&r);
        // FNV-1a 64 of the canonical line, by hand: the canonical form is the compact JSON
        // with sorted keys.
        assert_eq!(canonical(&r), r#"{"index":1,"parameters":{"a":0.1},"status":"ok"}"#);
        assert_eq!(c, fnv1a(br#"{"index":1,"parameters":{"a":0.1},"status":"ok"}"#));
        assert_eq!(fnv1a(b""), "cbf29ce484222325");
        assert_eq!(fnv1a(b"a"), "af63dc4c8601ec8c");
        // A new field (e.g. per-arm values) changes it; the checksum field itself does not.
        let mut r2 = r.clone();
        r2["arms"] = json!([1.0, 2.0]);
        assert_ne!(record_checksum(&r2), c);
        assert_eq!(record_checksum(&with_checksum(r.clone())), c);
        // Parsed from text with another key order: the same checksum.
        let reordered: Json = serde_json::from_str(r#"{"status":"ok","parameters":{"a":0.1},"index":1}"#).unwrap();
        assert_eq!(record_checksum(&reordered), c);
    }

    #[test]
    fn merge_checks_every_record_of_every_shard() {
        let (spec, _, _, lines) = integrity_fixture();
        let header = json!({"format": FORMAT, "seed": 7, "draws": 6, "parameters": spec.parameters.iter().map(|p| json!({"name": p.name, "targets": p.targets, "law": p.law, "relative": p.relative, "why": p.why})).collect::<Vec<_>>()});
        let recs: Vec<Json> = lines.iter().map(|l| serde_json::from_str(l).unwrap()).collect();
        let shard = |j: u64, rs: Vec<Json>| shard_document(&header, (j, 2), rs);
        let good = [shard(0, vec![recs[0].clone(), recs[2].clone(), recs[4].clone()]), shard(1, vec![recs[1].clone(), recs[3].clone(), recs[5].clone()])];
        let (_, merged) = merge(&good).unwrap();
        assert_eq!(merged.len(), 6);
        assert!(merged.iter().all(|r| r.get("checksum").is_none()), "the result has no checksums");
        let mut bad = good.clone();
        bad[1]["results"][1]["presets"]["c"]["metrics"]["overshoot"] = json!(1.673);
        let e = merge(&bad).unwrap_err().message;
        println!("{e}");
        assert!(e.contains("shard file 2 (shard 1/2), result 2: checksum mismatch"), "{e}");
        // A record in the file of the wrong shard.
        let moved = [shard(0, vec![recs[0].clone(), recs[2].clone(), recs[4].clone(), recs[5].clone()]), shard(1, vec![recs[1].clone(), recs[3].clone()])];
        assert!(merge(&moved).unwrap_err().message.contains("draw 5 does not belong to shard 0/2"));
        // A record re-indexed with a recomputed checksum.
        let mut re = recs[3].clone();
        re["index"] = json!(5);
        let forged = [good[0].clone(), shard(1, vec![recs[1].clone(), recs[3].clone(), with_checksum(re)])];
        let e = merge(&forged).unwrap_err().message;
        assert!(e.contains("draw 5's parameters") && e.contains("not what draw 5 of seed 7 gives"), "{e}");
    }
}
