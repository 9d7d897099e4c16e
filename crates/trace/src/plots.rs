//! PNG figures of the paper's Fig. 9-18 quantities, every run (both controllers) on each.
//!
//! [`draw_figures`] writes into a folder, each file at a fixed size (width x height pixels):
//!
//! | file | panels | signals read (per arm prefix `A` of [`PlotSpec::arms`]) | size |
//! | --- | --- | --- | --- |
//! | `contact_state.png` | one per arm | `plant.A.tip.contact` (Boolean as 0/1; run i drawn 0.03 i higher so overlapping runs stay visible) | 1200 x 500 |
//! | `normal_force.png` | arm x (whole run, contact transient zoomed) | `plant.A.tip.F_n`, with `F_d` dashed and the settling band `F_d` +- 5 % shaded | 1200 x 800 |
//! | `tip_position.png` | arm x (Y, Z) | `plant.A.tip.y`, `plant.A.tip.z` | 1200 x 800 |
//! | `tip_velocity.png` | arm x (Y, Z) | `plant.A.tip.v_y`, `plant.A.tip.v_z` | 1200 x 800 |
//! | `tangential_error.png` | one per arm | `controller.A.error.s` (s_ref - s along the surface) | 1200 x 500 |
//! | `gust_response.png` | one per arm | `plant.A.tip.F_n - F_d` on `[t_dist - 0.2 s, t_dist + max(duration, 1 s) + 0.3 s]`, the band +- 5 % `F_d` shaded | 1200 x 500 |
//! | `metrics.png` | one row per metric | [`PlotSpec::metrics`]: paper and ours, both controllers, horizontal bars on a log scale, the value written beside each | 1200 x 900 |
//!
//! Axes: each panel's unit is scaled to its data (mm, µm, mN, mm/s: [`crate::ticks`]), tick
//! labels carry only the decimals their step needs and never read `-0`; the legend is drawn
//! in a strip under the title, outside every panel's data.
//!
//! These are exactly the signals the master must record (besides what the 3D scene of
//! [`crate::mcap_log`] needs). A missing signal is an error naming it. The output is
//! deterministic: the same traces and spec give the same bytes. Text is rasterised with
//! `ab_glyph` from the Hack font shipped by the `epaint_default_fonts` crate, by a thin
//! wrapper around plotters' bitmap backend ([`TextBitmap`]): no system font is needed, and
//! plotters' global font registry is left alone.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::mcap_log::Run;

/// One metric of the bar chart: ours (`None` = could not be computed, drawn as "n/a") and the
/// paper's Table 2 value, for both controllers.
#[derive(Clone, Debug, PartialEq)]
pub struct MetricBar {
    pub name: String,
    pub unit: String,
    pub conventional: Option<f64>,
    pub hybrid: Option<f64>,
    pub paper_conventional: f64,
    pub paper_hybrid: f64,
}

/// What the figures need besides the traces.
#[derive(Clone, Debug, PartialEq)]
pub struct PlotSpec {
    /// Arm prefixes, e.g. `arm_left`, `arm_right`.
    pub arms: Vec<String>,
    /// Desired normal force, N.
    pub f_d: f64,
    /// Disturbance onset, s.
    pub t_dist: f64,
    /// Disturbance duration, s.
    pub dist_duration: f64,
    /// The bars of `metrics.png` (the five Table 2 metrics, in this order).
    pub metrics: Vec<MetricBar>,
}

const COLORS: [RGBColor; 4] = [RGBColor(31, 119, 180), RGBColor(255, 127, 14), RGBColor(44, 160, 44), RGBColor(214, 39, 40)];
const FONT: &str = "sans-serif";
const WIDE: (u32, u32) = (1200, 500);
const TALL: (u32, u32) = (1200, 800);
const BARS: (u32, u32) = (1200, 900);
/// Height of the legend strip under the title.
const LEGEND: u32 = 30;
const BAND: RGBColor = RGBColor(200, 235, 200);

