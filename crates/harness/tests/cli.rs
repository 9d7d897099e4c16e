//! The command line: exit codes scripts can trust, and the main command's files.

mod common;

use std::process::Command;

fn hydroarm(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_hydroarm")).args(args).env("HYDROARM_FMU_DIR", common::fmu_dir()).output().unwrap();
    let (o, e) = (String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned());
    println!("hydroarm {args:?} -> {:?}\n{e}", out.status.code());
    (out.status.code().unwrap_or(-1), o, e)
}

#[test]
fn help_for_every_command() {
    for cmd in [vec!["--help"], vec!["compare", "--help"], vec!["run", "--help"], vec!["tune", "--help"], vec!["export-ssp", "--help"], vec!["ablation", "tune", "--help"], vec!["ablation", "study", "--help"]] {
        let (code, out, _) = hydroarm(&cmd);
        assert_eq!(code, 0, "{cmd:?}");
        assert!(out.contains("Usage"), "{cmd:?}: {out}");
    }
}

#[test]
fn exit_codes() {
    let dir = common::scratch("cli");
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "extends = \"table2\"\n[experiment]\nstep = -1.0\n").unwrap();
    let (code, _, err) = hydroarm(&["run", "-s", bad.to_str().unwrap(), "-p", "hybrid"]);
    assert_eq!(code, 2, "bad scenario");
    assert!(err.contains("bad scenario") && err.contains("positive finite step"), "{err}");
    let (code, _, err) = hydroarm(&["run", "-p", "no_such_preset"]);
    assert_eq!(code, 2, "unknown preset: {err}");
    let (code, _, err) = hydroarm(&["run", "-p", "hybrid", "--fmu-dir", dir.to_str().unwrap()]);
    assert_eq!(code, 3, "missing FMU");
    assert!(err.contains("FMU failure") && err.contains("DualArmDynamics.fmu") || err.contains("HybridImpedanceController.fmu"), "{err}");
    let nan = dir.join("nan.toml");
    std::fs::write(&nan, "extends = \"table2\"\n[experiment]\nstop = 0.5\n[[coupling.sources]]\nto = \"plant.water.current.v_y\"\nat = 0.1\nvalue = nan\nwhy = \"t\"\n").unwrap();
    let (code, _, err) = hydroarm(&["run", "-s", nan.to_str().unwrap(), "-p", "hybrid"]);
    assert_eq!(code, 3, "FMU error mid-run: {err}");
    // Regression check: a baseline with one metric moved.
    let json = dir.join("report.json");
    let (code, out, _) = hydroarm(&["compare", "--no-ablation", "--json", json.to_str().unwrap(), "--out", dir.join("out").to_str().unwrap()]);
    assert_eq!(code, 0);
    assert!(!out.contains("ablation study"), "--no-ablation: {out}");
    assert!(out.contains("paper protocol") && out.contains("settling time") && dir.join("out/table2.mcap").is_file());
    let mut v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let x = &mut v["comparisons"][0]["hybrid"]["mean"]["force_error"]["value"];
    *x = serde_json::json!(x.as_f64().unwrap() * 1.5);
    let moved = dir.join("moved.json");
    std::fs::write(&moved, v.to_string()).unwrap();
    let (code, _, err) = hydroarm(&["compare", "--json", json.to_str().unwrap(), "--out", dir.join("out").to_str().unwrap(), "--check-baseline", moved.to_str().unwrap()]);
    assert_eq!(code, 4, "failed regression check");
    assert!(err.contains("paper protocol / hybrid / mean / force_error"), "{err}");
}

