//! Task frame of the contact surface.
//!
//! The surface is a line in the Y-Z plane with tilt `alpha` (rad): tangent
//! `t = (cos alpha, sin alpha)` and normal `n = (-sin alpha, cos alpha)` (`[y, z]`), so that
//! `alpha = 0` is a horizontal floor below the arms with `n = +Z` pointing out of the
//! surface towards the arms (use `alpha = pi` for a ceiling, `alpha = -pi/2` for a wall at
//! +Y, ...). As in `hydroarm-plant`'s `Surface`, `offset` is the Z at which the line crosses
//! Y = 0 at t = 0, and the line translates along n at `normal_velocity`:
//! `{p : n.p = offset cos(alpha) + normal_velocity t}`. The surface material
//! slides along `t` at `tangential_velocity` (Table 2: -0.2 m/s); this does not move the
//! line but sets the friction direction and the relative velocity of the contact point.
//!
//! Task coordinates of a point `p`: normal `x_n = n.p - offset(t)` (> 0 on the free side),
//! tangential `s = t.p`. Forces: `F_n >= 0` is the compressive normal force (the surface
//! pushes the tip along +n), `F_t` the tangential component along `t` of the force of the
//! surface on the tip, both as measured by the tip force sensor.
use hydroarm_elementary::sin_cos;

/// The contact surface as the controller knows it.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceParams {
    /// Tilt angle (rad), default 10 deg (Table 2 scenario).
    pub alpha: f64,
    /// Z where the line crosses Y = 0 at t = 0 (m), default -0.70 (the plant's default).
    pub offset: f64,
    /// Velocity of the line along its normal (m/s), default 0.
    pub normal_velocity: f64,
    /// Sliding velocity of the surface material along `t` (m/s), default -0.2.
    pub tangential_velocity: f64,
    /// `(sin alpha, cos alpha)` of the last `alpha` asked for (a sample uses them a dozen times).
    pub trig: TrigCache,
}

/// `(sin, cos)` of an angle, recomputed only when the angle's bits change. Never part of a
/// comparison (`==` is always true), so it does not change what two parameter sets compare.
#[derive(Debug, Clone, Default)]
pub struct TrigCache(std::cell::Cell<Option<(u64, f64, f64)>>);

impl PartialEq for TrigCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl TrigCache {
    /// `sin_cos(angle)`, cached: the hit inlined where it is asked for, the computation
    /// out of line.
    #[inline]
    pub fn sin_cos(&self, angle: f64) -> (f64, f64) {
        match self.0.get() {
            Some((bits, s, c)) if bits == angle.to_bits() => (s, c),
            _ => self.recompute(angle),
        }
    }

    #[cold]
    #[inline(never)]
    fn recompute(&self, angle: f64) -> (f64, f64) {
        let (s, c) = sin_cos(angle);
        self.0.set(Some((angle.to_bits(), s, c)));
        (s, c)
    }
}

impl Default for SurfaceParams {
    fn default() -> Self {
        SurfaceParams {
            alpha: 10f64.to_radians(),
            offset: -0.70,
            normal_velocity: 0.0,
            tangential_velocity: -0.2,
            trig: TrigCache::default(),
        }
    }
}

impl SurfaceParams {
    pub(crate) fn validate(&self) -> Result<(), String> {
        if [self.alpha, self.offset, self.normal_velocity, self.tangential_velocity]
            .iter()
            .any(|v| !v.is_finite())
        {
            return Err("surface: parameters must be finite".into());
        }
        Ok(())
    }

    /// Unit normal `n` (out of the surface, towards the free side).
    pub fn normal(&self) -> [f64; 2] {
        let (s, c) = self.trig.sin_cos(self.alpha);
        [-s, c]
    }

    /// Unit tangent `t`.
    pub fn tangent(&self) -> [f64; 2] {
        let (s, c) = self.trig.sin_cos(self.alpha);
        [c, s]
    }

    /// Signed distance of the line from the origin along `n` at time `t`.
    pub fn offset_at(&self, t: f64) -> f64 {
        self.offset * self.trig.sin_cos(self.alpha).1 + self.normal_velocity * t
    }

    /// Task coordinates `(x_n, s)` of point `p` at time `t`.
    pub fn to_task(&self, p: [f64; 2], t: f64) -> (f64, f64) {
        (dot(self.normal(), p) - self.offset_at(t), dot(self.tangent(), p))
    }

    /// World point of task coordinates `(x_n, s)` at time `t`.
    pub fn to_world(&self, xn: f64, s: f64, t: f64) -> [f64; 2] {
        let n = self.normal();
        let tg = self.tangent();
        let h = xn + self.offset_at(t);
        [h * n[0] + s * tg[0], h * n[1] + s * tg[1]]
    }

    /// World vector of task components `(along n, along t)`.
    pub fn vec_to_world(&self, vn: f64, vt: f64) -> [f64; 2] {
        let n = self.normal();
        let tg = self.tangent();
        [vn * n[0] + vt * tg[0], vn * n[1] + vt * tg[1]]
    }
}

pub(crate) fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The cached sine and cosine follow a changed tilt (a tunable or a new scenario).
    #[test]
    fn frame_follows_a_changed_tilt() {
        let mut s = SurfaceParams::default();
        for alpha in [0.1745, 0.5, -1.2, 0.5] {
            let _ = s.normal();
            s.alpha = alpha;
            let (n, t) = (s.normal(), s.tangent());
            println!("alpha {alpha}: n {n:?}, t {t:?}");
            assert_eq!(n, [-alpha.sin(), alpha.cos()]);
            assert_eq!(t, [alpha.cos(), alpha.sin()]);
            assert_eq!(s.offset_at(0.0), s.offset * alpha.cos());
        }
        assert_eq!(s.clone(), SurfaceParams { alpha: 0.5, ..SurfaceParams::default() });
    }
}
