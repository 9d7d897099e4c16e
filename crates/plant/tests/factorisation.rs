//! The sparse `L^T D L` factorisation of the mass matrix (`Multibody::solve_mass`, RBDA
//! Table 6.3) against nalgebra's dense Cholesky solve of the same matrix, on the trees the
//! plant builds: a passive-foundation base with two arms of N = 1, 2, 3, 6, 12 links, in
//! water (added mass) and air, and a fixed base. `M` is assembled column by column from the
//! engine's inverse dynamics `M e_j` (RNEA with qd = 0), independently of the CRBA.
use hydroarm_plant::multibody::{BaseDofs, BaseInertia, Multibody};
use hydroarm_plant::{ArmModel, BasePose, Fluid, LinkParams};
use nalgebra::{DMatrix, DVector};

fn tree(n: usize, base: BaseDofs, fluid: Fluid) -> Multibody {
    let arms = (0..2)
        .map(|a| {
            let mut arm = ArmModel::uniform(0.15, if a == 0 { -1.5 } else { 1.6 }, n, LinkParams::default());
            for (i, l) in arm.links.iter_mut().enumerate() {
                l.length = 0.3 + 0.05 * i as f64;
                l.mass = 1.2 + 0.3 * i as f64;
                l.com = 0.45 * l.length;
            }
            arm
        })
        .collect();
    Multibody::new(base, arms, fluid)
}

#[test]
fn sparse_ltdl_solve_matches_a_dense_cholesky_solve() {
    let mut worst = 0.0f64;
    let mut worst_residual = 0.0f64;
    for n in [1usize, 2, 3, 6, 12] {
        for (base, fluid) in [
            (BaseDofs::Planar(BaseInertia { mass: 30.0, inertia: 0.8, added: [15.0, 30.0, 0.3] }), Fluid::default()),
            (BaseDofs::Planar(BaseInertia { mass: 30.0, inertia: 0.8, added: [0.0; 3] }), Fluid::air()),
            (BaseDofs::Fixed(BasePose { y: 0.1, z: -0.2, psi: 0.3 }), Fluid::default()),
        ] {
            let mut mb = tree(n, base, fluid);
            let nq = mb.nq();
            let q: Vec<f64> = (0..nq).map(|i| 0.4 * (i as f64 * 1.3).sin() + 0.1).collect();
            let zero = vec![0.0; nq];
            mb.update(&q, &zero);
            let mut m = DMatrix::zeros(nq, nq);
            let mut col = vec![0.0; nq];
            for j in 0..nq {
                let mut e = vec![0.0; nq];
                e[j] = 1.0;
                mb.rnea(&zero, Some(&e), &mut col);
                for i in 0..nq {
                    m[(i, j)] = col[i];
                }
            }
            let b: Vec<f64> = (0..nq).map(|i| (i as f64 * 0.7).cos() * 3.0).collect();
            let dense = m.clone().cholesky().expect("M is positive definite").solve(&DVector::from_column_slice(&b));
            mb.crba();
            let mut x = b.clone();
            mb.solve_mass(&mut x).unwrap();
            let x = DVector::from_vec(x);
            let e = (&x - &dense).amax() / dense.amax();
            let r = (&m * &x - DVector::from_column_slice(&b)).amax() / b.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            println!("N = {n:2}, {nq:2} DOF, {base:?}: |x_LTDL - x_Cholesky| / |x| = {e:.1e}, residual |M x - b| / |b| = {r:.1e}");
            worst = worst.max(e);
            worst_residual = worst_residual.max(r);
        }
    }
    println!("measured: largest difference {worst:.1e}, largest residual {worst_residual:.1e}");
    assert!(worst < 2e-11 && worst_residual < 1e-11, "{worst:e} {worst_residual:e}");
}