/// Plotters' bitmap backend with its own text rendering: every `draw_text` and
/// `estimate_text_size` goes through `ab_glyph` with the bundled font (any family, one
/// face), anchors and 90-degree rotations as plotters defines them; everything else is the
/// bitmap backend's.
pub struct TextBitmap<'a> {
    inner: BitMapBackend<'a>,
    font: ab_glyph::FontRef<'static>,
}

impl<'a> TextBitmap<'a> {
    pub fn new(path: &'a Path, size: (u32, u32)) -> Result<Self, String> {
        let font = ab_glyph::FontRef::try_from_slice(epaint_default_fonts::HACK_REGULAR)
            .map_err(|e| format!("the bundled Hack font: {e}"))?;
        Ok(TextBitmap { inner: BitMapBackend::new(path, size), font })
    }

    /// Width and height of `text` at `px` pixels, and the ascent (baseline below the top).
    fn layout(&self, text: &str, px: f32) -> (f32, f32, f32) {
        use ab_glyph::{Font, ScaleFont};
        let f = self.font.as_scaled(ab_glyph::PxScale::from(px));
        let mut w = 0.0;
        let mut prev = None;
        for c in text.chars() {
            let g = f.glyph_id(c);
            if let Some(p) = prev {
                w += f.kern(p, g);
            }
            w += f.h_advance(g);
            prev = Some(g);
        }
        (w, f.ascent() - f.descent(), f.ascent())
    }
}

use plotters_backend::{BackendColor, BackendCoord, BackendTextStyle, DrawingErrorKind};

impl<'a> DrawingBackend for TextBitmap<'a> {
    type ErrorType = <BitMapBackend<'a> as DrawingBackend>::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }
    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.ensure_prepared()
    }
    fn present(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.present()
    }
    fn draw_pixel(&mut self, p: BackendCoord, c: BackendColor) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_pixel(p, c)
    }
    fn draw_line<S: plotters_backend::BackendStyle>(&mut self, a: BackendCoord, b: BackendCoord, s: &S) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_line(a, b, s)
    }
    fn draw_rect<S: plotters_backend::BackendStyle>(&mut self, a: BackendCoord, b: BackendCoord, s: &S, fill: bool) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_rect(a, b, s, fill)
    }
    fn draw_path<S: plotters_backend::BackendStyle, I: IntoIterator<Item = BackendCoord>>(&mut self, path: I, s: &S) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_path(path, s)
    }
    fn draw_circle<S: plotters_backend::BackendStyle>(&mut self, c: BackendCoord, r: u32, s: &S, fill: bool) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_circle(c, r, s, fill)
    }
    fn fill_polygon<S: plotters_backend::BackendStyle, I: IntoIterator<Item = BackendCoord>>(&mut self, v: I, s: &S) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.fill_polygon(v, s)
    }
    fn blit_bitmap(&mut self, pos: BackendCoord, size: (u32, u32), src: &[u8]) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.blit_bitmap(pos, size, src)
    }
    fn estimate_text_size<T: BackendTextStyle>(&self, text: &str, style: &T) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        let (w, h, _) = self.layout(text, style.size() as f32);
        Ok((w.ceil() as u32, h.ceil() as u32))
    }
    fn draw_text<T: BackendTextStyle>(&mut self, text: &str, style: &T, pos: BackendCoord) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        use ab_glyph::{Font, ScaleFont};
        use plotters_backend::text_anchor::{HPos, VPos};
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let px = style.size() as f32;
        let (w, h, ascent) = self.layout(text, px);
        let dx = match style.anchor().h_pos {
            HPos::Left => 0.0,
            HPos::Right => -w,
            HPos::Center => -0.5 * w,
        };
        let dy = match style.anchor().v_pos {
            VPos::Top => 0.0,
            VPos::Center => -0.5 * h,
            VPos::Bottom => -h,
        };
        let trans = style.transform();
        let (bw, bh) = self.get_size();
        let font = self.font.clone();
        let scaled = font.as_scaled(ab_glyph::PxScale::from(px));
        let mut x = 0.0;
        let mut prev = None;
        let mut pixels = Vec::new();
        for c in text.chars() {
            let id = scaled.glyph_id(c);
            if let Some(p) = prev {
                x += scaled.kern(p, id);
            }
            let glyph = id.with_scale_and_position(px, ab_glyph::point(x + dx, ascent + dy));
            x += scaled.h_advance(id);
            prev = Some(id);
            if let Some(outline) = font.outline_glyph(glyph) {
                let b = outline.px_bounds();
                outline.draw(|gx, gy, coverage| {
                    if coverage > 0.0 {
                        pixels.push((b.min.x as i32 + gx as i32, b.min.y as i32 + gy as i32, coverage));
                    }
                });
            }
        }
        for (lx, ly, coverage) in pixels {
            let (tx, ty) = trans.transform(lx, ly);
            let (px, py) = (pos.0 + tx, pos.1 + ty);
            if px >= 0 && py >= 0 && (px as u32) < bw && (py as u32) < bh {
                let c = BackendColor { alpha: color.alpha * coverage.min(1.0) as f64, rgb: color.rgb };
                self.inner.draw_pixel((px, py), c)?;
            }
        }
        Ok(())
    }
}

