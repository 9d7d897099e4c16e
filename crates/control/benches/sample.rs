//! One `Controller::sample` call (both arms, hybrid mode, all compensation terms on), with
//! the plant-crate-backed nominal model and with a closed-form two-link model.
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use hydroarm_control::*;
use std::f64::consts::{FRAC_PI_2, PI};

fn inputs<'a>(ql: &'a [f64], qr: &'a [f64], qd: &'a [f64]) -> Inputs<'a> {
    Inputs {
        left: ArmInputs { q: ql, qd, force_normal: 9.5, force_tangential: -2.8 },
        right: ArmInputs { q: qr, qd, force_normal: 10.3, force_tangential: -3.1 },
        current: Some([0.3, 0.0]),
    }
}

fn bench(c: &mut Criterion) {
    let ql = [PI + 0.6 + FRAC_PI_2, -1.2];
    let qr = [FRAC_PI_2 - 0.6, 1.2];
    let qd = [0.05, -0.1];
    let p = ControllerParams { mode: Mode::Hybrid, ..Default::default() };
    let mut ctrl = Controller::with_plant_defaults(p).unwrap();
    // Advance into the contact phase so every term is active.
    let mut t = 0.0;
    for _ in 0..600 {
        ctrl.sample(t, 1e-3, &inputs(&ql, &qr, &qd));
        t += 1e-3;
    }
    let mut out = Outputs::default();
    let snap = ctrl.snapshot();
    c.bench_function("sample_hybrid_plant_nominal", |b| {
        b.iter(|| {
            ctrl.restore(&snap);
            ctrl.sample_into(black_box(t), 1e-3, black_box(&inputs(&ql, &qr, &qd)), &mut out);
            black_box(&out);
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
