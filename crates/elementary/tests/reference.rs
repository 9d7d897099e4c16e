//! `sin_cos` and `tanh` against references independent of both this crate and the platform's
//! libm: correctly rounded values computed with mpmath at 300 bits (`reference/generate.py`;
//! the arguments nearest a multiple of pi/2 below 2^20, the branch points, random arguments in
//! every range), and identities evaluated in double-double arithmetic.
mod common;
use common::{two_prod, ulp_error, ulps, Dd, SplitMix};
use hydroarm_elementary::{sin_cos, tanh, REDUCTION_LIMIT, SMALL};

fn table(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .map(|l| {
            l.split_whitespace()
                .map(|h| f64::from_bits(u64::from_str_radix(h, 16).unwrap()))
                .collect()
        })
        .collect()
}

/// Error in ulps of `v` against the table's double-double value (hi, lo).
fn err(v: f64, hi: f64, lo: f64) -> f64 {
    ulp_error(v, Dd(hi, lo)).abs()
}

/// Within 1 ulp of the correctly rounded sin and cos at every table point and within 0.8 ulp
/// (measured 0.727) of the true values, including the hardest reductions (|x - k pi/2| down to
/// 2^-60.5 at x = 45.553093477052, and the largest k / |x - k pi/2|, e.g. x =
/// 826882.8943881015 where rounding the remainder's tail once instead of splitting it
/// exactly loses 1.8 ulp).
#[test]
fn sin_cos_against_correctly_rounded() {
    let rows = table(include_str!("reference/sin_cos.txt"));
    let (mut ours, mut libm, mut exact, mut worst, mut at) = (0, 0, 0, 0.0f64, 0.0);
    for r in &rows {
        let x = r[0];
        let (s, c) = sin_cos(x);
        let d = ulps(s, r[1]).max(ulps(c, r[3]));
        let e = err(s, r[1], r[2]).max(err(c, r[3], r[4]));
        assert!(d <= 1 && e <= 0.8, "sin_cos({x:e}) = ({s:e}, {c:e}), correctly rounded ({:e}, {:e}): {d} ulp, {e:.3} ulp from the true value", r[1], r[3]);
        ours = ours.max(d);
        if e > worst {
            (worst, at) = (e, x);
        }
        exact += (s == r[1]) as usize + (c == r[3]) as usize;
        libm = libm.max(ulps(x.sin(), r[1]).max(ulps(x.cos(), r[3])));
    }
    println!(
        "sin_cos: max {ours} ulp from correctly rounded, {worst:.3} ulp from the true value (at {at:e}) over {} arguments ({exact} of {} values correctly rounded); f64::sin/cos: max {libm} ulp",
        rows.len(),
        2 * rows.len()
    );
}

/// Within 1 ulp of the correctly rounded tanh at every table point and within 1 ulp
/// (measured 0.954, at x = 0.865 where 2/(e^{2x} + 1) is largest) of the true value (glibc's tanh reaches 2 ulp from correctly rounded on
/// the same points, which is why tests/against_libm.rs allows 2 for tanh).
#[test]
fn tanh_against_correctly_rounded() {
    let rows = table(include_str!("reference/tanh.txt"));
    let (mut ours, mut libm, mut exact, mut worst, mut at) = (0, 0, 0, 0.0f64, 0.0);
    for r in &rows {
        let x = r[0];
        let t = tanh(x);
        let d = ulps(t, r[1]);
        let e = err(t, r[1], r[2]);
        assert!(
            d <= 1 && e <= 1.0,
            "tanh({x:e}) = {t:e}, correctly rounded {:e}: {d} ulp, {e:.3} ulp from the true value",
            r[1]
        );
        ours = ours.max(d);
        if e > worst {
            (worst, at) = (e, x);
        }
        exact += (t == r[1]) as usize;
        libm = libm.max(ulps(x.tanh(), r[1]));
    }
    println!(
        "tanh: max {ours} ulp from correctly rounded, {worst:.3} ulp from the true value (at {at:e}) over {} arguments ({exact} correctly rounded); f64::tanh: max {libm} ulp",
        rows.len()
    );
}

/// sin^2 x + cos^2 x = 1: with s and c within 1 ulp of the true values, |s^2 + c^2 - 1| (in
/// double-double) is below 2 (|s| ulp(s) + |c| ulp(c)) < 4 * 2^-53. A wrong polynomial
/// coefficient or a dropped correction term breaks it; a wrong reduction does not (the
/// identity holds at any angle), which the tables and libm comparisons catch.
#[test]
fn sin_squared_plus_cos_squared_is_one() {
    let mut g = SplitMix(101);
    let (mut worst, mut at) = (0.0f64, 0.0);
    for i in 0..2_000_000 {
        let x = if i % 2 == 0 {
            g.uniform(-4.0, 4.0)
        } else {
            g.log_uniform(1e-9, REDUCTION_LIMIT)
        };
        let (s, c) = sin_cos(x);
        let sum = two_prod(s, s).add(two_prod(c, c)).add(Dd(-1.0, 0.0));
        let e = sum.value().abs() / 2f64.powi(-53);
        if e > worst {
            (worst, at) = (e, x);
        }
    }
    println!("|sin^2 + cos^2 - 1| max {worst:.3} * 2^-53 (at {at:e})");
    assert!(worst < 4.0, "sin^2 + cos^2 - 1 = {worst} * 2^-53 at {at:e}");
}

/// tanh |x| = m / (m + 2) with m = expm1(2|x|) from `f64::exp_m1` (which this crate does not
/// use), the quotient in double-double: its relative error is at most exp_m1's (the
/// sensitivity 2 / (m + 2) is below 1 for x > 0), under 1 ulp of m, i.e. under 2 ulp of tanh
/// where tanh sits just above a power of 2 and m just below one; tanh within 1 ulp of the
/// truth is thus within 3 ulp of this reference (the measured maximum is printed). Over the
/// continued-fraction and exponential ranges, both signs (odd symmetry of the reference).
#[test]
fn tanh_matches_expm1_identity_in_double_double() {
    let mut g = SplitMix(102);
    let mut worst = [(0.0f64, 0.0f64); 2];
    for i in 0..2_000_000 {
        let x = if i % 2 == 0 {
            g.uniform(-SMALL, SMALL)
        } else {
            g.uniform(SMALL, 19.0625) * if i % 4 == 1 { 1.0 } else { -1.0 }
        };
        if x.abs() < 1e-8 {
            continue;
        }
        let m = (2.0 * x.abs()).exp_m1();
        let t = Dd(m, 0.0).div(Dd(m, 0.0).add(Dd(2.0, 0.0)));
        let reference = if x < 0.0 { t.neg() } else { t };
        let e = ulp_error(tanh(x), reference).abs();
        let w = &mut worst[(x.abs() >= SMALL) as usize];
        if e > w.0 {
            *w = (e, x);
        }
    }
    println!("tanh vs expm1(2x)/(expm1(2x)+2): max {:.3} ulp (|x| < 3/4, at {:e}), {:.3} ulp (3/4 <= |x| < 19.0625, at {:e})", worst[0].0, worst[0].1, worst[1].0, worst[1].1);
    assert!(worst[0].0 <= 3.0 && worst[1].0 <= 3.0, "{worst:?}");
}
