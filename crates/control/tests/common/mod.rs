//! Independent closed-form references for the tests: a two-link planar arm (uniform rods,
//! isotropic added mass, linear drag) implementing `NominalModel`, a kinematics-only N-link
//! model, and a small closed-loop simulator with a spring wall.
#![allow(dead_code, clippy::type_complexity, clippy::needless_range_loop)]

use hydroarm_control::*;

pub const G: f64 = 9.81;

/// Closed-form two-link arm. Angles as in paper Eq. 11-12.
#[derive(Debug, Clone)]
pub struct TwoLink {
    pub r: f64,
    pub beta: f64,
    pub l: [f64; 2],
    /// Rigid masses (kg), centre of mass at mid-link, rod inertia m L^2/12.
    pub m: [f64; 2],
    /// Added masses (kg), modelled isotropic for this reference.
    pub ma: [f64; 2],
    /// Displaced-water masses (kg).
    pub mb: [f64; 2],
    /// Linear drag coefficient at each link centre (N s/m).
    pub c: [f64; 2],
}

impl TwoLink {
    pub fn table2(beta: f64) -> Self {
        TwoLink { r: 0.15, beta, l: [0.4, 0.4], m: [2.0, 2.0], ma: [2.06, 2.06], mb: [2.06, 2.06], c: [4.0, 4.0] }
    }
    pub fn shoulder(&self) -> [f64; 2] {
        [self.r * self.beta.sin(), self.r * self.beta.cos()]
    }
    fn phis(&self, q: &[f64]) -> (f64, f64) {
        let p1 = self.beta + q[0];
        (p1, p1 + q[1])
    }
    /// Mass matrix of a two-link with translational masses `m` (closed form).
    fn mm(&self, m: [f64; 2], q: &[f64]) -> [f64; 4] {
        let (l1, l2) = (self.l[0], self.l[1]);
        let (lc1, lc2) = (l1 / 2.0, l2 / 2.0);
        let i1 = m[0] * l1 * l1 / 12.0;
        let i2 = m[1] * l2 * l2 / 12.0;
        let c2 = q[1].cos();
        let m11 = i1 + i2 + m[0] * lc1 * lc1 + m[1] * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2);
        let m12 = i2 + m[1] * (lc2 * lc2 + l1 * lc2 * c2);
        let m22 = i2 + m[1] * lc2 * lc2;
        [m11, m12, m12, m22]
    }
    pub fn mass(&self, q: &[f64]) -> [f64; 4] {
        self.mm([self.m[0] + self.ma[0], self.m[1] + self.ma[1]], q)
    }
    /// Link-centre Jacobians (columns) and positions.
    fn centres(&self, q: &[f64]) -> ([[f64; 2]; 2], [[f64; 2]; 2], [[f64; 2]; 2]) {
        let (p1, p2) = self.phis(q);
        let (l1, l2) = (self.l[0], self.l[1]);
        let s = self.shoulder();
        let c1 = [s[0] + 0.5 * l1 * p1.sin(), s[1] + 0.5 * l1 * p1.cos()];
        let c2 = [s[0] + l1 * p1.sin() + 0.5 * l2 * p2.sin(), s[1] + l1 * p1.cos() + 0.5 * l2 * p2.cos()];
        let j1 = [[0.5 * l1 * p1.cos(), -0.5 * l1 * p1.sin()], [0.0, 0.0]];
        let j2 = [
            [l1 * p1.cos() + 0.5 * l2 * p2.cos(), -l1 * p1.sin() - 0.5 * l2 * p2.sin()],
            [0.5 * l2 * p2.cos(), -0.5 * l2 * p2.sin()],
        ];
        ([c1, c2], j1, j2)
    }
}

