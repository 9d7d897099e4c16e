//! PNG figures of a sweep's result document (what `hydroarm sweep` writes, `sweep::summarize`):
//!
//! | file | what |
//! | --- | --- |
//! | `<comparison>/improvement.png` | one panel per Table 2 metric: histogram of the per-draw improvement `(c - h) / c` in %, the paper's improvement and 0 as vertical lines |
//! | `<comparison>/metrics.png` | one panel per metric: histograms of the conventional (blue) and hybrid (orange) values |
//! | `win_fraction.png` | per metric and comparison, the fraction of draws the hybrid wins |
//!
//! `<comparison>` is the comparison's name with spaces as underscores. 30 bins between the
//! 1st and 99th percentiles (min and max below 100 values); values outside count in the
//! edge bins. Text goes through the trace crate's [`TextBitmap`] (bundled font), so the
//! same document gives the same bytes.

use crate::metrics::TABLE2;
use hydroarm_trace::plots::TextBitmap;
use plotters::prelude::*;
use serde_json::Value as Json;
use std::path::{Path, PathBuf};

const BLUE: RGBColor = RGBColor(31, 119, 180);
const ORANGE: RGBColor = RGBColor(255, 127, 14);
const GREEN: RGBColor = RGBColor(44, 160, 44);
const FONT: &str = "sans-serif";
const BINS: usize = 30;

fn err<E: std::fmt::Debug>(path: &Path) -> impl Fn(E) -> String + '_ {
    move |e| format!("{}: {e:?}", path.display())
}

/// The histogram range of `v`: 1st-99th percentile (min-max below 100 values), widened
/// when degenerate.
fn range(v: &[f64]) -> (f64, f64) {
    let mut s: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    s.sort_by(f64::total_cmp);
    if s.is_empty() {
        return (0.0, 1.0);
    }
    let (lo, hi) = if s.len() >= 100 { (crate::stats::quantile(&s, 0.01), crate::stats::quantile(&s, 0.99)) } else { (s[0], s[s.len() - 1]) };
    if hi > lo {
        (lo, hi)
    } else {
        let w = lo.abs().max(1e-12) * 0.05;
        (lo - w, hi + w)
    }
}

fn counts(v: &[f64], (lo, hi): (f64, f64)) -> Vec<u32> {
    let mut c = vec![0u32; BINS];
    for &x in v.iter().filter(|x| x.is_finite()) {
        let k = (((x - lo) / (hi - lo)) * BINS as f64).floor().clamp(0.0, (BINS - 1) as f64) as usize;
        c[k] += 1;
    }
    c
}

fn series(doc: &Json, preset: &str, key: &str) -> Vec<f64> {
    doc["results"].as_array().into_iter().flatten().filter(|r| r["status"] == "ok").filter_map(|r| r["presets"][preset]["metrics"][key].as_f64()).collect()
}

fn improvements(doc: &Json, conv: &str, hyb: &str, key: &str) -> Vec<f64> {
    doc["results"]
        .as_array()
        .into_iter()
        .flatten()
        .filter(|r| r["status"] == "ok")
        .filter_map(|r| {
            let c = r["presets"][conv]["metrics"][key].as_f64()?;
            let h = r["presets"][hyb]["metrics"][key].as_f64()?;
            (c != 0.0).then(|| 100.0 * (c - h) / c)
        })
        .collect()
}

/// Draws one histogram panel: `sets` of (values, colour) over one range, `lines` as vertical
/// (x, colour) markers.
fn panel(area: &DrawingArea<TextBitmap<'_>, plotters::coord::Shift>, title: &str, sets: &[(&[f64], RGBColor)], lines: &[(f64, RGBColor)]) -> Result<(), String> {
    let all: Vec<f64> = sets.iter().flat_map(|s| s.0.iter().copied()).collect();
    if all.is_empty() {
        area.draw(&Text::new(format!("{title}: no values"), (20, 40), (FONT, 16))).map_err(|e| format!("{e:?}"))?;
        return Ok(());
    }
    let (lo, hi) = range(&all);
    // Every marker (0, the paper's improvement) on the axis: the range widened to hold it.
    let (lo, hi) = lines.iter().filter(|l| l.0.is_finite()).fold((lo, hi), |(a, b), &(x, _)| (a.min(x), b.max(x)));
    let pad = 0.03 * (hi - lo);
    let (lo, hi) = (lo - pad, hi + pad);
    let hs: Vec<Vec<u32>> = sets.iter().map(|s| counts(s.0, (lo, hi))).collect();
    let top = hs.iter().flatten().copied().max().unwrap_or(1).max(1) as f64 * 1.1;
    let dx = hydroarm_trace::ticks::axis_decimals((lo, hi), 5);
    let mut chart = ChartBuilder::on(area)
        .caption(title, (FONT, 16))
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(56)
        .build_cartesian_2d(lo..hi, 0.0..top)
        .map_err(|e| format!("{e:?}"))?;
    // Counts are whole numbers: only integer ticks are labelled, on an axis named "draws".
    chart
        .configure_mesh()
        .x_labels(5)
        .y_labels(5)
        .x_label_formatter(&|v| hydroarm_trace::ticks::tick(*v, dx))
        .y_label_formatter(&|v| if (v - v.round()).abs() < 1e-9 { format!("{}", v.round() as i64) } else { String::new() })
        .y_desc("draws")
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 13))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(|e| format!("{e:?}"))?;
    let w = (hi - lo) / BINS as f64;
    for (h, (_, colour)) in hs.iter().zip(sets) {
        let style = colour.mix(if sets.len() > 1 { 0.5 } else { 0.8 }).filled();
        chart
            .draw_series(h.iter().enumerate().filter(|(_, &c)| c > 0).map(|(k, &c)| Rectangle::new([(lo + k as f64 * w, 0.0), (lo + (k + 1) as f64 * w, c as f64)], style)))
            .map_err(|e| format!("{e:?}"))?;
    }
    for &(x, colour) in lines {
        if x.is_finite() && x >= lo && x <= hi {
            chart.draw_series(LineSeries::new([(x, 0.0), (x, top)], colour.stroke_width(2))).map_err(|e| format!("{e:?}"))?;
        }
    }
    Ok(())
}

