//! Cost of one `fmi2DoStep` of 1 ms of the default model (2 links per arm, passive
//! foundation, Table 2 parameters) through the exported C entry point, with both tips
//! pressing on the moving surface (constant torques and a downward force on the outer links).

use criterion::{criterion_group, criterion_main, Criterion};
use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::Instance;
use DualArmDynamics::Model;

fn library() -> std::path::PathBuf {
    hydroarm_fmi2_import::built_library("DualArmDynamics")
}

fn vr(name: &str) -> u32 {
    Model::interface().table.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).0 .0
}

fn bench(c: &mut Criterion) {
    let lib = hydroarm_fmi2_import::Library::load(&library(), "").unwrap();
    let guid = &Model::interface().guid;
    let inst = Instance::new(&lib.api, "bench", guid, None, false).unwrap();
    inst.initialize(0.0, None).unwrap();
    let torques = [vr("arm_left.tau[1]"), vr("arm_left.tau[2]"), vr("arm_right.tau[1]"), vr("arm_right.tau[2]")];
    inst.set_real(&torques, &[0.5, 0.5, -0.5, -0.5]).unwrap();
    inst.set_real(&[vr("arm_left.link[2].wrench.F_z"), vr("arm_right.link[2].wrench.F_z")], &[-20.0, -20.0]).unwrap();
    let h = 1e-3;
    let mut k = 0u64;
    while k < 500 {
        inst.do_step(k as f64 * h, h).unwrap();
        k += 1;
    }
    let contact = inst.get_boolean(&[vr("arm_left.tip.contact"), vr("arm_right.tip.contact")]).unwrap();
    assert!(contact.iter().all(|&c| c), "both tips should press on the surface after the warm-up");
    let state = inst.get_fmu_state().unwrap();
    c.bench_function("DualArmDynamics fmi2DoStep 1 ms (default model, in contact)", |b| {
        b.iter(|| {
            if k == 2500 {
                inst.set_fmu_state(&state).unwrap();
                k = 500;
            }
            inst.do_step(k as f64 * h, h).unwrap();
            k += 1;
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
