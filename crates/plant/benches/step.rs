use criterion::{black_box, criterion_group, criterion_main, Criterion};
use hydroarm_plant::{Plant, PlantParams};

fn pressing(n: usize) -> Plant {
    let mut p = PlantParams::with_links(n);
    p.surface.offset = -0.72;
    let mut plant = Plant::new(p).unwrap();
    // a constant torque and 0.5 s of warm-up so the benchmark sees a moving, loaded arm
    plant.set_torques(0, &vec![-0.5; n]).unwrap();
    plant.set_torques(1, &vec![0.5; n]).unwrap();
    let mut t = 0.0;
    for _ in 0..500 {
        plant.step(t, 1e-3).unwrap();
        t += 1e-3;
    }
    plant
}

fn bench(c: &mut Criterion) {
    for n in [2usize, 1, 3, 6] {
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
