//! `libDualArmDynamicsFlexible.so` through its C ABI: the FMU is the flexible plant of
//! hydroarm-plant bit for bit (segment angles, tips, segment energy and damper work), its
//! energy balance closes through the outputs, the beam parameters reach the plant, and an
//! FMU state restores the run bit for bit.

use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::{Instance, Library};
use hydroarm_plant::{BeamParams, Plant, DEFAULT_HUB_INERTIA};
use DualArmDynamicsFlexible::{default_params, Model, LINKS};

const SEGMENTS: usize = hydroarm_plant::DEFAULT_SEGMENTS;

fn library() -> Library {
    Library::load(&hydroarm_fmi2_import::built_library("DualArmDynamicsFlexible"), "").unwrap()
}

fn vr(name: &str) -> u32 {
    Model::interface().table.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).0 .0
}

fn start<'a>(lib: &'a Library, params: &[(&str, f64)]) -> Instance<'a> {
    let inst = Instance::new(&lib.api, "test", &Model::interface().guid, None, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    for (n, x) in params {
        inst.set_real(&[vr(n)], &[*x]).unwrap();
    }
    inst.exit_initialization_mode().unwrap();
    inst
}

fn get(inst: &Instance, name: &str) -> f64 {
    inst.get_real(&[vr(name)]).unwrap()[0]
}

const ARMS: [&str; 2] = ["arm_left", "arm_right"];

/// The torque of joint `j` of arm `a` at step `k`.
fn torque(a: usize, j: usize, k: usize) -> f64 {
    let s = if a == 0 { 1.0 } else { -1.0 };
    s * (0.5 + 0.5 * ((k as f64) * 0.01 + j as f64).sin())
}

#[test]
fn the_fmu_is_the_flexible_plant_bit_for_bit_and_its_energy_balance_closes() {
    let lib = library();
    let ei = 500.0;
    let mut params = vec![];
    let names: Vec<String> = ARMS.iter().flat_map(|a| (1..=LINKS).map(move |i| format!("{a}.link[{i}].EI"))).collect();
    for n in &names {
        params.push((n.as_str(), ei));
    }
    let inst = start(&lib, &params);
    let mut p = default_params();
    p.beams = vec![vec![Some(BeamParams { ei, segments: SEGMENTS, damping_ratio: 0.02, hub_inertia: DEFAULT_HUB_INERTIA }); LINKS]; 2];
    let mut plant = Plant::new(p).unwrap();
    let h = 1e-3;
    let mut worst = 0.0f64;
    for k in 0..800 {
        for (a, arm) in ARMS.iter().enumerate() {
            let tau: Vec<f64> = (0..LINKS).map(|j| torque(a, j, k)).collect();
            for (j, t) in tau.iter().enumerate() {
                inst.set_real(&[vr(&format!("{arm}.tau[{}]", j + 1))], &[*t]).unwrap();
            }
            plant.set_torques(a, &tau).unwrap();
        }
        inst.do_step(k as f64 * h, h).unwrap();
        plant.step(plant.time(), h).unwrap();
        worst = worst.max(get(&inst, "energy.balance_residual").abs());
    }
    let o = plant.outputs();
    for (a, arm) in ARMS.iter().enumerate() {
        assert_eq!(get(&inst, &format!("{arm}.tip.y")).to_bits(), o.arms[a].tip.x.to_bits());
        assert_eq!(get(&inst, &format!("{arm}.tip.z")).to_bits(), o.arms[a].tip.y.to_bits());
        for i in 0..LINKS {
            for j in 0..SEGMENTS {
                let name = format!("{arm}.link[{}].theta[{}]", i + 1, j + 1);
                assert_eq!(get(&inst, &name).to_bits(), o.arms[a].segment_angles[i * SEGMENTS + j].to_bits(), "{name}");
            }
        }
    }
    let (spring, damper) = (get(&inst, "energy.spring_segments"), get(&inst, "work.segment_damping"));
    assert_eq!(spring.to_bits(), o.energy.spring_segments.to_bits());
    assert_eq!(damper.to_bits(), o.energy.work_segment_damping.to_bits());
    let theta = get(&inst, "arm_left.link[1].theta[1]");
    println!(
        "EI {ei} N m^2 after 0.8 s: arm_left.link[1].theta[1] = {theta:.3e} rad, segment springs {spring:.3e} J, segment damper work {damper:.3e} J, worst energy residual {worst:.2e} J"
    );
    assert!(theta != 0.0 && spring > 0.0 && damper < 0.0);
    assert!(worst < 5e-6 && worst < 1e-2 * spring.max(-damper), "energy residual {worst}");
}

/// The EI set through the FMU reaches the plant: under the same (quasi-static) loads the
/// segment angles scale as 1 / EI, so the segment springs store `EI_stiff / EI_soft` = 100
/// times more energy in the softer beam (linear elasticity); and an FMU state restores the
/// run bit for bit.
#[test]
fn ei_and_fmu_states() {
    let lib = library();
    let run = |ei: f64| {
        let names: Vec<String> = ARMS.iter().flat_map(|a| (1..=LINKS).map(move |i| format!("{a}.link[{i}].EI"))).collect();
        let params: Vec<(&str, f64)> = names.iter().map(|n| (n.as_str(), ei)).collect();
        let inst = start(&lib, &params);
        for k in 0..300 {
            inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        let s = inst.get_fmu_state().unwrap();
        for k in 300..400 {
            inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        let first = get(&inst, "arm_left.link[1].theta[1]");
        inst.set_fmu_state(&s).unwrap();
        for k in 300..400 {
            inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        assert_eq!(first.to_bits(), get(&inst, "arm_left.link[1].theta[1]").to_bits(), "FMU state round trip");
        get(&inst, "energy.spring_segments")
    };
    let (soft, stiff) = (run(1e3), run(1e5));
    println!("segment spring energy after 0.4 s under gravity, buoyancy and the passive foundation: EI 1e3: {soft:.3e} J, EI 1e5: {stiff:.3e} J, ratio {:.4}", soft / stiff);
    assert!((soft / stiff / 100.0 - 1.0).abs() < 0.002, "ratio {}", soft / stiff);
}
