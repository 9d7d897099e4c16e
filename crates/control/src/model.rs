//! The controller's *nominal* model of one arm.
//!
//! The controller never sees the plant; it only sees a [`NominalModel`], which it queries
//! for kinematics (tip position, Jacobian) and for the model-based compensation terms
//! (gravity/buoyancy, Coriolis, drag, added mass). Keeping this behind a trait lets the
//! nominal parameters differ from the plant's (to study plant-model mismatch) and lets tests
//! plug in independent closed-form references.
//!
//! Sign conventions: every generalised-force quantity is the term as it appears on the
//! left-hand side of the plant equation (paper Eq. 2)
//! `M(q) q'' + C(q,q') q' + D(q', v_c) + G(q) + J^T F_e = tau`,
//! so that *adding* it to the command compensates it.
use hydroarm_elementary::sin_cos;

/// Which compensation terms a sample needs; the others are left at zero.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Terms {
    /// `G(q)`.
    pub gravity_buoyancy: bool,
    /// `M_A(q)` and `J'(q, q') q'`.
    pub added_mass: bool,
    /// `C(q, q') q'` (velocity terms of the added mass relative to the water).
    pub coriolis: bool,
    /// `D(q', v_c)`.
    pub drag: bool,
}

/// The nominal model of one arm at one sample `(q, q', v_c)`: the tip kinematics and the
/// compensation terms of the control law (paper Eq. 4-10), evaluated once and read by every
/// term. Vectors have length N (`added_mass` N x N, row-major); a term not asked for is zero.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct NominalState {
    /// Tip position `[y, z]` (m), paper Eq. 11-12.
    pub tip: [f64; 2],
    /// Tip Jacobian, one column `[dy/dq_j, dz/dq_j]` per joint (m/rad).
    pub jacobian: Vec<[f64; 2]>,
    /// `J'(q, q') q'` (m/s^2).
    pub tip_bias_acceleration: [f64; 2],
    /// `M_A(q)`, row-major (kg m^2).
    pub added_mass: Vec<f64>,
    /// `C(q, q') q'` (N m), the added mass's velocity terms relative to the water.
    pub coriolis: Vec<f64>,
    /// `G(q)` (N m).
    pub gravity_buoyancy: Vec<f64>,
    /// `D(q', v_c)` (N m).
    pub drag: Vec<f64>,
}

impl NominalState {
    /// Zeroed state of an N-joint arm (every buffer sized, so evaluations need no allocation).
    pub fn with_dof(n: usize) -> Self {
        NominalState {
            tip: [0.0; 2],
            jacobian: vec![[0.0; 2]; n],
            tip_bias_acceleration: [0.0; 2],
            added_mass: vec![0.0; n * n],
            coriolis: vec![0.0; n],
            gravity_buoyancy: vec![0.0; n],
            drag: vec![0.0; n],
        }
    }
}

/// `v` becomes `len` zeros (within its capacity).
pub(crate) fn zero(v: &mut Vec<f64>, len: usize) {
    v.clear();
    v.resize(len, 0.0);
}

/// Nominal model of one planar serial arm with `dof()` revolute joints, in the shared
/// planar frame (Y horizontal, Z vertical up; a point is `[y, z]`).
pub trait NominalModel {
    /// Number of joints N (>= 1).
    fn dof(&self) -> usize;
    /// Tip position `[y, z]` (m) for joint angles `q` (rad), paper Eq. 11-12.
    fn tip(&self, q: &[f64]) -> [f64; 2];
    /// Tip Jacobian, one column `[dy/dq_j, dz/dq_j]` per joint (m/rad).
    fn jacobian(&self, q: &[f64]) -> Vec<[f64; 2]>;
    /// `J'(q, q') q'`: the tip acceleration at zero joint acceleration (m/s^2).
    fn tip_bias_acceleration(&self, q: &[f64], qd: &[f64]) -> [f64; 2];
    /// Added-mass part `M_A(q)` of the joint-space inertia, row-major N x N (kg m^2).
    fn added_mass_matrix(&self, q: &[f64]) -> Vec<f64>;
    /// Coriolis and centrifugal torques `C(q, q') q'` (N m) of the total inertia, the
    /// added mass's part in the frame of the water moving with the uniform `current`
    /// `[v_y, v_z]` (m/s): its velocity terms use the velocity relative to the water, as the
    /// plant's do (Kirchhoff's equations, Fossen 2011 Sec. 6.5: `M_A nu_r' + C_A(nu_r) nu_r`).
    /// In a current this includes the Munk moment of an arm at rest.
    fn coriolis(&self, q: &[f64], qd: &[f64], current: [f64; 2]) -> Vec<f64>;
    /// Gravity minus buoyancy `G(q)` (N m): the torque that holds the arm still.
    fn gravity_buoyancy(&self, q: &[f64]) -> Vec<f64>;
    /// Hydrodynamic drag torques `D(q', v_c)` (N m) at joint rates `qd` in a uniform
    /// current `current = [v_y, v_z]` (m/s).
    fn drag(&self, q: &[f64], qd: &[f64], current: [f64; 2]) -> Vec<f64>;

