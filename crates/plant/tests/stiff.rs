//! The Rosenbrock-W integrator of flexible plants against the present integrator (Dopri5):
//! on a moderately flexible case both are compared with a tight Dopri5 reference; on the
//! rigid plant the Rosenbrock-W path gives the rigid trajectory too.
use hydroarm_plant::*;

/// EI 500 N m^2 on every link (first clamped-free mode in water near 25 Hz), 5 segments,
/// the Table 2 plant (passive foundation, surface, gust from 0.3 s), both tips driven into
/// the surface by a joint PD for 0.6 s: tip positions and the first segment angle.
fn run(integrator: Integrator, rtol: f64, stiff_rtol: f64) -> Vec<f64> {
    let mut p = PlantParams::default();
    p.beams = vec![vec![Some(BeamParams::new(500.0)); 2]; 2];
    p.gust.onset = 0.3;
    p.integrator = integrator;
    p.rtol = rtol;
    p.stiff_rtol = stiff_rtol;
    let target: Vec<Vec<f64>> = (0..2).map(|a| posture_at_gap(&p.arms[a], a == 0, &p.surface, -0.01).unwrap()).collect();
    let mut plant = Plant::new(p).unwrap();
    let mut t = 0.0;
    for _ in 0..600 {
        for (a, q_target) in target.iter().enumerate() {
            let o = &plant.outputs().arms[a];
            let tau: Vec<f64> = (0..2).map(|j| 30.0 * (q_target[j] - o.q[j]) - 3.0 * o.qd[j]).collect();
            plant.set_torques(a, &tau).unwrap();
        }
        plant.step(t, 1e-3).unwrap();
        t += 1e-3;
    }
    let o = plant.outputs();
    assert!(o.arms.iter().all(|a| a.contact.in_contact), "both tips should be in contact");
    o.arms.iter().flat_map(|a| [a.tip.x, a.tip.y, a.segment_angles[0], a.contact.f_n]).collect()
}

fn max_diff(a: &[f64], b: &[f64], idx: &[usize]) -> f64 {
    idx.iter().map(|&i| (a[i] - b[i]).abs()).fold(0.0, f64::max)
}

#[test]
fn rosenbrock_w_matches_dopri5_on_a_moderately_flexible_plant() {
    let reference = run(Integrator::Dopri5, 1e-11, 1e-5);
    let dopri = run(Integrator::Dopri5, 1e-7, 1e-5);
    let tips = [0, 1, 4, 5];
    let angles = [2, 6];
    let forces = [3, 7];
    println!("reference (Dopri5, rtol 1e-11): tips {:?}, first segment angles {:.4e} {:.4e} rad, f_n {:.4} {:.4} N", [reference[0], reference[1], reference[4], reference[5]], reference[2], reference[6], reference[3], reference[7]);
    let e_dopri = max_diff(&dopri, &reference, &tips);
    println!("Dopri5 rtol 1e-7: tip error {e_dopri:.2e} m, segment angle error {:.2e} rad, force error {:.2e} N", max_diff(&dopri, &reference, &angles), max_diff(&dopri, &reference, &forces));
    assert!(e_dopri < 1e-10);
    // below stiff_rtol 1e-5 the error is set by the absolute tolerance of the hub and
    // segment rates (atol omega_j, see `Plant::new`), not by stiff_rtol
    for stiff_rtol in [1e-4, 1e-5, 1e-6, 1e-7] {
        let ros = run(Integrator::Rosenbrock, 1e-7, stiff_rtol);
        let (e, ef) = (max_diff(&ros, &reference, &tips), max_diff(&ros, &reference, &forces));
        println!(
            "Rosenbrock-W stiff_rtol {stiff_rtol:.0e}: tip error {e:.2e} m, segment angle error {:.2e} rad, force error {ef:.2e} N",
            max_diff(&ros, &reference, &angles),
        );
        if stiff_rtol == PlantParams::default().stiff_rtol {
            assert!(e < 5e-7 && ef < 3e-4, "Rosenbrock-W at the default tolerance: tip error {e} m, force error {ef} N");
        }
    }
}

/// With every link rigid the Rosenbrock-W path (forced) follows the Dopri5 trajectory.
#[test]
fn rosenbrock_w_on_the_rigid_plant_follows_dopri5() {
    let go = |integrator| {
        let mut p = PlantParams::default();
        p.integrator = integrator;
        p.stiff_rtol = 1e-8;
        let mut plant = Plant::new(p).unwrap();
        let mut t = 0.0;
        for _ in 0..800 {
            plant.set_torques(0, &[2.0, -1.0]).unwrap();
            plant.set_torques(1, &[-2.0, 1.0]).unwrap();
            plant.step(t, 1e-3).unwrap();
            t += 1e-3;
        }
        plant.outputs().arms.iter().map(|a| a.tip).collect::<Vec<_>>()
    };
    let (a, b) = (go(Integrator::Dopri5), go(Integrator::Rosenbrock));
    let d = a.iter().zip(&b).map(|(x, y)| (x - y).norm()).fold(0.0, f64::max);
    println!("rigid plant, 0.8 s: Dopri5 tips {a:?}, Rosenbrock-W (stiff_rtol 1e-8) differs by {d:.2e} m");
    assert!(d < 1e-6, "{d}");
}

/// Internal steps (a deterministic count, not a time) of 0.2 s of the Table 2 plant with all
/// four links flexible, free motion under a joint PD in calm water: bounded as EI grows
/// from 500 to ten times aluminium with the Rosenbrock-W, growing with Dopri5 (its
/// stability limit follows the fastest segment mode).
#[test]
fn internal_steps_stay_bounded_as_ei_grows() {
    let steps = |ei: f64, integrator| {
        let mut p = PlantParams::default().calm();
        p.beams = vec![vec![Some(BeamParams::new(ei)); 2]; 2];
        p.integrator = integrator;
        let target: Vec<Vec<f64>> = p.q0.iter().map(|q| q.iter().map(|x| x + 0.2).collect()).collect();
        let mut plant = Plant::new(p).unwrap();
        let mut t = 0.0;
        for _ in 0..200 {
            for (a, q_target) in target.iter().enumerate() {
                let o = &plant.outputs().arms[a];
                let tau: Vec<f64> = (0..2).map(|j| 5.0 * (q_target[j] - o.q[j]) - 1.0 * o.qd[j]).collect();
                plant.set_torques(a, &tau).unwrap();
            }
            plant.step(t, 1e-3).unwrap();
            t += 1e-3;
        }
        plant.integrator_steps()
    };
    let ros: Vec<u64> = [500.0, 8.46e4, 8.46e5].iter().map(|&ei| steps(ei, Integrator::Rosenbrock)).collect();
    let dopri: Vec<u64> = [500.0, 8.46e4].iter().map(|&ei| steps(ei, Integrator::Dopri5)).collect();
    println!("internal steps in 0.2 s: Rosenbrock-W at EI 500, 8.46e4, 8.46e5 N m^2: {ros:?}; Dopri5 at EI 500, 8.46e4: {dopri:?}");
    assert!(ros[1] <= 2 * ros[0] && ros[2] <= 2 * ros[0], "Rosenbrock-W steps grow with EI: {ros:?}");
    assert!(dopri[1] > 2 * dopri[0], "Dopri5 should be stability-bound: {dopri:?}");
}
