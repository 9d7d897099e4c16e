//! `PlantNominal::evaluate` (one kinematic pass of the wet arm for the whole sample) against
//! the per-term methods it replaces in the control law: tip, Jacobian, `J'q'`, `G`, `C q'`
//! and `D` are the same computations on the same state (bit-identical), and `M_A`, now the
//! CRBA over the added-mass inertias alone, against `M_wet - M_dry` of two full CRBAs, and
//! against strip theory for one link (`m_a L^2 / 3` about the joint). N = 1, 2, 3, 6, both
//! arms, 20 states each.
#![cfg(feature = "plant")]
use hydroarm_control::*;
use hydroarm_plant::{ArmModel, BasePose, Fluid, LinkParams};
use std::f64::consts::FRAC_PI_2;

fn same(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

#[test]
fn one_pass_evaluation_matches_the_per_term_methods() {
    let all = Terms { gravity_buoyancy: true, added_mass: true, coriolis: true, drag: true };
    let (mut worst_ma, mut scale) = (0.0f64, 0.0f64);
    for n in [1usize, 2, 3, 6] {
        for beta in [-FRAC_PI_2, FRAC_PI_2] {
            let m = PlantNominal::new(ArmModel::uniform(0.15, beta, n, LinkParams::default()), Fluid::default(), BasePose::default());
            let mut s = NominalState::with_dof(n);
            for k in 0..20 {
                let q: Vec<f64> = (0..n).map(|i| ((k * 7 + i * 3) as f64 * 0.77).sin() * 3.0).collect();
                let qd: Vec<f64> = (0..n).map(|i| ((k * 5 + i * 11) as f64 * 0.41).cos() * 1.5).collect();
                let current = [0.3 * (k as f64).sin(), -0.1];
                m.evaluate(&q, &qd, current, all, &mut s);
                assert_eq!(s.tip.map(f64::to_bits), m.tip(&q).map(f64::to_bits), "tip");
                let jac = m.jacobian(&q);
                assert!(s.jacobian.iter().zip(&jac).all(|(a, b)| a.map(f64::to_bits) == b.map(f64::to_bits)), "Jacobian");
                assert_eq!(s.tip_bias_acceleration.map(f64::to_bits), m.tip_bias_acceleration(&q, &qd).map(f64::to_bits), "J'q'");
                assert!(same(&s.gravity_buoyancy, &m.gravity_buoyancy(&q)), "G");
                assert!(same(&s.coriolis, &m.coriolis(&q, &qd, current)), "C qd");
                assert!(same(&s.drag, &m.drag(&q, &qd, current)), "D");
                let ma = m.added_mass_matrix(&q);
                for (a, b) in s.added_mass.iter().zip(&ma) {
                    worst_ma = worst_ma.max((a - b).abs());
                    scale = scale.max(b.abs());
                }
                // terms not asked for are zero
                m.evaluate(&q, &qd, current, Terms::default(), &mut s);
                assert!(s.added_mass.iter().chain(&s.coriolis).chain(&s.gravity_buoyancy).chain(&s.drag).all(|x| *x == 0.0));
            }
        }
    }
    println!("M_A by the added-mass CRBA vs M_wet - M_dry: largest difference {worst_ma:.3e} kg m^2 (largest entry {scale:.3} kg m^2)");
    assert!(worst_ma <= 1e-14 * scale.max(1.0), "M_A differs from M_wet - M_dry by {worst_ma:e}");

    // One link: M_A = m_a L^2 / 3 about the joint (strip theory, DNV-RP-C205 Sec. 6.9).
    let link = LinkParams::default();
    let m = PlantNominal::new(ArmModel::uniform(0.15, FRAC_PI_2, 1, link), Fluid::default(), BasePose::default());
    let mut s = NominalState::with_dof(1);
    m.evaluate(&[0.3], &[0.0], [0.0; 2], all, &mut s);
    let exact = link.added_inertia_about_joint(Fluid::default().rho);
    println!("one link: M_A {:.15} vs m_a L^2/3 {exact:.15} kg m^2", s.added_mass[0]);
    assert!((s.added_mass[0] - exact).abs() <= 1e-14 * exact);
}
