//! A seeded property test of the scenario reader (issue #22: "a fuzz target over the
//! scenario reader ... finds no panic"): mutations of every scenario file in `scenarios/`
//! (a number replaced by an extreme value, NaN, inf, a negative, zero or a huge one; a key
//! dropped; a string truncated) are read and validated without a panic, and every mutated
//! file the reader accepts is planned (every preset's start values, connections and the
//! trace memory estimate, and three sweep draws) without a panic. No simulation runs: the
//! test takes a few seconds.

mod common;

use hydroarm::scenario::Scenario;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Mutations per scenario file.
const PER_FILE: usize = 40;

/// A path to a leaf value of a TOML document (table keys and array indices).
#[derive(Clone, Debug)]
enum Step {
    Key(String),
    Index(usize),
}

fn leaves(v: &toml::Value, path: &mut Vec<Step>, out: &mut Vec<Vec<Step>>) {
    match v {
        toml::Value::Table(t) => {
            for (k, x) in t {
                path.push(Step::Key(k.clone()));
                out.push(path.clone());
                leaves(x, path, out);
                path.pop();
            }
        }
        toml::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                path.push(Step::Index(i));
                out.push(path.clone());
                leaves(x, path, out);
                path.pop();
            }
        }
        _ => {}
    }
}

fn get_mut<'a>(v: &'a mut toml::Value, path: &[Step]) -> &'a mut toml::Value {
    path.iter().fold(v, |v, s| match s {
        Step::Key(k) => v.get_mut(k.as_str()).unwrap(),
        Step::Index(i) => v.get_mut(*i).unwrap(),
    })
}

const FLOATS: [f64; 14] = [0.0, -0.0, -1.0, 1e308, -1e308, f64::MAX, 5e-324, 1e-300, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e12, -1e-9, 2.5];
const INTS: [i64; 10] = [0, -1, 1, i64::MAX, i64::MIN, 4294967295, 1_000_000_000_000, 2147483648, -2147483649, 40];

/// One random mutation of `doc`: a described change.
fn mutate(doc: &mut toml::Value, rng: &mut ChaCha8Rng) -> String {
    let mut all = Vec::new();
    leaves(doc, &mut Vec::new(), &mut all);
    let path = all[rng.gen_range(0..all.len())].clone();
    let what = format!("{path:?}");
    if rng.gen_bool(0.15) {
        // Drop the key (or the array element).
        let (last, parent) = path.split_last().unwrap();
        let p = get_mut(doc, parent);
        match (last, p) {
            (Step::Key(k), toml::Value::Table(t)) => {
                t.remove(k);
            }
            (Step::Index(i), toml::Value::Array(a)) => {
                a.remove(*i);
            }
            _ => {}
        }
        return format!("dropped {what}");
    }
    let v = get_mut(doc, &path);
    match v {
        toml::Value::Float(_) | toml::Value::Integer(_) => {
            *v = if rng.gen_bool(0.6) { toml::Value::Float(FLOATS[rng.gen_range(0..FLOATS.len())]) } else { toml::Value::Integer(INTS[rng.gen_range(0..INTS.len())]) };
            format!("{what} = {v}")
        }
        toml::Value::String(s) => {
            let cut = rng.gen_range(0..=s.len());
            let cut = (0..=cut).rev().find(|&c| s.is_char_boundary(c)).unwrap_or(0);
            s.truncate(cut);
            format!("{what} truncated to {s:?}")
        }
        toml::Value::Boolean(b) => {
            *b = !*b;
            format!("{what} flipped")
        }
        _ => format!("{what} unchanged (a table or array)"),
    }
}

#[test]
fn mutated_scenarios_are_read_and_planned_without_a_panic() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let mut files: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).filter(|p| p.extension().is_some_and(|e| e == "toml")).collect();
    files.sort();
    assert!(files.len() >= 13, "{files:?}");
    let fmu_dir = common::fmu_dir();
    // The FMUs opened once per set of files.
    let mut opened: BTreeMap<Vec<(String, String)>, Option<hydroarm::Fmus>> = BTreeMap::new();
    let mut rng = ChaCha8Rng::seed_from_u64(22);
    let (mut accepted, mut refused, mut planned) = (0, 0, 0);
    let t0 = std::time::Instant::now();
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        let name = f.file_name().unwrap().to_string_lossy().to_string();
        // The file as it is: valid.
        Scenario::from_toml(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        let base: toml::Value = toml::from_str(&text).unwrap();
        for k in 0..PER_FILE {
            let mut doc = base.clone();
            let n = 1 + (k % 3);
            let changes: Vec<String> = (0..n).map(|_| mutate(&mut doc, &mut rng)).collect();
            let Ok(mutated) = toml::to_string(&doc) else { continue };
            let read = catch_unwind(|| Scenario::from_toml(&mutated));
            let s = match read {
                Err(_) => panic!("{name}: the reader panicked on {changes:?}"),
                Ok(Err(_)) => {
                    refused += 1;
                    continue;
                }
                Ok(Ok(s)) => s,
            };
            accepted += 1;
            let key: Vec<(String, String)> = s.components.iter().map(|(c, x)| (c.clone(), x.fmu.clone())).collect();
            let fmus = opened.entry(key).or_insert_with(|| {
                // An accepted file may name an FMU that does not exist: then it is not planned.
                if s.components.values().all(|c| fmu_dir.join(&c.fmu).is_file()) {
                    hydroarm::Fmus::open(&s, &fmu_dir).ok()
                } else {
                    None
                }
            });
            let Some(fmus) = fmus.as_ref() else { continue };
            let r = catch_unwind(AssertUnwindSafe(|| {
                for p in s.presets.keys() {
                    let _ = hydroarm::plan(&s, fmus, p, &[]);
                }
                if s.sweep.is_some() {
                    if let Ok(sw) = hydroarm::sweep::Sweep::new(&s, fmus, None, None) {
                        for i in 0..3 {
                            let v = hydroarm::sweep::draw(&sw.spec, i);
                            let _ = sw.drawn_scenario(i, &v);
                        }
                    }
                }
            }));
            assert!(r.is_ok(), "{name}: planning panicked on {changes:?}");
            planned += 1;
        }
    }
    println!("{} files x {PER_FILE} mutations: {accepted} accepted ({planned} planned), {refused} refused, {:.1} s", files.len(), t0.elapsed().as_secs_f64());
    assert!(refused > 0 && accepted > 0);
}
