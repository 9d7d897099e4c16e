//! Serial planar arm: parameters and the kinematics/dynamics functions the controller reuses
//! with its own nominal parameters.
//!
//! Conventions (paper Eq. 11-12 taken literally): SI units; Y horizontal, Z vertical up,
//! gravity -Z. A shoulder sits at `base + r (sin(beta + psi), cos(beta + psi))` in (Y, Z);
//! link i has absolute angle `phi_i = beta + psi + theta_1 + ... + theta_i`, measured from +Z
//! towards +Y (a rotation about -X), and points along `(sin phi_i, cos phi_i)`. Joint
//! torques are positive in the same sense. The tip is `shoulder + sum L_i (sin phi_i, cos phi_i)`.
//!
//! All dynamics terms are returned as left-hand-side terms of the paper's Eq. (2),
//! `M(q) qdd + C(q, qd) qd + D(qd) + G(q) + ... = tau`, i.e. as the joint torques the
//! actuators must supply to balance them.

use hydroarm_elementary::{sin_cos, tanh};
use crate::multibody::{BaseDofs, Multibody, V2};
use crate::water::WaterField;
use nalgebra::{DMatrix, DVector, Matrix2xX, Vector2};
use std::f64::consts::PI;

/// Parameters of one link, modelled as a circular cylinder.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkParams {
    /// Length L, m.
    pub length: f64,
    /// Diameter D, m.
    pub diameter: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Distance of the centre of mass from the joint along the link, m.
    pub com: f64,
    /// Distance of the centre of buoyancy from the joint along the link, m.
    pub cob: f64,
    /// Rotational inertia about the centre of mass, kg m^2.
    pub inertia: f64,
    /// Added-mass coefficient C_a normal to the axis (-).
    pub c_a: f64,
    /// Normal drag coefficient C_d (-).
    pub c_d: f64,
    /// Tangential skin-friction coefficient C_f (-), on the wetted perimeter pi D.
    pub c_f: f64,
    /// Joint viscous friction, N m s/rad.
    pub joint_viscous: f64,
    /// Joint Coulomb friction torque, N m (smoothed with tanh(qd / joint_coulomb_eps)).
    pub joint_coulomb: f64,
    /// Coulomb smoothing rate, rad/s.
    pub joint_coulomb_eps: f64,
}

impl LinkParams {
    /// A uniform solid cylinder: COM and COB at mid-link, inertia `m (3 R^2 + L^2) / 12`
    /// about the COM (solid cylinder about a transverse axis), hydrodynamic and friction
    /// coefficients as in [`LinkParams::default`].
    pub fn solid_cylinder(length: f64, diameter: f64, mass: f64) -> Self {
        let r = 0.5 * diameter;
        LinkParams {
            length,
            diameter,
            mass,
            com: 0.5 * length,
            cob: 0.5 * length,
            inertia: mass * (3.0 * r * r + length * length) / 12.0,
            ..Self::default()
        }
    }

    /// Cross-section area pi D^2 / 4, m^2.
    pub fn area(&self) -> f64 {
        0.25 * PI * self.diameter * self.diameter
    }

    /// Displaced volume V = pi D^2 / 4 L, m^3.
    pub fn volume(&self) -> f64 {
        self.area() * self.length
    }

    /// Added mass normal to the axis, `C_a rho pi D^2 / 4 L`, kg (DNV-RP-C205 Sec. 6.9).
    pub fn added_mass(&self, rho: f64) -> f64 {
        self.c_a * rho * self.volume()
    }

    /// Added rotational inertia about the joint, `m_a L^2 / 3` (strip theory), kg m^2.
    pub fn added_inertia_about_joint(&self, rho: f64) -> f64 {
        self.added_mass(rho) * self.length * self.length / 3.0
    }
}

