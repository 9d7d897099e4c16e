//! Kinematics and rigid-body/added-mass dynamics of `chain` against closed forms.
use hydroarm_plant::chain::*;
use hydroarm_plant::water::UniformCurrent;
use nalgebra::{DMatrix, DVector, Vector2};
use std::f64::consts::PI;

#[path = "measured/mod.rs"]
mod measured;

fn arm(n: usize) -> ArmModel {
    let mut a = ArmModel::uniform(0.15, -PI / 2.0, n, LinkParams::default());
    // make the links different so index mistakes show
    for (i, l) in a.links.iter_mut().enumerate() {
        l.length = 0.3 + 0.07 * i as f64;
        l.mass = 1.5 + 0.4 * i as f64;
        l.com = 0.4 * l.length;
        l.cob = 0.55 * l.length;
        l.inertia = 0.01 + 0.005 * i as f64;
        l.diameter = 0.06 + 0.01 * i as f64;
    }
    a
}

fn qs(n: usize) -> Vec<f64> {
    (0..n).map(|i| 0.3 + 0.7 * i as f64 - 0.2 * (i * i) as f64).collect()
}

const BASE: BasePose = BasePose { y: 0.1, z: -0.2, psi: 0.05 };

#[test]
fn tip_matches_paper_eq_11_12_for_two_links() {
    let a = ArmModel::default_right();
    let q = [0.3, -0.5];
    let p = tip_position(&a, &BASE, &q);
    let (b, l) = (a.beta + BASE.psi, 0.4);
    let z = BASE.z + a.r * b.cos() + l * ((b + q[0]).cos() + (b + q[0] + q[1]).cos());
    let y = BASE.y + a.r * b.sin() + l * ((b + q[0]).sin() + (b + q[0] + q[1]).sin());
    assert!((p.x - y).abs() < 1e-15 && (p.y - z).abs() < 1e-15);
}

#[test]
fn jacobian_equals_finite_differences() {
    let mut worst = 0.0f64;
    for n in [1usize, 2, 3, 6] {
        let a = arm(n);
        let q = qs(n);
        let j = tip_jacobian(&a, &BASE, &q);
        let mut maxerr: f64 = 0.0;
        for c in 0..n {
            let h = 1e-6;
            let mut qp = q.clone();
            let mut qm = q.clone();
            qp[c] += h;
            qm[c] -= h;
            let d = (tip_position(&a, &BASE, &qp) - tip_position(&a, &BASE, &qm)) / (2.0 * h);
            maxerr = maxerr.max((d.x - j[(0, c)]).abs()).max((d.y - j[(1, c)]).abs());
        }
        println!("N={n}: max |J - J_fd| = {maxerr:e}");
        // central differences with h = 1e-6: truncation ~h^2 and rounding ~1e-16/h
        assert!(maxerr < 2.5e-9, "N={n}: {maxerr}");
        worst = worst.max(maxerr);
    }
    measured::report("plant.jacobian_fd", worst);
}

#[test]
fn mass_matrix_two_link_closed_form_air_and_water() {
    let a = arm(2);
    let q = [0.4f64, 0.9];
    let (l1, l2) = (a.links[0], a.links[1]);
    // Air: textbook two-link closed form (e.g. Spong, Hutchinson & Vidyasagar, Eq. 7.87).
    let c2 = q[1].cos();
    let m22 = l2.inertia + l2.mass * l2.com.powi(2);
    let m12 = m22 + l2.mass * l1.length * l2.com * c2;
    let m11 = l1.inertia + l1.mass * l1.com.powi(2) + l2.inertia + l2.mass * (l1.length.powi(2) + l2.com.powi(2) + 2.0 * l1.length * l2.com * c2);
    let m = mass_matrix(&a, &Fluid::air(), &BASE, &q);
    let e = DMatrix::from_row_slice(2, 2, &[m11, m12, m12, m22]);
    println!("air: M = {m}, err {:e}", (&m - &e).amax());
    measured::report("plant.mass_air", (&m - &e).amax());
    assert!((&m - &e).amax() < 6e-16);
    // Water: + strip-theory added mass normal to each link. Link 2's joint moves with
    // L1 qd1 n1, whose normal component on link 2 is L1 qd1 cos(theta2).
    let fl = Fluid::default();
    let (ma1, ma2) = (l1.added_mass(fl.rho), l2.added_mass(fl.rho));
    let aa = l1.length * c2;
    let mut ew = e.clone();
    ew[(0, 0)] += ma1 * l1.length.powi(2) / 3.0 + ma2 * (aa * aa + aa * l2.length + l2.length.powi(2) / 3.0);
    ew[(0, 1)] += ma2 * (0.5 * aa * l2.length + l2.length.powi(2) / 3.0);
    ew[(1, 0)] = ew[(0, 1)];
    ew[(1, 1)] += ma2 * l2.length.powi(2) / 3.0;
    let mw = mass_matrix(&a, &fl, &BASE, &q);
    println!("water: err {:e}", (&mw - &ew).amax());
    measured::report("plant.mass_water", (&mw - &ew).amax());
    assert!((&mw - &ew).amax() < 2e-15);
}

#[test]
fn mass_matrix_symmetric_positive_definite() {
    for n in [1usize, 2, 3, 6] {
        for fl in [Fluid::air(), Fluid::default()] {
            let m = mass_matrix(&arm(n), &fl, &BASE, &qs(n));
            assert!((&m - m.transpose()).amax() == 0.0);
            let ev = m.clone().symmetric_eigen().eigenvalues;
            assert!(ev.min() > 0.0, "N={n}: eigenvalues {ev}");
        }
    }
}

