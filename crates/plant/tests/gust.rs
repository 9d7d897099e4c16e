//! Gust inertia: the Froude-Krylov and added-mass load of the accelerating flow
//! `(1 + C_a) rho A du/dt` per metre (normal part for the added mass) delivers the impulse
//! `(1 + C_a) rho A du_n` whatever the ramp, so a short ramp must converge to it, a step
//! (ramp 0) is refused, and a change of the gust during the run is blended, not a jump.
//!
//! Reference (closed form): a neutrally buoyant link hanging from a fixed joint, at rest, hit
//! by a horizontal flow change `U` over a ramp `tau -> 0`. The bounded loads (drag, Munk,
//! joint friction) contribute O(tau); the impulsive one is the flow-acceleration load, whose
//! moment about the joint is `int_0^L s (1 + C_a) rho A (dU . n) ds = (1 + C_a) rho A U_n L^2/2`,
//! so the joint rate jumps by `(1 + C_a) rho A U_n L^2 / 2 / (I_G + m l_c^2 + C_a rho A L^3/3)`.
use hydroarm_plant::{ArmModel, BaseMode, Gust, GustSchedule, LinkParams, Plant, PlantError, PlantParams, MIN_GUST_RAMP};
use std::f64::consts::PI;

fn hanging_link(gust: Gust) -> Result<Plant, PlantError> {
    let mut p = PlantParams::with_links(1).calm();
    let mut link = LinkParams::default();
    link.mass = p.fluid.rho * link.volume();
    link.joint_viscous = 0.0;
    link.joint_coulomb = 0.0;
    p.arms = vec![ArmModel { r: 0.0, beta: 0.0, links: vec![link] }];
    p.q0 = vec![vec![PI]];
    p.qd0 = vec![vec![0.0]];
    p.base_mode = BaseMode::Fixed;
    p.gust = gust;
    Plant::new(p)
}

/// The closed-form jump of the joint rate for a flow change `u` (m/s, along +Y) at link
/// angle `phi`.
fn rate_jump(u: f64, phi: f64) -> f64 {
    let p = PlantParams::with_links(1);
    let l = LinkParams::default();
    let rho = p.fluid.rho;
    let mass = rho * l.volume();
    // normal n = (cos phi, -sin phi); hanging (phi = pi): (-1, 0)
    let un = u * phi.cos();
    let impulse = (1.0 + l.c_a) * rho * l.area() * un * l.length * l.length / 2.0;
    let inertia = l.inertia + mass * l.com * l.com + l.c_a * rho * l.area() * l.length.powi(3) / 3.0;
    impulse / inertia
}

const ONSET: f64 = 0.01;

fn rate_after_ramp(tau: f64) -> f64 {
    let g = Gust { onset: ONSET, duration: 1.0, speed: 0.5, direction: 0.0, ramp: tau };
    let mut plant = hanging_link(g).unwrap();
    plant.step(0.0, ONSET).unwrap();
    plant.step(ONSET, tau).unwrap();
    plant.outputs().arms[0].qd[0]
}

#[test]
fn a_short_ramp_delivers_the_flow_impulse_and_converges_to_it() {
    let jump = rate_jump(0.5, PI);
    let mut errs = vec![];
    for tau in [8e-3, 4e-3, 2e-3, 1e-3] {
        let w = rate_after_ramp(tau);
        let e = (w - jump) / jump;
        println!("ramp {:.0} ms: joint rate {w:.6} rad/s, impulse limit {jump:.6} rad/s, relative difference {e:.3e}", tau * 1e3);
        errs.push(e.abs());
    }
    for k in 1..errs.len() {
        let r = errs[k - 1] / errs[k];
        println!("error ratio on halving the ramp: {r:.3}");
        assert!((1.6..2.2).contains(&r), "first-order convergence to the impulse expected, ratio {r:.3} ({errs:?})");
    }
    assert!(errs[3] < 1e-4, "ramp 1 ms: relative difference {:.3e} from the impulse limit (expected < 1e-4)", errs[3]);
}

#[test]
fn a_step_gust_is_refused_with_a_message() {
    for ramp in [0.0, 0.5 * MIN_GUST_RAMP, -1.0] {
        let g = Gust { ramp, ..Gust::default() };
        match hanging_link(g) {
            Err(PlantError::InvalidParameter(m)) => {
                println!("ramp {ramp}: {m}");
                assert!(m.contains("gust ramp") && m.contains("minimum"), "message: {m}");
            }
            other => panic!("ramp {ramp} accepted: {:?}", other.map(|_| ())),
        }
    }
    assert!(hanging_link(Gust { ramp: f64::NAN, ..Gust::default() }).is_err());
    let mut plant = hanging_link(Gust::default()).unwrap();
    assert!(plant.set_gust(Gust { ramp: 0.0, ..Gust::default() }).is_err());
    assert_eq!(*plant.params(), *hanging_link(Gust::default()).unwrap().params(), "a refused change changes nothing");
}

