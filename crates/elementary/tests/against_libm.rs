//! `sin_cos` and `tanh` against the platform's `f64::sin`, `f64::cos` and `f64::tanh`
//! (glibc on the project's machines) over dense grids and seeded random arguments in every
//! range the implementations distinguish, max difference in ulps printed per range.
//! glibc's sin and cos are within about 0.5 ulp of the true values, its tanh within 2 ulp
//! (tests/reference.rs measures both), so the tolerances are 1 ulp for sin/cos and 2 for tanh.
mod common;
use common::{ulps, SplitMix};
use hydroarm_elementary::{sin_cos, tanh, REDUCTION_LIMIT, SATURATION, SMALL};
use std::f64::consts::FRAC_PI_4;

const TINY: f64 = 7.450580596923828e-9; // 2^-27

/// Max ulp difference of sin and cos over `xs`, with the fraction of arguments that differ.
fn sin_cos_errors(name: &str, xs: impl Iterator<Item = f64>) -> (u64, u64) {
    let (mut ms, mut mc, mut n, mut off) = (0, 0, 0u64, 0u64);
    let (mut at_s, mut at_c) = (0.0, 0.0);
    for x in xs {
        let (s, c) = sin_cos(x);
        let (ds, dc) = (ulps(s, x.sin()), ulps(c, x.cos()));
        if ds > ms {
            (ms, at_s) = (ds, x);
        }
        if dc > mc {
            (mc, at_c) = (dc, x);
        }
        n += 2;
        off += (ds > 0) as u64 + (dc > 0) as u64;
    }
    println!(
        "sin_cos {name}: max {ms} ulp (sin, at {at_s:e}) {mc} ulp (cos, at {at_c:e}); {:.2} % of {n} values differ",
        100.0 * off as f64 / n as f64
    );
    (ms, mc)
}

fn tanh_error(name: &str, xs: impl Iterator<Item = f64>) -> u64 {
    let (mut m, mut at, mut n, mut off) = (0, 0.0, 0u64, 0u64);
    for x in xs {
        let d = ulps(tanh(x), x.tanh());
        if d > m {
            (m, at) = (d, x);
        }
        n += 1;
        off += (d > 0) as u64;
    }
    println!(
        "tanh {name}: max {m} ulp (at {at:e}); {:.2} % of {n} values differ",
        100.0 * off as f64 / n as f64
    );
    m
}

fn grid(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..=n).map(move |i| lo + (hi - lo) * i as f64 / n as f64)
}

fn random(seed: u64, lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    let mut g = SplitMix(seed);
    (0..n).map(move |_| g.uniform(lo, hi))
}

/// Every range of the reduction: tiny arguments (no reduction), the first octant (k = 0),
/// the plant's angles, many periods, and up to the reduction limit (k up to 2^20).
#[test]
fn sin_cos_within_one_ulp_of_libm() {
    let ranges: [(&str, f64, f64); 6] = [
        ("[2^-27, 1e-3]", TINY, 1e-3),
        ("|x| <= pi/4", -FRAC_PI_4, FRAC_PI_4),
        ("|x| <= 4 (link angles)", -4.0, 4.0),
        ("|x| <= 100", -100.0, 100.0),
        ("1e3 <= |x| <= 1e5", 1e3, 1e5),
        ("1e5 <= |x| <= 2^20", 1e5, REDUCTION_LIMIT),
    ];
    for (i, (name, lo, hi)) in ranges.into_iter().enumerate() {
        let (ms, mc) = sin_cos_errors(
            name,
            grid(lo, hi, 1_000_000).chain(random(11 + i as u64, lo, hi, 1_000_000)),
        );
        assert!(ms <= 1 && mc <= 1, "sin_cos on {name}: {ms} / {mc} ulp");
    }
    // near multiples of pi/2 (k up to 2^19), offsets log-uniform in [1e-12, 1e-1]: both paths
    // of the reduction (|remainder| below and above 2^-10)
    let mut g = SplitMix(4);
    let near = (0..2_000_000).map(|_| {
        let k = (g.next_u64() >> 45) as f64;
        k * std::f64::consts::FRAC_PI_2 + g.log_uniform(1e-12, 1e-1)
    });
    let (ms, mc) = sin_cos_errors("k pi/2 + d, |d| in [1e-12, 0.1]", near);
    assert!(ms <= 1 && mc <= 1);
    // tiny and subnormal arguments, log-uniform
    let mut g = SplitMix(5);
    let (ms, mc) = sin_cos_errors(
        "|x| in [1e-320, 1e-3] log-uniform",
        (0..1_000_000).map(|_| g.log_uniform(1e-320, 1e-3)),
    );
    assert!(ms <= 1 && mc <= 1);
    // over all magnitudes the reduction handles, log-uniform
    let mut g = SplitMix(6);
    let (ms, mc) = sin_cos_errors(
        "|x| in [1e-3, 2^20] log-uniform",
        (0..2_000_000).map(|_| g.log_uniform(1e-3, REDUCTION_LIMIT)),
    );
    assert!(ms <= 1 && mc <= 1);
}

