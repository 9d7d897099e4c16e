//! Cost of one `fmi2DoStep` of 1 ms through the exported C entry point, in contact
//! (after 1 s of the default experiment, where the tip presses on the wall).

use criterion::{criterion_group, criterion_main, Criterion};
use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::Instance;
use PassiveFoundation::Model;

fn library() -> std::path::PathBuf {
    hydroarm_fmi2_import::built_library("PassiveFoundation")
}

fn bench(c: &mut Criterion) {
    let lib = hydroarm_fmi2_import::Library::load(&library(), "").unwrap();
    let guid = &Model::interface().guid;
    let inst = Instance::new(&lib.api, "bench", guid, None, false).unwrap();
    inst.initialize(0.0, None).unwrap();
    let h = 1e-3;
    let mut k = 0u64;
    while k < 1000 {
        inst.do_step(k as f64 * h, h).unwrap();
        k += 1;
    }
    let state = inst.get_fmu_state().unwrap();
    c.bench_function("PassiveFoundation fmi2DoStep 1 ms (in contact)", |b| {
        b.iter(|| {
            if k % 1000 == 0 {
                inst.set_fmu_state(&state).unwrap();
                k = 1000;
            }
            inst.do_step(k as f64 * h, h).unwrap();
            k += 1;
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
