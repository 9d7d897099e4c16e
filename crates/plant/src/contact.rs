//! Tip contact with a moving, tilted planar surface, and the force-sensor model.

use hydroarm_elementary::{sin_cos, tanh};
use nalgebra::Vector2;

/// A planar surface (a line in the Y-Z plane) and its penalty contact law.
///
/// Geometry: at t = 0 the line passes through `(0, offset)`; tangent `t = (cos tilt, sin tilt)`,
/// normal (pointing into the water side) `n = (-sin tilt, cos tilt)`. It translates with
/// `velocity_normal n + velocity_tangential t`.
///
/// Normal force (Hunt & Crossley 1975, linear-spring form): with penetration
/// `delta = (P(t) - p_tip) . n > 0`, `F_n = max(0, K_e delta (1 + lambda d delta/dt))`. It never
/// pulls and is continuous at first touch. Tangential force: smoothed Coulomb friction
/// `F_t = -mu F_n tanh(v_slip / v_eps)` with the slip velocity of the tip relative to the surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Surface {
    /// Contact on/off.
    pub enabled: bool,
    /// Tilt angle, rad (Table 2 scenario: 10 deg).
    pub tilt: f64,
    /// Z where the surface crosses Y = 0 at t = 0, m. The default -0.70 m puts both shoulders
    /// (0.72 m and 0.66 m from the tilted line) within the 0.80 m reach of the arms.
    pub offset: f64,
    /// Surface velocity along its normal, m/s.
    pub velocity_normal: f64,
    /// Surface velocity along its tangent, m/s (paper Sec. 5: -0.2).
    pub velocity_tangential: f64,
    /// Contact stiffness K_e, N/m (Table 2 scenario: 1e4; a fouled steel surface with compliance).
    pub stiffness: f64,
    /// Hunt-Crossley damping lambda, s/m. 3 s/m gives about 10 % of critical damping at the
    /// Table 2 scenario's 10 N static load (equivalent damping K_e lambda delta = 30 N s/m against a
    /// tip effective mass of a few kg); our choice, "small damping".
    pub hc_damping: f64,
    /// Friction coefficient mu (Table 2 scenario: 0.3).
    pub friction: f64,
    /// Friction smoothing velocity v_eps, m/s.
    pub friction_eps: f64,
}

impl Default for Surface {
    fn default() -> Self {
        Surface {
            enabled: true,
            tilt: 10f64.to_radians(),
            offset: -0.70,
            velocity_normal: 0.0,
            velocity_tangential: -0.2,
            stiffness: 1e4,
            hc_damping: 3.0,
            friction: 0.3,
            friction_eps: 0.01,
        }
    }
}

/// Contact state of one tip.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactState {
    /// Normal force (>= 0), N.
    pub f_n: f64,
    /// Tangential force along the surface tangent, N.
    pub f_t: f64,
    /// In contact (penetration > 0).
    pub in_contact: bool,
    /// Penetration, m (0 when out of contact).
    pub penetration: f64,
    /// Penetration rate, m/s.
    pub penetration_rate: f64,
    /// Slip velocity of the tip relative to the surface along the tangent, m/s.
    pub slip: f64,
    /// Force on the tip, world (Y, Z), N.
    pub force: Vector2<f64>,
}

impl Surface {
    /// Unit normal (into the water side).
    pub fn normal(&self) -> Vector2<f64> {
        let (s, c) = sin_cos(self.tilt);
        Vector2::new(-s, c)
    }
    /// Unit tangent.
    pub fn tangent(&self) -> Vector2<f64> {
        let (s, c) = sin_cos(self.tilt);
        Vector2::new(c, s)
    }
    /// Surface velocity (world).
    pub fn velocity(&self) -> Vector2<f64> {
        self.normal() * self.velocity_normal + self.tangent() * self.velocity_tangential
    }
    /// A point of the surface at time t.
    pub fn point(&self, t: f64) -> Vector2<f64> {
        Vector2::new(0.0, self.offset) + self.velocity() * t
    }
    /// Signed distance of point p above the surface at time t (negative = penetration).
    pub fn distance(&self, t: f64, p: Vector2<f64>) -> f64 {
        (p - self.point(t)).dot(&self.normal())
    }

