//! The sampled-data dual-arm controller.

use hydroarm_elementary::tanh;
use crate::boundary::{BoundaryParams, Constraint};
use crate::model::{NominalModel, NominalState, Terms};
use crate::params::{ControllerParams, Mode, ParamError};
use crate::pid::{PidState, PidTerms};
use crate::reference::{Phase, ReferenceParams, ReferenceState, TaskReference};
use crate::task::dot;

/// Measurements of one arm for one sample.
#[derive(Debug, Clone, Copy)]
pub struct ArmInputs<'a> {
    /// Joint angles (rad), length N.
    pub q: &'a [f64],
    /// Joint rates (rad/s), length N.
    pub qd: &'a [f64],
    /// Measured compressive normal contact force `F_n` (N), along +n on the tip.
    pub force_normal: f64,
    /// Measured tangential contact force `F_t` (N): component along `t` of the force of the
    /// surface on the tip.
    pub force_tangential: f64,
}

/// Measurements for one sample.
#[derive(Debug, Clone, Copy)]
pub struct Inputs<'a> {
    pub left: ArmInputs<'a>,
    pub right: ArmInputs<'a>,
    /// Measured water current `[v_y, v_z]` (m/s), if available.
    pub current: Option<[f64; 2]>,
}

/// What was wrong with an arm's inputs (the arm then gets a safe fallback command and its
/// controller state is not advanced).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputFault {
    /// `q` or `qd` has the wrong length.
    WrongLength,
    /// `q` has a non-finite entry: the torque is zero.
    NonFiniteAngle,
    /// `qd` or a force has a non-finite entry: the torque is the nominal gravity/buoyancy
    /// compensation only.
    NonFiniteRateOrForce,
}

/// Per-arm outputs and log signals. Every field is finite.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ArmOutputs {
    /// Commanded joint torques (N m), after saturation.
    pub tau: Vec<f64>,
    /// `tau_IC = tau_impedance + tau_force_ff + tau_joint_damping + tau_gravity`.
    pub tau_ic: Vec<f64>,
    /// `J^T [K_p (x_r - x) + K_v (v_r - v)]` (Eq. 9).
    pub tau_impedance: Vec<f64>,
    /// `tau_E`: `J^T (-F_d,ref n)`.
    pub tau_force_ff: Vec<f64>,
    /// `tau_v`: `-b q'`.
    pub tau_joint_damping: Vec<f64>,
    /// `tau_g`: nominal `G(q)`.
    pub tau_gravity: Vec<f64>,
    /// `tau_PID = tau_pid_force + tau_pid_tangential` (zero in conventional mode).
    pub tau_pid: Vec<f64>,
    pub tau_pid_force: Vec<f64>,
    pub tau_pid_tangential: Vec<f64>,
    /// `tau_H = added mass + Coriolis + drag + friction` (zero in conventional mode).
    pub tau_h: Vec<f64>,
    pub tau_h_added_mass: Vec<f64>,
    pub tau_h_coriolis: Vec<f64>,
    pub tau_h_drag: Vec<f64>,
    pub tau_h_friction: Vec<f64>,
    /// Virtual boundaries: barrier force plus command filtering, mapped by `J^T`.
    /// `tau_ic + tau_pid + tau_h + tau_boundary` is the command before saturation.
    pub tau_boundary: Vec<f64>,
    /// Uniform scale applied by the torque saturation (1 = not saturated).
    pub saturation_scale: f64,
    /// Measured tip position and velocity (from the nominal kinematics), `[y, z]`.
    pub tip: [f64; 2],
    pub tip_velocity: [f64; 2],
    /// Reference tip position, velocity, acceleration `[y, z]` (before force shaping).
    pub ref_position: [f64; 2],
    pub ref_velocity: [f64; 2],
    pub ref_acceleration: [f64; 2],
    /// Compliance-shaped references `x_r`, `v_r` `[y, z]`.
    pub shaped_position: [f64; 2],
    pub shaped_velocity: [f64; 2],
    /// Desired contact force on the tip `[y, z]` (`F_d,ref n`) and its normal magnitude.
    pub ref_force: [f64; 2],
    pub ref_force_normal: f64,
    /// Task-space errors (reference - measured): normal position (m), tangential position
    /// (m), normal and tangential velocity (m/s), normal force `F_d,ref - F_n` (N).
    pub err_normal: f64,
    pub err_tangential: f64,
    pub err_normal_velocity: f64,
    pub err_tangential_velocity: f64,
    pub err_force: f64,
    /// Tip task coordinates: signed distance to the surface and tangential position (m).
    pub surface_distance: f64,
    pub tangential_position: f64,
    /// PID terms and integrator states.
    pub pid_force: PidTerms,
    pub pid_tangential: PidTerms,
    pub pid_force_integrator: f64,
    pub pid_tangential_integrator: f64,
    /// Compliance integral `xi` (normal, tangential) (m).
    pub compliance_offset: [f64; 2],
    /// Distance to the nearest virtual boundary (m): half-planes and the other arm's tip
    /// (minus the minimum tip distance). Negative if violated.
    pub boundary_distance: f64,
    /// Barrier force on the tip `[y, z]` (N).
    pub boundary_force: [f64; 2],
    /// Manipulability `sqrt(det(J J^T))` (m^2): near 0 at a stretched or folded arm, where
    /// the tip has no authority along the arm (the controller stays finite there).
    pub manipulability: f64,
    /// Debounced contact flag, whether contact has been detected once, and when.
    pub in_contact: bool,
    pub contact_latched: bool,
    pub t_contact: Option<f64>,
    pub phase: Option<Phase>,
    /// Input problem for this arm, if any.
    pub fault: Option<InputFault>,
}

