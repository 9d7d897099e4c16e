//! The "measured" numbers of the documentation (README.md and docs/*.md) come from the tests:
//! each test that measures one calls [`report`], which prints it as `README-MEASURED <key> <value>`
//! and fails when the docs' number for `<key>` (written `<!--m:key-->1.2e-3`) is stale, i.e. more
//! than [`STALE`] away from the measured value (README numbers carry two or three significant digits, see [`format`]).
//! `scripts/readme-measured.sh` runs those tests and rewrites the numbers.
//!
//! Shared by the plant, passive-foundation and FMU test crates through `#[path]`.
#![allow(dead_code)]

use std::path::PathBuf;

/// Largest relative difference between a README number and the measured value.
pub const STALE: f64 = 0.1;

/// The workspace's documentation files: README.md and every docs/*.md.
fn doc_files() -> Vec<PathBuf> {
    let mut dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    while !(dir.join("Cargo.lock").exists() && dir.join("README.md").exists()) {
        assert!(dir.pop(), "no workspace README.md above {}", env!("CARGO_MANIFEST_DIR"));
    }
    let mut files = vec![dir.join("README.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(dir.join("docs"))
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).filter(|p| p.extension().is_some_and(|x| x == "md")).collect())
        .unwrap_or_default();
    docs.sort();
    files.extend(docs);
    files
}

/// The docs' number after the marker `<!--m:key-->` (the first file that has the marker).
pub fn readme_value(key: &str) -> Option<f64> {
    let marker = format!("<!--m:{key}-->");
    let text = doc_files().into_iter().filter_map(|f| std::fs::read_to_string(f).ok()).find(|t| t.contains(&marker))?;
    let start = text.find(&marker)? + marker.len();
    let num: String = text[start..].chars().take_while(|c| c.is_ascii_digit() || "eE.+-".contains(*c)).collect();
    num.parse().ok()
}

/// README form of a number: integers as such, three significant digits between 0.01 and 1e4
/// (`0.492`, `23.1`), otherwise two in exponent form (`2.5e-7`).
pub fn format(value: f64) -> String {
    let a = value.abs();
    if value.fract() == 0.0 && a < 1e6 {
        format!("{value:.0}")
    } else if (1e-2..1e4).contains(&a) {
        let decimals = (2 - a.log10().floor() as i32).max(0) as usize;
        format!("{value:.decimals$}")
    } else {
        format!("{value:.1e}")
    }
}

/// Print `value` for the README under `key` and check the README's copy of it.
/// `HYDROARM_README_MEASURED=record` only prints (used by the rewriting script).
pub fn report(key: &str, value: f64) {
    println!("README-MEASURED {key} {}", format(value));
    if std::env::var("HYDROARM_README_MEASURED").as_deref() == Ok("record") {
        return;
    }
    let Some(readme) = readme_value(key) else {
        panic!("neither README.md nor docs/*.md has the measured number <!--m:{key}--> (run scripts/readme-measured.sh)");
    };
    let stale = if value == 0.0 { readme != 0.0 } else { ((readme - value) / value).abs() > STALE };
    assert!(!stale, "the docs say {readme:e} for {key}, the test measures {value:e}: run scripts/readme-measured.sh");
}

/// As [`report`] for a count, which the README must state exactly.
pub fn report_exact(key: &str, value: f64) {
    report(key, value);
    if std::env::var("HYDROARM_README_MEASURED").as_deref() != Ok("record") {
        assert_eq!(readme_value(key), Some(value), "docs: {key} is stale, run scripts/readme-measured.sh");
    }
}
