//! The flexible plant's cost in the Table 2 closed loop against the rigid plant's, measured
//! in one run: `table2` (plant `DualArmDynamics`) and `flexible_aluminium` (plant
//! `DualArmDynamicsFlexible`, aluminium links, 5 segments each) with each of the four
//! presets that `hydroarm compare` runs (5 s at 1 ms: approach, contact, the gust from 3 s),
//! alternating scenario by scenario for `ROUNDS` rounds. Per scenario it prints the median
//! over the rounds of the time inside the two FMUs' `fmi2DoStep` (plant and controller) per
//! coupled step, of the run's wall time per step, and their ratios flexible / rigid.
//!
//! `cargo run --release -p hydroarm --example flexible_cost -- [FMU_DIR] [ROUNDS]`
//! (defaults: `target/fmu`, 5).
use hydroarm::scenario::Scenario;
use hydroarm::{plan, Fmus};
use std::time::Instant;

const PRESETS: [&str; 4] = ["conventional", "hybrid_itae", "conventional_itae", "hybrid_equal_effort"];

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dir = std::path::PathBuf::from(args.first().cloned().unwrap_or_else(|| "target/fmu".into()));
    let rounds: usize = args.get(1).map(|r| r.parse().expect("ROUNDS: a whole number")).unwrap_or(5);
    let names = ["table2", "flexible_aluminium"];
    let scenarios: Vec<Scenario> = names.iter().map(|n| Scenario::named_or_file(n).expect("scenario")).collect();
    let fmus: Vec<Fmus> = scenarios.iter().map(|s| Fmus::open(s, &dir).expect("FMUs (cargo xtask package)")).collect();
    // per scenario and round: us per coupled step inside fmi2DoStep, and of wall time
    let mut inside = vec![vec![]; names.len()];
    let mut wall = vec![vec![]; names.len()];
    for round in 0..rounds {
        for (k, (s, f)) in scenarios.iter().zip(&fmus).enumerate() {
            let (mut t_in, mut t_wall, mut steps) = (0.0, 0.0, 0usize);
            for p in PRESETS {
                let mut pl = plan(s, f, p, &[]).expect("plan");
                pl.set_profiling(true);
                let t0 = Instant::now();
                pl.run().expect("run");
                t_wall += t0.elapsed().as_secs_f64();
                t_in += pl.do_step_time().as_secs_f64();
                steps += pl.steps();
            }
            let us = |t: f64| t * 1e6 / steps as f64;
            println!("round {round}: {:<20} {:8.2} us per coupled step inside the two fmi2DoStep, {:8.2} us wall ({} steps)", names[k], us(t_in), us(t_wall), steps);
            inside[k].push(us(t_in));
            wall[k].push(us(t_wall));
        }
    }
    let m_in: Vec<f64> = inside.iter_mut().map(|v| median(v)).collect();
    let m_wall: Vec<f64> = wall.iter_mut().map(|v| median(v)).collect();
    for k in 0..names.len() {
        println!("median of {rounds} rounds: {:<20} {:8.2} us inside fmi2DoStep, {:8.2} us wall per coupled step", names[k], m_in[k], m_wall[k]);
    }
    println!(
        "flexible_aluminium / table2: {:.2}x inside fmi2DoStep (plant + controller), {:.2}x wall",
        m_in[1] / m_in[0],
        m_wall[1] / m_wall[0]
    );
}