impl ArmOutputs {
    /// Outputs of an N-joint arm with every torque vector sized (zero), so that
    /// [`Controller::sample_into`] writes into them without allocating.
    pub fn with_dof(n: usize) -> Self {
        let z = || vec![0.0; n];
        ArmOutputs {
            tau: z(),
            tau_ic: z(),
            tau_impedance: z(),
            tau_force_ff: z(),
            tau_joint_damping: z(),
            tau_gravity: z(),
            tau_pid: z(),
            tau_pid_force: z(),
            tau_pid_tangential: z(),
            tau_h: z(),
            tau_h_added_mass: z(),
            tau_h_coriolis: z(),
            tau_h_drag: z(),
            tau_h_friction: z(),
            tau_boundary: z(),
            saturation_scale: 1.0,
            ..Default::default()
        }
    }
}

/// Outputs of one sample.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Outputs {
    pub left: ArmOutputs,
    pub right: ArmOutputs,
    /// Distance between the two tips (m).
    pub tip_distance: f64,
    /// Whether the measured current was unusable (non-finite) and the default was used.
    pub current_fault: bool,
}

/// Plain-data internal state of one arm.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ArmState {
    pub reference: ReferenceState,
    /// Debounced contact flag.
    pub in_contact: bool,
    /// Time spent below the release threshold while in contact (s).
    pub below_time: f64,
    /// Time the filtered force has stayed at or above the detection threshold near the
    /// surface while out of contact (s).
    pub above_time: f64,
    /// Low-pass filtered normal force that contact detection looks at (N, tared).
    pub force_filtered: f64,
    /// Sensor offset estimated in free space (N), subtracted from the normal force.
    pub tare: f64,
    /// Compliance integral `xi` (normal, tangential) (m).
    pub xi: [f64; 2],
    pub pid_force: PidState,
    pub pid_tangential: PidState,
    /// Low-passed joint rates of [`ControllerParams::rate_filter_cutoff`] (rad/s; the first
    /// [`MAX_FILTERED_JOINTS`] joints) and whether they hold a sample yet.
    pub rate_filtered: [f64; MAX_FILTERED_JOINTS],
    pub rate_filter_initialized: bool,
}

/// Joints per arm the measured-rate low-pass can hold ([`ControllerParams::rate_filter_cutoff`]).
pub const MAX_FILTERED_JOINTS: usize = 4;

/// Plain-data internal state of the controller; `restore(snapshot())` continues
/// bit-identically. [`ControllerState::to_vec`] / [`ControllerState::from_vec`] give a flat
/// `f64` form of length [`ControllerState::LEN`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ControllerState {
    pub arms: [ArmState; 2],
}

const ARM_LEN: usize = 20 + MAX_FILTERED_JOINTS;

impl ControllerState {
    /// Length of the flat form.
    pub const LEN: usize = 2 * ARM_LEN;

    /// Flat form (booleans as 0/1, the phase as 0 idle, 1 approach, 2 contact).
    pub fn to_vec(&self) -> Vec<f64> {
        let mut v = Vec::with_capacity(Self::LEN);
        for a in &self.arms {
            let r = &a.reference;
            v.push(match r.phase {
                Phase::Idle => 0.0,
                Phase::Approach => 1.0,
                Phase::Contact => 2.0,
            });
            v.extend([r.xn0, r.s0, r.t_contact, r.xn_latch]);
            v.push(a.in_contact as u8 as f64);
            v.push(a.below_time);
            v.extend(a.xi);
            for p in [&a.pid_force, &a.pid_tangential] {
                v.extend([p.integrator, p.filtered, p.initialized as u8 as f64]);
            }
            v.extend([r.t_approach, a.above_time, a.force_filtered, a.tare]);
            v.push(a.rate_filter_initialized as u8 as f64);
            v.extend(a.rate_filtered);
        }
        v
    }

    /// Inverse of [`to_vec`](Self::to_vec); `None` if the length or an entry is invalid.
    pub fn from_vec(v: &[f64]) -> Option<Self> {
        if v.len() != Self::LEN || v.iter().any(|x| !x.is_finite()) {
            return None;
        }
        let flag = |x: f64| if x == 0.0 { Some(false) } else if x == 1.0 { Some(true) } else { None };
        let mut s = ControllerState::default();
        for (i, a) in s.arms.iter_mut().enumerate() {
            let w = &v[i * ARM_LEN..(i + 1) * ARM_LEN];
            a.reference = ReferenceState {
                phase: if w[0] == 0.0 {
                    Phase::Idle
                } else if w[0] == 1.0 {
                    Phase::Approach
                } else if w[0] == 2.0 {
                    Phase::Contact
                } else {
                    return None;
                },
                xn0: w[1],
                s0: w[2],
                t_contact: w[3],
                xn_latch: w[4],
                t_approach: w[15],
            };
            a.in_contact = flag(w[5])?;
            a.below_time = w[6];
            a.xi = [w[7], w[8]];
            a.pid_force = PidState { integrator: w[9], filtered: w[10], initialized: flag(w[11])? };
            a.pid_tangential = PidState { integrator: w[12], filtered: w[13], initialized: flag(w[14])? };
            a.above_time = w[16];
            a.force_filtered = w[17];
            a.tare = w[18];
            a.rate_filter_initialized = flag(w[19])?;
            a.rate_filtered.copy_from_slice(&w[20..20 + MAX_FILTERED_JOINTS]);
        }
        Some(s)
    }
}

