//! The accepted step's PI controller without `pow` when its proposal reaches `h_max`
//! (`accepted_step_size`, `pi_proposal_reaches`) against the controller computed with
//! both `pow` calls every time (HNW I, DOPRI5 code), bit for bit, on random and boundary
//! cases.

use hydroarm_ode::{accepted_step_size, pi_proposal_reaches};

/// The proposal as `Dopri5` computed it before the shortcut.
fn plain_proposal(err: f64, err_old: f64, hs: f64) -> f64 {
    let fac11 = err.powf(0.2 - 0.04 * 0.75);
    let fac = fac11 / err_old.powf(0.04);
    hs / (fac / 0.9).clamp(1.0 / 10.0, 1.0 / 0.2)
}

/// The next (or, for the last step, warm-start) step size as `Dopri5` computed it before.
fn plain_step_size(err: f64, err_old: f64, hs: f64, hu: f64, h_max: f64, last: bool, last_rejected: bool) -> f64 {
    let mut h_new = plain_proposal(err, err_old, hs);
    if last_rejected {
        h_new = h_new.min(hs);
    }
    if last {
        let warm_h = if hs < hu && h_new >= hs { h_new.max(hu) } else { h_new };
        warm_h.min(h_max)
    } else {
        h_new.min(h_max)
    }
}

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// 10^u with u uniform in [lo, hi].
    fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        10f64.powf(lo + (hi - lo) * self.unit())
    }
    fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[(self.next() % v.len() as u64) as usize]
    }
    /// `x` moved by up to `n` units in the last place, either way.
    fn ulps(&mut self, x: f64, n: u64) -> f64 {
        let k = (self.next() % (2 * n + 1)) as i64 - n as i64;
        f64::from_bits((x.to_bits() as i64 + k) as u64)
    }
}

#[derive(Default)]
struct Tally {
    cases: u64,
    proposals: u64,
    shortcut: u64,
    reaching: u64,
    reaching_missed: u64,
}

impl Tally {
    /// Every `last`/`last_rejected` combination and clipped, unclipped and longer `hs` against
    /// the plain controller; the shortcut's claim itself (plain proposal >= h_max); and, for
    /// a proposal clearly above `h_max` inside the bound's domain, that it is found.
    fn check(&mut self, err: f64, err_old: f64, hs: f64, h_max: f64, hu_choices: &[f64]) {
        let reaches = pi_proposal_reaches(err, err_old, hs, h_max);
        let p = plain_proposal(err, err_old, hs);
        self.proposals += 1;
        if reaches {
            assert!(!(p < h_max), "claimed: err {err:e} err_old {err_old:e} hs {hs:e} h_max {h_max:e}: proposal {p:e}");
            self.shortcut += 1;
        }
        let q = err.powf(0.2 - 0.04 * 0.75) / err_old.powf(0.04) / 0.9;
        let domain = err_old >= 2f64.powi(-64) && err_old <= 2f64.powi(64) && hs.is_finite() && h_max.is_finite();
        if p >= h_max * (1.0 + 1e-8) && domain && (q / 0.1 - 1.0).abs() > 1e-8 {
            self.reaching += 1;
            if !reaches {
                if self.reaching_missed < 5 {
                    println!("missed: err {err:e} err_old {err_old:e} hs {hs:e} h_max {h_max:e}: proposal {p:e}, factor {q:e}");
                }
                self.reaching_missed += 1;
            }
        }
        for &hu in hu_choices {
            for last in [false, true] {
                for last_rejected in [false, true] {
                    let a = accepted_step_size(err, err_old, hs, hu, h_max, last, last_rejected);
                    let b = plain_step_size(err, err_old, hs, hu, h_max, last, last_rejected);
                    assert_eq!(
                        a.to_bits(),
                        b.to_bits(),
                        "err {err:e} err_old {err_old:e} hs {hs:e} hu {hu:e} h_max {h_max:e} last {last} rejected {last_rejected}: {a:e} vs {b:e}"
                    );
                    self.cases += 1;
                }
            }
        }
    }

    fn report(&self, what: &str) {
        println!(
            "{what}: {} cases, shortcut on {} of {} proposals, {} of {} proposals above 1.00000001 h_max missed",
            self.cases,
            self.shortcut,
            self.proposals,
            self.reaching_missed,
            self.reaching
        );
        assert_eq!(self.reaching_missed, 0, "{what}: proposals clearly above h_max not found");
    }
}

fn hu_choices(rng: &mut Rng, hs: f64) -> [f64; 3] {
    [hs, hs * (1.0 + rng.unit()), hs * rng.unit()]
}

