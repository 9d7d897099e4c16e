//! Controller-level tests: static holding, mode switch, singular configurations and bad
//! inputs, snapshot/restore, determinism.
#![allow(clippy::field_reassign_with_default, clippy::type_complexity, clippy::needless_range_loop)]
mod common;
use common::*;
use hydroarm_control::*;
use std::f64::consts::{FRAC_PI_2, PI};

fn arms() -> [TwoLink; 2] {
    [TwoLink::table2(-FRAC_PI_2), TwoLink::table2(FRAC_PI_2)]
}

fn ctrl(p: ControllerParams) -> Controller<TwoLink> {
    let a = arms();
    Controller::new(p, a[0].clone(), a[1].clone()).unwrap()
}

fn all_finite(o: &ArmOutputs) -> bool {
    let vecs = [
        &o.tau, &o.tau_ic, &o.tau_impedance, &o.tau_force_ff, &o.tau_joint_damping, &o.tau_gravity, &o.tau_pid,
        &o.tau_pid_force, &o.tau_pid_tangential, &o.tau_h, &o.tau_h_added_mass, &o.tau_h_coriolis, &o.tau_h_drag,
        &o.tau_h_friction, &o.tau_boundary,
    ];
    let scalars = [
        o.saturation_scale, o.ref_force_normal, o.err_normal, o.err_tangential, o.err_normal_velocity,
        o.err_tangential_velocity, o.err_force, o.surface_distance, o.tangential_position, o.pid_force_integrator,
        o.pid_tangential_integrator, o.boundary_distance, o.manipulability, o.pid_force.output, o.pid_tangential.output,
    ];
    let pts = [
        o.tip, o.tip_velocity, o.ref_position, o.ref_velocity, o.ref_acceleration, o.shaped_position,
        o.shaped_velocity, o.ref_force, o.compliance_offset, o.boundary_force,
    ];
    vecs.iter().all(|v| v.iter().all(|x| x.is_finite()))
        && scalars.iter().all(|x| x.is_finite())
        && pts.iter().all(|p| p.iter().all(|x| x.is_finite()))
}

/// Matched nominal arm, impedance gains zero, no approach: tau is exactly G(q) and the arm
/// (simulated with the closed-form dynamics) stays put.
#[test]
fn gravity_buoyancy_term_holds_a_matched_arm_exactly() {
    let mut p = ControllerParams::default();
    p.mode = Mode::Conventional;
    p.impedance.kp = Axes::new(0.0, 0.0);
    p.impedance.kv = Axes::new(0.0, 0.0);
    p.impedance.joint_damping = 0.0;
    p.reference[0].amplitude = 0.0;
    p.reference[1].amplitude = 0.0;
    // A negatively buoyant variant so that G is not ~0.
    let mut plant = arms();
    for a in plant.iter_mut() {
        a.m = [3.0, 2.5];
    }
    let mut c = Controller::new(p, plant[0].clone(), plant[1].clone()).unwrap();
    let world = World::floor(-5.0, 0.0); // out of reach
    for q0 in [initial_q(), ([0.3 + PI, 0.4], [-0.8, 1.1]), ([1.0, -2.0], [2.0, 0.5])] {
        c.reset();
        let log = simulate(&mut c, &plant, &world, q0, 1.0, true);
        let mut worst = 0.0f64;
        for (k, o) in log.out.iter().enumerate() {
            assert!(o.left.tau_gravity.iter().any(|g| g.abs() > 0.5), "G should be non-trivial");
            for i in 0..2 {
                let p0 = log.tip[i][0];
                let pk = log.tip[i][k];
                worst = worst.max((pk[0] - p0[0]).abs()).max((pk[1] - p0[1]).abs());
            }
            assert_eq!(o.left.tau, o.left.tau_gravity);
        }
        assert!(worst == 0.0, "tip drifted {worst} m");
        println!("static holding from {q0:?}: max tip drift over 1 s = {worst:.1e} m");
    }
}

