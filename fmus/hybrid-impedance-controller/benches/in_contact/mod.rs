//! The controller state the `do_step` benchmark and `examples/controller_step_cost.rs` measure
//! from: one definition for both.
use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::Instance;
use HybridImpedanceController::{Model, MODE_HYBRID};

fn vr(name: &str) -> u32 {
    Model::interface().table.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).0 .0
}

/// Initialises `inst` in hybrid mode with the current measured, holds both arms' sensor
/// forces and joint rates at contact values and runs 1000 steps of 1 ms (past contact
/// detection and the force ramp, so every tau_H part is on). Returns the next step's index.
pub fn in_contact(inst: &Instance) -> u64 {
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
    for k in 0..1000u64 {
        inst.do_step(k as f64 * h, h).unwrap();
    }
    1000
}
