//! `HybridImpedanceController3.fmu`: the `HybridImpedanceController` FMU for three-joint arms (its nominal
//! model: three rigid Table 2 links per arm), compiled from the same source
//! (`fmus/hybrid-impedance-controller/src/lib.rs`) with the `three-links` feature, under
//! its own model identifier.
#![allow(non_snake_case)]

#[path = "../../hybrid-impedance-controller/src/lib.rs"]
mod hybrid_impedance_controller;

pub use hybrid_impedance_controller::*;
