//! Morison strip theory on one rigid link (DNV-RP-C205 Sec. 6.2; Morison et al. 1950): the
//! load per unit length at arc length `s` from the joint is
//! `f(s) = -1/2 rho C_d D |v_n| v_n n - 1/2 rho C_f pi D |v_t| v_t a + rho A du/dt + C_a rho A (du/dt . n) n`
//! with `v_r = v - u` the velocity relative to the local water, `v_n = n . v_r`,
//! `v_t = a . v_r`, `A = pi D^2/4`; the last two terms are the Froude-Krylov and the
//! flow-acceleration added-mass forces (the body-acceleration part of the added mass is in
//! the mass matrix). [`strip_load`] integrates it in closed form when the water is uniform
//! over the link, [`strip_load_quadrature`] by Gauss-Legendre quadrature for any field.
//!
//! Closed form: on a rigid link turning at `omega`, the point velocity is
//! `v(s) = v(0) + omega s n`, so in uniform water `v_n(s) = a + b s` with `a = n . v_r(0)`,
//! `b = omega`, and `v_t` is constant along the link. With `g(x) = |x| x` the force, the
//! moment about the joint and the drag power need `J0 = int_0^L g(a + b s) ds`,
//! `J1 = int_0^L s g(a + b s) ds` and `J3 = int_0^L |a + b s|^3 ds`; on each interval where
//! `a + b s` keeps its sign `sigma` (split at the root `s* = -a/b`) these are the polynomials
//! `sigma int (a + b s)^k s^m ds` integrated exactly.

use crate::chain::LinkParams;
use crate::multibody::{moment, point_force, point_velocity, V2, V3};
use crate::water::WaterField;
use std::f64::consts::PI;

/// Position, axis and velocity of one rigid link, world frame (Y, Z).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkKinematics {
    /// Joint point (s = 0), m.
    pub joint: V2,
    /// Unit axis `a = (sin phi, cos phi)` from the joint towards the tip.
    pub axis: V2,
    /// Unit normal `n = (cos phi, -sin phi)`.
    pub normal: V2,
    /// Planar spatial velocity `(omega, v_Oy, v_Oz)` (see [`crate::multibody`]).
    pub velocity: V3,
}

/// Resultant strip load on a link.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StripLoad {
    /// Spatial force `(n_O, F_y, F_z)` about the world origin (drag, skin friction and
    /// Froude-Krylov together).
    pub wrench: V3,
    /// Power of the normal drag and skin friction on the link, `int f_drag . v ds`, W.
    pub drag_power: f64,
    /// Power of the Froude-Krylov and flow-acceleration forces, W.
    pub froude_krylov_power: f64,
}

/// Antiderivatives from 0 of `(a + b s)^2`, `s (a + b s)^2` and `(a + b s)^3`, at `s`.
#[inline]
fn antiderivatives(a: f64, b: f64, s: f64) -> [f64; 3] {
    let (aa, ab, bb) = (a * a, a * b, b * b);
    let (s2, s3) = (s * s, s * s * s);
    let s4 = s2 * s2;
    [aa * s + ab * s2 + bb * s3 / 3.0, 0.5 * aa * s2 + 2.0 / 3.0 * ab * s3 + 0.25 * bb * s4, a * aa * s + 1.5 * aa * b * s2 + a * bb * s3 + 0.25 * b * bb * s4]
}

/// `(J0, J1, J3)` of the module docs for `v_n(s) = a + b s` on `[0, L]`, exact: with `F` the
/// antiderivatives of the powers of `a + b s`, `sigma F(L)` without a sign change, and
/// `sigma_1 F(s*) + sigma_2 (F(L) - F(s*))` with a root `s*` inside (`sigma_2 = -sigma_1`).
pub fn normal_drag_integrals(a: f64, b: f64, length: f64) -> (f64, f64, f64) {
    let sign = |x: f64| if x > 0.0 { 1.0 } else if x < 0.0 { -1.0 } else { 0.0 };
    // b = 0 gives an infinite or NaN root, never inside the link
    let root = -a / b;
    let fl = antiderivatives(a, b, length);
    if root > 0.0 && root < length {
        let (s1, fr) = (sign(a), antiderivatives(a, b, root));
        let j = |k: usize| 2.0 * s1 * fr[k] - s1 * fl[k];
        (j(0), j(1), j(2))
    } else {
        let s = sign(a + b * (0.5 * length));
        (s * fl[0], s * fl[1], s * fl[2])
    }
}

