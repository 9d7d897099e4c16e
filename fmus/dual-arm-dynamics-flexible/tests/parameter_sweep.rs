//! The per-parameter sweep of `DualArmDynamicsFlexible` in its default experiment (`dual-arm-dynamics/tests/sweep`):
//! every Real parameter +10 % (zero: 0.01), every output compared over the whole run. A
//! parameter that moves no output must be one of `INACTIVE` (each with the reason), and each of
//! those must still move nothing: the list in `docs/verification.md` stays true.
use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::Library;
use DualArmDynamicsFlexible::Model;

#[path = "../../dual-arm-dynamics/tests/sweep/mod.rs"]
mod sweep;

/// The parameters that move no output in the default experiment, and why (`*` matches any
/// part of a name).
const INACTIVE: &[(&str, &str)] = &[
    ("wave.period", "wave.height is 0: no wave, so nothing else of the wave acts"),
    ("wave.depth", "wave.height is 0: no wave, so nothing else of the wave acts"),
    ("wave.surface_z", "wave.height is 0: no wave, so nothing else of the wave acts"),
    ("wave.phase", "wave.height is 0: no wave, so nothing else of the wave acts"),
    ("gust.ramp", "the ramp is clamped to half the 2 s gust.duration: 1.0 s and 1.1 s both give 1 s ramps"),
    ("surface.*", "the tips never reach the surface: zero torques, the slightly buoyant arms start 5 cm above it"),
    ("contact.*", "the tips never reach the surface: zero torques, the slightly buoyant arms start 5 cm above it"),
    ("sensor.bandwidth", "the filter acts on the contact force, which is zero without contact (bias and noise do act)"),
    ("base.floating.*", "base.mode is 2 (passive foundation): the floating base's parameters are not used"),
    ("solver.rtol", "the Rosenbrock-W integrator of the flexible links uses solver.stiff_rtol (and solver.atol), not solver.rtol; h_max (2 ms) and h_min never bind"),
    ("solver.h_max", "the Rosenbrock-W integrator of the flexible links uses solver.stiff_rtol (and solver.atol), not solver.rtol; h_max (2 ms) and h_min never bind"),
    ("solver.h_min", "the Rosenbrock-W integrator of the flexible links uses solver.stiff_rtol (and solver.atol), not solver.rtol; h_max (2 ms) and h_min never bind"),
];

#[test]
fn every_real_parameter_moves_an_output_or_is_listed_inactive() {
    let md = Model::interface().model_description().unwrap();
    let lib = Library::load(&hydroarm_fmi2_import::built_library("DualArmDynamicsFlexible"), "").unwrap();
    let rows = sweep::sweep(&lib, &md);
    sweep::report("DualArmDynamicsFlexible", &rows);
    sweep::check(&rows, INACTIVE);
}
