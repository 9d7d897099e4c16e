//! README.md lists every parameter with its default, unit and source, and every input and
//! output: the tables between the `<!-- ...:begin -->` / `<!-- ...:end -->` markers are
//! generated from the variable table (hydroarm-fmi2-export `readme`, the same for every FMU).
//! Regenerate them with `UPDATE_README=1 cargo test --release -p dual-arm-dynamics-flexible-fmu --test readme`.

#[path = "../../dual-arm-dynamics/tests/plant_sources/mod.rs"]
mod plant_sources;

use hydroarm_fmi2_export::FmuModel;
use DualArmDynamicsFlexible::Model;

#[test]
fn readme_tables_match_the_variable_table() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md");
    let update = std::env::var_os("UPDATE_README").is_some();
    hydroarm_fmi2_export::readme::check_readme(&path, Model::interface(), Some(&plant_sources::source), update).unwrap();
}
