//! Cost of a 1 ms plant step with flexible links (both links of both arms RFEM beams, the
//! Table 2 plant in calm water, free motion under a joint PD): against the segment count n
//! at the aluminium-tube EI, and against EI at the default n, with the Rosenbrock-W
//! integrator (the default for flexible links) and, where it finishes, Dopri5.
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use hydroarm_plant::{Integrator, Plant, DEFAULT_SEGMENTS};

mod trajectories;
use trajectories::{flexible, EI_ALUMINIUM};

/// One 1 ms step of the benchmarked trajectory (joint PD towards `target`).
fn step(plant: &mut Plant, target: &[Vec<f64>], tau: &mut [f64], t: f64) {
    for (a, q_target) in target.iter().enumerate() {
        let o = &plant.outputs().arms[a];
        for j in 0..2 {
            tau[j] = 5.0 * (q_target[j] - o.q[j]) - 1.0 * o.qd[j];
        }
        plant.set_torques(a, tau).unwrap();
    }
    plant.step(t, 1e-3).unwrap();
}

fn run(c: &mut Criterion, name: &str, n: usize, ei: f64, integrator: Integrator) {
    let mut counted = false;
    c.bench_function(name, |b| {
        let (base, target) = flexible(n, ei, integrator);
        let mut tau = vec![0.0; 2];
        // the integrator's internal steps per 1 ms over the 1000 steps the benchmark cycles
        // through (deterministic), to tell the cost per step from the step count
        if !counted {
            counted = true;
            let mut plant = base.clone();
            let (mut t, s0) = (plant.time(), plant.integrator_steps());
            for _ in 0..1000 {
                step(&mut plant, &target, &mut tau, t);
                t += 1e-3;
            }
            println!("{name}: {:.2} internal steps per 1 ms", (plant.integrator_steps() - s0) as f64 / 1000.0);
        }
        let mut plant = base.clone();
        let mut t = plant.time();
        let mut i = 0;
        b.iter(|| {
            if i == 1000 {
                plant = base.clone();
                t = plant.time();
                i = 0;
            }
            step(&mut plant, &target, &mut tau, t);
            t += 1e-3;
            i += 1;
            black_box(plant.outputs().arms[0].tip)
        })
    });
}

fn bench(c: &mut Criterion) {
    for n in [1usize, 2, 4, 8, 16] {
        run(c, &format!("flexible plant step 1 ms, aluminium EI, {n} segments/link, Rosenbrock-W"), n, EI_ALUMINIUM, Integrator::Auto);
    }
    for ei in [50.0, 500.0, 5e3, EI_ALUMINIUM, 10.0 * EI_ALUMINIUM] {
        run(c, &format!("flexible plant step 1 ms, EI {ei:.3e} N m^2, {DEFAULT_SEGMENTS} segments/link, Rosenbrock-W"), DEFAULT_SEGMENTS, ei, Integrator::Auto);
    }
    for ei in [50.0, 500.0, 5e3] {
        run(c, &format!("flexible plant step 1 ms, EI {ei:.3e} N m^2, {DEFAULT_SEGMENTS} segments/link, Dopri5"), DEFAULT_SEGMENTS, ei, Integrator::Dopri5);
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(2)).warm_up_time(std::time::Duration::from_millis(500));
    targets = bench
}
criterion_main!(benches);