impl NominalModel for TwoLink {
    fn dof(&self) -> usize {
        2
    }
    fn tip(&self, q: &[f64]) -> [f64; 2] {
        let (p1, p2) = self.phis(q);
        let s = self.shoulder();
        [s[0] + self.l[0] * p1.sin() + self.l[1] * p2.sin(), s[1] + self.l[0] * p1.cos() + self.l[1] * p2.cos()]
    }
    fn jacobian(&self, q: &[f64]) -> Vec<[f64; 2]> {
        // Derivative of Eq. 11-12 (not the misprinted Eq. 14).
        let (p1, p2) = self.phis(q);
        let (l1, l2) = (self.l[0], self.l[1]);
        vec![
            [l1 * p1.cos() + l2 * p2.cos(), -l1 * p1.sin() - l2 * p2.sin()],
            [l2 * p2.cos(), -l2 * p2.sin()],
        ]
    }
    fn tip_bias_acceleration(&self, q: &[f64], qd: &[f64]) -> [f64; 2] {
        let (p1, p2) = self.phis(q);
        let w1 = qd[0];
        let w2 = qd[0] + qd[1];
        [
            -self.l[0] * w1 * w1 * p1.sin() - self.l[1] * w2 * w2 * p2.sin(),
            -self.l[0] * w1 * w1 * p1.cos() - self.l[1] * w2 * w2 * p2.cos(),
        ]
    }
    fn added_mass_matrix(&self, q: &[f64]) -> Vec<f64> {
        self.mm(self.ma, q).to_vec()
    }
    /// Isotropic added mass: the current's part of the fluid's kinetic energy,
    /// `-m_a u . v_c`, is a total time derivative, so the current changes nothing here.
    fn coriolis(&self, q: &[f64], qd: &[f64], _current: [f64; 2]) -> Vec<f64> {
        let m2 = self.m[1] + self.ma[1];
        let h = -m2 * self.l[0] * (self.l[1] / 2.0) * q[1].sin();
        vec![h * (2.0 * qd[0] * qd[1] + qd[1] * qd[1]), -h * qd[0] * qd[0]]
    }
    fn gravity_buoyancy(&self, q: &[f64]) -> Vec<f64> {
        let (p1, p2) = self.phis(q);
        let w = [(self.m[0] - self.mb[0]) * G, (self.m[1] - self.mb[1]) * G];
        let (l1, l2) = (self.l[0], self.l[1]);
        // V = sum w_i z_ci; G = dV/dq.
        vec![
            -(w[0] * 0.5 * l1 * p1.sin() + w[1] * (l1 * p1.sin() + 0.5 * l2 * p2.sin())),
            -(w[1] * 0.5 * l2 * p2.sin()),
        ]
    }
    fn drag(&self, q: &[f64], qd: &[f64], current: [f64; 2]) -> Vec<f64> {
        let (_, j1, j2) = self.centres(q);
        let mut tau = vec![0.0; 2];
        for (k, jc) in [j1, j2].iter().enumerate() {
            let v = [jc[0][0] * qd[0] + jc[1][0] * qd[1], jc[0][1] * qd[0] + jc[1][1] * qd[1]];
            let f = [self.c[k] * (v[0] - current[0]), self.c[k] * (v[1] - current[1])];
            for j in 0..2 {
                tau[j] += jc[j][0] * f[0] + jc[j][1] * f[1];
            }
        }
        tau
    }
}

/// Kinematics only (dynamics zero), any N, through `PlanarChain`.
#[derive(Debug, Clone)]
pub struct KinOnly(pub PlanarChain);

