//! Cost of one `fmi2DoStep` of LinkHydrodynamics through the exported C entry point: the
//! Morison strip drag and skin friction of the four links (closed-form strip integrals in the uniform current) from a
//! moving posture (inputs set once).

use criterion::{criterion_group, criterion_main, Criterion};
use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::Instance;
use LinkHydrodynamics::Model;

fn vr(name: &str) -> u32 {
    Model::interface().table.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).0 .0
}

fn bench(c: &mut Criterion) {
    let lib = hydroarm_fmi2_import::Library::load(&hydroarm_fmi2_import::built_library("LinkHydrodynamics"), "").unwrap();
    let inst = Instance::new(&lib.api, "bench", &Model::interface().guid, None, false).unwrap();
    inst.initialize(0.0, None).unwrap();
    let mut kin = Vec::new();
    for arm in ["arm_left", "arm_right"] {
        for i in 1..=2 {
            for s in ["y", "z", "phi", "v_y", "v_z", "omega"] {
                kin.push(vr(&format!("{arm}.link[{i}].{s}")));
            }
        }
    }
    let values: Vec<f64> = (0..kin.len()).map(|j| 0.3 * (j as f64).sin()).collect();
    inst.set_real(&kin, &values).unwrap();
    let h = 1e-3;
    let mut k = 0u64;
    c.bench_function("LinkHydrodynamics fmi2DoStep 1 ms (4 links, closed-form strip integrals)", |b| {
        b.iter(|| {
            inst.do_step(k as f64 * h, h).unwrap();
            k += 1;
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