/// Beyond the reduction limit, at infinities and NaN the result is std's, bit for bit.
#[test]
fn sin_cos_falls_back_to_std_beyond_the_limit() {
    let mut g = SplitMix(7);
    for x in (0..10_000).map(|_| g.log_uniform(REDUCTION_LIMIT * (1.0 + 1e-15), 1e300)) {
        let (s, c) = sin_cos(x);
        assert_eq!(
            (s.to_bits(), c.to_bits()),
            (x.sin().to_bits(), x.cos().to_bits()),
            "x = {x:e}"
        );
    }
    for x in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
        let (s, c) = sin_cos(x);
        assert!(s.is_nan() && c.is_nan(), "sin_cos({x}) = ({s}, {c})");
    }
}

/// Every branch: tiny (tanh x = x), the continued fraction up to 3/4, the exponential up
/// to the saturation point, and beyond it (exactly +-1).
#[test]
fn tanh_within_two_ulp_of_libm() {
    let ranges: [(&str, f64, f64); 5] = [
        ("[2^-27, 1e-3]", TINY, 1e-3),
        ("[-3/4, 3/4]", -SMALL, SMALL),
        ("3/4 <= |x| <= 2", SMALL, 2.0),
        ("2 <= |x| <= 19.0625", 2.0, SATURATION),
        ("19 <= |x| <= 40", 19.0, 40.0),
    ];
    for (i, (name, lo, hi)) in ranges.into_iter().enumerate() {
        let m = tanh_error(
            name,
            grid(lo, hi, 1_000_000).chain(random(21 + i as u64, lo, hi, 1_000_000)),
        );
        let m_neg = tanh_error(name, random(31 + i as u64, -hi, -lo, 200_000));
        assert!(m <= 2 && m_neg <= 2, "tanh on {name}: {m} / {m_neg} ulp");
    }
    let mut g = SplitMix(8);
    let m = tanh_error(
        "|x| in [1e-320, 1e3] log-uniform",
        (0..2_000_000).map(|_| g.log_uniform(1e-320, 1e3)),
    );
    assert!(m <= 2);
}

/// The plant's arguments: joint friction tanh(qd / eps) with eps = 0.01 and qd ~ N(0, 0.5)
/// rad/s, the contact's smooth Coulomb law tanh(slip / eps) with eps = 0.01 and slip ~ N(0, 0.05)
/// m/s, and the link angles' sin/cos on [-4, 4] (above).
#[test]
fn plant_argument_distributions() {
    let mut g = SplitMix(9);
    let m = tanh_error(
        "joint friction qd/0.01, qd ~ N(0, 0.5)",
        (0..2_000_000).map(|_| 0.5 * g.normal() / 0.01),
    );
    assert!(m <= 2);
    let m = tanh_error(
        "contact slip/0.01, slip ~ N(0, 0.05)",
        (0..2_000_000).map(|_| 0.05 * g.normal() / 0.01),
    );
    assert!(m <= 2);
    let (ms, mc) = sin_cos_errors(
        "link angles ~ N(0, 1.5)",
        (0..2_000_000).map(|_| 1.5 * g.normal()),
    );
    assert!(ms <= 1 && mc <= 1);
}
