//! Forest plots of the ablation study: for one metric, one row per controller with its
//! paired median improvement against a baseline and the 95 % bootstrap interval
//! ([`crate::stats::paired_comparison`]), a vertical line at 0, a shaded band of
//! `+- resolution` (improvements inside it do not matter in practice), the verdict by colour
//! (green better, red worse, grey indistinguishable), the numbers beside each row, the unit
//! on the axis and the legend below the axis, outside the data.
//!
//! Tick labels are engineering-style: the axis is scaled by a power of 1000 chosen from the
//! largest magnitude shown, the prefix goes into the unit (`ms`, `mN`, `um`) or, for units
//! without prefixes (`%`, `1`), a factor `x 1e-3` into the axis label; labels carry no
//! trailing zeros and never read `-0`. The image is [`forest_plot_size`] pixels. Text goes
//! through the trace crate's [`TextBitmap`] (bundled font): the same rows give the same bytes.

use crate::stats::Verdict;
use hydroarm_trace::plots::TextBitmap;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::path::Path;

/// One controller's row: the improvement (baseline - candidate; > 0 is better) and its 95 %
/// interval, in the metric's unit.
pub struct ForestRow {
    pub label: String,
    pub median: f64,
    pub lo: f64,
    pub hi: f64,
    pub verdict: Verdict,
}

const FONT: &str = "sans-serif";
const GREEN: RGBColor = RGBColor(26, 150, 65);
const RED: RGBColor = RGBColor(215, 48, 39);
const GREY: RGBColor = RGBColor(120, 120, 120);
const BAND: RGBColor = RGBColor(222, 222, 222);

/// Width of every forest plot, px.
pub const WIDTH: u32 = 1100;
/// Height of one row, px.
pub const ROW_HEIGHT: u32 = 40;
/// Height besides the rows (title, axis, legend), px.
pub const FRAME_HEIGHT: u32 = 190;

/// The image size for `rows` rows: `WIDTH` x (`FRAME_HEIGHT` + `ROW_HEIGHT` max(rows, 1)).
pub fn forest_plot_size(rows: usize) -> (u32, u32) {
    (WIDTH, FRAME_HEIGHT + ROW_HEIGHT * rows.max(1) as u32)
}

fn colour(v: Verdict) -> RGBColor {
    match v {
        Verdict::Better => GREEN,
        Verdict::Worse => RED,
        Verdict::Indistinguishable => GREY,
    }
}

/// The power of 1000 (as an exponent of 10) that brings `max_abs` into `[1, 1000)`; 0 for 0
/// or non-finite values.
pub fn engineering_exponent(max_abs: f64) -> i32 {
    if !(max_abs.is_finite() && max_abs > 0.0) {
        return 0;
    }
    3 * (max_abs.log10() / 3.0).floor() as i32
}

/// `v` scaled by `10^-exp`, with at most `decimals` decimals, trailing zeros dropped, and no
/// negative zero.
pub fn engineering_label(v: f64, exp: i32, decimals: usize) -> String {
    let x = v / 10f64.powi(exp);
    let mut s = format!("{x:.decimals$}");
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if s == "-0" {
        s = "0".into();
    }
    s
}

/// The unit with the prefix of `10^exp`, or the unit and a factor if it takes no prefix.
fn scaled_unit(unit: &str, exp: i32) -> String {
    if exp == 0 {
        return unit.to_string();
    }
    let prefix = match exp {
        -12 => Some("p"),
        -9 => Some("n"),
        -6 => Some("u"),
        -3 => Some("m"),
        3 => Some("k"),
        6 => Some("M"),
        _ => None,
    };
    let prefixable = matches!(unit, "s" | "N" | "m" | "N.s" | "N m" | "Nm" | "W" | "J" | "Pa");
    match prefix {
        Some(p) if prefixable => format!("{p}{unit}"),
        _ if unit.is_empty() || unit == "1" => format!("x 1e{exp}"),
        _ => format!("x 1e{exp} {unit}"),
    }
}

