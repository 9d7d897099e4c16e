//! Cost of one `fmi2DoStep` of the controller (hybrid mode, both arms in contact, every
//! tau_H part on) through the exported C entry point. Criterion prints the estimate; the
//! median is in target/criterion/*/new/estimates.json ("median").

use criterion::{criterion_group, criterion_main, Criterion};
use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::Instance;
use HybridImpedanceController::Model;

mod in_contact;
use in_contact::in_contact;

fn library() -> std::path::PathBuf {
    hydroarm_fmi2_import::built_library("HybridImpedanceController")
}

fn bench(c: &mut Criterion) {
    let lib = hydroarm_fmi2_import::Library::load(&library(), "").unwrap();
    let inst = Instance::new(&lib.api, "bench", &Model::interface().guid, None, false).unwrap();
    let h = 1e-3;
    let mut k = in_contact(&inst);
    c.bench_function("HybridImpedanceController fmi2DoStep (hybrid, both arms in contact)", |b| {
        b.iter(|| {
            inst.do_step(k as f64 * h, h).unwrap();
            k += 1;
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
