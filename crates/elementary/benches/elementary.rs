//! `sin_cos` and `tanh` against std (the platform libm) on the plant's argument
//! distributions (`args.rs`), 1024 calls per iteration; divide the time by 1024 for one call.
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::time::Duration;

mod args;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("sin_cos_angles");
    g.warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(2));
    let xs = args::angles();
    g.bench_function("std", |b| {
        b.iter(|| {
            black_box(&xs)
                .iter()
                .map(|&x| {
                    let (s, c) = x.sin_cos();
                    s + c
                })
                .sum::<f64>()
        })
    });
    g.bench_function("elementary", |b| {
        b.iter(|| {
            black_box(&xs)
                .iter()
                .map(|&x| {
                    let (s, c) = hydroarm_elementary::sin_cos(x);
                    s + c
                })
                .sum::<f64>()
        })
    });
    g.finish();
    for (name, xs) in args::tanh_sets() {
        let mut g = c.benchmark_group(format!("tanh_{name}"));
        g.warm_up_time(Duration::from_secs(1))
            .measurement_time(Duration::from_secs(2));
        g.bench_function("std", |b| {
            b.iter(|| black_box(&xs).iter().map(|&x| x.tanh()).sum::<f64>())
        });
        g.bench_function("elementary", |b| {
            b.iter(|| {
                black_box(&xs)
                    .iter()
                    .map(|&x| hydroarm_elementary::tanh(x))
                    .sum::<f64>()
            })
        });
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
