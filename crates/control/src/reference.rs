//! Reference generator: approach along the surface normal with the half-rectified
//! sinusoidal velocity of paper Eq. 20, then (on contact detection) a smooth ramp of the
//! desired normal force and a smooth tangential path along the surface.
//!
//! All quantities are in task coordinates of the surface frame (see [`crate::task`]):
//! the normal coordinate `x_n` (signed distance of the tip from the surface line, > 0 on
//! the arm's side) and the tangential coordinate `s` (position along the tangent `t`).
use hydroarm_elementary::sin_cos;

/// Shape of the smooth transitions (0 -> 1 on `[0, 1]`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RampShape {
    /// `10 s^3 - 15 s^4 + 6 s^5`: zero first and second derivatives at both ends (C2).
    Quintic,
    /// `(1 - cos(pi s))/2`: zero first derivative at both ends (C1).
    RaisedCosine,
}

impl RampShape {
    /// Value, first and second derivative with respect to `s`, with `s` clamped to `[0, 1]`.
    pub fn eval(self, s: f64) -> (f64, f64, f64) {
        if !(s > 0.0) {
            return (0.0, 0.0, 0.0);
        }
        if s >= 1.0 {
            return (1.0, 0.0, 0.0);
        }
        match self {
            RampShape::Quintic => {
                let s2 = s * s;
                let s3 = s2 * s;
                (
                    s3 * (10.0 - 15.0 * s + 6.0 * s2),
                    30.0 * s2 * (1.0 - s) * (1.0 - s),
                    60.0 * s * (1.0 - s) * (1.0 - 2.0 * s),
                )
            }
            RampShape::RaisedCosine => {
                let pi = std::f64::consts::PI;
                (
                    0.5 * (1.0 - sin_cos(pi * s).1),
                    0.5 * pi * sin_cos(pi * s).0,
                    0.5 * pi * pi * sin_cos(pi * s).1,
                )
            }
        }
    }

    /// A ramp 0 -> 1 starting at `t0` lasting `duration` (>= 0): value, d/dt, d2/dt2.
    /// A zero duration is a step (derivatives zero).
    pub fn ramp(self, t: f64, t0: f64, duration: f64) -> (f64, f64, f64) {
        if duration <= 0.0 {
            return (if t >= t0 { 1.0 } else { 0.0 }, 0.0, 0.0);
        }
        let (v, d, dd) = self.eval((t - t0) / duration);
        (v, d / duration, dd / (duration * duration))
    }
}

/// Reference-generator parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceParams {
    /// Eq. 20 amplitude `a` (m): the normal approach distance covered by one positive
    /// half-cycle. Default 0.07 m (contact near 0.5 s for a 5 cm initial gap with the
    /// default period: `0.05 / sin(pi/4) = 0.0707`).
    pub amplitude: f64,
    /// Eq. 20 period `T` (s); Eq. 20 itself has `omega = pi/2`, i.e. `T = 4 s` (default).
    pub period: f64,
    /// Time at which the approach starts (s), default 0.
    pub start_time: f64,
    /// Desired normal force `F_d` per arm (N), default 10.
    pub force_desired: f64,
    /// Duration of the force ramp 0 -> `F_d` after contact detection (s), default 0.3.
    pub force_ramp_duration: f64,
    /// Shape of the force ramp, the normal-position blend and the tangential path.
    pub ramp_shape: RampShape,
    /// Tangential travel along `t` after contact (m), default 0.05 (may be negative).
    pub tangential_travel: f64,
    /// Delay of the tangential motion after contact detection (s), default 0.5.
    pub tangential_delay: f64,
    /// Duration of the tangential motion (s), default 2.0.
    pub tangential_duration: f64,
    /// Contact is detected when the measured normal force reaches this (N), default 1.0.
    pub contact_on_force: f64,
    /// Contact is considered lost when the force stays below this (N), default 0.2, for at
    /// least `contact_release_time`.
    pub contact_off_force: f64,
    /// Release time of the contact flag (s), default 0.02.
    pub contact_release_time: f64,
    /// Time constant of the first-order low-pass on the measured normal force that contact
    /// detection looks at (s), default 5 ms (0: unfiltered). At a 1 ms sample it divides
    /// white sensor noise by `sqrt(2 tau / dt + 1) = 3.3`.
    pub contact_filter_time: f64,
    /// The filtered force must stay at or above `contact_on_force` for this long before
    /// contact is declared (s), default 3 ms (three samples at 1 ms).
    pub contact_confirm_time: f64,
    /// Expected normal position: contact is declared only while the tip's measured distance
    /// to the surface (nominal kinematics) is at most this (m), default 0.02; in the contact
    /// phase, contact lost with the tip farther than this returns the reference to the
    /// Eq. 20 approach from where the tip is.
    pub contact_distance: f64,
    /// Time constant of the sensor tare (s), default 0.1: while the tip is farther than
    /// `contact_distance` from the surface and out of contact, the measured normal force is
    /// averaged with this time constant as the sensor's offset (each innovation clamped to
    /// `+-contact_on_force`), which is subtracted from every reading (0: no tare).
    pub force_tare_time: f64,
}