fn slug(name: &str) -> String {
    name.chars().map(|c| if c.is_ascii_alphanumeric() || c == '-' { c } else { '_' }).collect()
}

/// Writes the figures listed in the module docs into `dir` and returns their paths.
pub fn draw_sweep(dir: &Path, doc: &Json) -> Result<Vec<PathBuf>, String> {
    let mut out = Vec::new();
    let comparisons: Vec<&Json> = doc["summary"]["comparisons"].as_array().into_iter().flatten().collect();
    for c in &comparisons {
        let name = c["name"].as_str().unwrap_or("comparison");
        let (conv, hyb) = (c["conventional"].as_str().unwrap_or(""), c["hybrid"].as_str().unwrap_or(""));
        let sub = dir.join(slug(name));
        std::fs::create_dir_all(&sub).map_err(|e| format!("{}: {e}", sub.display()))?;
        let path = sub.join("improvement.png");
        {
            let root = TextBitmap::new(&path, (1500, 420))?.into_drawing_area();
            root.fill(&WHITE).map_err(err(&path))?;
            let root = root
                .titled(&format!("{name}: improvement (c - h) / c per draw [%], {} draws; black line: 0, green line: the paper's", doc["summary"]["ok"]), (FONT, 20))
                .map_err(err(&path))?;
            for (area, (key, label, _, pc, ph)) in root.split_evenly((1, TABLE2.len())).iter().zip(TABLE2) {
                let v = improvements(doc, conv, hyb, key);
                panel(area, label, &[(&v, BLUE)], &[(0.0, BLACK), (100.0 * (pc - ph) / pc, GREEN)]).map_err(|e| format!("{}: {e}", path.display()))?;
            }
            root.present().map_err(err(&path))?;
        }
        out.push(path);
        let path = sub.join("metrics.png");
        {
            let root = TextBitmap::new(&path, (1500, 420))?.into_drawing_area();
            root.fill(&WHITE).map_err(err(&path))?;
            let root = root.titled(&format!("{name}: metric values per draw, conventional ({conv}, blue) and hybrid ({hyb}, orange)"), (FONT, 20)).map_err(err(&path))?;
            for (area, (key, label, unit, _, _)) in root.split_evenly((1, TABLE2.len())).iter().zip(TABLE2) {
                let (a, b) = (series(doc, conv, key), series(doc, hyb, key));
                panel(area, &format!("{label} [{unit}]"), &[(&a, BLUE), (&b, ORANGE)], &[]).map_err(|e| format!("{}: {e}", path.display()))?;
            }
            root.present().map_err(err(&path))?;
        }
        out.push(path);
    }
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = dir.join("win_fraction.png");
    {
        let root = TextBitmap::new(&path, (1200, 500))?.into_drawing_area();
        root.fill(&WHITE).map_err(err(&path))?;
        let title: Vec<String> = comparisons.iter().enumerate().map(|(k, c)| format!("{} ({})", c["name"].as_str().unwrap_or(""), ["blue", "orange", "green", "red"][k % 4])).collect();
        let root = root.titled(&format!("fraction of draws the hybrid wins: {}", title.join(", ")), (FONT, 20)).map_err(err(&path))?;
        let n = comparisons.len().max(1) as f64;
        let mut chart = ChartBuilder::on(&root)
            .margin(16)
            .x_label_area_size(34)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..TABLE2.len() as f64, 0.0..1.05)
            .map_err(err(&path))?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(TABLE2.len() * 2 + 1)
            .x_label_formatter(&|x| {
                let k = (x - 0.5).round();
                if (x - 0.5 - k).abs() < 1e-9 && k >= 0.0 && (k as usize) < TABLE2.len() {
                    TABLE2[k as usize].1.to_string()
                } else {
                    String::new()
                }
            })
            .y_desc("win fraction")
            .label_style((FONT, 13))
            .draw()
            .map_err(err(&path))?;
        chart.draw_series(LineSeries::new([(0.0, 0.5), (TABLE2.len() as f64, 0.5)], BLACK.mix(0.4))).map_err(err(&path))?;
        let colours = [BLUE, ORANGE, GREEN, RGBColor(214, 39, 40)];
        for (k, c) in comparisons.iter().enumerate() {
            for (m, metric) in c["metrics"].as_array().into_iter().flatten().enumerate() {
                let Some(f) = metric["win_fraction"].as_f64() else { continue };
                let x0 = m as f64 + 0.1 + 0.8 * k as f64 / n;
                let x1 = x0 + 0.8 / n - 0.02;
                chart.draw_series(std::iter::once(Rectangle::new([(x0, 0.0), (x1, f)], colours[k % 4].filled()))).map_err(err(&path))?;
                chart
                    .draw_series(std::iter::once(Text::new(format!("{:.0} %", 100.0 * f), (x0, f + 0.04), (FONT, 13).into_font())))
                    .map_err(err(&path))?;
            }
        }
        root.present().map_err(err(&path))?;
    }
    out.push(path);
    Ok(out)
}