/// Writes the figures listed in the module docs into `dir` (created if needed) and returns
/// their paths, in the table's order.
pub fn draw_figures(dir: &Path, runs: &[Run], spec: &PlotSpec) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    if runs.is_empty() {
        return Err("draw_figures: no run to plot".into());
    }
    let mut out = Vec::new();
    let col = |run: &Run, name: &str| -> Result<Vec<(f64, f64)>, String> {
        let c = run.trace.column(name).ok_or_else(|| {
            format!("plot needs signal {name}, which run {} did not record", run.label)
        })?;
        Ok(run.trace.time.iter().copied().zip(c).filter(|(_, v)| v.is_finite()).collect())
    };
    let t_end = runs.iter().filter_map(|r| r.trace.time.last().copied()).fold(0.0, f64::max).max(1e-3);
    let t_start = runs.iter().filter_map(|r| r.trace.time.first().copied()).fold(f64::INFINITY, f64::min).min(t_end);

    // One panel per arm, one signal per run.
    let per_arm = |file: &str, title: &str, signal: &str, unit: &str, extra: &dyn Fn(&str) -> Vec<Extra>,
                   window: Option<(f64, f64)>, transform: &dyn Fn(f64) -> f64, stack: f64|
     -> Result<PathBuf, String> {
        let path = dir.join(file);
        let mut panels = Vec::new();
        for arm in &spec.arms {
            let name = format!("{}", signal.replace("{A}", arm));
            let mut series = Vec::new();
            for (i, r) in runs.iter().enumerate() {
                let shift = stack * i as f64;
                let pts = col(r, &name)?.into_iter().map(|(t, v)| (t, transform(v) + shift)).collect::<Vec<_>>();
                series.push((r.label.to_string(), pts));
            }
            panels.push(Panel {
                title: format!("{arm}: {}", title.split([',', '(']).next().unwrap_or(title).trim()),
                y_label: unit.to_string(),
                series,
                extras: extra(arm),
                x_range: window.unwrap_or((t_start, t_end)),
            });
        }
        draw_panels(&path, WIDE, (1, spec.arms.len().max(1)), title, &panels)?;
        Ok(path)
    };
    let no_extra = |_: &str| Vec::new();
    let t_dist_line = |_: &str| vec![Extra::VLine(spec.t_dist)];
    out.push(per_arm("contact_state.png", "contact state, 1 = in contact (run i drawn 0.03 i higher)",
        "plant.{A}.tip.contact", "contact", &no_extra, None, &|v| v, 0.03)?);
    out.push(normal_force(dir, runs, spec, &col, (t_start, t_end))?);

    // Arm x component grids.
    let grid = |file: &str, title: &str, signals: [(&str, &str); 2], unit: &str| -> Result<PathBuf, String> {
        let path = dir.join(file);
        let mut panels = Vec::new();
        for arm in &spec.arms {
            for (sig, what) in signals {
                let name = format!("plant.{arm}.{sig}");
                let mut series = Vec::new();
                for r in runs {
                    series.push((r.label.to_string(), col(r, &name)?));
                }
                panels.push(Panel {
                    title: format!("{arm}: {what}"),
                    y_label: unit.to_string(),
                    series,
                    extras: vec![Extra::VLine(spec.t_dist)],
                    x_range: (t_start, t_end),
                });
            }
        }
        draw_panels(&path, TALL, (spec.arms.len().max(1), 2), title, &panels)?;
        Ok(path)
    };
    out.push(grid("tip_position.png", "tip position", [("tip.y", "tip Y"), ("tip.z", "tip Z")], "m")?);
    out.push(grid("tip_velocity.png", "tip velocity", [("tip.v_y", "tip velocity Y"), ("tip.v_z", "tip velocity Z")], "m/s")?);
    out.push(per_arm("tangential_error.png", "tangential tracking error s_ref - s", "controller.{A}.error.s", "m",
        &t_dist_line, None, &|v| v, 0.0)?);
    let f_d = spec.f_d;
    let w0 = spec.t_dist - 0.2;
    let w1 = (spec.t_dist + spec.dist_duration.max(1.0) + 0.3).min(t_end.max(spec.t_dist + 0.1));
    out.push(per_arm("gust_response.png", "gust response F_n - F_d", "plant.{A}.tip.F_n", "N",
        &|_| vec![Extra::Band(-0.05 * f_d, 0.05 * f_d, "+-5 % F_d".into()), Extra::VLine(spec.t_dist), Extra::VLine(spec.t_dist + spec.dist_duration),
                 Extra::HLine(0.0, String::new())],
        Some((w0.max(t_start), w1.max(w0.max(t_start) + 1e-3))), &move |v| v - f_d, 0.0)?);
    let path = dir.join("metrics.png");
    draw_metrics(&path, spec)?;
    out.push(path);
    Ok(out)
}

