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
}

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
    let idx: Vec<usize> = window(t, a, b, true).collect();
    idx.windows(2).map(|w| 0.5 * (t[w[1]] - t[w[0]]) * (t[w[0]] * e[w[0]].abs() + t[w[1]] * e[w[1]].abs())).sum()
}

/// Every metric of one arm.
pub fn arm_metrics(s: &ArmSignals) -> ArmMetrics {
    let (t, f, fd) = (s.time, s.force, s.desired_force);
    let end = *t.last().unwrap_or(&0.0);
    let Some(c) = (0..t.len()).find(|&k| f[k] > 0.0) else {
        let none = || Metric::none("no contact in the run");
        return ArmMetrics {
            first_contact: none(),
            settling_time: none(),
            force_error: none(),
            overshoot: none(),
            trajectory_error: none(),
            disturbance_response: none(),
            itae_force: none(),
            itae_position: none(),
        };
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
    let fe: Vec<f64> = f.iter().map(|x| x - fd).collect();
    ArmMetrics {
        first_contact: Metric::of(t_c),
        settling_time,
        force_error,
        overshoot,
        trajectory_error,
        disturbance_response,
        itae_force: Metric::of(itae(t, &fe, t_c, end)),
        itae_position: Metric::of(itae(t, s.tangential_error, t_c, end)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 0..=n samples at 1 ms.
    fn grid(n: usize) -> Vec<f64> {
        (0..=n).map(|k| k as f64 * 1e-3).collect()
    }

    fn signals<'a>(t: &'a [f64], f: &'a [f64], e: &'a [f64], onset: Option<f64>) -> ArmSignals<'a> {
        ArmSignals { time: t, force: f, tangential_error: e, desired_force: 10.0, disturbance_onset: onset }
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
    fn no_contact_makes_every_metric_unavailable() {
        let t = grid(1000);
        let f = vec![0.0; t.len()];
        let m = arm_metrics(&signals(&t, &f, &f, Some(0.5)));
        for k in ["first_contact", "settling_time", "force_error", "overshoot", "trajectory_error", "disturbance_response", "itae_force", "itae_position"] {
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
}

/// [`arm_metrics`] computed sample by sample in constant memory, with the same operations in
/// the same order, so the results are bit for bit those of [`arm_metrics`] on the whole
/// signals (tested against it). For runs too long to keep their signals.
#[derive(Clone, Debug)]
pub struct StreamingArm {
    desired_force: f64,
    onset: Option<f64>,
    end: Option<f64>,
    /// First contact: time, then the state that starts there.
    t_c: Option<f64>,
    // settling: whether a pre-disturbance sample violated the band, and the time of the
    // pre-disturbance sample right after the last violation.
    violated: bool,
    after_violation: Option<f64>,
    pre_count: usize,
    overshoot_max: Option<f64>,
    force_sq: (usize, f64),
    trajectory_sq: (usize, f64),
    disturbance_max: f64,
    /// (previous t, previous |F_n - F_d|, previous |e|) and the two trapezoid sums.
    previous: Option<(f64, f64, f64)>,
    itae_force: f64,
    itae_position: f64,
}

impl StreamingArm {
    pub fn new(desired_force: f64, disturbance_onset: Option<f64>) -> StreamingArm {
        let zero_sum: f64 = std::iter::empty::<f64>().sum();
        StreamingArm {
            desired_force,
            onset: disturbance_onset,
            end: None,
            t_c: None,
            violated: false,
            after_violation: None,
            pre_count: 0,
            overshoot_max: None,
            force_sq: (0, 0.0),
            trajectory_sq: (0, 0.0),
            disturbance_max: 0.0,
            previous: None,
            itae_force: zero_sum,
            itae_position: zero_sum,
        }
    }

    /// One sample: time (from the run's start), normal force, tangential error.
    pub fn push(&mut self, t: f64, f: f64, e: f64) {
        let fd = self.desired_force;
        self.end = Some(t);
        // [t_dist, t_dist + 1 s] does not depend on the contact.
        if let Some(td) = self.onset {
            if t >= td && t <= td + 1.0 {
                self.disturbance_max = f64::max(self.disturbance_max, (f - fd).abs());
            }
        }
        let t_c = match self.t_c {
            Some(t_c) => t_c,
            None if f > 0.0 => {
                self.t_c = Some(t);
                t
            }
            None => return,
        };
        // [t_c, t_dist) (the batch version's min with end + 1 s keeps every sample).
        if self.onset.map_or(true, |td| t < td) {
            self.pre_count += 1;
            if (f - fd).abs() > 0.05 * fd {
                self.violated = true;
                self.after_violation = None;
            } else if self.violated && self.after_violation.is_none() {
                self.after_violation = Some(t);
            }
            self.overshoot_max = Some(self.overshoot_max.map_or(f, |m| m.max(f)));
            if t >= t_c + 0.5 {
                let x = f - fd;
                self.force_sq.0 += 1;
                self.force_sq.1 += x * x;
            }
        }
        self.trajectory_sq.0 += 1;
        self.trajectory_sq.1 += e * e;
        let fe = f - fd;
        if let Some((t0, f0, e0)) = self.previous {
            self.itae_force += 0.5 * (t - t0) * (t0 * f0 + t * fe.abs());
            self.itae_position += 0.5 * (t - t0) * (t0 * e0 + t * e.abs());
        }
        self.previous = Some((t, fe.abs(), e.abs()));
    }

    /// The metrics of the samples pushed so far.
    pub fn metrics(&self) -> ArmMetrics {
        let end = self.end.unwrap_or(0.0);
        let Some(t_c) = self.t_c else {
            let none = || Metric::none("no contact in the run");
            return ArmMetrics {
                first_contact: none(),
                settling_time: none(),
                force_error: none(),
                overshoot: none(),
                trajectory_error: none(),
                disturbance_response: none(),
                itae_force: none(),
                itae_position: none(),
            };
        };
        let fd = self.desired_force;
        let settling_time = match (self.violated, self.after_violation) {
            (false, _) => Metric::of(0.0),
            (true, Some(ts)) => Metric::of(ts - t_c),
            (true, None) => Metric::none(format!("never settles: |F_n - F_d| > 5 % of F_d at the last sample before {}", if self.onset.is_some() { "the disturbance" } else { "the end" })),
        };
        let overshoot = match self.overshoot_max {
            Some(max) => Metric::of((100.0 * (max - fd) / fd).max(0.0)),
            None => Metric::none("no sample between first contact and the disturbance"),
        };
        let rms = |(n, s): (usize, f64)| (n > 0).then(|| (s / n as f64).sqrt());
        let force_error = match rms(self.force_sq) {
            Some(v) => Metric::of(v),
            None => Metric::none(format!("the window [t_c + 0.5 s, t_dist) is empty (t_c = {t_c:.3} s)")),
        };
        let trajectory_error = rms(self.trajectory_sq).map_or_else(|| Metric::none("no samples after contact"), Metric::of);
        let disturbance_response = match self.onset {
            None => Metric::none("no disturbance in this scenario"),
            Some(td) if td + 1.0 > end + 1e-9 => Metric::none(format!("the run ends at {end} s, before t_dist + 1 s = {} s", td + 1.0)),
            Some(td) if td < t_c => Metric::none("the disturbance starts before first contact"),
            Some(_) => Metric::of(self.disturbance_max / fd),
        };
        ArmMetrics {
            first_contact: Metric::of(t_c),
            settling_time,
            force_error,
            overshoot,
            trajectory_error,
            disturbance_response,
            itae_force: Metric::of(self.itae_force),
            itae_position: Metric::of(self.itae_position),
        }
    }
}

#[cfg(test)]
mod streaming_tests {
    use super::*;

    fn bits(m: &ArmMetrics) -> Vec<(String, Option<u64>, String)> {
        ["first_contact", "settling_time", "force_error", "overshoot", "trajectory_error", "disturbance_response", "itae_force", "itae_position"]
            .iter()
            .map(|k| match m.get(k) {
                Metric::Value { value } => (k.to_string(), Some(value.to_bits()), String::new()),
                Metric::Unavailable { reason, .. } => (k.to_string(), None, reason.clone()),
            })
            .collect()
    }

    fn both(t: &[f64], f: &[f64], e: &[f64], fd: f64, onset: Option<f64>) -> (ArmMetrics, ArmMetrics) {
        let batch = arm_metrics(&ArmSignals { time: t, force: f, tangential_error: e, desired_force: fd, disturbance_onset: onset });
        let mut s = StreamingArm::new(fd, onset);
        for k in 0..t.len() {
            s.push(t[k], f[k], e[k]);
        }
        (batch, s.metrics())
    }

    /// Random signals: contact at a random sample, settling or not, a disturbance before,
    /// during or after the contact or none, NaN and infinite samples, runs ending before
    /// t_dist + 1 s: the streaming metrics equal the batch ones bit for bit.
    #[test]
    fn streaming_equals_batch_bit_for_bit() {
        let mut x = 0x9e37_79b9_7f4a_7c15_u64;
        let mut rnd = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut differed = 0;
        for case in 0..400 {
            let n = 1 + (rnd() * 3000.0) as usize;
            let h = [1e-3, 2.5e-3, 0.01][case % 3];
            let t: Vec<f64> = (0..n).map(|k| k as f64 * h).collect();
            let contact = (rnd() * n as f64 * 1.2) as usize;
            let fd = 5.0 + 10.0 * rnd();
            let noise = [0.0, 0.01, 0.1, 1.0][case % 4];
            let f: Vec<f64> = (0..n)
                .map(|k| {
                    if k < contact {
                        -rnd()
                    } else {
                        let r = rnd();
                        if r < 0.002 {
                            f64::NAN
                        } else if r < 0.003 {
                            f64::INFINITY
                        } else {
                            fd * (1.0 - (-(t[k] - t[contact.min(n - 1)]) * 3.0).exp()) + noise * (rnd() - 0.5) + 1e-9
                        }
                    }
                })
                .collect();
            let e: Vec<f64> = (0..n).map(|_| 0.01 * (rnd() - 0.5)).collect();
            let end = t[n - 1];
            let onset = match case % 5 {
                0 => None,
                1 => Some(end * rnd()),
                2 => Some(end - 0.5),
                3 => Some(t[(n / 2).min(n - 1)]),
                _ => Some(end + 2.0),
            };
            let (b, s) = both(&t, &f, &e, fd, onset);
            assert_eq!(bits(&b), bits(&s), "case {case}: n {n}, contact {contact}, onset {onset:?}");
            differed += (b.settling_time.value().is_some()) as usize;
        }
        assert!(differed > 50, "{differed} cases with a settling time");
    }

    #[test]
    fn no_contact_and_single_samples() {
        let (b, s) = both(&[0.0, 0.1], &[-1.0, 0.0], &[0.0, 0.0], 10.0, Some(0.05));
        assert_eq!(bits(&b), bits(&s));
        let (b, s) = both(&[0.0], &[10.0], &[0.5], 10.0, None);
        assert_eq!(bits(&b), bits(&s));
        let (b, s) = both(&[], &[], &[], 10.0, None);
        assert_eq!(bits(&b), bits(&s));
    }
}
