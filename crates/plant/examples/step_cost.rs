//! The plant's cost per 1 ms step as an instruction count, independent of the machine's load:
//! runs `STEPS` steps of one of the benchmarks' trajectories (`crates/plant/benches`:
//! `press N` both tips pressing with N links per arm, `free N` free motion, `flex n` all four
//! links flexible with n segments, aluminium EI) inside `measured`, and prints the internal
//! integrator steps. Under callgrind:
//!
//! ```sh
//! cargo build --release -p hydroarm-plant --example step_cost
//! valgrind --tool=callgrind --toggle-collect='step_cost::measured' \
//!     target/release/examples/step_cost flex 16 200
//! ```
//!
//! gives the instructions of `STEPS` steps (the set-up is not collected).
use hydroarm_plant::chain::tip_position;
use hydroarm_plant::{posture_at_gap, BasePose, BeamParams, Plant, PlantParams};
use nalgebra::Vector2;

/// Joint PD torques towards `target`.
fn pd(plant: &mut Plant, target: &[Vec<f64>], kp: f64, kd: f64) {
    for (a, q_target) in target.iter().enumerate() {
        let o = &plant.outputs().arms[a];
        let tau: Vec<f64> = (0..q_target.len()).map(|j| kp * (q_target[j] - o.q[j]) - kd * o.qd[j]).collect();
        plant.set_torques(a, &tau).unwrap();
    }
}

/// The pressing set-up of `benches/step.rs` (0.5 s of a joint PD towards a posture inside
/// the surface), after which the torques are held.
fn pressing(n: usize) -> Plant {
    let mut p = PlantParams::with_links(n);
    if n <= 2 {
        p.surface.offset += 0.04;
    } else {
        let normal = Vector2::new(-p.surface.tilt.sin(), p.surface.tilt.cos());
        let gap = (0..2)
            .map(|a| (tip_position(&p.arms[a], &BasePose::default(), &p.q0[a]) - Vector2::new(0.0, p.surface.offset)).dot(&normal))
            .fold(f64::NEG_INFINITY, f64::max);
        p.surface.offset += (gap - 0.01) / p.surface.tilt.cos();
        for a in 0..2 {
            p.q0[a] = posture_at_gap(&p.arms[a], a == 0, &p.surface, 0.01).unwrap();
        }
    }
    let target: Vec<Vec<f64>> = (0..2)
        .map(|a| posture_at_gap(&p.arms[a], a == 0, &p.surface, if n <= 2 { -0.01 } else { -0.05 }).unwrap_or_else(|| p.q0[a].clone()))
        .collect();
    let gain = (n as f64 / 2.0).max(1.0);
    let mut plant = Plant::new(p).unwrap();
    let mut t = 0.0;
    for _ in 0..500 {
        pd(&mut plant, &target, gain * 30.0, gain * 3.0);
        plant.step(t, 1e-3).unwrap();
        t += 1e-3;
    }
    plant
}

#[inline(never)]
fn measured(plant: &mut Plant, target: Option<&[Vec<f64>]>, steps: usize) {
    let mut t = plant.time();
    for _ in 0..steps {
        if let Some(tg) = target {
            pd(plant, tg, 5.0, 1.0);
        }
        plant.step(t, 1e-3).unwrap();
        t += 1e-3;
    }
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let usage = "usage: step_cost press|free|flex N STEPS";
    if a.len() != 4 {
        eprintln!("{usage}");
        std::process::exit(2);
    }
    let (kind, n, steps): (&str, usize, usize) = (&a[1], a[2].parse().expect(usage), a[3].parse().expect(usage));
    let (mut plant, target) = match kind {
        "press" => (pressing(n), None),
        "free" => {
            let p = PlantParams::with_links(n).calm();
            let tg: Vec<Vec<f64>> = p.q0.iter().map(|q| q.iter().map(|x| x + 0.2).collect()).collect();
            (Plant::new(p).unwrap(), Some(tg))
        }
        "flex" => {
            let mut p = PlantParams::default().calm();
            p.beams = vec![vec![Some(BeamParams { ei: 8.46e4, segments: n, damping_ratio: 0.02, hub_inertia: 0.005 }); 2]; 2];
            let tg: Vec<Vec<f64>> = p.q0.iter().map(|q| q.iter().map(|x| x + 0.2).collect()).collect();
            (Plant::new(p).unwrap(), Some(tg))
        }
        _ => {
            eprintln!("{usage}");
            std::process::exit(2);
        }
    };
    let s0 = plant.integrator_steps();
    measured(&mut plant, target.as_deref(), steps);
    println!("{kind} {n} {steps} steps: {} internal steps, tip {:?}", plant.integrator_steps() - s0, plant.outputs().arms[0].tip);
}
