//! Behaviour of `libHybridImpedanceController.so` through its C ABI (hydroarm-fmi2-import):
//! mode switch, zero-order hold, preview before the first step, FMU states, tunable gains.
//! Measured numbers are printed (`--nocapture`).

use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::{Instance, Library};
use hydroarm_fmi2_schema::{Causality, VariableKind};
use HybridImpedanceController::{Model, LINKS, MODE_CONVENTIONAL, MODE_HYBRID};

const H: f64 = 1e-3;

fn library() -> Library {
    Library::load(&hydroarm_fmi2_import::built_library("HybridImpedanceController"), "").unwrap()
}

fn vr(name: &str) -> u32 {
    Model::interface().table.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).0 .0
}

/// (value reference, name) of every Real output, in table order.
fn real_outputs() -> Vec<(u32, String)> {
    let md = Model::interface().model_description().unwrap();
    md.model_variables
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && matches!(v.kind, VariableKind::Real(_)))
        .map(|v| (v.value_reference, v.name.clone()))
        .collect()
}

fn non_real_outputs() -> (Vec<u32>, Vec<u32>) {
    let md = Model::interface().model_description().unwrap();
    let outs = md.model_variables.variables.iter().filter(|v| v.causality == Causality::Output);
    let bools = outs.clone().filter(|v| matches!(v.kind, VariableKind::Boolean(_))).map(|v| v.value_reference).collect();
    let ints = outs.filter(|v| matches!(v.kind, VariableKind::Integer(_))).map(|v| v.value_reference).collect();
    (bools, ints)
}

fn start<'a>(lib: &'a Library, mode: i32, bools: &[(&str, bool)], reals: &[(&str, f64)]) -> Instance<'a> {
    let inst = Instance::new(&lib.api, "test", &Model::interface().guid, None, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_integer(&[vr("mode")], &[mode]).unwrap();
    for (n, b) in bools {
        inst.set_boolean(&[vr(n)], &[*b]).unwrap();
    }
    for (n, x) in reals {
        inst.set_real(&[vr(n)], &[*x]).unwrap();
    }
    inst.exit_initialization_mode().unwrap();
    inst
}

/// Synthetic measurements at time t: the plant's initial posture plus a slow swing, no force
/// until 0.3 s, then a force rising to 14 N (above F_d = 10 N) with friction along -t.
fn inputs_at(t: f64) -> (Vec<u32>, Vec<f64>) {
    let values = Model::interface().table.start_values();
    let mut vrs = Vec::new();
    let mut xs = Vec::new();
    for (a, arm) in ["arm_left", "arm_right"].iter().enumerate() {
        let s = if a == 0 { 1.0 } else { -1.0 };
        for k in 0..LINKS {
            let name = format!("{arm}.q[{}]", k + 1);
            let (_, spec) = Model::interface().table.by_name(&name).unwrap();
            let q0 = values.reals[spec.slot];
            let w = 2.0 + k as f64;
            vrs.push(vr(&name));
            xs.push(q0 + s * 0.05 * (w * t).sin());
            vrs.push(vr(&format!("{arm}.qd[{}]", k + 1)));
            xs.push(s * 0.05 * w * (w * t).cos());
        }
        let f = if t < 0.3 { 0.0 } else { (14.0 * (t - 0.3) / 0.2).min(14.0) + 0.5 * (30.0 * t).sin() };
        vrs.push(vr(&format!("{arm}.sensor.F_n")));
        xs.push(f);
        vrs.push(vr(&format!("{arm}.sensor.F_t")));
        xs.push(-0.3 * f);
    }
    (vrs, xs)
}

fn set_inputs(inst: &Instance, t: f64) {
    let (vrs, xs) = inputs_at(t);
    inst.set_real(&vrs, &xs).unwrap();
}

fn outputs(inst: &Instance) -> Vec<f64> {
    let vrs: Vec<u32> = real_outputs().iter().map(|(v, _)| *v).collect();
    inst.get_real(&vrs).unwrap()
}

/// Run `n` steps from step index `k0` with the synthetic inputs; the Real outputs after each step.
fn run(inst: &Instance, k0: usize, n: usize) -> Vec<Vec<f64>> {
    (k0..k0 + n)
        .map(|k| {
            let t = k as f64 * H;
            set_inputs(inst, t);
            inst.do_step(t, H).unwrap();
            outputs(inst)
        })
        .collect()
}

