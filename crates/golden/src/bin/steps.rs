//! `hydroarm-steps [N]`: N closed-loop communication steps of 1 ms of the table2 plant
//! (DualArmDynamics, the scenario's plant parameters and postures, as the gate sets them) and
//! the HybridImpedanceController at its start values, coupled by name (Gauss-Seidel,
//! controller first, as `hydroarm run`). Each library's `fmi2DoStep` is called from a function
//! of its own (`plant_step`, `controller_step`), whose inclusive instruction count
//! `scripts/instructions.sh` reads (the packaged libraries have no symbol table).

use hydroarm_fmi2_import::{Fmu, Instance, Library, PLATFORM};
use hydroarm_fmi2_schema::{Causality, VariableKind};
use hydroarm_golden::*;

fn open(id: &str) -> Result<(Fmu, Library), String> {
    let fmu = Fmu::open_temp(&fmu_dir().join(format!("{id}.fmu")))?;
    let lib = Library::load(&fmu.unpacked.join("binaries").join(PLATFORM).join(format!("{id}.so")), "")?;
    Ok((fmu, lib))
}

/// One `fmi2DoStep` of the plant (a function of its own, for the instruction counts).
#[inline(never)]
fn plant_step(i: &Instance, t: f64, h: f64) -> Result<(), String> {
    std::hint::black_box("plant");
    i.do_step(t, h).map(|_| ()).map_err(|e| e.to_string())
}

/// One `fmi2DoStep` of the controller.
#[inline(never)]
fn controller_step(i: &Instance, t: f64, h: f64) -> Result<(), String> {
    std::hint::black_box("controller");
    i.do_step(t, h).map(|_| ()).map_err(|e| e.to_string())
}

fn main() -> Result<(), String> {
    let n: usize = std::env::args().nth(1).map(|a| a.parse().map_err(|e| format!("N: {e}"))).transpose()?.unwrap_or(1000);
    let s = plant_scenario("table2")?;
    let (pf, pl) = open("DualArmDynamics")?;
    let (cf, cl) = open("HybridImpedanceController")?;
    let e = |e: hydroarm_fmi2_import::CallError| e.to_string();
    let plant = Instance::new(&pl.api, "plant", &pf.model_description.guid, Some(&pf.resource_uri()), false)?;
    let ctrl = Instance::new(&cl.api, "controller", &cf.model_description.guid, Some(&cf.resource_uri()), false)?;
    for i in [&plant, &ctrl] {
        i.setup_experiment(None, 0.0, None).map_err(e)?;
        i.enter_initialization_mode().map_err(e)?;
    }
    set_starts(&pf, &plant, &plant_starts(&s)?)?;
    // by name: every Real input of one that is a Real output of the other
    let links = |from: &Fmu, to: &Fmu| -> (Vec<u32>, Vec<u32>) {
        let mut pairs = (Vec::new(), Vec::new());
        for v in &to.model_description.model_variables.variables {
            if v.causality != Causality::Input || !matches!(v.kind, VariableKind::Real(_)) {
                continue;
            }
            if let Ok(w) = from.variable(&v.name) {
                if w.causality == Causality::Output {
                    pairs.0.push(w.value_reference);
                    pairs.1.push(v.value_reference);
                }
            }
        }
        pairs
    };
    let (p_out, c_in) = links(&pf, &cf);
    let (c_out, p_in) = links(&cf, &pf);
    let mut buf = vec![0.0; p_out.len().max(c_out.len())];
    let copy = |from: &Instance, fv: &[u32], to: &Instance, tv: &[u32], buf: &mut Vec<f64>| -> Result<(), String> {
        from.get_real_into(fv, &mut buf[..fv.len()]).map_err(e)?;
        to.set_real(tv, &buf[..fv.len()]).map_err(e)?;
        Ok(())
    };
    copy(&plant, &p_out, &ctrl, &c_in, &mut buf)?;
    for i in [&plant, &ctrl] {
        i.exit_initialization_mode().map_err(e)?;
    }
    let h = 1e-3;
    for k in 0..n {
        let t = k as f64 * h;
        copy(&plant, &p_out, &ctrl, &c_in, &mut buf)?;
        controller_step(&ctrl, t, h)?;
        copy(&ctrl, &c_out, &plant, &p_in, &mut buf)?;
        plant_step(&plant, t, h)?;
    }
    let tip = plant.get_real(&[pf.vr("arm_left.tip.F_n").unwrap()]).map_err(e)?[0];
    println!("{n} steps: {} plant inputs, {} controller inputs coupled; left F_n {tip:.6} N at t = {} s", p_in.len(), c_in.len(), n as f64 * h);
    Ok(())
}