impl Default for ReferenceParams {
    fn default() -> Self {
        ReferenceParams {
            amplitude: 0.07,
            period: 4.0,
            start_time: 0.0,
            force_desired: 10.0,
            force_ramp_duration: 0.3,
            ramp_shape: RampShape::Quintic,
            tangential_travel: 0.05,
            tangential_delay: 0.5,
            tangential_duration: 2.0,
            contact_on_force: 1.0,
            contact_off_force: 0.2,
            contact_release_time: 0.02,
            contact_filter_time: 0.005,
            contact_confirm_time: 0.003,
            contact_distance: 0.02,
            force_tare_time: 0.1,
        }
    }
}

impl ReferenceParams {
    pub(crate) fn validate(&self) -> Result<(), String> {
        let v = [
            self.amplitude,
            self.period,
            self.start_time,
            self.force_desired,
            self.force_ramp_duration,
            self.tangential_travel,
            self.tangential_delay,
            self.tangential_duration,
            self.contact_on_force,
            self.contact_off_force,
            self.contact_release_time,
            self.contact_filter_time,
            self.contact_confirm_time,
            self.contact_distance,
            self.force_tare_time,
        ];
        if v.iter().any(|x| !x.is_finite()) {
            return Err("reference: parameters must be finite".into());
        }
        if self.period <= 0.0 {
            return Err("reference: period must be > 0".into());
        }
        if self.amplitude < 0.0 || self.force_desired < 0.0 {
            return Err("reference: amplitude and force_desired must be >= 0".into());
        }
        if self.force_ramp_duration < 0.0
            || self.tangential_delay < 0.0
            || self.tangential_duration < 0.0
            || self.contact_release_time < 0.0
            || self.contact_filter_time < 0.0
            || self.contact_confirm_time < 0.0
            || self.force_tare_time < 0.0
        {
            return Err("reference: durations must be >= 0".into());
        }
        if !(self.contact_distance > 0.0) {
            return Err("reference: contact_distance must be > 0".into());
        }
        if !(self.contact_off_force < self.contact_on_force) || self.contact_on_force <= 0.0 {
            return Err("reference: need 0 < contact_off_force < contact_on_force (hysteresis)".into());
        }
        Ok(())
    }
}

/// Eq. 20: `v(t) = a (2 pi / T) cos(2 pi t / T)` where the cosine is positive, else 0
/// (with the paper's `T = 4 s`: `a (pi/2) cos(t pi/2) swi(cos(t pi/2), 0)`).
/// Returns `(displacement, velocity, acceleration)` of the approach, the displacement being
/// the exact integral of the velocity from `t = 0` (0 for `t <= 0`).
pub fn eq20_profile(a: f64, period: f64, t: f64) -> (f64, f64, f64) {
    use std::f64::consts::{FRAC_PI_2, PI, TAU};
    if !(t > 0.0) {
        // Before the start the approach has not begun. (Eq. 20 starts at full speed a*omega.)
        return (0.0, 0.0, 0.0);
    }
    let w = TAU / period;
    let u = w * t;
    let (su, c) = sin_cos(u);
    // Integral of max(cos, 0) from 0 to u: lobes centred at 2 pi k contribute 2 each.
    let up = u + FRAC_PI_2;
    let k = (up / TAU).floor();
    let r = up - TAU * k;
    let partial = if r < PI { 1.0 - sin_cos(r).1 } else { 2.0 };
    let integral = 2.0 * k + partial - 1.0;
    if c > 0.0 {
        (a * integral, a * w * c, -a * w * w * su)
    } else {
        (a * integral, 0.0, 0.0)
    }
}