/// A change of the gust speed in the middle of the gust is blended over the ramp and
/// delivers the impulse of the velocity change, like an onset does.
#[test]
fn a_change_of_the_gust_during_the_run_is_blended_and_delivers_its_impulse() {
    let tau = 1e-3;
    let g = Gust { onset: 0.0, duration: 10.0, speed: 0.5, direction: 0.0, ramp: 0.2 };
    let mut plant = hanging_link(g).unwrap();
    let t_change = 0.5;
    let n = 500;
    for k in 0..n {
        plant.step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    let before = plant.outputs().arms[0].qd[0];
    let phi = plant.outputs().arms[0].q[0];
    plant.set_gust(Gust { speed: 1.0, ramp: tau, ..g }).unwrap();
    plant.step(t_change, tau).unwrap();
    let after = plant.outputs().arms[0].qd[0];
    let jump = rate_jump(0.5, phi);
    let e = ((after - before) - jump) / jump;
    println!("speed 0.5 -> 1.0 m/s at t = {t_change} s over {tau} s, link angle {phi:.4} rad: joint rate {before:.6} -> {after:.6} rad/s, jump {:.6} vs impulse {jump:.6} rad/s (relative {e:.3e})", after - before);
    // the drag of the 0.5 m/s gust and the motion it caused add O(tau) terms, larger than at rest
    assert!(e.abs() < 1e-2, "a tunable change must carry the impulse of the flow change: relative difference {e:.3e}");
}

/// A 1 ms ramp inside a 20 ms communication step is resolved like one on the step grid (the
/// step integrates up to each kink of the gust).
#[test]
fn a_ramp_inside_a_long_step_is_resolved() {
    let g = Gust { onset: 0.0123, duration: 1.0, speed: 0.5, direction: 0.0, ramp: 1e-3 };
    let mut coarse = hanging_link(g).unwrap();
    coarse.step(0.0, 0.02).unwrap();
    let mut fine = hanging_link(g).unwrap();
    for (t, h) in [(0.0, 0.0123), (0.0123, 1e-3), (0.0133, 0.0067)] {
        fine.step(t, h).unwrap();
    }
    let (c, f) = (coarse.outputs().arms[0].qd[0], fine.outputs().arms[0].qd[0]);
    println!("joint rate at 20 ms: one 20 ms step {c:.12} rad/s, steps on the ramp's ends {f:.12} rad/s, relative difference {:.2e}", (c - f).abs() / f.abs());
    // the same integration intervals: equal to rounding (without the split: 1.4e-6 relative)
    assert!((c - f).abs() <= 1e-12 * f.abs(), "one step {c} vs steps on the ramp {f}");
}

fn kinematics_bits(s: &GustSchedule, t: f64) -> [u64; 4] {
    let (u, a) = s.kinematics(t);
    [u.x.to_bits(), u.y.to_bits(), a.x.to_bits(), a.y.to_bits()]
}

/// Where `GustSchedule::constant_span` gives an interval, the schedule's kinematics take one
/// value on it bit for bit (the plant uses that value for every evaluation inside it): at
/// every point of a grid across the gust, at its kinks and at the floats beside them, for a
/// gust with a hold, one whose ramps are clamped (no hold), one blowing down and back (its
/// zero acceleration components are signed), none, and a schedule with a change (no span).
#[test]
fn the_gust_takes_one_value_bit_for_bit_on_each_constant_span() {
    let gusts = [
        Gust { onset: 0.3, duration: 1.0, speed: 0.5, direction: 0.0, ramp: 0.2 },
        Gust { onset: 0.3, duration: 0.6, speed: 0.5, direction: 0.0, ramp: 1.0 },
        Gust { onset: 0.1, duration: 0.9, speed: 0.7, direction: -2.5, ramp: 0.15 },
        Gust { speed: 0.0, ..Gust::default() },
    ];
    for g in gusts {
        let s = GustSchedule::new(g);
        let (t0, t3) = (g.onset, g.onset + g.duration);
        let tr = g.ramp.min(0.5 * g.duration);
        let mut grid: Vec<f64> = (0..=800).map(|k| t0 - 0.5 + k as f64 * (g.duration + 1.0) / 800.0).collect();
        for kink in [t0, t0 + tr, t3 - tr, t3] {
            grid.extend([kink.next_down(), kink, kink.next_up()]);
        }
        let (mut inside, mut outside) = (0usize, 0usize);
        for &t in &grid {
            let Some((lo, hi)) = s.constant_span(t) else {
                outside += 1;
                // only a ramp has no span
                assert!(t > t0 && t < t3 && (t < t0 + tr || t > t3 - tr), "{g:?}: no span at t = {t}");
                continue;
            };
            assert!(lo <= t && t <= hi, "{g:?}: span [{lo}, {hi}] misses t = {t}");
            let v = kinematics_bits(&s, t);
            for &r in grid.iter().filter(|&&r| lo <= r && r <= hi) {
                assert_eq!(kinematics_bits(&s, r), v, "{g:?}: kinematics at {r} differ from those at {t} in span [{lo}, {hi}]");
                inside += 1;
            }
        }
        println!("{g:?}: {inside} pairs compared inside spans, {} of {} points in a ramp", outside, grid.len());
        assert!(inside > grid.len());
        assert_eq!(outside == 0, g.speed == 0.0, "{g:?}: ramp points {outside}");
    }
    let mut s = GustSchedule::new(Gust::default());
    s.change(1.0, Gust { speed: 0.2, ..Gust::default() }).unwrap();
    assert_eq!(s.constant_span(0.0), None, "a schedule with changes has no constant span");
}