/// Strip load of link `l` in water of uniform velocity `u` and acceleration `du` over the
/// link, in closed form (module docs): `F = -c_n J0 n - c_t |v_t| v_t L a + f_FK L`,
/// `n_O = n_O(joint, F) - c_n J1 + n_O(a, f_FK) L^2/2` (the moment of `n` about the joint
/// along `a` is 1), drag power `-c_n J3 - c_t |v_t|^3 L + F_drag . u`, Froude-Krylov power
/// `f_FK . (v(0) L + omega n L^2/2)`, with `c_n = 1/2 rho C_d D`, `c_t = 1/2 rho C_f pi D`.
pub fn strip_load(l: &LinkParams, rho: f64, k: &LinkKinematics, u: V2, du: V2) -> StripLoad {
    let (ax, nm, v) = (k.axis, k.normal, k.velocity);
    let ll = l.length;
    let cn = 0.5 * rho * l.c_d * l.diameter;
    let ct = 0.5 * rho * l.c_f * PI * l.diameter;
    let area = l.area();
    let v0 = point_velocity(&v, k.joint);
    let vr0 = v0 - u;
    let vt = ax.dot(&vr0);
    let (j0, j1, j3) = normal_drag_integrals(nm.dot(&vr0), v[0], ll);
    let ft = -ct * vt.abs() * vt * ll;
    let fdrag = nm * (-cn * j0) + ax * ft;
    let ff = du * (rho * area) + nm * (l.c_a * rho * area * du.dot(&nm));
    let f = fdrag + ff * ll;
    let n_o = moment(k.joint, f) + moment(ax, nm) * (-cn * j1) + moment(ax, ff) * (0.5 * ll * ll);
    StripLoad {
        wrench: V3::new(n_o, f.x, f.y),
        drag_power: -cn * j3 - ct * vt.abs() * vt * vt * ll + fdrag.dot(&u),
        froude_krylov_power: ff.dot(&(v0 * ll + nm * (v[0] * 0.5 * ll * ll))),
    }
}

/// Strip load of link `l` in any water field at time `t` by Gauss-Legendre quadrature with
/// nodes `x` and weights `w` on [-1, 1] (exact for uniform water while `v_n` keeps its sign
/// along the link; the kink of `|v_n| v_n` at a sign change limits its accuracy).
pub fn strip_load_quadrature<W: WaterField + ?Sized>(
    l: &LinkParams,
    rho: f64,
    k: &LinkKinematics,
    water: &W,
    t: f64,
    x: &[f64],
    w: &[f64],
) -> StripLoad {
    let (p0, ax, nm, v) = (k.joint, k.axis, k.normal, k.velocity);
    let cn = 0.5 * rho * l.c_d * l.diameter;
    let ct = 0.5 * rho * l.c_f * PI * l.diameter;
    let area = l.area();
    let mut out = StripLoad::default();
    for (x, w) in x.iter().zip(w) {
        let sl = 0.5 * l.length * (x + 1.0);
        let wl = 0.5 * l.length * w;
        let p = p0 + ax * sl;
        let vp = point_velocity(&v, p);
        let (u, du) = water.kinematics(t, p);
        let vr = vp - u;
        let vn = nm.dot(&vr);
        let vt = ax.dot(&vr);
        let fd = nm * (-cn * vn.abs() * vn) + ax * (-ct * vt.abs() * vt);
        let ff = du * (rho * area) + nm * (l.c_a * rho * area * du.dot(&nm));
        out.wrench += point_force(p, (fd + ff) * wl);
        out.drag_power += wl * fd.dot(&vp);
        out.froude_krylov_power += wl * ff.dot(&vp);
    }
    out
}
