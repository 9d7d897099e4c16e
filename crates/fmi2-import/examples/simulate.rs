//! Run an FMU's default experiment through the C ABI and print its outputs at the end.
//!
//! `cargo run --release -p hydroarm-fmi2-import --example simulate -- target/fmu/X.fmu [name=value ...]`

use hydroarm_fmi2_import::{Fmu, Instance};
use hydroarm_fmi2_schema::{Causality, VariableKind};
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        eprintln!("usage: simulate FMU [name=value ...]");
        return ExitCode::from(2);
    };
    match simulate(path, &args[1..]) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("simulate: {e}");
            ExitCode::FAILURE
        }
    }
}

fn simulate(path: &str, overrides: &[String]) -> Result<(), String> {
    let fmu = Fmu::open_temp(path.as_ref())?;
    let md = &fmu.model_description;
    let de = experiment(md.default_experiment.as_ref());
    let inst = Instance::new(&fmu.library.api, "simulate", &md.guid, Some(&fmu.resource_uri()), false)?;
    inst.setup_experiment(None, de.0, Some(de.1)).map_err(|e| e.to_string())?;
    inst.enter_initialization_mode().map_err(|e| e.to_string())?;
    for o in overrides {
        let (name, value) = o.split_once('=').ok_or_else(|| format!("{o}: expected name=value"))?;
        let vr = fmu.vr(name).ok_or_else(|| format!("no variable {name}"))?;
        let x: f64 = value.parse().map_err(|_| format!("{value} is not a number"))?;
        inst.set_real(&[vr], &[x]).map_err(|e| e.to_string())?;
    }
    inst.exit_initialization_mode().map_err(|e| e.to_string())?;
    let steps = ((de.1 - de.0) / de.2).round() as usize;
    let start = std::time::Instant::now();
    for k in 0..steps {
        inst.do_step(de.0 + k as f64 * de.2, de.2).map_err(|e| e.to_string())?;
    }
    let elapsed = start.elapsed();
    println!("{}: {} steps of {} s in {:.3} s wall time", md.model_name, steps, de.2, elapsed.as_secs_f64());
    for v in md.model_variables.variables.iter().filter(|v| v.causality == Causality::Output) {
        let value = match &v.kind {
            VariableKind::Real(r) => format!("{:.6e} {}", inst.get_real(&[v.value_reference]).map_err(|e| e.to_string())?[0], r.unit.as_deref().unwrap_or("")),
            VariableKind::Boolean(_) => format!("{}", inst.get_boolean(&[v.value_reference]).map_err(|e| e.to_string())?[0]),
            _ => format!("{:?}", inst.get_integer(&[v.value_reference]).map_err(|e| e.to_string())?[0]),
        };
        println!("  {:<36} {value}", v.name);
    }
    inst.terminate().map_err(|e| e.to_string())?;
    // The unpack directory goes with `fmu`, after the instance.
    drop(inst);
    Ok(())
}

/// (start, stop, step) of a default experiment, with FMI's defaults where absent.
fn experiment(de: Option<&hydroarm_fmi2_schema::DefaultExperiment>) -> (f64, f64, f64) {
    let start = de.and_then(|d| d.start_time).unwrap_or(0.0);
    let stop = de.and_then(|d| d.stop_time).unwrap_or(start + 1.0);
    (start, stop, de.and_then(|d| d.step_size).unwrap_or((stop - start) / 500.0))
}
