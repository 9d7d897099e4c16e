//! Flexible links against Euler-Bernoulli beam theory: static tip deflection under a tip
//! load, first clamped-free natural frequency in vacuum and in water (added mass), their
//! convergence in the segment count, and the energy balance with the segment springs and
//! dampers in the account.
use hydroarm_plant::chain::{ArmModel, Fluid, LinkParams};
use hydroarm_plant::*;
use nalgebra::Vector2;
use std::f64::consts::PI;

const L: f64 = 0.4;
const MASS: f64 = 2.0;
/// A deliberately flexible beam: first clamped-free mode near 11 Hz in vacuum.
const EI: f64 = 50.0;
/// Root brake, N m s/rad: the actuated joint is clamped on the time scale of the bending
/// modes (the root turns by ~1e-5 rad under the test loads; the deflection is measured
/// from the root's tangent anyway). Its rate `c / I_root` (up to 3e11 1/s at n = 16) is
/// resolved by a few steps below 1e-12 s when a load first reaches the root, hence `h_min = 0`.
const BRAKE: f64 = 1e6;

/// One horizontal flexible link (+Y) on a fixed base at the origin, no gravity, its root
/// joint braked; a slender uniform beam (inertia m L^2 / 12, no rotary inertia, as in
/// Euler-Bernoulli theory); no drag or skin friction.
fn cantilever(n: usize, zeta: f64, water: bool) -> PlantParams {
    let mut p = PlantParams::default().calm();
    p.fluid = Fluid { g: 0.0, water, ..Fluid::default() };
    p.base_mode = BaseMode::Fixed;
    let link = LinkParams {
        inertia: MASS * L * L / 12.0,
        c_d: 0.0,
        c_f: 0.0,
        joint_viscous: BRAKE,
        joint_coulomb: 0.0,
        ..LinkParams::default()
    };
    p.arms = vec![ArmModel::uniform(0.0, PI / 2.0, 1, link)];
    p.q0 = vec![vec![0.0]];
    p.qd0 = vec![vec![0.0]];
    p.beams = vec![vec![Some(BeamParams { ei: EI, segments: n, damping_ratio: zeta, hub_inertia: 0.0 })]];
    p.rtol = 1e-8;
    p.stiff_rtol = 1e-8;
    p.atol = 1e-11;
    p.h_min = 0.0;
    p
}

/// Tip displacement normal to the root's tangent line (positive towards +Z for the
/// horizontal beam).
fn deflection(p: &Plant) -> f64 {
    let a = &p.outputs().arms[0];
    let phi = PI / 2.0 + a.q[0];
    let ax = Vector2::new(phi.sin(), phi.cos());
    let d = a.tip - ax * L;
    d.dot(&Vector2::new(-ax.y, ax.x))
}

/// Static tip deflection under the tip load of a frictionless horizontal surface 2 mm above
/// the unloaded tip (the load is the measured contact force): (deflection, load).
fn static_deflection(n: usize) -> (f64, f64) {
    let mut p = cantilever(n, 0.5, false);
    p.surface = Surface {
        enabled: true,
        tilt: 0.0,
        offset: 0.002,
        velocity_normal: 0.0,
        velocity_tangential: 0.0,
        friction: 0.0,
        ..Surface::default()
    };
    let mut plant = Plant::new(p).unwrap();
    let mut t = 0.0;
    for _ in 0..1500 {
        plant.step(t, 1e-3).unwrap();
        t += 1e-3;
    }
    let c = plant.outputs().arms[0].contact;
    // static but for the root's creep through the brake, P L / c rad/s
    assert!(c.in_contact && c.penetration_rate.abs() < 2.0 * c.f_n * L * L / BRAKE, "not static: {c:?}");
    (deflection(&plant), c.f_n)
}

