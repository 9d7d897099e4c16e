//! Every part of the hybrid controller's `tau_H` (paper Eq. 5) against a closed form with its
//! sign, computed here for the controller's own nominal model (`PlantNominal`, the plant
//! crate's algorithms) with every parameter set explicitly:
//!
//! * Coriolis/centrifugal + Munk: `C(q, q') q'` from the Christoffel symbols of the two-link
//!   mass matrix with strip-theory added mass normal to each link;
//! * drag: Morison normal drag and skin friction of a uniform current on the arm at rest, and
//!   of a rotating second link in still water;
//! * added mass: `M_A(q) J^T (J J^T + lambda^2 I)^-1 (a_ref - J' q')`;
//! * friction feed-forward: `J^T t (-mu F_n tanh((v_surface - v_t) / v_eps))`.
//!
//! Each term is the left-hand-side term of the plant equation (Eq. 2), so adding it to the
//! command compensates it: a sign flip in the controller fails here.
#![allow(clippy::field_reassign_with_default, clippy::needless_range_loop)]
#![cfg(feature = "plant")]
use hydroarm_control::*;
use hydroarm_plant::{ArmModel, BasePose, Fluid, LinkParams};
use std::f64::consts::PI;

const RHO: f64 = 1010.0;
const G: f64 = 9.7;
const PSI: f64 = 0.1;

fn link(length: f64, diameter: f64, mass: f64, com: f64, inertia: f64, c_a: f64, c_d: f64, c_f: f64) -> LinkParams {
    LinkParams {
        length,
        diameter,
        mass,
        com,
        cob: 0.5 * length,
        inertia,
        c_a,
        c_d,
        c_f,
        joint_viscous: 0.0,
        joint_coulomb: 0.0,
        joint_coulomb_eps: 1.0,
    }
}

fn arm(beta: f64) -> ArmModel {
    ArmModel {
        r: 0.14,
        beta,
        links: vec![link(0.38, 0.07, 1.9, 0.17, 0.024, 0.95, 1.1, 0.02), link(0.42, 0.06, 1.4, 0.23, 0.019, 1.15, 0.85, 0.03)],
    }
}

fn nominal(beta: f64) -> PlantNominal {
    PlantNominal::new(arm(beta), Fluid { rho: RHO, g: G, water: true, quadrature_points: 8 }, BasePose { y: 0.02, z: -0.03, psi: PSI })
}

fn area(l: &LinkParams) -> f64 {
    PI * l.diameter * l.diameter / 4.0
}

/// Absolute link angles, axes `a_i = (sin phi_i, cos phi_i)`, normals `n_i = (cos, -sin)`.
fn angles(beta: f64, q: &[f64]) -> ([f64; 2], [[f64; 2]; 2], [[f64; 2]; 2]) {
    let p1 = beta + PSI + q[0];
    let p2 = p1 + q[1];
    ([p1, p2], [[p1.sin(), p1.cos()], [p2.sin(), p2.cos()]], [[p1.cos(), -p1.sin()], [p2.cos(), -p2.sin()]])
}

/// Closed-form two-link Jacobian columns (derivative of Eq. 11-12).
fn jacobian(a: &ArmModel, beta: f64, q: &[f64]) -> [[f64; 2]; 2] {
    let (_, _, n) = angles(beta, q);
    let (l1, l2) = (a.links[0].length, a.links[1].length);
    [[l1 * n[0][0] + l2 * n[1][0], l1 * n[0][1] + l2 * n[1][1]], [l2 * n[1][0], l2 * n[1][1]]]
}

