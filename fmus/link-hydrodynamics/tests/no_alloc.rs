//! A coupled step of LinkHydrodynamics (`fmi2SetReal` of the inputs, `fmi2DoStep`, `fmi2GetReal`
//! of every Real output) allocates no heap memory after initialization (a
//! counting global allocator; the entry points of the library linked into this test), with
//! kinematics inputs that change every step, through the gust and with waves on.

use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::{count_allocations, Api, CountingAllocator, Instance};
use LinkHydrodynamics::Model;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn vr(name: &str) -> u32 {
    Model::interface().table.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).0 .0
}

#[test]
fn a_coupled_step_allocates_nothing_after_initialization() {
    let api: Api = hydroarm_fmi2_import::linked_api!(LinkHydrodynamics::fmi2_exports);
    let inst = Instance::new(&api, "no_alloc", &Model::interface().guid, None, false).unwrap();
    inst.set_real(&[vr("wave.height")], &[0.5]).unwrap();
    inst.initialize(0.0, None).unwrap();
    let kin: Vec<u32> = ["y", "z", "phi", "v_y", "v_z", "omega"].iter().map(|s| vr(&format!("arm_right.link[2].{s}"))).collect();
    let fz = [vr("arm_right.link[2].wrench.F_z")];
    let outputs = Model::interface().table.real_outputs();
    let mut values = vec![0.0; outputs.len()];
    let mut exchange = 0;
    let h = 1e-3;
    let mut total = 0;
    let mut moved = 0;
    assert_eq!(count_allocations(|| Vec::<u8>::with_capacity(8)).1, 1, "the counting allocator counts");
    for k in 0..4000u64 {
        let s = (k as f64 * 0.01).sin();
        exchange += count_allocations(|| inst.set_real(&kin, &[0.3, -0.5, 2.5 + s, 0.2 * s, -0.1, s]).unwrap()).1;
        let before = inst.get_real(&fz).unwrap()[0];
        let (status, n) = count_allocations(|| unsafe { (api.fmi2DoStep)(inst.component, k as f64 * h, h, 1) });
        assert_eq!(status, 0, "fmi2DoStep at step {k}");
        total += n;
        exchange += count_allocations(|| inst.get_real_into(&outputs, &mut values).unwrap()).1;
        moved += (inst.get_real(&fz).unwrap()[0] != before) as u32;
    }
    println!("4000 steps, the wrench changed in {moved}: {total} heap allocations inside fmi2DoStep");
    assert!(moved > 3900, "the outputs must follow the inputs");
    println!("fmi2SetReal of the inputs and fmi2GetReal of all {} Real outputs: {exchange} heap allocations", outputs.len());
    assert_eq!(total, 0, "fmi2DoStep allocated");
    assert_eq!(exchange, 0, "fmi2SetReal or fmi2GetReal allocated");
}
