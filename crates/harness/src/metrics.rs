//! The Table 2 metrics of one arm, on sampled signals (definitions also in the README, "Table 2: the harness" / "Metrics").
//!
//! `F_n` is the measured normal contact force, `F_d` the desired force, `t_c` the first
//! sample with `F_n > 0`, `t_dist` the disturbance onset, `T` the end of the run:
//!
//! * settling time: the smallest `t_s - t_c` such that `|F_n - F_d| <= 5 % F_d` for every
//!   sample in `[t_s, t_dist)`, `t_s` a sample time;
//! * overshoot: `100 (max F_n on [t_c, t_dist) - F_d) / F_d`, 0 if never above `F_d`;
//! * force-tracking error: RMS of `F_n - F_d` over the samples in `[t_c + 0.5 s, t_dist)`;
//! * trajectory-tracking error: RMS of the tangential tip-position error over `[t_c, T]`;
//! * maximum disturbance response: `max |F_n - F_d|` over `[t_dist, t_dist + 1 s]` / `F_d`;
//! * ITAE (paper Eq. 7): `int t |e(t)| dt` over `[t_c, T]` (trapezoidal rule), of the force
//!   error `F_n - F_d` and of the tangential position error.
//!
//! The definitions fixed for the ablation study (issue #23; `docs/metrics.md`), beside the
//! paper's, with `F_ref` the controller's recorded force reference (`A.F_ref.n`), `t_g =
//! t_dist + D` the gust's end (`D` = the plant's `gust.duration`) and `t_pre` the end of the
//! pre-disturbance window (`t_dist`, or past the end of the run without a disturbance):
//!
//! * reference settling time: the paper's settling rule applied to the reference: the
//!   smallest `t_r - t_c` such that `|F_ref - F_d| <= 5 % F_d` on `[t_r, t_pre)`;
//! * settling time against the reference: the smallest `t_s - t_r`, `t_s >= t_r` a sample
//!   time, such that `|F_n - F_ref| <= 5 % F_d` on `[t_s, t_pre)`; 0 if the force already
//!   follows the reference that closely when the reference settles (so a force equal to the
//!   reference ramp gives 0: the ramp is not credited to a controller);
//! * reference reached: `t_F`, the first sample in `[t_c, t_pre)` with
//!   `F_ref >= F_d (1 - 1e-9)`;
//! * overshoot after the reference: `100 (max F_n on [t_F, t_pre) - F_d) / F_d`, 0 if never
//!   above `F_d`;
//! * impact peak: `max F_n` on `[t_c, t_F)`, the contact transient while the reference
//!   still ramps (N), and that peak as a percentage of `F_ref` at its sample;
//! * gust response: `max |F_n - F_d| / F_d` over `[t_dist, t_g + 1 s]` (the whole gust and
//!   a 1 s recovery window); its RMS force error `sqrt(mean (F_n - F_d)^2)` over the same
//!   window (N);
//! * recovery time: the smallest `t_s - t_g`, `t_s >= t_g` a sample time, such that
//!   `|F_n - F_d| <= 5 % F_d` on `[t_s, T]`; unavailable if the force is not inside the band
//!   for at least the last 0.5 s of the run (`T - t_s >= 0.5 s`), so that a recovery is seen
//!   to hold and a run that ends with the gust does not report 0.
//!
//! A metric that cannot be computed is a [`Metric::Unavailable`] with the reason.

use serde::Serialize;

/// A metric value, or the reason it cannot be computed.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Metric {
    Value { value: f64 },
    Unavailable { value: Option<f64>, reason: String },
}

impl Metric {
    pub fn value(&self) -> Option<f64> {
        match self {
            Metric::Value { value } => Some(*value),
            Metric::Unavailable { .. } => None,
        }
    }
    pub fn of(value: f64) -> Metric {
        Metric::Value { value }
    }
    pub fn none(reason: impl Into<String>) -> Metric {
        Metric::Unavailable { value: None, reason: reason.into() }
    }
    /// Mean of the arms' values; unavailable if any is.
    pub fn mean(ms: &[&Metric]) -> Metric {
        let mut sum = 0.0;
        for (i, m) in ms.iter().enumerate() {
            match m.value() {
                Some(v) => sum += v,
                None => {
                    let Metric::Unavailable { reason, .. } = m else { unreachable!() };
                    return Metric::none(format!("arm {}: {reason}", i + 1));
                }
            }
        }
        Metric::of(sum / ms.len() as f64)
    }
}

/// The five Table 2 metrics and the two ITAE integrals of one arm.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ArmMetrics {
    pub first_contact: Metric,
    pub settling_time: Metric,
    pub force_error: Metric,
    pub overshoot: Metric,
    pub trajectory_error: Metric,
    pub disturbance_response: Metric,
    pub itae_force: Metric,
    pub itae_position: Metric,
    /// The reference's own settling time after contact, s (module documentation).
    pub reference_settling_time: Metric,
    /// Settling time of `F_n` around `F_ref`, counted from the reference's settling, s.
    pub settling_time_vs_reference: Metric,
    /// Overshoot after the reference has reached `F_d`, before the disturbance, %.
    pub overshoot_after_reference: Metric,
    /// Largest `F_n` before the reference reaches `F_d`, N.
    pub impact_peak: Metric,
    /// That peak as a percentage of the reference at its sample, %.
    pub impact_peak_percent_of_reference: Metric,
    /// `max |F_n - F_d| / F_d` over the whole gust and 1 s after it, 1.
    pub disturbance_response_gust: Metric,
    /// Time after the gust's end until `|F_n - F_d|` stays within 5 % of `F_d`, s.
    pub recovery_time: Metric,
    /// RMS of `F_n - F_d` over the whole gust and 1 s after it, N.
    pub force_error_rms_gust: Metric,
}

