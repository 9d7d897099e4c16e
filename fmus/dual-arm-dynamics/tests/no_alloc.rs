//! `fmi2DoStep` of DualArmDynamics allocates no heap memory after initialization: a counting
//! global allocator wraps the system one, and the exported entry points are called from the
//! library linked into this test (so the FMU's allocations go through that allocator too).
//! The run covers the regimes of the default experiment: free motion, both tips pressing on
//! the moving surface, and the gust's onset and raised-cosine ramp (internal steps split at
//! its kinks), with torques that change every step as from a controller. `fmi2GetFMUstate`
//! into the state saved the step before (the master's overwrite of an existing
//! `fmi2FMUstate`, every step) allocates nothing either.

use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::{count_allocations, Api, CountingAllocator, Instance};
use DualArmDynamics::Model;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// The FMI functions of the library linked into this test binary.
fn api() -> Api {
    hydroarm_fmi2_import::linked_api!(DualArmDynamics::fmi2_exports)
}

fn vr(name: &str) -> u32 {
    Model::interface().table.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).0 .0
}

#[test]
fn a_coupled_step_allocates_nothing_after_initialization() {
    let api = api();
    let inst = Instance::new(&api, "no_alloc", &Model::interface().guid, None, false).unwrap();
    inst.initialize(0.0, None).unwrap();
    let tau = [vr("arm_left.tau[1]"), vr("arm_left.tau[2]"), vr("arm_right.tau[1]"), vr("arm_right.tau[2]")];
    let push = [vr("arm_left.link[2].wrench.F_z"), vr("arm_right.link[2].wrench.F_z")];
    let contact = [vr("arm_left.tip.contact"), vr("arm_right.tip.contact")];
    let onset = inst.get_real(&[vr("gust.onset")]).unwrap()[0];
    let speed = inst.get_real(&[vr("gust.speed")]).unwrap()[0];
    let outputs = Model::interface().table.real_outputs();
    let mut values = vec![0.0; outputs.len()];
    let mut exchange = 0;
    let h = 1e-3;
    let (mut steps, mut contact_steps, mut gust_steps) = (0u64, 0u64, 0u64);
    let mut allocating_steps = vec![];
    let mut total = 0;
    // the first save allocates the state; each later one overwrites it
    let mut state = None;
    inst.save_fmu_state(&mut state).unwrap();
    let mut saving = 0;
    assert_eq!(count_allocations(|| Vec::<u8>::with_capacity(8)).1, 1, "the counting allocator counts");
    for k in 0..4500u64 {
        let w = 0.05 * (k as f64 * 0.01).sin();
        exchange += count_allocations(|| inst.set_real(&tau, &[0.5 + w, 0.5 - w, -0.5 - w, -0.5 + w]).unwrap()).1;
        exchange += count_allocations(|| inst.set_real(&push, &[if k >= 300 { -20.0 } else { 0.0 }; 2]).unwrap()).1;
        let (status, n) = count_allocations(|| unsafe { (api.fmi2DoStep)(inst.component, k as f64 * h, h, 1) });
        assert_eq!(status, 0, "fmi2DoStep at step {k}");
        total += n;
        if n > 0 && allocating_steps.len() < 10 {
            allocating_steps.push((k, n));
        }
        exchange += count_allocations(|| inst.get_real_into(&outputs, &mut values).unwrap()).1;
        saving += count_allocations(|| inst.save_fmu_state(&mut state).unwrap()).1;
        steps += 1;
        if inst.get_boolean(&contact).unwrap().iter().all(|&c| c) {
            contact_steps += 1;
        }
        if speed != 0.0 && k as f64 * h >= onset {
            gust_steps += 1;
        }
    }
    println!("{steps} steps ({contact_steps} with both tips in contact, {gust_steps} in the gust): {total} heap allocations inside fmi2DoStep; first allocating steps (step, count): {allocating_steps:?}");
    assert!(contact_steps > 1000 && gust_steps > 1000, "the run must cover contact and the gust");
    println!("fmi2SetReal of the inputs and fmi2GetReal of all {} Real outputs: {exchange} heap allocations", outputs.len());
    println!("fmi2GetFMUstate into the existing state, every step: {saving} heap allocations");
    assert_eq!(total, 0, "fmi2DoStep allocated");
    assert_eq!(saving, 0, "fmi2GetFMUstate into an existing state allocated");
    inst.free_fmu_state(state.take().unwrap()).unwrap();
    assert_eq!(exchange, 0, "fmi2SetReal or fmi2GetReal allocated");
}