enum Extra {
    HLine(f64, String),
    VLine(f64),
    /// A shaded horizontal band (lo, hi) with its legend label.
    Band(f64, f64, String),
}

/// `normal_force.png`: per arm the whole run and the contact transient zoomed (from 50 ms
/// before the first contact of any run to 300 ms after it; 0.5-0.8 s if no run touches),
/// `F_d` dashed and the settling band `F_d` +- 5 % shaded on both.
fn normal_force(dir: &Path, runs: &[Run], spec: &PlotSpec, col: &dyn Fn(&Run, &str) -> Result<Vec<(f64, f64)>, String>, full: (f64, f64)) -> Result<PathBuf, String> {
    let path = dir.join("normal_force.png");
    let mut first = f64::INFINITY;
    let mut data = Vec::new();
    for arm in &spec.arms {
        let name = format!("plant.{arm}.tip.F_n");
        let mut series = Vec::new();
        for r in runs {
            let pts = col(r, &name)?;
            if let Some(&(t, _)) = pts.iter().find(|(_, v)| *v > 0.0) {
                first = first.min(t);
            }
            series.push((r.label.to_string(), pts));
        }
        data.push((arm.clone(), series));
    }
    let zoom = if first.is_finite() { ((first - 0.05).max(full.0), (first + 0.3).min(full.1)) } else { (0.5f64.max(full.0), 0.8f64.min(full.1)) };
    let zoom = if zoom.1 > zoom.0 { zoom } else { full };
    let extras = || vec![Extra::Band(0.95 * spec.f_d, 1.05 * spec.f_d, "F_d +- 5 % (settling band)".into()), Extra::HLine(spec.f_d, format!("F_d = {} N", spec.f_d)), Extra::VLine(spec.t_dist)];
    let mut panels = Vec::new();
    for (arm, series) in data {
        panels.push(Panel { title: format!("{arm}: normal force F_n"), y_label: "N".into(), series: series.clone(), extras: extras(), x_range: full });
        panels.push(Panel { title: format!("{arm}: contact transient, {:.2}-{:.2} s", zoom.0, zoom.1), y_label: "N".into(), series, extras: extras(), x_range: zoom });
    }
    draw_panels(&path, TALL, (spec.arms.len().max(1), 2), "normal force F_n (right: the contact transient zoomed)", &panels)?;
    Ok(path)
}

