use criterion::{black_box, criterion_group, criterion_main, Criterion};
use hydroarm_ode::*;

struct Osc;
impl OdeSystem for Osc {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&mut self, _t: f64, x: &[f64], d: &mut [f64]) -> Result<(), RhsError> {
        d[0] = x[1];
        d[1] = -x[0];
        Ok(())
    }
}

fn bench(c: &mut Criterion) {
    c.bench_function("dopri5 oscillator 1 ms interval, rtol 1e-8", |b| {
        let mut ig = Dopri5::new(2, Tolerances { rtol: 1e-8, atol: 1e-10, ..Tolerances::default() });
        let mut x = [1.0, 0.0];
        let mut t = 0.0;
        b.iter(|| {
            ig.integrate(&mut Osc, t, t + 1e-3, &mut x).unwrap();
            t += 1e-3;
            black_box(x[0])
        })
    });
    c.bench_function("dopri5 oscillator 0..10 s, rtol 1e-8", |b| {
        b.iter(|| {
            let mut ig = Dopri5::new(2, Tolerances { rtol: 1e-8, atol: 1e-10, ..Tolerances::default() });
            let mut x = [1.0, 0.0];
            ig.integrate(&mut Osc, 0.0, black_box(10.0), &mut x).unwrap();
            black_box(x[0])
        })
    });
    c.bench_function("rk4 oscillator 1000 steps", |b| {
        let mut rk = Rk4::new(2);
        b.iter(|| {
            let mut x = [1.0, 0.0];
            rk.integrate(&mut Osc, 0.0, 1.0, 1000, &mut x).unwrap();
            black_box(x[0])
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
