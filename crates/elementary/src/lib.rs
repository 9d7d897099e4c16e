//! Deterministic sin/cos and tanh (docs to follow).

mod hyperbolic;
mod trig;

pub use hyperbolic::{tanh, SATURATION, SMALL};
pub use trig::{sin_cos, REDUCTION_LIMIT};

/// Knuth's two-sum: `s + e == a + b` exactly, `s` the rounded sum (any magnitudes).
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

/// Number of doubles between a and b (0 when equal, also +0 against -0).
#[cfg(test)]
fn ulp_distance(a: f64, b: f64) -> u64 {
    let key = |v: f64| {
        let b = v.to_bits() as i64;
        if b < 0 { i64::MIN - b } else { b }
    };
    key(a).abs_diff(key(b))
}
