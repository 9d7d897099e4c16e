//! `fmi2DoStep` of HybridImpedanceController allocates no heap memory after initialization:
//! a counting global allocator wraps the system one, and the exported entry points are called
//! from the library linked into this test (so the FMU's allocations go through that allocator
//! too). The run goes through the approach, contact detection and the contact phase in hybrid
//! mode with every tau_H part on and the measured current in use, with inputs that change
//! every step.

use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::{count_allocations, Api, CountingAllocator, Instance};
use hydroarm_plant::{posture_at_gap, ArmModel, Surface};
use HybridImpedanceController::{Model, MODE_HYBRID};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// The FMI functions of the library linked into this test binary.
fn api() -> Api {
    hydroarm_fmi2_import::linked_api!(HybridImpedanceController::fmi2_exports)
}

fn vr(name: &str) -> u32 {
    Model::interface().table.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).0 .0
}

#[test]
fn a_coupled_step_allocates_nothing_after_initialization() {
    let api = api();
    let inst = Instance::new(&api, "no_alloc", &Model::interface().guid, None, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_integer(&[vr("mode")], &[MODE_HYBRID]).unwrap();
    inst.set_boolean(&[vr("water.current.measured")], &[true]).unwrap();
    inst.exit_initialization_mode().unwrap();
    let forces = [vr("arm_left.sensor.F_n"), vr("arm_right.sensor.F_n"), vr("arm_left.sensor.F_t"), vr("arm_right.sensor.F_t")];
    let rates = [vr("arm_left.qd[1]"), vr("arm_left.qd[2]"), vr("arm_right.qd[1]"), vr("arm_right.qd[2]"), vr("water.current.v_y")];
    let contact = [vr("arm_left.contact"), vr("arm_right.contact")];
    // both tips 2 mm inside the default surface (the contact detection's distance gate)
    let surface = Surface::default();
    let ql = posture_at_gap(&ArmModel::default_left(), true, &surface, -0.002).unwrap();
    let qr = posture_at_gap(&ArmModel::default_right(), false, &surface, -0.002).unwrap();
    let angles = [vr("arm_left.q[1]"), vr("arm_left.q[2]"), vr("arm_right.q[1]"), vr("arm_right.q[2]")];
    inst.set_real(&angles, &[ql[0], ql[1], qr[0], qr[1]]).unwrap();
    let outputs = Model::interface().table.real_outputs();
    let mut values = vec![0.0; outputs.len()];
    let mut exchange = 0;
    let h = 1e-3;
    let (mut steps, mut contact_steps) = (0u64, 0u64);
    let mut allocating_steps = vec![];
    let mut total = 0;
    assert_eq!(count_allocations(|| Vec::<u8>::with_capacity(8)).1, 1, "the counting allocator counts");
    for k in 0..3000u64 {
        let w = 0.05 * (k as f64 * 0.01).sin();
        // no force for the first 0.3 s, then the tips press with about 10 N
        let f = if k < 300 { 0.0 } else { 10.0 + w };
        exchange += count_allocations(|| inst.set_real(&forces, &[f, f + 0.5, -2.8 * f / 10.0, -3.1 * f / 10.0]).unwrap()).1;
        exchange += count_allocations(|| inst.set_real(&rates, &[0.05 + w, -0.1, -0.05, 0.1 - w, 0.3]).unwrap()).1;
        let (status, n) = count_allocations(|| unsafe { (api.fmi2DoStep)(inst.component, k as f64 * h, h, 1) });
        assert_eq!(status, 0, "fmi2DoStep at step {k}");
        total += n;
        if n > 0 && allocating_steps.len() < 10 {
            allocating_steps.push((k, n));
        }
        exchange += count_allocations(|| inst.get_real_into(&outputs, &mut values).unwrap()).1;
        steps += 1;
        if inst.get_boolean(&contact).unwrap().iter().all(|&c| c) {
            contact_steps += 1;
        }
    }
    println!("{steps} steps ({contact_steps} with both arms in contact): {total} heap allocations inside fmi2DoStep; first allocating steps (step, count): {allocating_steps:?}");
    assert!(contact_steps > 1000, "the run must reach the contact phase");
    println!("fmi2SetReal of the inputs and fmi2GetReal of all {} Real outputs: {exchange} heap allocations", outputs.len());
    assert_eq!(total, 0, "fmi2DoStep allocated");
    assert_eq!(exchange, 0, "fmi2SetReal or fmi2GetReal allocated");
}
