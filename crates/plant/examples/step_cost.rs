//! The plant's cost per 1 ms step as an instruction count, independent of the machine's load:
//! runs `STEPS` steps of one of the benchmarks' trajectories (`crates/plant/benches`:
//! `press N` both tips pressing with N links per arm, `gust N` the same in the gust's
//! up-ramp (uniform accelerating water), `waves N` / `waves8 N` the same in Airy waves (H 1 m,
//! T 4 s) with the linearised strip law / 8-point quadrature, `free N` free motion, `flex n` all four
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
use hydroarm_plant::{Integrator, Plant};

#[path = "../benches/trajectories/mod.rs"]
mod trajectories;
use trajectories::{flexible, free, pressing, pressing_in_gust, pressing_in_waves, EI_ALUMINIUM};

/// Joint PD torques towards `target`.
fn pd(plant: &mut Plant, target: &[Vec<f64>], kp: f64, kd: f64) {
    for (a, q_target) in target.iter().enumerate() {
        let o = &plant.outputs().arms[a];
        let tau: Vec<f64> = (0..q_target.len()).map(|j| kp * (q_target[j] - o.q[j]) - kd * o.qd[j]).collect();
        plant.set_torques(a, &tau).unwrap();
    }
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
    let usage = "usage: step_cost press|gust|waves|waves8|free|flex N STEPS";
    if a.len() != 4 {
        eprintln!("{usage}");
        std::process::exit(2);
    }
    let (kind, n, steps): (&str, usize, usize) = (&a[1], a[2].parse().expect(usage), a[3].parse().expect(usage));
    let (mut plant, target) = match kind {
        "press" => (pressing(n), None),
        "gust" => (pressing_in_gust(n), None),
        "waves" => (pressing_in_waves(n, 0), None),
        "waves8" => (pressing_in_waves(n, 8), None),
        "free" => {
            let (plant, target) = free(n);
            (plant, Some(target))
        }
        "flex" => {
            let (plant, target) = flexible(n, EI_ALUMINIUM, Integrator::Auto);
            (plant, Some(target))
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
