//! Behaviour of `libDualArmDynamics.so` through its C ABI (hydroarm-fmi2-import): step-size
//! independence, reproducibility, FMU states, base coupling, divergence handling, tunable
//! gust. Measured numbers are printed (`--nocapture`).

use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::{Instance, Library};
use hydroarm_fmi2_schema::{Causality, VariableKind};
use DualArmDynamics::Model;

#[path = "../../../crates/plant/tests/measured/mod.rs"]
mod measured;

fn library() -> Library {
    Library::load(&hydroarm_fmi2_import::built_library("DualArmDynamics"), "").unwrap()
}

fn vr(name: &str) -> u32 {
    Model::interface().table.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).0 .0
}

/// Value references of every Real output, in table order.
fn real_outputs() -> Vec<u32> {
    let md = Model::interface().model_description().unwrap();
    md.model_variables
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && matches!(v.kind, VariableKind::Real(_)))
        .map(|v| v.value_reference)
        .collect()
}

/// An initialized instance with `params` set in initialization mode.
fn start<'a>(lib: &'a Library, params: &[(&str, f64)], ints: &[(&str, i32)]) -> Instance<'a> {
    let inst = Instance::new(&lib.api, "test", &Model::interface().guid, None, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    for (n, x) in params {
        inst.set_real(&[vr(n)], &[*x]).unwrap();
    }
    for (n, x) in ints {
        inst.set_integer(&[vr(n)], &[*x]).unwrap();
    }
    inst.exit_initialization_mode().unwrap();
    inst
}

fn set(inst: &Instance, inputs: &[(&str, f64)]) {
    for (n, x) in inputs {
        inst.set_real(&[vr(n)], &[*x]).unwrap();
    }
}

fn get(inst: &Instance, name: &str) -> f64 {
    inst.get_real(&[vr(name)]).unwrap()[0]
}

/// Steps of `h` from `t0` until `t1` (the step count is rounded).
fn run(inst: &Instance, t0: f64, t1: f64, h: f64) -> f64 {
    let n = ((t1 - t0) / h).round() as u64;
    for k in 0..n {
        inst.do_step(t0 + k as f64 * h, h).unwrap();
    }
    t0 + n as f64 * h
}

/// Constant torques that drive both tips down onto the surface of the default model (which
/// starts them a few cm above it).
const TORQUES: [(&str, f64); 4] = [("arm_left.tau[1]", 0.5), ("arm_left.tau[2]", 0.5), ("arm_right.tau[1]", -0.5), ("arm_right.tau[2]", -0.5)];

fn in_contact(inst: &Instance) -> bool {
    let b = inst.get_boolean(&[vr("arm_left.tip.contact"), vr("arm_right.tip.contact")]).unwrap();
    b[0] || b[1]
}

#[test]
fn variable_table_is_structured_and_complete() {
    let md = Model::interface().model_description().unwrap();
    let vars = &md.model_variables.variables;
    let count = |c: Causality| vars.iter().filter(|v| v.causality == c).count();
    println!(
        "{} variables: {} parameters ({} tunable), {} inputs, {} outputs",
        vars.len(),
        count(Causality::Parameter),
        vars.iter().filter(|v| v.causality == Causality::Parameter && v.variability == hydroarm_fmi2_schema::Variability::Tunable).count(),
        count(Causality::Input),
        count(Causality::Output)
    );
    assert_eq!(md.variable_naming_convention, "structured");
    let n = DualArmDynamics::LINKS;
    // per arm: N torques + 3 N wrench components; plus the two current components
    assert_eq!(count(Causality::Input), 2 * 4 * n + 2);
    for name in [
        "arm_left.tau[1]", "arm_right.tau[2]", "water.current.v_y", "water.current.v_z", "arm_left.link[1].wrench.F_y",
        "arm_right.link[2].wrench.M_x", "arm_left.q[1]", "arm_right.qd[2]", "arm_left.tip.y", "arm_left.tip.v_z",
        "arm_right.tip.F_n", "arm_right.tip.F_t", "arm_left.tip.contact", "arm_left.tip.penetration", "arm_left.sensor.F_n",
        "base.y", "base.psi", "base.v_y", "energy.kinetic", "energy.potential", "energy.spring_contact",
        "energy.spring_foundation", "energy.total", "work.actuators", "work.drag", "work.joint_friction",
        "work.contact_damping", "work.contact_friction", "work.external", "energy.balance_residual", "arm_left.r",
        "arm_left.beta", "arm_left.link[1].L", "arm_right.link[2].C_d", "water.rho", "g", "water.enabled", "wave.height",
        "gust.speed", "surface.tilt", "surface.v_t", "contact.K_e", "contact.mu", "sensor.bandwidth", "sensor.seed",
        "base.mode", "solver.rtol", "solver.atol", "solver.h_max",
    ] {
        assert!(vars.iter().any(|v| v.name == name), "missing {name}");
    }
    // no output depends directly on an input
    for u in &md.model_structure.outputs.as_ref().unwrap().unknowns {
        assert_eq!(u.dependencies.as_deref(), Some(""), "output {} declares feedthrough", u.index);
    }
}