impl Default for LinkParams {
    /// The Table 2 scenario link: L = 0.40 m, D = 0.08 m, m = 2.0 kg at mid-link (displaced
    /// water 2.06 kg: slightly buoyant), solid-cylinder inertia 0.02747 kg m^2.
    /// Both hydrodynamic coefficients come from DNV-RP-C205 with the same end condition:
    /// a link's inner end is closed by its neighbour (or the base), only the tip end is free,
    /// so by the image principle (as for a cylinder ending at a wall) it acts as half of a
    /// two-free-ended cylinder of twice its length, effective L/D = 2 x 5 = 10.
    /// C_a = 0.96 (DNV-RP-C205 Table A-2, circular cylinder of finite length, 0.96 at
    /// L/D = 9 against 1.0 for the infinite cylinder of Table A-1);
    /// C_d = 1.2 x 0.68 = 0.816 (Fig. 6-6 smooth cylinder at subcritical Re = 1.6e4, times
    /// the finite-length reduction factor 0.68 for L/D = 10 of Table 6-2, after Hoerner,
    /// *Fluid-Dynamic Drag* Ch. 3); C_f = 0.005 (laminar flat-plate skin friction
    /// 1.328/sqrt(Re_L) at Re_L = 0.2 m/s x 0.4 m / 1e-6 m^2/s = 8e4, Blasius);
    /// joint friction: viscous 0.05 N m s/rad and Coulomb 0.02 N m smoothed over 0.01 rad/s
    /// (order of magnitude of a sealed geared joint; our choice).
    fn default() -> Self {
        let (length, diameter, mass) = (0.40, 0.08, 2.0);
        let r = 0.5 * diameter;
        LinkParams {
            length,
            diameter,
            mass,
            com: 0.5 * length,
            cob: 0.5 * length,
            inertia: mass * (3.0 * r * r + length * length) / 12.0,
            c_a: 0.96,
            c_d: 1.2 * 0.68,
            c_f: 0.005,
            joint_viscous: 0.05,
            joint_coulomb: 0.02,
            joint_coulomb_eps: 0.01,
        }
    }
}

/// One serial arm: shoulder placement (paper Eq. 11-12) and its links, shoulder first.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmModel {
    /// Distance of the shoulder from the base centre, m.
    pub r: f64,
    /// Base angle of the shoulder (from +Z towards +Y), rad.
    pub beta: f64,
    /// Links, from the shoulder outwards (at least one).
    pub links: Vec<LinkParams>,
}

impl ArmModel {
    /// Number of links (= joints).
    pub fn n(&self) -> usize {
        self.links.len()
    }
    /// `n` identical links `link` at (r, beta).
    pub fn uniform(r: f64, beta: f64, n: usize, link: LinkParams) -> Self {
        ArmModel { r, beta, links: vec![link; n] }
    }
    /// Default left arm: r = 0.15 m, beta = -pi/2, two Table 2 links.
    pub fn default_left() -> Self {
        Self::uniform(0.15, -PI / 2.0, 2, LinkParams::default())
    }
    /// Default right arm: r = 0.15 m, beta = +pi/2, two Table 2 links.
    pub fn default_right() -> Self {
        Self::uniform(0.15, PI / 2.0, 2, LinkParams::default())
    }
}

/// The surrounding fluid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fluid {
    /// Density, kg/m^3 (sea water 1025).
    pub rho: f64,
    /// Gravity, m/s^2 (9.81).
    pub g: f64,
    /// Water on: added mass, buoyancy, drag and Froude-Krylov forces; off: the arm is in air (vacuum).
    pub water: bool,
    /// The strip integrals in a field that varies along the links (waves): 0 (the default)
    /// the law linearised about each link's mid-length, in closed form
    /// ([`crate::strip::strip_load_linearised`]); 1..=64 Gauss-Legendre points per link.
    /// Uniform water (current, gust) always takes the exact closed form.
    pub quadrature_points: usize,
}

impl Default for Fluid {
    fn default() -> Self {
        Fluid { rho: 1025.0, g: 9.81, water: true, quadrature_points: 0 }
    }
}

impl Fluid {
    /// Air / vacuum: no hydrodynamics, gravity only.
    pub fn air() -> Self {
        Fluid { water: false, ..Self::default() }
    }
}

