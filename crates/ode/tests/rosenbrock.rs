//! The Rosenbrock-W 2(3) integrator: second order for an exact and for a wrong Jacobian,
//! bounded cost on a stiff linear system as the stiffness grows, agreement with Dopri5.
use hydroarm_ode::*;

/// Prothero-Robinson-like oscillator with a stiff mode: y1' = y2, y2' = -w^2 y1 - c y2 with
/// a slow forcing; here a nonlinear non-stiff test: the pendulum y1' = y2, y2' = -sin y1.
struct Pendulum;
impl OdeSystem for Pendulum {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&mut self, _t: f64, x: &[f64], d: &mut [f64]) -> Result<(), RhsError> {
        d[0] = x[1];
        d[1] = -x[0].sin();
        Ok(())
    }
}

/// A W supplied with a constant, deliberately wrong Jacobian (`J = [[0, 0], [-3, 0.5]]`).
struct WrongJacobian {
    w: [f64; 4],
}
impl OdeSystem for WrongJacobian {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&mut self, t: f64, x: &[f64], d: &mut [f64]) -> Result<(), RhsError> {
        Pendulum.rhs(t, x, d)
    }
}
impl LinearlyImplicit for WrongJacobian {
    fn prepare_w(&mut self, _t: f64, _x: &[f64], g: f64) -> Result<(), RhsError> {
        self.w = [1.0, 0.0, 3.0 * g, 1.0 - 0.5 * g];
        Ok(())
    }
    fn solve_w(&mut self, r: &mut [f64]) {
        let [a, b, c, d] = self.w;
        let det = a * d - b * c;
        let (x, y) = ((d * r[0] - b * r[1]) / det, (a * r[1] - c * r[0]) / det);
        r[0] = x;
        r[1] = y;
    }
}

fn fixed_step_error<S: LinearlyImplicit>(sys: &mut S, h: f64) -> f64 {
    // a single step covering [0, h] repeatedly: h_max = h and a loose tolerance force fixed steps
    let tol = Tolerances { rtol: 1e3, atol: 1e3, h_max: h, h_min: 0.0, max_steps: 1_000_000 };
    let mut ode = Rosenbrock23::new(2, tol);
    let mut reference = Dopri5::new(2, Tolerances { rtol: 1e-13, atol: 1e-15, ..Tolerances::default() });
    let (mut x, mut xr) = ([1.0, 0.0], [1.0, 0.0]);
    ode.integrate(sys, 0.0, 2.0, &mut x).unwrap();
    reference.integrate(&mut Pendulum, 0.0, 2.0, &mut xr).unwrap();
    ((x[0] - xr[0]).powi(2) + (x[1] - xr[1]).powi(2)).sqrt()
}

#[test]
fn second_order_with_exact_and_with_wrong_jacobian() {
    for (name, wrong) in [("finite-difference J", false), ("wrong constant J", true)] {
        let mut errs = vec![];
        for h in [0.02, 0.01, 0.005] {
            let e = if wrong { fixed_step_error(&mut WrongJacobian { w: [0.0; 4] }, h) } else { fixed_step_error(&mut DenseJacobian::new(Pendulum), h) };
            errs.push(e);
        }
        let p1 = (errs[0] / errs[1]).log2();
        let p2 = (errs[1] / errs[2]).log2();
        println!("{name}: errors {errs:?}, observed orders {p1:.3} {p2:.3}");
        assert!((p2 - 2.0).abs() < 0.15 && (p1 - 2.0).abs() < 0.3, "{name}: orders {p1} {p2}");
    }
}

/// y'' = -k (y - u) - c y' driven by the slow oscillator u' = -v, v' = u (u = cos t) as
/// two more states (an autonomous system: the W-method leaves out df/dt, which here would be
/// the stiff `k u'`), k from 1e2 to 1e8, c = 0.02 sqrt k (1 % damping). Started on the forced
/// response, the fast mode is not excited: with the exact Jacobian the steps over [0, 5]
/// stay bounded as k grows and the forced response is followed to the tolerance; Dopri5's
/// steps grow as sqrt k (its stability limit).
struct Spring {
    k: f64,
    c: f64,
}
impl OdeSystem for Spring {
    fn dim(&self) -> usize {
        4
    }
    fn rhs(&mut self, _t: f64, x: &[f64], d: &mut [f64]) -> Result<(), RhsError> {
        d[0] = x[1];
        d[1] = -self.k * (x[0] - x[2]) - self.c * x[1];
        d[2] = -x[3];
        d[3] = x[2];
        Ok(())
    }
}

#[test]
fn cost_stays_bounded_as_the_stiffness_grows() {
    let tol = Tolerances { rtol: 1e-5, atol: 1e-8, h_max: 1.0, h_min: 1e-14, max_steps: 10_000_000 };
    let mut counts = vec![];
    let mut explicit = vec![];
    for k in [1e2f64, 1e4, 1e6, 1e8] {
        let c = 0.02 * k.sqrt();
        // the forced response y = A cos t + B sin t: (k - 1) A + c B = k, (k - 1) B = c A
        let a = k * (k - 1.0) / ((k - 1.0).powi(2) + c * c);
        let b = c * a / (k - 1.0);
        let exact = |t: f64| a * t.cos() + b * t.sin();
        let x0 = [a, b, 1.0, 0.0];
        let mut x = x0;
        let mut ode = Rosenbrock23::new(4, tol);
        let s = ode.integrate(&mut DenseJacobian::new(Spring { k, c }), 0.0, 5.0, &mut x).unwrap();
        let err = (x[0] - exact(5.0)).abs();
        let mut xe = x0;
        let se = Dopri5::new(4, tol).integrate(&mut Spring { k, c }, 0.0, 5.0, &mut xe).unwrap();
        println!(
            "k = {k:.0e}: Rosenbrock-W {} accepted + {} rejected steps, y(5) = {:.7} vs exact {:.7} (|diff| {err:.2e}); Dopri5 {} + {} steps",
            s.accepted, s.rejected, x[0], exact(5.0), se.accepted, se.rejected
        );
        counts.push(s.accepted + s.rejected);
        explicit.push(se.accepted + se.rejected);
        assert!(err < 2e-3, "k = {k}: {err}");
    }
    println!("Rosenbrock-W steps {counts:?}, Dopri5 steps {explicit:?}");
    assert!(counts[3] <= 2 * counts[0], "Rosenbrock-W cost grows with k: {counts:?}");
    assert!(explicit[3] > 100 * explicit[0], "Dopri5 should be stability-bound: {explicit:?}");
}