#[test]
fn static_tip_deflection_matches_p_l3_over_3ei_and_converges_in_n() {
    let mut errors = vec![];
    for n in [1usize, 2, 4, 5, 8, 16] {
        let (w, f) = static_deflection(n);
        let theory = f * L.powi(3) / (3.0 * EI);
        let err = w / theory - 1.0;
        println!("n = {n:2}: tip load {f:.4} N, deflection {w:.6e} m, P L^3/(3 EI) = {theory:.6e} m, error {:+.3} % (RFEM midpoint rule: {:+.3} %)", 100.0 * err, -25.0 / (n * n) as f64);
        // the discretisation's own error, -1/(4 n^2) (module docs of `beam`)
        assert!((err + 0.25 / (n * n) as f64).abs() < 2e-4, "n = {n}: {err} vs RFEM {}", -0.25 / (n * n) as f64);
        errors.push((n, err));
    }
    let at = |n| errors.iter().find(|e| e.0 == n).unwrap().1;
    assert!(at(DEFAULT_SEGMENTS).abs() < 0.02, "default n = {DEFAULT_SEGMENTS}: {:.3} %", 100.0 * at(DEFAULT_SEGMENTS));
    for w in errors.windows(2) {
        assert!(w[1].1.abs() < w[0].1.abs(), "no convergence from n = {} to n = {}: {errors:?}", w[0].0, w[1].0);
    }
    assert!(at(16).abs() < 0.002, "n = 16: {:.3} %", 100.0 * at(16));
}

/// Frequency of the free bending vibration from a statically bent shape (the tip-load
/// shape, segment angles `theta_j = P (L - x_j) l / EI` with 1 mm tip deflection), Hz, from
/// the upward zero crossings of the tip deflection over `cycles` periods.
fn free_frequency(n: usize, water: bool, cycles: usize) -> f64 {
    let p = cantilever(n, 0.001, water);
    let mut plant = Plant::new(p).unwrap();
    let mut s = plant.save();
    let le = L / n as f64;
    let load = 1e-3 * 3.0 * EI / L.powi(3);
    // q layout: the root joint, then the n segment joints
    for j in 1..=n {
        let x = (j as f64 - 0.5) * le;
        s.x[j] = load * (L - x) * le / EI;
    }
    plant.restore(&s).unwrap();
    let h = 1e-4;
    let mut t = 0.0;
    let mut prev = deflection(&plant);
    let mut crossings = vec![];
    while crossings.len() <= cycles {
        plant.step(t, h).unwrap();
        t += h;
        let cur = deflection(&plant);
        if prev < 0.0 && cur >= 0.0 {
            crossings.push(t - h * cur / (cur - prev));
        }
        prev = cur;
        assert!(t < 20.0, "no oscillation");
    }
    cycles as f64 / (crossings[cycles] - crossings[0])
}

#[test]
fn first_clamped_free_frequency_matches_euler_bernoulli_and_converges_in_n() {
    let mu = MASS / L;
    let theory = clamped_free_frequency(EI, mu, L);
    let mut errors = vec![];
    for n in [1usize, 2, 4, 5, 8, 16] {
        let f = free_frequency(n, false, 6);
        let err = f / theory - 1.0;
        println!("n = {n:2}: f1 = {f:.4} Hz, 1.875^2 sqrt(EI/(mu L^4))/(2 pi) = {theory:.4} Hz, error {:+.3} %", 100.0 * err);
        errors.push((n, err));
    }
    let at = |n| errors.iter().find(|e| e.0 == n).unwrap().1;
    assert!(at(DEFAULT_SEGMENTS).abs() < 0.02, "default n: {:.3} %", 100.0 * at(DEFAULT_SEGMENTS));
    for w in errors.windows(2) {
        assert!(w[1].1.abs() < w[0].1.abs(), "no convergence from n = {} to n = {}: {errors:?}", w[0].0, w[1].0);
    }
    assert!(at(16).abs() < 0.003, "n = 16: {:.3} %", 100.0 * at(16));
}

