//! `hydroarm`: Table 2 through the FMUs from one command.
//!
//! Exit codes: 0 ok, 1 input/output error, 2 bad scenario or usage, 3 FMU failure,
//! 4 failed regression check.

use clap::{Parser, Subcommand};
use hydroarm::error::{ErrorKind, HarnessError};
use hydroarm::scenario::Scenario;
use hydroarm::Fmus;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

#[derive(Parser)]
#[command(name = "hydroarm", version, about = "Couples the hydroarm FMUs by a scenario file and reproduces the paper's Table 2 for both controllers", long_about = None)]
#[command(after_help = "Exit codes: 0 ok, 1 input/output error, 2 bad scenario or usage, 3 FMU failure, 4 failed regression check.")]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(clap::Args, Clone)]
struct Common {
    /// Scenario: a built-in name (table2, fixed_base, floating_base, no_gust, stiff_surface) or a TOML file.
    #[arg(long, short, default_value = "table2")]
    scenario: String,
    /// Directory of the .fmu files (built by `cargo xtask package`).
    #[arg(long, default_value = "target/fmu", env = "HYDROARM_FMU_DIR")]
    fmu_dir: PathBuf,
}

#[derive(Subcommand)]
enum Command {
    /// Both controllers of every comparison: the Table 2 text, the JSON report, the logs and plots (the default command).
    Compare {
        #[command(flatten)]
        common: Common,
        /// Where to write the JSON report.
        #[arg(long, default_value = "target/hydroarm/report.json")]
        json: PathBuf,
        /// Directory of the MCAP log and the plots.
        #[arg(long, default_value = "target/hydroarm")]
        out: PathBuf,
        /// Check every metric against this baseline report (exit code 4 on a difference).
        #[arg(long)]
        check_baseline: Option<PathBuf>,
        /// Write the report as the new baseline to this file.
        #[arg(long)]
        write_baseline: Option<PathBuf>,
    },
    /// One scenario with one controller preset: the metrics per arm and the master's events.
    Run {
        #[command(flatten)]
        common: Common,
        /// Controller preset of the scenario (e.g. conventional, hybrid_itae).
        #[arg(long, short)]
        preset: String,
        /// Write every recorded signal to this CSV file.
        #[arg(long)]
        csv: Option<PathBuf>,
        /// Write every start value the run sets (component, variable, value) to this JSON file.
        #[arg(long)]
        starts_json: Option<PathBuf>,
        /// Stream every recorded signal and the 3D scene to this MCAP file (zstd chunks, written as the run goes).
        #[arg(long)]
        mcap: Option<PathBuf>,
    },
    /// ITAE tuning (paper Eq. 7) of the scenario's presets; with --write the gains go into the scenario file.
    Tune {
        /// The scenario file whose [tuning] section is used and whose tuned blocks --write replaces.
        #[arg(long, short, default_value = "scenarios/table2.toml")]
        scenario: PathBuf,
        #[arg(long, default_value = "target/fmu", env = "HYDROARM_FMU_DIR")]
        fmu_dir: PathBuf,
        /// Write the tuned gains into the scenario file.
        #[arg(long)]
        write: bool,
    },
    /// Calibrate the scenario's [calibration] table so that its preset (the conventional
    /// baseline) reproduces the paper's conventional column of Table 2; with --write the values
    /// go into the scenario file between "# BEGIN calibrated" and "# END calibrated".
    Calibrate {
        /// The scenario file whose [calibration] table is used and whose calibrated block --write replaces.
        #[arg(long, short, default_value = "scenarios/paper_calibrated.toml")]
        scenario: PathBuf,
        #[arg(long, default_value = "target/fmu", env = "HYDROARM_FMU_DIR")]
        fmu_dir: PathBuf,
        /// Write the calibrated values into the scenario file.
        #[arg(long)]
        write: bool,
        /// Worker threads (0: one per core); the result does not depend on it.
        #[arg(long, default_value_t = 0)]
        threads: usize,
        /// Stage-1 design points (default: the table's samples).
        #[arg(long)]
        samples: Option<usize>,
        /// Nelder-Mead restarts (default: the table's restarts).
        #[arg(long)]
        restarts: Option<usize>,
        /// Nelder-Mead iterations per restart (default: the table's iterations).
        #[arg(long)]
        iterations: Option<u64>,
    },
    /// Monte Carlo sweep of the scenario's [sweep] table: both controllers on every draw, the
    /// distributions, win fractions and worst draws (JSON, PNG); sharded and resumable.
    Sweep {
        #[command(flatten)]
        common: Common,
        /// Number of draws (default: the scenario's sweep.draws).
        #[arg(long)]
        draws: Option<u64>,
        /// Seed (default: the scenario's sweep.seed).
        #[arg(long)]
        seed: Option<u64>,
        /// Worker threads (0: one per core); the results do not depend on it.
        #[arg(long, default_value_t = 0)]
        threads: usize,
        /// Run shard j of k (the draws i with i mod k = j) and write a shard file for sweep-merge.
        #[arg(long, value_parser = hydroarm::sweep::parse_shard)]
        shard: Option<(u64, u64)>,
        /// Output file (default target/hydroarm/sweep/<scenario>.json, or .shard-j-of-k.json); <out>.partial is the checkpoint.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Directory of the figures (default target/hydroarm/sweep/<scenario>/).
        #[arg(long)]
        plots: Option<PathBuf>,
        /// No figures.
        #[arg(long)]
        no_plots: bool,
        /// Rerun one draw and print its parameters and metrics.
        #[arg(long)]
        draw: Option<u64>,
    },
    /// Merge the shard files of one sweep into its result (the same bytes as an unsharded run).
    SweepMerge {
        /// Shard files written by `hydroarm sweep --shard j/k`.
        #[arg(required = true)]
        shards: Vec<PathBuf>,
        #[arg(long, default_value = "target/hydroarm/sweep/merged.json")]
        out: PathBuf,
        /// Directory of the figures (none if not given).
        #[arg(long)]
        plots: Option<PathBuf>,
    },
    /// Write the coupled scenario as an SSP 1.0 archive (SystemStructure.ssd, FMUs under resources/).
    ExportSsp {
        #[command(flatten)]
        common: Common,
        /// Controller preset whose start values go into the archive (instead of a comparison).
        #[arg(long, short)]
        preset: Option<String>,
        /// Comparison whose two presets go into the archive as one parameter set (they may
        /// differ only in `mode`); default: the scenario's first comparison.
        #[arg(long)]
        comparison: Option<String>,
        /// With a comparison: the `mode` written into the archive.
        #[arg(long, default_value = "conventional", value_parser = ["conventional", "hybrid"])]
        controller: String,
        #[arg(long, default_value = "target/hydroarm/table2.ssp")]
        out: PathBuf,
    },
}

