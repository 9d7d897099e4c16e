//! `hydroarm sweep` and `sweep-merge` through the binary on the packaged FMUs: a seed
//! reproduces a sweep bit for bit whatever the thread count, shards merge into the same
//! bytes as the unsharded run, a killed and resumed sweep equals an uninterrupted one, and a
//! draw whose FMU refuses a parameter or whose step fails is reported with its parameters.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

/// A short scenario with a few laws (see the file).
const SMALL: &str = include_str!("sweep_small.toml");

fn hydroarm(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_hydroarm")).args(args).env("HYDROARM_FMU_DIR", common::fmu_dir()).output().unwrap();
    let (o, e) = (String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned());
    println!("hydroarm {args:?} -> {:?}\n{o}{e}", out.status.code());
    (out.status.code().unwrap_or(-1), o, e)
}

fn scenario(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn sweep(s: &Path, out: &Path, extra: &[&str]) -> String {
    let mut args = vec!["sweep", "-s", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "--no-plots"];
    args.extend_from_slice(extra);
    let (code, stdout, _) = hydroarm(&args);
    assert_eq!(code, 0);
    stdout
}

fn json(p: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

#[test]
fn seed_threads_and_shards_give_the_same_bytes() {
    let dir = common::scratch("sweep-same");
    let s = scenario(&dir, "small.toml", SMALL);
    let one = dir.join("t1.json");
    let two = dir.join("t2.json");
    sweep(&s, &one, &["--threads", "1"]);
    sweep(&s, &two, &["--threads", "2"]);
    let (a, b) = (std::fs::read(&one).unwrap(), std::fs::read(&two).unwrap());
    assert!(a == b, "1 and 2 threads differ");
    let doc = json(&one);
    assert_eq!(doc["summary"]["ok"], 6, "{:#}", doc["failed"]);
    // Each draw's parameters are its own: the plant's drag and the controller's model differ
    // between draws, and every ok draw has the metrics of both presets.
    let results = doc["results"].as_array().unwrap();
    let cd: Vec<f64> = results.iter().map(|r| r["parameters"]["C_d factor"].as_f64().unwrap()).collect();
    println!("C_d factors {cd:?}");
    assert!(cd.windows(2).all(|w| w[0] != w[1]));
    for r in results {
        for p in ["conventional", "hybrid_itae"] {
            assert!(r["presets"][p]["metrics"]["force_error"].as_f64().unwrap() > 0.0, "{r}");
        }
    }
    // The drawn values reach the runs: draws with different parameters give different metrics.
    let fe: Vec<f64> = results.iter().map(|r| r["presets"]["conventional"]["metrics"]["force_error"].as_f64().unwrap()).collect();
    println!("conventional force errors {fe:?}");
    assert!(fe.windows(2).all(|w| w[0] != w[1]));
    // Another seed, other draws.
    let other = dir.join("seed8.json");
    sweep(&s, &other, &["--seed", "8"]);
    assert_ne!(json(&other)["results"][0]["parameters"], doc["results"][0]["parameters"]);
    // Three shards (1 and 2 threads mixed) merged: the same bytes as the unsharded run.
    let mut shards = Vec::new();
    for j in 0..3 {
        let f = dir.join(format!("shard{j}.json"));
        sweep(&s, &f, &["--shard", &format!("{j}/3"), "--threads", if j == 1 { "2" } else { "1" }]);
        let d = json(&f);
        let idx: Vec<u64> = d["results"].as_array().unwrap().iter().map(|r| r["index"].as_u64().unwrap()).collect();
        assert_eq!(idx, vec![j, j + 3], "shard {j}/3 runs the draws i mod 3 = {j}");
        shards.push(f);
    }
    let merged = dir.join("merged.json");
    let mut args = vec!["sweep-merge", "--out", merged.to_str().unwrap()];
    args.extend(shards.iter().map(|p| p.to_str().unwrap()));
    assert_eq!(hydroarm(&args).0, 0);
    assert!(std::fs::read(&merged).unwrap() == a, "merged shards differ from the unsharded run");
    // A missing shard is an error naming the missing draws; so is a shard of another sweep.
    let (code, _, err) = hydroarm(&["sweep-merge", "--out", merged.to_str().unwrap(), shards[0].to_str().unwrap(), shards[1].to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(err.contains("2 of 6 draws are missing (first: 2, 5)"), "{err}");
    let foreign = dir.join("foreign.json");
    sweep(&s, &foreign, &["--shard", "2/3", "--seed", "8"]);
    let (code, _, err) = hydroarm(&["sweep-merge", "--out", merged.to_str().unwrap(), shards[0].to_str().unwrap(), shards[1].to_str().unwrap(), foreign.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(err.contains("belongs to another sweep"), "{err}");
    // Rerunning one draw gives the same metrics as in the sweep.
    let (code, out, _) = hydroarm(&["sweep", "-s", s.to_str().unwrap(), "--draw", "4"]);
    assert_eq!(code, 0);
    let again: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(again, doc["results"][4]);
}

#[test]
fn a_killed_sweep_resumes_to_the_uninterrupted_result() {
    let dir = common::scratch("sweep-resume");
    let text = SMALL.replace("draws = 6", "draws = 10");
    let s = scenario(&dir, "small.toml", &text);
    let whole = dir.join("whole.json");
    sweep(&s, &whole, &["--threads", "2"]);
    let out = dir.join("resumed.json");
    let checkpoint = dir.join("resumed.json.partial");
    let mut child = Command::new(env!("CARGO_BIN_EXE_hydroarm"))
        .args(["sweep", "-s", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "--no-plots", "--threads", "1"])
        .env("HYDROARM_FMU_DIR", common::fmu_dir())
        .spawn()
        .unwrap();
    // Kill it (SIGKILL) once three draws are in the checkpoint (header + 3 lines).
    loop {
        let lines = std::fs::read_to_string(&checkpoint).map(|t| t.lines().count()).unwrap_or(0);
        if lines >= 4 {
            break;
        }
        assert!(child.try_wait().unwrap().is_none(), "the sweep ended before it could be killed");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(!out.exists(), "a killed sweep writes no result");
    // A line cut short by the kill is dropped on resume.
    let mut f = std::fs::OpenOptions::new().append(true).open(&checkpoint).unwrap();
    std::io::Write::write_all(&mut f, b"{\"index\": 9, \"parame").unwrap();
    drop(f);
    let done = std::fs::read_to_string(&checkpoint).unwrap().lines().count() - 2;
    println!("{done} draws in the checkpoint when killed");
    let stdout = sweep(&s, &out, &["--threads", "2"]);
    assert!(stdout.contains(&format!("ran {} draws", 10 - done)) && stdout.contains(&format!("{done} resumed from the checkpoint")), "{stdout}");
    assert!(std::fs::read(&out).unwrap() == std::fs::read(&whole).unwrap(), "the resumed sweep differs from the uninterrupted one");
    assert!(!checkpoint.exists(), "the checkpoint is removed once the result is written");
    // A checkpoint of another sweep is refused rather than mixed in.
    std::fs::write(&checkpoint, "{\"header\": 1}\n").unwrap();
    let (code, _, err) = hydroarm(&["sweep", "-s", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "--no-plots"]);
    assert_eq!(code, 1);
    assert!(err.contains("checkpoint of another sweep"), "{err}");
}

#[test]
fn failed_draws_are_reported_with_their_parameters_and_the_sweep_goes_on() {
    // solver.max_steps drawn in 0..=4: the plant refuses 0 (its minimum is 1); with 1
    // internal step per communication step its first step (from a 1 us initial step) is
    // discarded even in 16 sub-steps; from 3 on the master's retries succeed; 2 is
    // borderline (either, but a failure is then that discard).
    let text = SMALL.replace("draws = 6", "draws = 12")
        + "[[sweep.parameters]]\nname = \"max steps\"\ntargets = [\"plant.solver.max_steps\"]\nlaw = { type = \"integer_uniform\", min = 0, max = 4 }\nwhy = \"test\"\n";
    let dir = common::scratch("sweep-failed");
    let s = scenario(&dir, "failing.toml", &text);
    let out = dir.join("failing.json");
    let stdout = sweep(&s, &out, &[]);
    let doc = json(&out);
    let mut seen = [0usize; 3];
    for r in doc["results"].as_array().unwrap() {
        let n = r["parameters"]["max steps"].as_i64().unwrap();
        let msg = r["message"].as_str().unwrap_or("");
        match n {
            0 => {
                seen[0] += 1;
                assert_eq!(r["status"], "failed", "{r}");
                assert!(msg.contains("solver.max_steps = 0 rejected") && msg.contains("DualArmDynamics.fmu"), "{r}");
            }
            1 | 2 if r["status"] != "ok" || n == 1 => {
                seen[1] += 1;
                assert_eq!(r["status"], "failed", "{r}");
                assert!(msg.contains(&format!("too many steps ({n})")) && msg.contains("still discarded with 16 sub-steps"), "{r}");
                assert_eq!(r["exit_code"], 5, "a discard the retries cannot recover is a run failure");
            }
            _ => {
                seen[2] += 1;
                assert_eq!(r["status"], "ok", "{r}");
                assert!(r["presets"]["conventional"]["retried_steps"].as_u64().unwrap() > 0, "{r}");
            }
        }
        // Every failed draw keeps the parameters to rerun it with.
        assert!(r["parameters"]["C_d factor"].as_f64().is_some() && r["parameters"]["friction"].as_f64().is_some());
    }
    println!("refused / discarded / ok: {seen:?}");
    assert!(seen.iter().all(|&k| k > 0), "the seed must draw every case: {seen:?}");
    assert_eq!(doc["summary"]["failed"].as_u64().unwrap() as usize, seen[0] + seen[1]);
    assert_eq!(doc["failed"].as_array().unwrap().len(), seen[0] + seen[1]);
    let m = &doc["summary"]["comparisons"][0]["metrics"][1];
    assert_eq!(m["compared"].as_u64().unwrap() as usize, seen[2], "the statistics are over the ok draws");
    assert!(stdout.contains("failed draw"), "{stdout}");
}

#[test]
fn bad_sweep_tables_are_scenario_errors() {
    let dir = common::scratch("sweep-bad");
    for (from, to, expect) in [
        ("targets = [\"plant.contact.mu\"]", "targets = [\"plant.contact.nope\"]", "contact.nope"),
        ("min = 0.1, max = 0.5", "min = 0.5, max = 0.1", "invalid law"),
        ("targets = [\"plant.contact.mu\"]", "targets = [\"plant.arm_left.tip.F_n\"]", "plant.arm_left.tip.F_n is not a parameter or input"),
        ("why = \"test\"\n[[sweep.parameters]]\nname = \"friction\"", "why = \"test\"\n[[sweep.parameters]]\nname = \"C_d factor\"", "the name is used twice"),
    ] {
        assert!(SMALL.contains(from), "{from}");
        let s = scenario(&dir, "bad.toml", &SMALL.replacen(from, to, 1));
        let (code, _, err) = hydroarm(&["sweep", "-s", s.to_str().unwrap(), "--no-plots", "--out", dir.join("x.json").to_str().unwrap()]);
        assert_eq!(code, 2, "{err}");
        assert!(err.contains(expect), "{err}");
    }
    let (code, _, err) = hydroarm(&["sweep", "-s", "table2", "--shard", "3/3"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("need 0 <= j < k"), "{err}");
}

/// The checkpoint `sweep` would resume from, built from a one-shard run's records (the
/// same header line, `{"header": ..., "shard": [0, 1]}`, and record lines).
fn checkpoint_from_shard(shard_file: &Path) -> (String, Vec<String>) {
    let d = json(shard_file);
    let header = serde_json::json!({"header": d["header"], "shard": [0, 1]}).to_string();
    let lines = d["results"].as_array().unwrap().iter().map(|r| r.to_string()).collect();
    (header, lines)
}

fn write_checkpoint(path: &Path, header: &str, lines: &[String]) {
    let mut t = format!("{header}\n");
    for l in lines {
        t += l;
        t.push('\n');
    }
    std::fs::write(path, t).unwrap();
}

/// Issue #22 item 2 through the binary: an edited metric, a re-indexed or duplicated record,
/// an invalid UTF-8 byte and a header of another build are refused (exit 1, the line named)
/// instead of resumed into wrong statistics; an intact checkpoint and a truncated header
/// resume to the uninterrupted result byte for byte.
#[test]
fn a_damaged_checkpoint_is_refused_and_an_intact_one_resumes_exactly() {
    let dir = common::scratch("sweep-integrity");
    let s = scenario(&dir, "small.toml", SMALL);
    let whole = dir.join("whole.json");
    sweep(&s, &whole, &["--threads", "2"]);
    let one = dir.join("one.json");
    sweep(&s, &one, &["--shard", "0/1"]);
    let (header, lines) = checkpoint_from_shard(&one);
    assert_eq!(lines.len(), 6);
    let out = dir.join("resumed.json");
    let checkpoint = dir.join("resumed.json.partial");
    let resume = || hydroarm(&["sweep", "-s", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "--no-plots"]);
    // Intact: nothing runs, the same bytes.
    write_checkpoint(&checkpoint, &header, &lines);
    let (code, stdout, err) = resume();
    assert_eq!(code, 0, "{err}");
    assert!(stdout.contains("ran 0 draws (0 coupled runs), 6 resumed"), "{stdout}");
    assert!(std::fs::read(&out).unwrap() == std::fs::read(&whole).unwrap());
    // One digit of a metric edited (the finding: "ran 0 draws, 6 resumed", exit 0, wrong mean).
    let mut l = lines.clone();
    let v: serde_json::Value = serde_json::from_str(&l[3]).unwrap();
    let x = serde_json::json!(v["presets"]["conventional"]["metrics"]["force_error"].as_f64().unwrap()).to_string();
    let digit = x.len() - 2;
    let edited = format!("{}{}{}", &x[..digit], if &x[digit..digit + 1] == "9" { "8" } else { "9" }, &x[digit + 1..]);
    assert_ne!(edited, x);
    l[3] = l[3].replacen(&x, &edited, 1);
    write_checkpoint(&checkpoint, &header, &l);
    let (code, _, err) = resume();
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("line 5: checksum mismatch") && err.contains(checkpoint.to_str().unwrap()), "{err}");
    // A record duplicated under another index, its checksum recomputed (a careful forger).
    let mut dup: serde_json::Value = serde_json::from_str(&lines[1]).unwrap();
    dup["index"] = serde_json::json!(4);
    let mut l = lines.clone();
    l[4] = hydroarm::sweep::with_checksum(dup).to_string();
    write_checkpoint(&checkpoint, &header, &l);
    let (code, _, err) = resume();
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("line 6: draw 4's parameters") && err.contains("not what draw 4 of seed 7 gives"), "{err}");
    // An invalid UTF-8 byte (the finding: every finished draw silently discarded and rerun).
    write_checkpoint(&checkpoint, &header, &lines);
    let mut bytes = std::fs::read(&checkpoint).unwrap();
    bytes[header.len() + 1 + 5] = 0xff;
    std::fs::write(&checkpoint, &bytes).unwrap();
    let (code, _, err) = resume();
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("line 2 is not valid UTF-8"), "{err}");
    // A header of another build.
    let mut h: serde_json::Value = serde_json::from_str(&header).unwrap();
    h["header"]["harness"]["version"] = serde_json::json!("0.0.0-other");
    write_checkpoint(&checkpoint, &h.to_string(), &lines);
    let (code, _, err) = resume();
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("is the checkpoint of another sweep (harness differ"), "{err}");
    // A truncated header (killed while writing it): recovered, the same bytes.
    std::fs::write(&checkpoint, &header.as_bytes()[..40]).unwrap();
    let (code, stdout, err) = resume();
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("the header was cut short by a kill before any draw finished; starting afresh"), "{err}");
    assert!(stdout.contains("ran 6 draws"), "{stdout}");
    assert!(std::fs::read(&out).unwrap() == std::fs::read(&whole).unwrap());
    assert!(!checkpoint.exists() && !dir.join("resumed.json.lock").exists());
}

/// Two sweeps on one --out: the second is refused at once, naming the lock file and the
/// holder's pid; the first finishes with the right result.
#[test]
fn a_second_sweep_on_the_same_out_is_refused() {
    let dir = common::scratch("sweep-lock");
    let s = scenario(&dir, "small.toml", &SMALL.replace("draws = 6", "draws = 10"));
    let out = dir.join("locked.json");
    let lock = dir.join("locked.json.lock");
    let mut first = Command::new(env!("CARGO_BIN_EXE_hydroarm"))
        .args(["sweep", "-s", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "--no-plots", "--threads", "1"])
        .env("HYDROARM_FMU_DIR", common::fmu_dir())
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    while !std::fs::read_to_string(&lock).is_ok_and(|t| t.contains("pid")) {
        assert!(first.try_wait().unwrap().is_none(), "the first sweep ended before the second started");
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    let t0 = std::time::Instant::now();
    let (code, _, err) = hydroarm(&["sweep", "-s", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "--no-plots"]);
    let took = t0.elapsed().as_secs_f64();
    assert!(first.try_wait().unwrap().is_none(), "the first sweep must still run for the test to mean anything");
    println!("refused in {took:.2} s");
    assert_eq!(code, 1, "{err}");
    assert!(err.contains(&format!("another sweep holds the lock {} (pid {})", lock.display(), first.id())), "{err}");
    assert!(first.wait().unwrap().success());
    assert_eq!(json(&out)["summary"]["ok"], 10);
    assert!(!lock.exists(), "the lock file is removed when the sweep ends");
}

/// A sweep in which every draw failed exits non-zero (the result lists the failures); a
/// merge of damaged shard files is refused naming the file.
#[test]
fn a_sweep_whose_every_draw_failed_exits_non_zero_and_damaged_shards_are_refused() {
    let dir = common::scratch("sweep-all-failed");
    // solver.max_steps = 0 on every draw: the plant refuses it (its minimum is 1).
    let text = SMALL.replace("draws = 6", "draws = 3") + "[[sweep.parameters]]\nname = \"max steps\"\ntargets = [\"plant.solver.max_steps\"]\nlaw = { type = \"integer_uniform\", min = 0, max = 0 }\nwhy = \"test\"\n";
    let s = scenario(&dir, "failing.toml", &text);
    let out = dir.join("failing.json");
    let (code, _, err) = hydroarm(&["sweep", "-s", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "--no-plots"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("every one of the 3 draws failed (first: draw 0, preset conventional: ") && err.contains("solver.max_steps = 0 rejected"), "{err}");
    assert_eq!(json(&out)["summary"]["failed"], 3, "the result is written all the same");
    // Shards: an edited metric, a truncated file, an invalid UTF-8 byte.
    let s = scenario(&dir, "small.toml", SMALL);
    let shards: Vec<PathBuf> = (0..2)
        .map(|j| {
            let f = dir.join(format!("s{j}.json"));
            sweep(&s, &f, &["--shard", &format!("{j}/2")]);
            f
        })
        .collect();
    let merged = dir.join("merged.json");
    let merge = |files: &[&Path]| {
        let mut args = vec!["sweep-merge", "--out", merged.to_str().unwrap()];
        args.extend(files.iter().map(|p| p.to_str().unwrap()));
        hydroarm(&args)
    };
    assert_eq!(merge(&[&shards[0], &shards[1]]).0, 0);
    let mut d = json(&shards[1]);
    let m = &mut d["results"][2]["presets"]["hybrid_itae"]["metrics"]["force_error"];
    *m = serde_json::json!(m.as_f64().unwrap() * 1.0001);
    let edited = dir.join("edited.json");
    std::fs::write(&edited, d.to_string()).unwrap();
    let (code, _, err) = merge(&[&shards[0], &edited]);
    assert_eq!(code, 1);
    assert!(err.contains(&format!("shard file {} (shard 1/2), result 3: checksum mismatch", edited.display())), "{err}");
    let text = std::fs::read(&shards[1]).unwrap();
    let cut = dir.join("cut.json");
    std::fs::write(&cut, &text[..text.len() / 2]).unwrap();
    let (code, _, err) = merge(&[&shards[0], &cut]);
    assert_eq!(code, 1);
    assert!(err.contains(&format!("{}: truncated (it ends inside the document)", cut.display())), "{err}");
    let mut bad = text.clone();
    bad[100] = 0xfe;
    let utf = dir.join("utf.json");
    std::fs::write(&utf, &bad).unwrap();
    let (code, _, err) = merge(&[&shards[0], &utf]);
    assert_eq!(code, 1);
    assert!(err.contains(&format!("{}: not valid UTF-8", utf.display())), "{err}");
}

/// The scenario targets (`posture.gap`, `experiment.step`), the `choice` law and `additive`
/// reach the drawn scenario as written: the gap is the drawn number, the step one of the two
/// choices (each drawn), the gust direction the scenario's own plus the draw; a drawn step
/// that does not divide the run is that draw's error, and the run at a drawn 2 ms step and
/// a drawn gap goes through (its record is ok).
#[test]
fn scenario_targets_choice_and_additive_laws_reach_the_drawn_scenario() {
    use hydroarm::scenario::{ParamValue, Scenario};
    use hydroarm::sweep::{draw, Sweep};
    let extra = r#"
[[sweep.parameters]]
name = "gap"
targets = ["posture.gap"]
law = { type = "uniform", min = 0.035, max = 0.065 }
why = "test"
[[sweep.parameters]]
name = "period"
targets = ["experiment.step"]
law = { type = "choice", values = [0.001, 0.002] }
why = "test"
[[sweep.parameters]]
name = "direction"
targets = ["plant.gust.direction"]
law = { type = "normal", mean = 0.0, std = 0.35 }
additive = true
why = "test"
[components.plant.parameters."gust.direction"]
value = 0.25
why = "test: a nominal that is not 0, so adding differs from replacing"
"#;
    let text = format!("{SMALL}{extra}");
    let s = Scenario::from_toml(&text).unwrap();
    let fmus = hydroarm::Fmus::open(&s, &common::fmu_dir()).unwrap();
    let sweep = Sweep::new(&s, &fmus, Some(40), None).unwrap();
    let k = |name: &str| sweep.spec.parameters.iter().position(|p| p.name == name).unwrap();
    let (kg, kp, kd) = (k("gap"), k("period"), k("direction"));
    let mut steps = std::collections::BTreeMap::<u64, usize>::new();
    for i in 0..40 {
        let v = draw(&sweep.spec, i);
        let d = sweep.drawn_scenario(i, &v).unwrap();
        let f = |x: &ParamValue| match x {
            ParamValue::Float(x) => *x,
            other => panic!("{other:?}"),
        };
        assert_eq!(d.posture.as_ref().unwrap().gap, f(&v[kg]));
        assert!((0.035..0.065).contains(&d.posture.as_ref().unwrap().gap));
        assert_eq!(d.experiment.step, f(&v[kp]));
        *steps.entry(d.experiment.step.to_bits()).or_default() += 1;
        assert_eq!(d.real("plant", None, "gust.direction").unwrap(), 0.25 + f(&v[kd]));
        // The nominal scenario is untouched.
        assert_eq!(s.experiment.step, 0.001);
    }
    println!("steps drawn: {steps:?}");
    assert_eq!(steps.len(), 2, "both choices drawn in 40 draws");
    assert_eq!(steps.keys().map(|b| f64::from_bits(*b)).collect::<Vec<_>>(), vec![0.001, 0.002]);
    // 0.0007 s does not divide the 2.4 s run: that draw's error, named.
    let bad = Scenario::from_toml(&text.replace("values = [0.001, 0.002]", "values = [0.0007]")).unwrap();
    let sw = Sweep::new(&bad, &fmus, Some(1), None).unwrap();
    let e = sw.drawn_scenario(0, &draw(&sw.spec, 0)).unwrap_err();
    assert!(e.message.contains("sweep draw 0") && e.message.contains("not a whole number of steps"), "{}", e.message);
    // Relative and additive together, an unknown scenario number, an empty choice: refused.
    for (from, to, expect) in [
        ("additive = true", "additive = true\nrelative = true", "relative and additive exclude each other"),
        ("targets = [\"posture.gap\"]", "targets = [\"posture.nope\"]", "posture.nope is not a scenario number a sweep can draw"),
        ("values = [0.001, 0.002]", "values = []", "need 1 to 1000 values"),
    ] {
        let dir = common::scratch("sweep-targets-bad");
        let p = scenario(&dir, "bad.toml", &text.replacen(from, to, 1));
        let (code, _, err) = hydroarm(&["sweep", "-s", p.to_str().unwrap(), "--no-plots", "--out", dir.join("x.json").to_str().unwrap()]);
        assert_eq!(code, 2, "{err}");
        assert!(err.contains(expect), "{expect}: {err}");
    }
    // A draw at 2 ms with a drawn gap runs (draw index chosen from the 40 above).
    let i2 = (0..40).find(|&i| draw(&sweep.spec, i)[kp] == ParamValue::Float(0.002)).unwrap();
    let r = sweep.run_draw(i2);
    assert_eq!(r["status"], "ok", "{r}");
}
