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
//! * Passive foundation: linear springs about the rest pose, so a force step `F` on an undamped
//!   foundation gives `z = F / k_z (1 - cos(t sqrt(k_z / m)))` (heave stiffness and period) and
//!   a moment step `M` gives `psi = M / k_psi (1 - cos(t sqrt(k_psi / I)))`.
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

/// Heave and roll of the undamped passive foundation under a force step and a moment step
/// (applied on the inert link: a vertical force through its joint, and a moment held by its
/// joint torque, so both go into the base): `q(t) = Q / k (1 - cos(t sqrt(k / m)))`.
#[test]
fn foundation_heave_and_roll_follow_their_springs_and_periods() {
    let (fz, mx) = (-20.0, 1.5);
    let p = inert(BaseMode::PassiveFoundation);
    let [ky, kz, kpsi] = p.foundation.stiffness;
    let mut plant = Plant::new(p).unwrap();
    plant.inputs_mut().wrench[0][0] = ExternalWrench { fy: 0.0, fz, mx };
    // a moment about +X is -mx in the sense of the angles (from +Z towards +Y); the joint
    // torque holds the link against it, so the base takes it
    let m_psi = -mx;
    plant.set_torques(0, &[mx]).unwrap();
    let (wz, wpsi) = ((kz / (30.0 + LINK_MASS)).sqrt(), (kpsi / 0.8).sqrt());
    let dt = 1e-3;
    let (mut ez, mut epsi, mut ey) = (0.0f64, 0.0f64, 0.0f64);
    for k in 0..1000 {
        plant.step(k as f64 * dt, dt).unwrap();
        let t = (k + 1) as f64 * dt;
        let b = plant.outputs().base_pose;
        let (z, psi) = (fz / kz * (1.0 - (wz * t).cos()), m_psi / kpsi * (1.0 - (wpsi * t).cos()));
        ez = ez.max((b.z - z).abs() / (2.0 * fz.abs() / kz));
        epsi = epsi.max((b.psi - psi).abs() / (2.0 * mx / kpsi));
        ey = ey.max(b.y.abs());
        if k % 250 == 249 {
            println!("t {t:.2} s: z {:+.9e} m (F/k_z (1 - cos w t) = {z:+.9e}), psi {:+.9e} rad ({psi:+.9e}), y {:.1e} m", b.z, b.psi, b.y);
        }
    }
    println!(
        "measured: worst error over the amplitude z {ez:.1e}, psi {epsi:.1e}; heave k_z {kz} N/m period {:.6} s, roll k_psi {kpsi} N m/rad period {:.6} s; k_y {ky} N/m unloaded, |y| <= {ey:.1e} m",
        2.0 * PI / wz,
        2.0 * PI / wpsi
    );
    assert!(ez < 1e-7 && epsi < 1e-7, "heave {ez:e}, roll {epsi:e}");
    assert!(ey < 1e-12);
}