/// The hydrodynamic force families on the links, each switchable on its own so that an
/// external tool can replace exactly what it computes (all on by default; [`Fluid::water`]
/// off still removes all water). They act on the links only; a floating base keeps its
/// lumped buoyancy, added mass and drag while the water is on.
///
/// * `buoyancy`: `rho V g` at each link's centre of buoyancy (paper Eq. 2, `G(q)`);
/// * `added_mass`: the strip added mass `C_a rho pi D^2/4` normal to the axis, in `M = M_RB + M_A`
///   (paper Eq. 3), with its velocity terms relative to the water and its flow-acceleration
///   force `C_a rho A (du/dt . n) n`;
/// * `froude_krylov`: the pressure-gradient force `rho A du/dt` of accelerating water;
/// * `drag`: Morison normal drag `1/2 rho C_d D |v_rn| v_rn`;
/// * `skin_friction`: tangential skin friction `1/2 rho C_f pi D |v_rt| v_rt`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ForceFamilies {
    pub buoyancy: bool,
    pub added_mass: bool,
    pub froude_krylov: bool,
    pub drag: bool,
    pub skin_friction: bool,
}

impl Default for ForceFamilies {
    fn default() -> Self {
        ForceFamilies::ALL
    }
}

impl ForceFamilies {
    /// Every family on.
    pub const ALL: ForceFamilies = ForceFamilies { buoyancy: true, added_mass: true, froude_krylov: true, drag: true, skin_friction: true };

    /// The families of bits 0..5 of `bits` (buoyancy, added mass, Froude-Krylov, drag, skin
    /// friction), for looping over every combination.
    pub fn from_bits(bits: u32) -> Self {
        let on = |k: u32| bits & (1 << k) != 0;
        ForceFamilies { buoyancy: on(0), added_mass: on(1), froude_krylov: on(2), drag: on(3), skin_friction: on(4) }
    }
}

/// Pose of the base centre: position (y, z) and angle psi (same sense as phi).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BasePose {
    pub y: f64,
    pub z: f64,
    pub psi: f64,
}

/// Points of one arm in the world frame, components (Y, Z).
#[derive(Debug, Clone, PartialEq)]
pub struct ArmKinematics {
    /// Shoulder and every joint point (`n` entries, joint i at index i).
    pub joints: Vec<Vector2<f64>>,
    /// Centre of mass of each link.
    pub coms: Vec<Vector2<f64>>,
    /// Centre of buoyancy of each link.
    pub cobs: Vec<Vector2<f64>>,
    /// Tip (end of the last link).
    pub tip: Vector2<f64>,
    /// Absolute link angles phi_i = beta + psi + theta_1..i.
    pub phi: Vec<f64>,
}

/// Unit vector along a link of absolute angle `phi`, `(sin phi, cos phi)` (paper Eq. 11-12).
fn axis(phi: f64) -> V2 {
    let (s, c) = sin_cos(phi);
    V2::new(s, c)
}

fn check(arm: &ArmModel, q: &[f64]) {
    assert!(!arm.links.is_empty(), "arm needs at least one link");
    assert_eq!(q.len(), arm.links.len(), "q has {} entries for {} links", q.len(), arm.links.len());
}

/// Forward kinematics, paper Eq. (11)-(12) generalised to N links: shoulder
/// `b + r (sin(beta+psi), cos(beta+psi))`, then `p_{i+1} = p_i + L_i (sin phi_i, cos phi_i)`.
pub fn forward_kinematics(arm: &ArmModel, base: &BasePose, q: &[f64]) -> ArmKinematics {
    check(arm, q);
    let mut phi = arm.beta + base.psi;
    let mut p = V2::new(base.y, base.z) + axis(phi) * arm.r;
    let mut out = ArmKinematics { joints: vec![], coms: vec![], cobs: vec![], tip: p, phi: vec![] };
    for (l, qi) in arm.links.iter().zip(q) {
        phi += qi;
        let a = axis(phi);
        out.joints.push(p);
        out.coms.push(p + a * l.com);
        out.cobs.push(p + a * l.cob);
        out.phi.push(phi);
        p += a * l.length;
    }
    out.tip = p;
    out
}

/// Tip position, paper Eq. (11)-(12).
pub fn tip_position(arm: &ArmModel, base: &BasePose, q: &[f64]) -> Vector2<f64> {
    forward_kinematics(arm, base, q).tip
}