/// `hydroarm compare` runs the ablation study after Table 2 (here on 2 held-out draws):
/// its text, the `ablation` key of the JSON report and one forest plot per study metric.
#[test]
fn compare_runs_the_ablation_after_table2() {
    let dir = common::scratch("cli-ablation");
    let json = dir.join("report.json");
    let out_dir = dir.join("out");
    let (code, out, _) = hydroarm(&["compare", "--ablation-draws", "2", "--json", json.to_str().unwrap(), "--out", out_dir.to_str().unwrap()]);
    assert_eq!(code, 0);
    let table2 = out.find("== paper protocol ==").expect("Table 2 first");
    let ablation = out.find("hydroarm ablation study").expect("then the ablation");
    assert!(table2 < ablation, "{out}");
    assert!(out.contains("2 held-out draws") && out.contains("fewer than the committed study's 200"), "{out}");
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert!(v["comparisons"].as_array().unwrap().len() == 2, "the Table 2 report is still there");
    let a = &v["ablation"];
    let s = hydroarm::scenario::Scenario::from_toml(hydroarm::scenario::TABLE2).unwrap();
    let spec = s.ablation.unwrap();
    assert_eq!(a["heldout"]["draws"], 2);
    assert_eq!(a["heldout_draws"].as_array().unwrap().len(), 2);
    assert_eq!(a["pairs"].as_array().unwrap().len(), hydroarm::ablation::pairs_of(&spec).len());
    assert_eq!(a["claims"].as_array().unwrap().len(), 5, "the paper's five claims");
    for d in a["heldout_draws"].as_array().unwrap() {
        for r in &spec.rungs {
            let p = &d["presets"][&r.preset];
            assert!(p["arms"]["arm_left"]["force_error"]["value"].is_f64() && p["arms"]["arm_right"]["force_error"]["value"].is_f64(), "per-arm values: {p}");
        }
    }
    for m in &spec.metrics {
        let png = out_dir.join("plots/ablation").join(format!("{}.png", m.key));
        assert!(png.is_file() && std::fs::metadata(&png).unwrap().len() > 1000, "{}", png.display());
    }
}

/// `hydroarm tune --write` on a file that extends table2 and has a tuned block for
/// `hybrid_equal_effort` alone: it tunes and rewrites that preset only, its PIDs on top of
/// the conventional_itae gains the file inherits from table2 (a tiny budget on a 1 s run).
#[test]
fn tune_rewrites_only_the_blocks_of_an_extending_file() {
    let dir = common::scratch("tune-extends");
    let file = dir.join("equal_effort_only.toml");
    std::fs::write(
        &file,
        "extends = \"table2\"\nname = \"t\"\ndescription = \"t\"\n[experiment]\nstop = 1.0\n[tuning]\nrestarts = 1\niterations = 2\n\
         [presets.hybrid_equal_effort.parameters]\n# BEGIN tuned hybrid_equal_effort\n# END tuned hybrid_equal_effort\n",
    )
    .unwrap();
    let (code, out, err) = hydroarm(&["tune", "-s", file.to_str().unwrap(), "--write"]);
    println!("{out}");
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("tuning hybrid_equal_effort (") && out.contains("hybrid_equal_effort: ITAE"), "{out}");
    assert!(!out.contains("hybrid_itae: ITAE") && !out.contains("conventional_itae: ITAE"), "{out}");
    let text = std::fs::read_to_string(&file).unwrap();
    println!("{text}");
    assert_eq!(text.matches("# BEGIN tuned").count(), 1);
    assert!(text.contains("# Written by `hydroarm tune --scenario"));
    let s = hydroarm::scenario::Scenario::load(&file).unwrap();
    let table2 = hydroarm::scenario::Scenario::from_toml(hydroarm::scenario::TABLE2).unwrap();
    let impedance = s.tuning.as_ref().unwrap().impedance.clone();
    for p in &impedance {
        let (written, inherited) = (s.real("controller", Some("hybrid_equal_effort"), &p.name), table2.real("controller", Some("conventional_itae"), &p.name));
        println!("{}: written {written:?}, table2 conventional_itae {inherited:?}", p.name);
        assert_eq!(written.map(f64::to_bits), inherited.map(f64::to_bits), "{}", p.name);
    }
    for name in ["hybrid.force_pid.K_P", "hybrid.tangential_pid.K_P"] {
        assert_eq!(s.real("controller", Some("hybrid_itae"), name), table2.real("controller", Some("hybrid_itae"), name), "{name} of hybrid_itae stays table2's");
        assert!(s.real("controller", Some("hybrid_equal_effort"), name).is_some_and(f64::is_finite), "{name} written");
    }
}