/// In water the beam carries the strip added mass `mu_a = C_a rho pi D^2 / 4` per length
/// (no drag here), so `f_water / f_vacuum = sqrt(mu / (mu + mu_a))`.
#[test]
fn in_water_the_frequency_drops_by_the_added_mass() {
    let link = LinkParams::default();
    let mu = MASS / L;
    let mu_a = link.c_a * 1025.0 * link.area();
    let n = DEFAULT_SEGMENTS;
    let f_vac = free_frequency(n, false, 6);
    let f_wat = free_frequency(n, true, 6);
    let ratio = f_wat / f_vac;
    let theory = (mu / (mu + mu_a)).sqrt();
    let f_theory = clamped_free_frequency(EI, mu + mu_a, L);
    println!(
        "mu = {mu:.3} kg/m, mu_a = {mu_a:.3} kg/m: f vacuum {f_vac:.4} Hz, water {f_wat:.4} Hz (theory {f_theory:.4} Hz, error {:+.3} %), ratio {ratio:.5} vs sqrt(mu/(mu+mu_a)) = {theory:.5} ({:+.4} %)",
        100.0 * (f_wat / f_theory - 1.0),
        100.0 * (ratio / theory - 1.0)
    );
    assert!((ratio / theory - 1.0).abs() < 5e-4, "ratio {ratio} vs {theory}");
    assert!((f_wat / f_theory - 1.0).abs() < 0.02);
}

/// The Table 2 plant (passive foundation, contact, gust, drag, buoyancy) with both links of
/// both arms flexible and joint torques driving them: the stored energy (with the segment
/// springs) changes by the work done (with the segment dampers').
#[test]
fn energy_balance_closes_with_segment_springs_and_dampers() {
    let mut p = PlantParams::default();
    p.gust.onset = 0.3;
    p.gust.ramp = 0.2;
    let beam = BeamParams { ei: 200.0, segments: 4, damping_ratio: 0.05, hub_inertia: DEFAULT_HUB_INERTIA };
    p.beams = vec![vec![Some(beam); 2]; 2];
    p.stiff_rtol = 1e-8;
    p.atol = 1e-12;
    let mut plant = Plant::new(p).unwrap();
    let mut t: f64 = 0.0;
    let (mut e_spring_max, mut worst) = (0.0f64, 0.0f64);
    for k in 0..1500 {
        let s = (t * 7.0).sin();
        plant.set_torques(0, &[3.0 * s, 1.0 + s]).unwrap();
        plant.set_torques(1, &[-3.0 * s, -1.0 - s]).unwrap();
        plant.step(t, 1e-3).unwrap();
        t += 1e-3;
        let e = plant.outputs().energy;
        e_spring_max = e_spring_max.max(e.spring_segments);
        worst = worst.max(e.residual.abs());
        if k == 1499 {
            println!(
                "t = {t:.2} s: kinetic {:.4} J, segment springs {:.3e} J (max {e_spring_max:.3e}), segment damper work {:.4e} J, actuators {:.4} J, drag {:.4} J, residual {:.3e} J (worst {worst:.3e})",
                e.kinetic, e.spring_segments, e.work_segment_damping, e.works[Work::Actuators as usize], e.works[Work::HydroDrag as usize], e.residual
            );
            assert!(e.work_segment_damping < 0.0);
            assert!(plant.outputs().arms.iter().all(|a| a.contact.in_contact || a.segment_angles.len() == 2 * 4));
            // both terms matter: each is far above the residual
            assert!(e_spring_max > 1e3 * worst && -e.work_segment_damping > 1e3 * worst);
        }
    }
    assert!(worst < 3e-7, "energy residual {worst:e} J");
}

/// Rigid links stay the default: an explicit `beams` of `None`s builds the same plant
/// (same state size, same integrator, same outputs bit for bit) as no `beams` at all.
#[test]
fn rigid_links_are_unchanged_by_an_all_rigid_beam_list() {
    let base = PlantParams::default();
    let with = PlantParams { beams: vec![vec![None, None], vec![None, None]], ..base.clone() };
    let (mut a, mut b) = (Plant::new(base).unwrap(), Plant::new(with).unwrap());
    let mut t = 0.0;
    for _ in 0..300 {
        a.set_torques(0, &[1.0, 0.5]).unwrap();
        b.set_torques(0, &[1.0, 0.5]).unwrap();
        a.step(t, 1e-3).unwrap();
        b.step(t, 1e-3).unwrap();
        t += 1e-3;
    }
    assert_eq!(a.state().len(), b.state().len());
    assert!(a.state().iter().zip(b.state()).all(|(x, y)| x.to_bits() == y.to_bits()));
    assert!(a.outputs().arms.iter().all(|o| o.segment_angles.is_empty()));
}