/// Tip Jacobian `d tip / d q` (2 x N, rows Y and Z), the derivative of Eq. (11)-(12)
/// (this replaces the paper's Eq. 13-14; Eq. 14's mu_1 has a misplaced bracket):
/// column j = `sum_{i >= j} L_i (cos phi_i, -sin phi_i)`.
pub fn tip_jacobian(arm: &ArmModel, base: &BasePose, q: &[f64]) -> Matrix2xX<f64> {
    let fk = forward_kinematics(arm, base, q);
    let n = arm.n();
    let mut j = Matrix2xX::zeros(n);
    for i in (0..n).rev() {
        let (s, c) = sin_cos(fk.phi[i]);
        let d = V2::new(c, -s) * arm.links[i].length;
        for c in 0..=i {
            j[(0, c)] += d.x;
            j[(1, c)] += d.y;
        }
    }
    j
}

/// Tip velocity `J(q) qd`.
pub fn tip_velocity(arm: &ArmModel, base: &BasePose, q: &[f64], qd: &[f64]) -> Vector2<f64> {
    tip_jacobian(arm, base, q) * DVector::from_column_slice(qd)
}

/// A single arm on a fixed base with its multibody workspace, reusable across calls (a
/// controller evaluates its nominal model every sample; building the tree each time would
/// dominate the cost). Each method recomputes the kinematics for the `q`, `qd` it is given.
#[derive(Debug, Clone)]
pub struct ArmDynamics {
    mb: Multibody,
    n: usize,
    zeros: Vec<f64>,
}

impl ArmDynamics {
    pub fn new(arm: &ArmModel, fluid: &Fluid, base: &BasePose) -> Self {
        assert!(!arm.links.is_empty(), "arm needs at least one link");
        ArmDynamics { mb: Multibody::new(BaseDofs::Fixed(*base), vec![arm.clone()], *fluid), n: arm.n(), zeros: vec![0.0; arm.n()] }
    }

    fn check(&self, q: &[f64]) {
        assert_eq!(q.len(), self.n, "q has {} entries for {} links", q.len(), self.n);
    }

    /// Joint-space inertia `M = M_RB + M_A` (paper Eq. 3) by the composite-rigid-body
    /// algorithm (Featherstone RBDA Table 6.2), with strip-theory added mass when water is on.
    pub fn mass_matrix(&mut self, q: &[f64]) -> DMatrix<f64> {
        self.check(q);
        self.mb.update(q, &self.zeros);
        self.mb.crba();
        DMatrix::from_row_slice(self.n, self.n, &self.mb.m)
    }

    /// Coriolis/centrifugal (and added-mass Munk) torques `C(q, qd) qd` by RNEA with qdd = 0
    /// and no gravity (RBDA Table 5.1).
    pub fn bias_torques(&mut self, q: &[f64], qd: &[f64]) -> DVector<f64> {
        self.check(q);
        self.mb.update(q, qd);
        let mut out = vec![0.0; self.n];
        self.mb.rnea(qd, None, &mut out);
        DVector::from_vec(out)
    }

    /// `G(q)`: torques balancing gravity at the COMs and buoyancy `rho V g` at the COBs
    /// (paper Eq. 2), i.e. minus their generalised forces (RNEA backward pass, RBDA Eq. 5.20).
    pub fn gravity_buoyancy_torques(&mut self, q: &[f64]) -> DVector<f64> {
        self.check(q);
        self.mb.update(q, &self.zeros);
        self.mb.clear_fext();
        self.mb.apply_gravity_buoyancy();
        let mut qg = vec![0.0; self.n];
        self.mb.project_fext(&mut qg);
        DVector::from_iterator(self.n, qg.into_iter().map(|x| -x))
    }

    /// `D(q, qd)`: torques balancing the Morison strip-theory drag, skin friction and
    /// Froude-Krylov forces of water field `water` at time `t` (zero when water is off).
    pub fn drag_torques<W: WaterField + ?Sized>(&mut self, q: &[f64], qd: &[f64], t: f64, water: &W) -> DVector<f64> {
        self.check(q);
        self.mb.update(q, qd);
        self.mb.clear_fext();
        self.mb.apply_hydrodynamics(t, water);
        let mut qh = vec![0.0; self.n];
        self.mb.project_fext(&mut qh);
        DVector::from_iterator(self.n, qh.into_iter().map(|x| -x))
    }

