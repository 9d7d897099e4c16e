//! Controller parameters, the paper preset and the engineering defaults.
//!
//! # Mapping the paper's 3x3 gains (Eq. 15-16) onto the planar task axes
//!
//! The paper's task is 3-D and its gains are diagonal:
//! `K_p = diag(15, 0, 0)`, `K_v = diag(200, 200, 200)`, `K_Fq = diag(0.02, 1, 1)`,
//! `K_Ft = diag(0.01, 1, 1)`. Only the *first* axis has a position stiffness and small force
//! compliances; the other two have no stiffness and unit compliance. The first axis is
//! therefore the force-regulated interaction axis, for which a small, finite compliance makes
//! sense; we map it onto the **surface normal n**. The second axis maps onto the **surface
//! tangent t**; the third (out of the vertical Y-Z plane) does not exist in the planar model
//! and is dropped. So with components `(normal, tangential)`:
//! `K_p = (15, 0)`, `K_v = (200, 200)`, `K_Fq = (0.02, 1)`, `K_Ft = (0.01, 1)`.
//!
//! How the compliances enter (paper: "K_Fq and K_Ft transform the environmental position and
//! velocity into equivalent end-effector references"; Eq. 16 gives no formula). With the
//! force error `e_F = F - F_d` (F the measured force of the surface on the tip, `F_d` the
//! desired one, both in task components):
//!
//! ```text
//! v_r = v_d + K_Ft e_F                       (force -> velocity reference, (m/s)/N)
//! x_r = x_d + K_Fq e_F + xi,   xi' = K_Ft e_F (force -> position reference, m/N, plus the
//!                                              integral of the velocity shift so that
//!                                              x_r' = v_r apart from the K_Fq term)
//! u   = K_p (x_r - x) + K_v (v_r - v)          (Eq. 9, task force; tau = J^T u)
//! ```
//!
//! In quasi-static contact this is a PI force loop acting through the position reference:
//! proportional gain `G = K_p K_Fq + K_v K_Ft`, integral rate
//! `K_p K_Ft / (1 + G + K_p/K_e)`. With the paper preset on the normal axis `G = 2.3` and
//! the integral rate `0.045 1/s` (time constant about 22 s, far slower than the 5 s run), so
//! the force is held mostly by the feed-forward `tau_E` below, which is what makes the paper
//! preset usable in contact at all (closed-loop test: RMS force error 0.04 N on a flat
//! wall). Its weaknesses are elsewhere: `K_p = 15 N/m` leaves the free-space normal position
//! practically unregulated (the tip tracks only the Eq. 20 *velocity* through `K_v` and falls
//! short of the reference under drag and model error: on the simplified two-link test plant
//! of `tests/closed_loop.rs` (isotropic added mass, linear drag) with a 1 cm amplitude
//! margin, contact came at 3.7 s instead of 0.74 s; in the coupled default scenario it comes
//! at 0.59 s / 0.56 s against 0.52 s / 0.51 s), and on the tangential axis `K_p = 0` means
//! no position tracking at all while `K_Ft = 1 (m/s)/N` turns the 3 N of friction into a
//! 3 m/s velocity reference (clamped here by `velocity_shift_limit`): in the default
//! scenario the tips end up 0.2-0.4 m from their tangential path and the conventional
//! controller's force falls to 0.3-1.7 N (README, HybridImpedanceController). The paper preset is
//! kept as [`ImpedanceParams::paper`]; the defaults ([`ImpedanceParams::default`]) are
//! engineering values for the Table 2 scenario plant (2 kg links, `K_e = 1e4 N/m`, `F_d = 10 N`),
//! documented field by field.
//!
//! Eq. 10's other terms: `tau_E` is the desired-contact-force feed-forward
//! `J^T (-F_d n)` (the torque that balances the desired reaction), `tau_v` a joint-space
//! damping `-b q'` (needed for N > 2, where `J^T` control leaves the null space undamped) and
//! `tau_g` the nominal gravity/buoyancy compensation.

use crate::boundary::BoundaryParams;
use crate::pid::{Gating, PidParams};
use crate::reference::ReferenceParams;
use crate::task::SurfaceParams;

/// Which controller `sample` runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Conventional impedance control, Eq. 9-10: `tau = tau_IC` (+ virtual boundaries).
    Conventional,
    /// Hybrid, Eq. 5: `tau = tau_IC + tau_PID + tau_H` (+ virtual boundaries).
    Hybrid,
}

