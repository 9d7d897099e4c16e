use hydroarm_ode::*;

struct Decay {
    lambda: f64,
    evals: u64,
}
impl OdeSystem for Decay {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&mut self, _t: f64, x: &[f64], d: &mut [f64]) -> Result<(), RhsError> {
        self.evals += 1;
        d[0] = -self.lambda * x[0];
        Ok(())
    }
}

struct Osc {
    w: f64,
}
impl OdeSystem for Osc {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&mut self, _t: f64, x: &[f64], d: &mut [f64]) -> Result<(), RhsError> {
        d[0] = x[1];
        d[1] = -self.w * self.w * x[0];
        Ok(())
    }
}

fn tol(rtol: f64, atol: f64) -> Tolerances {
    Tolerances { rtol, atol, ..Tolerances::default() }
}

#[test]
fn exponential_decay_error_tracks_tolerance() {
    let mut prev = f64::INFINITY;
    for &rt in &[1e-4, 1e-6, 1e-8, 1e-10] {
        let mut sys = Decay { lambda: 2.0, evals: 0 };
        let mut ig = Dopri5::new(1, tol(rt, rt * 1e-3));
        let mut x = [1.0];
        let st = ig.integrate(&mut sys, 0.0, 3.0, &mut x).unwrap();
        let exact = (-6.0f64).exp();
        let rel = ((x[0] - exact) / exact).abs();
        println!("rtol {rt:e}: rel err {rel:e}, accepted {} rejected {}", st.accepted, st.rejected);
        // global error about the local tolerance (1.0-1.35 rtol measured, 3 s, lambda 2)
        assert!(rel < 5.0 * rt, "rel err {rel} vs rtol {rt}");
        assert!(rel < prev, "error must decrease with tolerance");
        prev = rel;
    }
}

#[test]
fn harmonic_oscillator_closed_form() {
    let w = 2.0 * std::f64::consts::PI;
    for &rt in &[1e-6, 1e-9] {
        let mut sys = Osc { w };
        let mut ig = Dopri5::new(2, tol(rt, rt));
        let mut x = [1.0, 0.0];
        let t1 = 10.3;
        // many calls, as in co-simulation
        let n = 103;
        for i in 0..n {
            let a = t1 * i as f64 / n as f64;
            let b = t1 * (i + 1) as f64 / n as f64;
            ig.integrate(&mut sys, a, b, &mut x).unwrap();
        }
        let e0 = (x[0] - (w * t1).cos()).abs();
        let e1 = (x[1] + w * (w * t1).sin()).abs() / w;
        println!("rtol {rt:e}: err {e0:e} {e1:e}");
        // 9.2 and 11.2 rtol measured after 10 periods in 103 calls
        assert!(e0 < 50.0 * rt && e1 < 50.0 * rt, "{e0:e} {e1:e}");
    }
}

#[test]
fn convergence_order_is_five() {
    // With a fixed step (h_max small, loose tolerance so the controller never shrinks
    // below h_max... force fixed steps via rtol huge), error ~ h^5.
    let w = 1.0;
    let mut errs = vec![];
    for &n in &[20usize, 40, 80] {
        let h = 2.0 / n as f64;
        let mut sys = Osc { w };
        let mut ig = Dopri5::new(2, Tolerances { rtol: 1.0, atol: 1.0, h_max: h, h_min: 0.0, max_steps: 100_000 });
        ig.set_warm_start(WarmStart { h, err_old: 1e-4 });
        let mut x = [1.0, 0.0];
        let st = ig.integrate(&mut sys, 0.0, 2.0, &mut x).unwrap();
        assert_eq!(st.rejected, 0);
        assert_eq!(st.accepted as usize, n);
        errs.push(((x[0] - 2.0f64.cos()).powi(2) + (x[1] + 2.0f64.sin()).powi(2)).sqrt());
    }
    for k in 0..2 {
        let p = (errs[k] / errs[k + 1]).log2();
        println!("observed order {p}");
        assert!((p - 5.0).abs() < 0.03, "order {p}");
    }
}

#[test]
fn rk4_order_four() {
    let mut errs = vec![];
    for &n in &[10usize, 20, 40] {
        let mut sys = Osc { w: 1.0 };
        let mut rk = Rk4::new(2);
        let mut x = [1.0, 0.0];
        rk.integrate(&mut sys, 0.0, 2.0, n, &mut x).unwrap();
        errs.push((x[0] - 2.0f64.cos()).abs().max((x[1] + 2.0f64.sin()).abs()));
    }
    for k in 0..2 {
        let p = (errs[k] / errs[k + 1]).log2();
        println!("RK4 observed order {p}");
        assert!((p - 4.0).abs() < RK4_ORDER_TOL, "order {p}");
    }
}