    /// Unit normal, unit tangent and velocity together (constant: compute once, pass to
    /// [`Surface::contact_in`]).
    pub fn frame(&self) -> SurfaceFrame {
        let (normal, tangent, velocity) = (self.normal(), self.tangent(), self.velocity());
        SurfaceFrame { normal, tangent, velocity, normal_speed: normal.dot(&velocity), tangential_speed: tangent.dot(&velocity) }
    }

    /// Contact law for a tip at `p` moving with `v` at time `t`.
    pub fn contact(&self, t: f64, p: Vector2<f64>, v: Vector2<f64>) -> ContactState {
        self.contact_in(&self.frame(), t, p, v)
    }

    /// [`Surface::contact`] with this surface's precomputed [`Surface::frame`]: penetration
    /// `delta = -(p - p_s(t)) . n`, Hunt-Crossley normal force
    /// `F_n = max(0, K_e delta (1 + c_hc delta'))`, smoothed Coulomb friction
    /// `F_t = -mu F_n tanh(slip / eps)` (the module docs).
    #[inline]
    pub fn contact_in(&self, f: &SurfaceFrame, t: f64, p: Vector2<f64>, v: Vector2<f64>) -> ContactState {
        if !self.enabled {
            return ContactState::default();
        }
        let n = f.normal;
        let tg = f.tangent;
        let delta = -(p - (Vector2::new(0.0, self.offset) + f.velocity * t)).dot(&n);
        if delta <= 0.0 {
            return ContactState::default();
        }
        let vrel = v - f.velocity;
        let ddelta = -vrel.dot(&n);
        let f_n = (self.stiffness * delta * (1.0 + self.hc_damping * ddelta)).max(0.0);
        let slip = vrel.dot(&tg);
        let f_t = -self.friction * f_n * tanh(slip / self.friction_eps);
        ContactState {
            f_n,
            f_t,
            in_contact: true,
            penetration: delta,
            penetration_rate: ddelta,
            slip,
            force: n * f_n + tg * f_t,
        }
    }
}

/// A surface's unit normal and tangent and its velocity (world), see [`Surface::frame`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceFrame {
    pub normal: Vector2<f64>,
    pub tangent: Vector2<f64>,
    pub velocity: Vector2<f64>,
    /// `n . v_s`: the power of a unit normal contact force on the moving surface.
    pub normal_speed: f64,
    /// `t . v_s`: the power of a unit tangential contact force.
    pub tangential_speed: f64,
}

/// Force sensor: first-order low-pass with cut-off `bandwidth_hz` (infinite = ideal), a
/// constant bias and seeded Gaussian white noise of standard deviation `noise_std` added to
/// each output sample. Ideal by default.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForceSensor {
    /// Cut-off frequency, Hz (`f64::INFINITY` = no filter).
    pub bandwidth_hz: f64,
    /// Bias added to the normal reading, N.
    pub bias_n: f64,
    /// Bias added to the tangential reading, N.
    pub bias_t: f64,
    /// Noise standard deviation, N.
    pub noise_std: f64,
    /// PRNG seed.
    pub seed: u64,
}

impl Default for ForceSensor {
    fn default() -> Self {
        ForceSensor { bandwidth_hz: f64::INFINITY, bias_n: 0.0, bias_t: 0.0, noise_std: 0.0, seed: 1 }
    }
}

impl ForceSensor {
    /// Filter rate omega_c = 2 pi f_c (0 when ideal).
    pub fn omega(&self) -> f64 {
        if self.bandwidth_hz.is_finite() {
            2.0 * std::f64::consts::PI * self.bandwidth_hz
        } else {
            0.0
        }
    }
    /// Ideal (no filter).
    pub fn is_ideal_filter(&self) -> bool {
        !self.bandwidth_hz.is_finite()
    }
}

/// SplitMix64 generator (Steele, Lea & Flood 2014) with Box-Muller normals: small,
/// deterministic, state is one u64.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SplitMix64 {
    pub state: u64,
}

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        SplitMix64 { state: seed }
    }
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in (0, 1].
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 1.0) * (1.0 / (1u64 << 53) as f64)
    }
    /// Two independent standard normals (Box-Muller).
    pub fn normal_pair(&mut self) -> (f64, f64) {
        let u1 = self.uniform();
        let u2 = self.uniform();
        let r = (-2.0 * u1.ln()).sqrt();
        let (s, c) = (2.0 * std::f64::consts::PI * u2).sin_cos();
        (r * c, r * s)
    }
}
