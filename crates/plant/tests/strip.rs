//! The closed-form strip integral (`hydroarm_plant::strip::strip_load`) against an
//! independent fine quadrature of the Morison load per unit length (DNV-RP-C205 Sec. 6.2),
//! and the error of the 8-point Gauss-Legendre rule it replaces in uniform water.
//!
//! Reference: the per-metre load written out here, `f(s) = -c_n |v_n| v_n n - c_t |v_t| v_t a
//! + rho A du + C_a rho A (du . n) n` with `v(s) = v_joint + omega s n - u`, summed by a
//! composite 3-point Gauss rule over 4000 panels (exact on every panel without a sign change
//! of `v_n`; the one panel with the kink costs about `(L/4000)^3` relative).
use hydroarm_plant::multibody::{BaseDofs, Multibody};
use hydroarm_plant::quadrature::gauss_legendre;
use hydroarm_plant::strip::{strip_load, strip_load_quadrature, StripCoefficients, StripKinematics, StripLoad};
use hydroarm_plant::ForceFamilies;
use hydroarm_plant::{ArmModel, BasePose, Fluid, LinkParams, UniformCurrent, WaterField};
use nalgebra::{Vector2, Vector3};

const RHO: f64 = 1025.0;

struct Case {
    phi: f64,
    joint: Vector2<f64>,
    v_joint: Vector2<f64>,
    omega: f64,
    u: Vector2<f64>,
    du: Vector2<f64>,
}

fn kinematics(c: &Case) -> StripKinematics {
    let (sn, cs) = c.phi.sin_cos();
    // v_O = v_joint - omega (p_z, -p_y) (velocity of the body point at the origin)
    let v_o = c.v_joint - Vector2::new(c.joint.y, -c.joint.x) * c.omega;
    StripKinematics { joint: c.joint, axis: Vector2::new(sn, cs), normal: Vector2::new(cs, -sn), velocity: Vector3::new(c.omega, v_o.x, v_o.y) }
}

fn reference(l: &LinkParams, c: &Case) -> StripLoad {
    let (sn, cs) = c.phi.sin_cos();
    let (a, n) = (Vector2::new(sn, cs), Vector2::new(cs, -sn));
    let cn = 0.5 * RHO * l.c_d * l.diameter;
    let ct = 0.5 * RHO * l.c_f * std::f64::consts::PI * l.diameter;
    let area = std::f64::consts::PI * l.diameter * l.diameter / 4.0;
    let (x, w) = gauss_legendre(3);
    let panels = 4000;
    let h = l.length / panels as f64;
    let mut out = StripLoad::default();
    for k in 0..panels {
        for (x, w) in x.iter().zip(&w) {
            let s = h * (k as f64 + 0.5 * (x + 1.0));
            let ws = 0.5 * h * w;
            let p = c.joint + a * s;
            let v = c.v_joint + n * (c.omega * s);
            let vr = v - c.u;
            let (vn, vt) = (n.dot(&vr), a.dot(&vr));
            let fd = n * (-cn * vn.abs() * vn) + a * (-ct * vt.abs() * vt);
            let ff = c.du * (RHO * area) + n * (l.c_a * RHO * area * c.du.dot(&n));
            let f = fd + ff;
            out.wrench += Vector3::new(p.y * f.x - p.x * f.y, f.x, f.y) * ws;
            out.drag_power += ws * fd.dot(&v);
            out.froude_krylov_power += ws * ff.dot(&v);
        }
    }
    out
}

fn rel(got: &StripLoad, want: &StripLoad) -> f64 {
    let g = [got.wrench[0], got.wrench[1], got.wrench[2], got.drag_power, got.froude_krylov_power];
    let r = [want.wrench[0], want.wrench[1], want.wrench[2], want.drag_power, want.froude_krylov_power];
    let scale = r[..3].iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let pscale = r[3..].iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let ew = (0..3).map(|i| (g[i] - r[i]).abs()).fold(0.0, f64::max) / scale;
    let ep = (3..5).map(|i| (g[i] - r[i]).abs()).fold(0.0, f64::max) / pscale.max(1e-300);
    ew.max(ep)
}

/// A water field that does not declare itself uniform (the quadrature path).
struct Field(Vector2<f64>, Vector2<f64>);
impl WaterField for Field {
    fn velocity(&self, _t: f64, _p: Vector2<f64>) -> Vector2<f64> {
        self.0
    }
    fn acceleration(&self, _t: f64, _p: Vector2<f64>) -> Vector2<f64> {
        self.1
    }
}