struct Panel {
    title: String,
    y_label: String,
    series: Vec<(String, Vec<(f64, f64)>)>,
    extras: Vec<Extra>,
    x_range: (f64, f64),
}

fn perr<E: std::fmt::Debug>(path: &Path) -> impl Fn(E) -> String + '_ {
    move |e| format!("{}: {e:?}", path.display())
}

fn se<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

fn y_range(panel: &Panel) -> (f64, f64) {
    let (x0, x1) = panel.x_range;
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for (_, pts) in &panel.series {
        for &(t, v) in pts {
            if t >= x0 && t <= x1 {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
    }
    for e in &panel.extras {
        match e {
            Extra::HLine(v, _) => {
                lo = lo.min(*v);
                hi = hi.max(*v);
            }
            Extra::Band(a, b, _) => {
                lo = lo.min(*a);
                hi = hi.max(*b);
            }
            Extra::VLine(_) => {}
        }
    }
    if !lo.is_finite() || !hi.is_finite() {
        return (-1.0, 1.0);
    }
    let pad = if hi > lo { 0.06 * (hi - lo) } else { 0.5 * hi.abs().max(1.0) };
    (lo - pad, hi + pad)
}

fn draw_panels(path: &Path, size: (u32, u32), grid: (usize, usize), title: &str, panels: &[Panel]) -> Result<(), String> {
    let e = perr(path);
    let root = TextBitmap::new(path, size)?.into_drawing_area();
    root.fill(&WHITE).map_err(&e)?;
    let root = root.titled(title, (FONT, 24)).map_err(&e)?;
    let (strip, body) = root.split_vertically(LEGEND);
    if let Some(first) = panels.first() {
        draw_legend(&strip, first).map_err(|x| format!("{}: {x}", path.display()))?;
    }
    let areas = body.split_evenly(grid);
    for (area, panel) in areas.iter().zip(panels) {
        draw_panel(area, panel).map_err(|x| format!("{}: {x}", path.display()))?;
    }
    root.present().map_err(&e)?;
    Ok(())
}

/// The legend of a figure in one row under its title: every run's colour, then the marks
/// (dashed lines, shaded band) of the first panel, outside every panel's data.
fn draw_legend(strip: &DrawingArea<TextBitmap<'_>, Shift>, p: &Panel) -> Result<(), String> {
    let mut x = 70i32;
    let y = (LEGEND / 2) as i32;
    let font = (FONT, 15).into_font().color(&BLACK).pos(plotters::style::text_anchor::Pos::new(
        plotters::style::text_anchor::HPos::Left,
        plotters::style::text_anchor::VPos::Center,
    ));
    let entry = |x: &mut i32, label: &str, mark: &dyn Fn(i32) -> Result<(), String>| -> Result<(), String> {
        mark(*x)?;
        strip.draw(&Text::new(label.to_string(), (*x + 30, y), font.clone())).map_err(se)?;
        let (w, _) = strip.estimate_text_size(label, &TextStyle::from((FONT, 15).into_font())).map_err(se)?;
        *x += 30 + w as i32 + 28;
        Ok(())
    };
    for (i, (label, _)) in p.series.iter().enumerate() {
        let c = COLORS[i % COLORS.len()];
        entry(&mut x, label, &|x| strip.draw(&PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(3))).map_err(se))?;
    }
    for ex in &p.extras {
        match ex {
            Extra::HLine(_, label) if !label.is_empty() => {
                entry(&mut x, label, &|x| {
                    for k in 0..3 {
                        strip.draw(&PathElement::new(vec![(x + 9 * k, y), (x + 9 * k + 5, y)], BLACK.stroke_width(1))).map_err(se)?;
                    }
                    Ok(())
                })?;
            }
            Extra::Band(_, _, label) => {
                entry(&mut x, label, &|x| strip.draw(&Rectangle::new([(x, y - 7), (x + 24, y + 7)], BAND.filled())).map_err(se))?;
            }
            Extra::VLine(_) => {}
            Extra::HLine(..) => {}
        }
    }
    if p.extras.iter().any(|e| matches!(e, Extra::VLine(_))) {
        let grey = RGBColor(120, 120, 120);
        entry(&mut x, "disturbance onset / end", &|x| {
            for k in 0..3 {
                strip.draw(&PathElement::new(vec![(x + 9 * k, y), (x + 9 * k + 4, y)], grey.stroke_width(1))).map_err(se)?;
            }
            Ok(())
        })?;
    }
    Ok(())
}

fn draw_panel(area: &DrawingArea<TextBitmap<'_>, Shift>, p: &Panel) -> Result<(), String> {
    let (x0, x1) = p.x_range;
    let (y0, y1) = y_range(p);
    // The unit scaled to the data (e.g. m -> µm), the values with it.
    let (k, unit) = crate::ticks::scale_for(&p.y_label, y0.abs().max(y1.abs()));
    let (y0, y1) = (k * y0, k * y1);
    let (nx, ny) = (8usize, 6usize);
    let (dx, dy) = (crate::ticks::axis_decimals((x0, x1), nx), crate::ticks::axis_decimals((y0, y1), ny));
    let mut chart = ChartBuilder::on(area)
        .caption(&p.title, (FONT, 18))
        .margin(10)
        .x_label_area_size(42)
        .y_label_area_size(78)
        .build_cartesian_2d(x0..x1, y0..y1).map_err(se)?;
    chart
        .configure_mesh()
        .x_labels(nx)
        .y_labels(ny)
        .x_label_formatter(&|v| crate::ticks::tick(*v, dx))
        .y_label_formatter(&|v| crate::ticks::tick(*v, dy))
        .x_desc("t [s]")
        .y_desc(format!("[{unit}]"))
        .label_style((FONT, 14))
        .axis_desc_style((FONT, 15))
        .light_line_style(RGBColor(235, 235, 235))
        .draw().map_err(se)?;
    for ex in &p.extras {
        if let Extra::Band(a, b, _) = ex {
            chart.draw_series(std::iter::once(Rectangle::new([(x0, k * a), (x1, k * b)], BAND.filled()))).map_err(se)?;
        }
    }
    for ex in &p.extras {
        match ex {
            Extra::HLine(v, _) => {
                chart.draw_series(DashedLineSeries::new(vec![(x0, k * v), (x1, k * v)], 8, 5, BLACK.stroke_width(1))).map_err(se)?;
            }
            Extra::VLine(v) if *v > x0 && *v < x1 => {
                chart.draw_series(DashedLineSeries::new(vec![(*v, y0), (*v, y1)], 4, 4, RGBColor(120, 120, 120).stroke_width(1))).map_err(se)?;
            }
            _ => {}
        }
    }
    for (i, (_, pts)) in p.series.iter().enumerate() {
        let c = COLORS[i % COLORS.len()];
        let visible = pts.iter().copied().filter(|&(t, _)| t >= x0 && t <= x1).map(|(t, v)| (t, k * v));
        chart.draw_series(LineSeries::new(visible, c.stroke_width(2))).map_err(se)?;
    }
    Ok(())
}

/// One row per metric with four horizontal bars on a log scale: paper conventional, paper
/// hybrid, ours conventional, ours hybrid, each named on the axis and its value written at
/// its end ("n/a" for `None`, "0" for a zero, which a log axis cannot show).
fn draw_metrics(path: &Path, spec: &PlotSpec) -> Result<(), String> {
    let e = perr(path);
    let root = TextBitmap::new(path, BARS)?.into_drawing_area();
    root.fill(&WHITE).map_err(&e)?;
    let root = root
        .titled("Table 2 metrics (mean of the arms): the paper's and ours, log scale", (FONT, 24))
        .map_err(&e)?;
    let areas = root.split_evenly((spec.metrics.len().max(1), 1));
    for (area, m) in areas.iter().zip(&spec.metrics) {
        draw_bars(area, m).map_err(|x| format!("{}: {x}", path.display()))?;
    }
    root.present().map_err(&e)?;
    Ok(())
}

const BAR_NAMES: [&str; 4] = ["paper, conventional", "paper, hybrid", "ours, conventional", "ours, hybrid"];

/// The decades a log axis over the positive `values` spans: from the decade below the
/// smallest to the one above the largest (1e-1..1e1 if none is positive).
pub fn log_range(values: &[f64]) -> (f64, f64) {
    let pos: Vec<f64> = values.iter().copied().filter(|v| v.is_finite() && *v > 0.0).collect();
    if pos.is_empty() {
        return (0.1, 10.0);
    }
    let lo = pos.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = pos.iter().copied().fold(0.0, f64::max);
    (10f64.powf(lo.log10().floor()), 10f64.powf((hi.log10() + 0.35).ceil()))
}

fn draw_bars(area: &DrawingArea<TextBitmap<'_>, Shift>, m: &MetricBar) -> Result<(), String> {
    let bars: [(Option<f64>, RGBColor); 4] = [
        (Some(m.paper_conventional), RGBColor(158, 202, 225)),
        (Some(m.paper_hybrid), RGBColor(253, 190, 133)),
        (m.conventional, COLORS[0]),
        (m.hybrid, COLORS[1]),
    ];
    let values: Vec<f64> = bars.iter().filter_map(|b| b.0).collect();
    let (lo, hi) = log_range(&values);
    let title = if m.unit.is_empty() || m.unit == "1" { format!("{} (relative to F_d)", m.name) } else { format!("{} [{}]", m.name, m.unit) };
    let mut chart = ChartBuilder::on(area)
        .caption(title, (FONT, 16))
        .margin(6)
        .margin_right(40)
        .x_label_area_size(24)
        .y_label_area_size(170)
        .build_cartesian_2d((lo..hi).log_scale(), -0.5f64..3.5f64).map_err(se)?;
    chart
        .configure_mesh()
        .disable_y_mesh()
        .y_labels(4)
        .y_label_formatter(&|v| {
            let i = v.round();
            if (v - i).abs() < 1e-6 && (0.0..=3.0).contains(&i) { BAR_NAMES[3 - i as usize].to_string() } else { String::new() }
        })
        .x_label_formatter(&|v| decade(*v))
        .label_style((FONT, 13))
        .light_line_style(RGBColor(235, 235, 235))
        .draw().map_err(se)?;
    for (i, (v, colour)) in bars.iter().enumerate() {
        // row 3 at the top: the order of BAR_NAMES from top to bottom
        let y = (3 - i) as f64;
        let text = match v {
            Some(v) if v.is_finite() && *v > 0.0 => {
                chart.draw_series(std::iter::once(Rectangle::new([(lo, y - 0.32), (*v, y + 0.32)], colour.filled()))).map_err(se)?;
                format_value(*v)
            }
            Some(v) if *v == 0.0 => "0".to_string(),
            Some(v) if v.is_finite() => format!("{} (negative: not on a log axis)", format_value(*v)),
            _ => "n/a".to_string(),
        };
        let at = v.filter(|v| v.is_finite() && *v > 0.0).unwrap_or(lo);
        chart.draw_series(std::iter::once(Text::new(
            format!(" {text}"),
            (at, y),
            (FONT, 13).into_font().color(&BLACK).pos(plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Left,
                plotters::style::text_anchor::VPos::Center,
            )),
        ))).map_err(se)?;
    }
    Ok(())
}

/// A log axis tick: a power of ten as `0.01`, `1`, `100` (1e-4 below 0.001, 1e4 above
/// 1000), anything else as [`format_value`].
fn decade(v: f64) -> String {
    let e = v.log10().round();
    if v > 0.0 && (v.log10() - e).abs() < 1e-9 {
        match e as i32 {
            e @ -3..=-1 => format!("{:.*}", (-e) as usize, v),
            e @ 0..=3 => format!("{}", 10i64.pow(e as u32)),
            e => format!("1e{e}"),
        }
    } else {
        format_value(v)
    }
}

fn format_value(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if a >= 100.0 {
        format!("{v:.0}")
    } else if a >= 1.0 {
        format!("{v:.2}")
    } else if a >= 0.01 {
        format!("{v:.3}")
    } else {
        format!("{v:.2e}")
    }
}
