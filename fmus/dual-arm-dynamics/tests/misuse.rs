//! The misuse suite against the built `libDualArmDynamics.so`, through its C ABI.

use hydroarm_fmi2_export::FmuModel;
use DualArmDynamics::Model;

/// The cdylib cargo built beside this test binary (target/<profile>/).
fn library() -> std::path::PathBuf {
    // `cargo test`/`cargo bench` leave the cdylib in target/<profile>/deps beside this
    // binary; `cargo build` also copies it to target/<profile>/.
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    let here = deps.join("libDualArmDynamics.so");
    if here.exists() {
        here
    } else {
        deps.parent().unwrap().join("libDualArmDynamics.so")
    }
}

#[test]
fn misuse_suite_passes() {
    let md = Model::interface().model_description().unwrap();
    let report = hydroarm_fmi2_conformance::run(&library(), &md);
    println!("{} checks passed", report.passed.len());
    assert!(report.failed.is_empty(), "failed checks:\n{}", report.failed.join("\n"));
    assert!(report.passed.len() > 60, "only {} checks ran", report.passed.len());
}
