use criterion::{black_box, criterion_group, criterion_main, Criterion};
use hydroarm_plant::chain::tip_position;
use hydroarm_plant::{posture_at_gap, BasePose, Plant, PlantParams};
use nalgebra::Vector2;

/// Both tips pressing on the surface: 0.5 s of a joint PD towards a posture inside it, then
/// the last torques are held, so the benchmark sees loaded, nearly static contact.
/// Two links: the default model with the surface raised 4 cm (tips start 1 cm above it), the
/// PD towards 1 cm inside. Three or more: the surface lowered along its normal until the
/// farther tip of the default bent posture is 1 cm above it, each arm starting 1 cm above it
/// (`posture_at_gap`), the PD (gains times N/2 for the longer lever) towards 5 cm inside, so
/// that every N presses (4-90 N per tip) and the figures compare the cost per body.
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
fn free(n: usize) -> (Plant, Vec<Vec<f64>>) {
    let p = PlantParams::with_links(n).calm();
    let target: Vec<Vec<f64>> = p.q0.iter().map(|q| q.iter().map(|x| x + 0.2).collect()).collect();
    (Plant::new(p).unwrap(), target)
}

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