fn bits(x: &[Vec<f64>]) -> Vec<Vec<u64>> {
    x.iter().map(|r| r.iter().map(|v| v.to_bits()).collect()).collect()
}

fn col(name: &str) -> usize {
    real_outputs().iter().position(|(_, n)| n == name).unwrap_or_else(|| panic!("no output {name}"))
}

/// The synthetic inputs press with force while the tips stay about 5 cm from the surface;
/// open the controller's distance gate of contact detection so that they reach the contact
/// phase.
const GATE_OPEN: &[(&str, f64)] = &[("arm_left.reference.contact_distance", 1.0), ("arm_right.reference.contact_distance", 1.0)];

const HYBRID_OFF: &[(&str, bool)] = &[
    ("hybrid.force_pid.enabled", false),
    ("hybrid.tangential_pid.enabled", false),
    ("hybrid.tau_H.added_mass", false),
    ("hybrid.tau_H.coriolis", false),
    ("hybrid.tau_H.drag", false),
    ("hybrid.tau_H.friction", false),
];

#[test]
fn conventional_equals_hybrid_with_pid_and_tau_h_off() {
    let lib = library();
    let conv = start(&lib, MODE_CONVENTIONAL, &[], GATE_OPEN);
    let off = start(&lib, MODE_HYBRID, HYBRID_OFF, GATE_OPEN);
    let a = run(&conv, 0, 1000);
    let b = run(&off, 0, 1000);
    assert_eq!(bits(&a), bits(&b), "conventional and hybrid-with-everything-off differ");
    // and the run did reach contact (so the comparison covered the contact phase)
    let (bools, _) = non_real_outputs();
    let latched = conv.get_boolean(&bools).unwrap();
    assert!(latched.iter().any(|x| *x), "contact was never detected");
    println!("conventional == hybrid(off) bit for bit over {} steps x {} Real outputs", a.len(), a[0].len());
}

#[test]
fn mode_switch_changes_only_pid_and_tau_h() {
    let lib = library();
    let conv = start(&lib, MODE_CONVENTIONAL, &[], GATE_OPEN);
    let hyb = start(&lib, MODE_HYBRID, &[], GATE_OPEN);
    let a = run(&conv, 0, 1000);
    let b = run(&hyb, 0, 1000);
    // Same inputs (open loop): the conventional part, references and errors are identical.
    let same = ["tau_IC", "tau_IC_impedance", "tau_IC_force_ff", "tau_IC_damping", "tau_IC_gravity"];
    let zero_in_conv = ["tau_PID", "tau_H", "tau_PID_force", "tau_PID_tangential", "tau_H_added_mass", "tau_H_coriolis", "tau_H_drag", "tau_H_friction"];
    let mut max_hybrid = [0.0f64; 8];
    for arm in ["arm_left", "arm_right"] {
        for j in 1..=LINKS {
            for s in same {
                let c = col(&format!("{arm}.{s}[{j}]"));
                for k in 0..a.len() {
                    assert_eq!(a[k][c].to_bits(), b[k][c].to_bits(), "{arm}.{s}[{j}] differs at step {k}");
                }
            }
            for (i, s) in zero_in_conv.iter().enumerate() {
                let c = col(&format!("{arm}.{s}[{j}]"));
                assert!(a.iter().all(|r| r[c] == 0.0), "{arm}.{s}[{j}] is not zero in conventional mode");
                max_hybrid[i] = max_hybrid[i].max(b.iter().map(|r| r[c].abs()).fold(0.0, f64::max));
            }
            // tau is the sum of its terms when not saturated
            let (ct, cic, cpid, ch, cb, cs) = (
                col(&format!("{arm}.tau[{j}]")),
                col(&format!("{arm}.tau_IC[{j}]")),
                col(&format!("{arm}.tau_PID[{j}]")),
                col(&format!("{arm}.tau_H[{j}]")),
                col(&format!("{arm}.tau_boundary[{j}]")),
                col(&format!("{arm}.saturation_scale")),
            );
            for r in a.iter().chain(&b) {
                if r[cs] == 1.0 {
                    let sum = r[cic] + r[cpid] + r[ch] + r[cb];
                    assert!((r[ct] - sum).abs() <= 1e-12 * (1.0 + sum.abs()), "{arm}.tau[{j}] = {} but the terms sum to {sum}", r[ct]);
                }
            }
        }
        for s in ["x_ref.y", "x_ref.z", "v_ref.y", "F_ref.n", "error.x_n", "error.s", "error.F_n", "task.x_n", "compliance.xi_n"] {
            let c = col(&format!("{arm}.{s}"));
            for k in 0..a.len() {
                assert_eq!(a[k][c].to_bits(), b[k][c].to_bits(), "{arm}.{s} differs at step {k}");
            }
        }
        let c = col(&format!("{arm}.pid_force.integrator"));
        assert!(a.iter().all(|r| r[c] == 0.0));
        assert!(b.iter().any(|r| r[c] != 0.0), "the force PID never integrated in hybrid mode");
    }
    println!("hybrid max |term| over the run: {:?}", zero_in_conv.iter().zip(max_hybrid).collect::<Vec<_>>());
    for (i, m) in max_hybrid.iter().enumerate() {
        assert!(*m > 1e-6, "{} never acted in hybrid mode", zero_in_conv[i]);
    }
    // the commands differ
    let c = col("arm_left.tau[1]");
    let diff = a.iter().zip(&b).map(|(x, y)| (x[c] - y[c]).abs()).fold(0.0, f64::max);
    println!("max |tau_hybrid - tau_conventional| (arm_left.tau[1]) = {diff:.4} N m");
    assert!(diff > 1e-3);
}