/// The horizontal cantilever under its own net weight per length `w = (mu - rho A) g`,
/// its root held (a 1e6 kg m^2 hub: the weight's moment turns it at 4e-6 rad/s^2), at t = 0: (tip deflection, largest passive segment
/// acceleration from the angle change over the first 1e-5 s, w).
fn self_weight_start(n: usize, water: bool, static_start: bool) -> (f64, f64, f64) {
    let mut p = cantilever(n, 0.02, water);
    p.fluid.g = 9.81;
    p.beams[0][0] = Some(BeamParams { ei: EI, segments: n, damping_ratio: 0.02, hub_inertia: 1e6 });
    p.static_start = static_start;
    let link = p.arms[0].links[0];
    let w = (link.mass / L - if water { p.fluid.rho * PI * link.diameter * link.diameter / 4.0 } else { 0.0 }) * p.fluid.g;
    let mut plant = Plant::new(p).unwrap();
    let d = deflection(&plant);
    let th0 = plant.outputs().arms[0].segment_angles.clone();
    let h = 1e-5;
    plant.step(0.0, h).unwrap();
    let th1 = &plant.outputs().arms[0].segment_angles;
    let acc = th0.iter().zip(th1).map(|(a, b)| 2.0 * (b - a).abs() / (h * h)).fold(0.0, f64::max);
    (d, acc, w)
}

#[test]
fn beams_start_at_their_static_sag_under_the_net_weight() {
    // RFEM: the spring at x_j carries w (L - x_j)^2 / 2, so the tip sags by
    // sum_j w (L - x_j)^3 l / (2 EI) = w L^4 / (8 EI) (1 - 1 / (2 n^2)) (midpoint rule of the
    // Euler-Bernoulli integral): -2 % at n = 5.
    for water in [false, true] {
        let n = 5;
        let (d, acc, w) = self_weight_start(n, water, true);
        let theory = -w * L.powi(4) / (8.0 * EI);
        let rfem = theory * (1.0 - 1.0 / (2.0 * (n * n) as f64));
        let (d_straight, acc_straight, _) = self_weight_start(n, water, false);
        println!(
            "water {water}: w = {w:.4} N/m, tip sag {d:.6e} m against w L^4/(8 EI) = {theory:.6e} ({:+.3} %) and the RFEM's {rfem:.6e} ({:+.2e}); passive accelerations at t = 0: {acc:.2e} rad/s^2 (straight start: {acc_straight:.2e}, sag {d_straight:.1e})",
            100.0 * (d / theory - 1.0),
            d / rfem - 1.0
        );
        assert!((d / rfem - 1.0).abs() < 2e-4, "sag against the RFEM closed form");
        assert!((d / theory - 1.0).abs() < 0.025, "sag against Euler-Bernoulli within the n = 5 discretisation");
        assert!(acc < 3e-7 * acc_straight, "the passive joints start at rest in equilibrium");
        assert!(d_straight == 0.0);
    }
}