    /// [`ArmDynamics::bias_torques`] with the added mass's velocity terms relative to the
    /// water of `water` at time `t` (at each link's mid-length point; exact for a uniform
    /// flow), as the plant's equations of motion have them
    /// ([`crate::multibody::Multibody::set_water_velocity`]); in still water the same bits as
    /// `bias_torques`.
    pub fn bias_torques_in<W: WaterField + ?Sized>(&mut self, q: &[f64], qd: &[f64], t: f64, water: &W) -> DVector<f64> {
        self.check(q);
        self.mb.update(q, qd);
        self.mb.set_water_velocity(t, water);
        let mut out = vec![0.0; self.n];
        self.mb.rnea(qd, None, &mut out);
        DVector::from_vec(out)
    }

    /// The water's velocity at the state of [`ArmDynamics::set_state`] for the added mass's
    /// velocity terms of [`ArmDynamics::bias_at_state`] (until the next `set_state`, which
    /// returns to still water): see [`ArmDynamics::bias_torques_in`].
    pub fn set_water_at_state<W: WaterField + ?Sized>(&mut self, t: f64, water: &W) {
        self.mb.set_water_velocity(t, water);
    }

    /// Kinematics and velocities at `(q, qd)` for the `*_at_state` methods, which then share
    /// this one pass (RBDA Sec. 4.2 forward pass; paper Eq. 11-12).
    pub fn set_state(&mut self, q: &[f64], qd: &[f64]) {
        self.check(q);
        assert_eq!(qd.len(), self.n, "qd has {} entries for {} links", qd.len(), self.n);
        self.mb.update(q, qd);
    }

    /// Tip position at the state of [`ArmDynamics::set_state`] (paper Eq. 11-12).
    pub fn tip_at_state(&self) -> Vector2<f64> {
        self.mb.tip(0)
    }

    /// Tip Jacobian columns at the state: column j = `sum_{i >= j} L_i (cos phi_i, -sin phi_i)`
    /// (as [`tip_jacobian`]), into `out` (length N).
    pub fn jacobian_at_state(&self, out: &mut [[f64; 2]]) {
        let mut acc = V2::zeros();
        for i in (0..self.n).rev() {
            acc += self.mb.link_pose(i).nm * self.mb.arms[0].links[i].length;
            out[i] = [acc.x, acc.y];
        }
    }

    /// `J'(q, qd) qd = sum_i L_i phidot_i^2 (-sin phi_i, -cos phi_i)` at the state (fixed
    /// base; the derivative of the Jacobian columns above).
    pub fn tip_bias_acceleration_at_state(&self, qd: &[f64]) -> Vector2<f64> {
        let mut w = 0.0;
        let mut a = V2::zeros();
        for ((l, ax), qdi) in self.mb.arms[0].links.iter().zip(self.mb.link_poses().iter().map(|p| &p.ax)).zip(qd) {
            w += qdi;
            a.x -= l.length * w * w * ax.x;
            a.y -= l.length * w * w * ax.y;
        }
        a
    }

    /// `G(q)` at the state (as [`ArmDynamics::gravity_buoyancy_torques`]), into `out`.
    pub fn gravity_buoyancy_at_state(&mut self, out: &mut [f64]) {
        self.mb.clear_fext();
        self.mb.apply_gravity_buoyancy();
        out.iter_mut().for_each(|x| *x = 0.0);
        self.mb.project_fext(out);
        out.iter_mut().for_each(|x| *x = -*x);
    }

    /// `C(q, qd) qd` at the state (as [`ArmDynamics::bias_torques`]; `qd` the velocities given
    /// to [`ArmDynamics::set_state`]), into `out`.
    pub fn bias_at_state(&mut self, qd: &[f64], out: &mut [f64]) {
        self.mb.bias_from_update(qd, out);
    }

    /// `D(q, qd)` at the state and time `t` in `water` (as [`ArmDynamics::drag_torques`]),
    /// into `out`.
    pub fn drag_at_state<W: WaterField + ?Sized>(&mut self, t: f64, water: &W, out: &mut [f64]) {
        self.mb.clear_fext();
        self.mb.apply_hydrodynamics(t, water);
        out.iter_mut().for_each(|x| *x = 0.0);
        self.mb.project_fext(out);
        out.iter_mut().for_each(|x| *x = -*x);
    }