impl NominalModel for KinOnly {
    fn dof(&self) -> usize {
        self.0.lengths.len()
    }
    fn tip(&self, q: &[f64]) -> [f64; 2] {
        self.0.tip(q)
    }
    fn jacobian(&self, q: &[f64]) -> Vec<[f64; 2]> {
        self.0.jacobian(q)
    }
    fn tip_bias_acceleration(&self, q: &[f64], qd: &[f64]) -> [f64; 2] {
        self.0.tip_bias_acceleration(q, qd)
    }
    fn added_mass_matrix(&self, _q: &[f64]) -> Vec<f64> {
        let n = self.dof();
        let mut m = vec![0.0; n * n];
        for i in 0..n {
            m[i * n + i] = 0.1;
        }
        m
    }
    fn coriolis(&self, _q: &[f64], _qd: &[f64], _current: [f64; 2]) -> Vec<f64> {
        vec![0.0; self.dof()]
    }
    fn gravity_buoyancy(&self, _q: &[f64]) -> Vec<f64> {
        vec![0.0; self.dof()]
    }
    fn drag(&self, _q: &[f64], _qd: &[f64], _c: [f64; 2]) -> Vec<f64> {
        vec![0.0; self.dof()]
    }
}

/// Elbow configurations whose tips hang about 0.66 m below the shoulders.
pub fn initial_q() -> ([f64; 2], [f64; 2]) {
    use std::f64::consts::{FRAC_PI_2, PI};
    let left = [PI + 0.6 + FRAC_PI_2, -1.2];
    let right = [FRAC_PI_2 - 0.6, 1.2];
    (left, right)
}

/// Test scenario: horizontal or tilted spring wall below the arms.
#[derive(Debug, Clone)]
pub struct World {
    pub surface: SurfaceParams,
    pub k_e: f64,
    pub c_e: f64,
    pub mu: f64,
    /// Current as a function of time.
    pub current: fn(f64) -> [f64; 2],
    /// External tip force disturbance on both tips as a function of time.
    pub disturbance: fn(f64) -> [f64; 2],
}

pub fn no_current(_t: f64) -> [f64; 2] {
    [0.0, 0.0]
}

impl World {
    pub fn floor(z: f64, alpha: f64) -> Self {
        World {
            surface: SurfaceParams { alpha, offset: z, normal_velocity: 0.0, tangential_velocity: -0.2, ..SurfaceParams::default() },
            k_e: 1e4,
            c_e: 20.0,
            mu: 0.0,
            current: no_current,
            disturbance: no_current,
        }
    }
    /// Contact force on the tip in task components (F_n >= 0, F_t).
    pub fn contact(&self, p: [f64; 2], v: [f64; 2], t: f64) -> (f64, f64) {
        let (xn, _) = self.surface.to_task(p, t);
        let n = self.surface.normal();
        let tg = self.surface.tangent();
        if xn >= 0.0 {
            return (0.0, 0.0);
        }
        let vn = n[0] * v[0] + n[1] * v[1];
        let fn_ = (self.k_e * (-xn) - self.c_e * vn).max(0.0);
        let vt = tg[0] * v[0] + tg[1] * v[1];
        let ft = self.mu * fn_ * ((self.surface.tangential_velocity - vt) / 0.01).tanh();
        (fn_, ft)
    }
}

/// One logged sample.
#[derive(Debug, Clone)]
pub struct Log {
    pub t: Vec<f64>,
    pub fn_: [Vec<f64>; 2],
    pub tip: [Vec<[f64; 2]>; 2],
    pub out: Vec<Outputs>,
}