/// The metrics beside the paper's (issue #23), with their units, in report order.
pub const FIXED: [(&str, &str, &str); 8] = [
    ("reference_settling_time", "reference settling time", "s"),
    ("settling_time_vs_reference", "settling time against the reference", "s"),
    ("overshoot_after_reference", "overshoot after the reference reaches F_d", "%"),
    ("impact_peak", "contact impact peak", "N"),
    ("impact_peak_percent_of_reference", "impact peak in % of the reference", "%"),
    ("disturbance_response_gust", "max response over the whole gust + 1 s", "1"),
    ("recovery_time", "recovery time after the gust", "s"),
    ("force_error_rms_gust", "RMS force error over the gust + 1 s", "N"),
];

/// A metric's definition as the report's JSON states it (`metric_definitions`).
#[derive(Clone, Debug, Serialize)]
pub struct Definition {
    pub key: &'static str,
    pub unit: &'static str,
    /// The samples it uses.
    pub window: &'static str,
    pub definition: &'static str,
    /// `paper` (Table 2 as the harness implements it) or `fixed` (issue #23, beside it).
    pub kind: &'static str,
}

const fn def(key: &'static str, unit: &'static str, window: &'static str, definition: &'static str, kind: &'static str) -> Definition {
    Definition { key, unit, window, definition, kind }
}

/// The definition of every metric of [`ArmMetrics`], in the order of [`ALL`] (also in
/// `docs/metrics.md`). `t_c` first contact (first sample with F_n > 0), `t_dist` the gust's
/// onset, `t_g = t_dist + gust.duration` its end, `t_pre` = `t_dist` (or after the end of the
/// run without a gust), `t_r` the reference's settling, `t_F` the first sample with
/// `F_ref >= F_d`, `T` the end of the run; bands are 5 % of `F_d`.
pub const DEFINITIONS: [Definition; 16] = [
    def("first_contact", "s", "the whole run", "time of the first sample with F_n > 0", "paper"),
    def("settling_time", "s", "[t_c, t_pre)", "smallest t_s - t_c with |F_n - F_d| <= 5 % F_d on every sample of [t_s, t_pre)", "paper"),
    def("force_error", "N", "[t_c + 0.5 s, t_pre)", "RMS of F_n - F_d", "paper"),
    def("overshoot", "%", "[t_c, t_pre)", "100 (max F_n - F_d) / F_d, 0 if never above F_d (includes the contact impact)", "paper"),
    def("trajectory_error", "m", "[t_c, T]", "RMS of the controller's tangential error error.s = s_ref - s", "paper"),
    def("disturbance_response", "1", "[t_dist, t_dist + 1 s]", "max |F_n - F_d| / F_d", "paper"),
    def("itae_force", "N s^2", "[t_c, T]", "integral of t |F_n - F_d| dt, trapezoidal (paper Eq. 7)", "paper"),
    def("itae_position", "m s^2", "[t_c, T]", "integral of t |error.s| dt, trapezoidal (paper Eq. 7)", "paper"),
    def("reference_settling_time", "s", "[t_c, t_pre)", "smallest t_r - t_c with |F_ref - F_d| <= 5 % F_d on every sample of [t_r, t_pre): the reference's own settling", "fixed"),
    def("settling_time_vs_reference", "s", "[t_r, t_pre)", "smallest t_s - t_r, t_s >= t_r, with |F_n - F_ref| <= 5 % F_d on every sample of [t_s, t_pre); 0 if the force follows the reference that closely when the reference settles", "fixed"),
    def("overshoot_after_reference", "%", "[t_F, t_pre)", "100 (max F_n - F_d) / F_d after the reference has reached F_d, 0 if never above F_d", "fixed"),
    def("impact_peak", "N", "[t_c, t_F)", "max F_n while the reference still ramps to F_d (the contact transient)", "fixed"),
    def("impact_peak_percent_of_reference", "%", "the sample of impact_peak", "100 F_n / F_ref at the impact peak", "fixed"),
    def("disturbance_response_gust", "1", "[t_dist, t_g + 1 s]", "max |F_n - F_d| / F_d over the whole gust and 1 s after it", "fixed"),
    def("recovery_time", "s", "[t_g, T]", "smallest t_s - t_g, t_s >= t_g, with |F_n - F_d| <= 5 % F_d on every sample of [t_s, T]; unavailable unless T - t_s >= 0.5 s", "fixed"),
    def("force_error_rms_gust", "N", "[t_dist, t_g + 1 s]", "RMS of F_n - F_d over the whole gust and 1 s after it", "fixed"),
];

/// Every metric key of [`ArmMetrics`], in field order.
pub const ALL: [&str; 16] = [
    "first_contact",
    "settling_time",
    "force_error",
    "overshoot",
    "trajectory_error",
    "disturbance_response",
    "itae_force",
    "itae_position",
    "reference_settling_time",
    "settling_time_vs_reference",
    "overshoot_after_reference",
    "impact_peak",
    "impact_peak_percent_of_reference",
    "disturbance_response_gust",
    "recovery_time",
    "force_error_rms_gust",
];