#[test]
fn halving_the_communication_step_changes_outputs_little() {
    let lib = library();
    let outs = real_outputs();
    let names: Vec<String> = Model::interface().table.vars.iter().map(|v| v.name.clone()).collect();
    // Outputs every 10 ms over 1 s: torques from 0, a current switched on at 0.2 s (a
    // communication point of both runs), first contact near 0.45 s, impact and rebound.
    let mut samples = Vec::new();
    let mut first_contact = Vec::new();
    for h in [1e-3, 5e-4] {
        let inst = start(&lib, &[], &[]);
        set(&inst, &TORQUES);
        let mut t: f64 = 0.0;
        let mut rows = Vec::new();
        let mut touched = None;
        while t < 1.0 - 1e-9 {
            if (t - 0.2).abs() < 1e-9 {
                set(&inst, &[("water.current.v_y", 0.3), ("water.current.v_z", -0.1)]);
            }
            t = run(&inst, t, t + 0.01, h);
            if touched.is_none() && in_contact(&inst) {
                touched = Some(t);
            }
            rows.push(inst.get_real(&outs).unwrap());
        }
        first_contact.push(touched.expect("the scenario should reach contact"));
        samples.push(rows);
    }
    println!("first contact seen at t = {:.2} s (1 ms) and {:.2} s (0.5 ms)", first_contact[0], first_contact[1]);
    // per output: largest |y(1 ms) - y(0.5 ms)| over the samples, relative to max(max |y|, 1)
    let mut worst: Vec<(f64, f64, &str)> = outs
        .iter()
        .enumerate()
        .map(|(k, &o)| {
            let scale = samples[0].iter().map(|r| r[k].abs()).fold(1.0, f64::max);
            let diff = samples[0].iter().zip(&samples[1]).map(|(a, b)| (a[k] - b[k]).abs()).fold(0.0, f64::max);
            (diff / scale, diff, names[o as usize].as_str())
        })
        .collect();
    worst.sort_by(|x, y| y.0.total_cmp(&x.0));
    println!("largest step-halving differences (relative, absolute, name): {:?}", &worst[..6]);
    measured::report("dad.halving", worst[0].0);
    assert!(worst[0].0 < TOL_HALVING, "step-size dependence {:?}", worst[0]);
}

/// Bound on `max |y(1 ms) - y(0.5 ms)| / max(max |y|, 1)` for every output over the run.
/// 2.2e-4 measured (the right tip's normal force through the impact).
const TOL_HALVING: f64 = 5e-4;

#[test]
fn identical_runs_are_bit_identical() {
    let lib = library();
    let outs = real_outputs();
    let go = || {
        let inst = start(&lib, &[("sensor.noise_std", 0.05), ("sensor.bandwidth", 200.0)], &[]);
        set(&inst, &TORQUES);
        set(&inst, &[("water.current.v_y", 0.2)]);
        run(&inst, 0.0, 0.5, 1e-3);
        inst.get_real(&outs).unwrap()
    };
    let a = go();
    let b = go();
    assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
}

#[test]
fn fmu_states_continue_bit_identically() {
    let lib = library();
    let outs = real_outputs();
    let params = [("sensor.noise_std", 0.05), ("sensor.bandwidth", 200.0)];
    let inst = start(&lib, &params, &[]);
    set(&inst, &TORQUES);
    let t = run(&inst, 0.0, 0.3, 1e-3);
    set(&inst, &[("water.current.v_y", 0.25), ("arm_left.link[2].wrench.F_z", 1.5)]);
    let state = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&state).unwrap();
    let on = |inst: &Instance| {
        run(inst, t, t + 0.3, 1e-3);
        inst.get_real(&outs).unwrap()
    };
    let first = on(&inst);
    inst.set_fmu_state(&state).unwrap();
    let second = on(&inst);
    let restored = inst.deserialize_fmu_state(&bytes).unwrap();
    inst.set_fmu_state(&restored).unwrap();
    let third = on(&inst);
    // a fresh instance continues from the serialized bytes too
    let other = start(&lib, &params, &[]);
    let foreign = other.deserialize_fmu_state(&bytes).unwrap();
    other.set_fmu_state(&foreign).unwrap();
    let fourth = on(&other);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&first), bits(&second));
    assert_eq!(bits(&first), bits(&third));
    assert_eq!(bits(&first), bits(&fourth));
    println!("serialized FMU state: {} bytes", bytes.len());
    inst.free_fmu_state(state).unwrap();
    inst.free_fmu_state(restored).unwrap();
    other.free_fmu_state(foreign).unwrap();
}