/// Warm-start or controller memories: the controller's floor 1e-4, typical values, and what
/// `set_warm_start` can put there (subnormal, tiny, huge, infinite).
fn err_old(rng: &mut Rng) -> f64 {
    match rng.next() % 8 {
        0 => 1e-4,
        1 => rng.pick(&[f64::MIN_POSITIVE / 4.0, 1e-300, 2f64.powi(-64), 2f64.powi(-64) * 0.999, 1e30, 2f64.powi(64), f64::INFINITY, 1.0]),
        2 => rng.log_uniform(-320.0, 300.0),
        _ => rng.log_uniform(-4.0, 0.0),
    }
}

#[test]
fn random_controllers_are_the_plain_controller_bit_for_bit() {
    let mut rng = Rng(0x5eed_0001);
    let mut tally = Tally::default();
    for _ in 0..200_000 {
        let err = match rng.next() % 10 {
            0 => rng.pick(&[0.0, -0.0, f64::MIN_POSITIVE, 5e-324, 1e-310, 2f64.powi(-40), 1.0, 1.0 - f64::EPSILON]),
            1 => rng.log_uniform(-323.0, 0.0),
            _ => rng.log_uniform(-6.0, 0.0),
        };
        let eo = err_old(&mut rng);
        let hs = rng.log_uniform(-9.0, 1.0);
        // h_max / hs around powers of two (and anywhere between 1/16 and 64).
        let ratio = match rng.next() % 3 {
            0 => 2f64.powi((rng.next() % 10) as i32 - 3),
            1 => {
                let k = (rng.next() % 10) as i32 - 3;
                rng.ulps(2f64.powi(k), 4)
            }
            _ => 2f64.powf(-4.0 + 10.0 * rng.unit()),
        };
        let h_max = hs * ratio;
        let hu = hu_choices(&mut rng, hs);
        tally.check(err, eo, hs, h_max, &hu);
        tally.check(err, eo, hs, f64::INFINITY, &hu);
    }
    tally.report("random");
}

#[test]
fn controllers_at_the_decision_boundary_are_the_plain_controller_bit_for_bit() {
    let mut rng = Rng(0x5eed_0002);
    let mut tally = Tally::default();
    for _ in 0..120_000 {
        let eo = err_old(&mut rng);
        // hs / h_max near a power of two from 1/8 to 4 (within the clamp), an error whose
        // factor err^0.17 / err_old^0.04 / 0.9 is that ratio, then both moved by a few ulps.
        let h_max = rng.log_uniform(-7.0, 0.0);
        let k = (rng.next() % 6) as i32 - 3;
        let ratio = rng.ulps(2f64.powi(k), 2);
        let hs = h_max * ratio;
        let target = ((hs / h_max) * 0.9 * eo.powf(0.04)).powf(1.0 / 0.17);
        if !(target > 0.0 && target <= 1.0) {
            continue;
        }
        let err = rng.ulps(target, 40).min(1.0);
        let hu = hu_choices(&mut rng, hs);
        tally.check(err, eo, hs, h_max, &hu);
        // h_max at the plain proposal and its neighbours.
        let p = plain_proposal(err, eo, hs);
        let near = [rng.ulps(p, 1), rng.ulps(p, 3)];
        for h in [p, near[0], near[1], p * (1.0 + 1e-12), p * (1.0 - 1e-12), p * (1.0 + 1e-9), p * (1.0 - 1e-9)] {
            tally.check(err, eo, hs, h, &hu);
        }
        // The lower clamp: h_max at hs / 0.1 and its neighbours, any small error.
        let lo = hs / (1.0 / 10.0);
        let small = rng.log_uniform(-12.0, -2.0);
        let near = [rng.ulps(lo, 1), rng.ulps(lo, 2)];
        for h in [lo, near[0], near[1]] {
            tally.check(small, eo, hs, h, &hu);
            tally.check(err, eo, hs, h, &hu);
        }
    }
    tally.report("boundary");
}

#[test]
fn non_finite_and_degenerate_steps_are_the_plain_controller_bit_for_bit() {
    let mut tally = Tally::default();
    let values = [0.0, -0.0, 5e-324, 1e-300, 1e-4, 0.5, 1.0, 3.0, 1e300, f64::INFINITY, f64::NAN];
    for &err in &[0.0, -0.0, 5e-324, 1e-20, 1e-4, 0.3, 1.0, -1e-3] {
        for &eo in &values {
            for &hs in &values {
                for &h_max in &[1e-300, 1e-3, 2e-3, 1.0, 1e300, f64::INFINITY] {
                    tally.check(err, eo, hs, h_max, &[hs, 2e-3, f64::INFINITY, 0.0]);
                }
            }
        }
    }
    tally.report("degenerate");
}