/// Phase of one arm's reference.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Before the first sample.
    Idle,
    /// Free-space approach (Eq. 20), from the first sample or after contact was truly lost.
    Approach,
    /// Contact detected (and not truly lost since): force ramp, normal blend to the surface,
    /// tangential path.
    Contact,
}

/// Task-space reference of one arm at one instant (surface frame).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TaskReference {
    /// Normal coordinate `x_n` (m), velocity (m/s) and acceleration (m/s^2) relative to the surface.
    pub xn: f64,
    pub vn: f64,
    pub an: f64,
    /// Tangential coordinate `s` (m), velocity and acceleration.
    pub s: f64,
    pub vs: f64,
    pub as_: f64,
    /// Desired normal contact force (N), >= 0 (compressive).
    pub force_n: f64,
}

/// Plain-data state of one arm's reference generator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferenceState {
    pub phase: Phase,
    /// Normal and tangential tip coordinates at the first sample.
    pub xn0: f64,
    pub s0: f64,
    /// Contact detection time (valid in `Phase::Contact`).
    pub t_contact: f64,
    /// Reference normal coordinate at contact detection.
    pub xn_latch: f64,
    /// Start time of the current Eq. 20 approach (the parameter `start_time`, or the time
    /// contact was lost).
    pub t_approach: f64,
}

impl Default for ReferenceState {
    fn default() -> Self {
        ReferenceState { phase: Phase::Idle, xn0: 0.0, s0: 0.0, t_contact: 0.0, xn_latch: 0.0, t_approach: 0.0 }
    }
}

impl ReferenceState {
    /// Evaluate the reference at `t` in the current phase (no state change).
    pub fn evaluate(&self, p: &ReferenceParams, t: f64) -> TaskReference {
        match self.phase {
            Phase::Idle => TaskReference::default(),
            Phase::Approach => {
                let (d, v, a) = eq20_profile(p.amplitude, p.period, t - self.t_approach);
                TaskReference {
                    xn: self.xn0 - d,
                    vn: -v,
                    an: -a,
                    s: self.s0,
                    ..Default::default()
                }
            }
            Phase::Contact => {
                let sh = p.ramp_shape;
                let (f, _, _) = sh.ramp(t, self.t_contact, p.force_ramp_duration);
                // Normal: blend from the latched reference to the surface (x_n = 0).
                let (b, bd, bdd) = sh.ramp(t, self.t_contact, p.force_ramp_duration);
                let x0 = self.xn_latch;
                let (g, gd, gdd) =
                    sh.ramp(t, self.t_contact + p.tangential_delay, p.tangential_duration);
                TaskReference {
                    xn: x0 * (1.0 - b),
                    vn: -x0 * bd,
                    an: -x0 * bdd,
                    s: self.s0 + p.tangential_travel * g,
                    vs: p.tangential_travel * gd,
                    as_: p.tangential_travel * gdd,
                    force_n: p.force_desired * f,
                }
            }
        }
    }

    /// Advance the phase at time `t` given the tip's task coordinates and whether contact is
    /// (debounced) present: the first sample starts the approach; contact switches to the
    /// contact phase; contact lost with the tip farther than `contact_distance` from the
    /// surface restarts the approach (Eq. 20 from `t`, from the tip's position).
    pub fn advance(&mut self, p: &ReferenceParams, t: f64, xn: f64, s: f64, contact: bool) {
        if self.phase == Phase::Idle {
            self.phase = Phase::Approach;
            self.xn0 = xn;
            self.s0 = s;
            self.t_approach = p.start_time;
        }
        if self.phase == Phase::Contact && !contact && xn > p.contact_distance {
            self.phase = Phase::Approach;
            self.xn0 = xn;
            self.s0 = s;
            self.t_approach = t;
        }
        if self.phase == Phase::Approach && contact {
            let r = self.evaluate(p, t);
            self.phase = Phase::Contact;
            self.t_contact = t;
            self.xn_latch = r.xn;
        }
    }
}
