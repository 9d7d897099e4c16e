//! The per-parameter sweep of `PassiveFoundation` in its default experiment (`dual-arm-dynamics/tests/sweep`):
//! every Real parameter +10 % (zero: 0.01), every output compared over the whole run. A
//! parameter that moves no output must be one of `INACTIVE` (each with the reason), and each of
//! those must still move nothing: the list in `docs/verification.md` stays true.
use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::Library;
use PassiveFoundation::Model;

#[path = "../../dual-arm-dynamics/tests/sweep/mod.rs"]
mod sweep;

/// The parameters that move no output in the default experiment, and why (`*` matches any
/// part of a name).
const INACTIVE: &[(&str, &str)] = &[
    ("solver.h_max", "Dormand-Prince takes one 1 ms step per communication step: h_max = 1 ms and 1.1 ms never bind"),
];

#[test]
fn every_real_parameter_moves_an_output_or_is_listed_inactive() {
    let md = Model::interface().model_description().unwrap();
    let lib = Library::load(&hydroarm_fmi2_import::built_library("PassiveFoundation"), "").unwrap();
    let rows = sweep::sweep(&lib, &md);
    sweep::report("PassiveFoundation", &rows);
    sweep::check(&rows, INACTIVE);
}