/// A diagonal task-space gain: one value for the surface-normal axis, one for the tangent.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axes {
    pub normal: f64,
    pub tangential: f64,
}

impl Axes {
    pub const fn new(normal: f64, tangential: f64) -> Self {
        Axes { normal, tangential }
    }
    fn finite_nonneg(&self) -> bool {
        self.normal.is_finite() && self.tangential.is_finite() && self.normal >= 0.0 && self.tangential >= 0.0
    }
}

/// Conventional impedance part `tau_IC` (Eq. 9-10 with Eq. 16 reference shaping).
#[derive(Debug, Clone, PartialEq)]
pub struct ImpedanceParams {
    /// Task stiffness `K_p` (N/m).
    pub kp: Axes,
    /// Task damping `K_v` (N s/m).
    pub kv: Axes,
    /// Force-to-position compliance `K_Fq` (m/N).
    pub k_fq: Axes,
    /// Force-to-velocity compliance `K_Ft` ((m/s)/N).
    pub k_ft: Axes,
    /// Bound on the total position-reference shift `|K_Fq e_F + xi|` per axis (m); `xi` is
    /// clamped to it as well (anti-windup of the compliance integral).
    pub position_shift_limit: f64,
    /// Bound on the velocity-reference shift `|K_Ft e_F|` per axis (m/s).
    pub velocity_shift_limit: f64,
    /// `tau_E`: feed-forward of the desired normal force `J^T (-F_d n)`.
    pub force_feedforward: bool,
    /// `tau_v`: joint damping `b` (N m s/rad), `tau_v = -b q'`.
    pub joint_damping: f64,
    /// `tau_g`: nominal gravity/buoyancy compensation.
    pub gravity_compensation: bool,
}

impl ImpedanceParams {
    /// The paper's Eq. 15-16 gains mapped as described in the module docs (normal, tangent).
    /// The reference-shaping limits, feed-forward, joint damping and gravity compensation are
    /// the same as the defaults.
    pub fn paper() -> Self {
        ImpedanceParams {
            kp: Axes::new(15.0, 0.0),
            kv: Axes::new(200.0, 200.0),
            k_fq: Axes::new(0.02, 1.0),
            k_ft: Axes::new(0.01, 1.0),
            ..Self::default()
        }
    }
}

impl Default for ImpedanceParams {
    /// Engineering defaults for the Table 2 scenario plant:
    /// * normal `K_p = 2000 N/m`: regulates the free-space approach (with an effective tip
    ///   inertia of about 3-5 kg and `K_v = 200` the free-space poles are real); in contact it
    ///   adds 20 % to `K_e = 1e4`;
    /// * `K_v = 200 N s/m` (the paper's value): damping ratio about 0.45 on the stiff contact
    ///   (`2 sqrt(1.2e4 * 4) = 438`), well inside the 1 ms sampling limit;
    /// * normal `K_Fq = 0`, `K_Ft = 0.01 (m/s)/N` (the paper's value for this axis):
    ///   force-loop proportional gain `G = K_v K_Ft = 2` and integral rate
    ///   `K_p K_Ft / (1 + G + K_p/K_e) = 6.3 1/s`; the desired force itself is fed forward
    ///   (`tau_E`), so the loop corrects the static error of the stiffness
    ///   (`F_d K_p/(K_e + K_p)`, 17 %), model errors and disturbances. On hydroarm-plant's
    ///   dual-arm plant with the passive foundation and a 0.5 m/s gust with 50 ms ramps this halved the
    ///   disturbance peak compared with `K_Ft = 0.002`, and it stayed stable up to
    ///   `K_e = 3e5 N/m`;
    /// * tangential `K_p = 1500 N/m`, `K_Fq = K_Ft = 0`: position tracking that rejects the
    ///   friction of the sliding surface (3 N -> 2 mm) instead of yielding to it.
    fn default() -> Self {
        ImpedanceParams {
            kp: Axes::new(2000.0, 1500.0),
            kv: Axes::new(200.0, 200.0),
            k_fq: Axes::new(0.0, 0.0),
            k_ft: Axes::new(0.01, 0.0),
            position_shift_limit: 0.05,
            velocity_shift_limit: 0.2,
            force_feedforward: true,
            joint_damping: 0.5,
            gravity_compensation: true,
        }
    }
}