/// The dual-arm hybrid impedance controller over a nominal model `M` of each arm.
///
/// Call [`sample`](Self::sample) once per communication step; the caller holds the torques
/// constant until the next call (zero-order hold). Deterministic: the output depends only on
/// the parameters, the state and the inputs. Each sample evaluates each arm's nominal model
/// once ([`NominalModel::evaluate`]) into a [`NominalState`] that every term of the law reads.
#[derive(Debug, Clone)]
pub struct Controller<M> {
    params: ControllerParams,
    models: [M; 2],
    state: ControllerState,
    /// The nominal model of each arm at the present sample.
    nominal: [NominalState; 2],
}

/// An arm's measured tip motion at one sample: position from the nominal kinematics and
/// velocity `J(q) q'` (internal).
#[derive(Debug, Clone, Copy)]
struct TipMotion {
    p: [f64; 2],
    v: [f64; 2],
}

/// Task-space commands of one arm at one sample, world frame (internal).
struct TaskCommands {
    /// Impedance law with compliance shaping, paper Eq. 9.
    u_imp: [f64; 2],
    /// Force feed-forward `-F_d,ref n`.
    u_ff: [f64; 2],
    /// Hybrid force PID along `n` and position PID along `t`.
    u_pf: [f64; 2],
    u_pt: [f64; 2],
    /// Shaped references (normal, tangential): position and velocity.
    xr: [f64; 2],
    vr: [f64; 2],
    pid_force: PidTerms,
    pid_tangential: PidTerms,
    err_force: f64,
    err_tangential: f64,
}

/// Virtual-boundary result of one arm (internal).
struct BoundaryCommand {
    /// Command filtering plus barrier force, world frame.
    u_bnd: [f64; 2],
    /// Barrier force alone.
    u_bar: [f64; 2],
    /// Distance to the nearest boundary (infinite without boundaries).
    distance: f64,
}

impl<M: NominalModel> Controller<M> {
    /// A controller for the left and right arm models (index 0 = left, 1 = right).
    pub fn new(params: ControllerParams, left: M, right: M) -> Result<Self, ParamError> {
        params.validate()?;
        if left.dof() == 0 || right.dof() == 0 {
            return Err(ParamError("nominal models must have at least one joint".into()));
        }
        check_rate_filter(&params, left.dof().max(right.dof()))?;
        let nominal = [NominalState::with_dof(left.dof()), NominalState::with_dof(right.dof())];
        Ok(Controller { params, models: [left, right], state: ControllerState::default(), nominal })
    }

    pub fn params(&self) -> &ControllerParams {
        &self.params
    }

    /// Replace the parameters (validated); the internal state is kept.
    pub fn set_params(&mut self, params: ControllerParams) -> Result<(), ParamError> {
        params.validate()?;
        check_rate_filter(&params, self.models[0].dof().max(self.models[1].dof()))?;
        self.params = params;
        Ok(())
    }

    pub fn models(&self) -> &[M; 2] {
        &self.models
    }

    /// Back to the initial state (the next sample latches the approach start again).
    pub fn reset(&mut self) {
        self.state = ControllerState::default();
    }

    pub fn snapshot(&self) -> ControllerState {
        self.state
    }

    pub fn restore(&mut self, state: &ControllerState) {
        self.state = *state;
    }

    /// Latches each idle arm's approach start from `inputs` at time `t`, as its first
    /// sample would (the tip's task coordinates from the measured angles), and nothing
    /// else: a master that feeds the first sample other values than the initial posture
    /// (fmpy's SSP runner starts every connection at 0) then still approaches from the
    /// posture. An arm with faulty inputs stays idle.
    pub fn latch_approach(&mut self, t: f64, inputs: &Inputs) {
        let t = if t.is_finite() { t } else { 0.0 };
        let current = inputs.current.filter(|c| c.iter().all(|x| x.is_finite())).unwrap_or(self.params.default_current);
        let terms = self.terms();
        for i in 0..2 {
            let a = [&inputs.left, &inputs.right][i];
            if input_fault(self.models[i].dof(), a).is_some() || self.state.arms[i].reference.phase != Phase::Idle {
                continue;
            }
            let ns = &mut self.nominal[i];
            self.models[i].evaluate(a.q, a.qd, current, terms, ns);
            let p = ns.tip;
            if !p.iter().all(|x| x.is_finite()) {
                continue;
            }
            let (xn, s) = self.params.surface.to_task(p, t);
            let st = &mut self.state.arms[i];
            let contact = st.in_contact;
            st.reference.advance(&self.params.reference[i], t, xn, s, contact);
        }
    }

    /// One sample at time `t` (s) with step `dt` (s) to the next sample.
    pub fn sample(&mut self, t: f64, dt: f64, inputs: &Inputs) -> Outputs {
        let mut out = Outputs::default();
        self.sample_into(t, dt, inputs, &mut out);
        out
    }

