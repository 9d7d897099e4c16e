//! One-DOF manipulator on a passive foundation, the bond-graph model of the paper's
//! Section 5.1 (Fig. 2-3, Eq. 20-21), as pure physics.
//!
//! All motion is along one horizontal axis `z` pointing from the base towards the
//! environment, so gravity does no work. Bodies:
//!
//! * the base (mass `M_b`) rigidly mounted on the foundation plate (mass `M_p`), which is
//!   tied to the ground by the spring `K_p` and damper `R_p`: together one body of mass
//!   `M = M_b + M_p` at position `z_b`;
//! * the link, a lumped mass `m_p` with its tip at `z_t`, moved relative to the base by a
//!   prismatic actuator of extension `l = z_t - z_b`.
//!
//! The actuator is an impedance controller that measures only its own extension (it does
//! not know the base moves): `u = K_d (z_r - l) + B_d (v_r - l')`, where `v_r` is the
//! half-rectified sinusoid of Eq. (20) and `z_r` its integral. The environment is a wall at
//! `Z_w` that only pushes (Eq. 21, with the penetration `Q_tip - Z_w` that the printed
//! equation lost): `e_env = max(0, K_e (z_t - Z_w) + R_e z_t')` while `z_t > Z_w`.
//!
//! Equations of motion:
//! `M z_b'' = -K_p z_b - R_p z_b' - u + F_dist`,   `m_p z_t'' = u - e_env`.
//!
//! Energy balance: `d/dt (T + V_Kp + V_Ke) = P_act + P_dist - P_Rp - P_Re`, with
//! `P_act = u (z_t' - z_b')`. The cumulative works are integrated with the state.

use hydroarm_ode::{Dopri5, OdeError, OdeSystem, RhsError, Tolerances};
use std::f64::consts::PI;

/// Physical and controller parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// Base mass `M_b` (kg).
    pub base_mass: f64,
    /// Foundation plate mass `M_p` (kg).
    pub foundation_mass: f64,
    /// Foundation stiffness `K_p` (N/m).
    pub foundation_stiffness: f64,
    /// Foundation damping `R_p` (N s/m).
    pub foundation_damping: f64,
    /// Lumped link mass `m_p` (kg).
    pub link_mass: f64,
    /// Impedance stiffness `K_d` (N/m).
    pub impedance_stiffness: f64,
    /// Impedance damping `B_d` (N s/m).
    pub impedance_damping: f64,
    /// Amplitude `a` of Eq. (20) (m): each positive half-cycle advances the reference by `2a`
    /// (the first, from t = 0, by `a`).
    pub amplitude: f64,
    /// Angular frequency of Eq. (20) (rad/s); the paper's `pi/2`.
    pub omega: f64,
    /// Environment boundary `Z_w` (m).
    pub wall_position: f64,
    /// Environment stiffness `K_e` (N/m).
    pub wall_stiffness: f64,
    /// Environment damping `R_e` (N s/m).
    pub wall_damping: f64,
    /// Initial base displacement (m).
    pub z_b0: f64,
    /// Initial base velocity (m/s).
    pub v_b0: f64,
    /// Initial actuator extension, which is also the reference's start (m).
    pub l0: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            base_mass: 30.0,
            foundation_mass: 10.0,
            foundation_stiffness: 2.0e4,
            foundation_damping: 500.0,
            link_mass: 2.0,
            impedance_stiffness: 2000.0,
            impedance_damping: 100.0,
            amplitude: 0.05,
            omega: PI / 2.0,
            wall_position: 0.035,
            wall_stiffness: 1.0e4,
            wall_damping: 20.0,
            z_b0: 0.0,
            v_b0: 0.0,
            l0: 0.0,
        }
    }
}

impl Params {
    /// `Err` names the first parameter that is not physical.
    pub fn validate(&self) -> Result<(), String> {
        let positive = [
            ("M_b", self.base_mass),
            ("M_p", self.foundation_mass),
            ("K_p", self.foundation_stiffness),
            ("m_p", self.link_mass),
            ("omega", self.omega),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{name} = {v} must be positive"));
            }
        }
        let non_negative = [
            ("R_p", self.foundation_damping),
            ("K_d", self.impedance_stiffness),
            ("B_d", self.impedance_damping),
            ("K_e", self.wall_stiffness),
            ("R_e", self.wall_damping),
        ];
        for (name, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!("{name} = {v} must be non-negative"));
            }
        }
        for (name, v) in [("a", self.amplitude), ("Z_w", self.wall_position), ("z_b0", self.z_b0), ("v_b0", self.v_b0), ("l0", self.l0)] {
            if !v.is_finite() {
                return Err(format!("{name} = {v} must be finite"));
            }
        }
        Ok(())
    }

    /// Moving mass of base plus foundation plate.
    pub fn base_total_mass(&self) -> f64 {
        self.base_mass + self.foundation_mass
    }

    /// Reference velocity of Eq. (20): `a w cos(w t)` on positive half-cycles, else 0.
    pub fn reference_velocity(&self, t: f64) -> f64 {
        let c = (self.omega * t).cos();
        if c > 0.0 {
            self.amplitude * self.omega * c
        } else {
            0.0
        }
    }

    /// Reference position: `l0 + a F(w t)` with `F(phi) = int_0^phi max(cos s, 0) ds`.
    pub fn reference_position(&self, t: f64) -> f64 {
        let phi = self.omega * t;
        let cycles = ((phi + PI / 2.0) / (2.0 * PI)).floor();
        let psi = phi - 2.0 * PI * cycles;
        let within = if psi < PI / 2.0 { psi.sin() + 1.0 } else { 2.0 };
        self.l0 + self.amplitude * (2.0 * cycles + within - 1.0)
    }

    /// Environment force of Eq. (21) for tip position `z_t` and velocity `v_t`; never pulls.
    pub fn environment_force(&self, z_t: f64, v_t: f64) -> f64 {
        let penetration = z_t - self.wall_position;
        if penetration > 0.0 {
            (self.wall_stiffness * penetration + self.wall_damping * v_t).max(0.0)
        } else {
            0.0
        }
    }
}

