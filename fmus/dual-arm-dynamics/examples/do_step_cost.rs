//! The cost of `fmi2DoStep` as an instruction count, independent of the machine's load: the
//! set-up of `benches/do_step.rs` (default model, both tips pressing after 0.5 s), then
//! `STEPS` (default 2000) steps of 1 ms through the C entry point inside `measured`. Under
//! callgrind:
//!
//! ```sh
//! cargo build --release -p dual-arm-dynamics-fmu --example do_step_cost
//! valgrind --tool=callgrind --toggle-collect='do_step_cost::measured' \
//!     target/release/examples/do_step_cost 2000
//! ```
//!
//! gives the instructions of the `STEPS` calls (the set-up is not collected);
//! `callgrind_annotate --inclusive=yes` on its output splits them into `Plant::step` and the
//! FMU layer around it.
use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::{built_library, Instance, Library};
use DualArmDynamics::Model;

fn vr(name: &str) -> u32 {
    Model::interface().table.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).0 .0
}

#[inline(never)]
fn measured(inst: &Instance, from: u64, steps: u64) {
    let h = 1e-3;
    for k in from..from + steps {
        inst.do_step(k as f64 * h, h).unwrap();
    }
}

fn main() {
    let steps: u64 = std::env::args().nth(1).map_or(2000, |s| s.parse().expect("STEPS: a number of steps"));
    let lib = Library::load(&built_library("DualArmDynamics"), "").unwrap();
    let inst = Instance::new(&lib.api, "cost", &Model::interface().guid, None, false).unwrap();
    inst.initialize(0.0, None).unwrap();
    let torques = [vr("arm_left.tau[1]"), vr("arm_left.tau[2]"), vr("arm_right.tau[1]"), vr("arm_right.tau[2]")];
    inst.set_real(&torques, &[0.5, 0.5, -0.5, -0.5]).unwrap();
    inst.set_real(&[vr("arm_left.link[2].wrench.F_z"), vr("arm_right.link[2].wrench.F_z")], &[-20.0, -20.0]).unwrap();
    let h = 1e-3;
    for k in 0..500u64 {
        inst.do_step(k as f64 * h, h).unwrap();
    }
    let contact = inst.get_boolean(&[vr("arm_left.tip.contact"), vr("arm_right.tip.contact")]).unwrap();
    assert!(contact.iter().all(|&c| c), "both tips should press on the surface after the warm-up");
    measured(&inst, 500, steps);
    println!("{steps} steps of fmi2DoStep from t = 0.5 s");
}