#[test]
fn nan_rhs_is_error_not_panic() {
    let mut sys = FnSystem { dim: 1, f: |_t: f64, _x: &[f64], d: &mut [f64]| { d[0] = f64::NAN; Ok(()) } };
    let mut ig = Dopri5::new(1, Tolerances::default());
    let mut x = [1.0];
    let e = ig.integrate(&mut sys, 0.0, 1.0, &mut x).unwrap_err();
    assert!(matches!(e, OdeError::NonFiniteDerivative { .. }), "{e:?}");
    // NaN that only appears away from the start point (x > 1.5) -> also an error, x kept finite
    let mut sys = FnSystem { dim: 1, f: |_t: f64, x: &[f64], d: &mut [f64]| { d[0] = if x[0] > 1.5 { f64::NAN } else { 1.0 }; Ok(()) } };
    let mut x = [1.0];
    let e = Dopri5::new(1, Tolerances::default()).integrate(&mut sys, 0.0, 1.0, &mut x).unwrap_err();
    assert!(matches!(e, OdeError::NonFiniteDerivative { .. }), "{e:?}");
    assert!(x[0].is_finite() && x[0] <= 1.5);
    // NaN state
    let mut x = [f64::NAN];
    let mut sys = Decay { lambda: 1.0, evals: 0 };
    let e = Dopri5::new(1, Tolerances::default()).integrate(&mut sys, 0.0, 1.0, &mut x).unwrap_err();
    assert!(matches!(e, OdeError::NonFiniteState { .. }));
    // rhs error propagates
    let mut sys = FnSystem { dim: 1, f: |_t: f64, _x: &[f64], _d: &mut [f64]| Err(RhsError::new("boom")) };
    let e = Dopri5::new(1, Tolerances::default()).integrate(&mut sys, 0.0, 1.0, &mut [0.0]).unwrap_err();
    assert!(matches!(e, OdeError::Rhs { .. }));
}

#[test]
fn too_many_steps_and_underflow() {
    let mut sys = Decay { lambda: 1.0, evals: 0 };
    let mut ig = Dopri5::new(1, Tolerances { max_steps: 5, h_max: 0.01, ..Tolerances::default() });
    let e = ig.integrate(&mut sys, 0.0, 1.0, &mut [1.0]).unwrap_err();
    assert!(matches!(e, OdeError::TooManySteps { steps: 5, .. }), "{e:?}");
    // finite-time blow-up x' = x^2 from x=1 at t=1: must fail with underflow/too many steps, not panic
    let mut sys = FnSystem { dim: 1, f: |_t: f64, x: &[f64], d: &mut [f64]| { d[0] = x[0] * x[0]; Ok(()) } };
    let mut ig = Dopri5::new(1, Tolerances { h_min: 1e-10, ..Tolerances::default() });
    let mut x = [1.0];
    let e = ig.integrate(&mut sys, 0.0, 2.0, &mut x).unwrap_err();
    println!("{e}");
    assert!(x[0].is_finite());
}

#[test]
fn lands_exactly_on_t1_and_warm_starts() {
    let mut sys = Decay { lambda: 1.0, evals: 0 };
    let mut ig = Dopri5::new(1, tol(1e-8, 1e-12));
    let mut x = [1.0];
    let mut t = 0.0;
    for _ in 0..1000 {
        let t1 = t + 1e-3;
        ig.integrate(&mut sys, t, t1, &mut x).unwrap();
        t = t1;
    }
    // exact landing: one single long call vs. 1000 calls agree to tolerance
    let exact = (-t).exp();
    println!("measured: 1000 calls of 1 ms: |x - e^-t| = {:e}", (x[0] - exact).abs());
    assert!((x[0] - exact).abs() < LANDING_TOL);
    // the warm start is larger than the 1 ms communication interval
    let w = ig.warm_start();
    assert!(w.h > 1e-3, "warm start h {}", w.h);
    // an interval not a multiple of the step
    let mut x = [1.0];
    let st = ig.integrate(&mut sys, 0.0, 0.123456789, &mut x).unwrap();
    println!("measured: odd interval: {:e}", (x[0] - (-0.123456789f64).exp()).abs());
    assert!((x[0] - (-0.123456789f64).exp()).abs() < ODD_TOL, "{:?}", st);
}