/// State vector layout.
pub mod ix {
    pub const Z_B: usize = 0;
    pub const V_B: usize = 1;
    pub const Z_T: usize = 2;
    pub const V_T: usize = 3;
    /// Cumulative actuator work (J).
    pub const W_ACT: usize = 4;
    /// Cumulative work of the external force on the base (J).
    pub const W_DIST: usize = 5;
    /// Energy dissipated in the foundation damper (J).
    pub const W_RP: usize = 6;
    /// Energy dissipated in the environment damper (J).
    pub const W_RE: usize = 7;
    pub const N: usize = 8;
}

/// Everything that flows through the ports at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Ports {
    pub reference_position: f64,
    pub reference_velocity: f64,
    /// Actuator force `u` on the link (its reaction acts on the base) (N).
    pub actuator_force: f64,
    pub environment_force: f64,
    pub in_contact: bool,
    /// Power the actuator delivers, `u (z_t' - z_b')` (W).
    pub actuator_power: f64,
    /// Power into the foundation spring, `K_p z_b z_b'` (W).
    pub foundation_spring_power: f64,
    /// Power dissipated by the foundation damper, `R_p z_b'^2` (W).
    pub foundation_damper_power: f64,
    /// Power into the environment, `e_env z_t'` (W).
    pub environment_power: f64,
    /// Power the external force delivers to the base, `F_dist z_b'` (W).
    pub disturbance_power: f64,
}

/// Stored energies (J).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Energy {
    pub kinetic: f64,
    pub foundation_spring: f64,
    pub environment_spring: f64,
}

impl Energy {
    pub fn total(&self) -> f64 {
        self.kinetic + self.foundation_spring + self.environment_spring
    }
}

/// The right-hand side: parameters plus the external force held over a step.
struct Dynamics<'a> {
    p: &'a Params,
    disturbance: f64,
}

impl Dynamics<'_> {
    fn ports(&self, t: f64, x: &[f64]) -> Ports {
        let p = self.p;
        let (z_b, v_b, z_t, v_t) = (x[ix::Z_B], x[ix::V_B], x[ix::Z_T], x[ix::V_T]);
        let z_r = p.reference_position(t);
        let v_r = p.reference_velocity(t);
        let u = p.impedance_stiffness * (z_r - (z_t - z_b)) + p.impedance_damping * (v_r - (v_t - v_b));
        let e_env = p.environment_force(z_t, v_t);
        Ports {
            reference_position: z_r,
            reference_velocity: v_r,
            actuator_force: u,
            environment_force: e_env,
            in_contact: z_t > p.wall_position,
            actuator_power: u * (v_t - v_b),
            foundation_spring_power: p.foundation_stiffness * z_b * v_b,
            foundation_damper_power: p.foundation_damping * v_b * v_b,
            environment_power: e_env * v_t,
            disturbance_power: self.disturbance * v_b,
        }
    }
}

impl OdeSystem for Dynamics<'_> {
    fn dim(&self) -> usize {
        ix::N
    }
    fn rhs(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<(), RhsError> {
        let p = self.p;
        let f = self.ports(t, x);
        let (z_b, v_b, z_t, v_t) = (x[ix::Z_B], x[ix::V_B], x[ix::Z_T], x[ix::V_T]);
        dx[ix::Z_B] = v_b;
        dx[ix::V_B] = (-p.foundation_stiffness * z_b - p.foundation_damping * v_b - f.actuator_force + self.disturbance)
            / p.base_total_mass();
        dx[ix::Z_T] = v_t;
        dx[ix::V_T] = (f.actuator_force - f.environment_force) / p.link_mass;
        dx[ix::W_ACT] = f.actuator_power;
        dx[ix::W_DIST] = f.disturbance_power;
        dx[ix::W_RP] = f.foundation_damper_power;
        // Environment damping dissipates whatever the wall force does beyond its spring.
        let spring = if z_t > p.wall_position { p.wall_stiffness * (z_t - p.wall_position) } else { 0.0 };
        dx[ix::W_RE] = (f.environment_force - spring) * v_t;
        Ok(())
    }
}