/// Two-link mass matrix (rigid + added mass normal to the links) and d/d theta_2:
/// `([M11, M12, M22], [M11', M12', M22'])`; `rigid = false` gives the added mass alone.
fn mass(a: &ArmModel, q2: f64, rigid: bool) -> ([f64; 3], [f64; 3]) {
    let (l1, l2) = (&a.links[0], &a.links[1]);
    let (ll1, ll2, c, s) = (l1.length, l2.length, q2.cos(), q2.sin());
    let r = if rigid { 1.0 } else { 0.0 };
    let k = l2.mass * ll1 * l2.com;
    let mut m = [
        r * (l1.inertia + l1.mass * l1.com.powi(2) + l2.inertia + l2.mass * (ll1 * ll1 + l2.com.powi(2)) + 2.0 * k * c),
        r * (l2.inertia + l2.mass * l2.com.powi(2) + k * c),
        r * (l2.inertia + l2.mass * l2.com.powi(2)),
    ];
    let mut dm = [-2.0 * r * k * s, -r * k * s, 0.0];
    let ma1 = l1.c_a * RHO * area(l1) * ll1;
    let ma2 = l2.c_a * RHO * area(l2) * ll2;
    m[0] += ma1 * ll1 * ll1 / 3.0 + ma2 * (ll1 * ll1 * c * c + ll1 * ll2 * c + ll2 * ll2 / 3.0);
    m[1] += ma2 * (0.5 * ll1 * ll2 * c + ll2 * ll2 / 3.0);
    m[2] += ma2 * ll2 * ll2 / 3.0;
    dm[0] += ma2 * (-2.0 * ll1 * ll1 * c * s - ll1 * ll2 * s);
    dm[1] += ma2 * (-0.5 * ll1 * ll2 * s);
    (m, dm)
}

/// Parameters with every controller term off except the chosen `tau_H` parts.
fn only(set: impl Fn(&mut HybridParams)) -> ControllerParams {
    let mut p = ControllerParams::default();
    p.mode = Mode::Hybrid;
    p.surface = SurfaceParams { alpha: 0.15, offset: -0.9, normal_velocity: 0.0, tangential_velocity: -0.25, ..SurfaceParams::default() };
    p.impedance.kp = Axes::new(0.0, 0.0);
    p.impedance.kv = Axes::new(0.0, 0.0);
    p.impedance.k_fq = Axes::new(0.0, 0.0);
    p.impedance.k_ft = Axes::new(0.0, 0.0);
    p.impedance.force_feedforward = false;
    p.impedance.joint_damping = 0.0;
    p.impedance.gravity_compensation = false;
    p.boundaries.enabled = false;
    p.torque_limit = 1e6;
    p.dls_damping = 0.03;
    p.hybrid = HybridParams::off();
    p.hybrid.friction_coefficient = 0.35;
    p.hybrid.friction_velocity_scale = 0.02;
    // The closed forms use the sensor reading as it is: no free-space tare of the sensor.
    for r in &mut p.reference {
        r.force_tare_time = 0.0;
    }
    set(&mut p.hybrid);
    p
}

const BETA: [f64; 2] = [-1.4, 1.3];

/// One sample with the same joint state on both arms (their bases differ by beta).
fn sample(p: ControllerParams, q: &[f64], qd: &[f64], f_n: f64, current: [f64; 2]) -> Outputs {
    let mut c = Controller::new(p, nominal(BETA[0]), nominal(BETA[1])).unwrap();
    let a = ArmInputs { q, qd, force_normal: f_n, force_tangential: 0.0 };
    c.sample(0.0, 1e-3, &Inputs { left: a, right: a, current: Some(current) })
}

fn rel(got: &[f64], want: &[f64]) -> f64 {
    let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(scale > 1e-6, "the reference must not vanish ({want:?})");
    got.iter().zip(want).map(|(g, w)| (g - w).abs()).fold(0.0, f64::max) / scale
}

fn others_zero(o: &ArmOutputs, keep: &str) {
    for (name, v) in [
        ("added_mass", &o.tau_h_added_mass),
        ("coriolis", &o.tau_h_coriolis),
        ("drag", &o.tau_h_drag),
        ("friction", &o.tau_h_friction),
        ("impedance", &o.tau_impedance),
        ("pid", &o.tau_pid),
        ("gravity", &o.tau_gravity),
    ] {
        if name != keep {
            assert!(v.iter().all(|x| *x == 0.0), "{name} should be off: {v:?}");
        }
    }
    // tau = tau_H = the one part.
    assert_eq!(o.tau, o.tau_h);
}

