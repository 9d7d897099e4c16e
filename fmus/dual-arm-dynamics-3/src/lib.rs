//! `DualArmDynamics3.fmu`: the `DualArmDynamics` plant FMU with three links per arm, compiled from the same
//! source (`fmus/dual-arm-dynamics/src/lib.rs`) with the `three-links` feature, under its own
//! model identifier.
#![allow(non_snake_case)]

#[path = "../../dual-arm-dynamics/src/lib.rs"]
mod dual_arm_dynamics;

pub use dual_arm_dynamics::*;