#[test]
fn zero_order_hold_outputs_change_only_at_do_step() {
    let lib = library();
    let inst = start(&lib, MODE_HYBRID, &[], &[]);
    let (bvr, ivr) = non_real_outputs();
    run(&inst, 0, 400); // into contact
    let before = outputs(&inst);
    let bools = inst.get_boolean(&bvr).unwrap();
    let ints = inst.get_integer(&ivr).unwrap();
    // very different inputs between steps: nothing changes until the next DoStep
    let (vrs, mut xs) = inputs_at(0.4);
    for x in xs.iter_mut() {
        *x = *x * 1.3 + 0.2;
    }
    inst.set_real(&vrs, &xs).unwrap();
    inst.set_real(&[vr("water.current.v_y")], &[0.5]).unwrap();
    assert_eq!(bits(&[outputs(&inst)]), bits(&[before.clone()]), "an output changed when inputs were set between steps");
    assert_eq!(inst.get_boolean(&bvr).unwrap(), bools);
    assert_eq!(inst.get_integer(&ivr).unwrap(), ints);
    inst.do_step(0.4, H).unwrap();
    let after = outputs(&inst);
    let c = col("arm_left.tau[1]");
    println!("arm_left.tau[1]: held {:.6} -> after DoStep with new inputs {:.6}", before[c], after[c]);
    assert_ne!(before[c], after[c], "the command did not change after DoStep");
}

/// Instantiated and in initialization mode (hybrid, defaults).
fn initializing(lib: &Library) -> Instance<'_> {
    let inst = Instance::new(&lib.api, "test", &Model::interface().guid, None, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst
}