    /// The model terms the law needs in the present mode.
    fn terms(&self) -> Terms {
        let hybrid = self.params.mode == Mode::Hybrid;
        let hp = &self.params.hybrid;
        Terms {
            gravity_buoyancy: self.params.impedance.gravity_compensation,
            added_mass: hybrid && hp.added_mass,
            coriolis: hybrid && hp.coriolis,
            drag: hybrid && hp.drag,
        }
    }

    /// As [`sample`](Self::sample), writing into `out` (no heap allocation once `out` and
    /// the nominal states have held a sample of these arms, e.g. [`ArmOutputs::with_dof`]).
    pub fn sample_into(&mut self, t: f64, dt: f64, inputs: &Inputs, out: &mut Outputs) {
        let t = if t.is_finite() { t } else { 0.0 };
        let dt = if dt.is_finite() && dt > 0.0 { dt } else { 0.0 };
        let (current, current_fault) = match inputs.current {
            Some(c) if c.iter().all(|x| x.is_finite()) => (c, false),
            Some(_) => (self.params.default_current, true),
            None => (self.params.default_current, false),
        };
        out.current_fault = current_fault;
        let terms = self.terms();
        // Pass 0: validation and the measured-rate low-pass (off: the inputs as they are).
        let mut faults = [None, None];
        let mut rates = [[0.0; MAX_FILTERED_JOINTS]; 2];
        let mut filtered = [inputs.left, inputs.right];
        for i in 0..2 {
            faults[i] = input_fault(self.models[i].dof(), [&inputs.left, &inputs.right][i]);
        }
        if self.params.rate_filter_cutoff > 0.0 {
            let a = 1.0 - (-2.0 * std::f64::consts::PI * self.params.rate_filter_cutoff * dt).exp();
            for i in 0..2 {
                if faults[i].is_none() {
                    let st = &mut self.state.arms[i];
                    let n = filtered[i].qd.len();
                    for (j, w) in filtered[i].qd.iter().enumerate() {
                        let y = &mut st.rate_filtered[j];
                        *y = if st.rate_filter_initialized { *y + a * (w - *y) } else { *w };
                    }
                    st.rate_filter_initialized = true;
                    rates[i][..n].copy_from_slice(&st.rate_filtered[..n]);
                }
            }
            for (f, r) in filtered.iter_mut().zip(&rates) {
                if f.qd.len() <= MAX_FILTERED_JOINTS {
                    f.qd = &r[..f.qd.len()];
                }
            }
        }
        let arm_in = [&filtered[0], &filtered[1]];
        // Pass 1: the nominal model of each arm, evaluated once.
        let mut tips: [Option<TipMotion>; 2] = [None, None];
        for i in 0..2 {
            if faults[i].is_none() {
                let a = arm_in[i];
                let ns = &mut self.nominal[i];
                self.models[i].evaluate(a.q, a.qd, current, terms, ns);
                let mut v = [0.0; 2];
                for (c, w) in ns.jacobian.iter().zip(a.qd) {
                    v[0] += c[0] * w;
                    v[1] += c[1] * w;
                }
                let p = ns.tip;
                if ns.jacobian.len() == a.q.len() && p.iter().chain(v.iter()).all(|x| x.is_finite()) {
                    tips[i] = Some(TipMotion { p, v });
                } else {
                    faults[i] = Some(InputFault::NonFiniteRateOrForce);
                }
            }
        }
        out.tip_distance = match (&tips[0], &tips[1]) {
            (Some(l), Some(r)) => ((l.p[0] - r.p[0]).powi(2) + (l.p[1] - r.p[1]).powi(2)).sqrt(),
            _ => 0.0,
        };
        // Pass 2: control law per arm.
        for i in 0..2 {
            let o = if i == 0 { &mut out.left } else { &mut out.right };
            match &tips[i] {
                Some(k) => {
                    let other = tips[1 - i];
                    self.arm_law(i, t, dt, arm_in[i], *k, other, o);
                }
                None => self.fallback(i, arm_in[i], faults[i], o),
            }
            o.fault = faults[i];
        }
    }

    /// Safe command for an arm with faulty inputs.
    fn fallback(&self, i: usize, a: &ArmInputs, fault: Option<InputFault>, o: &mut ArmOutputs) {
        let m = &self.models[i];
        let n = m.dof();
        *o = ArmOutputs { saturation_scale: 1.0, ..Default::default() };
        for v in [
            &mut o.tau, &mut o.tau_ic, &mut o.tau_impedance, &mut o.tau_force_ff, &mut o.tau_joint_damping,
            &mut o.tau_gravity, &mut o.tau_pid, &mut o.tau_pid_force, &mut o.tau_pid_tangential, &mut o.tau_h,
            &mut o.tau_h_added_mass, &mut o.tau_h_coriolis, &mut o.tau_h_drag, &mut o.tau_h_friction,
            &mut o.tau_boundary,
        ] {
            *v = vec![0.0; n];
        }
        if fault == Some(InputFault::NonFiniteRateOrForce) && self.params.impedance.gravity_compensation {
            let g = m.gravity_buoyancy(a.q);
            if g.len() == n && g.iter().all(|x| x.is_finite()) {
                let (s, scale) = saturate(&g, self.params.torque_limit);
                o.tau = s;
                o.saturation_scale = scale;
                o.tau_gravity = g.clone();
                o.tau_ic = g;
            }
        }
        let st = &self.state.arms[i];
        o.in_contact = st.in_contact;
        o.contact_latched = st.reference.phase == Phase::Contact;
        o.t_contact = o.contact_latched.then_some(st.reference.t_contact);
        o.phase = Some(st.reference.phase);
    }

