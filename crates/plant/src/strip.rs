//! Morison strip drag and skin friction of one link from its kinematics: the law the plant
//! integrates along its links ([`crate::multibody::Multibody::apply_hydrodynamics`] uses
//! [`drag_per_length`]) and the wrench an external hydrodynamics unit computes from the
//! plant's link outputs ([`StripDrag::link_wrench`], used by `LinkHydrodynamics.fmu`).
//!
//! Per unit length (DNV-RP-C205 Sec. 6.2; Morison et al. 1950), with `v_r = v - u` the
//! velocity of the strip relative to the local water, `n` the link normal, `a` its axis:
//! `f = -1/2 rho C_d D |v_rn| v_rn n - 1/2 rho C_f pi D |v_rt| v_rt a`.

use crate::chain::LinkParams;
use crate::plant::ExternalWrench;
use crate::water::WaterField;
use nalgebra::Vector2;

type V2 = Vector2<f64>;

/// Kinematics of a link at its mid-length point, where its wrench input acts (world frame,
/// components (Y, Z); angles in the phi sense of paper Eq. 11-12, from +Z towards +Y).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LinkKinematics {
    /// Mid-length point, m.
    pub position: V2,
    /// Absolute link angle phi, rad: the link points along `(sin phi, cos phi)`.
    pub phi: f64,
    /// Velocity of the mid-length point, m/s.
    pub velocity: V2,
    /// d phi / dt, rad/s.
    pub omega: f64,
}

impl LinkKinematics {
    /// Unit vector along the link, `(sin phi, cos phi)` (paper Eq. 11-12).
    pub fn axis(&self) -> V2 {
        V2::new(self.phi.sin(), self.phi.cos())
    }

    /// Velocity of the link point at offset `r` from the mid-length point:
    /// `v + omega (r_z, -r_y)` (rigid planar motion in the phi sense).
    pub fn point_velocity(&self, r: V2) -> V2 {
        self.velocity + V2::new(r.y, -r.x) * self.omega
    }
}

/// The coefficients `(1/2 rho C_d D, 1/2 rho C_f pi D)` of [`drag_per_length`], each 0 when
/// its family is off.
#[inline]
pub fn drag_coefficients(l: &LinkParams, rho: f64, drag: bool, skin_friction: bool) -> (f64, f64) {
    let cn = if drag { 0.5 * rho * l.c_d * l.diameter } else { 0.0 };
    let ct = if skin_friction { 0.5 * rho * l.c_f * std::f64::consts::PI * l.diameter } else { 0.0 };
    (cn, ct)
}

/// Morison normal drag plus skin friction per unit length (module docs), for link axis `ax`,
/// normal `nm = (cos phi, -sin phi)`, relative velocity `vr` and the coefficients of
/// [`drag_coefficients`].
#[inline]
pub fn drag_per_length(ax: V2, nm: V2, vr: V2, cn: f64, ct: f64) -> V2 {
    let vn = nm.dot(&vr);
    let vt = ax.dot(&vr);
    nm * (-cn * vn.abs() * vn) + ax * (-ct * vt.abs() * vt)
}

/// The strip integral of [`drag_per_length`] along a link by Gauss-Legendre quadrature (the
/// plant's rule, [`crate::quadrature::gauss_legendre`]); nodes computed once.
#[derive(Debug, Clone)]
pub struct StripDrag {
    x: Vec<f64>,
    w: Vec<f64>,
}

impl StripDrag {
    /// A rule of `points` Gauss-Legendre points per link (at least 1).
    pub fn new(points: usize) -> Self {
        let (x, w) = crate::quadrature::gauss_legendre(points.max(1));
        StripDrag { x, w }
    }

    /// Number of quadrature points.
    pub fn points(&self) -> usize {
        self.x.len()
    }

    /// Normal drag and skin friction on link `l` with kinematics `k` in water of density
    /// `rho` moving as `water` at time `t`, as the wrench at the mid-length point that the
    /// plant's `A.link[i].wrench.*` inputs take: the resultant force, and the moment about
    /// world +X (`M_x = -M_phi`, `M_phi = sum r_z f_y - r_y f_z` over the strips at offset
    /// `r` from the mid-length point). `drag` and `skin_friction` select the families.
    #[allow(clippy::too_many_arguments)]
    pub fn link_wrench<W: WaterField + ?Sized>(
        &self,
        l: &LinkParams,
        rho: f64,
        k: &LinkKinematics,
        t: f64,
        water: &W,
        drag: bool,
        skin_friction: bool,
    ) -> ExternalWrench {
        let (cn, ct) = drag_coefficients(l, rho, drag, skin_friction);
        let (sn, cs) = k.phi.sin_cos();
        let ax = V2::new(sn, cs);
        let nm = V2::new(cs, -sn);
        let mut force = V2::zeros();
        let mut m_phi = 0.0;
        for (x, w) in self.x.iter().zip(&self.w) {
            let r = ax * (0.5 * l.length * x);
            let wl = 0.5 * l.length * w;
            let p = k.position + r;
            let vr = k.point_velocity(r) - water.velocity(t, p);
            let f = drag_per_length(ax, nm, vr, cn, ct) * wl;
            force += f;
            m_phi += r.y * f.x - r.x * f.y;
        }
        ExternalWrench { fy: force.x, fz: force.y, mx: -m_phi }
    }
}
