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
        /// Skip the ablation study (docs/ablation.md) after Table 2.
        #[arg(long)]
        no_ablation: bool,
        /// Held-out draws of the ablation study (default: the scenario's ablation.main_draws).
        #[arg(long)]
        ablation_draws: Option<u64>,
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
    /// The ablation study (docs/ablation.md): tune the ladder C1-C5 on the training draws, or
    /// run the held-out study.
    Ablation {
        #[command(subcommand)]
        command: AblationCommand,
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

#[derive(Subcommand)]
enum AblationCommand {
    /// Tune every tuned rung (C1-C5) on the training draws with the same budget, bounds and
    /// cost; with --write the gains go into the scenario file's "# BEGIN tuned C<k>" blocks.
    Tune {
        #[arg(long, short, default_value = "scenarios/table2.toml")]
        scenario: PathBuf,
        #[arg(long, default_value = "target/fmu", env = "HYDROARM_FMU_DIR")]
        fmu_dir: PathBuf,
        /// Tune only these rungs (default: every tuned rung).
        #[arg(long, value_delimiter = ',')]
        rungs: Vec<String>,
        /// Write the tuned gains into the scenario file.
        #[arg(long)]
        write: bool,
    },
    /// The held-out study: every rung on the held-out draws, the verdicts, the forest plots,
    /// the JSON; optionally the generated block of docs/ablation.md.
    Study {
        #[command(flatten)]
        common: Common,
        /// Held-out draws (default: the scenario's ablation.heldout.draws).
        #[arg(long)]
        draws: Option<u64>,
        #[arg(long, default_value = "target/hydroarm/ablation.json")]
        json: PathBuf,
        /// Directory of the forest plots.
        #[arg(long, default_value = "target/hydroarm/plots/ablation")]
        plots: PathBuf,
        /// Rewrite the block between "<!-- BEGIN generated: ablation-study -->" and its END line in this Markdown file.
        #[arg(long)]
        markdown: Option<PathBuf>,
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
        no_ablation: false,
        ablation_draws: None,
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
        Command::Compare { common, json, out, check_baseline, write_baseline, no_ablation, ablation_draws } => {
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
            if !no_ablation {
                compare_ablation(&s, &fmus, &report.json(), &json, &out, ablation_draws)?;
            }
            println!("wall time {:.2} s", wall.elapsed().as_secs_f64());
            Ok(())
        }
        Command::Run { common, preset, csv, starts_json } => {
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
            let wall = Instant::now();
            let run = hydroarm::run_preset(&s, &fmus, &preset, &[])?;
            let elapsed = wall.elapsed().as_secs_f64();
            let arms = hydroarm::evaluate(&s, &fmus, &run.trace, &preset, &[])?;
            println!("scenario {}, preset {preset}: {} communication points, {} signals, {elapsed:.3} s wall", s.name, run.trace.len(), run.trace.signals.len());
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
            if let Some(path) = csv {
                let mut text = String::from("time");
                for sig in &run.trace.signals {
                    text += &format!(",{}", sig.name);
                }
                text.push('\n');
                for (t, row) in run.trace.time.iter().zip(&run.trace.rows) {
                    text += &format!("{t}");
                    for v in row {
                        text += &format!(",{v}");
                    }
                    text.push('\n');
                }
                write(&path, &text)?;
                println!("CSV: {}", path.display());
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
        Command::Sweep { common, draws, seed, threads, shard, out, plots, no_plots, draw } => {
            let s = scenario(&common.scenario)?;
            let fmus = Fmus::open(&s, &common.fmu_dir)?;
            hydroarm::sweep::command(&s, &fmus, &hydroarm::sweep::Options { draws, seed, threads, shard, out, plots, no_plots, draw })
        }
        Command::Ablation { command } => ablation_command(command),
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

/// `hydroarm ablation tune`.
fn ablation_tune(path: &Path, fmu_dir: &Path, only: &[String], write_back: bool) -> Result<(), HarnessError> {
    use rayon::prelude::*;
    let s = Scenario::load(path).map_err(HarnessError::scenario)?;
    let fmus = Fmus::open(&s, fmu_dir)?;
    let (study, spec) = hydroarm::ablation::study_scenario(&s)?;
    hydroarm::ablation::check(&s, &spec)?;
    let rungs: Vec<String> = spec.rungs.iter().filter(|r| r.tuned && (only.is_empty() || only.contains(&r.preset))).map(|r| r.preset.clone()).collect();
    for o in only {
        if !spec.rungs.iter().any(|r| r.tuned && &r.preset == o) {
            return Err(HarnessError::scenario(format!("--rungs: {o} is not a tuned rung of the ablation")));
        }
    }
    let training = hydroarm::ablation::draw_set(&study, &fmus, &spec.training, spec.training.draws)?;
    let per_rung = (1 + spec.restarts * spec.evaluations) as u64 * spec.training.draws;
    println!(
        "tuning {} on {} training draws (seed {}): {} restarts x {} evaluations + 1 per rung, {per_rung} runs per rung",
        rungs.join(", "),
        spec.training.draws,
        spec.training.seed,
        spec.restarts,
        spec.evaluations
    );
    let bar = indicatif::ProgressBar::new(per_rung * rungs.len() as u64);
    bar.set_style(indicatif::ProgressStyle::with_template("[{bar:30}] {pos}/{len} runs {elapsed_precise} (eta {eta})").unwrap().progress_chars("=> "));
    let wall = Instant::now();
    let tuned: Vec<hydroarm::ablation::TunedRung> = rungs.par_iter().map(|p| hydroarm::ablation::tune_rung(&study, &fmus, &spec, &training, p, &bar)).collect::<Result<_, _>>()?;
    bar.finish_and_clear();
    let command = format!("hydroarm ablation tune --scenario {} --write", path.display());
    let mut text = std::fs::read_to_string(path).map_err(|e| HarnessError::io(format!("cannot read {}: {e}", path.display())))?;
    for t in &tuned {
        println!("{}: cost {:.6} -> {:.6} in {} evaluations ({} runs)", t.preset, t.start_cost, t.cost, t.evaluations, t.runs);
        for (g, v) in &t.gains {
            println!("  {g} = {v}");
        }
        for (g, side, physical) in &t.on_bounds {
            match physical {
                Some(why) => println!("  on its {side} bound: {g} (a physical bound: {why})"),
                None => println!("  ON ITS {side} BOUND: {g} (not a physical bound: widen it and tune again)"),
            }
        }
        text = hydroarm::ablation::write_block(&text, t, &command)?;
    }
    println!("tuning wall time {:.1} s on {} threads", wall.elapsed().as_secs_f64(), rayon::current_num_threads());
    if write_back {
        Scenario::from_toml(&text).map_err(|e| HarnessError::scenario(format!("the rewritten scenario does not parse: {e}")))?;
        write(path, &text)?;
        println!("written into {}", path.display());
    }
    Ok(())
}

fn ablation_command(command: AblationCommand) -> Result<(), HarnessError> {
    match command {
        AblationCommand::Tune { scenario, fmu_dir, rungs, write } => ablation_tune(&scenario, &fmu_dir, &rungs, write),
        AblationCommand::Study { common, draws, json, plots, markdown } => {
            let s = scenario(&common.scenario)?;
            let fmus = Fmus::open(&s, &common.fmu_dir)?;
            let n = match draws {
                Some(n) => n,
                None => s.ablation.as_ref().map_or(0, |a| a.heldout.draws),
            };
            let wall = Instant::now();
            let r = ablation_run(&s, &fmus, n)?;
            print!("{}", r.text());
            write(&json, &serde_json::to_string_pretty(&r.json()).expect("JSON"))?;
            println!("\nablation JSON: {}", json.display());
            let files = r.plots(&plots)?;
            println!("forest plots: {} files in {}", files.len(), plots.display());
            if let Some(md) = markdown {
                let text = std::fs::read_to_string(&md).map_err(|e| HarnessError::io(format!("cannot read {}: {e}", md.display())))?;
                let command = format!("hydroarm ablation study --draws {n} --markdown {}", md.display());
                write(&md, &hydroarm::ablation::replace_generated(&text, &r.markdown(&command))?)?;
                println!("generated block written into {}", md.display());
            }
            println!("ablation wall time {:.2} s on {} threads", wall.elapsed().as_secs_f64(), rayon::current_num_threads());
            Ok(())
        }
    }
}

/// The ablation study on `draws` held-out draws with a progress bar.
fn ablation_run(s: &Scenario, fmus: &Fmus, draws: u64) -> Result<hydroarm::ablation::StudyResult, HarnessError> {
    let bar = indicatif::ProgressBar::new(0);
    bar.set_style(indicatif::ProgressStyle::with_template("ablation [{bar:30}] {pos}/{len} runs {elapsed_precise} (eta {eta})").unwrap().progress_chars("=> "));
    let r = hydroarm::ablation::study(s, fmus, draws, &bar);
    bar.finish_and_clear();
    r
}

/// The ablation part of `hydroarm compare`: the study on the scenario's `main_draws`
/// held-out draws (when the scenario's `[ablation].scenario` names it), its text, the
/// `ablation` key of the JSON report and the forest plots under `<out>/plots/ablation`.
fn compare_ablation(s: &Scenario, fmus: &Fmus, report_json: &str, json: &Path, out: &Path, draws: Option<u64>) -> Result<(), HarnessError> {
    let Some(spec) = s.ablation.as_ref().filter(|a| a.scenario == s.name) else { return Ok(()) };
    let r = ablation_run(s, fmus, draws.unwrap_or(spec.main_draws))?;
    print!("{}", r.text());
    let mut doc: serde_json::Value = serde_json::from_str(report_json).expect("the report is JSON");
    doc["ablation"] = r.json();
    write(json, &serde_json::to_string_pretty(&doc).expect("JSON"))?;
    let dir = out.join("plots").join("ablation");
    let files = r.plots(&dir)?;
    println!("ablation forest plots: {} files in {}", files.len(), dir.display());
    Ok(())
}