    /// The control law of arm `i` (paper Eq. 4-10) from its nominal state: contact
    /// detection, reference, task-space commands, virtual boundaries, joint torques, log.
    #[allow(clippy::too_many_arguments)]
    fn arm_law(&mut self, i: usize, t: f64, dt: f64, a: &ArmInputs, k: TipMotion, other: Option<TipMotion>, o: &mut ArmOutputs) {
        let prm = &self.params;
        let sf = &prm.surface;
        let st = &mut self.state.arms[i];
        let ns = &self.nominal[i];
        let (xn, s) = sf.to_task(k.p, t);
        let vn = dot(sf.normal(), k.v) - sf.normal_velocity;
        let vt = dot(sf.tangent(), k.v);
        let rp = &prm.reference[i];
        let f_n = detect_contact(st, rp, dt, xn, a.force_normal);
        let r = advance_reference(st, rp, t, xn, s);
        let in_contact_phase = st.reference.phase == Phase::Contact;
        let cmd = task_commands(prm, st, dt, [xn, s], [vn, vt], f_n, a.force_tangential, &r, in_contact_phase);
        let u_cmd = [
            cmd.u_imp[0] + cmd.u_ff[0] + cmd.u_pf[0] + cmd.u_pt[0],
            cmd.u_imp[1] + cmd.u_ff[1] + cmd.u_pf[1] + cmd.u_pt[1],
        ];
        let bnd = boundary_command(&prm.boundaries, i, k, other, u_cmd);
        joint_torques(prm, ns, a, f_n, vt, &r, &cmd, &bnd, o);
        log_outputs(prm, st, &r, &cmd, &bnd, k, ns, [xn, s], [vn, vt], t, in_contact_phase, o);
    }
}

/// The measured-rate low-pass keeps [`MAX_FILTERED_JOINTS`] rates per arm.
fn check_rate_filter(params: &ControllerParams, dof: usize) -> Result<(), ParamError> {
    if params.rate_filter_cutoff > 0.0 && dof > MAX_FILTERED_JOINTS {
        return Err(ParamError(format!("rate_filter_cutoff: the rate low-pass holds at most {MAX_FILTERED_JOINTS} joints per arm (got {dof})")));
    }
    Ok(())
}

/// What is wrong with an arm's inputs, if anything.
fn input_fault(n: usize, a: &ArmInputs) -> Option<InputFault> {
    if a.q.len() != n || a.qd.len() != n {
        Some(InputFault::WrongLength)
    } else if a.q.iter().any(|x| !x.is_finite()) {
        Some(InputFault::NonFiniteAngle)
    } else if a.qd.iter().any(|x| !x.is_finite()) || !a.force_normal.is_finite() || !a.force_tangential.is_finite() {
        Some(InputFault::NonFiniteRateOrForce)
    } else {
        None
    }
}

/// Sensor tare and contact detection; returns the tared normal force.
///
/// Tare: in free space, away from the surface, the reading is the offset. Each innovation is
/// clamped to the contact threshold, so that noise averages out while a real force away from
/// the surface (an obstacle) barely moves the tare. Detection: a first-order low-pass of the
/// force (time constant tau_f, backward Euler `y += (f - y) dt / (tau_f + dt)`), at or above
/// the on-threshold for `contact_confirm_time` with the tip within `contact_distance` of the
/// surface; lost after `contact_release_time` below the off-threshold.
fn detect_contact(st: &mut ArmState, rp: &ReferenceParams, dt: f64, xn: f64, force_normal: f64) -> f64 {
    if rp.force_tare_time > 0.0 && !st.in_contact && st.reference.phase != Phase::Contact && xn > rp.contact_distance {
        let e = (force_normal - st.tare).clamp(-rp.contact_on_force, rp.contact_on_force);
        st.tare += e * (dt / (rp.force_tare_time + dt));
    }
    let f_n = force_normal - st.tare;
    let alpha = if rp.contact_filter_time > 0.0 { dt / (rp.contact_filter_time + dt) } else { 1.0 };
    st.force_filtered += (f_n - st.force_filtered) * alpha;
    let ff = st.force_filtered;
    if st.in_contact {
        st.above_time = 0.0;
        if ff < rp.contact_off_force {
            st.below_time += dt;
            if st.below_time >= rp.contact_release_time {
                st.in_contact = false;
                st.below_time = 0.0;
            }
        } else {
            st.below_time = 0.0;
        }
    } else if ff >= rp.contact_on_force && xn <= rp.contact_distance {
        st.above_time += dt;
        if st.above_time >= rp.contact_confirm_time * (1.0 - 1e-9) {
            st.in_contact = true;
            st.above_time = 0.0;
            st.below_time = 0.0;
        }
    } else {
        st.above_time = 0.0;
    }
    f_n
}

/// Advance the reference state machine and evaluate the reference (paper Eq. 20); leaving
/// contact resets the compliance integral.
fn advance_reference(st: &mut ArmState, rp: &ReferenceParams, t: f64, xn: f64, s: f64) -> TaskReference {
    let was_contact = st.reference.phase == Phase::Contact;
    st.reference.advance(rp, t, xn, s, st.in_contact);
    if was_contact && st.reference.phase == Phase::Approach {
        st.xi = [0.0; 2];
    }
    st.reference.evaluate(rp, t)
}

