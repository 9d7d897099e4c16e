//! Unit tests of the DualArmDynamics model (compiled with `cargo test`).

use super::*;


/// The plant output a Real output variable names (the FMU's naming, read independently
/// of the flat order of `gather_outputs`).
fn field<'a>(o: &'a mut PlantOutputs, name: &str) -> Option<&'a mut f64> {
    if let Some((a, rest)) = name.split_once('.').and_then(|(a, r)| Some((ARM_NAMES.iter().position(|n| *n == a)?, r))) {
        let arm = &mut o.arms[a];
        let index = |r: &str, head: &str| -> Option<(usize, String)> {
            let (i, tail) = r.strip_prefix(head)?.strip_prefix('[')?.split_once(']')?;
            Some((i.parse::<usize>().ok()? - 1, tail.trim_start_matches('.').to_string()))
        };
        if let Some((i, t)) = index(rest, "q").filter(|(_, t)| t.is_empty()) {
            let _ = t;
            return arm.q.get_mut(i);
        }
        if let Some((i, _)) = index(rest, "qd") {
            return arm.qd.get_mut(i);
        }
        if let Some((i, t)) = index(rest, "link") {
            let (l, u) = (arm.links.get_mut(i)?, arm.link_water_velocity.get_mut(i)?);
            return Some(match t.as_str() {
                "y" => &mut l.position.x,
                "z" => &mut l.position.y,
                "phi" => &mut l.phi,
                "v_y" => &mut l.velocity.x,
                "v_z" => &mut l.velocity.y,
                "omega" => &mut l.omega,
                "water.v_y" => &mut u.x,
                "water.v_z" => &mut u.y,
                _ => return None,
            });
        }
        return Some(match rest {
            "tip.y" => &mut arm.tip.x,
            "tip.z" => &mut arm.tip.y,
            "tip.v_y" => &mut arm.tip_velocity.x,
            "tip.v_z" => &mut arm.tip_velocity.y,
            "tip.F_n" => &mut arm.contact.f_n,
            "tip.F_t" => &mut arm.contact.f_t,
            "tip.penetration" => &mut arm.contact.penetration,
            "tip.slip" => &mut arm.contact.slip,
            "sensor.F_n" => &mut arm.sensor_f_n,
            "sensor.F_t" => &mut arm.sensor_f_t,
            _ => return None,
        });
    }
    if let Some(w) = WORK_NAMES.iter().position(|(n, _)| *n == name) {
        return Some(&mut o.energy.works[w]);
    }
    let e = &mut o.energy;
    Some(match name {
        "base.y" => &mut o.base_pose.y,
        "base.z" => &mut o.base_pose.z,
        "base.psi" => &mut o.base_pose.psi,
        "base.v_y" => &mut o.base_velocity[0],
        "base.v_z" => &mut o.base_velocity[1],
        "base.omega" => &mut o.base_velocity[2],
        "energy.kinetic" => &mut e.kinetic,
        "energy.potential" => &mut e.potential_gravity_buoyancy,
        "energy.spring_contact" => &mut e.spring_contact,
        "energy.spring_foundation" => &mut e.spring_foundation,
        "energy.total" => &mut e.total,
        "energy.initial" => &mut e.initial_total,
        "work.total" => &mut e.work_total,
        "energy.balance_residual" => &mut e.residual,
        _ => return None,
    })
}

/// The output order is defined once, by the table: every Real output (but the flexible
/// variant's own) gets a distinct value in the plant outputs by its name, and
/// `gather_outputs` with the output runs must put each one into that variable's slot.
#[test]
fn gathered_outputs_land_in_the_variables_of_their_names() {
    let table = &Model::interface().table;
    let values = table.start_values();
    let m = Model::initialize(&values, &Experiment::default()).unwrap();
    let mut o = m.plant().outputs().clone();
    #[cfg(feature = "flexible")]
    let own = vars().flex.slots();
    #[cfg(not(feature = "flexible"))]
    let own: Vec<usize> = Vec::new();
    let named: Vec<_> = table.vars.iter().filter(|v| v.causality == Causality::Output && v.ty.base_type() == BaseType::Real && !own.contains(&v.slot)).collect();
    assert_eq!(named.len(), NOUT);
    for (k, v) in named.iter().enumerate() {
        *field(&mut o, &v.name).unwrap_or_else(|| panic!("no plant output for {}", v.name)) = 1000.0 + k as f64;
    }
    let mut flat = [0.0; NOUT];
    gather_outputs(&o, &mut flat);
    let mut store = table.start_values();
    for r in &vars().output_runs {
        store.reals[r.slot..r.slot + r.len].copy_from_slice(&flat[r.at..r.at + r.len]);
    }
    for (k, v) in named.iter().enumerate() {
        assert_eq!(store.reals[v.slot], 1000.0 + k as f64, "{} got another output's value", v.name);
    }
    println!("{} outputs in their named slots", named.len());
}

#[test]
fn start_values_are_the_plant_defaults() {
    let values = Model::interface().table.start_values();
    let p = plant_params(&values).unwrap();
    assert_eq!(p, default_params());
}

/// The finiteness check against `is_finite` value by value: one NaN, +inf or -inf at
/// any place, and finite values whose sum overflows (still all finite).
#[test]
fn all_finite_is_each_value_finite() {
    let mut cases = 0;
    for len in [0, 1, 3, 4, 5, 8, 9, NOUT] {
        for base in [0.0, -0.0, 1.5, 1e308, -1e308] {
            let mut f = vec![base; len];
            assert!(all_finite(&f), "{len} x {base}");
            for k in 0..len {
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    f[k] = bad;
                    assert!(!all_finite(&f), "{len} x {base}, {bad} at {k}");
                    cases += 1;
                }
                f[k] = base;
            }
        }
    }
    println!("{cases} arrays with a non-finite value refused");
}