/// Names, units and the paper's Table 2 values (conventional, hybrid) of the five metrics,
/// in the order of the table.
pub const TABLE2: [(&str, &str, &str, f64, f64); 5] = [
    ("settling_time", "settling time", "s", 2.00, 1.60),
    ("force_error", "force-tracking error", "N", 0.25, 0.20),
    ("overshoot", "overshoot", "%", 12.0, 7.0),
    ("trajectory_error", "trajectory-tracking error", "m", 0.040, 0.029),
    ("disturbance_response", "max disturbance response", "1", 0.65, 0.39),
];

impl ArmMetrics {
    pub fn get(&self, key: &str) -> &Metric {
        match key {
            "first_contact" => &self.first_contact,
            "settling_time" => &self.settling_time,
            "force_error" => &self.force_error,
            "overshoot" => &self.overshoot,
            "trajectory_error" => &self.trajectory_error,
            "disturbance_response" => &self.disturbance_response,
            "itae_force" => &self.itae_force,
            "itae_position" => &self.itae_position,
            "reference_settling_time" => &self.reference_settling_time,
            "settling_time_vs_reference" => &self.settling_time_vs_reference,
            "overshoot_after_reference" => &self.overshoot_after_reference,
            "impact_peak" => &self.impact_peak,
            "impact_peak_percent_of_reference" => &self.impact_peak_percent_of_reference,
            "disturbance_response_gust" => &self.disturbance_response_gust,
            "recovery_time" => &self.recovery_time,
            "force_error_rms_gust" => &self.force_error_rms_gust,
            _ => panic!("unknown metric {key}"),
        }
    }

    /// The mean over arms of every metric.
    pub fn mean(arms: &[ArmMetrics]) -> ArmMetrics {
        let m = |k: &str| Metric::mean(&arms.iter().map(|a| a.get(k)).collect::<Vec<_>>());
        ArmMetrics {
            first_contact: m("first_contact"),
            settling_time: m("settling_time"),
            force_error: m("force_error"),
            overshoot: m("overshoot"),
            trajectory_error: m("trajectory_error"),
            disturbance_response: m("disturbance_response"),
            itae_force: m("itae_force"),
            itae_position: m("itae_position"),
            reference_settling_time: m("reference_settling_time"),
            settling_time_vs_reference: m("settling_time_vs_reference"),
            overshoot_after_reference: m("overshoot_after_reference"),
            impact_peak: m("impact_peak"),
            impact_peak_percent_of_reference: m("impact_peak_percent_of_reference"),
            disturbance_response_gust: m("disturbance_response_gust"),
            recovery_time: m("recovery_time"),
            force_error_rms_gust: m("force_error_rms_gust"),
        }
    }

    /// Every metric unavailable for the same reason.
    fn unavailable(reason: &str) -> ArmMetrics {
        let none = || Metric::none(reason);
        ArmMetrics {
            first_contact: none(),
            settling_time: none(),
            force_error: none(),
            overshoot: none(),
            trajectory_error: none(),
            disturbance_response: none(),
            itae_force: none(),
            itae_position: none(),
            reference_settling_time: none(),
            settling_time_vs_reference: none(),
            overshoot_after_reference: none(),
            impact_peak: none(),
            impact_peak_percent_of_reference: none(),
            disturbance_response_gust: none(),
            recovery_time: none(),
            force_error_rms_gust: none(),
        }
    }
}

/// What the metrics need of one arm's run.
pub struct ArmSignals<'a> {
    pub time: &'a [f64],
    /// Normal contact force, N.
    pub force: &'a [f64],
    /// Tangential tip-position error, m.
    pub tangential_error: &'a [f64],
    /// Desired normal force, N (> 0).
    pub desired_force: f64,
    /// Disturbance onset, s; `None` if the scenario has no disturbance.
    pub disturbance_onset: Option<f64>,
    /// The controller's force reference `F_ref.n` at the same samples, N; `None` if not
    /// recorded (the reference-based metrics are then unavailable).
    pub reference_force: Option<&'a [f64]>,
    /// End of the disturbance (`t_dist + gust.duration`), s; `None` if unknown.
    pub disturbance_end: Option<f64>,
}

/// Recovery window after the gust's end, s (for the gust metrics).
pub const GUST_RECOVERY_WINDOW: f64 = 1.0;

/// How long the force must be seen inside the band before the run ends for a recovery
/// time, s.
pub const RECOVERY_HOLD: f64 = 0.5;

/// Relative tolerance of "the reference has reached `F_d`".
const REFERENCE_REACHED_TOLERANCE: f64 = 1e-9;

/// The first position `p` in `idx` such that `ok(idx[q])` for every `q >= p`; `Some(len)`
/// if the last fails (never settles), `Some(0)` if all hold, `None` if `idx` is empty.
fn settles_from(idx: &[usize], ok: impl Fn(usize) -> bool) -> Option<usize> {
    if idx.is_empty() {
        return None;
    }
    Some(idx.iter().rposition(|&k| !ok(k)).map_or(0, |p| p + 1))
}

/// Window `[a, b)` (or `[a, b]` with `closed`) as sample indices.
fn window(t: &[f64], a: f64, b: f64, closed: bool) -> impl Iterator<Item = usize> + '_ {
    (0..t.len()).filter(move |&k| t[k] >= a && if closed { t[k] <= b } else { t[k] < b })
}

fn rms(xs: impl Iterator<Item = f64>) -> Option<f64> {
    let (mut n, mut s) = (0usize, 0.0);
    for x in xs {
        n += 1;
        s += x * x;
    }
    (n > 0).then(|| (s / n as f64).sqrt())
}

/// `int_a^b t |e(t)| dt` over the samples in `[a, b]`, trapezoidal rule (Eq. 7).
pub fn itae(t: &[f64], e: &[f64], a: f64, b: f64) -> f64 {
    itae_of(t, |k| e[k], a, b)
}

