//! `scenarios/external_drag.toml` (the plant with its own drag and skin friction off, and
//! LinkHydrodynamics computing them from the plant's link kinematics, three FMUs coupled by
//! name) against the Table 2 scenario with the plant's internal drag, same controller preset:
//! tip paths and contact forces agree to a stated tolerance at 1 ms, and the difference
//! (the explicit coupling error of the drag, held over each step) halves with the step.

mod common;

use common::*;
use hydroarm::scenario::Scenario;
use hydroarm::{evaluate, run_preset, Fmus};

fn external() -> Scenario {
    Scenario::load(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/external_drag.toml")).unwrap()
}

fn table2() -> Scenario {
    Scenario::named_or_file("table2").unwrap()
}

/// Largest differences of the tip paths (m) and of the contact forces (N) over both arms
/// between the two scenarios run with `preset` at communication step `h`.
fn differences(h: f64, preset: &str) -> (f64, f64, Vec<f64>) {
    let (mut a, mut b) = (table2(), external());
    a.experiment.step = h;
    b.experiment.step = h;
    let (fa, fb) = (Fmus::open(&a, &fmu_dir()).unwrap(), Fmus::open(&b, &fmu_dir()).unwrap());
    let (ra, rb) = (run_preset(&a, &fa, preset, &[]).unwrap(), run_preset(&b, &fb, preset, &[]).unwrap());
    assert_eq!(ra.trace.time, rb.trace.time);
    let max_diff = |name: &str| {
        let (x, y) = (ra.trace.column(name).unwrap(), rb.trace.column(name).unwrap());
        x.iter().zip(&y).fold(0.0f64, |m, (p, q)| m.max((p - q).abs()))
    };
    let (mut path, mut force): (f64, f64) = (0.0, 0.0);
    for arm in ["arm_left", "arm_right"] {
        path = path.max(max_diff(&format!("plant.{arm}.tip.y"))).max(max_diff(&format!("plant.{arm}.tip.z")));
        force = force.max(max_diff(&format!("plant.{arm}.tip.F_n")));
    }
    // the coupling really carries the drag: the plant's link wrench inputs are recorded
    let fy = rb.trace.column("hydro.arm_right.link[2].wrench.F_y").unwrap();
    assert!(fy.iter().fold(0.0f64, |m, v| m.max(v.abs())) > 0.5, "the gust's drag must reach the plant");
    let (ma, mb) = (evaluate(&a, &fa, &ra.trace, preset, &[]).unwrap(), evaluate(&b, &fb, &rb.trace, preset, &[]).unwrap());
    let metric_diff = ma
        .iter()
        .zip(&mb)
        .map(|(x, y)| (x.force_error.value().unwrap() - y.force_error.value().unwrap()).abs())
        .collect();
    (path, force, metric_diff)
}

#[test]
fn external_drag_reproduces_the_internal_drag_and_the_error_halves_with_the_step() {
    let preset = "hybrid_itae";
    let (p1, f1, m1) = differences(1e-3, preset);
    let (p2, f2, m2) = differences(5e-4, preset);
    println!("h = 1 ms:   tip paths within {p1:.3e} m, contact forces within {f1:.3e} N; force-tracking error differs by {m1:?} N");
    println!("h = 0.5 ms: tip paths within {p2:.3e} m, contact forces within {f2:.3e} N; force-tracking error differs by {m2:?} N");
    println!("ratios (1 ms / 0.5 ms): tip paths {:.2}, contact forces {:.2}", p1 / p2, f1 / f2);
    // measured at 1 ms: 2.2e-6 m and 5.4e-4 N
    assert!(p1 < 1e-5 && f1 < 3e-3, "1 ms: {p1:e} m, {f1:e} N");
    // first order in h: halving the step halves the difference
    for (what, r) in [("tip paths", p1 / p2), ("contact forces", f1 / f2)] {
        assert!((1.6..2.5).contains(&r), "{what}: ratio {r}");
    }
}
