//! The plant trajectories of the benchmarks (`benches/step.rs`, `benches/flexible.rs`) and of
//! `examples/step_cost.rs`, which counts their instructions: one definition for both.
#![allow(dead_code)]
use hydroarm_plant::chain::tip_position;
use hydroarm_plant::{posture_at_gap, BasePose, BeamParams, Integrator, Plant, PlantParams, DEFAULT_HUB_INERTIA};
use nalgebra::Vector2;

/// Both tips pressing on the surface: 0.5 s of a joint PD towards a posture inside it, then
/// the last torques are held, so the benchmark sees loaded, nearly static contact.
/// Two links: the default model with the surface raised 4 cm (tips start 1 cm above it), the
/// PD towards 1 cm inside. Three or more: the surface lowered along its normal until the
/// farther tip of the default bent posture is 1 cm above it, each arm starting 1 cm above it
/// (`posture_at_gap`), the PD (gains times N/2 for the longer lever) towards 5 cm inside, so
/// that every N presses (4-90 N per tip) and the figures compare the cost per body.
pub fn pressing(n: usize) -> Plant {
    pressing_with(n, None, None)
}

/// [`pressing`] with the Table 2 gust (0.5 m/s, 1 s raised-cosine ramps) starting at 0.5 s,
/// when the set-up ends: the steps that follow lie in the gust's up-ramp (0.5-1.5 s), where
/// the water accelerates uniformly and the plant takes the full strip law.
pub fn pressing_in_gust(n: usize) -> Plant {
    pressing_with(n, Some(0.5), None)
}

/// [`pressing`] in Airy waves of the sweep's range from the start (H 1 m, T 4 s, 10 m above
/// the base; `quadrature_points` 0: the law linearised about each link's mid-length, 1..=64
/// Gauss-Legendre points).
pub fn pressing_in_waves(n: usize, quadrature_points: usize) -> Plant {
    pressing_with(n, None, Some(quadrature_points))
}

fn pressing_with(n: usize, gust_onset: Option<f64>, waves: Option<usize>) -> Plant {
    let mut p = PlantParams::with_links(n);
    if let Some(onset) = gust_onset {
        p.gust.onset = onset;
    }
    if let Some(points) = waves {
        p.wave.height = 1.0;
        p.wave.period = 4.0;
        p.fluid.quadrature_points = points;
    }
    if n <= 2 {
        p.surface.offset += 0.04;
    } else {
        let normal = Vector2::new(-p.surface.tilt.sin(), p.surface.tilt.cos());
        let gap = (0..2)
            .map(|a| (tip_position(&p.arms[a], &BasePose::default(), &p.q0[a]) - Vector2::new(0.0, p.surface.offset)).dot(&normal))
            .fold(f64::NEG_INFINITY, f64::max);
        p.surface.offset += (gap - 0.01) / p.surface.tilt.cos();
        for a in 0..2 {
            p.q0[a] = posture_at_gap(&p.arms[a], a == 0, &p.surface, 0.01).expect("a posture 1 cm above the lowered surface");
        }
    }
    let target: Vec<Vec<f64>> = (0..2)
        .map(|a| {
            let q = posture_at_gap(&p.arms[a], a == 0, &p.surface, if n <= 2 { -0.01 } else { -0.05 });
            assert!(n < 2 || q.is_some(), "{n} links: no posture 1 cm inside the surface");
            q.unwrap_or_else(|| p.q0[a].clone())
        })
        .collect();
    let gain = (n as f64 / 2.0).max(1.0);
    let mut plant = Plant::new(p).unwrap();
    let mut t = 0.0;
    for _ in 0..500 {
        for (a, q_target) in target.iter().enumerate() {
            let o = &plant.outputs().arms[a];
            let tau: Vec<f64> = (0..n).map(|j| gain * (30.0 * (q_target[j] - o.q[j]) - 3.0 * o.qd[j])).collect();
            plant.set_torques(a, &tau).unwrap();
        }
        plant.step(t, 1e-3).unwrap();
        t += 1e-3;
    }
    // (a one-link arm cannot reach the default surface: it is benchmarked in free motion)
    assert!(n < 2 || plant.outputs().arms.iter().all(|a| a.contact.in_contact), "the benchmark needs both tips in contact: {:?}", plant.outputs().arms.iter().map(|a| (a.contact, &a.q)).collect::<Vec<_>>());
    plant
}

/// Free motion in calm water (no contact, no gust) under a joint PD towards a posture 0.2 rad
/// from the start: the integrator takes one internal step per 1 ms at every N, so the cost
/// per step shows how the right-hand side grows with the number of bodies.
pub fn free(n: usize) -> (Plant, Vec<Vec<f64>>) {
    let p = PlantParams::with_links(n).calm();
    let target: Vec<Vec<f64>> = p.q0.iter().map(|q| q.iter().map(|x| x + 0.2).collect()).collect();
    (Plant::new(p).unwrap(), target)
}

/// EI of the Table 2 link as an aluminium tube (E = 70 GPa, 80 mm outside, 63.6 mm inside:
/// 2 kg over 0.4 m at 2700 kg/m^3), N m^2.
pub const EI_ALUMINIUM: f64 = 8.46e4;

/// All four links flexible (`n` segments, bending stiffness `ei`, 2 % damping, the default hub),
/// the Table 2 plant in calm water, with a joint PD target 0.2 rad from the start.
pub fn flexible(n: usize, ei: f64, integrator: Integrator) -> (Plant, Vec<Vec<f64>>) {
    let mut p = PlantParams::default().calm();
    p.beams = vec![vec![Some(BeamParams { ei, segments: n, damping_ratio: 0.02, hub_inertia: DEFAULT_HUB_INERTIA }); 2]; 2];
    p.integrator = integrator;
    let target: Vec<Vec<f64>> = p.q0.iter().map(|q| q.iter().map(|x| x + 0.2).collect()).collect();
    (Plant::new(p).unwrap(), target)
}