    /// Added-mass part `M_A(q)` of the joint-space inertia at the state, row-major into `out`
    /// (N x N; zero when water is off).
    pub fn added_mass_at_state(&mut self, out: &mut [f64]) {
        self.mb.added_mass_matrix(out);
    }

    /// Inverse dynamics by RNEA (RBDA Table 5.1): `tau = M qdd + C qd + G`, no drag,
    /// friction or contact.
    pub fn inverse_dynamics(&mut self, q: &[f64], qd: &[f64], qdd: &[f64]) -> DVector<f64> {
        self.check(q);
        self.mb.update(q, qd);
        let mut out = vec![0.0; self.n];
        self.mb.rnea(qd, Some(qdd), &mut out);
        self.mb.clear_fext();
        self.mb.apply_gravity_buoyancy();
        let mut qg = vec![0.0; self.n];
        self.mb.project_fext(&mut qg);
        DVector::from_iterator(self.n, out.iter().zip(&qg).map(|(a, b)| a - b))
    }
}

/// [`ArmDynamics::mass_matrix`] on a fresh workspace.
pub fn mass_matrix(arm: &ArmModel, fluid: &Fluid, base: &BasePose, q: &[f64]) -> DMatrix<f64> {
    check(arm, q);
    ArmDynamics::new(arm, fluid, base).mass_matrix(q)
}

/// [`ArmDynamics::bias_torques`] on a fresh workspace.
pub fn bias_torques(arm: &ArmModel, fluid: &Fluid, base: &BasePose, q: &[f64], qd: &[f64]) -> DVector<f64> {
    check(arm, q);
    ArmDynamics::new(arm, fluid, base).bias_torques(q, qd)
}

/// [`ArmDynamics::gravity_buoyancy_torques`] on a fresh workspace.
pub fn gravity_buoyancy_torques(arm: &ArmModel, fluid: &Fluid, base: &BasePose, q: &[f64]) -> DVector<f64> {
    check(arm, q);
    ArmDynamics::new(arm, fluid, base).gravity_buoyancy_torques(q)
}

/// [`ArmDynamics::drag_torques`] on a fresh workspace.
pub fn drag_torques<W: WaterField + ?Sized>(
    arm: &ArmModel,
    fluid: &Fluid,
    base: &BasePose,
    q: &[f64],
    qd: &[f64],
    t: f64,
    water: &W,
) -> DVector<f64> {
    check(arm, q);
    ArmDynamics::new(arm, fluid, base).drag_torques(q, qd, t, water)
}

/// Joint friction torques (viscous + smoothed Coulomb), as an LHS term.
pub fn joint_friction_torques(arm: &ArmModel, qd: &[f64]) -> DVector<f64> {
    DVector::from_iterator(
        arm.n(),
        arm.links.iter().zip(qd).map(|(l, w)| l.joint_viscous * w + l.joint_coulomb * tanh(w / l.joint_coulomb_eps)),
    )
}

/// [`ArmDynamics::inverse_dynamics`] on a fresh workspace.
pub fn inverse_dynamics(
    arm: &ArmModel,
    fluid: &Fluid,
    base: &BasePose,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
) -> DVector<f64> {
    check(arm, q);
    ArmDynamics::new(arm, fluid, base).inverse_dynamics(q, qd, qdd)
}

/// Forward dynamics (fixed base, no contact): `qdd = M^-1 (tau - C qd - G - D - friction)`;
/// `None` if M is not positive definite (bad parameters).
#[allow(clippy::too_many_arguments)]
pub fn forward_dynamics<W: WaterField + ?Sized>(
    arm: &ArmModel,
    fluid: &Fluid,
    base: &BasePose,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
    t: f64,
    water: &W,
) -> Option<DVector<f64>> {
    check(arm, q);
    let mut d = ArmDynamics::new(arm, fluid, base);
    let m = d.mass_matrix(q);
    let rhs = DVector::from_column_slice(tau)
        - d.bias_torques(q, qd)
        - d.gravity_buoyancy_torques(q)
        - d.drag_torques(q, qd, t, water)
        - joint_friction_torques(arm, qd);
    m.cholesky().map(|c| c.solve(&rhs))
}
