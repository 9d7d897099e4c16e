//! The FMU's external-hydrodynamics variables map onto the plant's: each `water.<family>.enabled`
//! switches exactly its family, and every `A.link[i].*` output carries the plant's link
//! kinematics and water velocity of that arm and link (after 0.3 s of motion in the gust).

use hydroarm_fmi2_export::{Experiment, FmuModel};
use hydroarm_plant::ForceFamilies;
use DualArmDynamics::{plant_params, Model, ARM_NAMES, LINKS};

fn slot_real(name: &str) -> usize {
    Model::interface().table.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).1.slot
}

#[test]
fn each_family_switch_turns_off_its_family_only() {
    let all = ForceFamilies::ALL;
    let cases = [
        ("water.buoyancy.enabled", ForceFamilies { buoyancy: false, ..all }),
        ("water.added_mass.enabled", ForceFamilies { added_mass: false, ..all }),
        ("water.froude_krylov.enabled", ForceFamilies { froude_krylov: false, ..all }),
        ("water.drag.enabled", ForceFamilies { drag: false, ..all }),
        ("water.skin_friction.enabled", ForceFamilies { skin_friction: false, ..all }),
    ];
    let table = &Model::interface().table;
    assert_eq!(plant_params(&table.start_values()).unwrap().families, all);
    for (name, want) in cases {
        let mut v = table.start_values();
        v.booleans[table.by_name(name).unwrap().1.slot] = false;
        let got = plant_params(&v).unwrap().families;
        println!("{name} = false: {got:?}");
        assert_eq!(got, want, "{name}");
    }
}

#[test]
fn link_outputs_carry_the_plants_link_kinematics() {
    let table = &Model::interface().table;
    let mut v = table.start_values();
    v.reals[slot_real("gust.onset")] = 0.1;
    v.reals[slot_real("water.current.v_y")] = 0.05;
    let mut m = Model::initialize(&v, &Experiment::default()).unwrap();
    v.reals[slot_real("arm_left.tau[1]")] = 1.0;
    v.reals[slot_real("arm_right.tau[2]")] = -0.7;
    for k in 0..300 {
        m.do_step(k as f64 * 1e-3, 1e-3, &v).unwrap();
    }
    m.compute_outputs(0.3, &mut v);
    let o = m.plant().outputs();
    let mut checked = 0;
    for (a, arm) in ARM_NAMES.iter().enumerate() {
        for i in 0..LINKS {
            let l = &o.arms[a].links[i];
            let u = o.arms[a].link_water_velocity[i];
            let p = format!("{arm}.link[{}]", i + 1);
            for (s, want) in [("y", l.position.x), ("z", l.position.y), ("phi", l.phi), ("v_y", l.velocity.x), ("v_z", l.velocity.y), ("omega", l.omega), ("water.v_y", u.x), ("water.v_z", u.y)] {
                assert_eq!(v.reals[slot_real(&format!("{p}.{s}"))].to_bits(), want.to_bits(), "{p}.{s}");
                checked += 1;
            }
            assert!(l.velocity.norm() > 1e-3 && u.x > 0.05, "{p}: the links move and the gust blows");
        }
    }
    println!("{checked} link outputs equal the plant's");
}
