//! Virtual boundaries: workspace half-planes and a minimum distance between the two tips.
//!
//! Each boundary has a signed distance `d` (> 0 on the allowed side). Inside the safety band
//! `d < safety_distance` two things act on the tip, in task space (then mapped by `J^T`):
//!
//! 1. a repulsive spring-damper barrier along the boundary normal
//!    `f = min(f_max, k (d_s - d)^2 / d_s + c w max(0, -d'))`, with `w = (d_s - d)/d_s`
//!    clamped to `[0, 1]` — smooth (C1 at `d = d_s`), bounded, and only damping approach;
//! 2. a command filter: the component of the controller's other task-space commands that
//!    pushes *towards* the boundary is scaled by `1 - w`, so at the boundary (`w = 1`) the
//!    controller can no longer push the tip across it, whatever its gains or references.
//!
//! Distances are reported; the nearest one per arm is an output.

/// A half-plane `{p : normal.p >= offset}` (the allowed side); `normal` need not be unit.
#[derive(Debug, Clone, PartialEq)]
pub struct HalfPlane {
    pub normal: [f64; 2],
    pub offset: f64,
}

impl HalfPlane {
    /// Allowed side `z >= z_min`.
    pub fn floor(z_min: f64) -> Self {
        HalfPlane { normal: [0.0, 1.0], offset: z_min }
    }
    /// Allowed side `z <= z_max`.
    pub fn ceiling(z_max: f64) -> Self {
        HalfPlane { normal: [0.0, -1.0], offset: -z_max }
    }
    /// Allowed side `y >= y_min`.
    pub fn left_wall(y_min: f64) -> Self {
        HalfPlane { normal: [1.0, 0.0], offset: y_min }
    }
    /// Allowed side `y <= y_max`.
    pub fn right_wall(y_max: f64) -> Self {
        HalfPlane { normal: [-1.0, 0.0], offset: -y_max }
    }

    /// Unit normal and signed distance of `p` (positive inside).
    pub fn distance(&self, p: [f64; 2]) -> ([f64; 2], f64) {
        let len = (self.normal[0] * self.normal[0] + self.normal[1] * self.normal[1]).sqrt();
        let n = [self.normal[0] / len, self.normal[1] / len];
        (n, n[0] * p[0] + n[1] * p[1] - self.offset / len)
    }
}

/// Virtual-boundary parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundaryParams {
    /// Master switch (distances are reported even when off).
    pub enabled: bool,
    /// Workspace half-planes. Default: `z <= 0.30`, `z >= -1.20`, `|y| <= 1.2` (a box
    /// around the 2 x 0.4 m arms that does not include the contact surface).
    pub half_planes: Vec<HalfPlane>,
    /// Minimum allowed distance between the two tips (m), default 0.10.
    pub min_tip_distance: f64,
    /// Width of the safety band (m), default 0.05.
    pub safety_distance: f64,
    /// Barrier stiffness `k` (N/m); the barrier force at the boundary is `k d_s`.
    /// Default 1000 (50 N at the boundary with the default band).
    pub stiffness: f64,
    /// Barrier damping `c` (N s/m) on approach velocity, default 100.
    pub damping: f64,
    /// Bound on the barrier force (N), default 60.
    pub max_force: f64,
}

impl Default for BoundaryParams {
    fn default() -> Self {
        BoundaryParams {
            enabled: true,
            half_planes: vec![
                HalfPlane::ceiling(0.30),
                HalfPlane::floor(-1.20),
                HalfPlane::left_wall(-1.2),
                HalfPlane::right_wall(1.2),
            ],
            min_tip_distance: 0.10,
            safety_distance: 0.05,
            stiffness: 1000.0,
            damping: 100.0,
            max_force: 60.0,
        }
    }
}

impl BoundaryParams {
    pub(crate) fn validate(&self) -> Result<(), String> {
        let v = [self.min_tip_distance, self.safety_distance, self.stiffness, self.damping, self.max_force];
        if v.iter().any(|x| !x.is_finite() || *x < 0.0) {
            return Err("boundaries: distances, gains and bounds must be finite and >= 0".into());
        }
        if self.safety_distance <= 0.0 {
            return Err("boundaries: safety_distance must be > 0".into());
        }
        for h in &self.half_planes {
            let len2 = h.normal[0] * h.normal[0] + h.normal[1] * h.normal[1];
            if !(len2 > 1e-24) || !len2.is_finite() || !h.offset.is_finite() {
                return Err("boundaries: half-plane normals must be finite and non-zero".into());
            }
        }
        Ok(())
    }
}

/// One active (or inactive) constraint on one tip.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Constraint {
    /// Unit normal pointing into the allowed side.
    pub n: [f64; 2],
    /// Signed distance (m).
    pub d: f64,
    /// Rate of change of the distance (m/s).
    pub dd: f64,
}

impl BoundaryParams {
    /// Activation `w in [0, 1]` of a constraint.
    pub(crate) fn activation(&self, d: f64) -> f64 {
        ((self.safety_distance - d) / self.safety_distance).clamp(0.0, 1.0)
    }

    /// Barrier force magnitude (>= 0) along the constraint normal.
    pub(crate) fn barrier(&self, c: &Constraint) -> f64 {
        let ds = self.safety_distance;
        if c.d >= ds {
            return 0.0;
        }
        let pen = (ds - c.d).min(2.0 * ds);
        let w = self.activation(c.d);
        let f = self.stiffness * pen * pen / ds + self.damping * w * (-c.dd).max(0.0);
        f.min(self.max_force)
    }
}
