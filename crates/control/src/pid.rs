//! Discrete PID with a first-order filtered derivative, integrator clamping, conditional
//! integration (anti-windup) and output saturation.
//!
//! Continuous prototype: `u = Kp e + Ki int(e) + Kd s/(Tf s + 1) e`, saturated to
//! `+-output_limit`. Discretisation (exact for a zero-order-held error):
//!
//! * filter state `y` with `y' = (e - y)/Tf`: `y_{k+1} = e_k + (y_k - e_k) exp(-dt/Tf)`;
//! * derivative term at `t_k`: `Kd (e_k - y_k)/Tf` (the derivative of the filtered signal);
//!   its response to a unit step at `t = 0` is exactly `Kd/Tf exp(-t_k/Tf)` at the samples;
//! * integrator stored in output units `I = Ki int(e)`, advanced by forward Euler
//!   `I += Ki e dt` *after* the output is formed, clamped to `+-integrator_limit`, and not
//!   advanced when the (unsaturated) output is beyond `output_limit` and the error would push
//!   it further (conditional integration).

/// When the PID is allowed to act, relative to the contact state of its arm.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Gating {
    /// Always active (e.g. tangential position loop, which is meaningful in free space too).
    Run,
    /// Out of contact: the integrator stops integrating, but the output (P + held I + D)
    /// is still applied.
    Freeze,
    /// Out of contact: output zero, integrator zeroed and derivative filter re-initialised
    /// (no derivative kick on re-contact).
    Reset,
}

/// PID gains and limits (units depend on the loop; see the loop's documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct PidParams {
    /// Master switch; a disabled PID outputs zero and keeps zero state.
    pub enabled: bool,
    /// Proportional gain.
    pub kp: f64,
    /// Integral gain (1/s times the proportional units).
    pub ki: f64,
    /// Derivative gain (s times the proportional units).
    pub kd: f64,
    /// Derivative filter time constant `Tf` (s), > 0.
    pub tf: f64,
    /// Clamp of the integrator contribution `|Ki int(e)|` (output units), >= 0.
    pub integrator_limit: f64,
    /// Saturation of the total output (output units), >= 0.
    pub output_limit: f64,
    /// Contact gating rule.
    pub gating: Gating,
}

impl PidParams {
    /// A disabled PID (all gains zero).
    pub fn off() -> Self {
        PidParams {
            enabled: false,
            kp: 0.0,
            ki: 0.0,
            kd: 0.0,
            tf: 0.01,
            integrator_limit: 0.0,
            output_limit: 0.0,
            gating: Gating::Run,
        }
    }

    pub(crate) fn validate(&self, name: &str) -> Result<(), String> {
        let fin = [self.kp, self.ki, self.kd, self.tf, self.integrator_limit, self.output_limit];
        if fin.iter().any(|v| !v.is_finite()) {
            return Err(format!("{name}: PID parameters must be finite"));
        }
        if self.tf <= 0.0 {
            return Err(format!("{name}: derivative filter time constant tf must be > 0"));
        }
        if self.integrator_limit < 0.0 || self.output_limit < 0.0 {
            return Err(format!("{name}: PID limits must be >= 0"));
        }
        Ok(())
    }
}

/// Internal state of one PID (plain data, part of the controller snapshot).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PidState {
    /// Integrator contribution `Ki int(e)` (output units).
    pub integrator: f64,
    /// First-order filtered error `y`.
    pub filtered: f64,
    /// Whether `filtered` has been initialised (first active sample sets `y = e`).
    pub initialized: bool,
}

/// The terms of one PID evaluation, for logging.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PidTerms {
    /// The error fed to the loop.
    pub error: f64,
    /// Proportional term.
    pub p: f64,
    /// Integrator contribution used in this output.
    pub i: f64,
    /// Filtered-derivative term.
    pub d: f64,
    /// Saturated output.
    pub output: f64,
    /// Whether the output was saturated.
    pub saturated: bool,
    /// Whether the loop was active (gating) this sample.
    pub active: bool,
}

impl PidState {
    /// One sample: error `e`, step `dt` (>= 0), whether the arm is in contact.
    pub fn update(&mut self, p: &PidParams, e: f64, dt: f64, in_contact: bool) -> PidTerms {
        let e = if e.is_finite() { e } else { 0.0 };
        if !p.enabled {
            *self = PidState::default();
            return PidTerms { error: e, ..Default::default() };
        }
        let active = in_contact || p.gating != Gating::Reset;
        if !active {
            *self = PidState::default();
            return PidTerms { error: e, ..Default::default() };
        }
        if !self.initialized {
            self.filtered = e;
            self.initialized = true;
        }
        let tp = p.kp * e;
        let td = p.kd * (e - self.filtered) / p.tf;
        let ti = self.integrator;
        let raw = tp + ti + td;
        let lim = p.output_limit;
        let out = raw.clamp(-lim, lim);
        let saturated = raw != out;
        // Filter update (exact ZOH discretisation).
        let a = (-dt.max(0.0) / p.tf).exp();
        self.filtered = e + (self.filtered - e) * a;
        // Conditional integration.
        let integrating = in_contact || p.gating == Gating::Run;
        let pushes_further = (raw > lim && e * p.ki > 0.0) || (raw < -lim && e * p.ki < 0.0);
        if integrating && !pushes_further && dt > 0.0 {
            let il = p.integrator_limit;
            self.integrator = (self.integrator + p.ki * e * dt).clamp(-il, il);
        }
        PidTerms { error: e, p: tp, i: ti, d: td, output: out, saturated, active: true }
    }
}
