//! `PassiveFoundation.fmu`: the one-DOF manipulator on a passive foundation
//! ([`hydroarm_passive_foundation`]) behind the FMI 2.0 export layer.
#![allow(non_snake_case)]

use hydroarm_fmi2_export::schema::DefaultExperiment;
use hydroarm_fmi2_export::snapshot::{StateError, StateReader, StateWriter};
use hydroarm_fmi2_export::params::{Bound, Group, Param};
use hydroarm_fmi2_export::variables::{Boolean, Real};
use hydroarm_fmi2_export::{Dependencies, Experiment, InitialDependencies, FmuModel, Interface, StepFailure, TableBuilder, ValueStore};
use hydroarm_passive_foundation::{Params, PassiveFoundation, Solver};
use std::sync::OnceLock;

/// What the parameters describe: the physics and the integrator.
#[derive(Clone, Debug, Default)]
pub struct Setup {
    pub params: Params,
    pub solver: Solver,
}

type Row = Param<Setup>;

/// Every parameter, one row each, in the order of their value references.
fn parameter_rows() -> Group<Setup> {
    Group::once(vec![
        Row::real("base.M_b", "kg", "Base mass M_b (Fig. 2)", |s, _| &mut s.params.base_mass),
        Row::real("foundation.M_p", "kg", "Passive foundation mass M_p (Fig. 3)", |s, _| &mut s.params.foundation_mass),
        Row::real("foundation.K_p", "N/m", "Passive foundation stiffness K_p", |s, _| &mut s.params.foundation_stiffness),
        Row::real("foundation.R_p", "N.s/m", "Passive foundation damping R_p", |s, _| &mut s.params.foundation_damping),
        Row::real("link.m_p", "kg", "Lumped link mass m_p", |s, _| &mut s.params.link_mass),
        Row::real("impedance.K_d", "N/m", "Impedance stiffness between reference and link", |s, _| &mut s.params.impedance_stiffness).tunable(),
        Row::real("impedance.B_d", "N.s/m", "Impedance damping between reference and link", |s, _| &mut s.params.impedance_damping).tunable(),
        Row::real("reference.a", "m", "Amplitude a of the half-rectified sinusoidal velocity, Eq. (20)", |s, _| &mut s.params.amplitude),
        Row::real("reference.omega", "rad/s", "Angular frequency of Eq. (20) (the paper's pi/2)", |s, _| &mut s.params.omega),
        Row::real("environment.Z_w", "m", "Environment boundary position Z_w, Eq. (21)", |s, _| &mut s.params.wall_position),
        Row::real("environment.K_e", "N/m", "Environment stiffness K_e, Eq. (21)", |s, _| &mut s.params.wall_stiffness),
        Row::real("environment.R_e", "N.s/m", "Environment damping (only while in contact, never pulls)", |s, _| &mut s.params.wall_damping),
        Row::real("base.z_start", "m", "Initial base displacement from the foundation's rest position", |s, _| &mut s.params.z_b0),
        Row::real("base.v_start", "m/s", "Initial base velocity", |s, _| &mut s.params.v_b0),
        Row::real("link.l_start", "m", "Initial actuator extension (also the reference's start)", |s, _| &mut s.params.l0),
        Row::real("solver.rtol", "1", "Relative tolerance of the internal Dormand-Prince 5(4) integrator", |s, _| &mut s.solver.rtol),
        Row::real("solver.atol", "1", "Absolute tolerance of the internal integrator", |s, _| &mut s.solver.atol),
        Row::real("solver.h_max", "s", "Largest internal integration step", |s, _| &mut s.solver.h_max),
    ])
}

/// Handles of the inputs and outputs, in the order of `modelDescription.xml`.
pub struct Vars {
    /// Every parameter, from [`parameter_rows`].
    params: Bound<Setup>,
    f_dist: Real,
    z_b: Real,
    v_b: Real,
    q_tip: Real,
    v_tip: Real,
    l: Real,
    z_ref: Real,
    v_ref: Real,
    u: Real,
    e_env: Real,
    contact: Boolean,
    p_act: Real,
    p_kp: Real,
    p_rp: Real,
    p_env: Real,
    p_dist: Real,
    e_kin: Real,
    e_kp: Real,
    e_ke: Real,
    w_act: Real,
    w_dist: Real,
    w_rp: Real,
    w_re: Real,
    residual: Real,
}