    /// Everything one sample reads, into `out`: tip, Jacobian and the `terms` asked for. The
    /// default calls the methods above one by one; a model that shares one kinematic pass
    /// between the terms overrides it.
    fn evaluate(&self, q: &[f64], qd: &[f64], current: [f64; 2], terms: Terms, out: &mut NominalState) {
        let n = self.dof();
        out.tip = self.tip(q);
        out.jacobian = self.jacobian(q);
        if terms.added_mass {
            out.tip_bias_acceleration = self.tip_bias_acceleration(q, qd);
            out.added_mass = self.added_mass_matrix(q);
        } else {
            out.tip_bias_acceleration = [0.0; 2];
            zero(&mut out.added_mass, n * n);
        }
        match terms.coriolis {
            true => out.coriolis = self.coriolis(q, qd, current),
            false => zero(&mut out.coriolis, n),
        }
        match terms.gravity_buoyancy {
            true => out.gravity_buoyancy = self.gravity_buoyancy(q),
            false => zero(&mut out.gravity_buoyancy, n),
        }
        match terms.drag {
            true => out.drag = self.drag(q, qd, current),
            false => zero(&mut out.drag, n),
        }
    }
}

/// Planar chain kinematics of paper Eq. 11-12 for any N (used by the controller when the
/// nominal model does not override them, and as an independent check in tests).
///
/// Shoulder at `r (sin beta, cos beta)`; link i has absolute angle
/// `phi_i = beta + theta_1 + ... + theta_i` from +Z towards +Y; tip = shoulder +
/// `sum L_i (sin phi_i, cos phi_i)`.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanarChain {
    /// Shoulder distance from the base centre (m).
    pub r: f64,
    /// Shoulder base angle (rad).
    pub beta: f64,
    /// Link lengths (m).
    pub lengths: Vec<f64>,
}

impl PlanarChain {
    /// Shoulder position `[y, z]`.
    pub fn shoulder(&self) -> [f64; 2] {
        let (s, c) = sin_cos(self.beta);
        [self.r * s, self.r * c]
    }

    /// Absolute link angles `phi_i`.
    pub fn link_angles(&self, q: &[f64]) -> Vec<f64> {
        let mut phi = self.beta;
        q.iter()
            .map(|qi| {
                phi += qi;
                phi
            })
            .collect()
    }

    /// Tip position.
    pub fn tip(&self, q: &[f64]) -> [f64; 2] {
        let mut p = self.shoulder();
        for (l, phi) in self.lengths.iter().zip(self.link_angles(q)) {
            let (s, c) = sin_cos(phi);
            p[0] += l * s;
            p[1] += l * c;
        }
        p
    }

    /// Tip Jacobian columns: `dp/dq_j = sum_{i >= j} L_i (cos phi_i, -sin phi_i)`.
    pub fn jacobian(&self, q: &[f64]) -> Vec<[f64; 2]> {
        let phi = self.link_angles(q);
        let n = self.lengths.len().min(q.len());
        let mut cols = vec![[0.0; 2]; n];
        let mut acc = [0.0; 2];
        for i in (0..n).rev() {
            let (s, c) = sin_cos(phi[i]);
            acc[0] += self.lengths[i] * c;
            acc[1] -= self.lengths[i] * s;
            cols[i] = acc;
        }
        cols
    }

    /// `J' q' = sum_i L_i phidot_i^2 (-sin phi_i, -cos phi_i)`.
    pub fn tip_bias_acceleration(&self, q: &[f64], qd: &[f64]) -> [f64; 2] {
        let phi = self.link_angles(q);
        let mut w = 0.0;
        let mut a = [0.0; 2];
        for i in 0..self.lengths.len().min(q.len()).min(qd.len()) {
            w += qd[i];
            let (s, c) = sin_cos(phi[i]);
            a[0] -= self.lengths[i] * w * w * s;
            a[1] -= self.lengths[i] * w * w * c;
        }
        a
    }
}