/// [`itae`] of the error `e(k)` at sample `k`, without collecting the window (the same terms
/// in the same order, so the same bits): long runs keep no per-sample temporaries here.
fn itae_of(t: &[f64], e: impl Fn(usize) -> f64, a: f64, b: f64) -> f64 {
    let mut previous: Option<usize> = None;
    window(t, a, b, true)
        .filter_map(|k| previous.replace(k).map(|i| (i, k)))
        .map(|(i, j)| 0.5 * (t[j] - t[i]) * (t[i] * e(i).abs() + t[j] * e(j).abs()))
        .sum()
}

/// Every metric of one arm.
pub fn arm_metrics(s: &ArmSignals) -> ArmMetrics {
    let (t, f, fd) = (s.time, s.force, s.desired_force);
    let end = *t.last().unwrap_or(&0.0);
    let Some(c) = (0..t.len()).find(|&k| f[k] > 0.0) else {
        return ArmMetrics::unavailable("no contact in the run");
    };
    let t_c = t[c];
    let t_pre_end = s.disturbance_onset.unwrap_or(f64::INFINITY).min(end + 1.0);
    let pre: Vec<usize> = window(t, t_c, t_pre_end, false).collect();
    let settling_time = {
        let band = 0.05 * fd;
        match pre.iter().rposition(|&k| (f[k] - fd).abs() > band) {
            None => Metric::of(0.0),
            Some(p) if p + 1 < pre.len() => Metric::of(t[pre[p + 1]] - t_c),
            Some(_) => Metric::none(format!("never settles: |F_n - F_d| > 5 % of F_d at the last sample before {}", if s.disturbance_onset.is_some() { "the disturbance" } else { "the end" })),
        }
    };
    let overshoot = match pre.iter().map(|&k| f[k]).fold(None, |m: Option<f64>, x| Some(m.map_or(x, |m| m.max(x)))) {
        Some(max) => Metric::of((100.0 * (max - fd) / fd).max(0.0)),
        None => Metric::none("no sample between first contact and the disturbance"),
    };
    let force_error = match rms(window(t, t_c + 0.5, t_pre_end, false).map(|k| f[k] - fd)) {
        Some(v) => Metric::of(v),
        None => Metric::none(format!("the window [t_c + 0.5 s, t_dist) is empty (t_c = {t_c:.3} s)")),
    };
    let trajectory_error = rms(window(t, t_c, end, true).map(|k| s.tangential_error[k])).map_or_else(|| Metric::none("no samples after contact"), Metric::of);
    let disturbance_response = match s.disturbance_onset {
        None => Metric::none("no disturbance in this scenario"),
        Some(td) if td + 1.0 > end + 1e-9 => Metric::none(format!("the run ends at {end} s, before t_dist + 1 s = {} s", td + 1.0)),
        Some(td) if td < t_c => Metric::none("the disturbance starts before first contact"),
        Some(td) => {
            let m = window(t, td, td + 1.0, true).map(|k| (f[k] - fd).abs()).fold(0.0, f64::max);
            Metric::of(m / fd)
        }
    };
    let fixed = fixed_metrics(s, t_c, &pre);
    ArmMetrics {
        first_contact: Metric::of(t_c),
        settling_time,
        force_error,
        overshoot,
        trajectory_error,
        disturbance_response,
        itae_force: Metric::of(itae_of(t, |k| f[k] - fd, t_c, end)),
        itae_position: Metric::of(itae(t, s.tangential_error, t_c, end)),
        ..fixed
    }
}

