//! Test helpers written for these tests: a seeded generator, ulp distances and
//! double-double arithmetic (Dekker's split product and Knuth's two-sum, no FMA).
#![allow(dead_code)]

/// SplitMix64 (Steele, Lea, Flood 2014): a fixed-seed stream of u64.
pub struct SplitMix(pub u64);

impl SplitMix {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform on [0, 1) with 53 random bits.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
    }
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// Standard normal by Box-Muller.
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.unit();
        let u2 = self.unit();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
    /// Log-uniform magnitude on [lo, hi) (lo > 0), random sign.
    pub fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let m = (lo.ln() + (hi.ln() - lo.ln()) * self.unit()).exp();
        if self.next_u64() & 1 == 0 {
            m
        } else {
            -m
        }
    }
}

/// Number of doubles strictly between a and b, plus one if they differ (+0 and -0 count as equal).
pub fn ulps(a: f64, b: f64) -> u64 {
    let key = |v: f64| {
        let b = v.to_bits() as i64;
        if b < 0 {
            i64::MIN - b
        } else {
            b
        }
    };
    key(a).abs_diff(key(b))
}

/// Spacing of the doubles at |v| (for |v| in [2^e, 2^(e+1)): 2^(e-52); subnormals included).
pub fn ulp_of(v: f64) -> f64 {
    let a = v.abs();
    f64::from_bits(a.to_bits() + 1) - a
}

/// A double-double hi + lo, |lo| <= ulp(hi)/2.
#[derive(Clone, Copy, Debug)]
pub struct Dd(pub f64, pub f64);

pub fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    Dd(s, (a - (s - bb)) + (b - bb))
}

/// Veltkamp's split: a = h + l with h, l of 26 bits.
fn split(a: f64) -> (f64, f64) {
    let c = 134_217_729.0 * a; // 2^27 + 1
    let h = c - (c - a);
    (h, a - h)
}

/// Dekker's product: p + e = a b exactly (no overflow/underflow here).
pub fn two_prod(a: f64, b: f64) -> Dd {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    Dd(p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

impl Dd {
    pub fn add(self, o: Dd) -> Dd {
        let s = two_sum(self.0, o.0);
        let t = self.1 + o.1 + s.1;
        two_sum(s.0, t)
    }
    pub fn neg(self) -> Dd {
        Dd(-self.0, -self.1)
    }
    pub fn mul(self, o: Dd) -> Dd {
        let p = two_prod(self.0, o.0);
        let t = p.1 + (self.0 * o.1 + self.1 * o.0);
        two_sum(p.0, t)
    }
    pub fn div(self, o: Dd) -> Dd {
        let q1 = self.0 / o.0;
        let r = self.add(o.mul(Dd(q1, 0.0)).neg());
        let q2 = r.0 / o.0;
        let r = r.add(o.mul(Dd(q2, 0.0)).neg());
        let q3 = r.0 / o.0;
        two_sum(q1, q2).add(Dd(q3, 0.0))
    }
    pub fn value(self) -> f64 {
        self.0 + self.1
    }
}

/// (v - reference) in units of ulp(v), with the reference in double-double.
pub fn ulp_error(v: f64, reference: Dd) -> f64 {
    Dd(v, 0.0).add(reference.neg()).value() / ulp_of(v)
}