#[test]
fn coriolis_part_is_the_christoffel_bias_of_rigid_plus_added_mass() {
    let mut worst = 0.0f64;
    for (q, qd) in [([0.4, 1.2], [1.3, -0.8]), ([-2.1, -0.7], [-0.5, 2.2]), ([1.0, 2.8], [0.9, 0.9])] {
        let out = sample(only(|h| h.coriolis = true), &q, &qd, 0.0, [0.0, 0.0]);
        for (i, o) in [&out.left, &out.right].into_iter().enumerate() {
            let (_, dm) = mass(&arm(BETA[i]), q[1], true);
            let want = [dm[0] * qd[0] * qd[1] + dm[1] * qd[1] * qd[1], -0.5 * dm[0] * qd[0] * qd[0]];
            others_zero(o, "coriolis");
            let e = rel(&o.tau_h_coriolis, &want);
            println!("q {q:?} qd {qd:?}: tau_H,C {:?}, closed form {want:?}, rel err {e:.1e}", o.tau_h_coriolis);
            worst = worst.max(e);
        }
    }
    println!("measured: worst relative error {worst:.1e}");
    assert!(worst < 5e-15, "{worst:e}");
}

/// Balancing torques of resultant forces at the link midpoints (uniform loads).
fn balance(a: &ArmModel, beta: f64, q: &[f64], f: [[f64; 2]; 2]) -> [f64; 2] {
    let (_, ax, _) = angles(beta, q);
    let l1 = a.links[0].length;
    // Lever arms from joint j to the middle of link i (j <= i).
    let mid = |j: usize, i: usize| -> [f64; 2] {
        let mut r = [0.5 * a.links[i].length * ax[i][0], 0.5 * a.links[i].length * ax[i][1]];
        if j == 0 && i == 1 {
            r[0] += l1 * ax[0][0];
            r[1] += l1 * ax[0][1];
        }
        r
    };
    let mut tau = [0.0; 2];
    for j in 0..2 {
        for i in j..2 {
            let r = mid(j, i);
            tau[j] -= r[1] * f[i][0] - r[0] * f[i][1];
        }
    }
    tau
}

#[test]
fn drag_part_is_the_morison_load_of_the_measured_current_with_its_sign() {
    let mut worst = 0.0f64;
    for (q, u) in [([0.3, 0.9], [0.35, -0.1]), ([-1.9, -1.1], [-0.2, 0.3]), ([2.2, 0.5], [0.0, -0.45])] {
        let out = sample(only(|h| h.drag = true), &q, &[0.0, 0.0], 0.0, u);
        for (i, o) in [&out.left, &out.right].into_iter().enumerate() {
            let a = arm(BETA[i]);
            let (_, ax, nm) = angles(BETA[i], &q);
            let mut f = [[0.0; 2]; 2];
            for k in 0..2 {
                let l = &a.links[k];
                // Relative velocity of the still link to the water: -u.
                let vn = -(u[0] * nm[k][0] + u[1] * nm[k][1]);
                let vt = -(u[0] * ax[k][0] + u[1] * ax[k][1]);
                let fn_ = -0.5 * RHO * l.c_d * l.diameter * vn.abs() * vn * l.length;
                let ft = -0.5 * RHO * l.c_f * PI * l.diameter * vt.abs() * vt * l.length;
                f[k] = [fn_ * nm[k][0] + ft * ax[k][0], fn_ * nm[k][1] + ft * ax[k][1]];
            }
            let want = balance(&a, BETA[i], &q, f);
            others_zero(o, "drag");
            let e = rel(&o.tau_h_drag, &want);
            println!("q {q:?} current {u:?}: tau_H,D {:?}, Morison {want:?}, rel err {e:.1e}", o.tau_h_drag);
            worst = worst.max(e);
        }
    }
    // A rotating second link in still water: normal velocity w s along it, load
    // -1/2 rho C_d D |w s| w s per length; moments L2^4/4 about joint 2 and, through the lever
    // L1 cos(theta_2) of its resultant L2^3/3, about joint 1.
    for (q, w) in [([0.5, 0.8], 1.7), ([-1.0, 2.0], -2.3)] {
        let out = sample(only(|h| h.drag = true), &q, &[0.0, w], 0.0, [0.0, 0.0]);
        for (i, o) in [&out.left, &out.right].into_iter().enumerate() {
            let l2 = arm(BETA[i]).links[1];
            let l1 = arm(BETA[i]).links[0].length;
            let cn = 0.5 * RHO * l2.c_d * l2.diameter * w.abs() * w;
            let want = [cn * (l2.length.powi(4) / 4.0 + l1 * q[1].cos() * l2.length.powi(3) / 3.0), cn * l2.length.powi(4) / 4.0];
            let e = rel(&o.tau_h_drag, &want);
            println!("q {q:?} theta_2' {w}: tau_H,D {:?}, strip theory {want:?}, rel err {e:.1e}", o.tau_h_drag);
            worst = worst.max(e);
        }
    }
    println!("measured: worst relative error {worst:.1e}");
    assert!(worst < 5e-15, "{worst:e}");
}

