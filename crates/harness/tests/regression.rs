//! CI regression: every Table 2 metric of the default scenario (both comparisons, both
//! controllers, per arm and mean) against the committed baseline
//! `crates/harness/baseline/table2.json`, within `report::BASELINE_REL_TOLERANCE`, and the
//! same for the three-link and flexible-link scenarios (`baseline/<scenario>.json`).
//! Regenerate the baselines after an intended change with `scripts/baseline.sh`.

mod common;

use hydroarm::report::check_baseline;
use hydroarm::scenario::Scenario;
use hydroarm::{compare, Fmus};

const BASELINE: &str = include_str!("../baseline/table2.json");

fn report() -> hydroarm::report::Report {
    let s = Scenario::from_toml(hydroarm::scenario::TABLE2).unwrap();
    let f = Fmus::open(&s, &common::fmu_dir()).unwrap();
    compare(&s, &f).unwrap().0
}

#[test]
fn table2_metrics_match_the_committed_baseline() {
    let r = report();
    match check_baseline(&r, BASELINE) {
        Ok((n, worst)) => println!("{n} metrics checked, largest relative deviation {worst:.2e}"),
        Err(e) => panic!("{e}"),
    }
}

/// `hydroarm compare -s <name> --check-baseline crates/harness/baseline/<name>.json`.
fn check_builtin(name: &str, baseline: &str) {
    let s = Scenario::named_or_file(name).unwrap();
    let f = Fmus::open(&s, &common::fmu_dir()).unwrap();
    let r = compare(&s, &f).unwrap().0;
    match check_baseline(&r, baseline) {
        Ok((n, worst)) => println!("{name}: {n} metrics checked, largest relative deviation {worst:.2e}"),
        Err(e) => panic!("{name}: {e}"),
    }
}

#[test]
fn three_links_metrics_match_the_committed_baseline() {
    check_builtin("three_links", include_str!("../baseline/three_links.json"));
}

#[test]
fn flexible_aluminium_metrics_match_the_committed_baseline() {
    check_builtin("flexible_aluminium", include_str!("../baseline/flexible_aluminium.json"));
}

#[test]
fn flexible_soft_metrics_match_the_committed_baseline() {
    check_builtin("flexible_soft", include_str!("../baseline/flexible_soft.json"));
}

#[test]
fn a_changed_metric_fails_the_check_naming_the_metric_the_value_and_the_baseline() {
    let r = report();
    let mut base: serde_json::Value = serde_json::from_str(&r.json()).unwrap();
    let v = &mut base["comparisons"][0]["conventional"]["mean"]["settling_time"]["value"];
    let ours = v.as_f64().expect("the conventional controller settles");
    let moved = ours * (1.0 + 1e-5);
    *v = serde_json::json!(moved);
    let e = check_baseline(&r, &base.to_string()).expect_err("a 1e-5 relative change is beyond the tolerance");
    println!("{e}");
    assert_eq!(e.kind, hydroarm::error::ErrorKind::Regression);
    assert!(e.message.contains("paper protocol / conventional / mean / settling_time"), "{e}");
    assert!(e.message.contains(&format!("value {ours}")) && e.message.contains(&format!("baseline {moved}")), "{e}");
    assert!(e.message.starts_with("1 of "), "only that metric fails: {e}");
    // A metric that is computed here but not in the baseline fails too.
    let mut base: serde_json::Value = serde_json::from_str(&r.json()).unwrap();
    base["comparisons"][1]["hybrid"]["arm_right"]["overshoot"] = serde_json::json!({"value": null, "reason": "never above"});
    let e = check_baseline(&r, &base.to_string()).expect_err("null in the baseline");
    assert!(e.message.contains("equal effort / hybrid / arm_right / overshoot") && e.message.contains("the baseline has none"), "{e}");
    // A metric the baseline does not have yet (added since it was written) is not checked;
    // one the baseline has and the report lacks fails.
    let mut base: serde_json::Value = serde_json::from_str(&r.json()).unwrap();
    let (n_all, _) = check_baseline(&r, &base.to_string()).unwrap();
    base["comparisons"][0]["hybrid"]["mean"].as_object_mut().unwrap().remove("recovery_time");
    let (n_fewer, _) = check_baseline(&r, &base.to_string()).expect("a new metric is not a regression");
    assert_eq!(n_fewer + 1, n_all);
    base["comparisons"][0]["hybrid"]["mean"]["gone"] = serde_json::json!({"value": 1.0});
    let e = check_baseline(&r, &base.to_string()).expect_err("a metric that disappeared");
    assert!(e.message.contains("paper protocol / hybrid / mean / gone: in the baseline, missing from the report"), "{e}");
}

#[test]
fn paper_calibrated_metrics_match_the_committed_baseline() {
    check_builtin("paper_calibrated", include_str!("../baseline/paper_calibrated.json"));
}
