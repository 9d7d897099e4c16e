//! The per-parameter sweep of one FMU in its default experiment (shared by every FMU crate's
//! `tests/parameter_sweep.rs`): each Real parameter in turn set to its start value + 10 %
//! (a zero start to 0.01 instead, as +10 % of zero is no change), the default experiment run
//! from its start to its stop time at its step size with every input at its start value,
//! and every output (Real, Integer and Boolean) compared at every communication point with
//! the unchanged run's. The table (parameter, start, value tried, outputs moved, largest
//! relative change and where) is printed and written to `target/parameter_sweep/<model>.md`
//! for `scripts/verification_table.py`, which builds `docs/verification.md` from it.
#![allow(dead_code)]

use hydroarm_fmi2_import::{Instance, Library};
use hydroarm_fmi2_schema::{Causality, ModelDescription, VariableKind};
use std::fmt::Write as _;
use std::path::PathBuf;

/// One parameter's row of the sweep.
#[derive(Debug, Clone)]
pub struct Row {
    pub name: String,
    pub start: f64,
    pub tried: f64,
    /// Outputs whose trajectory changed at all (of `outputs`).
    pub moved: usize,
    pub outputs: usize,
    /// Largest change of one output over the run, relative to that output's largest magnitude
    /// in the unchanged run.
    pub largest: f64,
    pub largest_output: String,
    /// The FMU refused the value (its message), or the run failed.
    pub refused: Option<String>,
}

enum Out {
    Real(u32),
    Integer(u32),
    Boolean(u32),
}

/// Every output's trajectory over the default experiment with `set` applied in initialization
/// mode: `traj[j][k]` is output `j` at communication point `k`.
fn run(lib: &Library, md: &ModelDescription, outs: &[(String, Out)], set: &[(u32, f64)]) -> Result<Vec<Vec<f64>>, String> {
    let de = md.default_experiment.clone().expect("a default experiment");
    let (t0, t1, h) = (de.start_time.unwrap_or(0.0), de.stop_time.expect("a stop time"), de.step_size.expect("a step size"));
    let inst = Instance::new(&lib.api, "sweep", &md.guid, None, false).map_err(|e| format!("{e:?}"))?;
    inst.setup_experiment(None, t0, None).map_err(|e| format!("{e:?}"))?;
    inst.enter_initialization_mode().map_err(|e| format!("{e:?}"))?;
    for (vr, x) in set {
        inst.set_real(&[*vr], &[*x]).map_err(|e| format!("{e:?}"))?;
    }
    inst.exit_initialization_mode().map_err(|e| format!("{e:?}"))?;
    let n = ((t1 - t0) / h).round() as usize;
    let mut traj = vec![Vec::with_capacity(n + 1); outs.len()];
    let read = |inst: &Instance, traj: &mut Vec<Vec<f64>>| -> Result<(), String> {
        for ((_, o), t) in outs.iter().zip(traj.iter_mut()) {
            let v = match o {
                Out::Real(vr) => inst.get_real(&[*vr]).map_err(|e| format!("{e:?}"))?[0],
                Out::Integer(vr) => inst.get_integer(&[*vr]).map_err(|e| format!("{e:?}"))?[0] as f64,
                Out::Boolean(vr) => f64::from(u8::from(inst.get_boolean(&[*vr]).map_err(|e| format!("{e:?}"))?[0])),
            };
            t.push(v);
        }
        Ok(())
    };
    read(&inst, &mut traj)?;
    for k in 0..n {
        inst.do_step(t0 + k as f64 * h, h).map_err(|e| format!("step {k}: {e:?}"))?;
        read(&inst, &mut traj)?;
    }
    Ok(traj)
}

/// The sweep of the library `lib` whose model description is `md`.
pub fn sweep(lib: &Library, md: &ModelDescription) -> Vec<Row> {
    let vars = &md.model_variables.variables;
    let outs: Vec<(String, Out)> = vars
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .filter_map(|v| {
            let o = match v.kind {
                VariableKind::Real(_) => Out::Real(v.value_reference),
                VariableKind::Integer(_) => Out::Integer(v.value_reference),
                VariableKind::Boolean(_) => Out::Boolean(v.value_reference),
                _ => return None,
            };
            Some((v.name.clone(), o))
        })
        .collect();
    let base = run(lib, md, &outs, &[]).expect("the default experiment runs");
    let mut rows = vec![];
    for v in vars.iter().filter(|v| v.causality == Causality::Parameter) {
        let VariableKind::Real(a) = &v.kind else { continue };
        let start: f64 = a.start.as_deref().and_then(|s| s.parse().ok()).unwrap_or(0.0);
        let tried = if start != 0.0 { start * 1.1 } else { 0.01 };
        let mut row = Row {
            name: v.name.clone(),
            start,
            tried,
            moved: 0,
            outputs: outs.len(),
            largest: 0.0,
            largest_output: String::new(),
            refused: None,
        };
        match run(lib, md, &outs, &[(v.value_reference, tried)]) {
            Err(e) => row.refused = Some(e),
            Ok(traj) => {
                for ((name, _), (a, b)) in outs.iter().zip(base.iter().zip(&traj)) {
                    let diff = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
                    let nan_changed = a.iter().zip(b).any(|(x, y)| x.is_nan() != y.is_nan());
                    if diff > 0.0 || nan_changed {
                        row.moved += 1;
                        let scale = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                        let rel = if scale > 0.0 { diff / scale } else { f64::INFINITY };
                        if rel > row.largest || row.largest_output.is_empty() {
                            row.largest = rel;
                            row.largest_output = name.clone();
                        }
                    }
                }
            }
        }
        rows.push(row);
    }
    rows
}

