//! The moving bases' restoring laws against closed forms.
//!
//! Each plant carries one "inert" link: its joint at the base centre (`r = 0`), its centres of
//! mass and buoyancy at the joint, no added mass, drag or skin friction and a frictionless
//! joint, so that its weight and buoyancy act at the base centre, it translates with the base
//! and (no moment about its joint) keeps its absolute angle while the base turns: it adds its
//! mass to the translations and nothing to the rotation.
//!
//! * Floating base, fully submerged: buoyancy `rho g V` at the centre of buoyancy `h` above
//!   the centre of mass along the vehicle's Z': righting moment `-rho g V h sin psi`
//!   (`GZ = h sin psi`), restoring for `h > 0`, capsizing for `h < 0`; small-angle roll period
//!   `T = 2 pi sqrt((I + I_a) / (rho g V h))` (with the amplitude correction
//!   `1 + psi_0^2 / 16` of the pendulum), growth `psi_0 cosh(t sqrt(rho g V |h| / (I + I_a)))`
//!   for `h < 0`; no heave stiffness: the net vertical force `(rho (V + V_link) - m) g` does
//!   not depend on the depth.
//! * Floating base drag: linear plus quadratic in the velocity relative to the water, per axis of
//!   the vehicle frame.
//! * Passive foundation: a linear spring and damper per axis about the rest pose, so a wrench
//!   step gives each axis the damped oscillator's step response (stiffness, damping, period).
use hydroarm_plant::chain::{ArmModel, Fluid, LinkParams};
use hydroarm_plant::*;
use std::f64::consts::PI;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;
const LINK_MASS: f64 = 2.0;
const LINK_D: f64 = 0.08;
const LINK_L: f64 = 0.4;

fn link_volume() -> f64 {
    PI * LINK_D * LINK_D / 4.0 * LINK_L
}

/// A plant on `mode` with the inert link hanging straight down.
fn inert(mode: BaseMode) -> PlantParams {
    let mut p = PlantParams::default().calm();
    p.fluid = Fluid { rho: RHO, g: G, water: true, quadrature_points: 8 };
    p.base_mode = mode;
    let link = LinkParams {
        length: LINK_L,
        diameter: LINK_D,
        mass: LINK_MASS,
        com: 0.0,
        cob: 0.0,
        inertia: 0.03,
        c_a: 0.0,
        c_d: 0.0,
        c_f: 0.0,
        joint_viscous: 0.0,
        joint_coulomb: 0.0,
        joint_coulomb_eps: 0.01,
    };
    p.arms = vec![ArmModel { r: 0.0, beta: 0.0, links: vec![link] }];
    p.q0 = vec![vec![PI]];
    p.qd0 = vec![vec![0.0]];
    p.floating = FloatingParams {
        mass: 30.0,
        inertia: 0.8,
        added: [15.0, 30.0, 0.3],
        volume: None,
        cob_height: 0.05,
        drag_linear: [0.0; 3],
        drag_quadratic: [0.0; 3],
    };
    p.foundation = FoundationParams { mass: 30.0, inertia: 0.8, stiffness: [2.0e4, 1.5e4, 900.0], damping: [0.0; 3] };
    p.rtol = 1e-11;
    p.atol = 1e-13;
    p
}

/// The displaced volume of the floating base that makes base and link neutral.
fn neutral_volume() -> f64 {
    (30.0 + LINK_MASS - RHO * link_volume()) / RHO
}

/// A floating base at roll `psi0` with its centre of buoyancy `h` above its centre of mass.
fn floating(psi0: f64, h: f64, volume: f64) -> Plant {
    let mut p = inert(BaseMode::Floating);
    p.floating.cob_height = h;
    p.floating.volume = Some(volume);
    p.base_pose = BasePose { y: 0.1, z: -0.2, psi: psi0 };
    Plant::new(p).unwrap()
}

/// Base accelerations at rest, from the velocities after 1e-4 s (their error is of order
/// `(omega h)^2`, here below 1e-9).
fn base_acceleration(plant: &mut Plant) -> [f64; 3] {
    let h = 1e-4;
    plant.step(0.0, h).unwrap();
    plant.outputs().base_velocity.map(|v| v / h)
}