fn cases() -> Vec<(Case, bool)> {
    let mut v = vec![];
    // (phi, joint, v_joint, omega, u, du, root): with a root s*, omega is set so that
    // v_n(s*) = 0 on the 0.4 m link
    let raw = [
        (0.3, [0.1, -0.4], [0.05, -0.02], 1.7, [0.5, 0.0], [0.4, 0.0], None),
        (2.2, [-0.2, -0.3], [0.3, 0.1], -0.8, [0.0, 0.0], [0.0, 0.0], Some(0.05)),
        (-1.1, [0.4, -0.7], [-0.1, 0.2], 0.35, [0.25, -0.05], [0.0, 0.79], Some(0.37)),
        (0.9, [0.0, -0.15], [0.0, 0.0], 2.5, [0.0, 0.0], [0.0, 0.0], None),
        (1.6, [0.25, -0.5], [0.2, -0.3], -0.05, [0.5, 0.0], [0.785, 0.0], Some(0.2)),
        (-2.7, [-0.35, -0.6], [0.6, 0.4], 0.0, [0.1, 0.3], [-0.2, 0.1], None),
    ];
    for (phi, j, vj, omega, u, du, root) in raw {
        let mut c = Case { phi, joint: Vector2::from(j), v_joint: Vector2::from(vj), omega, u: Vector2::from(u), du: Vector2::from(du) };
        let (sn, cs) = phi.sin_cos();
        let n = Vector2::new(cs, -sn);
        let a0 = n.dot(&(c.v_joint - c.u));
        if let Some(r) = root {
            c.omega = -a0 / r;
        }
        let kink = c.omega != 0.0 && (-a0 / c.omega) > 0.0 && (-a0 / c.omega) < 0.4;
        v.push((c, kink));
    }
    v
}

#[test]
fn closed_form_strip_load_matches_a_fine_quadrature_and_beats_eight_gauss_points() {
    let l = LinkParams { c_f: 0.05, ..LinkParams::default() };
    let (gx, gw) = gauss_legendre(8);
    let (mut worst_closed, mut worst_gl8_kink, mut worst_gl8_smooth) = (0.0f64, 0.0f64, 0.0f64);
    let mut kinks = 0;
    for (c, kink) in cases() {
        let k = kinematics(&c);
        let want = reference(&l, &c);
        let closed = strip_load(&l, &StripCoefficients::new(&l, RHO, &ForceFamilies::ALL), &k, c.u, c.du);
        let gl8 = strip_load_quadrature(&l, &StripCoefficients::new(&l, RHO, &ForceFamilies::ALL), &k, &Field(c.u, c.du), 0.0, &gx, &gw);
        let (e_c, e_q) = (rel(&closed, &want), rel(&gl8, &want));
        println!(
            "phi {:5.2} omega {:5.2} sign change {kink}: closed form rel err {e_c:.1e}, 8-point Gauss-Legendre {e_q:.1e} (wrench {:?})",
            c.phi, c.omega, closed.wrench.as_slice()
        );
        worst_closed = worst_closed.max(e_c);
        if kink {
            kinks += 1;
            worst_gl8_kink = worst_gl8_kink.max(e_q);
        } else {
            worst_gl8_smooth = worst_gl8_smooth.max(e_q);
        }
    }
    println!("measured: closed form {worst_closed:.1e}; 8 points {worst_gl8_smooth:.1e} without and {worst_gl8_kink:.1e} with a sign change of v_n");
    assert!(kinks >= 3, "the cases must include sign changes of v_n along the link ({kinks})");
    assert!(worst_closed < 2e-12, "closed form vs fine quadrature: {worst_closed:e}");
    // where v_n keeps its sign both are exact up to rounding (and the reference's)
    assert!(worst_gl8_smooth < 2e-12, "{worst_gl8_smooth:e}");
    // the kink costs the 8-point rule far more than the closed form's error
    assert!(worst_gl8_kink > 1e3 * worst_closed, "{worst_gl8_kink:e} vs {worst_closed:e}");
}

/// The engine takes the closed form for uniform water and the quadrature otherwise, on every
/// link of a two-link arm in a current (joint loads as generalised forces).
#[test]
fn multibody_uses_the_closed_form_in_uniform_water() {
    let arm = ArmModel::uniform(0.15, -1.0, 2, LinkParams::default());
    let mut closed = Multibody::new(BaseDofs::Fixed(BasePose::default()), vec![arm.clone()], Fluid::default());
    let mut fine = Multibody::new(BaseDofs::Fixed(BasePose::default()), vec![arm], Fluid { quadrature_points: 64, ..Fluid::default() });
    let (q, qd) = ([0.4, 0.9], [1.1, -2.3]);
    let u = Vector2::new(0.3, -0.1);
    let loads = |mb: &mut Multibody, w: &dyn WaterField| {
        mb.update(&q, &qd);
        mb.clear_fext();
        let p = mb.apply_hydrodynamics(0.0, w);
        let mut g = vec![0.0; 2];
        mb.project_fext(&mut g);
        (g, p)
    };
    let (gc, pc) = loads(&mut closed, &UniformCurrent(u));
    let (gq, pq) = loads(&mut fine, &Field(u, Vector2::zeros()));
    let e = gc.iter().zip(&gq).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / gq.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let ep = (pc.0 - pq.0).abs() / pq.0.abs();
    println!("joint loads closed form {gc:?}, 64-point quadrature {gq:?}: rel diff {e:.1e}; drag power {} vs {} ({ep:.1e})", pc.0, pq.0);
    // the 64-point rule's own error on the kink is about 1e-7 (tests/chain.rs, drag_quadrature_converges)
    assert!(e < 3e-6 && ep < 1e-5 && e > 0.0, "{e:e} {ep:e}");
}
