//! `sin_cos_pair` and `sin_cos_small` against `sin_cos`, bit for bit: every lane of every pair
//! drawn from the plant's ranges, the branch points of the scalar code (tiny, near a
//! multiple of pi/2, the reduction limit, non-finite) and pairs mixing them.
mod common;
use common::SplitMix;
use hydroarm_elementary::{sin_cos, sin_cos_pair, sin_cos_small, REDUCTION_LIMIT};
use std::f64::consts::FRAC_PI_2;

fn bits(v: (f64, f64)) -> (u64, u64) {
    (v.0.to_bits(), v.1.to_bits())
}

/// Arguments of every kind the scalar `sin_cos` tells apart.
fn argument(rng: &mut SplitMix) -> f64 {
    match rng.next_u64() % 9 {
        0 | 1 | 2 => rng.uniform(-4.0, 4.0),
        3 => rng.log_uniform(1e-12, REDUCTION_LIMIT),
        // within 2^-10 of a multiple of pi/2 (the scalar code's exact reduction)
        4 => (rng.next_u64() % 2001) as f64 * FRAC_PI_2 - 1000.0 * FRAC_PI_2 + rng.uniform(-1e-3, 1e-3),
        5 => rng.log_uniform(1e-320, 1e-7),
        6 => rng.log_uniform(REDUCTION_LIMIT * 0.999, 1e300),
        7 => [0.0, -0.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, REDUCTION_LIMIT, -REDUCTION_LIMIT, 7.450580596923828e-9, f64::MIN_POSITIVE]
            [(rng.next_u64() % 9) as usize],
        _ => f64::from_bits(rng.next_u64()),
    }
}

#[test]
fn pair_lanes_are_the_scalar_sin_cos_bit_for_bit() {
    let mut rng = SplitMix(0x5eed_0f_5a1f);
    let (mut both_usual, mut total) = (0, 0);
    for _ in 0..400_000 {
        let x = [argument(&mut rng), argument(&mut rng)];
        let pair = sin_cos_pair(x);
        for (lane, &xi) in x.iter().enumerate() {
            assert_eq!(bits(pair[lane]), bits(sin_cos(xi)), "lane {lane} of sin_cos_pair({x:?})");
        }
        total += 1;
        both_usual += x.iter().all(|v| (1e-8..1e6).contains(&v.abs())) as usize;
    }
    // both kinds of pairs were met: the vector path and the scalar fallback
    assert!(both_usual > total / 4 && both_usual < total, "{both_usual} of {total} pairs in the usual range");
}

#[test]
fn pair_of_link_angles_in_every_quadrant() {
    // each quadrant in each lane, with the other lane in every quadrant too
    for i in 0..4 {
        for j in 0..4 {
            for d in [-0.7, -0.3, 0.01, 0.2, 0.6] {
                let x = [i as f64 * FRAC_PI_2 + d, -(j as f64) * FRAC_PI_2 - d];
                let pair = sin_cos_pair(x);
                assert_eq!(bits(pair[0]), bits(sin_cos(x[0])), "{x:?}");
                assert_eq!(bits(pair[1]), bits(sin_cos(x[1])), "{x:?}");
            }
        }
    }
}

#[test]
fn small_angle_path_is_the_scalar_sin_cos_bit_for_bit() {
    let mut rng = SplitMix(0x5a11_a4c1e);
    let check = |x: f64| assert_eq!(bits(sin_cos_small(x)), bits(sin_cos(x)), "sin_cos_small({x:e})");
    for _ in 0..400_000 {
        check(rng.uniform(-0.8, 0.8));
        check(rng.log_uniform(1e-12, 0.8));
        check(argument(&mut rng));
    }
    // around the threshold 0.78 and the tiny bound 2^-27, both signs
    for base in [0.78f64, 7.450580596923828e-9, std::f64::consts::FRAC_PI_4] {
        let mut x = base;
        for _ in 0..2000 {
            check(x);
            check(-x);
            x = f64::from_bits(x.to_bits() - 1);
        }
    }
    for x in [0.0, -0.0, f64::NAN, f64::INFINITY, f64::MIN_POSITIVE] {
        check(x);
    }
}