#[test]
fn rnea_consistent_with_crba() {
    let mut worst_g = 0.0f64;
    for n in [1usize, 2, 3, 6] {
        for fl in [Fluid::air(), Fluid::default()] {
            let a = arm(n);
            let q = qs(n);
            let qd: Vec<f64> = (0..n).map(|i| 0.7 - 0.3 * i as f64).collect();
            let qdd: Vec<f64> = (0..n).map(|i| -0.4 + 0.9 * i as f64).collect();
            let tau = inverse_dynamics(&a, &fl, &BASE, &q, &qd, &qdd);
            let m = mass_matrix(&a, &fl, &BASE, &q);
            let rhs = &m * DVector::from_vec(qdd.clone()) + bias_torques(&a, &fl, &BASE, &q, &qd) + gravity_buoyancy_torques(&a, &fl, &BASE, &q);
            let err = (&tau - &rhs).amax();
            println!("N={n} water={}: |RNEA - (M qdd + C qd + G)| = {err:e}", fl.water);
            assert!(err < 1e-14 * (1.0 + tau.amax()), "N={n}: {err}");
            // Passivity / Christoffel consistency: qd^T C qd = 1/2 qd^T Mdot qd (Mdot by FD).
            let h = 1e-6;
            let qp: Vec<f64> = q.iter().zip(&qd).map(|(a, b)| a + h * b).collect();
            let qm: Vec<f64> = q.iter().zip(&qd).map(|(a, b)| a - h * b).collect();
            let mdot = (mass_matrix(&a, &fl, &BASE, &qp) - mass_matrix(&a, &fl, &BASE, &qm)) / (2.0 * h);
            let v = DVector::from_vec(qd.clone());
            let lhs = v.dot(&bias_torques(&a, &fl, &BASE, &q, &qd));
            let rhs = 0.5 * v.dot(&(&mdot * &v));
            println!("N={n} water={}: qd^T C qd - qd^T Mdot qd / 2 = {:e}", fl.water, lhs - rhs);
            assert!((lhs - rhs).abs() < 1e-8, "N={n} water={}: {lhs} vs {rhs}", fl.water);
            // Gravity torques = gradient of the potential (FD).
            let pot = |q: &[f64]| {
                let fk = forward_kinematics(&a, &BASE, q);
                a.links.iter().enumerate().map(|(i, l)| {
                    l.mass * fl.g * fk.coms[i].y - if fl.water { fl.rho * l.volume() * fl.g * fk.cobs[i].y } else { 0.0 }
                }).sum::<f64>()
            };
            let g = gravity_buoyancy_torques(&a, &fl, &BASE, &q);
            for c in 0..n {
                let mut qp = q.clone();
                let mut qm = q.clone();
                qp[c] += 1e-6;
                qm[c] -= 1e-6;
                let d = (pot(&qp) - pot(&qm)) / 2e-6;
                worst_g = worst_g.max((d - g[c]).abs());
            }
        }
    }
    // G against dV/dq by central differences (h = 1e-6)
    println!("measured: max |dV/dq - G| = {worst_g:e}");
    assert!(worst_g < 1e-7, "{worst_g:e}");
}

/// The wrapped field without its [`hydroarm_plant::WaterField::uniform`] declaration.
struct NotDeclaredUniform<W>(W);
impl<W: hydroarm_plant::WaterField> hydroarm_plant::WaterField for NotDeclaredUniform<W> {
    fn velocity(&self, t: f64, p: Vector2<f64>) -> Vector2<f64> {
        self.0.velocity(t, p)
    }
    fn acceleration(&self, t: f64, p: Vector2<f64>) -> Vector2<f64> {
        self.0.acceleration(t, p)
    }
}

#[test]
fn drag_quadrature_converges() {
    // A current makes the normal relative velocity change sign along the links (a kink in
    // |v_n| v_n), the hard case for Gauss-Legendre.
    let a = arm(2);
    let q = [0.3, 0.8];
    let qd = [1.2, -2.0];
    // (a field that does not declare itself uniform takes the quadrature path)
    let water = NotDeclaredUniform(UniformCurrent(Vector2::new(0.3, -0.1)));
    let reference = drag_torques(&a, &Fluid { quadrature_points: 64, ..Fluid::default() }, &BASE, &q, &qd, 0.0, &water);
    let mut errs = vec![];
    for np in [2usize, 4, 8, 16, 32] {
        let d = drag_torques(&a, &Fluid { quadrature_points: np, ..Fluid::default() }, &BASE, &q, &qd, 0.0, &water);
        let e = (&d - &reference).amax() / reference.amax();
        println!("{np} points: rel err {e:e}");
        errs.push(e);
    }
    assert!(errs.windows(2).all(|w| w[1] <= w[0] * (1.0 + 1e-9)), "{errs:?}");
    assert!(errs[2] < 1e-3 && errs[4] < 2e-5, "{errs:?}");
    // Pure rotation of one link in still water: integrand |w s| w s^2 is a polynomial on
    // [0, L] -> exact with 2 points: 0.5 rho C_d D |w| w L^4 / 4.
    let one = ArmModel::uniform(0.0, 0.0, 1, LinkParams::default());
    let l = one.links[0];
    let w = 1.7;
    let d = drag_torques(&one, &Fluid { quadrature_points: 2, ..Fluid::default() }, &BasePose::default(), &[0.3], &[w], 0.0, &NotDeclaredUniform(hydroarm_plant::StillWater));
    let exact = 0.5 * 1025.0 * l.c_d * l.diameter * w * w * l.length.powi(4) / 4.0;
    assert!((d[0] - exact).abs() < 1e-13 * exact, "{} vs {exact}", d[0]);
}
