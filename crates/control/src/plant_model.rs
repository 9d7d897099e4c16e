//! [`NominalModel`] backed by `hydroarm-plant`'s chain functions (CRBA mass matrix, RNEA bias
//! and gravity/buoyancy, Morison strip-theory drag), evaluated with the controller's *own*
//! nominal parameters: change `arm` / `fluid` here to study plant-model mismatch.
//!
//! The nominal base is fixed at `base` (the controller does not measure the base motion of a
//! compliant or floating foundation; that is part of the mismatch).

use hydroarm_elementary::sin_cos;
use crate::model::{zero, NominalModel, NominalState, Terms};
use hydroarm_plant::chain::{self, ArmDynamics};
use hydroarm_plant::water::UniformCurrent;
use hydroarm_plant::{ArmModel, BasePose, Fluid};
use std::cell::RefCell;

/// The controller's nominal model of one arm, computed by the plant crate's algorithms.
///
/// Its parameters are fixed at construction (build a new model to change them), because it
/// keeps the multibody workspaces of the wet arm and of the dry arm (for `M_A = M_wet - M_dry`)
/// between samples.
#[derive(Debug, Clone)]
pub struct PlantNominal {
    /// Nominal arm geometry, masses and hydrodynamic coefficients.
    arm: ArmModel,
    /// Nominal fluid (density, gravity, water on/off).
    fluid: Fluid,
    /// Nominal base pose (fixed).
    base: BasePose,
    wet: RefCell<ArmDynamics>,
    dry: RefCell<ArmDynamics>,
}

impl PartialEq for PlantNominal {
    fn eq(&self, other: &Self) -> bool {
        self.arm == other.arm && self.fluid == other.fluid && self.base == other.base
    }
}

impl PlantNominal {
    pub fn new(arm: ArmModel, fluid: Fluid, base: BasePose) -> Self {
        let dry = Fluid { water: false, ..fluid };
        let wet = RefCell::new(ArmDynamics::new(&arm, &fluid, &base));
        let dry = RefCell::new(ArmDynamics::new(&arm, &dry, &base));
        PlantNominal { arm, fluid, base, wet, dry }
    }
    pub fn arm(&self) -> &ArmModel {
        &self.arm
    }
    pub fn fluid(&self) -> &Fluid {
        &self.fluid
    }
    pub fn base(&self) -> &BasePose {
        &self.base
    }
    /// The Table 2 scenario's left arm (r = 0.15 m, beta = -pi/2, two 0.4 m / 2 kg links) in sea water.
    pub fn default_left() -> Self {
        Self::new(ArmModel::default_left(), Fluid::default(), BasePose::default())
    }
    /// The Table 2 scenario's right arm (beta = +pi/2).
    pub fn default_right() -> Self {
        Self::new(ArmModel::default_right(), Fluid::default(), BasePose::default())
    }
}

impl NominalModel for PlantNominal {
    fn dof(&self) -> usize {
        self.arm.n()
    }
    fn tip(&self, q: &[f64]) -> [f64; 2] {
        let p = chain::tip_position(&self.arm, &self.base, q);
        [p.x, p.y]
    }
    fn jacobian(&self, q: &[f64]) -> Vec<[f64; 2]> {
        let j = chain::tip_jacobian(&self.arm, &self.base, q);
        (0..j.ncols()).map(|c| [j[(0, c)], j[(1, c)]]).collect()
    }
    fn tip_bias_acceleration(&self, q: &[f64], qd: &[f64]) -> [f64; 2] {
        // J'q' = sum_i L_i phidot_i^2 (-sin phi_i, -cos phi_i) (fixed base).
        let fk = chain::forward_kinematics(&self.arm, &self.base, q);
        let mut w = 0.0;
        let mut a = [0.0; 2];
        for ((l, phi), qdi) in self.arm.links.iter().zip(&fk.phi).zip(qd) {
            w += qdi;
            let (s, c) = sin_cos(*phi);
            a[0] -= l.length * w * w * s;
            a[1] -= l.length * w * w * c;
        }
        a
    }
    fn added_mass_matrix(&self, q: &[f64]) -> Vec<f64> {
        let wet = self.wet.borrow_mut().mass_matrix(q);
        let dry = self.dry.borrow_mut().mass_matrix(q);
        let n = self.arm.n();
        let mut out = vec![0.0; n * n];
        for r in 0..n {
            for c in 0..n {
                out[r * n + c] = wet[(r, c)] - dry[(r, c)];
            }
        }
        out
    }
    fn coriolis(&self, q: &[f64], qd: &[f64], current: [f64; 2]) -> Vec<f64> {
        let water = UniformCurrent(nalgebra::Vector2::new(current[0], current[1]));
        self.wet.borrow_mut().bias_torques_in(q, qd, 0.0, &water).iter().copied().collect()
    }
    fn gravity_buoyancy(&self, q: &[f64]) -> Vec<f64> {
        self.wet.borrow_mut().gravity_buoyancy_torques(q).iter().copied().collect()
    }
    fn drag(&self, q: &[f64], qd: &[f64], current: [f64; 2]) -> Vec<f64> {
        let water = UniformCurrent(nalgebra::Vector2::new(current[0], current[1]));
        self.wet.borrow_mut().drag_torques(q, qd, 0.0, &water).iter().copied().collect()
    }

    /// One forward kinematic pass of the wet arm at `(q, qd)`, read by every term; `M_A` by
    /// the CRBA over the added-mass inertias alone (the other terms as the methods above).
    fn evaluate(&self, q: &[f64], qd: &[f64], current: [f64; 2], terms: Terms, out: &mut NominalState) {
        let n = self.arm.n();
        let mut wet = self.wet.borrow_mut();
        wet.set_state(q, qd);
        let tip = wet.tip_at_state();
        out.tip = [tip.x, tip.y];
        out.jacobian.resize(n, [0.0; 2]);
        wet.jacobian_at_state(&mut out.jacobian);
        zero(&mut out.added_mass, n * n);
        zero(&mut out.coriolis, n);
        zero(&mut out.gravity_buoyancy, n);
        zero(&mut out.drag, n);
        out.tip_bias_acceleration = [0.0; 2];
        if terms.added_mass {
            let b = wet.tip_bias_acceleration_at_state(qd);
            out.tip_bias_acceleration = [b.x, b.y];
            wet.added_mass_at_state(&mut out.added_mass);
        }
        if terms.coriolis {
            // the added mass's velocity terms relative to the water, as in the plant
            let water = UniformCurrent(nalgebra::Vector2::new(current[0], current[1]));
            wet.set_water_at_state(0.0, &water);
            wet.bias_at_state(qd, &mut out.coriolis);
        }
        if terms.gravity_buoyancy {
            wet.gravity_buoyancy_at_state(&mut out.gravity_buoyancy);
        }
        if terms.drag {
            let water = UniformCurrent(nalgebra::Vector2::new(current[0], current[1]));
            wet.drag_at_state(0.0, &water, &mut out.drag);
        }
    }
}