#[test]
fn outputs_are_held_from_exit_initialization_until_the_first_step() {
    let lib = library();
    let c = col("arm_left.tau[1]");
    let q1 = vr("arm_left.q[1]");

    // In initialization mode the outputs preview the command for the current inputs
    // (declared: the InitialUnknowns depend on the inputs).
    let probe = initializing(&lib);
    let at_start = outputs(&probe)[c];
    probe.set_real(&[q1], &[-0.5]).unwrap();
    let moved = outputs(&probe)[c];
    println!("initialization mode: arm_left.tau[1] = {at_start:.6} at the start posture, {moved:.6} with arm_left.q[1] = -0.5");
    assert!(moved != at_start, "the preview does not follow the inputs in initialization mode");

    // fmi2ExitInitializationMode latches the command for the inputs set during initialization.
    let inst = initializing(&lib);
    set_inputs(&inst, 0.0);
    let preview = outputs(&inst);
    inst.exit_initialization_mode().unwrap();
    let held = outputs(&inst);
    assert_eq!(bits(std::slice::from_ref(&held)), bits(&[preview]), "ExitInitializationMode changed the outputs");
    assert!(held[c] != 0.0, "held torque is zero (gravity compensation expected)");

    // The whole window up to the first step: no input moves any output (dependencies="").
    inst.set_real(&[q1], &[-0.5]).unwrap();
    println!("after ExitInitializationMode with arm_left.q[1] = -0.5: arm_left.tau[1] = {:.6} (held {:.6})", outputs(&inst)[c], held[c]);
    assert_eq!(bits(&[outputs(&inst)]), bits(std::slice::from_ref(&held)), "arm_left.q[1] moved an output after ExitInitializationMode");
    for t in [0.1, 0.35, 0.45, 0.0] {
        set_inputs(&inst, t);
        assert_eq!(bits(&[outputs(&inst)]), bits(std::slice::from_ref(&held)), "the inputs of t = {t} moved an output before the first step");
    }

    // The first DoStep with the inputs of the end of initialization holds exactly that command,
    // and the instance then continues exactly like a fresh one.
    inst.do_step(0.0, H).unwrap();
    assert_eq!(bits(&[outputs(&inst)]), bits(&[held]), "first DoStep holds a different command than the end of initialization");
    let fresh = start(&lib, MODE_HYBRID, &[], &[]);
    set_inputs(&fresh, 0.0);
    fresh.do_step(0.0, H).unwrap();
    assert_eq!(bits(&run(&inst, 1, 300)), bits(&run(&fresh, 1, 300)));
}

#[test]
fn fmu_state_get_set_and_serialize_continue_bit_identically() {
    let lib = library();
    let inst = start(&lib, MODE_HYBRID, &[], &[]);
    run(&inst, 0, 450);
    let state = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&state).unwrap();
    let held = outputs(&inst);
    let reference = run(&inst, 450, 400);
    // set the state back into the same instance
    inst.set_fmu_state(&state).unwrap();
    assert_eq!(bits(&[outputs(&inst)]), bits(&[held.clone()]), "held outputs not restored");
    assert_eq!(bits(&run(&inst, 450, 400)), bits(&reference), "restored run differs");
    inst.free_fmu_state(state).unwrap();
    // deserialize into a fresh instance
    let other = start(&lib, MODE_HYBRID, &[], &[]);
    let s2 = other.deserialize_fmu_state(&bytes).unwrap();
    other.set_fmu_state(&s2).unwrap();
    assert_eq!(bits(&[outputs(&other)]), bits(&[held]), "deserialized held outputs differ");
    assert_eq!(bits(&run(&other, 450, 400)), bits(&reference), "deserialized run differs");
    other.free_fmu_state(s2).unwrap();
    println!("state of {} bytes restores and deserializes bit-identically over 400 steps", bytes.len());
}

#[test]
fn tunable_gain_applies_from_the_next_step() {
    let lib = library();
    let a = start(&lib, MODE_HYBRID, &[], &[]);
    let b = start(&lib, MODE_HYBRID, &[], &[]);
    run(&a, 0, 500);
    run(&b, 0, 500);
    let held = outputs(&b);
    b.set_real(&[vr("impedance.K_p.t")], &[3000.0]).unwrap();
    assert_eq!(bits(&[outputs(&b)]), bits(&[held]), "a parameter change altered the held outputs");
    let ra = run(&a, 500, 1);
    let rb = run(&b, 500, 1);
    let c = col("arm_left.tau_IC_impedance[1]");
    println!("arm_left.tau_IC_impedance[1] with K_p.t 1500 vs 3000: {:.5} vs {:.5}", ra[0][c], rb[0][c]);
    assert_ne!(ra[0][c], rb[0][c]);
    // an invalid value is rejected and changes nothing
    assert!(b.set_real(&[vr("impedance.K_p.t")], &[-1.0]).is_err());
}