/// A stiff damped oscillator driven by an input held over each interval (a joint hub on its
/// segment spring under torques that change every communication step):
/// `y'' = -k (y - u) - c y'`, `u` constant over each interval.
struct HeldInput {
    k: f64,
    c: f64,
    u: f64,
}
impl OdeSystem for HeldInput {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&mut self, _t: f64, x: &[f64], d: &mut [f64]) -> Result<(), RhsError> {
        d[0] = x[1];
        d[1] = -self.k * (x[0] - self.u) - self.c * x[1];
        Ok(())
    }
}

/// The exact state of [`HeldInput`] after `h` from `(y, v)` under `u`: `e = y - u` is the
/// free underdamped oscillator `e(t) = exp(-s t) (e0 cos(w t) + (v0 + s e0) / w sin(w t))`.
fn held_input_exact(k: f64, c: f64, u: f64, y: f64, v: f64, h: f64) -> (f64, f64) {
    let s = 0.5 * c;
    let w = (k - s * s).sqrt();
    let (e0, b) = (y - u, (v + s * (y - u)) / w);
    let (ex, co, si) = ((-s * h).exp(), (w * h).cos(), (w * h).sin());
    let e = ex * (e0 * co + b * si);
    let ed = ex * (-s * (e0 * co + b * si) + w * (-e0 * si + b * co));
    (u + e, ed)
}

/// The first-step prediction: every interval of `HeldInput` starts at an input jump, whose
/// stiff transient needs a smaller first step than the smooth end of the interval before.
/// Starting each call from the proposal after the previous call's first accepted step must
/// save the rejected trials that shrink the warm-start step down to it every time, at the
/// same accuracy against the closed form.
#[test]
fn first_step_prediction_saves_the_rejections_at_input_jumps() {
    // 1.6 kHz, 14 % damping (the aluminium hub mode of hydroarm-plant's flexible link)
    let (k, zeta) = (1e8f64, 0.3);
    let c = 2.0 * zeta * k.sqrt();
    let tol = Tolerances { rtol: 1e-5, atol: 1e-9, h_max: 2e-3, h_min: 1e-14, max_steps: 100_000 };
    let (h, n) = (1e-3, 300);
    let input = |j: usize| 1.0 + 0.02 * (2.0 * std::f64::consts::PI * j as f64 * h).sin();
    let mut results = vec![];
    for predict in [true, false] {
        let mut ode = Rosenbrock23::new(2, tol);
        // angle and rate errors weigh alike in the oscillator's energy (as the plant's hubs)
        ode.set_atol_components(&[1e-9, 1e-9 * k.sqrt()]).unwrap();
        let mut sys = DenseJacobian::new(HeldInput { k, c, u: 0.0 });
        let (mut x, mut xe) = ([1.0, 0.0], (1.0, 0.0));
        let (mut trials, mut rejected, mut worst) = (0, 0, 0.0f64);
        for j in 0..n {
            let u = input(j);
            sys.sys.u = u;
            if !predict {
                // the warm start without the prediction: the step proposed at the end of the last call
                let w = ode.warm_start();
                ode.set_warm_start(WarmStart { h: w.h, err_old: 0.0 });
            }
            let s = ode.integrate(&mut sys, j as f64 * h, (j + 1) as f64 * h, &mut x).unwrap();
            trials += s.accepted + s.rejected;
            rejected += s.rejected;
            xe = held_input_exact(k, c, u, xe.0, xe.1, h);
            worst = worst.max((x[0] - xe.0).abs());
        }
        println!("first-step prediction {predict}: {trials} trial steps ({rejected} rejected) over {n} intervals, largest |y - exact| {worst:.2e}");
        results.push((trials, rejected, worst));
    }
    let ((t_on, r_on, e_on), (t_off, r_off, e_off)) = (results[0], results[1]);
    // (measured: 1367 against 1830 rejected, 21326 against 21776 trials: 1.5 rejections saved
    // per interval; asserted: at least 0.5 per interval, none lost elsewhere)
    assert!(r_on + n as u64 / 2 <= r_off, "rejections with the prediction {r_on}, without {r_off}");
    assert!(t_on + n as u64 / 2 <= t_off, "trial steps with the prediction {t_on}, without {t_off}");
    // the same accuracy: both within the tolerance's order of the closed form
    assert!(e_on < 1e-4 && e_off < 1e-4, "errors {e_on:.2e} / {e_off:.2e}");
    assert!(e_on < 3.0 * e_off + 1e-9, "the prediction must not cost accuracy: {e_on:.2e} against {e_off:.2e}");
}
