//! Issue #22 item 4 through the binary, in bounded time: every nonsense scenario value gives
//! a clear error naming its TOML key and exit code 2 (bad scenario) within seconds: no
//! panic (exit 101), no abort (a signal), no hang (killed after the timeout). The cases are
//! the reader's own table (`scenario::tests::REFUSED` is private: the same cases are written
//! here as files), plus the run-time ones: the trace memory estimate before a run allocates.

mod common;

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Runs the binary, killing it after `limit`; (exit code or None if killed/signalled, stderr).
fn bounded(args: &[&str], limit: Duration) -> (Option<i32>, String, Duration) {
    let t0 = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_hydroarm"))
        .args(args)
        .env("HYDROARM_FMU_DIR", common::fmu_dir())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err).unwrap();
            return (status.code(), err, t0.elapsed());
        }
        if t0.elapsed() > limit {
            child.kill().unwrap();
            child.wait().unwrap();
            return (None, "killed: it hung".into(), t0.elapsed());
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

const SWEEP_PARAM: &str = "[[sweep.parameters]]\nname = \"x\"\ntargets = [\"plant.contact.mu\"]\n";

#[test]
fn nonsense_values_exit_2_naming_the_key_in_bounded_time() {
    let dir = common::scratch("validation");
    // A short sweep of one law, the law replaced per case (the arrays of `extends` are replaced whole).
    let sweep = |law: &str| format!("[sweep]\nseed = 1\ndraws = 2\nwhy = \"t\"\n{SWEEP_PARAM}law = {law}\nwhy = \"t\"\n");
    let cases: Vec<(&str, String, &str, &str)> = vec![
        // (what, TOML after extends, command, message contains)
        ("uniform over [-1e308, 1e308]", sweep("{ type = \"uniform\", min = -1e308, max = 1e308 }"), "sweep", "sweep.parameters[0] (\"x\").law: invalid law"),
        ("truncated normal over one ulp", sweep("{ type = \"truncated_normal\", mean = 1.0, std = 1.0, min = 1.0, max = 1.0000000000000002 }"), "sweep", "keeps a probability of"),
        ("step = 1e-9", "[experiment]\nstep = 1e-9\n".into(), "run", "experiment.step = 0.000000001"),
        ("step = 1e-7 (5e7 steps: the trace memory)", "[experiment]\nstep = 1e-7\n".into(), "run", "experiment.step = 0.0000001, experiment.stop = 5: the run would record"),
        ("stop = 1e300, step = 1", "[experiment]\nstop = 1e300\nstep = 1.0\n".into(), "run", "experiment.step = 1 s: at most 0.1 s"),
        ("stop = 1e300", "[experiment]\nstop = 1e300\n".into(), "run", "communication steps, more than the limit of 1e8"),
        ("step = 2.5 s", "[experiment]\nstep = 2.5\n".into(), "run", "experiment.step = 2.5 s"),
        ("sweep.draws = 1e12", "[sweep]\ndraws = 1000000000000\n".into(), "sweep", "sweep.draws = 1000000000000"),
        ("bootstrap = 1e12", "[sweep]\nbootstrap = 1000000000000\n".into(), "sweep", "sweep.bootstrap = 1000000000000"),
        ("bootstrap = 0", "[sweep]\nbootstrap = 0\n".into(), "sweep", "sweep.bootstrap = 0"),
        ("max_refinements = 4294967295", "[experiment]\nmax_refinements = 4294967295\n".into(), "run", "experiment.max_refinements = 4294967295"),
        ("max_refinements = 40", "[experiment]\nmax_refinements = 40\n".into(), "run", "experiment.max_refinements = 40"),
        ("itae_position_scale = 0", "[metrics]\nitae_position_scale = 0.0\n".into(), "run", "metrics.itae_position_scale = 0"),
        ("NaN tuning bounds", "[tuning]\nhybrid_pid = [{ name = \"hybrid.force_pid.K_P\", min = nan, max = 20.0 }]\n".into(), "run", "tuning.hybrid_pid[0]"),
        ("posture.gap < 0", "[posture]\ngap = -0.01\n".into(), "run", "posture.gap = -0.01"),
    ];
    for (k, (what, toml, command, expect)) in cases.iter().enumerate() {
        let file = dir.join(format!("case{k}.toml"));
        std::fs::write(&file, format!("extends = \"table2\"\n{toml}")).unwrap();
        let f = file.to_str().unwrap();
        let out = dir.join(format!("case{k}.json"));
        let args: Vec<&str> = match *command {
            "run" => vec!["run", "-s", f, "-p", "hybrid"],
            _ => vec!["sweep", "-s", f, "--no-plots", "--out", out.to_str().unwrap()],
        };
        let (code, err, took) = bounded(&args, Duration::from_secs(30));
        println!("{what}: exit {code:?} in {:.2} s: {}", took.as_secs_f64(), err.trim());
        assert_eq!(code, Some(2), "{what}: {err}");
        assert!(err.contains("bad input") && err.contains(expect), "{what}: {err}");
    }
}
