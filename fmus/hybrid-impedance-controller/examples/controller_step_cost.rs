//! The cost of the controller's `fmi2DoStep` as an instruction count, independent of the
//! machine's load: the set-up of `benches/do_step.rs` (hybrid mode, both arms in contact,
//! measured current, 1000 steps past contact detection and the force ramp), then `STEPS`
//! (default 2000) steps of 1 ms through the C entry point inside `measured`, and the held
//! outputs afterwards (an FNV-1a checksum of every Real output's bits, printed to compare builds bit for bit).
//! Under callgrind:
//!
//! ```sh
//! cargo build --release -p hybrid-impedance-controller-fmu --example controller_step_cost
//! valgrind --tool=callgrind --toggle-collect='controller_step_cost::measured' \
//!     target/release/examples/controller_step_cost 2000
//! ```
//!
//! gives the instructions of the `STEPS` calls (the set-up is not collected);
//! `callgrind_annotate --inclusive=yes` on its output splits them by function.
use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::{built_library, Instance, Library};
use HybridImpedanceController::Model;

#[path = "../benches/in_contact/mod.rs"]
mod in_contact;
use in_contact::in_contact;

#[inline(never)]
fn measured(inst: &Instance, from: u64, steps: u64) {
    let h = 1e-3;
    for k in from..from + steps {
        inst.do_step(k as f64 * h, h).unwrap();
    }
}

fn main() {
    let steps: u64 = std::env::args().nth(1).map_or(2000, |s| s.parse().expect("STEPS: a number of steps"));
    let lib = Library::load(&built_library("HybridImpedanceController"), "").unwrap();
    let inst = Instance::new(&lib.api, "cost", &Model::interface().guid, None, false).unwrap();
    let from = in_contact(&inst);
    measured(&inst, from, steps);
    let outputs = Model::interface().table.real_outputs();
    let values = inst.get_real(&outputs).unwrap();
    println!("{steps} steps of fmi2DoStep from t = 1 s; {} Real outputs", outputs.len());
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    for b in values.iter().flat_map(|x| x.to_bits().to_le_bytes()) {
        hash = (hash ^ b as u64).wrapping_mul(0x0100_0000_01b3);
    }
    println!("output checksum {hash:016x}");
}
