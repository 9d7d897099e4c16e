//! `DualArmDynamicsFlexible.fmu`: the `DualArmDynamics` plant FMU with two flexible links per arm (Euler-Bernoulli beams), compiled from the same
//! source (`fmus/dual-arm-dynamics/src/lib.rs`) with the `flexible` feature, under its own
//! model identifier.
#![allow(non_snake_case)]

#[path = "../../dual-arm-dynamics/src/lib.rs"]
mod dual_arm_dynamics;

pub use dual_arm_dynamics::*;