fn value_text(v: f64, exp: i32) -> String {
    if v.is_finite() {
        engineering_label(v, exp, 3)
    } else {
        "n/a".into()
    }
}

/// Writes the forest plot of one metric to `path` (PNG, [`forest_plot_size`] pixels).
/// Errors on no rows, a negative or non-finite resolution, or a file that cannot be written.
/// A row whose median or interval is not finite is drawn as "n/a" without marks.
pub fn forest_plot(path: &Path, title: &str, unit: &str, rows: &[ForestRow], resolution: f64) -> Result<(), String> {
    if rows.is_empty() {
        return Err(format!("{}: no rows to plot", path.display()));
    }
    if !(resolution.is_finite() && resolution >= 0.0) {
        return Err(format!("{}: the resolution must be finite and >= 0, not {resolution}", path.display()));
    }
    let e = |x: &dyn std::fmt::Debug| format!("{}: {x:?}", path.display());
    // The x range: every finite value, 0 and the band, padded by 8 %.
    let mut lo = -resolution;
    let mut hi = resolution;
    for r in rows {
        for v in [r.median, r.lo, r.hi] {
            if v.is_finite() {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
    }
    if hi - lo <= 0.0 {
        (lo, hi) = (-1.0, 1.0);
    }
    let pad = 0.08 * (hi - lo);
    let (x0, x1) = (lo - pad, hi + pad);
    let exp = engineering_exponent(x0.abs().max(x1.abs()));
    // Decimals of the scaled tick labels: enough for a tenth of the span.
    let span = (x1 - x0) / 10f64.powi(exp);
    let decimals = (1.0 - (span / 10.0).log10().floor()).clamp(0.0, 6.0) as usize;
    let axis_unit = scaled_unit(unit, exp);

    let size = forest_plot_size(rows.len());
    let root = TextBitmap::new(path, size)?.into_drawing_area();
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let root = root.titled(title, (FONT, 22)).map_err(|x| e(&x))?;
    // The legend's strip (two lines) below the axis.
    let (main, legend) = root.split_vertically(root.dim_in_pixel().1 - 74);
    let label_width = rows.iter().map(|r| r.label.chars().count()).max().unwrap_or(0) as u32 * 9 + 20;
    let label_width = label_width.clamp(80, 360);
    let (left, rest) = main.split_horizontally(label_width);
    let (plot, numbers) = rest.split_horizontally(rest.dim_in_pixel().0 - 230);

    let n = rows.len() as f64;
    let mut chart = ChartBuilder::on(&plot)
        .margin_top(10)
        .margin_right(16)
        .x_label_area_size(56)
        .build_cartesian_2d(x0..x1, 0.0..n)
        .map_err(|x| e(&x))?;
    let desc = if axis_unit.is_empty() { "improvement over the baseline (baseline - candidate; > 0: better)".to_string() } else { format!("improvement over the baseline (baseline - candidate; > 0: better) [{axis_unit}]") };
    chart
        .configure_mesh()
        .disable_y_mesh()
        .y_labels(0)
        .x_labels(8)
        .x_label_formatter(&|v| engineering_label(*v, exp, decimals))
        .x_desc(desc)
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 15))
        .light_line_style(RGBColor(238, 238, 238))
        .bold_line_style(RGBColor(225, 225, 225))
        .draw()
        .map_err(|x| e(&x))?;
    if resolution > 0.0 {
        chart.draw_series(std::iter::once(Rectangle::new([(-resolution, 0.0), (resolution, n)], BAND.filled()))).map_err(|x| e(&x))?;
    }
    chart.draw_series(LineSeries::new([(0.0, 0.0), (0.0, n)], BLACK.stroke_width(2))).map_err(|x| e(&x))?;
    // Row k from the top at y = n - k - 1/2.
    let y_of = |k: usize| n - k as f64 - 0.5;
    let cap = 0.18;
    for (k, r) in rows.iter().enumerate() {
        let y = y_of(k);
        let c = colour(r.verdict);
        if r.lo.is_finite() && r.hi.is_finite() {
            let style = c.stroke_width(3);
            chart.draw_series(LineSeries::new([(r.lo, y), (r.hi, y)], style)).map_err(|x| e(&x))?;
            for x in [r.lo, r.hi] {
                chart.draw_series(LineSeries::new([(x, y - cap), (x, y + cap)], style)).map_err(|x| e(&x))?;
            }
        }
        if r.median.is_finite() {
            chart.draw_series(std::iter::once(Circle::new((r.median, y), 6, c.filled()))).map_err(|x| e(&x))?;
        }
    }
    // Row labels (left, right-aligned at the plotting area) and numbers (right), at the
    // rows' pixel heights.
    let area_top = plot.get_base_pixel().1;
    let left_top = left.get_base_pixel().1;
    let num_top = numbers.get_base_pixel().1;
    let lstyle = (FONT, 15).into_font().color(&BLACK).pos(Pos::new(HPos::Right, VPos::Center));
    let nstyle = (FONT, 14).into_font().color(&BLACK).pos(Pos::new(HPos::Left, VPos::Center));
    numbers
        .draw(&Text::new(format!("median [95 % interval] {}", if axis_unit.is_empty() { String::new() } else { format!("[{axis_unit}]") }), (8, 14), (FONT, 13).into_font().color(&BLACK).pos(Pos::new(HPos::Left, VPos::Center))))
        .map_err(|x| e(&x))?;
    for (k, r) in rows.iter().enumerate() {
        let (_, py) = chart.backend_coord(&(x0, y_of(k)));
        let y = py - area_top;
        left.draw(&Text::new(r.label.clone(), (label_width as i32 - 8, y + area_top - left_top), lstyle.clone())).map_err(|x| e(&x))?;
        let text = format!("{} [{}, {}]", value_text(r.median, exp), value_text(r.lo, exp), value_text(r.hi, exp));
        numbers.draw(&Text::new(text, (8, y + area_top - num_top), nstyle.clone().color(&colour(r.verdict)))).map_err(|x| e(&x))?;
    }
    // The legend, below the axis.
    // Two lines of two items, the second column at a fixed offset.
    let items: [(RGBColor, String); 4] = [
        (GREEN, "better: interval > 0 and median > resolution".into()),
        (RED, "worse: interval < 0 and -median > resolution".into()),
        (GREY, "indistinguishable: otherwise".into()),
        (BAND, format!("+- resolution ({} {}); black line: 0", engineering_label(resolution, exp, 6), axis_unit)),
    ];
    for (i, (c, text)) in items.iter().enumerate() {
        let x = label_width as i32 + if i % 2 == 0 { 0 } else { 430 };
        let y = 14 + 30 * (i / 2) as i32;
        legend.draw(&Rectangle::new([(x, y), (x + 18, y + 18)], c.filled())).map_err(|x| e(&x))?;
        legend.draw(&Text::new(text.clone(), (x + 26, y + 9), (FONT, 14).into_font().color(&BLACK).pos(Pos::new(HPos::Left, VPos::Center)))).map_err(|x| e(&x))?;
    }
    root.present().map_err(|x| e(&x))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Width and height from a PNG's IHDR chunk (bytes 16..24, big-endian).
    fn png_size(path: &Path) -> (u32, u32) {
        let b = std::fs::read(path).unwrap();
        assert_eq!(&b[..8], b"\x89PNG\r\n\x1a\n", "not a PNG");
        assert_eq!(&b[12..16], b"IHDR");
        (u32::from_be_bytes(b[16..20].try_into().unwrap()), u32::from_be_bytes(b[20..24].try_into().unwrap()))
    }

    fn rows() -> Vec<ForestRow> {
        vec![
            ForestRow { label: "C1 conventional, tuned".into(), median: 2.1e-5, lo: 0.8e-5, hi: 3.3e-5, verdict: Verdict::Better },
            ForestRow { label: "C2 + force integral".into(), median: -4.0e-5, lo: -6.5e-5, hi: -1.5e-5, verdict: Verdict::Worse },
            ForestRow { label: "C4 tau_IC + tau_H".into(), median: 0.2e-5, lo: -0.9e-5, hi: 1.1e-5, verdict: Verdict::Indistinguishable },
            ForestRow { label: "C5 full hybrid".into(), median: f64::NAN, lo: f64::NAN, hi: f64::NAN, verdict: Verdict::Indistinguishable },
        ]
    }

    #[test]
    fn writes_a_png_of_the_documented_size() {
        let dir = std::env::temp_dir().join(format!("hydroarm-forest-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("force_error.png");
        forest_plot(&path, "force-tracking error: improvement against C0 (held-out draws)", "N", &rows(), 1e-5).unwrap();
        // 4 rows: 1100 x (190 + 4 * 40) = 1100 x 350.
        assert_eq!(forest_plot_size(4), (1100, 350));
        assert_eq!(png_size(&path), (1100, 350));
        // Deterministic: the same rows give the same bytes.
        let again = dir.join("again.png");
        forest_plot(&again, "force-tracking error: improvement against C0 (held-out draws)", "N", &rows(), 1e-5).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), std::fs::read(&again).unwrap());
        let two = dir.join("settling.png");
        forest_plot(&two, "settling time against the reference", "s", &rows()[..2], 1e-3).unwrap();
        assert_eq!(png_size(&two), (1100, 270));
        if std::env::var_os("HYDROARM_KEEP_PLOTS").is_none() {
            let _ = std::fs::remove_dir_all(&dir);
        } else {
            println!("plots in {}", dir.display());
        }
    }

    #[test]
    fn bad_input_is_an_error() {
        let p = std::env::temp_dir().join("hydroarm-forest-never-written.png");
        assert!(forest_plot(&p, "t", "N", &[], 0.1).unwrap_err().contains("no rows"));
        assert!(forest_plot(&p, "t", "N", &rows(), -1.0).unwrap_err().contains("resolution"));
        assert!(forest_plot(&p, "t", "N", &rows(), f64::NAN).unwrap_err().contains("resolution"));
    }

    #[test]
    fn engineering_tick_labels() {
        // 8e-5 on an axis reaching 7.3e-5: exponent -6, "80", not "0.00008".
        assert_eq!(engineering_exponent(7.3e-5), -6);
        assert_eq!(engineering_label(8e-5, -6, 2), "80");
        assert_eq!(engineering_label(2.5e-5, -6, 2), "25");
        assert_eq!(engineering_exponent(0.37), -3);
        assert_eq!(engineering_exponent(3.7), 0);
        assert_eq!(engineering_exponent(1.0), 0);
        assert_eq!(engineering_exponent(999.0), 0);
        assert_eq!(engineering_exponent(1000.0), 3);
        assert_eq!(engineering_exponent(0.0), 0);
        // No negative zero, trailing zeros dropped.
        assert_eq!(engineering_label(-1e-12, 0, 2), "0");
        assert_eq!(engineering_label(-0.0, -3, 1), "0");
        assert_eq!(engineering_label(0.30000000000000004, 0, 3), "0.3");
        assert_eq!(engineering_label(-1.5e-3, -3, 2), "-1.5");
        assert_eq!(scaled_unit("N", -6), "uN");
        assert_eq!(scaled_unit("s", -3), "ms");
        assert_eq!(scaled_unit("%", -3), "x 1e-3 %");
        assert_eq!(scaled_unit("1", -3), "x 1e-3");
        assert_eq!(scaled_unit("N", 0), "N");
    }
}
