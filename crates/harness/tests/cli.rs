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
    for cmd in [vec!["--help"], vec!["compare", "--help"], vec!["run", "--help"], vec!["tune", "--help"], vec!["export-ssp", "--help"], vec!["scenarios", "--help"], vec!["sweep", "--help"], vec!["calibrate", "--help"], vec!["ablation", "tune", "--help"], vec!["ablation", "study", "--help"]] {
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
    assert!(err.contains("bad input") && err.contains("positive finite step"), "{err}");
    let (code, _, err) = hydroarm(&["run", "-p", "no_such_preset"]);
    assert_eq!(code, 2, "unknown preset: {err}");
    let (code, _, err) = hydroarm(&["run", "-p", "hybrid", "--fmu-dir", dir.to_str().unwrap()]);
    assert_eq!(code, 3, "missing FMU");
    assert!(err.contains("FMU problem") && (err.contains("DualArmDynamics.fmu") || err.contains("HybridImpedanceController.fmu")), "{err}");
    // A NaN fed by a source and a link mass the plant refuses are both bad input.
    let nan = dir.join("nan.toml");
    std::fs::write(&nan, "extends = \"table2\"\n[experiment]\nstop = 0.5\n[[coupling.sources]]\nto = \"plant.water.current.v_y\"\nat = 0.1\nvalue = nan\nwhy = \"t\"\n").unwrap();
    let (code, _, err) = hydroarm(&["run", "-s", nan.to_str().unwrap(), "-p", "hybrid"]);
    assert_eq!(code, 2, "NaN source: {err}");
    assert!(err.contains("plant.water.current.v_y") && err.contains("finite"), "{err}");
    let mass = dir.join("mass.toml");
    std::fs::write(&mass, "extends = \"table2\"\n[experiment]\nstop = 0.5\n[components.plant.parameters]\n\"arm_left.link[1].m\" = { value = -1.0, why = \"t\" }\n").unwrap();
    let (code, _, err) = hydroarm(&["run", "-s", mass.to_str().unwrap(), "-p", "hybrid"]);
    assert_eq!(code, 2, "negative link mass: {err}");
    assert!(err.contains("bad input") && err.contains("link mass") && err.contains("at initialization"), "{err}");
    // An FMU failing while stepping is a run failure: a step budget of one sub-step that the
    // stiff contact cannot meet, with no state saved to retry from.
    let step = dir.join("step.toml");
    std::fs::write(&step, "extends = \"table2\"\n[experiment]\nstop = 1.0\nsave_states = false\n[components.plant.parameters]\n\"solver.max_steps\" = { value = 1, why = \"t\" }\n").unwrap();
    let (code, _, err) = hydroarm(&["run", "-s", step.to_str().unwrap(), "-p", "hybrid"]);
    assert_eq!(code, 5, "FMU failure mid-run: {err}");
    assert!(err.contains("run failed") && err.contains("at t = "), "{err}");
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
    // Usage errors (clap) share the bad-input code.
    let (code, _, _) = hydroarm(&["run"]);
    assert_eq!(code, 2, "missing --preset");
}

/// `--help` documents every exit code and lists every built-in scenario (from
/// `scenario::BUILTIN`, so a new one cannot be forgotten).
#[test]
fn help_lists_the_exit_codes_and_every_built_in_scenario() {
    let (_, out, _) = hydroarm(&["--help"]);
    for code in ["0  success", "1  input/output error", "2  bad input", "3  FMU problem", "4  regression check failed", "5  run failure"] {
        assert!(out.contains(code), "--help lacks \"{code}\": {out}");
    }
    for cmd in ["run", "compare", "sweep", "export-ssp"] {
        let (_, out, _) = hydroarm(&[cmd, "--help"]);
        for (name, _) in hydroarm::scenario::BUILTIN {
            assert!(out.contains(name), "{cmd} --help lacks the built-in scenario {name}: {out}");
        }
        for flag in ["--set", "--stop", "--step", "--fmu-dir"] {
            assert!(out.contains(flag), "{cmd} --help lacks {flag}");
        }
    }
}