#[test]
fn added_mass_part_is_m_a_times_the_dls_reference_joint_acceleration() {
    let mut worst = 0.0f64;
    let mut seen = 0;
    let mut p = only(|h| h.added_mass = true);
    p.reference[0].start_time = 0.0;
    p.reference[1].start_time = 0.0;
    let mut c = Controller::new(p.clone(), nominal(BETA[0]), nominal(BETA[1])).unwrap();
    let (q, qd) = ([0.6, 1.1], [0.4, -0.9]);
    for k in 0..400 {
        let t = k as f64 * 1e-3;
        let a = ArmInputs { q: &q, qd: &qd, force_normal: 0.0, force_tangential: 0.0 };
        let out = c.sample(t, 1e-3, &Inputs { left: a, right: a, current: Some([0.0, 0.0]) });
        for (i, o) in [&out.left, &out.right].into_iter().enumerate() {
            let am = arm(BETA[i]);
            let j = jacobian(&am, BETA[i], &q);
            let (phi, _, _) = angles(BETA[i], &q);
            let (w1, w2) = (qd[0], qd[0] + qd[1]);
            let (l1, l2) = (am.links[0].length, am.links[1].length);
            let jdqd = [
                -l1 * w1 * w1 * phi[0].sin() - l2 * w2 * w2 * phi[1].sin(),
                -l1 * w1 * w1 * phi[0].cos() - l2 * w2 * w2 * phi[1].cos(),
            ];
            let b = [o.ref_acceleration[0] - jdqd[0], o.ref_acceleration[1] - jdqd[1]];
            // J^T (J J^T + lambda^2 I)^-1 b
            let l2d = p.dls_damping * p.dls_damping;
            let (m11, m12, m22) =
                (j[0][0] * j[0][0] + j[1][0] * j[1][0] + l2d, j[0][0] * j[0][1] + j[1][0] * j[1][1], j[0][1] * j[0][1] + j[1][1] * j[1][1] + l2d);
            let det = m11 * m22 - m12 * m12;
            let y = [(m22 * b[0] - m12 * b[1]) / det, (m11 * b[1] - m12 * b[0]) / det];
            let qdd = [j[0][0] * y[0] + j[0][1] * y[1], j[1][0] * y[0] + j[1][1] * y[1]];
            let (ma, _) = mass(&am, q[1], false);
            let want = [ma[0] * qdd[0] + ma[1] * qdd[1], ma[1] * qdd[0] + ma[2] * qdd[1]];
            others_zero(o, "added_mass");
            if o.ref_acceleration.iter().any(|x| x.abs() > 1e-3) {
                seen += 1;
            }
            let e = rel(&o.tau_h_added_mass, &want);
            worst = worst.max(e);
        }
    }
    assert!(seen > 100, "the reference must accelerate ({seen} samples)");
    println!("measured: worst relative error {worst:.1e} over 400 samples");
    assert!(worst < 1e-13, "{worst:e}");
}

#[test]
fn friction_part_opposes_the_slip_with_mu_times_the_measured_normal_force() {
    let mut worst = 0.0f64;
    for (q, qd, f_n) in [([0.5, 1.0], [0.2, -0.3], 12.0), ([-2.0, -1.2], [-0.4, 0.1], 7.5), ([0.9, 1.9], [0.0, 0.0], 3.0)] {
        let p = only(|h| h.friction = true);
        let out = sample(p.clone(), &q, &qd, f_n, [0.0, 0.0]);
        for (i, o) in [&out.left, &out.right].into_iter().enumerate() {
            let j = jacobian(&arm(BETA[i]), BETA[i], &q);
            let v = [j[0][0] * qd[0] + j[1][0] * qd[1], j[0][1] * qd[0] + j[1][1] * qd[1]];
            let t = [p.surface.alpha.cos(), p.surface.alpha.sin()];
            let v_t = v[0] * t[0] + v[1] * t[1];
            // The surface moves at -0.25 m/s along t and drags the tip with it; the
            // feed-forward pushes the tip the other way with mu F_n.
            let f = -0.35 * f_n * ((-0.25 - v_t) / 0.02).tanh();
            let want = [f * (j[0][0] * t[0] + j[0][1] * t[1]), f * (j[1][0] * t[0] + j[1][1] * t[1])];
            others_zero(o, "friction");
            let e = rel(&o.tau_h_friction, &want);
            println!("q {q:?} qd {qd:?} F_n {f_n}: tau_H,F {:?}, closed form {want:?}, rel err {e:.1e}", o.tau_h_friction);
            worst = worst.max(e);
        }
    }
    println!("measured: worst relative error {worst:.1e}");
    assert!(worst < 5e-15, "{worst:e}");
}

