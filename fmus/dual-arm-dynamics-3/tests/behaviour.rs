//! `libDualArmDynamics3.so` through its C ABI: three joints per arm, and the FMU is the
//! three-link plant of hydroarm-plant (`PlantParams::with_links(3)`) bit for bit.

use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::{Instance, Library};
use hydroarm_plant::{Plant, PlantParams};
use DualArmDynamics3::{Model, LINKS};

fn vr(name: &str) -> u32 {
    Model::interface().table.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).0 .0
}

#[test]
fn three_links_per_arm_bit_for_bit_with_the_plant() {
    assert_eq!(LINKS, 3);
    assert!(Model::interface().table.by_name("arm_left.q[3]").is_some() && Model::interface().table.by_name("arm_left.q[4]").is_none());
    let lib = Library::load(&hydroarm_fmi2_import::built_library("DualArmDynamics3"), "").unwrap();
    let inst = Instance::new(&lib.api, "test", &Model::interface().guid, None, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut plant = Plant::new(PlantParams::with_links(3)).unwrap();
    for k in 0..500 {
        for (a, arm) in ["arm_left", "arm_right"].iter().enumerate() {
            let tau: Vec<f64> = (0..3).map(|j| if a == 0 { 0.3 } else { -0.3 } * (1.0 + j as f64) * (k as f64 * 0.02).cos()).collect();
            for (j, t) in tau.iter().enumerate() {
                inst.set_real(&[vr(&format!("{arm}.tau[{}]", j + 1))], &[*t]).unwrap();
            }
            plant.set_torques(a, &tau).unwrap();
        }
        inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        plant.step(plant.time(), 1e-3).unwrap();
    }
    let o = plant.outputs();
    for (a, arm) in ["arm_left", "arm_right"].iter().enumerate() {
        for j in 0..3 {
            let q = inst.get_real(&[vr(&format!("{arm}.q[{}]", j + 1))]).unwrap()[0];
            assert_eq!(q.to_bits(), o.arms[a].q[j].to_bits());
        }
        let z = inst.get_real(&[vr(&format!("{arm}.tip.z"))]).unwrap()[0];
        assert_eq!(z.to_bits(), o.arms[a].tip.y.to_bits());
    }
    println!("0.5 s: tips {:?}, energy residual {:.2e} J", o.arms.iter().map(|a| a.tip).collect::<Vec<_>>(), o.energy.residual);
}