/// The sweep as a Markdown table, printed and written to `target/parameter_sweep/<model>.md`.
pub fn report(model: &str, rows: &[Row]) -> String {
    let mut s = String::new();
    let de = "default experiment";
    let _ = writeln!(s, "| parameter | start | tried | outputs moved | largest relative change | of |");
    let _ = writeln!(s, "| --- | --- | --- | --- | --- | --- |");
    for r in rows {
        match &r.refused {
            Some(e) => {
                let _ = writeln!(s, "| `{}` | {} | {} | refused | {} | |", r.name, r.start, r.tried, e.replace('|', "/").lines().next().unwrap_or(""));
            }
            None => {
                let _ = writeln!(
                    s,
                    "| `{}` | {} | {} | {} / {} | {} | {} |",
                    r.name,
                    r.start,
                    r.tried,
                    r.moved,
                    r.outputs,
                    if r.moved == 0 { "none".to_string() } else { format!("{:.2e}", r.largest) },
                    if r.moved == 0 { String::new() } else { format!("`{}`", r.largest_output) }
                );
            }
        }
    }
    let inactive = rows.iter().filter(|r| r.refused.is_none() && r.moved == 0).count();
    let _ = writeln!(s, "\n{model}: {} Real parameters, {inactive} move no output in the {de}, {} refused.", rows.len(), rows.iter().filter(|r| r.refused.is_some()).count());
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/parameter_sweep");
    std::fs::create_dir_all(&dir).expect("target/parameter_sweep");
    std::fs::write(dir.join(format!("{model}.md")), &s).expect("write the sweep table");
    println!("{s}");
    s
}

/// `name` matches `pattern`, where `*` stands for any run of characters.
pub fn matches(pattern: &str, name: &str) -> bool {
    let parts: Vec<&str> = pattern.split('*').collect();
    if parts.len() == 1 {
        return pattern == name;
    }
    let (first, last) = (parts[0], parts[parts.len() - 1]);
    if !name.starts_with(first) || !name[first.len()..].ends_with(last) || name.len() < first.len() + last.len() {
        return false;
    }
    let mut rest = &name[first.len()..name.len() - last.len()];
    for p in &parts[1..parts.len() - 1] {
        match rest.find(p) {
            Some(i) => rest = &rest[i + p.len()..],
            None => return false,
        }
    }
    true
}

/// Every parameter that moves no output (and is not refused) matches an entry of `inactive`,
/// every entry matches at least one parameter, and none that moves an output.
pub fn check(rows: &[Row], inactive: &[(&str, &str)]) {
    let quiet = |r: &Row| r.refused.is_none() && r.moved == 0;
    let unlisted: Vec<&str> = rows.iter().filter(|r| quiet(r) && !inactive.iter().any(|(p, _)| matches(p, &r.name))).map(|r| r.name.as_str()).collect();
    let wrong: Vec<String> = inactive
        .iter()
        .flat_map(|(p, _)| rows.iter().filter(move |r| matches(p, &r.name) && !quiet(r)).map(move |r| format!("{p}: {} moves {} outputs", r.name, r.moved)))
        .collect();
    let unused: Vec<&str> = inactive.iter().map(|(p, _)| *p).filter(|p| !rows.iter().any(|r| matches(p, &r.name))).collect();
    assert!(rows.len() > 3, "only {} Real parameters", rows.len());
    assert!(unlisted.is_empty(), "parameters that move no output in the default experiment and are not listed inactive: {unlisted:?}");
    assert!(wrong.is_empty(), "parameters listed inactive that move an output: {wrong:?}");
    assert!(unused.is_empty(), "inactive entries that match no parameter: {unused:?}");
    assert!(matches("arm_*.C_f", "arm_left.link[1].C_f") && !matches("arm_*.C_f", "arm_left.link[1].C_d") && matches("a*b*c", "aXbYc") && !matches("a*b*c", "acb"));
}
