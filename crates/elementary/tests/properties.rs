//! Exact values, signed zeros, symmetries bit for bit, monotonicity across the branch points,
//! the saturation point of tanh, and run-to-run bit identity.
mod common;
use common::SplitMix;
use hydroarm_elementary::{sin_cos, tanh, REDUCTION_LIMIT, SATURATION, SMALL};
use std::f64::consts::FRAC_PI_2;

fn next_up(x: f64) -> f64 {
    if x >= 0.0 {
        f64::from_bits(x.to_bits() + 1)
    } else {
        f64::from_bits(x.to_bits() - 1)
    }
}

#[test]
fn exact_values_and_signed_zeros() {
    let (s, c) = sin_cos(0.0);
    assert_eq!(
        (s.to_bits(), c.to_bits()),
        (0.0f64.to_bits(), 1.0f64.to_bits())
    );
    let (s, c) = sin_cos(-0.0);
    assert_eq!(
        (s.to_bits(), c.to_bits()),
        ((-0.0f64).to_bits(), 1.0f64.to_bits())
    );
    assert_eq!(tanh(0.0).to_bits(), 0.0f64.to_bits());
    assert_eq!(tanh(-0.0).to_bits(), (-0.0f64).to_bits());
    // the smallest subnormal: sin x = x, tanh x = x, cos x = 1
    let d = f64::from_bits(1);
    assert_eq!(sin_cos(d), (d, 1.0));
    assert_eq!(sin_cos(-d), (-d, 1.0));
    assert_eq!(tanh(d), d);
    assert_eq!(tanh(-d), -d);
    // correctly rounded values at the quadrant points (mpmath): sin(pi/2) = 1, cos(pi/2) is
    // pi/2's representation error 6.123233995736766e-17, sin(pi) = 1.2246467991473532e-16
    let (s, c) = sin_cos(FRAC_PI_2);
    assert_eq!((s, c), (1.0, 6.123233995736766e-17));
    let (s, c) = sin_cos(std::f64::consts::PI);
    assert_eq!((s, c), (1.2246467991473532e-16, -1.0));
    assert!(tanh(f64::NAN).is_nan());
    assert_eq!(tanh(f64::INFINITY), 1.0);
    assert_eq!(tanh(f64::NEG_INFINITY), -1.0);
}

/// sin(-x) = -sin x, cos(-x) = cos x and tanh(-x) = -tanh x bit for bit (the reduction
/// rounds k to nearest-even, symmetric in sign).
#[test]
fn odd_and_even_symmetry_bit_for_bit() {
    let mut g = SplitMix(201);
    for i in 0..2_000_000 {
        let x = if i % 2 == 0 {
            g.uniform(0.0, 25.0)
        } else {
            g.log_uniform(1e-300, REDUCTION_LIMIT).abs()
        };
        let (s, c) = sin_cos(x);
        let (sn, cn) = sin_cos(-x);
        assert_eq!(
            (sn.to_bits(), cn.to_bits()),
            ((-s).to_bits(), c.to_bits()),
            "x = {x:e}"
        );
        assert_eq!(tanh(-x).to_bits(), (-tanh(x)).to_bits(), "x = {x:e}");
    }
}

/// tanh is non-decreasing on a grid over [-25, 25] and through every double of 2^12-ulp
/// windows around each branch point (2^-27, 3/4, 19.0625), sin and cos are monotonic through
/// the windows around +-pi/4 (where the reduction switches from k = 0 to k = +-1) and around
/// +-(pi/2 +- 2^-10) (where it switches between its two paths).
#[test]
fn monotonic_across_branch_points() {
    let n = 1_000_000;
    let mut prev = tanh(-25.0);
    for i in 1..=n {
        let x = -25.0 + 50.0 * i as f64 / n as f64;
        let t = tanh(x);
        assert!(t >= prev, "tanh not monotonic at {x}: {t} < {prev}");
        prev = t;
    }
    let window = |centre: f64, f: &dyn Fn(f64) -> f64| {
        let mut x = f64::from_bits(centre.to_bits() - 4096);
        let mut prev = f(x);
        for _ in 0..8192 {
            x = next_up(x);
            let v = f(x);
            assert!(v >= prev, "not monotonic at {x:e}: {v:e} < {prev:e}");
            prev = v;
        }
    };
    for b in [7.450580596923828e-9, SMALL, SATURATION] {
        window(b, &tanh);
        window(-b, &|x| -tanh(-x));
    }
    for b in [std::f64::consts::FRAC_PI_4, -std::f64::consts::FRAC_PI_4] {
        window(b, &|x| sin_cos(x).0);
        window(b, &|x| -sin_cos(x).1 * b.signum());
    }
    // cos decreasing through pi/2 and 3 pi/2 - 2 pi, where the reduction switches between its
    // short and its exact path (|remainder| = 2^-10)
    for b in [FRAC_PI_2 - 9.765625e-4, FRAC_PI_2 + 9.765625e-4] {
        window(b, &|x| -sin_cos(x).1);
        window(-b, &|x| sin_cos(x).1);
    }
}

/// tanh is exactly +-1 from 19.0625 on, and below 1 up to the last double under
/// 55 ln 2 / 2 = 19.06154746539849 (where the correctly rounded tanh first reaches 1).
#[test]
fn tanh_saturates_exactly_at_the_f64_rounding_point() {
    let mut g = SplitMix(202);
    for _ in 0..100_000 {
        let x = g.uniform(SATURATION, 1e300);
        assert_eq!(tanh(x), 1.0);
        assert_eq!(tanh(-x), -1.0);
    }
    let below_one = 1.0 - f64::EPSILON / 2.0;
    assert_eq!(tanh(19.0615), below_one);
    assert_eq!(tanh(19.06154), below_one);
    assert_eq!(tanh(19.0616), 1.0);
}

/// The bits are the same on every platform and compiler (the operations are plain IEEE-754
/// f64 arithmetic, no FMA contraction, no library call on |x| <= 2^20): a digest of 600,000
/// results over every range, pinned to the value this code gives. A change of any result bit
/// fails it; after a deliberate change of the algorithm, print the new digest and re-pin it.
#[test]
fn result_bits_are_pinned() {
    let mut g = SplitMix(203);
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    let mut mix = |v: f64| {
        h = (h ^ v.to_bits()).wrapping_mul(0x0000_0100_0000_01b3);
    };
    for i in 0..200_000 {
        let x = match i % 4 {
            0 => g.uniform(-4.0, 4.0),
            1 => g.uniform(-25.0, 25.0),
            // sign, exponent 2^-34 ..= 2^19 and mantissa from the bits (no libm in the arguments)
            2 => {
                let r = g.next_u64();
                f64::from_bits(
                    (r & (1 << 63))
                        | ((1023 - 34 + (r >> 52 & 63) % 54) << 52)
                        | (r & ((1 << 52) - 1)),
                )
            }
            _ => g.uniform(-1.0, 1.0),
        };
        let (s, c) = sin_cos(x);
        mix(s);
        mix(c);
        mix(tanh(x));
    }
    println!("digest {h:#018x}");
    assert_eq!(h, PINNED, "digest {h:#018x}");
}

const PINNED: u64 = 0xb456_928d_2e6e_9f87;
