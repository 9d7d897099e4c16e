//! README.md lists every parameter with its default and unit, and every input and output:
//! the tables between the `<!-- ...:begin -->` / `<!-- ...:end -->` markers are generated
//! from the variable table (hydroarm-fmi2-export `readme`, the same for every FMU).
//! Regenerate them with `UPDATE_README=1 cargo test --release -p hybrid-impedance-controller-3-fmu --test readme`.

use hydroarm_fmi2_export::FmuModel;
use HybridImpedanceController3::Model;

#[test]
fn readme_tables_match_the_variable_table() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md");
    let update = std::env::var_os("UPDATE_README").is_some();
    hydroarm_fmi2_export::readme::check_readme(&path, Model::interface(), None, update).unwrap();
}