/// Hybrid additions: `tau_PID` and `tau_H`.
///
/// `tau_PID = J^T (-u_F n + u_t t)` where
/// * `u_F = PID(e_F)` on the **normal-force error** `e_F = F_d,ref - F_n` (N -> N): the part of
///   the Eq. 4 impedance relation `M_d e'' + B_d e' + K_d e = F_e - F_d` that the
///   conventional loop leaves as a steady residual in contact is exactly a force error, and
///   the force is measured directly, so it is regulated directly; positive error (too little
///   force) pushes into the surface (-n);
/// * `u_t = PID(e_t)` on the **tangential position error** `e_t = s_ref - s` (m -> N): the
///   trajectory-tracking part (paper: "tau_PID provides position-error compensation").
///
/// `tau_H` (each part switchable): added-mass inertia times the reference acceleration
/// `M_A(q) J^# (a_ref - J' q')` (damped least squares `J^#`), nominal Coriolis/centrifugal
/// `C(q, q') q'`, nominal drag at the measured joint rates relative to the measured current
/// (or [`ControllerParams::default_current`]), and a friction feed-forward
/// `-mu F_n tanh((v_surface - v_t)/v_eps) t` from the measured normal force.
#[derive(Debug, Clone, PartialEq)]
pub struct HybridParams {
    /// Normal-force PID (N -> N). Defaults: `kp 0.3`, `ki 10 1/s`, `kd 0` (a force
    /// derivative on a stiff contact mostly amplifies the contact resonance; the filtered D
    /// channel is there for tuning), `tf 5 ms`, integrator `+-10 N`, output `+-20 N`,
    /// [`Gating::Reset`] out of contact. Together with the impedance force gain the total
    /// proportional force gain is 2.3; at 3.0 (`kp 1`) the loop became oscillatory on a
    /// `K_e = 3e5 N/m` surface.
    pub force_pid: PidParams,
    /// Tangential position PID (m -> N). Defaults: `kp 800 N/m`, `ki 4000 N/(m s)`,
    /// `kd 10 N s/m`, `tf 5 ms`, integrator `+-15 N`, output `+-30 N`, [`Gating::Run`].
    pub tangential_pid: PidParams,
    /// Added-mass feed-forward (default on).
    pub added_mass: bool,
    /// Coriolis/centrifugal compensation (default on): `C(q, q') q'` of the nominal model,
    /// its added-mass part relative to the measured (or default) current, as in the plant.
    pub coriolis: bool,
    /// Drag compensation (default on).
    pub drag: bool,
    /// Friction feed-forward (default on).
    pub friction: bool,
    /// Nominal friction coefficient `mu` (default 0.3, the Table 2 scenario's contact).
    pub friction_coefficient: f64,
    /// Velocity scale `v_eps` of the smooth sign (m/s), default 0.01.
    pub friction_velocity_scale: f64,
}

impl Default for HybridParams {
    fn default() -> Self {
        HybridParams {
            force_pid: PidParams {
                enabled: true,
                kp: 0.3,
                ki: 10.0,
                kd: 0.0,
                tf: 0.005,
                integrator_limit: 10.0,
                output_limit: 20.0,
                gating: Gating::Reset,
            },
            tangential_pid: PidParams {
                enabled: true,
                kp: 800.0,
                ki: 4000.0,
                kd: 10.0,
                tf: 0.005,
                integrator_limit: 15.0,
                output_limit: 30.0,
                gating: Gating::Run,
            },
            added_mass: true,
            coriolis: true,
            drag: true,
            friction: true,
            friction_coefficient: 0.3,
            friction_velocity_scale: 0.01,
        }
    }
}

impl HybridParams {
    /// PID and `tau_H` all off: the hybrid controller then equals the conventional one.
    pub fn off() -> Self {
        HybridParams {
            force_pid: PidParams::off(),
            tangential_pid: PidParams::off(),
            added_mass: false,
            coriolis: false,
            drag: false,
            friction: false,
            ..Self::default()
        }
    }
}