/// A synthetic but varied input sequence (motion, forces with contact transitions).
fn recorded_inputs() -> Vec<(Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, f64, f64, f64, f64)> {
    let mut rec = vec![];
    let mut q = [initial_q().0.to_vec(), initial_q().1.to_vec()];
    let mut qd = [vec![0.1, -0.2], vec![-0.05, 0.3]];
    for k in 0..1500 {
        let t = k as f64 * 1e-3;
        for i in 0..2 {
            for j in 0..2 {
                q[i][j] += 1e-3 * qd[i][j];
                qd[i][j] = 0.3 * (3.0 * t + (i + j) as f64).sin();
            }
        }
        let fl = if t > 0.4 { 10.0 + 3.0 * (20.0 * t).sin() } else { 0.0 };
        let fr = if t > 0.6 && t < 1.0 || t > 1.1 { 8.0 + 4.0 * (15.0 * t).cos() } else { 0.0 };
        rec.push((q[0].clone(), qd[0].clone(), q[1].clone(), qd[1].clone(), fl, -0.3 * fl, fr, 0.3 * fr));
    }
    rec
}

fn replay(c: &mut Controller<TwoLink>, rec: &[(Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, f64, f64, f64, f64)]) -> Vec<Outputs> {
    rec.iter()
        .enumerate()
        .map(|(k, r)| {
            let inputs = Inputs {
                left: ArmInputs { q: &r.0, qd: &r.1, force_normal: r.4, force_tangential: r.5 },
                right: ArmInputs { q: &r.2, qd: &r.3, force_normal: r.6, force_tangential: r.7 },
                current: Some([0.1 * (k as f64 * 1e-3).sin(), 0.02]),
            };
            c.sample(k as f64 * 1e-3, 1e-3, &inputs)
        })
        .collect()
}

#[test]
fn mode_switch_changes_only_pid_and_tau_h() {
    let rec = recorded_inputs();
    let mut base = ControllerParams::default();
    base.surface = World::floor(-0.70, 0.1).surface;
    let conv = replay(&mut ctrl(ControllerParams { mode: Mode::Conventional, ..base.clone() }), &rec);
    let hyb_off =
        replay(&mut ctrl(ControllerParams { mode: Mode::Hybrid, hybrid: HybridParams::off(), ..base.clone() }), &rec);
    let hyb = replay(&mut ctrl(ControllerParams { mode: Mode::Hybrid, ..base.clone() }), &rec);
    let mut max_diff_hyb = 0.0f64;
    for k in 0..rec.len() {
        for (a, b, h) in [(&conv[k].left, &hyb_off[k].left, &hyb[k].left), (&conv[k].right, &hyb_off[k].right, &hyb[k].right)] {
            // Bit-identical with the hybrid additions off.
            assert_eq!(a.tau, b.tau, "sample {k}");
            assert_eq!(a.tau_ic, b.tau_ic);
            assert!(a.tau_pid.iter().chain(&a.tau_h).all(|x| *x == 0.0));
            // With them on, tau_IC is unchanged (same inputs) and the difference is PID + H
            // (+ the boundary filter, inactive here).
            assert_eq!(a.tau_ic, h.tau_ic);
            assert_eq!(a.ref_position, h.ref_position);
            assert_eq!(a.ref_force_normal, h.ref_force_normal);
            for j in 0..2 {
                let sum = h.tau_ic[j] + h.tau_pid[j] + h.tau_h[j] + h.tau_boundary[j];
                assert!((sum * h.saturation_scale - h.tau[j]).abs() < 1e-9);
                max_diff_hyb = max_diff_hyb.max((h.tau[j] - a.tau[j]).abs());
            }
            assert!(all_finite(a) && all_finite(h));
        }
    }
    assert!(max_diff_hyb > 0.1, "hybrid terms never acted ({max_diff_hyb})");
}

