//! The per-parameter sweep of a coupled scenario (default: Table 2 with the `hybrid_itae`
//! preset): every Real parameter of every component in turn set to its start value in that
//! run + 10 % (a zero start to 0.01 instead, as +10 % of zero is no change), the coupled run
//! repeated with every output of every component recorded, and each output's trajectory
//! compared with the unchanged run's. Writes a Markdown table (parameter, value in the run,
//! value tried, outputs moved, largest relative change and where) for
//! `scripts/verification_table.py`.
//!
//! `cargo run --release -p hydroarm --example parameter_sweep -- [SCENARIO] [PRESET] [FMU_DIR] [OUT]`
//! (defaults: `table2`, `hybrid_itae`, `target/fmu`, `target/parameter_sweep/coupled_<scenario>_<preset>.md`).
use hydroarm::scenario::{ParamValue, Scenario};
use hydroarm::{run_preset, start_values, Fmus};
use hydroarm_fmi2_schema::{Causality, VariableKind};
use std::fmt::Write as _;
use std::path::PathBuf;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().cloned().unwrap_or_else(|| "table2".into());
    let preset = args.get(1).cloned().unwrap_or_else(|| "hybrid_itae".into());
    let dir = PathBuf::from(args.get(2).cloned().unwrap_or_else(|| "target/fmu".into()));
    let mut s = Scenario::named_or_file(&name).expect("scenario");
    let out = args.get(3).map(PathBuf::from).unwrap_or_else(|| PathBuf::from(format!("target/parameter_sweep/coupled_{}_{preset}.md", s.name)));
    let fmus = Fmus::open(&s, &dir).expect("FMUs");
    // record every output of every component
    let mut record = vec![];
    for (c, f) in &fmus.by_name {
        for v in &f.model_description.model_variables.variables {
            if v.causality == Causality::Output && matches!(v.kind, VariableKind::Real(_) | VariableKind::Integer(_) | VariableKind::Boolean(_)) {
                record.push(format!("{c}.{}", v.name));
            }
        }
    }
    s.record = record;
    let base = run_preset(&s, &fmus, &preset, &[]).expect("the unchanged run");
    let starts = start_values(&s, &fmus, &preset, &[]).expect("start values");
    let n_out = base.trace.signals.len();
    let mut table = String::new();
    let _ = writeln!(table, "| component | parameter | value in the run | tried | outputs moved | largest relative change | of |");
    let _ = writeln!(table, "| --- | --- | --- | --- | --- | --- | --- |");
    let (mut quiet, mut total, mut refused) = (0, 0, 0);
    for (c, f) in &fmus.by_name {
        for v in &f.model_description.model_variables.variables {
            let VariableKind::Real(a) = &v.kind else { continue };
            if v.causality != Causality::Parameter {
                continue;
            }
            total += 1;
            let from_starts = starts.iter().rev().find(|(sc, sn, _)| sc == c && sn == &v.name).and_then(|(_, _, x)| match x {
                ParamValue::Float(x) => Some(*x),
                ParamValue::Int(i) => Some(*i as f64),
                _ => None,
            });
            let value = from_starts
                .or_else(|| s.real(c, Some(&preset), &v.name))
                .or_else(|| a.start.as_deref().and_then(|x| x.parse().ok()))
                .unwrap_or(0.0);
            let tried = if value != 0.0 { value * 1.1 } else { 0.01 };
            let row = match run_preset(&s, &fmus, &preset, &[(c.clone(), v.name.clone(), ParamValue::Float(tried))]) {
                Err(e) => {
                    refused += 1;
                    format!("refused | {} | |", e.to_string().replace('|', "/").lines().next().unwrap_or(""))
                }
                Ok(r) => {
                    let (a, b) = (&base.trace, &r.trace);
                    let (mut moved, mut largest, mut which) = (0, 0.0f64, String::new());
                    let same_len = a.rows.len() == b.rows.len();
                    for j in 0..n_out {
                        let diff = if same_len { a.rows.iter().zip(&b.rows).map(|(x, y)| (x[j] - y[j]).abs()).fold(0.0, f64::max) } else { f64::INFINITY };
                        if diff > 0.0 {
                            moved += 1;
                            let scale = a.rows.iter().fold(0.0f64, |m, x| m.max(x[j].abs()));
                            let rel = if scale > 0.0 { diff / scale } else { f64::INFINITY };
                            if rel > largest || which.is_empty() {
                                largest = rel;
                                which = a.signals[j].name.clone();
                            }
                        }
                    }
                    if moved == 0 {
                        quiet += 1;
                        format!("0 / {n_out} | none | |")
                    } else {
                        format!("{moved} / {n_out} | {largest:.2e} | `{which}` |")
                    }
                }
            };
            let _ = writeln!(table, "| {c} | `{}` | {value} | {tried} | {row}", v.name);
            eprint!(".");
        }
    }
    let _ = writeln!(table, "\n{} with preset {preset}: {total} Real parameters, {quiet} move no output, {refused} refused.", s.name);
    if let Some(d) = out.parent() {
        std::fs::create_dir_all(d).expect("output folder");
    }
    std::fs::write(&out, &table).expect("write the table");
    println!("{table}");
    eprintln!("written to {}", out.display());
}