/// A discarded step (absurd torques the integrator cannot take) leaves the model as it
/// was: the plant's state, its held inputs (torques, current, wrenches) and outputs, and
/// the outputs it writes, bit for bit; the steps after it are those of a twin model that
/// never tried the failing step.
#[test]
fn a_discarded_step_keeps_the_state_the_held_inputs_and_the_outputs() {
    let experiment = Experiment { start_time: 0.0, stop_time: None, tolerance: None, resource_dir: None };
    let slot = |name: &str| Real(Model::interface().table.by_name(name).unwrap().1.slot);
    let mut values = Model::interface().table.start_values();
    for (n, x) in [("arm_left.tau[1]", 0.5), ("arm_right.tau[2]", -0.5), ("water.current.v_y", 0.1), ("arm_left.link[2].wrench.F_z", -20.0)] {
        values.set_real(slot(n), x);
    }
    let mut m = Model::initialize(&values, &experiment).unwrap();
    let mut twin = Model::initialize(&values, &experiment).unwrap();
    let h = 1e-3;
    for k in 0..10 {
        m.do_step(k as f64 * h, h, &values).unwrap();
        twin.do_step(k as f64 * h, h, &values).unwrap();
    }
    let bits = |m: &Model| {
        let s = m.plant().state_ref();
        let i = s.inputs;
        let mut f: Vec<f64> = [s.time].into_iter().chain(s.x.iter().copied()).chain(i.tau.iter().flatten().copied()).collect();
        f.extend([i.current.x, i.current.y]);
        f.extend(i.wrench.iter().flatten().flat_map(|w| [w.fy, w.fz, w.mx]));
        f.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    };
    let written = |m: &Model| {
        let mut v = Model::interface().table.start_values();
        m.compute_outputs(0.0, &mut v);
        v
    };
    let (state, outputs, store) = (bits(&m), m.plant().outputs().clone(), written(&m));
    let mut absurd = values.clone();
    absurd.set_real(slot("arm_left.tau[1]"), 1e12);
    absurd.set_real(slot("arm_right.tau[2]"), -1e12);
    absurd.set_real(slot("water.current.v_y"), 0.3);
    absurd.set_real(slot("arm_right.link[1].wrench.M_x"), 5.0);
    match m.do_step(10.0 * h, h, &absurd) {
        Err(StepFailure::Discard(e)) => println!("discarded: {e}"),
        r => panic!("the step should be discarded, got {r:?}"),
    }
    assert!(bits(&m) == state, "the state or the held inputs changed");
    assert!(*m.plant().outputs() == outputs, "the plant's outputs changed");
    assert!(written(&m) == store, "the outputs written changed");
    for k in 10..20 {
        m.do_step(k as f64 * h, h, &values).unwrap();
        twin.do_step(k as f64 * h, h, &values).unwrap();
        assert!(bits(&m) == bits(&twin) && written(&m) == written(&twin), "step {k} differs from the twin's");
    }
    println!("20 steps bit-identical to the twin after the discard, left tip y {}", m.plant().outputs().arms[0].tip.x);
}

/// The plant input a Real input variable names (the FMU's naming, independent of the flat
/// order of `Inputs`).
fn input_field(i: &hydroarm_plant::PlantInputs, name: &str) -> Option<f64> {
    match name {
        "water.current.v_y" => return Some(i.current.x),
        "water.current.v_z" => return Some(i.current.y),
        _ => {}
    }
    let (arm, rest) = name.split_once('.')?;
    let a = ARM_NAMES.iter().position(|n| *n == arm)?;
    let index = |head: &str| -> Option<(usize, &str)> {
        let (k, tail) = rest.strip_prefix(head)?.strip_prefix('[')?.split_once(']')?;
        Some((k.parse::<usize>().ok()?.checked_sub(1)?, tail))
    };
    if let Some((k, "")) = index("tau") {
        return i.tau[a].get(k).copied();
    }
    let (k, tail) = index("link")?;
    let w = i.wrench[a].get(k)?;
    match tail {
        ".wrench.F_y" => Some(w.fy),
        ".wrench.F_z" => Some(w.fz),
        ".wrench.M_x" => Some(w.mx),
        _ => None,
    }
}

/// The input order is defined once, by the table: every Real input gets a distinct value
/// by its name, and the plant must hold each one where that name says.
#[test]
fn inputs_land_in_the_plant_inputs_of_their_names() {
    let table = &Model::interface().table;
    let mut values = table.start_values();
    let inputs: Vec<_> = table.vars.iter().filter(|v| v.causality == Causality::Input && v.ty.base_type() == BaseType::Real).collect();
    assert_eq!(inputs.len(), NIN);
    for (k, v) in inputs.iter().enumerate() {
        values.reals[v.slot] = 1e-3 * (k + 1) as f64;
    }
    let m = Model::initialize(&values, &Experiment::default()).unwrap();
    for (k, v) in inputs.iter().enumerate() {
        let got = input_field(m.plant().inputs(), &v.name).unwrap_or_else(|| panic!("no plant input for {}", v.name));
        assert_eq!(got, 1e-3 * (k + 1) as f64, "{} holds another input's value", v.name);
    }
    println!("{} inputs in the plant where their names say", inputs.len());
}