fn build() -> (Interface, Vars) {
    let d = Params::default();
    let s = Solver::default();
    let mut t = TableBuilder::new();
    let mut params = Bound::default();
    parameter_rows().declare_at(&mut t, &mut Setup { params: d, solver: s }, &|_, _| None, &mut params, [0, 0]);
    let (f_dist_id, f_dist) = t.input("base.F_dist", 0.0, "N", "External force on the base along z (held over each step)");
    let z_b = t.output("base.z", "m", "Base position z_b");
    let v_b = t.output("base.v", "m/s", "Base velocity");
    let q_tip = t.output("tip.Q_tip", "m", "Tip position Q_tip");
    let v_tip = t.output("tip.v", "m/s", "Tip velocity");
    let l = t.output("link.l", "m", "Actuator extension l = Q_tip - z_b, as the controller measures it");
    let z_ref = t.output("reference.z", "m", "Reference extension (integral of Eq. 20)");
    let v_ref = t.output("reference.v", "m/s", "Reference velocity F_vref of Eq. (20)");
    let u = t.output("actuator.F", "N", "Impedance actuator force on the link");
    let e_env = t.output("environment.e_env", "N", "Environment effort e_env of Eq. (21)");
    let contact = t.boolean_output("environment.contact", "True while the tip is beyond Z_w");
    let p_act = t.output("power.actuator", "W", "Power delivered by the actuator port");
    let p_kp = t.output("power.foundation_spring", "W", "Power into the foundation spring K_p");
    let p_rp = t.output("power.foundation_damper", "W", "Power dissipated by the foundation damper R_p");
    let p_env = t.output("power.environment", "W", "Power into the environment port");
    let feedthrough = Dependencies { inputs: vec![f_dist_id], initial: InitialDependencies::ParametersAnd(vec![f_dist_id]) };
    let p_dist = t.output_with("power.disturbance", "W", "Power delivered by the external force base.F_dist", feedthrough);
    let e_kin = t.output("energy.kinetic", "J", "Kinetic energy of base, foundation and link");
    let e_kp = t.output("energy.foundation_spring", "J", "Energy stored in the foundation spring");
    let e_ke = t.output("energy.environment_spring", "J", "Energy stored in the environment spring");
    let w_act = t.output("work.actuator", "J", "Cumulative actuator work");
    let w_dist = t.output("work.disturbance", "J", "Cumulative work of the external force");
    let w_rp = t.output("work.foundation_damper", "J", "Cumulative energy dissipated by the foundation damper");
    let w_re = t.output("work.environment_damper", "J", "Cumulative energy dissipated by the environment damper");
    let residual = t.output("energy.balance_residual", "J", "Stored energy change minus net work (zero up to solver error)");
    // In initialization mode only power.disturbance (F_dist v_b) sees an input.
    t.initial_dependencies(|v| v.dependencies.initial.clone().into_parameters_only());
    let interface = Interface::new(
        "PassiveFoundation",
        "PassiveFoundation",
        "One-DOF impedance-controlled manipulator on a passive foundation against a stiff environment (Sec. 5.1)",
        t.finish(),
        Vec::new(),
        // The tolerance the FMU uses: its own solver.rtol (fmi2SetupExperiment's is ignored).
        DefaultExperiment { start_time: Some(0.0), stop_time: Some(5.0), tolerance: Some(s.rtol), step_size: Some(1e-3) },
    );
    let vars = Vars {
        params, f_dist, z_b, v_b, q_tip, v_tip, l, z_ref, v_ref, u, e_env, contact, p_act, p_kp, p_rp, p_env, p_dist, e_kin,
        e_kp, e_ke, w_act, w_dist, w_rp, w_re, residual,
    };
    (interface, vars)
}