/// The metrics beside the paper's (module documentation); the paper's fields are left
/// unavailable here and filled in by [`arm_metrics`].
fn fixed_metrics(s: &ArmSignals, t_c: f64, pre: &[usize]) -> ArmMetrics {
    let (t, f, fd) = (s.time, s.force, s.desired_force);
    let end = *t.last().unwrap_or(&0.0);
    let band = 0.05 * fd;
    let before = if s.disturbance_onset.is_some() { "the disturbance" } else { "the end" };
    let mut m = ArmMetrics::unavailable("computed by arm_metrics");
    // Reference-based metrics.
    match s.reference_force {
        None => {
            let r = "the controller's force reference F_ref.n is not recorded";
            m.reference_settling_time = Metric::none(r);
            m.settling_time_vs_reference = Metric::none(r);
            m.overshoot_after_reference = Metric::none(r);
            m.impact_peak = Metric::none(r);
            m.impact_peak_percent_of_reference = Metric::none(r);
        }
        Some(fr) if fr.len() != t.len() => {
            let r = format!("the force reference has {} samples, the time {}", fr.len(), t.len());
            m.reference_settling_time = Metric::none(&r);
            m.settling_time_vs_reference = Metric::none(&r);
            m.overshoot_after_reference = Metric::none(&r);
            m.impact_peak = Metric::none(&r);
            m.impact_peak_percent_of_reference = Metric::none(&r);
        }
        Some(fr) => {
            match settles_from(pre, |k| (fr[k] - fd).abs() <= band) {
                None => {
                    let r = "no sample between first contact and the disturbance";
                    m.reference_settling_time = Metric::none(r);
                    m.settling_time_vs_reference = Metric::none(r);
                }
                Some(p) if p == pre.len() => {
                    let r = format!("the reference does not settle within 5 % of F_d before {before}");
                    m.reference_settling_time = Metric::none(&r);
                    m.settling_time_vs_reference = Metric::none(&r);
                }
                Some(p) => {
                    let t_r = t[pre[p]];
                    m.reference_settling_time = Metric::of(t_r - t_c);
                    let after = &pre[p..];
                    let q = settles_from(after, |k| (f[k] - fr[k]).abs() <= band).expect("not empty");
                    m.settling_time_vs_reference = if q < after.len() {
                        Metric::of(t[after[q]] - t_r)
                    } else {
                        Metric::none(format!("never settles: |F_n - F_ref| > 5 % of F_d at the last sample before {before}"))
                    };
                }
            }
            let reached = pre.iter().position(|&k| fr[k] >= fd * (1.0 - REFERENCE_REACHED_TOLERANCE));
            match reached {
                None => {
                    let r = format!("the reference does not reach F_d before {before}");
                    m.overshoot_after_reference = Metric::none(&r);
                    // The whole contact phase is then the transient.
                    (m.impact_peak, m.impact_peak_percent_of_reference) = impact(pre, f, fr);
                }
                Some(p) => {
                    let max = pre[p..].iter().map(|&k| f[k]).fold(f64::NEG_INFINITY, f64::max);
                    m.overshoot_after_reference = Metric::of((100.0 * (max - fd) / fd).max(0.0));
                    (m.impact_peak, m.impact_peak_percent_of_reference) = impact(&pre[..p], f, fr);
                }
            }
        }
    }
    // Gust metrics.
    let gust = match (s.disturbance_onset, s.disturbance_end) {
        (None, _) => Err("no disturbance in this scenario".to_string()),
        (Some(_), None) => Err("the disturbance's end (gust.duration) is not known".to_string()),
        (Some(td), _) if td < t_c => Err("the disturbance starts before first contact".to_string()),
        (Some(td), Some(tg)) if tg < td => Err(format!("the disturbance ends ({tg} s) before it starts ({td} s)")),
        (Some(td), Some(tg)) => Ok((td, tg)),
    };
    match gust {
        Err(r) => {
            m.disturbance_response_gust = Metric::none(&r);
            m.force_error_rms_gust = Metric::none(&r);
            m.recovery_time = Metric::none(&r);
        }
        Ok((td, tg)) => {
            let w_end = tg + GUST_RECOVERY_WINDOW;
            if w_end > end + 1e-9 {
                let r = format!("the run ends at {end} s, before the gust's end + {GUST_RECOVERY_WINDOW} s = {w_end} s");
                m.disturbance_response_gust = Metric::none(&r);
                m.force_error_rms_gust = Metric::none(&r);
            } else {
                let w: Vec<usize> = window(t, td, w_end, true).collect();
                m.disturbance_response_gust = Metric::of(w.iter().map(|&k| (f[k] - fd).abs()).fold(0.0, f64::max) / fd);
                m.force_error_rms_gust = rms(w.iter().map(|&k| f[k] - fd)).map_or_else(|| Metric::none("no sample in the gust window"), Metric::of);
            }
            let after: Vec<usize> = window(t, tg, end, true).collect();
            m.recovery_time = match settles_from(&after, |k| (f[k] - fd).abs() <= band) {
                None => Metric::none(format!("the run ends at {end} s, before the gust's end {tg} s")),
                Some(p) if p == after.len() => Metric::none("does not recover: |F_n - F_d| > 5 % of F_d at the last sample of the run"),
                Some(p) if end - t[after[p]] < RECOVERY_HOLD - 1e-9 => Metric::none(format!(
                    "not seen to recover: |F_n - F_d| <= 5 % of F_d only from {} s, less than {RECOVERY_HOLD} s before the run ends at {end} s",
                    t[after[p]]
                )),
                Some(p) => Metric::of(t[after[p]] - tg),
            };
        }
    }
    m
}

