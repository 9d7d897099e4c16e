//! The plant's argument distributions, shared by the bench and the call_cost example:
//! link angles uniform on [-4, 4] rad; joint friction tanh(qd / eps) with eps = 0.01 and
//! qd ~ N(0, 0.5) rad/s; the contact's smooth Coulomb law tanh(slip / eps) with eps = 0.01
//! and slip ~ N(0, 0.05) m/s; and the two inner tanh ranges on their own.

/// SplitMix64 uniform on [0, 1).
struct Stream(u64);

impl Stream {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
    }
    fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.unit();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * self.unit()).cos()
    }
}

pub const N: usize = 1024;

/// Link angles for sin_cos.
pub fn angles() -> Vec<f64> {
    let mut s = Stream(1);
    (0..N).map(|_| -4.0 + 8.0 * s.unit()).collect()
}

/// (name, arguments) for tanh.
pub fn tanh_sets() -> Vec<(&'static str, Vec<f64>)> {
    let mut s = Stream(2);
    vec![
        (
            "joint_friction",
            (0..N).map(|_| 0.5 * s.normal() / 0.01).collect(),
        ),
        (
            "contact",
            (0..N).map(|_| 0.05 * s.normal() / 0.01).collect(),
        ),
        (
            "small_0.75",
            (0..N).map(|_| -0.75 + 1.5 * s.unit()).collect(),
        ),
        (
            "mid_0.75_19",
            (0..N).map(|_| 0.75 + 18.3 * s.unit()).collect(),
        ),
    ]
}