fn main() -> ExitCode {
    // SAFETY: restores the default disposition of SIGPIPE before any thread is started.
    #[cfg(unix)]
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = Cli::parse();
    let command = cli.command.unwrap_or(Command::Compare {
        common: Common { scenario: "table2".into(), fmu_dir: std::env::var_os("HYDROARM_FMU_DIR").map_or_else(|| "target/fmu".into(), PathBuf::from) },
        json: "target/hydroarm/report.json".into(),
        out: "target/hydroarm".into(),
        check_baseline: None,
        write_baseline: None,
    });
    match dispatch(command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            let what = match e.kind {
                ErrorKind::Scenario => "bad scenario",
                ErrorKind::Fmu => "FMU failure",
                ErrorKind::Regression => "regression check failed",
                ErrorKind::Io => "input/output error",
            };
            eprintln!("hydroarm: {what}: {e}");
            ExitCode::from(e.kind.exit_code())
        }
    }
}

fn scenario(name: &str) -> Result<Scenario, HarnessError> {
    Scenario::named_or_file(name).map_err(HarnessError::scenario)
}

fn write(path: &Path, text: &str) -> Result<(), HarnessError> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| HarnessError::io(format!("cannot create {}: {e}", dir.display())))?;
    }
    std::fs::write(path, text).map_err(|e| HarnessError::io(format!("cannot write {}: {e}", path.display())))
}