/// Integrator settings for [`PassiveFoundation::advance`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solver {
    pub rtol: f64,
    pub atol: f64,
    /// Largest internal step (s).
    pub h_max: f64,
}

impl Default for Solver {
    fn default() -> Self {
        Solver { rtol: 1e-9, atol: 1e-12, h_max: 1e-3 }
    }
}

/// The simulated system: parameters, state, and the integrator with its warm start.
#[derive(Clone, Debug)]
pub struct PassiveFoundation {
    pub params: Params,
    pub x: [f64; ix::N],
    /// The external force on the base (an input, held constant over a step).
    pub disturbance: f64,
    integrator: Dopri5,
    /// Energy stored at t = start, for the balance residual.
    initial_energy: f64,
}

impl PassiveFoundation {
    pub fn new(params: Params, solver: Solver) -> Result<Self, String> {
        params.validate()?;
        if !(solver.rtol > 0.0 && solver.atol > 0.0 && solver.h_max > 0.0) {
            return Err("solver tolerances and h_max must be positive".into());
        }
        let mut x = [0.0; ix::N];
        x[ix::Z_B] = params.z_b0;
        x[ix::V_B] = params.v_b0;
        x[ix::Z_T] = params.z_b0 + params.l0;
        x[ix::V_T] = params.v_b0;
        let tol = Tolerances { rtol: solver.rtol, atol: solver.atol, h_max: solver.h_max, ..Tolerances::default() };
        let mut sys = PassiveFoundation { params, x, disturbance: 0.0, integrator: Dopri5::new(ix::N, tol), initial_energy: 0.0 };
        sys.initial_energy = sys.energy().total();
        Ok(sys)
    }

    /// Port flows at time `t` for the current state.
    pub fn ports(&self, t: f64) -> Ports {
        self.ports_with_disturbance(t, self.disturbance)
    }

    /// Port flows at time `t` for the current state with external force `disturbance` on
    /// the base (the state does not depend on it; only the disturbance port does).
    pub fn ports_with_disturbance(&self, t: f64, disturbance: f64) -> Ports {
        Dynamics { p: &self.params, disturbance }.ports(t, &self.x)
    }

    pub fn energy(&self) -> Energy {
        let p = &self.params;
        let (z_b, v_b, z_t, v_t) = (self.x[ix::Z_B], self.x[ix::V_B], self.x[ix::Z_T], self.x[ix::V_T]);
        let pen = (z_t - p.wall_position).max(0.0);
        Energy {
            kinetic: 0.5 * p.base_total_mass() * v_b * v_b + 0.5 * p.link_mass * v_t * v_t,
            foundation_spring: 0.5 * p.foundation_stiffness * z_b * z_b,
            environment_spring: 0.5 * p.wall_stiffness * pen * pen,
        }
    }

    /// `E(t) - E(0) - (W_act + W_dist - W_Rp - W_Re)`: zero up to integration error.
    pub fn energy_residual(&self) -> f64 {
        let w = &self.x;
        self.energy().total() - self.initial_energy - (w[ix::W_ACT] + w[ix::W_DIST] - w[ix::W_RP] - w[ix::W_RE])
    }

    /// Integrate from `t` to `t + h`. On error the state is left as it was.
    pub fn advance(&mut self, t: f64, h: f64) -> Result<(), OdeError> {
        let mut x = self.x;
        let warm = self.integrator.warm_start();
        let mut sys = Dynamics { p: &self.params, disturbance: self.disturbance };
        match self.integrator.integrate(&mut sys, t, t + h, &mut x) {
            Ok(_) => {
                self.x = x;
                Ok(())
            }
            Err(e) => {
                self.integrator.set_warm_start(warm);
                Err(e)
            }
        }
    }

    /// Mutable state as plain data: the state vector, the integrator warm start, `E(0)`.
    pub fn state_vector(&self) -> Vec<f64> {
        let mut v = self.x.to_vec();
        v.extend_from_slice(&self.integrator.warm_start().to_array());
        v.push(self.initial_energy);
        v
    }

    /// Inverse of [`Self::state_vector`].
    pub fn set_state_vector(&mut self, v: &[f64]) -> Result<(), String> {
        if v.len() != ix::N + 3 {
            return Err(format!("state has {} values, expected {}", v.len(), ix::N + 3));
        }
        self.x.copy_from_slice(&v[..ix::N]);
        self.integrator.set_warm_start(hydroarm_ode::WarmStart::from_array([v[ix::N], v[ix::N + 1]]));
        self.initial_energy = v[ix::N + 2];
        Ok(())
    }

    /// Steady contact force for a reference held at `z_r` beyond the wall: the wall, the
    /// impedance and the foundation act as springs in series,
    /// `F = (z_r - Z_w) / (1/K_e + 1/K_d + 1/K_p)` (with `z_b0 = 0` rest position).
    pub fn static_contact_force(p: &Params, z_r: f64) -> f64 {
        (z_r - p.wall_position) / (1.0 / p.wall_stiffness + 1.0 / p.impedance_stiffness + 1.0 / p.foundation_stiffness)
    }
}