#[test]
fn tau_h_is_zero_in_conventional_mode_and_the_sum_of_its_parts_in_hybrid() {
    let mut p = only(|h| {
        h.added_mass = true;
        h.coriolis = true;
        h.drag = true;
        h.friction = true;
    });
    let (q, qd) = ([0.4, 1.0], [0.7, -0.6]);
    let o = sample(p.clone(), &q, &qd, 9.0, [0.1, -0.05]).left;
    for j in 0..2 {
        let sum = o.tau_h_added_mass[j] + o.tau_h_coriolis[j] + o.tau_h_drag[j] + o.tau_h_friction[j];
        assert!((o.tau_h[j] - sum).abs() <= 1e-15 * sum.abs().max(1.0));
        assert!(o.tau_h_coriolis[j] != 0.0 && o.tau_h_drag[j] != 0.0 && o.tau_h_friction[j] != 0.0);
    }
    p.mode = Mode::Conventional;
    let o = sample(p, &q, &qd, 9.0, [0.1, -0.05]).left;
    assert!(o.tau_h.iter().chain(&o.tau_h_coriolis).chain(&o.tau_h_drag).all(|x| *x == 0.0));
}

#[test]
fn conventional_mode_reports_the_force_and_tangential_errors_without_pid() {
    let mut p = only(|_| {});
    p.mode = Mode::Conventional;
    let mut c = Controller::new(p, nominal(BETA[0]), nominal(BETA[1])).unwrap();
    // The reference latches the first sample's tip; the arm has moved at the second.
    for (k, q) in [[0.4, 1.0], [0.45, 0.9]].iter().enumerate() {
        let a = ArmInputs { q, qd: &[0.0, 0.0], force_normal: 3.0, force_tangential: 0.0 };
        let o = c.sample(k as f64 * 1e-3, 1e-3, &Inputs { left: a, right: a, current: None }).left;
        // F_ref - F_n and s_ref - s, logged although no PID acts
        assert_eq!(o.pid_force.error, o.err_force);
        assert_eq!(o.pid_force.error, o.ref_force_normal - 3.0);
        assert_eq!(o.pid_tangential.error, o.err_tangential);
        assert_eq!((o.pid_force.output, o.pid_tangential.output), (0.0, 0.0));
        if k == 1 {
            assert!(o.err_tangential.abs() > 1e-3, "the tip must have moved along the surface");
        }
    }
}

#[test]
fn added_mass_part_of_a_three_link_arm_is_m_a_times_the_joint_acceleration() {
    // N = 3 (the two-link cases cannot tell N^2 from 2N): tau = M_A(q) qdd with M_A of the
    // model (wet minus dry CRBA, checked in plant_nominal.rs) and qdd from the DLS inverse.
    let three = |beta: f64| {
        let l = link(0.3, 0.06, 1.2, 0.15, 0.01, 1.0, 1.0, 0.02);
        PlantNominal::new(ArmModel { r: 0.14, beta, links: vec![l; 3] }, Fluid { rho: RHO, g: G, water: true, quadrature_points: 8 }, BasePose::default())
    };
    let mut p = only(|h| h.added_mass = true);
    p.reference[0].start_time = 0.0;
    p.reference[1].start_time = 0.0;
    let mut c = Controller::new(p.clone(), three(BETA[0]), three(BETA[1])).unwrap();
    let (q, qd) = ([0.5, 0.8, -0.6], [0.0, 0.0, 0.0]);
    let m = three(BETA[0]);
    let mut worst = 0.0f64;
    for k in 0..200 {
        let a = ArmInputs { q: &q, qd: &qd, force_normal: 0.0, force_tangential: 0.0 };
        let o = c.sample(k as f64 * 1e-3, 1e-3, &Inputs { left: a, right: a, current: None }).left;
        let qdd = dls_solve(&m.jacobian(&q), o.ref_acceleration, p.dls_damping);
        let ma = m.added_mass_matrix(&q);
        let want: Vec<f64> = (0..3).map(|r| (0..3).map(|c| ma[r * 3 + c] * qdd[c]).sum()).collect();
        if k > 50 {
            assert!(want.iter().any(|x| x.abs() > 1e-3), "the reference must accelerate");
            worst = worst.max(rel(&o.tau_h_added_mass, &want));
        }
    }
    println!("measured: worst relative error {worst:.1e}");
    assert!(worst < 2e-14, "{worst:e}");
}