/// Right-arm joint angles after 0.5 s with and without a torque on the left shoulder, in
/// weightless water (g = 0, so an unloaded arm is in equilibrium).
fn right_arm_response(base_mode: i32) -> (f64, f64) {
    let lib = library();
    let q = |tau: f64| {
        let inst = start(&lib, &[("g", 0.0)], &[("base.mode", base_mode)]);
        set(&inst, &[("arm_left.tau[1]", tau)]);
        run(&inst, 0.0, 0.5, 1e-3);
        let left = get(&inst, "arm_left.q[1]");
        let right = [get(&inst, "arm_right.q[1]"), get(&inst, "arm_right.q[2]")];
        (left, right)
    };
    let (l0, r0) = q(0.0);
    let (l1, r1) = q(2.0);
    let dr = (r1[0] - r0[0]).abs().max((r1[1] - r0[1]).abs());
    (l1 - l0, dr)
}

#[test]
fn fixed_base_decouples_the_arms_and_the_passive_foundation_couples_them() {
    let (dl, dr) = right_arm_response(DualArmDynamics::BASE_FIXED);
    println!("fixed base: left q[1] moved {dl:.4} rad, right arm moved {dr:e} rad");
    assert!(dl > 0.05, "the torque turns the left shoulder positively");
    assert_eq!(dr, 0.0, "with a fixed base the right arm must not move at all");
    let (dl, dr) = right_arm_response(DualArmDynamics::BASE_PASSIVE_FOUNDATION);
    println!("passive foundation: left q[1] moved {dl:.4} rad, right arm moved {dr:e} rad");
    assert!(dl > 0.05);
    measured::report("dad.coupling_foundation", dr);
    assert!(dr > 1e-5, "the foundation must couple the arms (right arm moved {dr:e} rad)");
}

/// The last message the FMU logged for a failed call.
fn last_message(e: &hydroarm_fmi2_import::CallError) -> &str {
    e.messages.last().map(String::as_str).unwrap_or("")
}

#[test]
fn absurd_torques_discard_the_step_with_a_message_and_keep_the_state() {
    let lib = library();
    let outs = real_outputs();
    let inst = start(&lib, &[], &[]);
    run(&inst, 0.0, 0.01, 1e-3);
    let before = inst.get_real(&outs).unwrap();
    set(&inst, &[("arm_left.tau[1]", 1e12), ("arm_right.tau[2]", -1e12)]);
    let err = inst.do_step(0.01, 1e-3).expect_err("a 1e12 N.m torque must not integrate");
    println!("absurd torques: {}", last_message(&err));
    assert_eq!(err.status, hydroarm_fmi2_export::abi::fmi2Discard);
    assert!(last_message(&err).contains("fmi2DoStep from t = 0.01"), "{:?}", err.messages);
    let after = inst.get_real(&outs).unwrap();
    assert!(after.iter().all(|x| x.is_finite()));
    assert!(before.iter().zip(&after).all(|(x, y)| x.to_bits() == y.to_bits()), "a discarded step changes nothing");
}