#[test]
fn no_nan_at_singular_and_degenerate_configurations() {
    let mut c = ctrl(ControllerParams::default());
    // Fully stretched (theta_2 = 0) in several directions, folded (theta_2 = pi), with
    // rates, forces, currents; plus N = 3 kinematics-only model.
    let cases: Vec<[f64; 2]> = vec![[0.0, 0.0], [PI, 0.0], [FRAC_PI_2, 0.0], [0.3, PI], [-PI, -PI]];
    for q in &cases {
        for qd in [[0.0, 0.0], [5.0, -7.0]] {
            for f in [0.0, 10.0, 1e4] {
                let inputs = Inputs {
                    left: ArmInputs { q, qd: &qd, force_normal: f, force_tangential: -0.3 * f },
                    right: ArmInputs { q, qd: &qd, force_normal: f, force_tangential: 0.3 * f },
                    current: Some([0.5, -0.1]),
                };
                for k in 0..50 {
                    let o = c.sample(k as f64 * 1e-3, 1e-3, &inputs);
                    assert!(all_finite(&o.left) && all_finite(&o.right), "{q:?} {qd:?} {f}");
                    assert!(o.left.tau.iter().all(|x| x.abs() <= 50.0 + 1e-9));
                }
            }
        }
    }
    // Coincident tips (both arms folded onto the same point) must not produce NaN either.
    let kin = |beta| KinOnly(PlanarChain { r: 0.0, beta, lengths: vec![0.3, 0.3, 0.2] });
    let mut c3 = Controller::new(ControllerParams::default(), kin(0.0), kin(0.0)).unwrap();
    let q = [0.0, 0.0, 0.0];
    let qd = [1.0, 2.0, 3.0];
    let inputs = Inputs {
        left: ArmInputs { q: &q, qd: &qd, force_normal: 5.0, force_tangential: 0.0 },
        right: ArmInputs { q: &q, qd: &qd, force_normal: 5.0, force_tangential: 0.0 },
        current: None,
    };
    for k in 0..20 {
        let o = c3.sample(k as f64 * 1e-3, 1e-3, &inputs);
        assert!(all_finite(&o.left) && all_finite(&o.right));
        assert_eq!(o.left.tau.len(), 3);
    }
}

#[test]
fn invalid_inputs_give_safe_finite_outputs_and_do_not_advance_state() {
    let mut c = ctrl(ControllerParams::default());
    let q = initial_q();
    let good = [0.0, 0.0];
    let nan = [f64::NAN, 0.0];
    let inf = [0.0, f64::INFINITY];
    let inputs = Inputs {
        left: ArmInputs { q: &q.0, qd: &good, force_normal: 0.0, force_tangential: 0.0 },
        right: ArmInputs { q: &q.1, qd: &good, force_normal: 0.0, force_tangential: 0.0 },
        current: None,
    };
    c.sample(0.0, 1e-3, &inputs);
    let before = c.snapshot();
    let a = arms();
    for (left, fault) in [
        (ArmInputs { q: &nan, qd: &good, force_normal: 0.0, force_tangential: 0.0 }, InputFault::NonFiniteAngle),
        (ArmInputs { q: &q.0, qd: &inf, force_normal: 0.0, force_tangential: 0.0 }, InputFault::NonFiniteRateOrForce),
        (ArmInputs { q: &q.0, qd: &good, force_normal: f64::NAN, force_tangential: 0.0 }, InputFault::NonFiniteRateOrForce),
        (ArmInputs { q: &q.0[..1], qd: &good, force_normal: 0.0, force_tangential: 0.0 }, InputFault::WrongLength),
    ] {
        let o = c.sample(1e-3, 1e-3, &Inputs { left, right: inputs.right, current: Some([f64::NAN, 0.0]) });
        assert_eq!(o.left.fault, Some(fault));
        assert!(o.current_fault);
        assert!(all_finite(&o.left) && all_finite(&o.right));
        assert_eq!(o.left.tau.len(), 2);
        if fault == InputFault::NonFiniteRateOrForce {
            assert_eq!(o.left.tau, a[0].gravity_buoyancy(&q.0));
        } else {
            assert_eq!(o.left.tau, vec![0.0, 0.0]);
        }
        // The fallback command is not saturated.
        assert_eq!(o.left.saturation_scale, 1.0);
        assert_eq!(c.snapshot().arms[0], before.arms[0], "faulty arm state must not advance");
    }
    // Bad parameters are rejected.
    let mut p = ControllerParams::default();
    p.hybrid.force_pid.tf = 0.0;
    assert!(Controller::new(p, a[0].clone(), a[1].clone()).is_err());
    let mut p = ControllerParams::default();
    p.impedance.kp.normal = f64::NAN;
    assert!(Controller::new(p, a[0].clone(), a[1].clone()).is_err());
    let mut p = ControllerParams::default();
    p.reference[1].contact_off_force = 2.0;
    assert!(Controller::new(p, a[0].clone(), a[1].clone()).is_err());
}