/// `tau_H`'s Coriolis part in a current is taken in the water's frame, as the plant's added
/// mass is: for one link of strip added mass `m_a = C_a rho A L` (normal to its axis) turning
/// at `omega` about a fixed joint in a uniform current `u`, the fluid's kinetic energy in the
/// water's (inertial) frame is `T = 1/2 (m_a / L) int_0^L (omega s - u.n)^2 ds` (axis
/// `a = (sin phi, cos phi)`, normal `n = (cos phi, -sin phi)`, `dn/dphi = -a`), and
/// Lagrange's `d/dt dT/domega - dT/dphi` at zero angular acceleration is
/// `m_a (u.a)(u.n)`, independent of omega (the Munk moment; the rigid link alone has no
/// velocity term). With the absolute velocity it would be zero.
#[test]
fn coriolis_part_in_a_current_is_the_munk_moment_of_the_velocity_relative_to_the_water() {
    let l = link(0.41, 0.075, 1.8, 0.2, 0.03, 1.05, 0.9, 0.01);
    let one = |beta: f64| {
        PlantNominal::new(ArmModel { r: 0.13, beta, links: vec![l] }, Fluid { rho: RHO, g: G, water: true, quadrature_points: 8 }, BasePose { y: 0.02, z: -0.03, psi: PSI })
    };
    let m_a = 1.05 * RHO * PI * 0.075 * 0.075 / 4.0 * 0.41;
    let mut worst = 0.0f64;
    let mut cases = 0;
    for (q, w, u, measured) in [
        (0.7, 0.0, [0.5, 0.0], true),
        (0.7, 1.3, [0.5, 0.0], true),
        (-2.2, -0.6, [0.3, -0.2], true),
        (2.9, 2.1, [-0.4, 0.25], false),
        (0.3, -1.7, [0.0, 0.45], false),
    ] {
        let mut p = only(|h| h.coriolis = true);
        p.default_current = if measured { [0.0, 0.0] } else { u };
        let mut c = Controller::new(p, one(BETA[0]), one(BETA[1])).unwrap();
        let a = ArmInputs { q: &[q], qd: &[w], force_normal: 0.0, force_tangential: 0.0 };
        let out = c.sample(0.0, 1e-3, &Inputs { left: a, right: a, current: if measured { Some(u) } else { None } });
        for (i, o) in [&out.left, &out.right].into_iter().enumerate() {
            let phi = BETA[i] + PSI + q;
            let (ax, n) = ([phi.sin(), phi.cos()], [phi.cos(), -phi.sin()]);
            let (ua, un) = (u[0] * ax[0] + u[1] * ax[1], u[0] * n[0] + u[1] * n[1]);
            let want = m_a * ua * un;
            others_zero(o, "coriolis");
            let e = (o.tau_h_coriolis[0] - want).abs() / want.abs();
            println!("q {q:5.2} omega {w:5.2} current {u:?} ({}): tau_H,C {:.12} N m, Munk m_a (u.a)(u.n) {want:.12} N m, rel err {e:.1e}", if measured { "measured" } else { "default" }, o.tau_h_coriolis[0]);
            worst = worst.max(e);
            cases += 1;
        }
    }
    assert_eq!(cases, 10);
    println!("measured: worst relative error {worst:.1e}");
    assert!(worst < 5e-15, "{worst:e}");
}