/// Impedance with compliance shaping (see the params module docs), force feed-forward and the
/// hybrid PIDs, as task-space commands in the world frame. `x = (x_n, s)`, `v = (v_n, v_t)`.
#[allow(clippy::too_many_arguments)]
fn task_commands(
    prm: &ControllerParams,
    st: &mut ArmState,
    dt: f64,
    x: [f64; 2],
    v: [f64; 2],
    f_n: f64,
    f_t: f64,
    r: &TaskReference,
    in_contact_phase: bool,
) -> TaskCommands {
    let im = &prm.impedance;
    let sf = &prm.surface;
    let e_fn = f_n - r.force_n;
    let e_ft = f_t;
    let lim_x = im.position_shift_limit;
    let lim_v = im.velocity_shift_limit;
    let shift_n = (im.k_fq.normal * e_fn + st.xi[0]).clamp(-lim_x, lim_x);
    let shift_t = (im.k_fq.tangential * e_ft + st.xi[1]).clamp(-lim_x, lim_x);
    let vshift_n = (im.k_ft.normal * e_fn).clamp(-lim_v, lim_v);
    let vshift_t = (im.k_ft.tangential * e_ft).clamp(-lim_v, lim_v);
    let xr = [r.xn + shift_n, r.s + shift_t];
    let vr = [r.vn + vshift_n, r.vs + vshift_t];
    let u_imp_n = im.kp.normal * (xr[0] - x[0]) + im.kv.normal * (vr[0] - v[0]);
    let u_imp_t = im.kp.tangential * (xr[1] - x[1]) + im.kv.tangential * (vr[1] - v[1]);
    if in_contact_phase {
        st.xi[0] = (st.xi[0] + vshift_n * dt).clamp(-lim_x, lim_x);
        st.xi[1] = (st.xi[1] + vshift_t * dt).clamp(-lim_x, lim_x);
    }
    let u_ff_n = if im.force_feedforward { -r.force_n } else { 0.0 };
    let e_f = r.force_n - f_n;
    let e_s = r.s - x[1];
    let (pf, pt) = if prm.mode == Mode::Hybrid {
        let pf = st.pid_force.update(&prm.hybrid.force_pid, e_f, dt, st.in_contact);
        let pt = st.pid_tangential.update(&prm.hybrid.tangential_pid, e_s, dt, st.in_contact);
        (pf, pt)
    } else {
        st.pid_force = PidState::default();
        st.pid_tangential = PidState::default();
        (PidTerms { error: e_f, ..Default::default() }, PidTerms { error: e_s, ..Default::default() })
    };
    TaskCommands {
        u_imp: sf.vec_to_world(u_imp_n, u_imp_t),
        u_ff: sf.vec_to_world(u_ff_n, 0.0),
        u_pf: sf.vec_to_world(-pf.output, 0.0),
        u_pt: sf.vec_to_world(0.0, pt.output),
        xr,
        vr,
        pid_force: pf,
        pid_tangential: pt,
        err_force: e_f,
        err_tangential: e_s,
    }
}

/// Virtual boundaries: the half-planes and the other arm's tip. Each active boundary removes
/// the part of `u_cmd` pushing into it (weighted by its activation) and adds its barrier force.
fn boundary_command(bp: &BoundaryParams, i: usize, k: TipMotion, other: Option<TipMotion>, u_cmd: [f64; 2]) -> BoundaryCommand {
    let planes = bp.half_planes.iter().map(|h| {
        let (n, d) = h.distance(k.p);
        Constraint { n, d, dd: dot(n, k.v) }
    });
    let tip = other.map(|o| {
        let dp = [k.p[0] - o.p[0], k.p[1] - o.p[1]];
        let len = (dp[0] * dp[0] + dp[1] * dp[1]).sqrt();
        // Direction away from the other tip; if the tips coincide use the shoulder order.
        let n = if len > 1e-9 { [dp[0] / len, dp[1] / len] } else if i == 0 { [-1.0, 0.0] } else { [1.0, 0.0] };
        let dv = [k.v[0] - o.v[0], k.v[1] - o.v[1]];
        // Each arm takes half of the closing rate.
        Constraint { n, d: len - bp.min_tip_distance, dd: 0.5 * dot(n, dv) }
    });
    let mut distance = f64::INFINITY;
    let mut u = u_cmd;
    let mut u_bar = [0.0; 2];
    for c in planes.chain(tip) {
        distance = distance.min(c.d);
        if bp.enabled {
            let w = bp.activation(c.d);
            if w > 0.0 {
                let push = dot(c.n, u);
                if push < 0.0 {
                    u[0] -= w * push * c.n[0];
                    u[1] -= w * push * c.n[1];
                }
                let f = bp.barrier(&c);
                u_bar[0] += f * c.n[0];
                u_bar[1] += f * c.n[1];
            }
        }
    }
    BoundaryCommand { u_bnd: [u[0] - u_cmd[0] + u_bar[0], u[1] - u_cmd[1] + u_bar[1]], u_bar, distance }
}

/// `src` if it has length `n` and is finite, else `None` (the term is then `n` zeros:
/// defence in depth).
fn finite_part(src: &[f64], n: usize) -> Option<&[f64]> {
    (src.len() == n && src.iter().all(|x| x.is_finite())).then_some(src)
}