#[test]
fn snapshot_restore_and_clone_continue_bit_identically() {
    let rec = recorded_inputs();
    let mut p = ControllerParams::default();
    p.surface = World::floor(-0.70, 0.1).surface;
    // the recorded forces come with tips away from the floor: open the detection's distance gate
    p.reference.iter_mut().for_each(|r| r.contact_distance = 1.0);
    let mut a = ctrl(p.clone());
    let first = replay(&mut a, &rec[..700]);
    let snap = a.snapshot();
    let flat = snap.to_vec();
    assert_eq!(flat.len(), ControllerState::LEN);
    let back = ControllerState::from_vec(&flat).unwrap();
    assert_eq!(back, snap);
    assert!(snap.arms[0].pid_force.integrator != 0.0, "state should be non-trivial");
    let mut b = ctrl(p.clone());
    b.restore(&back);
    let mut cl = a.clone();
    let rest = &rec[700..];
    let run = |c: &mut Controller<TwoLink>| -> Vec<Outputs> {
        rest.iter()
            .enumerate()
            .map(|(k, r)| {
                let k = k + 700;
                let inputs = Inputs {
                    left: ArmInputs { q: &r.0, qd: &r.1, force_normal: r.4, force_tangential: r.5 },
                    right: ArmInputs { q: &r.2, qd: &r.3, force_normal: r.6, force_tangential: r.7 },
                    current: Some([0.1 * (k as f64 * 1e-3).sin(), 0.02]),
                };
                c.sample(k as f64 * 1e-3, 1e-3, &inputs)
            })
            .collect()
    };
    let (oa, ob, oc) = (run(&mut a), run(&mut b), run(&mut cl));
    assert_eq!(oa, ob);
    assert_eq!(oa, oc);
    // And the whole run equals an uninterrupted one (determinism).
    let full = replay(&mut ctrl(p), &rec);
    assert_eq!(&full[..700], &first[..]);
    assert_eq!(&full[700..], &oa[..]);
    assert!(ControllerState::from_vec(&flat[1..]).is_none());
    let mut bad = flat.clone();
    bad[0] = 7.0;
    assert!(ControllerState::from_vec(&bad).is_none());
}

#[test]
fn torque_saturation_preserves_direction() {
    let (s, k) = saturate(&[100.0, -20.0, 5.0], 50.0);
    assert_eq!(k, 0.5);
    assert_eq!(s, vec![50.0, -10.0, 2.5]);
    let (s, k) = saturate(&[1.0, -2.0], 50.0);
    assert_eq!((s, k), (vec![1.0, -2.0], 1.0));
    // DLS at a singular Jacobian is finite and small.
    let x = dls_solve(&[[0.0, 0.8], [0.0, 0.4]], [1.0, 0.0], 0.02);
    assert!(x.iter().all(|v| v.is_finite() && v.abs() < 1e-9));
    let x = dls_solve(&[[0.8, 0.0], [0.4, 0.0]], [1.0, 0.0], 0.02);
    assert!(x.iter().all(|v| v.is_finite()));
    // Manipulability: zero when stretched, L1 L2 |sin theta_2| for a two-link.
    let a = TwoLink::table2(0.0);
    assert!(manipulability(&a.jacobian(&[0.3, 0.0])) < 1e-7);
    assert!((manipulability(&a.jacobian(&[0.3, 1.0])) - 0.16 * 1f64.sin()).abs() < 1e-12);
}