#[test]
fn floating_base_righting_moment_is_rho_g_v_gz_in_both_signs_of_the_cob_offset() {
    let v = neutral_volume();
    let inertia = 0.8 + 0.3;
    let mut worst = 0.0f64;
    for h in [0.05, -0.05, 0.12] {
        for psi0 in [0.3, -0.5, 1.2] {
            let mut plant = floating(psi0, h, v);
            let acc = base_acceleration(&mut plant);
            // the moment about the centre of mass, GZ = h sin psi, over the roll inertia with its added part
            let want = -RHO * G * v * h * psi0.sin() / inertia;
            let e = (acc[2] - want).abs() / want.abs();
            println!(
                "h {h:+.2} m, psi0 {psi0:+.2} rad: psi'' {:+.9} rad/s^2, -rho g V h sin(psi) / (I + I_a) = {want:+.9} ({}), rel err {e:.1e}; y'' {:.1e}, z'' {:.1e}",
                acc[2],
                if want * psi0 < 0.0 { "righting" } else { "capsizing" },
                acc[0],
                acc[1]
            );
            assert!(acc[2] * psi0 * h < 0.0, "h {h}: the base must turn back upright only when the centre of buoyancy is above the centre of mass");
            assert!(acc[0].abs() < 1e-9 && acc[1].abs() < 1e-9, "a neutral base on a tilt does not translate");
            worst = worst.max(e);
        }
    }
    println!("measured: worst relative error {worst:.1e}");
    assert!(worst < 1e-7, "{worst:e}");
}

#[test]
fn floating_base_small_angle_roll_period_and_capsizing_growth() {
    let v = neutral_volume();
    let inertia = 0.8 + 0.3;
    let (h, psi0) = (0.05, 0.01);
    let mut plant = floating(psi0, h, v);
    let t0 = 2.0 * PI * (inertia / (RHO * G * v * h)).sqrt();
    let want = t0 * (1.0 + psi0 * psi0 / 16.0);
    let dt = 1e-3;
    let (mut t, mut prev) = (0.0, psi0);
    let mut crossings = vec![];
    while crossings.len() < 4 {
        plant.step(t, dt).unwrap();
        t += dt;
        let psi = plant.outputs().base_pose.psi;
        if prev > 0.0 && psi <= 0.0 || prev < 0.0 && psi >= 0.0 {
            crossings.push(t - dt * psi / (psi - prev));
        }
        prev = psi;
        assert!(t < 10.0, "no oscillation");
    }
    let period = crossings[3] - crossings[1];
    let e = period / want - 1.0;
    println!("h {h} m: roll period {period:.7} s (zero crossings {crossings:.5?}), 2 pi sqrt((I + I_a) / (rho g V h)) (1 + psi0^2/16) = {want:.7} s, rel err {e:.1e}");
    assert!(e.abs() < 1e-5, "roll period {period} s against {want} s");

    // below the centre of mass: the tilt grows as cosh
    let (h, psi0) = (-0.05, 1e-4);
    let mut plant = floating(psi0, h, v);
    let lambda = (RHO * G * v * h.abs() / inertia).sqrt();
    let mut worst = 0.0f64;
    for k in 0..1000 {
        plant.step(k as f64 * dt, dt).unwrap();
        let t = (k + 1) as f64 * dt;
        let want = psi0 * (lambda * t).cosh();
        worst = worst.max((plant.outputs().base_pose.psi / want - 1.0).abs());
    }
    println!("h {h} m: psi(1 s) {:.6e} rad, psi0 cosh(lambda t) = {:.6e} rad (lambda {lambda:.5} 1/s), worst rel err {worst:.1e}", plant.outputs().base_pose.psi, psi0 * lambda.cosh());
    assert!(worst < 2e-6, "capsizing growth: {worst:e}");
}

/// No heave stiffness when fully submerged: the net vertical force is the same at every depth,
/// `(rho (V + V_link) - m_base - m_link) g`, over the base's and link's mass with the base's
/// heave added mass.
#[test]
fn floating_base_has_no_heave_stiffness_and_the_net_buoyancy_of_its_volume() {
    let dv = 1e-3;
    let v = neutral_volume() + dv;
    let want = RHO * G * dv / (30.0 + LINK_MASS + 30.0);
    let mut got = vec![];
    for z in [-0.2, -3.0, 5.0] {
        let mut p = inert(BaseMode::Floating);
        p.floating.volume = Some(v);
        p.base_pose = BasePose { y: 0.0, z, psi: 0.0 };
        let mut plant = Plant::new(p).unwrap();
        let acc = base_acceleration(&mut plant);
        println!("base at z {z:+.1} m: z'' {:.12} m/s^2 (rho g dV / (m + m_link + A_z) = {want:.12}), y'' {:.1e}, psi'' {:.1e}", acc[1], acc[0], acc[2]);
        assert!((acc[1] / want - 1.0).abs() < 1e-7, "net buoyancy: {} against {want}", acc[1]);
        assert!(acc[0].abs() < 1e-12 && acc[2].abs() < 1e-12);
        got.push(acc[1]);
    }
    let spread = got.iter().fold(0.0f64, |m, a| m.max((a - got[0]).abs()));
    println!("measured: spread of z'' over the depths {spread:.1e} m/s^2");
    assert!(spread < 1e-12 * want, "buoyancy depends on the depth: {got:?}");
}