/// Joint-space torques of one arm (paper Eq. 4-10): `tau_IC`, `tau_PID`, `tau_H` from the
/// nominal state, the boundary term, and the saturated command, into `o`, one joint at a
/// time. The caller guarantees `ns.jacobian.len() == a.q.len() == a.qd.len()`.
#[allow(clippy::too_many_arguments)]
fn joint_torques(
    prm: &ControllerParams,
    ns: &NominalState,
    a: &ArmInputs,
    f_n: f64,
    vt: f64,
    r: &TaskReference,
    cmd: &TaskCommands,
    bnd: &BoundaryCommand,
    o: &mut ArmOutputs,
) {
    let n = a.q.len();
    let jac = &ns.jacobian[..n];
    let qd = &a.qd[..n];
    let im = &prm.impedance;
    let hp = &prm.hybrid;
    let sf = &prm.surface;
    let hybrid = prm.mode == Mode::Hybrid;
    {
        let ArmOutputs {
            tau, tau_ic, tau_impedance, tau_force_ff, tau_joint_damping, tau_gravity, tau_pid, tau_pid_force,
            tau_pid_tangential, tau_h, tau_h_added_mass, tau_h_coriolis, tau_h_drag, tau_h_friction, tau_boundary, ..
        } = o;
        for v in [
            tau, tau_ic, tau_impedance, tau_force_ff, tau_joint_damping, tau_gravity, tau_pid, tau_pid_force,
            tau_pid_tangential, tau_h, tau_h_added_mass, tau_h_coriolis, tau_h_drag, tau_h_friction, tau_boundary,
        ] {
            v.resize(n, 0.0);
        }
    }

    // tau_H: added mass M_A qdd_ref with qdd_ref = J^+ (a_ref - J' q') (damped least squares).
    o.tau_h_added_mass.fill(0.0);
    if hybrid && hp.added_mass && ns.added_mass.len() == n * n {
        let a_ref = sf.vec_to_world(r.an, r.as_);
        let b = ns.tip_bias_acceleration;
        if let Some(y) = dls_coefficients(jac, [a_ref[0] - b[0], a_ref[1] - b[1]], prm.dls_damping) {
            let qdd = |c: usize| jac[c][0] * y[0] + jac[c][1] * y[1];
            let ma = &ns.added_mass;
            for (row, t) in o.tau_h_added_mass.iter_mut().enumerate() {
                *t = (0..n).map(|c| ma[row * n + c] * qdd(c)).sum();
            }
            if !o.tau_h_added_mass.iter().all(|x| x.is_finite()) {
                o.tau_h_added_mass.iter_mut().for_each(|x| *x = 0.0);
            }
        }
    }
    let gravity = finite_part(&ns.gravity_buoyancy, n);
    let coriolis = finite_part(&ns.coriolis, n);
    let drag = finite_part(&ns.drag, n);
    let friction = (hybrid && hp.friction).then(|| {
        let rel = (sf.tangential_velocity - vt) / hp.friction_velocity_scale;
        let f = -hp.friction_coefficient * f_n.max(0.0) * tanh(rel);
        sf.vec_to_world(0.0, f)
    });
    // one joint's row of J^T u, from its Jacobian column c
    let jt = |c: &[f64; 2], u: [f64; 2]| c[0] * u[0] + c[1] * u[1];
    let part = |p: Option<&[f64]>, j: usize| p.map_or(0.0, |p| p[j]);
    for (j, (c, w)) in jac.iter().zip(qd).enumerate() {
        let impedance = jt(c, cmd.u_imp);
        let force_ff = jt(c, cmd.u_ff);
        let damping = -im.joint_damping * w;
        let grav = part(gravity, j);
        let pid_force = jt(c, cmd.u_pf);
        let pid_tangential = jt(c, cmd.u_pt);
        let boundary = jt(c, bnd.u_bnd);
        let added_mass = o.tau_h_added_mass[j];
        let cor = part(coriolis, j);
        let drg = part(drag, j);
        let fric = friction.map_or(0.0, |u| jt(c, u));
        let ic = [impedance, force_ff, damping, grav].into_iter().sum::<f64>();
        let pid = [pid_force, pid_tangential].into_iter().sum::<f64>();
        let h = [added_mass, cor, drg, fric].into_iter().sum::<f64>();
        o.tau_impedance[j] = impedance;
        o.tau_force_ff[j] = force_ff;
        o.tau_joint_damping[j] = damping;
        o.tau_gravity[j] = grav;
        o.tau_pid_force[j] = pid_force;
        o.tau_pid_tangential[j] = pid_tangential;
        o.tau_boundary[j] = boundary;
        o.tau_h_coriolis[j] = cor;
        o.tau_h_drag[j] = drg;
        o.tau_h_friction[j] = fric;
        o.tau_ic[j] = ic;
        o.tau_pid[j] = pid;
        o.tau_h[j] = h;
        o.tau[j] = [ic, pid, h, boundary].into_iter().sum::<f64>();
    }
    if !o.tau.iter().all(|x| x.is_finite()) {
        o.tau.iter_mut().for_each(|x| *x = 0.0);
    }
    o.saturation_scale = saturate_in_place(&mut o.tau, prm.torque_limit);
}