/// All controller parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct ControllerParams {
    /// Conventional or hybrid (default hybrid).
    pub mode: Mode,
    pub surface: SurfaceParams,
    /// Reference generator per arm (index 0 left, 1 right); both default to
    /// [`ReferenceParams::default`]. See [`ControllerParams::set_reference`].
    pub reference: [ReferenceParams; 2],
    pub impedance: ImpedanceParams,
    pub hybrid: HybridParams,
    pub boundaries: BoundaryParams,
    /// Per-joint torque limit (N m), default 50. The command is scaled down uniformly
    /// (direction preserving) when any joint would exceed it.
    pub torque_limit: f64,
    /// Current `[v_y, v_z]` (m/s) assumed when none is measured, default `[0, 0]`.
    pub default_current: [f64; 2],
    /// Damping `lambda` (m) of the damped-least-squares inverse used for the reference joint
    /// acceleration (`J^T (J J^T + lambda^2 I)^-1`), default 0.02; never a plain `J^-1`.
    pub dls_damping: f64,
    /// Cutoff `f_c` (Hz) of a first-order low-pass on the measured joint rates, 0 = off
    /// (default): `y_k = y_{k-1} + a (q'_k - y_{k-1})`, `a = 1 - exp(-2 pi f_c h)`, the
    /// sampled form of `1 / (1 + s / (2 pi f_c))` (Franklin, Powell and Workman, *Digital
    /// Control of Dynamic Systems*, 3rd ed., Sec. 6.3.2, the discrete equivalent by
    /// step-invariance). Every law that reads `q'` (`K_v` through `J q'`, `tau_v`, `tau_H`)
    /// reads `y`. It rolls off the joint-rate feedback above `f_c`, so that a plant's joint-side
    /// modes beyond the controller's bandwidth (flexible links) are not driven by rate
    /// feedback sampled at `h`.
    pub rate_filter_cutoff: f64,
}

impl Default for ControllerParams {
    fn default() -> Self {
        ControllerParams {
            mode: Mode::Hybrid,
            surface: SurfaceParams::default(),
            reference: [ReferenceParams::default(), ReferenceParams::default()],
            impedance: ImpedanceParams::default(),
            hybrid: HybridParams::default(),
            boundaries: BoundaryParams::default(),
            torque_limit: 50.0,
            default_current: [0.0, 0.0],
            dls_damping: 0.02,
            rate_filter_cutoff: 0.0,
        }
    }
}

/// An invalid parameter set.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParamError(pub String);

impl std::fmt::Display for ParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "invalid controller parameter: {}", self.0)
    }
}

impl std::error::Error for ParamError {}

impl ControllerParams {
    /// The paper preset: Eq. 15-16 impedance gains (see the module docs), rest default.
    pub fn paper() -> Self {
        ControllerParams { impedance: ImpedanceParams::paper(), ..Self::default() }
    }

    /// Use the same reference parameters for both arms.
    pub fn set_reference(&mut self, r: ReferenceParams) {
        self.reference = [r.clone(), r];
    }

    /// Check every parameter (finite, signs, hysteresis order, ...).
    pub fn validate(&self) -> Result<(), ParamError> {
        let e = |s: String| ParamError(s);
        self.surface.validate().map_err(e)?;
        for r in &self.reference {
            r.validate().map_err(e)?;
        }
        self.boundaries.validate().map_err(e)?;
        self.hybrid.force_pid.validate("hybrid.force_pid").map_err(e)?;
        self.hybrid.tangential_pid.validate("hybrid.tangential_pid").map_err(e)?;
        let im = &self.impedance;
        if !(im.kp.finite_nonneg() && im.kv.finite_nonneg() && im.k_fq.finite_nonneg() && im.k_ft.finite_nonneg()) {
            return Err(ParamError("impedance: gains must be finite and >= 0".into()));
        }
        for (name, v) in [
            ("impedance.position_shift_limit", im.position_shift_limit),
            ("impedance.velocity_shift_limit", im.velocity_shift_limit),
            ("impedance.joint_damping", im.joint_damping),
            ("hybrid.friction_coefficient", self.hybrid.friction_coefficient),
            ("torque_limit", self.torque_limit),
            ("dls_damping", self.dls_damping),
            ("rate_filter_cutoff", self.rate_filter_cutoff),
        ] {
            if !v.is_finite() || v < 0.0 {
                return Err(ParamError(format!("{name} must be finite and >= 0")));
            }
        }
        if !(self.hybrid.friction_velocity_scale > 0.0) || !self.hybrid.friction_velocity_scale.is_finite() {
            return Err(ParamError("hybrid.friction_velocity_scale must be > 0".into()));
        }
        if !(self.dls_damping > 0.0) {
            return Err(ParamError("dls_damping must be > 0".into()));
        }
        if self.default_current.iter().any(|v| !v.is_finite()) {
            return Err(ParamError("default_current must be finite".into()));
        }
        Ok(())
    }
}