/// Closed-loop run: controller at `dt` with ZOH, plant (the `plant` models) integrated by
/// semi-implicit Euler at `dt / sub`.
pub fn simulate(
    ctrl: &mut Controller<TwoLink>,
    plant: &[TwoLink; 2],
    world: &World,
    q0: ([f64; 2], [f64; 2]),
    t_end: f64,
    keep_outputs: bool,
) -> Log {
    let dt = 1e-3;
    let sub = 10;
    let h = dt / sub as f64;
    let mut q = [q0.0, q0.1];
    let mut qd = [[0.0; 2]; 2];
    let steps = (t_end / dt).round() as usize;
    let mut log = Log { t: vec![], fn_: [vec![], vec![]], tip: [vec![], vec![]], out: vec![] };
    let mut forces = [(0.0, 0.0); 2];
    for i in 0..2 {
        let p = plant[i].tip(&q[i]);
        let j = plant[i].jacobian(&q[i]);
        let v = jv(&j, &qd[i]);
        forces[i] = world.contact(p, v, 0.0);
    }
    for k in 0..steps {
        let t = k as f64 * dt;
        let inputs = Inputs {
            left: ArmInputs { q: &q[0], qd: &qd[0], force_normal: forces[0].0, force_tangential: forces[0].1 },
            right: ArmInputs { q: &q[1], qd: &qd[1], force_normal: forces[1].0, force_tangential: forces[1].1 },
            current: Some((world.current)(t)),
        };
        let out = ctrl.sample(t, dt, &inputs);
        let tau = [out.left.tau.clone(), out.right.tau.clone()];
        log.t.push(t);
        for i in 0..2 {
            log.fn_[i].push(forces[i].0);
            log.tip[i].push(plant[i].tip(&q[i]));
        }
        if keep_outputs {
            log.out.push(out);
        }
        for s in 0..sub {
            let ts = t + s as f64 * h;
            for i in 0..2 {
                let pm = &plant[i];
                let p = pm.tip(&q[i]);
                let j = pm.jacobian(&q[i]);
                let v = jv(&j, &qd[i]);
                let (fn_, ft) = world.contact(p, v, ts);
                forces[i] = (fn_, ft);
                let mut fw = world.surface.vec_to_world(fn_, ft);
                let d = (world.disturbance)(ts);
                fw[0] += d[0];
                fw[1] += d[1];
                let cur = (world.current)(ts);
                let cq = pm.coriolis(&q[i], &qd[i], cur);
                let dq = pm.drag(&q[i], &qd[i], cur);
                let gq = pm.gravity_buoyancy(&q[i]);
                let mut rhs = [0.0; 2];
                for r in 0..2 {
                    rhs[r] = tau[i][r] + j[r][0] * fw[0] + j[r][1] * fw[1] - cq[r] - dq[r] - gq[r];
                }
                let m = pm.mass(&q[i]);
                let det = m[0] * m[3] - m[1] * m[2];
                let qdd = [(m[3] * rhs[0] - m[1] * rhs[1]) / det, (m[0] * rhs[1] - m[2] * rhs[0]) / det];
                for r in 0..2 {
                    qd[i][r] += h * qdd[r];
                    q[i][r] += h * qd[i][r];
                }
            }
        }
        // Sensor reading at the end of the step.
        for i in 0..2 {
            let p = plant[i].tip(&q[i]);
            let j = plant[i].jacobian(&q[i]);
            let v = jv(&j, &qd[i]);
            forces[i] = world.contact(p, v, t + dt);
        }
    }
    log
}

pub fn jv(j: &[[f64; 2]], qd: &[f64]) -> [f64; 2] {
    let mut v = [0.0; 2];
    for (c, w) in j.iter().zip(qd) {
        v[0] += c[0] * w;
        v[1] += c[1] * w;
    }
    v
}

/// Settling time after first contact: smallest t_s - t_c with |F - F_d| <= 5 % for all later samples up to `t_until`.
pub fn settling(log: &Log, arm: usize, f_d: f64, t_until: f64) -> Option<(f64, f64)> {
    let f = &log.fn_[arm];
    let tc_idx = f.iter().position(|x| *x > 0.0)?;
    let end = log.t.iter().position(|t| *t >= t_until).unwrap_or(log.t.len());
    let mut last_bad = None;
    for k in tc_idx..end {
        if (f[k] - f_d).abs() > 0.05 * f_d {
            last_bad = Some(k);
        }
    }
    let ks = last_bad.map(|k| k + 1).unwrap_or(tc_idx);
    if ks >= end {
        return None;
    }
    Some((log.t[tc_idx], log.t[ks] - log.t[tc_idx]))
}

pub fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64).sqrt()
}
