//! Cost of one `fmi2DoStep` of the controller (hybrid mode, both arms in contact, every
//! tau_H part on) through the exported C entry point. Criterion prints the estimate; the
//! median is in target/criterion/*/new/estimates.json ("median").

use criterion::{criterion_group, criterion_main, Criterion};
use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::Instance;
use HybridImpedanceController::{Model, MODE_HYBRID};

fn library() -> std::path::PathBuf {
    hydroarm_fmi2_import::built_library("HybridImpedanceController")
}

fn vr(name: &str) -> u32 {
    Model::interface().table.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).0 .0
}

fn bench(c: &mut Criterion) {
    let lib = hydroarm_fmi2_import::Library::load(&library(), "").unwrap();
    let inst = Instance::new(&lib.api, "bench", &Model::interface().guid, None, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_integer(&[vr("mode")], &[MODE_HYBRID]).unwrap();
    inst.set_boolean(&[vr("water.current.measured")], &[true]).unwrap();
    inst.exit_initialization_mode().unwrap();
    let forces = [vr("arm_left.sensor.F_n"), vr("arm_right.sensor.F_n"), vr("arm_left.sensor.F_t"), vr("arm_right.sensor.F_t")];
    let rates = [vr("arm_left.qd[1]"), vr("arm_left.qd[2]"), vr("arm_right.qd[1]"), vr("arm_right.qd[2]"), vr("water.current.v_y")];
    inst.set_real(&forces, &[9.5, 10.5, -2.8, -3.1]).unwrap();
    inst.set_real(&rates, &[0.05, -0.1, -0.05, 0.1, 0.3]).unwrap();
    let h = 1e-3;
    let mut k = 0u64;
    while k < 1000 {
        inst.do_step(k as f64 * h, h).unwrap(); // past contact detection and the force ramp
        k += 1;
    }
    c.bench_function("HybridImpedanceController fmi2DoStep (hybrid, both arms in contact)", |b| {
        b.iter(|| {
            inst.do_step(k as f64 * h, h).unwrap();
            k += 1;
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