fn dispatch(command: Command) -> Result<(), HarnessError> {
    match command {
        Command::Compare { common, json, out, check_baseline, write_baseline } => {
            let wall = Instant::now();
            let s = scenario(&common.scenario)?;
            let fmus = Fmus::open(&s, &common.fmu_dir)?;
            let bar = indicatif::ProgressBar::new_spinner().with_message(format!("running {} presets of scenario {}", s.presets.len(), s.name));
            bar.enable_steady_tick(std::time::Duration::from_millis(100));
            let (report, runs) = hydroarm::compare(&s, &fmus)?;
            bar.finish_and_clear();
            print!("{}", report.text());
            write(&json, &report.json())?;
            println!("\nJSON report: {}", json.display());
            hydroarm::outputs::write_outputs(&s, &fmus, &report, &runs, &out)?;
            if let Some(path) = write_baseline {
                write(&path, &report.json())?;
                println!("baseline written: {}", path.display());
            }
            if let Some(path) = check_baseline {
                let text = std::fs::read_to_string(&path).map_err(|e| HarnessError::io(format!("cannot read the baseline {}: {e}", path.display())))?;
                let (n, worst) = hydroarm::report::check_baseline(&report, &text)?;
                println!("regression check: {n} metrics within the tolerance of {} (largest relative deviation {worst:.1e})", path.display());
            }
            println!("wall time {:.2} s", wall.elapsed().as_secs_f64());
            Ok(())
        }
        Command::Run { common, preset, csv, starts_json, mcap } => {
            let s = scenario(&common.scenario)?;
            let fmus = Fmus::open(&s, &common.fmu_dir)?;
            if let Some(path) = starts_json {
                let plan = hydroarm::plan(&s, &fmus, &preset, &[])?;
                let list: Vec<serde_json::Value> = plan
                    .start_values()
                    .into_iter()
                    .map(|(c, n, v)| {
                        let value = match v {
                            hydroarm::scenario::ParamValue::Float(x) => serde_json::json!(x),
                            hydroarm::scenario::ParamValue::Int(i) => serde_json::json!(i),
                            hydroarm::scenario::ParamValue::Bool(b) => serde_json::json!(b),
                            hydroarm::scenario::ParamValue::Str(t) => serde_json::json!(t),
                        };
                        serde_json::json!({"component": c, "name": n, "value": value})
                    })
                    .collect();
                let doc = serde_json::json!({"start": s.experiment.start, "stop": s.experiment.stop, "step": s.experiment.step, "values": list});
                write(&path, &serde_json::to_string_pretty(&doc).unwrap())?;
                println!("start values: {}", path.display());
            }
            // Streaming: the metrics are computed as the run goes and the logs written as it
            // goes, so memory does not grow with the simulated time.
            let mut metrics = hydroarm::MetricsRecorder::new(&s, &fmus, &preset, &[])?;
            let mut csv_rec = csv.as_deref().map(hydroarm::CsvRecorder::create).transpose()?;
            let mut mcap_rec = match &mcap {
                Some(path) => {
                    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
                        std::fs::create_dir_all(dir).map_err(|e| HarnessError::io(format!("cannot create {}: {e}", dir.display())))?;
                    }
                    let scene = hydroarm::outputs::scene(&s, &fmus)?;
                    Some(hydroarm_trace::McapRecorder::create(path, &preset, Some(scene)).map_err(HarnessError::io)?)
                }
                None => None,
            };
            let wall = Instant::now();
            let mut plan = hydroarm::plan(&s, &fmus, &preset, &[])?;
            let n_signals = plan.signal_names().len();
            let run = {
                let mut sinks: Vec<&mut dyn hydroarm_trace::Recorder> = vec![&mut metrics];
                if let Some(c) = csv_rec.as_mut() {
                    sinks.push(c);
                }
                if let Some(m) = mcap_rec.as_mut() {
                    sinks.push(m);
                }
                plan.run_with(&mut hydroarm_trace::Tee(sinks))?
            };
            let elapsed = wall.elapsed().as_secs_f64();
            let arms = metrics.metrics();
            println!("scenario {}, preset {preset}: {} communication points, {n_signals} signals, {elapsed:.3} s wall", s.name, metrics.points());
            for (arm, m) in s.metrics.arms.iter().zip(&arms) {
                println!("{arm}:");
                for key in ["first_contact", "settling_time", "force_error", "overshoot", "trajectory_error", "disturbance_response", "itae_force", "itae_position"] {
                    let v = match m.get(key) {
                        hydroarm::metrics::Metric::Value { value } => format!("{value:.6}"),
                        hydroarm::metrics::Metric::Unavailable { reason, .. } => format!("n/a ({reason})"),
                    };
                    println!("  {key:<22} {v}");
                }
            }
            for r in &run.retries {
                println!("retried: {} at t = {} s in {} sub-steps ({})", r.component, r.time, r.substeps, r.message);
            }
            for l in &run.log {
                println!("log t = {} s [{} {} status {}] {}", l.time, l.record.instance, l.record.category, l.record.status, l.record.message);
            }
            if let (Some(c), Some(path)) = (csv_rec, &csv) {
                c.finish()?;
                println!("CSV: {}", path.display());
            }
            if let (Some(m), Some(path)) = (mcap_rec, &mcap) {
                m.finish().map_err(HarnessError::io)?;
                println!("MCAP log: {} (topics /{preset}/plant, /{preset}/controller, /{preset}/scene)", path.display());
            }
            Ok(())
        }
        Command::Tune { scenario: path, fmu_dir, write: write_back } => {
            let s = Scenario::load(&path).map_err(HarnessError::scenario)?;
            let fmus = Fmus::open(&s, &fmu_dir)?;
            let t = s.tuning.clone().ok_or_else(|| HarnessError::scenario("the scenario has no [tuning] section"))?;
            let command = format!("hydroarm tune --scenario {} --write", path.display());
            let mut text = std::fs::read_to_string(&path).map_err(|e| HarnessError::io(format!("cannot read {}: {e}", path.display())))?;
            let wanted = hydroarm::tune::presets_with_blocks(&text);
            if wanted.is_empty() {
                return Err(HarnessError::scenario(format!("{} has no \"# BEGIN tuned <preset>\" block (presets: {})", path.display(), hydroarm::tune::PRESETS.join(", "))));
            }
            println!("tuning {} (the presets with a tuned block in {})", wanted.join(", "), path.display());
            let wall = Instant::now();
            let mut results = Vec::new();
            // (a) the paper's protocol: the hybrid's PIDs on top of the documented impedance.
            if wanted.contains(&"hybrid_itae") {
                results.push(("hybrid_itae", hydroarm::tune::tune(&s, &fmus, "hybrid", &[], &t.hybrid_pid, "hybrid_itae (PID)")?));
            }
            // (b) equal effort: the conventional impedance by the same budget, then the PIDs on
            // top (of the scenario's conventional_itae gains when that preset is not tuned here).
            let mut imp = hydroarm::tune::preset_values(&s, &fmus, "conventional_itae", &t.impedance)?;
            if wanted.contains(&"conventional_itae") {
                let b1 = hydroarm::tune::tune(&s, &fmus, "conventional", &[], &t.impedance, "conventional_itae")?;
                imp = b1.gains.clone();
                results.push(("conventional_itae", b1));
            }
            if wanted.contains(&"hybrid_equal_effort") {
                let base: Vec<_> = imp.iter().map(|(n, g)| ("controller".to_string(), n.clone(), hydroarm::scenario::ParamValue::Float(*g))).collect();
                let mut b2 = hydroarm::tune::tune(&s, &fmus, "hybrid", &base, &t.hybrid_pid, "hybrid_equal_effort")?;
                b2.gains = imp.into_iter().chain(b2.gains).collect();
                results.push(("hybrid_equal_effort", b2));
            }
            for (name, r) in &results {
                println!("{name}: ITAE {:.6} -> {:.6} in {} runs", r.start_cost, r.cost, r.evaluations);
                for (g, v) in &r.gains {
                    println!("  {g} = {v}");
                }
                let mut tuned = r.clone();
                tuned.preset = name.to_string();
                text = hydroarm::tune::write_into(&text, &tuned, &command)?;
            }
            println!("tuning wall time {:.1} s on {} threads", wall.elapsed().as_secs_f64(), rayon::current_num_threads());
            if write_back {
                Scenario::from_toml(&text).map_err(|e| HarnessError::scenario(format!("the rewritten scenario does not parse: {e}")))?;
                write(&path, &text)?;
                println!("written into {}", path.display());
            }
            Ok(())
        }
        Command::Calibrate { scenario: path, fmu_dir, write: write_back, threads, samples, restarts, iterations } => {
            Scenario::load(&path).map_err(HarnessError::scenario)?;
            let text = std::fs::read_to_string(&path).map_err(|e| HarnessError::io(format!("cannot read {}: {e}", path.display())))?;
            // Start from the file without its calibrated block: the recorded command then
            // reproduces the block.
            let s = Scenario::from_toml(&hydroarm::calibrate::without_block(&text)).map_err(|e| HarnessError::scenario(format!("{}: {e}", path.display())))?;
            let spec = s.calibration.clone().ok_or_else(|| HarnessError::scenario(format!("{} has no [calibration] table", path.display())))?;
            let fmus = Fmus::open(&s, &fmu_dir)?;
            let mut command = format!("hydroarm calibrate --scenario {}", path.display());
            for (flag, v) in [("--samples", samples.map(|x| x.to_string())), ("--restarts", restarts.map(|x| x.to_string())), ("--iterations", iterations.map(|x| x.to_string()))] {
                if let Some(v) = v {
                    command += &format!(" {flag} {v}");
                }
            }
            command += " --write";
            let wall = Instant::now();
            let opts = hydroarm::calibrate::Options { threads, samples, restarts, iterations, quiet: false };
            println!("calibrating {} free quantities of {} so that preset {} matches the paper's conventional column", spec.parameters.len(), path.display(), spec.preset);
            let r = hydroarm::calibrate::calibrate(&s, &fmus, &opts)?;
            println!("objective sum ln(ours/paper)^2: {:.6} -> {:.6} in {} runs ({:.1} s wall)", r.start_objective, r.objective, r.evaluations, wall.elapsed().as_secs_f64());
            for ((name, x), (_, x0)) in r.values.iter().zip(&r.start_values) {
                println!("  {name:<32} {x:>14.6} (start {x0})");
            }
            println!("{:<22} {:>10} {:>8} {:>8}", "metric", "ours", "paper", "ratio");
            for (k, ours, paper) in &r.metrics {
                match ours {
                    Some(v) => println!("{k:<22} {v:>10.4} {paper:>8} {:>8.3}", v / paper),
                    None => println!("{k:<22} {:>10} {paper:>8}", "n/a"),
                }
            }
            if write_back {
                let new = hydroarm::calibrate::write_into(&text, &spec, &r, &command)?;
                let s2 = Scenario::from_toml(&new).map_err(|e| HarnessError::scenario(format!("the rewritten scenario does not parse: {e}")))?;
                let expected: Vec<(String, f64)> = spec.parameters.iter().zip(&r.values).flat_map(|(p, (_, x))| p.targets().map(move |t| (t.clone(), *x))).collect();
                for ((t, seen), (_, x)) in hydroarm::calibrate::values_in(&s2, &spec).into_iter().zip(expected) {
                    if seen != Some(x) {
                        return Err(HarnessError::scenario(format!("after writing, preset {} sees {t} = {seen:?}, not the calibrated {x}: something in the file shadows it", spec.preset)));
                    }
                }
                write(&path, &new)?;
                println!("written into {}", path.display());
            }
            Ok(())
        }
        Command::Sweep { common, draws, seed, threads, shard, out, plots, no_plots, draw } => {
            let s = scenario(&common.scenario)?;
            let fmus = Fmus::open(&s, &common.fmu_dir)?;
            hydroarm::sweep::command(&s, &fmus, &hydroarm::sweep::Options { draws, seed, threads, shard, out, plots, no_plots, draw })
        }
        Command::SweepMerge { shards, out, plots } => hydroarm::sweep::merge_command(&shards, &out, plots.as_deref()),
        Command::ExportSsp { common, preset, comparison, controller, out } => {
            let mut s = scenario(&common.scenario)?;
            let fmus = Fmus::open(&s, &common.fmu_dir)?;
            let preset = match preset {
                Some(p) => p,
                None => hydroarm::outputs::comparison_preset(&mut s, comparison.as_deref(), &controller)?,
            };
            hydroarm::outputs::export_ssp(&s, &fmus, &common.fmu_dir, &preset, &out)?;
            println!("SSP archive: {}", out.display());
            Ok(())
        }
    }
}