fn table() -> &'static (Interface, Vars) {
    static TABLE: OnceLock<(Interface, Vars)> = OnceLock::new();
    TABLE.get_or_init(build)
}

fn vars() -> &'static Vars {
    &table().1
}

/// What the store describes.
fn setup(v: &ValueStore) -> Setup {
    let mut s = Setup::default();
    // Real parameters only: nothing to refuse.
    let _ = vars().params.apply(v, &mut s);
    s
}

fn params(v: &ValueStore) -> Params {
    setup(v).params
}

/// The FMU's model: the physics plus the time origin of the reference trajectory.
#[derive(Clone, Debug)]
pub struct Model {
    sys: PassiveFoundation,
    start_time: f64,
}

impl FmuModel for Model {
    fn interface() -> &'static Interface {
        &table().0
    }

    fn initialize(values: &ValueStore, experiment: &Experiment) -> Result<Self, String> {
        let h = vars();
        let Setup { params, solver } = setup(values);
        let mut sys = PassiveFoundation::new(params, solver)?;
        sys.disturbance = values.real(h.f_dist);
        Ok(Model { sys, start_time: experiment.start_time })
    }

    fn compute_outputs(&self, time: f64, v: &mut ValueStore) {
        use hydroarm_passive_foundation::ix;
        let h = vars();
        let sys = &self.sys;
        let x = &sys.x;
        let ports = sys.ports_with_disturbance(time - self.start_time, v.real(h.f_dist));
        let energy = sys.energy();
        v.set_real(h.z_b, x[ix::Z_B]);
        v.set_real(h.v_b, x[ix::V_B]);
        v.set_real(h.q_tip, x[ix::Z_T]);
        v.set_real(h.v_tip, x[ix::V_T]);
        v.set_real(h.l, x[ix::Z_T] - x[ix::Z_B]);
        v.set_real(h.z_ref, ports.reference_position);
        v.set_real(h.v_ref, ports.reference_velocity);
        v.set_real(h.u, ports.actuator_force);
        v.set_real(h.e_env, ports.environment_force);
        v.set_boolean(h.contact, ports.in_contact);
        v.set_real(h.p_act, ports.actuator_power);
        v.set_real(h.p_kp, ports.foundation_spring_power);
        v.set_real(h.p_rp, ports.foundation_damper_power);
        v.set_real(h.p_env, ports.environment_power);
        v.set_real(h.p_dist, ports.disturbance_power);
        v.set_real(h.e_kin, energy.kinetic);
        v.set_real(h.e_kp, energy.foundation_spring);
        v.set_real(h.e_ke, energy.environment_spring);
        v.set_real(h.w_act, x[ix::W_ACT]);
        v.set_real(h.w_dist, x[ix::W_DIST]);
        v.set_real(h.w_rp, x[ix::W_RP]);
        v.set_real(h.w_re, x[ix::W_RE]);
        v.set_real(h.residual, sys.energy_residual());
    }

    fn do_step(&mut self, time: f64, step: f64, values: &ValueStore) -> Result<(), StepFailure> {
        self.sys.disturbance = values.real(vars().f_dist);
        self.sys
            .advance(time - self.start_time, step)
            .map_err(|e| StepFailure::Discard(format!("integration failed: {e}")))
    }

    fn parameters_changed(&mut self, values: &ValueStore) -> Result<(), String> {
        let p = params(values);
        p.validate()?;
        self.sys.params = p;
        Ok(())
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.f64(self.start_time);
        w.f64s(&self.sys.state_vector());
    }

    fn load_state(values: &ValueStore, experiment: &Experiment, r: &mut StateReader) -> Result<Self, StateError> {
        let mut m = Model::initialize(values, experiment).map_err(StateError)?;
        m.start_time = r.f64()?;
        m.sys.set_state_vector(&r.f64s()?).map_err(StateError)?;
        Ok(m)
    }
}

hydroarm_fmi2_export::export_fmu!(Model, "PassiveFoundation");