#[test]
fn unknown_names_list_the_valid_ones() {
    let (code, _, err) = hydroarm(&["run", "-s", "nosuch", "-p", "hybrid"]);
    assert_eq!(code, 2);
    assert!(err.contains("no built-in scenario named \"nosuch\""), "{err}");
    for (name, _) in hydroarm::scenario::BUILTIN {
        assert!(err.contains(name), "the message lacks {name}: {err}");
    }
    let (code, _, err) = hydroarm(&["compare", "-s", "three_links", "--stop", "0.1", "-p", "x"]);
    assert_eq!(code, 2, "compare has no -p: {err}");
    let (code, _, err) = hydroarm(&["run", "-p", "nosuch"]);
    assert_eq!(code, 2);
    assert!(err.contains("no preset named \"nosuch\" in scenario table2 (its presets: C0, C1, C2, C3, C4, C5, conventional, conventional_itae, hybrid, hybrid_equal_effort, hybrid_itae)"), "{err}");
    let (code, _, err) = hydroarm(&["tune", "-s", "nosuch"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("flexible_soft"), "{err}");
}

/// Outside the repository the message names --fmu-dir, HYDROARM_FMU_DIR and the directory
/// looked in; a controller FMU given as the plant is named as such.
#[test]
fn fmu_problems_explain_themselves() {
    let dir = common::scratch("cli-fmu");
    let out = Command::new(env!("CARGO_BIN_EXE_hydroarm")).args(["run", "-p", "hybrid"]).current_dir(&dir).env_remove("HYDROARM_FMU_DIR").output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    println!("{err}");
    assert_eq!(out.status.code(), Some(3));
    assert!(err.contains("--fmu-dir") && err.contains("HYDROARM_FMU_DIR") && err.contains("cargo xtask package"), "{err}");
    let looked = std::fs::canonicalize(&dir).unwrap().join("target/fmu");
    assert!(err.contains(&format!("looked in {}", looked.display())) || err.contains(&format!("looked in {}", dir.join("target/fmu").display())), "{err}");
    let wrong = dir.join("wrong.toml");
    std::fs::write(&wrong, "extends = \"table2\"\n[components.plant]\nfmu = \"HybridImpedanceController.fmu\"\n").unwrap();
    let (code, _, err) = hydroarm(&["run", "-s", wrong.to_str().unwrap(), "-p", "hybrid"]);
    assert_eq!(code, 3);
    assert!(err.contains("this is not a plant FMU (no variable arm_left.tip.F_n)"), "{err}");
    let wrong = dir.join("wrong2.toml");
    std::fs::write(&wrong, "extends = \"table2\"\n[components.controller]\nfmu = \"DualArmDynamics.fmu\"\n").unwrap();
    let (code, _, err) = hydroarm(&["run", "-s", wrong.to_str().unwrap(), "-p", "hybrid"]);
    assert_eq!(code, 3);
    assert!(err.contains("this is not a controller FMU (no variable arm_left.error.s)"), "{err}");
}

/// `--stop`, `--step` and `--set` change the run: the number of communication points, the
/// start values the run sets (as `--starts-json` lists them), typed by the FMU's variable.
#[test]
fn overrides_change_the_run() {
    let dir = common::scratch("cli-overrides");
    let starts = dir.join("starts.json");
    let (code, out, err) = hydroarm(&[
        "run", "-p", "hybrid", "--stop", "0.3", "--step", "0.002", "--set", "plant.contact.K_e=12345.5", "--set", "controller.arm_left.reference.F_d=7",
        "--set", "controller.mode=1", "--starts-json", starts.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    // 0.3 s at 2 ms: 150 steps, 151 points.
    assert!(out.contains("151 communication points"), "{out}");
    let doc: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&starts).unwrap()).unwrap();
    assert_eq!(doc["stop"], 0.3);
    assert_eq!(doc["step"], 0.002);
    let value = |c: &str, n: &str| doc["values"].as_array().unwrap().iter().rev().find(|v| v["component"] == c && v["name"] == n).map(|v| v["value"].clone());
    assert_eq!(value("plant", "contact.K_e"), Some(serde_json::json!(12345.5)));
    // F_d is set by the hybrid preset too: --set wins over the preset.
    assert_eq!(value("controller", "arm_left.reference.F_d"), Some(serde_json::json!(7.0)));
    assert_eq!(value("controller", "mode"), Some(serde_json::json!(1)), "an Integer stays an Integer");
    // Refusals, each bad input: an unknown variable, an output, a wrong type, a NaN, no `=`, a step that does not divide the run.
    for (args, needle) in [
        (vec!["--set", "plant.nosuch=1"], "no variable named \"nosuch\""),
        (vec!["--set", "plant.arm_left.tip.F_n=1"], "only parameters and inputs take start values"),
        (vec!["--set", "controller.mode=1.5"], "is not a whole number"),
        (vec!["--set", "plant.contact.K_e=nan"], "nan is not a finite number"),
        (vec!["--set", "plant.contact.K_e"], "expected COMPONENT.VARIABLE=VALUE"),
        (vec!["--set", "nobody.x=1"], "no component \"nobody\" (components: controller, plant)"),
        (vec!["--stop", "0.3", "--step", "0.0007"], "not a whole number of steps"),
    ] {
        let mut a = vec!["run", "-p", "hybrid"];
        a.extend(args.iter());
        let (code, _, err) = hydroarm(&a);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

/// `run --json` and `--plots`, and the units of every printed metric.
#[test]
fn run_writes_metrics_with_units_and_figures() {
    let dir = common::scratch("cli-run");
    let json = dir.join("run.json");
    let plots = dir.join("plots");
    let (code, out, err) = hydroarm(&["run", "-p", "hybrid_itae", "--json", json.to_str().unwrap(), "--plots", plots.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    for (key, unit) in hydroarm::cli::RUN_METRICS {
        let line = out.lines().find(|l| l.trim_start().starts_with(key)).unwrap_or_else(|| panic!("no line for {key}: {out}"));
        assert!(line.trim_end().ends_with(&format!(" {unit}")), "{key}: {line}");
    }
    let doc: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(doc["preset"], "hybrid_itae");
    assert_eq!(doc["arms"]["arm_left"]["settling_time"]["unit"], "s");
    // The printed value is the JSON's to 6 significant digits.
    let v = doc["arms"]["arm_right"]["trajectory_error"]["value"].as_f64().unwrap();
    assert!(out.contains(&format!("{} m", hydroarm::cli::significant(v))), "{v}: {out}");
    for f in ["normal_force.png", "tangential_error.png", "metrics.png", "gust_response.png"] {
        assert!(plots.join(f).is_file(), "{f}");
    }
}

#[test]
fn scenarios_lists_every_built_in_with_presets_and_comparisons() {
    let (code, out, _) = hydroarm(&["scenarios"]);
    assert_eq!(code, 0);
    for (name, text) in hydroarm::scenario::BUILTIN {
        let s = hydroarm::scenario::Scenario::from_toml(text).unwrap();
        let block: String = out.split("\n\n").find(|b| b.starts_with(&format!("{name}\n"))).unwrap_or_else(|| panic!("no block for {name}")).to_string();
        for p in s.presets.keys() {
            assert!(block.contains(&format!("    {p} (")), "{name}: preset {p}");
        }
        for c in &s.comparisons {
            assert!(block.contains(&format!("\"{}\": {} against {}", c.name, c.conventional, c.hybrid)), "{name}: comparison {}", c.name);
        }
    }
}

/// `tune -s table2` finds the built-in scenario; `--write` on a built-in name outside the
/// repository refuses (nothing written), naming the file it would write.
#[test]
fn tune_takes_a_built_in_name() {
    let dir = common::scratch("cli-tune");
    let out = Command::new(env!("CARGO_BIN_EXE_hydroarm")).args(["tune", "-s", "three_links", "--write"]).current_dir(&dir).env("HYDROARM_FMU_DIR", common::fmu_dir()).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("writes scenarios/three_links.toml, which is not in the current directory"), "{err}");
    assert!(!dir.join("scenarios").exists());
    // Without --write the built-in name is found (three_links has no tuned block: refused after the lookup, not "cannot read").
    let (code, _, err) = hydroarm(&["tune", "-s", "three_links"]);
    assert_eq!(code, 2);
    assert!(err.contains("scenarios/three_links.toml has no \"# BEGIN tuned <preset>\" block"), "{err}");
}

/// `export-ssp` names its default archive after the scenario and preset.
#[test]
fn export_ssp_default_file_is_named_after_scenario_and_preset() {
    let dir = common::scratch("cli-ssp");
    let out = Command::new(env!("CARGO_BIN_EXE_hydroarm")).args(["export-ssp", "-s", "fixed_base", "--stop", "1"]).current_dir(&dir).env("HYDROARM_FMU_DIR", common::fmu_dir()).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{}", String::from_utf8_lossy(&out.stderr));
    let file = dir.join("target/hydroarm/fixed_base-paper_protocol_conventional.ssp");
    assert!(file.is_file(), "{}", String::from_utf8_lossy(&out.stdout));
    let out = Command::new(env!("CARGO_BIN_EXE_hydroarm")).args(["export-ssp", "-p", "hybrid_itae"]).current_dir(&dir).env("HYDROARM_FMU_DIR", common::fmu_dir()).output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(dir.join("target/hydroarm/table2-hybrid_itae.ssp").is_file());
    assert!(!dir.join("target/hydroarm/table2.ssp").exists());
    let out = Command::new(env!("CARGO_BIN_EXE_hydroarm")).args(["export-ssp", "-p", "nosuch"]).current_dir(&dir).env("HYDROARM_FMU_DIR", common::fmu_dir()).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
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
    // Then the same study on paper_calibrated ([ablation].also), with its own tuned rungs,
    // and the claims of both side by side.
    assert_eq!(spec.also, vec!["paper_calibrated".to_string()]);
    let also = out.find("hydroarm ablation study on scenario paper_calibrated").expect("the calibrated study after table2's");
    let side = out.find("per scenario (held-out draws").expect("the claims side by side");
    assert!(ablation < also && also < side, "{out}");
    let header = out[side..].lines().nth(1).unwrap();
    for col in ["table2 vs C0", "table2 vs C2", "paper_calibrated vs C0", "paper_calibrated vs C1", "paper_calibrated vs C2"] {
        assert!(header.contains(col), "{col}: {header}");
    }
    let c = &v["ablation_also"]["paper_calibrated"];
    assert_eq!(c["scenario"], "paper_calibrated");
    assert_eq!(c["heldout"]["draws"], 2);
    assert_eq!(c["claims"].as_array().unwrap().len(), 5);
    // Its rungs are its own: C5's committed gains differ from table2's.
    let gain = |a: &serde_json::Value, g: &str| a["tuned_gains"].as_array().unwrap().iter().find(|x| x["rung"] == "C5" && x["gain"] == g).unwrap()["value"].as_f64().unwrap();
    assert_ne!(gain(a, "impedance.K_p.n"), gain(c, "impedance.K_p.n"));
    assert!(out_dir.join("plots/ablation-paper_calibrated/force_error.png").is_file());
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