#[test]
fn paper_preset_maps_eq_15_16_onto_the_task_axes() {
    // README: K_p = (15, 0), K_v = (200, 200), K_Fq = (0.02, 1), K_Ft = (0.01, 1); the rest default.
    let p = ControllerParams::paper();
    let i = &p.impedance;
    assert_eq!((i.kp.normal, i.kp.tangential), (15.0, 0.0));
    assert_eq!((i.kv.normal, i.kv.tangential), (200.0, 200.0));
    assert_eq!((i.k_fq.normal, i.k_fq.tangential), (0.02, 1.0));
    assert_eq!((i.k_ft.normal, i.k_ft.tangential), (0.01, 1.0));
    assert_eq!(ControllerParams { impedance: ImpedanceParams::default(), ..p }, ControllerParams::default());
}

/// `latch_approach` starts each arm's approach from the given posture, exactly as a first
/// sample with that posture would, so that a first sample with other angles (fmpy's SSP
/// runner feeds 0.0) no longer moves the approach start; a later latch changes nothing.
#[test]
fn latching_the_approach_from_the_posture_ignores_a_bad_first_sample() {
    let (ql, qr) = initial_q();
    let mk = |l: &'static [f64], r: &'static [f64]| Inputs {
        left: ArmInputs { q: l, qd: &[0.0, 0.0], force_normal: 0.0, force_tangential: 0.0 },
        right: ArmInputs { q: r, qd: &[0.0, 0.0], force_normal: 0.0, force_tangential: 0.0 },
        current: None,
    };
    let (l, r): (&'static [f64; 2], &'static [f64; 2]) = (Box::leak(Box::new(ql)), Box::leak(Box::new(qr)));
    let posture = mk(l, r);
    let straight = mk(&[0.0, 0.0], &[0.0, 0.0]);
    // Reference: the first sample sees the posture.
    let mut a = ctrl(ControllerParams::default());
    a.sample(0.0, 1e-3, &posture);
    // Latched from the posture, then a first sample with straight arms.
    let mut b = ctrl(ControllerParams::default());
    b.latch_approach(0.0, &posture);
    let latched = b.snapshot();
    b.latch_approach(0.0, &straight);
    assert_eq!(b.snapshot().to_vec(), latched.to_vec(), "a second latch changes nothing");
    b.sample(0.0, 1e-3, &straight);
    // Without the latch, the straight first sample starts the approach elsewhere.
    let mut c = ctrl(ControllerParams::default());
    c.sample(0.0, 1e-3, &straight);
    for i in 0..2 {
        let (ra, rb, rc) = (&a.snapshot().arms[i].reference, &b.snapshot().arms[i].reference, &c.snapshot().arms[i].reference);
        println!("arm {i}: xn0 / s0 posture {} / {}, latched {} / {}, straight {} / {}", ra.xn0, ra.s0, rb.xn0, rb.s0, rc.xn0, rc.s0);
        assert_eq!((rb.phase, rb.xn0.to_bits(), rb.s0.to_bits()), (ra.phase, ra.xn0.to_bits(), ra.s0.to_bits()));
        assert!((rc.xn0 - ra.xn0).abs() > 1e-3 || (rc.s0 - ra.s0).abs() > 1e-3, "the straight posture must start elsewhere");
    }
}
