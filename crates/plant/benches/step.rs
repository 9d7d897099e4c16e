use criterion::{black_box, criterion_group, criterion_main, Criterion};

mod trajectories;
use trajectories::{free, pressing, pressing_in_gust};

fn bench(c: &mut Criterion) {
    for n in [1usize, 2, 3, 6, 12] {
        c.bench_function(&format!("plant step 1 ms, {n} links/arm, free motion"), |b| {
            let (base, target) = free(n);
            let mut plant = base.clone();
            let mut t = plant.time();
            let mut i = 0;
            let mut tau = vec![0.0; n];
            b.iter(|| {
                if i == 2000 {
                    plant = base.clone();
                    t = plant.time();
                    i = 0;
                }
                for (a, q_target) in target.iter().enumerate() {
                    let o = &plant.outputs().arms[a];
                    for j in 0..n {
                        tau[j] = 5.0 * (q_target[j] - o.q[j]) - 1.0 * o.qd[j];
                    }
                    plant.set_torques(a, &tau).unwrap();
                }
                plant.step(t, 1e-3).unwrap();
                t += 1e-3;
                i += 1;
                black_box(plant.outputs().arms[0].tip)
            })
        });
    }
    c.bench_function("plant step 1 ms, default model pressing in the gust's up-ramp", |b| {
        let base = pressing_in_gust(2);
        let mut plant = base.clone();
        let mut t = plant.time();
        let mut i = 0;
        b.iter(|| {
            if i == 1000 {
                // stay inside the 1 s up-ramp
                plant = base.clone();
                t = plant.time();
                i = 0;
            }
            plant.step(t, 1e-3).unwrap();
            t += 1e-3;
            i += 1;
            black_box(plant.outputs().arms[0].tip)
        })
    });
    for n in [2usize, 1, 3, 6, 12] {
        let name = if n == 2 { "plant step 1 ms, default model (2 links/arm, passive foundation)".to_string() } else { format!("plant step 1 ms, {n} links/arm") };
        c.bench_function(&name, |b| {
            let base = pressing(n);
            let mut plant = base.clone();
            let mut t = plant.time();
            let mut i = 0;
            b.iter(|| {
                if i == 2000 {
                    // keep the benchmarked trajectory in the same regime
                    plant = base.clone();
                    t = plant.time();
                    i = 0;
                }
                plant.step(t, 1e-3).unwrap();
                t += 1e-3;
                i += 1;
                black_box(plant.outputs().arms[0].tip)
            })
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(3)).warm_up_time(std::time::Duration::from_secs(1));
    targets = bench
}
criterion_main!(benches);