/// The logged signals of one arm into `o` (everything but the torques).
#[allow(clippy::too_many_arguments)]
fn log_outputs(
    prm: &ControllerParams,
    st: &ArmState,
    r: &TaskReference,
    cmd: &TaskCommands,
    bnd: &BoundaryCommand,
    k: TipMotion,
    ns: &NominalState,
    x: [f64; 2],
    v: [f64; 2],
    t: f64,
    in_contact_phase: bool,
    o: &mut ArmOutputs,
) {
    let sf = &prm.surface;
    let nv = sf.normal();
    o.tip = k.p;
    o.tip_velocity = k.v;
    o.ref_position = sf.to_world(r.xn, r.s, t);
    o.ref_velocity = sf.vec_to_world(r.vn + sf.normal_velocity, r.vs);
    o.ref_acceleration = sf.vec_to_world(r.an, r.as_);
    o.shaped_position = sf.to_world(cmd.xr[0], cmd.xr[1], t);
    o.shaped_velocity = sf.vec_to_world(cmd.vr[0] + sf.normal_velocity, cmd.vr[1]);
    o.ref_force = [r.force_n * nv[0], r.force_n * nv[1]];
    o.ref_force_normal = r.force_n;
    o.err_normal = r.xn - x[0];
    o.err_tangential = cmd.err_tangential;
    o.err_normal_velocity = r.vn - v[0];
    o.err_tangential_velocity = r.vs - v[1];
    o.err_force = cmd.err_force;
    o.surface_distance = x[0];
    o.tangential_position = x[1];
    o.pid_force = cmd.pid_force;
    o.pid_tangential = cmd.pid_tangential;
    o.pid_force_integrator = st.pid_force.integrator;
    o.pid_tangential_integrator = st.pid_tangential.integrator;
    o.compliance_offset = st.xi;
    o.boundary_distance = if bnd.distance.is_finite() { bnd.distance } else { f64::MAX };
    o.boundary_force = bnd.u_bar;
    o.manipulability = manipulability(&ns.jacobian);
    o.in_contact = st.in_contact;
    o.contact_latched = in_contact_phase;
    o.t_contact = in_contact_phase.then_some(st.reference.t_contact);
    o.phase = Some(st.reference.phase);
    o.fault = None;
}

#[cfg(feature = "plant")]
impl Controller<crate::plant_model::PlantNominal> {
    /// A controller whose nominal model is the Table 2 scenario's two arms
    /// ([`PlantNominal::default_left`](crate::PlantNominal::default_left) / `default_right`).
    pub fn with_plant_defaults(params: ControllerParams) -> Result<Self, ParamError> {
        use crate::plant_model::PlantNominal;
        Self::new(params, PlantNominal::default_left(), PlantNominal::default_right())
    }
}

/// Direction-preserving saturation: scale the whole vector so that every `|tau_j| <= limit`.
/// Returns the saturated vector and the scale (1 if within limits).
pub fn saturate(tau: &[f64], limit: f64) -> (Vec<f64>, f64) {
    let peak = tau.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(peak.is_finite()) {
        return (vec![0.0; tau.len()], 0.0);
    }
    if peak <= limit {
        return (tau.to_vec(), 1.0);
    }
    let scale = limit / peak;
    (tau.iter().map(|x| (x * scale).clamp(-limit, limit)).collect(), scale)
}

/// [`saturate`] in place; returns the scale.
fn saturate_in_place(tau: &mut [f64], limit: f64) -> f64 {
    let peak = tau.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if !(peak.is_finite()) {
        tau.iter_mut().for_each(|x| *x = 0.0);
        return 0.0;
    }
    if peak <= limit {
        return 1.0;
    }
    let scale = limit / peak;
    tau.iter_mut().for_each(|x| *x = (*x * scale).clamp(-limit, limit));
    scale
}

/// `sqrt(det(J J^T))` of a 2 x N Jacobian given by columns.
pub fn manipulability(jac: &[[f64; 2]]) -> f64 {
    let (mut a, mut b, mut c) = (0.0, 0.0, 0.0);
    for col in jac {
        a += col[0] * col[0];
        b += col[0] * col[1];
        c += col[1] * col[1];
    }
    (a * c - b * b).max(0.0).sqrt()
}

/// Damped least squares `J^T (J J^T + lambda^2 I)^-1 b` for a 2 x N Jacobian given by
/// columns; well defined at any configuration (the 2 x 2 matrix has determinant
/// `>= lambda^4`).
pub fn dls_solve(jac: &[[f64; 2]], b: [f64; 2], lambda: f64) -> Vec<f64> {
    match dls_coefficients(jac, b, lambda) {
        Some(y) => jac.iter().map(|col| col[0] * y[0] + col[1] * y[1]).collect(),
        None => vec![0.0; jac.len()],
    }
}

/// `y = (J J^T + lambda^2 I)^-1 b` of [`dls_solve`] (the solution is `J^T y`); `None` if the
/// 2 x 2 system is singular or not finite.
fn dls_coefficients(jac: &[[f64; 2]], b: [f64; 2], lambda: f64) -> Option<[f64; 2]> {
    let l2 = lambda * lambda;
    let (mut a, mut bb, mut c) = (l2, 0.0, l2); // [[a, bb], [bb, c]]
    for col in jac {
        a += col[0] * col[0];
        bb += col[0] * col[1];
        c += col[1] * col[1];
    }
    let det = a * c - bb * bb;
    if !(det > 0.0) || !det.is_finite() {
        return None;
    }
    Some([(c * b[0] - bb * b[1]) / det, (a * b[1] - bb * b[0]) / det])
}