#[test]
fn invalid_parameters_are_rejected_at_initialization() {
    let lib = library();
    let inst = Instance::new(&lib.api, "bad", &Model::interface().guid, None, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    // contact_off_force above contact_on_force breaks the hysteresis
    inst.set_real(&[vr("arm_left.reference.contact_off_force")], &[5.0]).unwrap();
    assert!(inst.exit_initialization_mode().is_err());
}

#[test]
fn outputs_stay_finite_at_a_singular_posture() {
    let lib = library();
    let inst = start(&lib, MODE_HYBRID, &[], &[]);
    // stretched arms (q2 = 0), pushing force, huge rates
    let mut vrs = Vec::new();
    let mut xs = Vec::new();
    for arm in ["arm_left", "arm_right"] {
        for k in 1..=LINKS {
            vrs.push(vr(&format!("{arm}.q[{k}]")));
            xs.push(if k == 1 { 3.1 } else { 0.0 });
            vrs.push(vr(&format!("{arm}.qd[{k}]")));
            xs.push(50.0);
        }
        vrs.push(vr(&format!("{arm}.sensor.F_n")));
        xs.push(1e4);
    }
    inst.set_real(&vrs, &xs).unwrap();
    for k in 0..50 {
        inst.do_step(k as f64 * H, H).unwrap();
        let out = outputs(&inst);
        assert!(out.iter().all(|x| x.is_finite()));
        let c = col("arm_left.tau[1]");
        assert!(out[c].abs() <= 50.0 + 1e-9);
    }
}

/// Every gain is declared with `min = 0` and `max = GAIN_MAX` in the model description, and
/// `fmi2SetReal` refuses a value outside with fmi2Error and a message naming the range, in
/// initialization mode and between steps (the value is then unchanged).
#[test]
fn gains_outside_their_declared_range_are_refused() {
    use hydroarm_fmi2_export::abi::fmi2Error;
    use HybridImpedanceController::GAIN_MAX;
    let md = Model::interface().model_description().unwrap();
    let gains: Vec<String> = ["K_p", "K_v", "K_Fq", "K_Ft"]
        .iter()
        .flat_map(|g| ["n", "t"].map(|a| format!("impedance.{g}.{a}")))
        .chain(["force_pid", "tangential_pid"].iter().flat_map(|p| ["K_P", "K_I", "K_D"].map(|g| format!("hybrid.{p}.{g}"))))
        .chain(["impedance.joint_damping", "boundary.stiffness", "boundary.damping"].map(String::from))
        .collect();
    for g in &gains {
        let v = md.model_variables.variables.iter().find(|v| &v.name == g).unwrap_or_else(|| panic!("no {g}"));
        let VariableKind::Real(r) = &v.kind else { panic!("{g} is not Real") };
        assert_eq!((r.min.as_deref().map(|m| m.parse::<f64>().unwrap()), r.max.as_deref().map(|m| m.parse::<f64>().unwrap())), (Some(0.0), Some(GAIN_MAX)), "{g}");
    }
    let lib = library();
    let inst = Instance::new(&lib.api, "range", &Model::interface().guid, None, true).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    for (name, bad) in [("hybrid.force_pid.K_P", -0.3), ("hybrid.tangential_pid.K_I", -1.0), ("hybrid.tangential_pid.K_D", -1e-9), ("impedance.K_p.n", 1e308), ("impedance.K_v.t", 2e9)] {
        let e = inst.set_real(&[vr(name)], &[bad]).unwrap_err();
        println!("{name} = {bad}: {e}");
        assert_eq!(e.status, fmi2Error, "{name}");
        assert!(e.messages.join(" ").contains(&format!("{bad} is outside [0, {GAIN_MAX}]")) && e.messages.join(" ").contains(name), "{name}: {e}");
    }
    // The edges are accepted.
    inst.set_real(&[vr("hybrid.force_pid.K_P"), vr("impedance.K_p.n")], &[0.0, GAIN_MAX]).unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.set_real(&[vr("impedance.K_p.n")], &[2000.0]).unwrap();
    // Between steps (tunable): refused and unchanged.
    inst.do_step(0.0, H).unwrap();
    assert!(inst.set_real(&[vr("hybrid.force_pid.K_P")], &[-1.0]).is_err());
    assert_eq!(inst.get_real(&[vr("hybrid.force_pid.K_P")]).unwrap(), vec![0.0]);
}
