//! The articulated-body solve `x = (M + diag(d))^-1 b` (`Multibody::factor_articulated`,
//! `ArticulatedFactor::solve`, RBDA Table 7.1) against two independent references on random
//! states of the trees the plant builds: the CRBA + sparse `L^T D L` solve
//! (`Multibody::solve_mass`, d = 0) and nalgebra's dense Cholesky solve of `M + diag(d)`,
//! with `M` assembled column by column from the engine's inverse dynamics `M e_j` (RNEA with
//! qd = 0), independently of the CRBA and of the articulated inertias. Fixed base,
//! passive-foundation base (no base added mass) and floating base (with base added mass),
//! N = 1..12 rigid links per arm in water and air, and flexible arms (two RFEM links) of
//! 1..16 segments per link.
use hydroarm_plant::beam::segment_arm;
use hydroarm_plant::multibody::{ArticulatedFactor, BaseDofs, BaseInertia, Multibody};
use hydroarm_plant::{ArmModel, BasePose, BeamParams, Fluid, LinkParams};
use nalgebra::{DMatrix, DVector};

/// Deterministic pseudo-random numbers in [-1, 1) (SplitMix64).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

fn bases() -> [(&'static str, BaseDofs); 3] {
    [
        ("fixed", BaseDofs::Fixed(BasePose { y: 0.1, z: -0.2, psi: 0.3 })),
        ("foundation", BaseDofs::Planar(BaseInertia { mass: 30.0, inertia: 0.8, added: [0.0; 3] })),
        ("floating", BaseDofs::Planar(BaseInertia { mass: 30.0, inertia: 0.8, added: [15.0, 30.0, 0.3] })),
    ]
}

fn rigid_arms(n: usize) -> Vec<ArmModel> {
    (0..2)
        .map(|a| {
            let mut arm = ArmModel::uniform(0.15, if a == 0 { -1.5 } else { 1.6 }, n, LinkParams::default());
            for (i, l) in arm.links.iter_mut().enumerate() {
                l.length = 0.3 + 0.05 * i as f64;
                l.mass = 1.2 + 0.3 * i as f64;
                l.com = 0.45 * l.length;
            }
            arm
        })
        .collect()
}

fn flexible_arms(segments: usize) -> Vec<ArmModel> {
    let beam = BeamParams { ei: 8.46e4, segments, damping_ratio: 0.02, hub_inertia: 0.005 };
    [ArmModel::default_left(), ArmModel::default_right()].iter().map(|a| segment_arm(a, &[Some(beam); 2]).arm).collect()
}

/// `M` from inverse dynamics: column j is `RNEA(q, 0, e_j)` (requires `update(q, 0)`).
fn mass_by_rnea(mb: &mut Multibody) -> DMatrix<f64> {
    let nq = mb.nq();
    let zero = vec![0.0; nq];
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
    m
}

fn rel(x: &[f64], reference: &DVector<f64>) -> f64 {
    (DVector::from_column_slice(x) - reference).amax() / reference.amax()
}

/// Normwise backward error `|A x - b| / (|A| |x|)` (max norms).
fn backward(a: &DMatrix<f64>, x: &DVector<f64>, b: &DVector<f64>) -> f64 {
    let an = (0..a.nrows()).map(|i| a.row(i).iter().map(|v| v.abs()).sum::<f64>()).fold(0.0, f64::max);
    (a * x - b).amax() / (an * x.amax())
}

/// One tree at one random state: (error against L^T D L at d = 0, error against the dense
/// solve at d = 0, error against the dense solve with a random armature, kinetic energy
/// relative difference, backward error of the articulated solve, of the dense solve).
fn check(mb: &mut Multibody, rng: &mut Rng) -> [f64; 6] {
    let nq = mb.nq();
    let q: Vec<f64> = (0..nq).map(|_| 1.5 * rng.next()).collect();
    let qd: Vec<f64> = (0..nq).map(|_| rng.next()).collect();
    mb.update(&q, &vec![0.0; nq]);
    let m = mass_by_rnea(mb);
    let mut fac = ArticulatedFactor::new(mb);
    mb.update(&q, &qd);
    let b: Vec<f64> = (0..nq).map(|_| 3.0 * rng.next()).collect();
    let bv = DVector::from_column_slice(&b);

    mb.factor_articulated(None, &mut fac).unwrap();
    let mut x = b.clone();
    fac.solve(&mut x);
    mb.crba();
    let mut x_ltdl = b.clone();
    mb.solve_mass(&mut x_ltdl).unwrap();
    let e_ltdl = rel(&x, &DVector::from_vec(x_ltdl));
    let dense = m.clone().cholesky().expect("M is positive definite").solve(&bv);
    let e_dense = rel(&x, &dense);

    // armature of the Rosenbrock solve's size: up to 100x the diagonal of M, some zero
    let d: Vec<f64> = (0..nq).map(|i| if i % 3 == 0 { 0.0 } else { 100.0 * m[(i, i)] * (0.5 + 0.5 * rng.next()) }).collect();
    mb.factor_articulated(Some(&d), &mut fac).unwrap();
    let mut xd = b.clone();
    fac.solve(&mut xd);
    let md = &m + DMatrix::from_diagonal(&DVector::from_column_slice(&d));
    let dense_d = md.clone().cholesky().expect("M + D is positive definite").solve(&bv);
    let e_arm = rel(&xd, &dense_d);

    let ke = mb.kinetic_energy();
    let ke_ref = 0.5 * (DVector::from_column_slice(&qd).transpose() * &m * DVector::from_column_slice(&qd))[(0, 0)];
    let be = backward(&m, &DVector::from_column_slice(&x), &bv).max(backward(&md, &DVector::from_column_slice(&xd), &bv));
    let be_dense = backward(&m, &dense, &bv).max(backward(&md, &dense_d, &bv));
    [e_ltdl, e_dense, e_arm, ((ke - ke_ref) / ke_ref).abs(), be, be_dense]
}

#[test]
fn articulated_solve_matches_the_crba_ltdl_and_a_dense_solve() {
    let mut rng = Rng(12);
    let mut worst = [0.0f64; 6];
    let report = |label: String, e: [f64; 6], worst: &mut [f64; 6]| {
        println!(
            "{label}: vs L^T D L {:.1e}, vs dense {:.1e}, with armature vs dense {:.1e}, kinetic energy {:.1e}, backward error {:.1e} (dense {:.1e})",
            e[0], e[1], e[2], e[3], e[4], e[5]
        );
        for k in 0..6 {
            worst[k] = worst[k].max(e[k]);
        }
    };
    for (name, base) in bases() {
        for n in 1..=12usize {
            for fluid in [Fluid::default(), Fluid::air()] {
                let mut mb = Multibody::new(base, rigid_arms(n), fluid);
                for _ in 0..3 {
                    let e = check(&mut mb, &mut rng);
                    report(format!("{name:10} N = {n:2} rigid, water {:5}, {:2} DOF", fluid.water, mb.nq()), e, &mut worst);
                }
            }
        }
        for segments in [1usize, 2, 4, 8, 16] {
            let mut mb = Multibody::new(base, flexible_arms(segments), Fluid::default());
            for _ in 0..3 {
                let e = check(&mut mb, &mut rng);
                report(format!("{name:10} {segments:2} segments/link, {:2} DOF", mb.nq()), e, &mut worst);
            }
        }
    }
    println!(
        "measured: largest relative difference vs L^T D L {:.1e}, vs dense {:.1e}, with armature vs dense {:.1e}; kinetic energy {:.1e}; backward error {:.1e} (dense Cholesky {:.1e})",
        worst[0], worst[1], worst[2], worst[3], worst[4], worst[5]
    );
    assert!(worst[0] < 1e-10 && worst[1] < 1e-10 && worst[2] < 5e-12, "{worst:?}");
    assert!(worst[3] < 1e-14, "{worst:?}");
    assert!(worst[4] < 1e-15, "{worst:?}");
}

#[test]
fn articulated_factor_refuses_a_non_positive_pivot() {
    let mut mb = Multibody::new(bases()[0].1, rigid_arms(2), Fluid::default());
    let nq = mb.nq();
    mb.update(&vec![0.3; nq], &vec![0.0; nq]);
    let mut fac = ArticulatedFactor::new(&mb);
    mb.factor_articulated(None, &mut fac).unwrap();
    // an armature beyond a tip joint's own inertia (D_tip = M_tip,tip + d_tip) makes the
    // pivot negative
    let mut d = vec![0.0; nq];
    mb.crba();
    let tip = nq - 1;
    d[tip] = -1.0001 * mb.mass_matrix()[tip * nq + tip];
    assert!(mb.factor_articulated(Some(&d), &mut fac).is_err());
    d[tip] *= 2.0;
    assert!(mb.factor_articulated(Some(&d), &mut fac).is_err());
    d[tip] = f64::NAN;
    assert!(mb.factor_articulated(Some(&d), &mut fac).is_err());
    d[tip] = f64::INFINITY;
    assert!(mb.factor_articulated(Some(&d), &mut fac).is_err());
}

/// The plant's fused pass `Multibody::generalised_forces_and_factor` (`Q_ext - C qd` in one
/// backward pass with the factor) against the two passes it replaces, `project_fext` minus the RNEA bias, on random
/// states in a current (so the relative-velocity added-mass terms are on), with gravity,
/// buoyancy and the strip loads as the external forces.
#[test]
fn fused_generalised_forces_equal_the_projection_minus_the_bias() {
    use hydroarm_plant::UniformCurrent;
    let mut rng = Rng(7);
    let mut worst = 0.0f64;
    for (name, base) in bases() {
        for arms in [rigid_arms(1), rigid_arms(2), rigid_arms(6), flexible_arms(5)] {
            let mut mb = Multibody::new(base, arms, Fluid::default());
            let nq = mb.nq();
            for _ in 0..4 {
                let q: Vec<f64> = (0..nq).map(|_| 1.5 * rng.next()).collect();
                let qd: Vec<f64> = (0..nq).map(|_| rng.next()).collect();
                let water = UniformCurrent(nalgebra::Vector2::new(0.3 * rng.next(), 0.3 * rng.next()));
                mb.update(&q, &qd);
                mb.set_water_velocity(0.0, &water);
                mb.clear_fext();
                mb.apply_gravity_buoyancy();
                mb.apply_hydrodynamics(0.0, &water);
                let mut fused = vec![0.0; nq];
                let mut fac = ArticulatedFactor::new(&mb);
                mb.generalised_forces_and_factor(&mut fused, &mut fac).unwrap();
                // its factor is the one of `factor_articulated` bit for bit
                let mut alone = ArticulatedFactor::new(&mb);
                mb.factor_articulated(None, &mut alone).unwrap();
                let b: Vec<f64> = (0..nq).map(|_| rng.next()).collect();
                let (mut x, mut y) = (b.clone(), b);
                fac.solve(&mut x);
                alone.solve(&mut y);
                assert_eq!(x.iter().map(|v| v.to_bits()).collect::<Vec<_>>(), y.iter().map(|v| v.to_bits()).collect::<Vec<_>>(), "{name}");
                let mut bias = vec![0.0; nq];
                mb.rnea(&qd, None, &mut bias);
                let mut q_ext = vec![0.0; nq];
                mb.project_fext(&mut q_ext);
                let scale = q_ext.iter().chain(&bias).fold(0.0f64, |m, v| m.max(v.abs()));
                let e = fused.iter().zip(q_ext.iter().zip(&bias)).map(|(f, (g, c))| (f - (g - c)).abs()).fold(0.0, f64::max) / scale;
                worst = worst.max(e);
            }
            println!("{name:10} {nq:2} DOF: largest difference so far {worst:.1e} (relative to the largest term)");
        }
    }
    println!("measured: fused pass against projection minus bias {worst:.1e}");
    assert!(worst < 5e-15, "{worst:e}");
}