/// The static start judged joint by joint: the Table 2 plant (calm, fixed base) with the left
/// arm's first link 1e9 times stiffer than its second (EI 1e11 against 100 N m^2). Each segment
/// spring of the soft link carries the moment of the net weight of the beam beyond it: the
/// net vertical load per length `f_z = (rho A - mu) g` (buoyant: up) on the part from the spring
/// at `x_j` to the tip, whose lever arm is `(s - x_j) sin phi` (phi the link's absolute angle
/// from +Z towards +Y), gives the moment (phi sense) `-f_z sin phi (L - x_j)^2 / 2` and the
/// segment angle `theta_j = -f_z sin phi (L - x_j)^2 l / (2 EI)` (`k = EI / l`); the tip then
/// sags by `sum_j theta_j (L - x_j) = -f_z sin phi L^4 / (8 EI) (1 - 1 / (2 n^2))` normal to the
/// root tangent (RFEM's midpoint rule of Euler-Bernoulli's `w L^4 / (8 EI)`). A convergence
/// test against the plant's stiffest spring passed this beam straight.
#[test]
fn a_soft_beam_starts_at_its_sag_beside_a_link_1e9_times_stiffer() {
    let n = 5;
    let (ei_stiff, ei_soft) = (1e11, 100.0);
    let mut p = PlantParams::default().calm();
    p.base_mode = BaseMode::Fixed;
    p.fluid = Fluid { rho: 1025.0, g: 9.81, water: true, quadrature_points: 8 };
    let link = LinkParams { length: 0.4, diameter: 0.08, mass: 2.0, com: 0.2, cob: 0.2, ..LinkParams::default() };
    p.arms[0].links = vec![link; 2];
    // 1e6 kg m^2 hubs hold both actuated joints still on the test's time scale (as in
    // `self_weight_start`); they carry no load, so they do not change the equilibrium
    let beam = |ei| Some(BeamParams { ei, segments: n, damping_ratio: 0.02, hub_inertia: 1e6 });
    p.beams = vec![vec![beam(ei_stiff), beam(ei_soft)]];
    p.h_min = 0.0;
    // the stiff link hangs down from the left shoulder (phi = pi), the soft one points
    // horizontally inwards (phi = pi/2): its whole net weight loads it transversally, so the
    // lever arms change only to second order in the bending (at 34 deg from the horizontal,
    // `cot phi` times the ~1e-4 rad turn of the outer segments would be a 1e-4 first-order
    // change of the lever arms)
    assert_eq!(p.arms[0].beta, -PI / 2.0);
    p.q0[0] = vec![-PI / 2.0, -PI / 2.0];
    let (beta, q0) = (p.arms[0].beta, p.q0[0].clone());
    let plant = Plant::new(p.clone()).unwrap();
    let th = plant.outputs().arms[0].segment_angles.clone();
    assert_eq!(th.len(), 2 * n);
    // the soft link's root tangent: the shoulder's angle, both actuated joints and the stiff link's bending
    let phi = beta + q0[0] + q0[1] + th[..n].iter().sum::<f64>();
    let f_z = (1025.0 * PI * 0.08 * 0.08 / 4.0 - 2.0 / 0.4) * 9.81;
    let le = 0.4 / n as f64;
    let mut worst = 0.0f64;
    for j in 0..n {
        let arm = 0.4 - (j as f64 + 0.5) * le;
        let want = -f_z * phi.sin() * arm * arm * le / (2.0 * ei_soft);
        let got = th[n + j];
        println!("soft segment {}: theta {got:.6e} rad, closed form {want:.6e} rad, rel err {:.1e}", j + 1, got / want - 1.0);
        worst = worst.max((got / want - 1.0).abs());
    }
    let sag: f64 = (0..n).map(|j| th[n + j] * (0.4 - (j as f64 + 0.5) * le)).sum();
    let sag_rfem = -f_z * phi.sin() * 0.4f64.powi(4) / (8.0 * ei_soft) * (1.0 - 1.0 / (2.0 * (n * n) as f64));
    let sag_eb = -f_z * phi.sin() * 0.4f64.powi(4) / (8.0 * ei_soft);
    println!(
        "phi {phi:.6} rad, f_z {f_z:.5} N/m: tip sag {sag:.6e} m, RFEM {sag_rfem:.6e} m, Euler-Bernoulli {sag_eb:.6e} m; stiff link's angles up to {:.1e} rad; worst rel err {worst:.1e}",
        th[..n].iter().fold(0.0f64, |m, x| m.max(x.abs()))
    );
    // second order in the bending: theta ~ 1e-4 rad gives ~1e-8
    assert!(worst < 1e-7, "the soft link's segment angles against the closed form: worst relative error {worst:.1e}");
    assert!((sag / sag_rfem - 1.0).abs() < 1e-7);
    // in equilibrium: the segment joints hardly move over the first 1e-5 s, unlike a straight start
    let accel = |p: PlantParams| {
        let mut plant = Plant::new(p).unwrap();
        let t0 = plant.outputs().arms[0].segment_angles.clone();
        plant.step(0.0, 1e-5).unwrap();
        let t1 = &plant.outputs().arms[0].segment_angles;
        t0[n..].iter().zip(&t1[n..]).map(|(a, b)| 2.0 * (b - a).abs() / 1e-10).fold(0.0, f64::max)
    };
    let (acc, acc_straight) = (accel(p.clone()), accel(PlantParams { static_start: false, ..p }));
    println!("soft segments' largest acceleration at t = 0: {acc:.3e} rad/s^2 (straight start: {acc_straight:.3e})");
    assert!(acc < 5e-7 * acc_straight, "the soft link does not start at rest: {acc:e} against {acc_straight:e} rad/s^2");
}