/// `x(t)` of `m x'' + c x' + k x = Q` from rest at 0 (the step response of a damped
/// oscillator, `zeta < 1`).
fn step_response(q: f64, m: f64, c: f64, k: f64, t: f64) -> f64 {
    let w = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let wd = w * (1.0 - zeta * zeta).sqrt();
    q / k * (1.0 - (-zeta * w * t).exp() * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin()))
}

/// The passive foundation's springs and dampers, axis by axis, under a wrench step on the inert
/// link hanging below the base centre: a force `(f_y, f_z)` at its mid-point `(0, -L/2)` below
/// the joint and a moment `m_x` about +X (`-m_x` in the sense of the angles, from +Z towards
/// +Y), its joint torque `tau = L/2 f_y + m_x` holding it, so that the base takes
/// `Q = (f_y, f_z, -L/2 f_y - m_x)` and each axis answers as `m x'' + R x' + K x = Q` (mass
/// `m_base + m_link` in Y and Z, the base inertia alone in psi): stiffness, damping and period.
#[test]
fn foundation_springs_and_dampers_follow_the_damped_step_response_per_axis() {
    let (fy, fz, mx) = (12.0, -20.0, 1.5);
    let mut p = inert(BaseMode::PassiveFoundation);
    p.foundation.damping = [500.0, 400.0, 25.0];
    let (k, c) = (p.foundation.stiffness, p.foundation.damping);
    let mut plant = Plant::new(p).unwrap();
    plant.inputs_mut().wrench[0][0] = ExternalWrench { fy, fz, mx };
    plant.set_torques(0, &[0.5 * LINK_L * fy + mx]).unwrap();
    let q = [fy, fz, -0.5 * LINK_L * fy - mx];
    let m = [30.0 + LINK_MASS, 30.0 + LINK_MASS, 0.8];
    let dt = 1e-3;
    let mut worst = [0.0f64; 3];
    for step in 0..1500 {
        plant.step(step as f64 * dt, dt).unwrap();
        let t = (step + 1) as f64 * dt;
        let b = plant.outputs().base_pose;
        let got = [b.y, b.z, b.psi];
        for i in 0..3 {
            let want = step_response(q[i], m[i], c[i], k[i], t);
            worst[i] = worst[i].max((got[i] - want).abs() / (q[i] / k[i]).abs());
        }
        if step % 300 == 299 {
            println!(
                "t {t:.2} s: y {:+.9e} m ({:+.9e}), z {:+.9e} m ({:+.9e}), psi {:+.9e} rad ({:+.9e})",
                b.y,
                step_response(q[0], m[0], c[0], k[0], t),
                b.z,
                step_response(q[1], m[1], c[1], k[1], t),
                b.psi,
                step_response(q[2], m[2], c[2], k[2], t)
            );
        }
    }
    let b = plant.outputs().base_pose;
    println!(
        "measured: worst error over the static deflection y {:.1e}, z {:.1e}, psi {:.1e}; static y {:.6e} m (f_y / K_y {:.6e}), z {:.6e} m (f_z / K_z {:.6e}), psi {:.6e} rad (Q_psi / K_psi {:.6e}); periods 2 pi sqrt(m / K) {:.6} s, {:.6} s, {:.6} s",
        worst[0], worst[1], worst[2], b.y, q[0] / k[0], b.z, q[1] / k[1], b.psi, q[2] / k[2],
        2.0 * PI * (m[0] / k[0]).sqrt(), 2.0 * PI * (m[1] / k[1]).sqrt(), 2.0 * PI * (m[2] / k[2]).sqrt()
    );
    assert!(worst.iter().all(|w| *w < 1e-7), "foundation step responses: {worst:?}");
}

