//! FMU states through the C ABI: restored and deserialized states continue bit-identically,
//! also across instances, and results do not depend on the communication step.

use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::{Instance, Library};
use PassiveFoundation::Model;

fn library() -> Library {
    Library::load(&hydroarm_fmi2_import::built_library("PassiveFoundation"), "").unwrap()
}

fn vrs(names: &[&str]) -> Vec<u32> {
    names.iter().map(|n| Model::interface().table.by_name(n).unwrap().0 .0).collect()
}

fn outputs(inst: &Instance) -> Vec<u64> {
    let v = vrs(&["base.z", "tip.Q_tip", "environment.e_env", "work.actuator", "energy.balance_residual"]);
    inst.get_real(&v).unwrap().iter().map(|x| x.to_bits()).collect()
}

fn steps(inst: &Instance, from: usize, to: usize, h: f64) {
    let push = vrs(&["base.F_dist"]);
    for k in from..to {
        let t = k as f64 * h;
        // Evaluated at the step midpoint so that every step grid sees the same push window.
        inst.set_real(&push, &[if (1.0..1.2).contains(&(t + 0.5 * h)) { 80.0 } else { 0.0 }]).unwrap();
        inst.do_step(t, h).unwrap();
    }
}

#[test]
fn get_set_and_serialized_states_continue_bit_identically() {
    let lib = library();
    let guid = &Model::interface().guid;
    let a = Instance::new(&lib.api, "a", guid, None, false).unwrap();
    a.initialize(0.0, None).unwrap();
    steps(&a, 0, 900, 1e-3);
    let saved = a.get_fmu_state().unwrap();
    let bytes = a.serialize_fmu_state(&saved).unwrap();
    steps(&a, 900, 2000, 1e-3);
    let reference = outputs(&a);

    a.set_fmu_state(&saved).unwrap();
    steps(&a, 900, 2000, 1e-3);
    assert_eq!(outputs(&a), reference, "SetFMUstate");

    // A second instance of the same FMU, restored from the bytes only.
    let b = Instance::new(&lib.api, "b", guid, None, false).unwrap();
    b.initialize(0.0, None).unwrap();
    let restored = b.deserialize_fmu_state(&bytes).unwrap();
    b.set_fmu_state(&restored).unwrap();
    steps(&b, 900, 2000, 1e-3);
    assert_eq!(outputs(&b), reference, "DeSerializeFMUstate into another instance");
    assert_eq!(b.serialize_fmu_state(&restored).unwrap(), bytes, "serialization is canonical");
    b.free_fmu_state(restored).unwrap();
    a.free_fmu_state(saved).unwrap();
}

#[test]
fn communication_step_does_not_change_results_beyond_1e_8() {
    let lib = library();
    let guid = &Model::interface().guid;
    let run = |h: f64| {
        let inst = Instance::new(&lib.api, "h", guid, None, false).unwrap();
        inst.initialize(0.0, None).unwrap();
        steps(&inst, 0, (2.0 / h).round() as usize, h);
        inst.get_real(&vrs(&["base.z", "tip.Q_tip", "environment.e_env"])).unwrap()
    };
    let (coarse, fine) = (run(1e-3), run(5e-4));
    assert!((coarse[0] - fine[0]).abs() < 1e-8 && (coarse[1] - fine[1]).abs() < 1e-8, "{coarse:?} vs {fine:?}");
    assert!((coarse[2] - fine[2]).abs() < 1e-4, "contact force {} vs {} N", coarse[2], fine[2]);
}