#[test]
fn stiff_contact_beyond_the_step_budget_is_discarded_and_a_smaller_step_recovers() {
    let lib = library();
    let outs = real_outputs();
    // K_e = 1e14 N/m with h_max = 10 s: a contact frequency near 1e7 rad/s, far beyond
    // what the explicit integrator can take in 1 ms with solver.max_steps = 20.
    let inst = start(&lib, &[("contact.K_e", 1e14), ("solver.h_max", 10.0)], &[("solver.max_steps", 20)]);
    set(&inst, &TORQUES);
    // and the tips held down onto the surface
    set(&inst, &[("arm_left.link[2].wrench.F_z", -20.0), ("arm_right.link[2].wrench.F_z", -20.0)]);
    // A master with step-size control: quarter the step after a discard (restoring the
    // saved state), double it again after 10 good steps.
    let (mut t, mut h) = (0.0, 1e-3);
    let (mut discarded, mut recovered, mut good_in_a_row) = (0, 0, 0);
    while t < 0.2 - 1e-12 {
        let state = inst.get_fmu_state().unwrap();
        let before = inst.get_real(&outs).unwrap();
        match inst.do_step(t, h) {
            Ok(_) => {
                assert!(inst.get_real(&outs).unwrap().iter().all(|x| x.is_finite()), "finite outputs at t = {t}");
                if h < 1e-3 {
                    recovered += 1;
                }
                t += h;
                good_in_a_row += 1;
                if good_in_a_row == 10 {
                    h = (2.0 * h).min(1e-3).min(0.2 - t).max(1e-12);
                    good_in_a_row = 0;
                }
            }
            Err(e) => {
                assert_eq!(e.status, hydroarm_fmi2_export::abi::fmi2Discard, "{e}");
                assert!(last_message(&e).contains("fmi2DoStep from t = "), "{:?}", e.messages);
                if discarded == 0 {
                    println!("stiff contact at t = {t}: {}", last_message(&e));
                }
                let after = inst.get_real(&outs).unwrap();
                assert!(before.iter().zip(&after).all(|(x, y)| x.to_bits() == y.to_bits()));
                discarded += 1;
                inst.set_fmu_state(&state).unwrap();
                h *= 0.25;
                good_in_a_row = 0;
                assert!(h > 1e-9, "smaller steps never recovered");
            }
        }
        inst.free_fmu_state(state).unwrap();
    }
    println!("stiff contact: {discarded} discarded steps, {recovered} steps at the reduced size, final step {h:e} s");
    assert!(discarded > 0, "the budget should have been exceeded");
    assert!(recovered > 0);
}

#[test]
fn tunable_gust_changes_the_drag_work_between_steps() {
    let lib = library();
    let go = |speed: Option<f64>| {
        let inst = start(&lib, &[("gust.onset", 0.1), ("gust.duration", 0.3)], &[]);
        run(&inst, 0.0, 0.05, 1e-3);
        if let Some(s) = speed {
            inst.set_real(&[vr("gust.speed")], &[s]).unwrap();
        }
        run(&inst, 0.05, 0.5, 1e-3);
        get(&inst, "work.drag")
    };
    let (calm, strong) = (go(Some(0.0)), go(Some(1.0)));
    let default = go(None);
    println!("drag work after 0.5 s: gust 0 m/s {calm:e} J, 0.5 m/s {default:e} J, 1 m/s {strong:e} J");
    assert!(calm != default && default != strong);
    // a value outside the declared range is rejected and changes nothing
    let inst = start(&lib, &[], &[]);
    assert!(inst.set_real(&[vr("gust.duration")], &[-1.0]).is_err());
    assert_eq!(get(&inst, "gust.duration"), hydroarm_plant::Gust::default().duration);
}

/// The solver tolerances are declared with finite bounds (RTOL_RANGE, ATOL_RANGE) and
/// `fmi2SetReal` refuses a value outside with fmi2Error and a message naming the range.
#[test]
fn solver_tolerances_outside_their_declared_range_are_refused() {
    use hydroarm_fmi2_export::abi::fmi2Error;
    use DualArmDynamics::{ATOL_RANGE, RTOL_RANGE};
    let md = Model::interface().model_description().unwrap();
    for (name, range) in [("solver.rtol", RTOL_RANGE), ("solver.atol", ATOL_RANGE)] {
        let v = md.model_variables.variables.iter().find(|v| v.name == name).unwrap();
        let VariableKind::Real(r) = &v.kind else { panic!("{name} is not Real") };
        let parse = |s: &Option<String>| s.as_deref().map(|m| m.parse::<f64>().unwrap());
        assert_eq!((parse(&r.min), parse(&r.max)), (Some(range.0), Some(range.1)), "{name}");
    }
    let lib = library();
    let inst = Instance::new(&lib.api, "range", &Model::interface().guid, None, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    for (name, bad) in [("solver.rtol", 1e308), ("solver.rtol", 0.0), ("solver.atol", 2.0), ("solver.atol", -1e-9)] {
        let e = inst.set_real(&[vr(name)], &[bad]).unwrap_err();
        println!("{name} = {bad}: {e}");
        assert_eq!(e.status, fmi2Error, "{name}");
        assert!(e.messages.join(" ").contains(&format!("{bad} is outside")) && e.messages.join(" ").contains(name), "{name}: {e}");
    }
    inst.set_real(&[vr("solver.rtol"), vr("solver.atol")], &[RTOL_RANGE.1, ATOL_RANGE.0]).unwrap();
    inst.exit_initialization_mode().unwrap();
}