/// The Kelvin-Voigt segment dampers `c = beta k`, `beta = 2 zeta / omega_1` (omega_1 the
/// Euler-Bernoulli first clamped-free frequency in vacuum), are stiffness-proportional, so the
/// RFEM's first mode has the damping ratio `zeta_1 = beta omega_1' / 2` with `omega_1'` its own
/// undamped frequency: `zeta (omega_1' / omega_1)`. Free decay in vacuum from the tip-load
/// shape: the logarithmic decrement of the tip's peaks (after the first two periods, when the
/// far more damped higher modes are gone) gives `zeta_1 = delta / sqrt(4 pi^2 + delta^2)`, and
/// their spacing the damped frequency `omega_1' sqrt(1 - zeta_1^2)`.
#[test]
fn the_damping_ratio_is_the_first_modes_logarithmic_decrement() {
    let (n, zeta) = (DEFAULT_SEGMENTS, 0.02);
    let p = cantilever(n, zeta, false);
    let mut plant = Plant::new(p).unwrap();
    let mut s = plant.save();
    let le = L / n as f64;
    let load = 1e-3 * 3.0 * EI / L.powi(3);
    for j in 1..=n {
        let x = (j as f64 - 0.5) * le;
        s.x[j] = load * (L - x) * le / EI;
    }
    plant.restore(&s).unwrap();
    let h = 1e-4;
    let (mut t, mut d) = (0.0, [0.0; 3]);
    d[2] = deflection(&plant);
    let mut peaks: Vec<(f64, f64)> = vec![];
    while peaks.len() < 9 {
        plant.step(t, h).unwrap();
        t += h;
        d = [d[1], d[2], deflection(&plant)];
        if t > 2.0 * h && d[1] > d[0] && d[1] >= d[2] && d[1] > 0.0 {
            // parabola through the three samples
            let den = d[0] - 2.0 * d[1] + d[2];
            let off = 0.5 * (d[0] - d[2]) / den;
            peaks.push((t - h + off * h, d[1] - 0.25 * (d[0] - d[2]) * off));
        }
        assert!(t < 5.0, "no oscillation");
    }
    let (k0, k1) = (2, 8);
    let delta = (peaks[k0].1 / peaks[k1].1).ln() / (k1 - k0) as f64;
    let measured = delta / (4.0 * PI * PI + delta * delta).sqrt();
    let wd = 2.0 * PI * (k1 - k0) as f64 / (peaks[k1].0 - peaks[k0].0);
    let w_eb = 2.0 * PI * clamped_free_frequency(EI, MASS / L, L);
    // zeta_1 = zeta omega_1' / omega_1 with omega_1' = omega_d / sqrt(1 - zeta_1^2) (fixed point)
    let mut want = zeta;
    for _ in 0..20 {
        want = zeta * wd / (1.0 - want * want).sqrt() / w_eb;
    }
    let e = measured / want - 1.0;
    println!(
        "peaks {:?}: decrement {delta:.6}, zeta_1 {measured:.6} against zeta omega_1'/omega_1 = {want:.6} (zeta {zeta}, f_d {:.4} Hz, f_1 EB {:.4} Hz), rel err {e:.1e}",
        peaks.iter().map(|p| format!("{:.4e}", p.1)).collect::<Vec<_>>(),
        wd / (2.0 * PI),
        w_eb / (2.0 * PI)
    );
    assert!(e.abs() < 1e-3, "first-mode damping ratio {measured} against {want}");
}