/// The impact peak over the samples `idx` (N) and as a percentage of the reference there.
fn impact(idx: &[usize], f: &[f64], fr: &[f64]) -> (Metric, Metric) {
    let Some(&k) = idx.iter().reduce(|a, b| if f[*b] > f[*a] { b } else { a }) else {
        let r = "the reference reaches F_d at first contact: no transient before it";
        return (Metric::none(r), Metric::none(r));
    };
    let pct = if fr[k] > 0.0 { Metric::of(100.0 * f[k] / fr[k]) } else { Metric::none(format!("the reference is {} N at the peak", fr[k])) };
    (Metric::of(f[k]), pct)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 0..=n samples at 1 ms.
    fn grid(n: usize) -> Vec<f64> {
        (0..=n).map(|k| k as f64 * 1e-3).collect()
    }

    fn signals<'a>(t: &'a [f64], f: &'a [f64], e: &'a [f64], onset: Option<f64>) -> ArmSignals<'a> {
        ArmSignals { time: t, force: f, tangential_error: e, desired_force: 10.0, disturbance_onset: onset, reference_force: None, disturbance_end: None }
    }

    #[test]
    fn step_response_by_hand() {
        // Contact at 0.5 s; 12 N (20 % over) until 1.2 s, 10.3 N (inside the 5 % band) to
        // the gust at 3 s, 13 N during [3, 3.2) s, 10 N after. Hand results: t_c = 0.5,
        // settling 1.2 - 0.5 = 0.7 s, overshoot 20 %, RMS over [1.0, 3.0): 200 samples at
        // 2 N and 1800 at 0.3 N -> sqrt((200*4 + 1800*0.09)/2000) = sqrt(0.481),
        // disturbance 3/10 = 0.3.
        let t = grid(5000);
        let f: Vec<f64> = t
            .iter()
            .map(|&t| match t {
                t if t < 0.5 - 1e-9 => 0.0,
                t if t < 1.2 - 1e-9 => 12.0,
                t if t < 3.0 - 1e-9 => 10.3,
                t if t < 3.2 - 1e-9 => 13.0,
                _ => 10.0,
            })
            .collect();
        let e = vec![0.0; t.len()];
        let m = arm_metrics(&signals(&t, &f, &e, Some(3.0)));
        println!("{m:?}");
        assert!((m.first_contact.value().unwrap() - 0.5).abs() < 1e-12);
        assert!((m.settling_time.value().unwrap() - 0.7).abs() < 1e-9, "{:?}", m.settling_time);
        assert!((m.overshoot.value().unwrap() - 20.0).abs() < 1e-9, "{:?}", m.overshoot);
        assert!((m.force_error.value().unwrap() - 0.481f64.sqrt()).abs() < 1e-9, "{:?}", m.force_error);
        assert!((m.disturbance_response.value().unwrap() - 0.3).abs() < 1e-12);
    }

    #[test]
    fn overshoot_is_zero_when_never_above() {
        let t = grid(4000);
        let f: Vec<f64> = t.iter().map(|&t| if t >= 0.5 { 10.0 * (1.0 - (-(t - 0.5) / 0.1).exp()) } else { 0.0 }).collect();
        let e = vec![0.0; t.len()];
        let m = arm_metrics(&signals(&t, &f, &e, Some(3.0)));
        assert_eq!(m.overshoot.value(), Some(0.0));
        // First sample with F_n > 0 is 0.501 s; 0.5 N band reached when
        // exp(-(t - 0.5)/0.1) <= 0.05: t - 0.5 >= 0.1 ln 20 = 0.29957 -> sample 0.800 s.
        let ts = m.settling_time.value().unwrap();
        println!("settling {ts}");
        assert!((ts - (0.800 - 0.501)).abs() < 1e-9, "{ts}");
    }

    #[test]
    fn never_settles_is_reported_not_a_number() {
        let t = grid(4000);
        let f: Vec<f64> = t.iter().map(|&t| if t >= 0.5 { 10.0 + 2.0 * (40.0 * t).sin() } else { 0.0 }).collect();
        let e = vec![0.0; t.len()];
        let m = arm_metrics(&signals(&t, &f, &e, Some(3.0)));
        assert!(m.settling_time.value().is_none(), "{:?}", m.settling_time);
        assert!(matches!(&m.settling_time, Metric::Unavailable { reason, .. } if reason.contains("never settles")));
        // The rest is still computed: overshoot 20 % (peak 12 N).
        assert!((m.overshoot.value().unwrap() - 20.0).abs() < 0.01);
    }

    #[test]
    fn every_metric_has_a_definition_and_every_key_a_field() {
        // ALL lists the fields in order (the JSON's keys), DEFINITIONS follows it, and get
        // knows every key (it panics on an unknown one).
        let t = grid(10);
        let f = vec![1.0; t.len()];
        let m = arm_metrics(&signals(&t, &f, &f, None));
        let json = serde_json::to_value(&m).unwrap();
        let keys: Vec<&str> = json.as_object().unwrap().keys().map(|k| k.as_str()).collect();
        let mut all = ALL.to_vec();
        all.sort();
        assert_eq!(keys, all, "serde_json's map is sorted");
        for (d, k) in DEFINITIONS.iter().zip(ALL) {
            assert_eq!(d.key, k);
            let _ = m.get(k);
        }
        for (k, _, unit, _, _) in TABLE2 {
            assert_eq!(DEFINITIONS.iter().find(|d| d.key == k).unwrap().unit, unit);
        }
        for (k, _, unit) in FIXED {
            assert_eq!(DEFINITIONS.iter().find(|d| d.key == k).unwrap().unit, unit);
        }
    }

    #[test]
    fn no_contact_makes_every_metric_unavailable() {
        let t = grid(1000);
        let f = vec![0.0; t.len()];
        let m = arm_metrics(&signals(&t, &f, &f, Some(0.5)));
        for k in ALL {
            assert!(m.get(k).value().is_none(), "{k}: {:?}", m.get(k));
        }
        let mean = ArmMetrics::mean(&[m.clone(), m]);
        assert!(mean.settling_time.value().is_none());
    }

    #[test]
    fn rms_of_a_sine_and_itae_of_a_constant() {
        // Tangential error 0.01 sin(2 pi t) on the 2001 samples of [0, 2] s: the sum of
        // sin^2 over two whole periods of 1000 samples is 1000, so the RMS is
        // 0.01 sqrt(1000 / 2001) (0.01/sqrt(2) in the continuum).
        let t = grid(2000);
        let f = vec![10.0; t.len()];
        let e: Vec<f64> = t.iter().map(|&t| 0.01 * (2.0 * std::f64::consts::PI * t).sin()).collect();
        let m = arm_metrics(&signals(&t, &f, &e, None));
        let rms = m.trajectory_error.value().unwrap();
        println!("rms {rms}");
        assert!((rms - 0.01 * (1000.0f64 / 2001.0).sqrt()).abs() < 1e-12 * 0.01, "{rms}");
        assert_eq!(m.itae_force.value(), Some(0.0));
        assert!(m.disturbance_response.value().is_none(), "no disturbance -> unavailable");
        // ITAE of |e| = 1 over [1, 2]: int_1^2 t dt = 1.5 (the trapezoidal rule is exact).
        let ones = vec![1.0; t.len()];
        assert!((itae(&t, &ones, 1.0, 2.0) - 1.5).abs() < 1e-12);
        // int_0^1 t |sin(2 pi t)| dt: half period k (area 1/pi, symmetric about its mid time
        // (2k+1)/4) gives (2k+1)/(4 pi); k = 0, 1 sum to 4/(4 pi) = 1/pi.
        let s: Vec<f64> = t.iter().map(|&t| (2.0 * std::f64::consts::PI * t).sin()).collect();
        let v = itae(&t, &s, 0.0, 1.0);
        println!("itae sin {v} vs {}", 1.0 / std::f64::consts::PI);
        assert!((v - 1.0 / std::f64::consts::PI).abs() < 1e-5, "{v}");
    }

    #[test]
    fn mean_of_arms_and_disturbance_window_beyond_the_run() {
        let t = grid(3500);
        let f: Vec<f64> = t.iter().map(|&t| if t > 0.2 { 10.0 } else { 0.0 }).collect();
        let e = vec![0.0; t.len()];
        let m = arm_metrics(&signals(&t, &f, &e, Some(3.0)));
        assert!(matches!(&m.disturbance_response, Metric::Unavailable { reason, .. } if reason.contains("before t_dist + 1 s")));
        let a = ArmMetrics { settling_time: Metric::of(1.0), ..m.clone() };
        let b = ArmMetrics { settling_time: Metric::of(2.0), ..m };
        assert_eq!(ArmMetrics::mean(&[a, b]).settling_time.value(), Some(1.5));
    }

    /// 1 ms samples `0..=n` and a linear force reference 0 -> 10 N over
    /// `[0.5005, 0.8005]` s (0 before, 10 after): off the sample grid, so that no band edge
    /// falls on a sample.
    fn ramp_reference(n: usize) -> (Vec<f64>, Vec<f64>) {
        let t = grid(n);
        let r = t.iter().map(|&t| (10.0 * (t - 0.5005) / 0.3).clamp(0.0, 10.0)).collect();
        (t, r)
    }

    fn with_reference<'a>(t: &'a [f64], f: &'a [f64], e: &'a [f64], r: &'a [f64], onset: Option<f64>, end: Option<f64>) -> ArmSignals<'a> {
        ArmSignals { reference_force: Some(r), disturbance_end: end, ..signals(t, f, e, onset) }
    }

    #[test]
    fn a_reference_ramp_alone_settles_in_zero_against_the_reference() {
        // F_n = F_ref exactly. The reference enters the 0.5 N band at 10 (t - 0.5005)/0.3
        // >= 9.5, t >= 0.7855 -> sample 0.786; first contact (F_n > 0) at 0.501, so the
        // paper's settling time is 0.786 - 0.501 = 0.285 s: the ramp's own time; against
        // the reference it is 0.
        let (t, r) = ramp_reference(6000);
        let e = vec![0.0; t.len()];
        let m = arm_metrics(&with_reference(&t, &r, &e, &r, Some(3.0), Some(5.0)));
        println!("{m:?}");
        assert!((m.settling_time.value().unwrap() - 0.285).abs() < 1e-9, "{:?}", m.settling_time);
        assert!((m.reference_settling_time.value().unwrap() - 0.285).abs() < 1e-9, "{:?}", m.reference_settling_time);
        assert_eq!(m.settling_time_vs_reference.value(), Some(0.0));
        assert_eq!(m.overshoot_after_reference.value(), Some(0.0));
        // The largest force before the reference reaches 10 N (sample 0.801) is at 0.800:
        // 10 * 0.2995 / 0.3 N, 100 % of the reference there.
        assert!((m.impact_peak.value().unwrap() - 10.0 * 0.2995 / 0.3).abs() < 1e-9, "{:?}", m.impact_peak);
        assert!((m.impact_peak_percent_of_reference.value().unwrap() - 100.0).abs() < 1e-12);
        // A force that follows the reference 0.1 s late enters the band around it when it
        // reaches 9.5 N, at 0.8855 -> sample 0.886: 0.886 - 0.786 = 0.100 s after the
        // reference settled.
        let late: Vec<f64> = t.iter().map(|&t| (10.0 * (t - 0.6005) / 0.3).clamp(0.0, 10.0)).collect();
        let m = arm_metrics(&with_reference(&t, &late, &e, &r, Some(3.0), Some(5.0)));
        assert!((m.settling_time_vs_reference.value().unwrap() - 0.100).abs() < 1e-9, "{:?}", m.settling_time_vs_reference);
        // Without a recorded reference: unavailable, with the reason.
        let m = arm_metrics(&signals(&t, &r, &e, Some(3.0)));
        assert!(matches!(&m.settling_time_vs_reference, Metric::Unavailable { reason, .. } if reason.contains("F_ref.n is not recorded")));
    }

    #[test]
    fn an_impact_spike_is_the_impact_peak_not_the_overshoot_after_the_reference() {
        // F_n = F_ref plus 12 N on samples 0.550..0.559 (the reference ramps there), and
        // 10.4 N on [1.0, 1.1) s after the reference has reached 10 N (sample 0.801).
        let (t, r) = ramp_reference(6000);
        let f: Vec<f64> = (0..t.len())
            .map(|k| match k {
                550..=559 => r[k] + 12.0,
                1000..=1099 => 10.4,
                _ => r[k],
            })
            .collect();
        let e = vec![0.0; t.len()];
        let m = arm_metrics(&with_reference(&t, &f, &e, &r, Some(3.0), Some(5.0)));
        // Impact peak at sample 0.559: F_ref = 10 * 0.0585 / 0.3 = 1.95 N, F_n = 13.95 N,
        // 100 * 13.95 / 1.95 = 715.38 % of the reference.
        assert!((m.impact_peak.value().unwrap() - 13.95).abs() < 1e-9, "{:?}", m.impact_peak);
        assert!((m.impact_peak_percent_of_reference.value().unwrap() - 100.0 * 13.95 / 1.95).abs() < 1e-7, "{:?}", m.impact_peak_percent_of_reference);
        // After the reference reached F_d: (10.4 - 10) / 10 = 4 %; the paper's overshoot
        // takes the spike: (13.95 - 10) / 10 = 39.5 %.
        assert!((m.overshoot_after_reference.value().unwrap() - 4.0).abs() < 1e-9, "{:?}", m.overshoot_after_reference);
        assert!((m.overshoot.value().unwrap() - 39.5).abs() < 1e-9, "{:?}", m.overshoot);
    }

    #[test]
    fn the_gust_metrics_cover_the_whole_gust_and_the_recovery() {
        // Gust over [3, 5] s, run to 7 s. F_n = 10 N except +1 N on [3.2, 3.3) (inside the
        // paper's [t_dist, t_dist + 1 s]), -3 N on [4.3, 4.4) (after it), and 11 N on
        // [5.0, 5.12) then 10.4 N on [5.12, 5.5) (after the gust's end).
        let t = grid(7000);
        let f: Vec<f64> = (0..t.len())
            .map(|k| match k {
                0..=499 => 0.0,
                3200..=3299 => 11.0,
                4300..=4399 => 7.0,
                5000..=5119 => 11.0,
                5120..=5499 => 10.4,
                _ => 10.0,
            })
            .collect();
        let e = vec![0.0; t.len()];
        let r: Vec<f64> = (0..t.len()).map(|k| if k < 500 { 0.0 } else { 10.0 }).collect();
        let m = arm_metrics(&with_reference(&t, &f, &e, &r, Some(3.0), Some(5.0)));
        // The paper's window [3, 4] sees only the +1 N: 0.1; the whole gust + 1 s sees 3 N.
        assert!((m.disturbance_response.value().unwrap() - 0.1).abs() < 1e-12, "{:?}", m.disturbance_response);
        assert!((m.disturbance_response_gust.value().unwrap() - 0.3).abs() < 1e-12, "{:?}", m.disturbance_response_gust);
        // RMS over the 3001 samples of [3, 6]: 100 of 1 N, 100 of 3 N, 120 of 1 N,
        // 380 of 0.4 N: sqrt((100 + 900 + 120 + 380 * 0.16) / 3001).
        let want = ((100.0 + 900.0 + 120.0 + 380.0 * 0.16) / 3001.0f64).sqrt();
        assert!((m.force_error_rms_gust.value().unwrap() - want).abs() < 1e-12, "{:?} vs {want}", m.force_error_rms_gust);
        // Recovery: outside the 0.5 N band until 5.119, inside from 5.120 on: 0.120 s.
        assert!((m.recovery_time.value().unwrap() - 0.120).abs() < 1e-9, "{:?}", m.recovery_time);
        // Inside the band from the gust's end on (the excursions all during the gust): 0.
        let calm: Vec<f64> = (0..t.len()).map(|k| if k >= 5000 { 10.0 } else { f[k] }).collect();
        let m = arm_metrics(&with_reference(&t, &calm, &e, &r, Some(3.0), Some(5.0)));
        assert_eq!(m.recovery_time.value(), Some(0.0), "{:?}", m.recovery_time);
        // Outside the band at the last sample: no recovery; a run ending at 5.7 s (before
        // 5 + 1 s): the gust response is unavailable but the recovery is still measured (in
        // the band for the last 0.58 s >= 0.5 s); ending at 5.5 s, only 0.38 s: unavailable.
        let mut g = f.clone();
        *g.last_mut().unwrap() = 12.0;
        let m = arm_metrics(&with_reference(&t, &g, &e, &r, Some(3.0), Some(5.0)));
        assert!(matches!(&m.recovery_time, Metric::Unavailable { reason, .. } if reason.contains("does not recover")), "{:?}", m.recovery_time);
        let m = arm_metrics(&with_reference(&t[..5701], &f[..5701], &e[..5701], &r[..5701], Some(3.0), Some(5.0)));
        assert!(matches!(&m.disturbance_response_gust, Metric::Unavailable { reason, .. } if reason.contains("before the gust's end + 1 s")), "{:?}", m.disturbance_response_gust);
        assert!((m.recovery_time.value().unwrap() - 0.120).abs() < 1e-9, "{:?}", m.recovery_time);
        let m = arm_metrics(&with_reference(&t[..5501], &f[..5501], &e[..5501], &r[..5501], Some(3.0), Some(5.0)));
        assert!(matches!(&m.recovery_time, Metric::Unavailable { reason, .. } if reason.contains("not seen to recover")), "{:?}", m.recovery_time);
        // A run that ends with the gust: no recovery time (not 0).
        let m = arm_metrics(&with_reference(&t[..5001], &f[..5001], &e[..5001], &r[..5001], Some(3.0), Some(5.0)));
        assert!(m.recovery_time.value().is_none(), "{:?}", m.recovery_time);
        // The gust's end unknown: unavailable with the reason.
        let m = arm_metrics(&with_reference(&t, &f, &e, &r, Some(3.0), None));
        assert!(matches!(&m.recovery_time, Metric::Unavailable { reason, .. } if reason.contains("gust.duration")));
    }
}
