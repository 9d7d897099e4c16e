//! The per-parameter sweep of `LinkHydrodynamics` in its default experiment (`dual-arm-dynamics/tests/sweep`):
//! every Real parameter +10 % (zero: 0.01), every output compared over the whole run. A
//! parameter that moves no output must be one of `INACTIVE` (each with the reason), and each of
//! those must still move nothing: the list in `docs/verification.md` stays true.
use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::Library;
use LinkHydrodynamics::Model;

#[path = "../../dual-arm-dynamics/tests/sweep/mod.rs"]
mod sweep;

/// The parameters that move no output in the default experiment, and why (`*` matches any
/// part of a name).
const INACTIVE: &[(&str, &str)] = &[
    ("wave.period", "wave.height is 0: no wave, and g enters only the wave's dispersion relation"),
    ("wave.direction", "wave.height is 0: no wave, and g enters only the wave's dispersion relation"),
    ("wave.depth", "wave.height is 0: no wave, and g enters only the wave's dispersion relation"),
    ("wave.surface_z", "wave.height is 0: no wave, and g enters only the wave's dispersion relation"),
    ("wave.phase", "wave.height is 0: no wave, and g enters only the wave's dispersion relation"),
    ("g", "wave.height is 0: no wave, and g enters only the wave's dispersion relation"),
    ("gust.ramp", "the ramp is clamped to half the 2 s gust.duration: 1.0 s and 1.1 s both give 1 s ramps"),
    ("arm_*.C_f", "the default inputs hold the links vertical (phi = 0) in the horizontal gust: the flow is normal to them, no skin friction"),
];

#[test]
fn every_real_parameter_moves_an_output_or_is_listed_inactive() {
    let md = Model::interface().model_description().unwrap();
    let lib = Library::load(&hydroarm_fmi2_import::built_library("LinkHydrodynamics"), "").unwrap();
    let rows = sweep::sweep(&lib, &md);
    sweep::report("LinkHydrodynamics", &rows);
    sweep::check(&rows, INACTIVE);
}
