//! The measured-rate low-pass (`ControllerParams::rate_filter_cutoff`) against the sampled
//! rate-feedback instability of a soft flexible link.
//!
//! With RFEM links the actuated joint turns only its hub (5e-3 kg m^2 plus the root half
//! element) on the first segment spring (`k = EI n / L` = 12 500 N m/rad at EI = 1000 N m^2);
//! over one 1 ms sample the rest of the link hardly moves, so the joint-rate feedback of the
//! impedance law (`J^T K_v J + b`, about 85 N m s/rad at the shoulder with K_v = 200 N s/m)
//! acts on the hub alone. A rate gain `D` held over `h` on an inertia `I` gives
//! `I (w_{k+1} - w_k) = -D h w_k`, the discrete pole `1 - D h / I`, here about -15: the hub
//! rate flips sign every sample and grows until the torque limit holds it (the 500 Hz limit
//! cycle of the flexible_soft scenario without the filter). The low-pass rolls the rate gain off above `f_c`, so the
//! hub, kicked, decays on its own spring and structural damping.
#![allow(clippy::field_reassign_with_default)]
use hydroarm_control::{ArmInputs, Controller, ControllerParams, Inputs, Mode};
use hydroarm_plant::{BeamParams, Plant, PlantParams};

const H: f64 = 1e-3;

/// The largest alternating (Nyquist-frequency) part of the left shoulder's hub rate in the
/// first and in the last `w` of `n` samples after a 0.2 rad/s kick, and the largest
/// shoulder torque.
fn kicked(cutoff: f64, n: usize, w: usize) -> (f64, f64, f64) {
    let mut p = PlantParams::default().calm();
    let mut beam = BeamParams::new(1000.0);
    beam.hub_inertia = 0.005;
    p.beams = vec![vec![Some(beam); 2]; 2];
    p.qd0[0][0] = 0.2;
    let mut plant = Plant::new(p).unwrap();
    let mut cp = ControllerParams::default();
    cp.mode = Mode::Conventional;
    cp.rate_filter_cutoff = cutoff;
    let mut c = Controller::with_plant_defaults(cp).unwrap();
    let mut qd = vec![];
    let mut tau_max = 0.0f64;
    for k in 0..n {
        let t = k as f64 * H;
        let y = plant.outputs().clone();
        qd.push(y.arms[0].qd[0]);
        let arm = |a: usize| ArmInputs { q: &y.arms[a].q, qd: &y.arms[a].qd, force_normal: y.arms[a].sensor_f_n, force_tangential: y.arms[a].sensor_f_t };
        let o = c.sample(t, H, &Inputs { left: arm(0), right: arm(1), current: None });
        tau_max = tau_max.max(o.left.tau[0].abs());
        plant.set_torques(0, &o.left.tau).unwrap();
        plant.set_torques(1, &o.right.tau).unwrap();
        plant.step(t, H).unwrap();
    }
    // second difference / 4: the amplitude of a sign-alternating component, blind to the
    // slow motion (a ramp or the approach)
    let alt = |r: std::ops::Range<usize>| r.map(|k| (qd[k] - 2.0 * qd[k - 1] + qd[k - 2]).abs() / 4.0).fold(0.0, f64::max);
    (alt(2..2 + w), alt(n - w..n), tau_max)
}

#[test]
fn the_rate_low_pass_lets_a_kicked_soft_link_hub_decay() {
    let (n, w) = (200, 20);
    let (a0, a1, tau) = kicked(20.0, n, w);
    let growth = (a1 / a0).powf(1.0 / (n - w) as f64);
    println!("f_c = 20 Hz: alternating hub rate {a0:.3e} -> {a1:.3e} rad/s over {} ms ({growth:.4} per sample), peak |tau| {tau:.2} N m", n - w);
    assert!(a1 < 1e-4, "the hub's sampled oscillation must decay with the 20 Hz rate filter (measured 1.1e-5 rad/s)");
    assert!(tau < 20.0, "the shoulder torque stays well inside the 50 N m limit: {tau}");
    let (b0, b1, tau_off) = kicked(0.0, n, w);
    println!("filter off: alternating hub rate {b0:.3e} -> {b1:.3e} rad/s, peak |tau| {tau_off:.2} N m");
    assert!(b1 > 0.2 && tau_off >= 49.9, "without the filter the hub oscillation grows to the torque limit and stays (measured 2.3 rad/s)");
}

#[test]
fn the_rate_low_pass_answers_a_rate_step_as_the_first_order_lag() {
    // tau_v = -b y reads the filtered rate: a unit step of every joint rate at sample 1
    // gives y_k = 1 - exp(-2 pi f_c k h) (the continuous lag's step response at the samples).
    let f_c = 20.0;
    let mut cp = ControllerParams::default();
    cp.mode = Mode::Conventional;
    cp.rate_filter_cutoff = f_c;
    let b = cp.impedance.joint_damping;
    let mut c = Controller::with_plant_defaults(cp).unwrap();
    let (ql, qr) = ([4.3, -1.2], [0.97, 1.2]);
    let mut worst = 0.0f64;
    for k in 0..50 {
        let w = if k == 0 { 0.0 } else { 1.0 };
        let qd = [w, w];
        let o = c.sample(
            k as f64 * H,
            H,
            &Inputs {
                left: ArmInputs { q: &ql, qd: &qd, force_normal: 0.0, force_tangential: 0.0 },
                right: ArmInputs { q: &qr, qd: &qd, force_normal: 0.0, force_tangential: 0.0 },
                current: None,
            },
        );
        let expected = 1.0 - (-2.0 * std::f64::consts::PI * f_c * k as f64 * H).exp();
        for tv in o.left.tau_joint_damping.iter().chain(&o.right.tau_joint_damping) {
            worst = worst.max((-tv / b - expected).abs());
        }
    }
    println!("filtered rate against 1 - exp(-2 pi f_c t): worst deviation {worst:.2e}");
    assert!(worst < 2e-15, "{worst}");
}