#[test]
fn deterministic_and_bit_identical_after_warm_start_restore() {
    let run = |split: bool| {
        let mut sys = Osc { w: 3.0 };
        let mut ig = Dopri5::new(2, tol(1e-7, 1e-9));
        let mut x = [1.0, 0.5];
        let mut saved = None;
        for i in 0..50 {
            let a = i as f64 * 0.01;
            if split && i == 25 {
                // drop the integrator, rebuild from saved data
                let (w, xs): (WarmStart, [f64; 2]) = saved.take().unwrap();
                ig = Dopri5::new(2, tol(1e-7, 1e-9));
                ig.set_warm_start(WarmStart::from_array(w.to_array()));
                x = xs;
            }
            ig.integrate(&mut sys, a, a + 0.01, &mut x).unwrap();
            if i == 24 {
                saved = Some((ig.warm_start(), x));
            }
        }
        x
    };
    let a = run(false);
    let b = run(false);
    let c = run(true);
    assert_eq!(a[0].to_bits(), b[0].to_bits());
    assert_eq!(a[1].to_bits(), b[1].to_bits());
    assert_eq!(a[0].to_bits(), c[0].to_bits());
    assert_eq!(a[1].to_bits(), c[1].to_bits());
}

#[test]
fn per_component_atol() {
    let mut ig = Dopri5::new(2, Tolerances::default());
    assert!(ig.set_atol_components(&[1e-9]).is_err());
    ig.set_atol_components(&[1e-9, 1e-3]).unwrap();
    assert_eq!(ig.atol_components(), &[1e-9, 1e-3]);
    let mut sys = Osc { w: 1.0 };
    let mut x = [1.0, 0.0];
    ig.integrate(&mut sys, 0.0, 1.0, &mut x).unwrap();
    println!("measured: per-component atol: {:e}", (x[0] - 1.0f64.cos()).abs());
    assert!((x[0] - 1.0f64.cos()).abs() < ATOL_TOL);
}

#[test]
fn a_refused_trial_state_shrinks_the_step_instead_of_failing() {
    // x' = -50 x from x = 1, with a right-hand side that refuses x < 0 (like a penetration
    // the model cannot evaluate). A first step of 1 s makes the explicit stages overshoot
    // below zero; the integrator must retry shorter and still land on the solution.
    let f = |_t: f64, x: &[f64], d: &mut [f64]| {
        if x[0] < 0.0 {
            return Err(RhsError::new("negative state"));
        }
        d[0] = -50.0 * x[0];
        Ok(())
    };
    let mut sys = FnSystem { dim: 1, f };
    let mut ig = Dopri5::new(1, Tolerances { rtol: 1e-8, atol: 1e-12, ..Tolerances::default() });
    ig.set_warm_start(WarmStart { h: 1.0, err_old: 1e-4 });
    let mut x = [1.0];
    let stats = ig.integrate(&mut sys, 0.0, 0.2, &mut x).unwrap();
    assert!(stats.rejected > 0, "the first trial step must have been refused");
    println!("measured: after refusals: {:e}", (x[0] / (-10.0f64).exp() - 1.0).abs());
    assert!((x[0] / (-10.0f64).exp() - 1.0).abs() < REFUSED_TOL, "x(0.2) = {} vs {}", x[0], (-10.0f64).exp());
    // A state that is refused however short the step is still an error.
    let mut sys = FnSystem { dim: 1, f: |t: f64, _x: &[f64], d: &mut [f64]| if t > 0.5 { Err(RhsError::new("t > 0.5")) } else { d[0] = 1.0; Ok(()) } };
    let e = Dopri5::new(1, Tolerances::default()).integrate(&mut sys, 0.0, 1.0, &mut [0.0]).unwrap_err();
    assert!(matches!(e, OdeError::Rhs { .. }), "{e:?}");
}

// Bounds about 3-10x what the tests measure (printed).
const RK4_ORDER_TOL: f64 = 0.1; // 4.04 and 4.02 measured
const LANDING_TOL: f64 = 5e-15; // 6.7e-16
const ODD_TOL: f64 = 1e-10; // 1.2e-11
const ATOL_TOL: f64 = 3e-6; // 3.5e-7 (atol 1e-9 / 1e-3 per component)
const REFUSED_TOL: f64 = 2e-7; // 2.0e-8 relative

#[test]
fn all_finite_finds_every_nan_and_infinity() {
    // Each length through the four-lane loop and its tail, each position, each non-finite
    // value, among finite values whose products with 0 are +-0 (the largest, the smallest
    // subnormal, -0).
    let finite = [f64::MAX, -f64::MAX, 5e-324, -0.0, 1.0];
    let mut checked = 0;
    for n in 0..12 {
        let base: Vec<f64> = (0..n).map(|i| finite[i % finite.len()]).collect();
        assert!(all_finite(&base), "{base:?}");
        for i in 0..n {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut v = base.clone();
                v[i] = bad;
                assert!(!all_finite(&v), "{v:?}");
                checked += 1;
            }
        }
    }
    println!("measured: {checked} slices with one non-finite component, all found");
}