/// The floating base's drag relative to the water, in its own frame: at rest in a uniform
/// current `u`, turned by psi, its axes `e_1 = (cos psi, -sin psi)`, `e_2 = (sin psi, cos psi)`
/// see the water at `v_i = -u . e_i` and take `F_i = -(d_i v_i + d2_i |v_i| v_i)`; a steady
/// current has no Froude-Krylov force and the added mass no net force (only the Munk couple
/// `V x P`, `P = A_1 (V.e_1) e_1 + A_2 (V.e_2) e_2`, `V = -u`), so the base (and the inert link
/// it carries) accelerates at `(m I + A_1 e_1 e_1^T + A_2 e_2 e_2^T)^-1 (F_1 e_1 + F_2 e_2)`
/// and turns at `(V x P - rho g V h sin psi) / (I + A_psi)` (with the righting moment).
#[test]
fn floating_base_drag_is_linear_plus_quadratic_in_the_velocity_relative_to_the_water() {
    let u = [0.4, -0.15];
    let psi: f64 = 0.4;
    let mut p = inert(BaseMode::Floating);
    p.floating.drag_linear = [10.0, 12.0, 1.0];
    p.floating.drag_quadratic = [82.0, 60.0, 2.0];
    p.floating.added = [15.0, 30.0, 0.3];
    p.floating.volume = Some(neutral_volume());
    p.base_pose = BasePose { y: 0.0, z: -0.5, psi };
    let mut plant = Plant::new(p).unwrap();
    plant.inputs_mut().current = nalgebra::Vector2::new(u[0], u[1]);
    let h = 1e-6;
    plant.step(0.0, h).unwrap();
    let acc = plant.outputs().base_velocity.map(|v| v / h);
    let (e1, e2) = ([psi.cos(), -psi.sin()], [psi.sin(), psi.cos()]);
    let dot = |a: [f64; 2], b: [f64; 2]| a[0] * b[0] + a[1] * b[1];
    let v = [-u[0], -u[1]];
    let (v1, v2) = (dot(v, e1), dot(v, e2));
    let (f1, f2) = (-(10.0 * v1 + 82.0 * v1.abs() * v1), -(12.0 * v2 + 60.0 * v2.abs() * v2));
    let f = [f1 * e1[0] + f2 * e2[0], f1 * e1[1] + f2 * e2[1]];
    let m = 30.0 + LINK_MASS;
    let mm = [
        m + 15.0 * e1[0] * e1[0] + 30.0 * e2[0] * e2[0],
        15.0 * e1[0] * e1[1] + 30.0 * e2[0] * e2[1],
        m + 15.0 * e1[1] * e1[1] + 30.0 * e2[1] * e2[1],
    ];
    let det = mm[0] * mm[2] - mm[1] * mm[1];
    let a = [(mm[2] * f[0] - mm[1] * f[1]) / det, (mm[0] * f[1] - mm[1] * f[0]) / det];
    let pm = [15.0 * dot(v, e1) * e1[0] + 30.0 * dot(v, e2) * e2[0], 15.0 * dot(v, e1) * e1[1] + 30.0 * dot(v, e2) * e2[1]];
    // the Munk couple and the righting moment of the tilted base (cob_height 0.05 m)
    let couple = v[0] * pm[1] - v[1] * pm[0] - RHO * G * neutral_volume() * 0.05 * psi.sin();
    let want = [a[0], a[1], couple / (0.8 + 0.3)];
    let e = (0..3).map(|i| (acc[i] - want[i]).abs() / want[i].abs()).fold(0.0, f64::max);
    println!("base accelerations {acc:?}, closed form {want:?} (drag in the vehicle frame ({f1:.6}, {f2:.6}) N), worst rel err {e:.1e}");
    // (the velocities after 1e-6 s: the drag's change over that time is the error)
    assert!(e < 1e-5, "floating base drag: {e:e}");
}

/// The floating base's rotational drag: a constant moment (from the inert link, held by its
/// joint torque) spins the base, centre of buoyancy at the centre of mass (no righting
/// moment), up to the rate where `d w + d2 |w| w` balances it:
/// `w = (-d + sqrt(d^2 + 4 d2 M)) / (2 d2)`.
#[test]
fn floating_base_spins_up_to_the_rate_where_its_rotational_drag_balances_the_moment() {
    let mx = 0.8;
    let mut p = inert(BaseMode::Floating);
    p.floating.cob_height = 0.0;
    p.floating.volume = Some(neutral_volume());
    p.floating.drag_linear = [10.0, 10.0, 1.5];
    p.floating.drag_quadratic = [82.0, 82.0, 2.5];
    let mut plant = Plant::new(p).unwrap();
    plant.inputs_mut().wrench[0][0] = ExternalWrench { fy: 0.0, fz: 0.0, mx };
    plant.set_torques(0, &[mx]).unwrap();
    // -mx in the sense of the angles
    let m = -mx;
    let want = -(-1.5 + (1.5f64 * 1.5 + 4.0 * 2.5 * mx).sqrt()) / (2.0 * 2.5);
    let dt = 1e-3;
    for k in 0..8000 {
        plant.step(k as f64 * dt, dt).unwrap();
    }
    let w = plant.outputs().base_velocity[2];
    let e = (w / want - 1.0).abs();
    println!("moment {m} N m: steady rate {w:.12} rad/s, (-d + sqrt(d^2 + 4 d2 M)) / (2 d2) = {want:.12} rad/s, rel err {e:.1e}");
    assert!(e < 1e-9, "rotational drag: {e:e}");
}
