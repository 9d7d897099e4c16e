//! `LinkHydrodynamics.fmu`: the Morison strip drag and skin friction of the plant's links
//! ([`hydroarm_plant::StripDrag`], the law `DualArmDynamics` integrates itself) computed
//! from `DualArmDynamics`' link kinematics outputs, returned as the wrenches its link wrench
//! inputs take. It is the worked example of an external hydrodynamics unit: a user's own
//! tool (CFD, potential flow, a lab's drag model) takes its place with the same variables.
//!
//! # Variables (named like the plant's, so that a master couples them by name)
//! * inputs per arm `A` in `arm_left`, `arm_right` and link `i` in `1..=LINKS`: the plant's
//!   outputs `A.link[i].y`, `.z`, `.phi`, `.v_y`, `.v_z`, `.omega` (mid-length point, world
//!   frame); the uniform current `water.current.v_y`, `.v_z` (the plant's input of that name:
//!   give both units the same value);
//! * outputs: the plant's inputs `A.link[i].wrench.F_y`, `.F_z`, `.M_x` (at mid-length,
//!   `M_x` about world +X);
//! * parameters: the links' `A.link[i].L`, `.D`, `.C_d`, `.C_f`, `water.rho`, `g`,
//!   `water.quadrature_points`, the family switches `water.drag.enabled`,
//!   `water.skin_friction.enabled`, and the plant's water field `gust.*`, `wave.*` (same
//!   names, meanings and defaults as `DualArmDynamics`'; here fixed, not tunable).
//!
//! # Sampling
//! Like the controller, the unit samples its inputs at the start of each step: `fmi2DoStep`
//! over `[t_k, t_k + h]` computes the wrenches from the inputs and the water at `t_k` and
//! holds them as outputs until the next step (latched at `fmi2ExitInitializationMode` before
//! the first). No output depends directly on an input. Stepped before the plant
//! (Gauss-Seidel), the plant then integrates `[t_k, t_k + h]` with the drag of its state at
//! `t_k`: an explicit coupling, first order in `h` (README "Coupling your own hydrodynamics").
#![allow(non_snake_case)]

use hydroarm_fmi2_export::schema::DefaultExperiment;
use hydroarm_fmi2_export::snapshot::{StateError, StateReader, StateWriter};
use hydroarm_fmi2_export::params::{Bound, Group, Ix, Param};
use hydroarm_fmi2_export::variables::Real;
use hydroarm_fmi2_export::{Experiment, FmuModel, InitialDependencies, Interface, StepFailure, TableBuilder, ValueStore};
use hydroarm_plant::water::{WaterField, WaterLine};
use hydroarm_plant::{AiryWave, ExternalWrench, Gust, LinkKinematics, LinkParams, PlantParams, StripDrag, MIN_GUST_RAMP};
use std::sync::OnceLock;

type V2 = nalgebra::Vector2<f64>;

/// Links per arm, as `DualArmDynamics`' `LINKS` (FMI 2.0 has no structural parameters).
///
/// cbindgen:ignore
pub const LINKS: usize = 2;
/// Arms, as `DualArmDynamics`' `ARMS`.
///
/// cbindgen:ignore
pub const ARMS: usize = 2;
/// Name prefixes of the arms, in the plant's arm order.
pub const ARM_NAMES: [&str; ARMS] = ["arm_left", "arm_right"];
const SIDE: [&str; ARMS] = ["left", "right"];

/// Handles of one link's inputs and outputs.
pub struct LinkVars {
    /// y, z, phi, v_y, v_z, omega.
    kin: [Real; 6],
    /// F_y, F_z, M_x.
    wrench: [Real; 3],
}

/// Handles of every variable.
pub struct Vars {
    links: Vec<[LinkVars; LINKS]>,
    /// Every parameter, from [`link_rows`] and [`water_rows`].
    params: Bound<PlantParams>,
    current: [Real; 2],
}

type Row = Param<PlantParams>;

/// What `{key}` stands for in the rows' names and descriptions: arm `{arm}` (`{side}`),
/// link `{i}`.
fn subst(key: &str, [a, k]: Ix) -> Option<String> {
    Some(match key {
        "arm" => ARM_NAMES[a].to_string(),
        "side" => SIDE[a].to_string(),
        "i" => (k + 1).to_string(),
        _ => return None,
    })
}

/// The parameters of one link (declared before its kinematics inputs).
fn link_rows() -> Group<PlantParams> {
    Group::once(vec![
        Row::real("{arm}.link[{i}].L", "m", "Length of link {i} of the {side} arm", |p, [a, k]| &mut p.arms[a].links[k].length),
        Row::real("{arm}.link[{i}].D", "m", "Diameter of link {i} of the {side} arm (circular cylinder)", |p, [a, k]| &mut p.arms[a].links[k].diameter),
        Row::real("{arm}.link[{i}].C_d", "1", "Normal drag coefficient of link {i} of the {side} arm (Morison, incl. finite-length factor)", |p, [a, k]| &mut p.arms[a].links[k].c_d).min(0.0),
        Row::real("{arm}.link[{i}].C_f", "1", "Tangential skin-friction coefficient of link {i} of the {side} arm, on the wetted perimeter pi D", |p, [a, k]| &mut p.arms[a].links[k].c_f).min(0.0),
    ])
}

/// The water: density, gravity, quadrature, family switches, the plant's wave and gust
/// (same names, meanings and defaults as `DualArmDynamics`'; here fixed, not tunable).
fn water_rows() -> Group<PlantParams> {
    Group::once(vec![
        Row::real("water.rho", "kg/m3", "Water density (sea water)", |p, _| &mut p.fluid.rho),
        Row::real("g", "m/s2", "Gravitational acceleration (for the wave dispersion relation)", |p, _| &mut p.fluid.g),
        Row::integer(
            "water.quadrature_points",
            0,
            64,
            "drag strip integral with waves: 0 = closed form of the law linearised about each link's mid-length (water velocity linear along the link), 1..=64 = Gauss-Legendre points per link (in a uniform current and gust the integral is exact, in closed form)",
            |p, _| p.fluid.quadrature_points as i32,
            |p, _, n| {
                p.fluid.quadrature_points = usize::try_from(n).unwrap_or(0);
                Ok(())
            },
        ),
        Row::boolean("water.drag.enabled", "Morison normal drag 1/2 rho C_d D |v_rn| v_rn, relative to the water", |p, _| &mut p.families.drag),
        Row::boolean("water.skin_friction.enabled", "Tangential skin friction 1/2 rho C_f pi D |v_rt| v_rt, relative to the water", |p, _| &mut p.families.skin_friction),
        Row::real("wave.height", "m", "Airy wave height H, crest to trough (0 = no waves)", |p, _| &mut p.wave.height),
        Row::real("wave.period", "s", "Airy wave period T", |p, _| &mut p.wave.period),
        Row::real("wave.direction", "1", "Wave propagation direction: +1 towards +Y, -1 towards -Y (sign only)", |p, _| &mut p.wave.direction),
        Row::real("wave.depth", "m", "Mean water depth for the dispersion relation (0 = deep water)", |p, _| &mut p.wave.depth),
        Row::real("wave.surface_z", "m", "Z of the mean free surface in the world frame", |p, _| &mut p.wave.surface_z),
        Row::real("wave.phase", "rad", "Phase offset of the wave", |p, _| &mut p.wave.phase),
        Row::real("gust.onset", "s", "Current gust onset time (from the experiment start)", |p, _| &mut p.gust.onset),
        Row::real("gust.duration", "s", "Current gust duration, onset to the end of the down-ramp", |p, _| &mut p.gust.duration),
        Row::real("gust.speed", "m/s", "Current gust peak speed (0 = no gust)", |p, _| &mut p.gust.speed),
        Row::real("gust.direction", "rad", "Current gust direction in the Y-Z plane, from +Y towards +Z", |p, _| &mut p.gust.direction),
        Row::real("gust.ramp", "s", "Raised-cosine ramp time of the gust, at least 1 ms (clamped to half the duration)", |p, _| &mut p.gust.ramp).min(MIN_GUST_RAMP),
    ])
}

fn build() -> (Interface, Vars) {
    let d = PlantParams::with_links(LINKS);
    let mut t = TableBuilder::new();
    let mut params = Bound::default();
    let rows = link_rows();
    let mut links = Vec::new();
    for (a, arm_name) in ARM_NAMES.iter().enumerate() {
        let side = SIDE[a];
        let arm: [LinkVars; LINKS] = std::array::from_fn(|k| {
            rows.declare_at(&mut t, &mut d.clone(), &subst, &mut params, [a, k]);
            let p = format!("{arm_name}.link[{}]", k + 1);
            let which = format!("link {} of the {side} arm", k + 1);
            let at = format!("{which} at mid-length (DualArmDynamics output of the same name)");
            let kin = [
                t.input(&format!("{p}.y"), 0.0, "m", &format!("Position Y (world) of {at}")).1,
                t.input(&format!("{p}.z"), 0.0, "m", &format!("Position Z (world) of {at}")).1,
                t.input(&format!("{p}.phi"), 0.0, "rad", &format!("Absolute angle phi of {which}, from +Z towards +Y: the link points along (sin phi, cos phi)")).1,
                t.input(&format!("{p}.v_y"), 0.0, "m/s", &format!("Velocity Y (world) of {at}")).1,
                t.input(&format!("{p}.v_z"), 0.0, "m/s", &format!("Velocity Z (world) of {at}")).1,
                t.input(&format!("{p}.omega"), 0.0, "rad/s", &format!("Angular rate d phi/dt of {which}")).1,
            ];
            LinkVars { kin, wrench: [Real(0); 3] }
        });
        links.push(arm);
    }
    water_rows().declare_at(&mut t, &mut d.clone(), &subst, &mut params, [0, 0]);
    let current = [
        t.input("water.current.v_y", 0.0, "m/s", "Uniform current velocity along Y (held over each step; adds to gust and waves)").1,
        t.input("water.current.v_z", 0.0, "m/s", "Uniform current velocity along Z (held over each step; adds to gust and waves)").1,
    ];
    for (a, arm_name) in ARM_NAMES.iter().enumerate() {
        let side = SIDE[a];
        for (k, lv) in links[a].iter_mut().enumerate() {
            let p = format!("{arm_name}.link[{}].wrench", k + 1);
            let which = format!("link {} of the {side} arm, at mid-length", k + 1);
            lv.wrench = [
                t.output(&format!("{p}.F_y"), "N", &format!("Drag and skin-friction force along world Y on {which}, sampled at the step start")),
                t.output(&format!("{p}.F_z"), "N", &format!("Drag and skin-friction force along world Z on {which}, sampled at the step start")),
                t.output(&format!("{p}.M_x"), "N.m", &format!("Drag and skin-friction moment about world +X on {which} (positive turns +Y towards +Z), sampled at the step start")),
            ];
        }
    }
    // The outputs are held samples: in initialization mode they depend on no input.
    t.initial_dependencies(|_| InitialDependencies::ParametersAnd(Vec::new()));
    let interface = Interface::new(
        "LinkHydrodynamics",
        "LinkHydrodynamics",
        "Morison strip drag and skin friction of the dual-arm plant's links from their kinematics, in the plant's water field (current, gust, Airy waves): the external-hydrodynamics example for DualArmDynamics",
        t.finish(),
        Vec::new(),
        DefaultExperiment { start_time: Some(0.0), stop_time: Some(5.0), tolerance: None, step_size: Some(1e-3) },
    );
    (interface, Vars { links, params, current })
}

fn table() -> &'static (Interface, Vars) {
    static TABLE: OnceLock<(Interface, Vars)> = OnceLock::new();
    TABLE.get_or_init(build)
}

fn vars() -> &'static Vars {
    &table().1
}

/// The plant's water field: uniform current + gust + Airy wave, the wave number computed once.
#[derive(Clone, Debug)]
struct WaterModel {
    current: V2,
    gust: Gust,
    wave: AiryWave,
    k: f64,
}

impl WaterField for WaterModel {
    fn velocity(&self, t: f64, p: V2) -> V2 {
        let uniform = self.current + self.gust.kinematics(t).0;
        if self.wave.height == 0.0 {
            uniform
        } else {
            uniform + self.wave.kinematics_with_k(self.k, t, p).0
        }
    }
    fn kinematics(&self, t: f64, p: V2) -> (V2, V2) {
        let (gu, ga) = self.gust.kinematics(t);
        if self.wave.height == 0.0 {
            (self.current + gu, ga)
        } else {
            let (wu, wa) = self.wave.kinematics_with_k(self.k, t, p);
            (self.current + gu + wu, ga + wa)
        }
    }
    /// Without waves the field is uniform, and the strip integrals are exact (closed form),
    /// as in the plant.
    fn uniform(&self, t: f64) -> Option<(V2, V2)> {
        if self.wave.height != 0.0 {
            return None;
        }
        let (gu, ga) = self.gust.kinematics(t);
        Some((self.current + gu, ga))
    }
    /// The plant's analytic derivatives along a link (the linearised strip law, points 0).
    fn line(&self, t: f64, p: V2, a: V2, _half: f64) -> WaterLine {
        let (gu, ga) = self.gust.kinematics(t);
        let w = self.wave.line_with_k(self.k, t, p, a);
        WaterLine { u: self.current + gu + w.u, du: ga + w.du, ..w }
    }
}

/// The FMU's model.
#[derive(Clone, Debug)]
pub struct Model {
    links: [[LinkParams; LINKS]; ARMS],
    rho: f64,
    drag: bool,
    skin_friction: bool,
    strip: StripDrag,
    water: WaterModel,
    start_time: f64,
    /// The wrench sample held as the outputs.
    held: [[ExternalWrench; LINKS]; ARMS],
}

fn finite_nonneg(v: f64, what: &str) -> Result<f64, String> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(format!("{what} must be finite and >= 0 (got {v})"))
    }
}

fn positive(v: f64, what: &str) -> Result<f64, String> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(format!("{what} must be finite and > 0 (got {v})"))
    }
}

impl Model {
    fn from_values(v: &ValueStore) -> Result<Self, String> {
        let mut p = PlantParams::with_links(LINKS);
        vars().params.apply(v, &mut p)?;
        let mut links = [[LinkParams::default(); LINKS]; ARMS];
        for (a, arm) in links.iter_mut().enumerate() {
            for (k, l) in arm.iter_mut().enumerate() {
                let name = format!("{}.link[{}]", ARM_NAMES[a], k + 1);
                let given = &p.arms[a].links[k];
                l.length = positive(given.length, &format!("{name}.L"))?;
                l.diameter = positive(given.diameter, &format!("{name}.D"))?;
                l.c_d = finite_nonneg(given.c_d, &format!("{name}.C_d"))?;
                l.c_f = finite_nonneg(given.c_f, &format!("{name}.C_f"))?;
            }
        }
        let rho = positive(p.fluid.rho, "water.rho")?;
        let g = p.fluid.g;
        if !g.is_finite() {
            return Err(format!("g must be finite (got {g})"));
        }
        let AiryWave { height, period, direction, depth, surface_z, phase, .. } = p.wave;
        let wave = AiryWave { height, period, direction, depth: if depth == 0.0 { f64::INFINITY } else { depth }, surface_z, phase, g };
        if !(surface_z.is_finite() && phase.is_finite() && direction.is_finite()) {
            return Err("wave.surface_z, wave.phase and wave.direction must be finite".into());
        }
        if height != 0.0 {
            positive(height, "wave.height")?;
            positive(period, "wave.period")?;
            if !(wave.depth > 0.0) {
                return Err("wave.depth must be > 0 (0 = deep water)".into());
            }
        }
        let gust = p.gust;
        gust.validate().map_err(|e| format!("gust.*: {e}"))?;
        let points = p.fluid.quadrature_points;
        if !(0..=64).contains(&points) {
            return Err(format!("water.quadrature_points must be in 0..=64 (0: the law linearised about each link's mid-length; got {points})"));
        }
        let k = if height != 0.0 { wave.wave_number() } else { 0.0 };
        Ok(Model {
            links,
            rho,
            drag: p.families.drag,
            skin_friction: p.families.skin_friction,
            strip: StripDrag::new(points),
            water: WaterModel { current: V2::zeros(), gust, wave, k },
            start_time: 0.0,
            held: [[ExternalWrench::default(); LINKS]; ARMS],
        })
    }

    /// The wrenches of the inputs in `v` at model time `t` (from the experiment start) into
    /// `self.held`.
    fn sample(&mut self, t: f64, v: &ValueStore) {
        let h = vars();
        self.water.current = V2::new(v.real(h.current[0]), v.real(h.current[1]));
        for (a, arm) in h.links.iter().enumerate() {
            for (k, lv) in arm.iter().enumerate() {
                let [y, z, phi, vy, vz, omega] = lv.kin.map(|x| v.real(x));
                let kin = LinkKinematics { position: V2::new(y, z), phi, velocity: V2::new(vy, vz), omega };
                self.held[a][k] = self.strip.link_wrench(&self.links[a][k], self.rho, &kin, t, &self.water, self.drag, self.skin_friction);
            }
        }
    }

    /// The held wrenches, per arm and link.
    pub fn wrenches(&self) -> &[[ExternalWrench; LINKS]; ARMS] {
        &self.held
    }
}

impl FmuModel for Model {
    fn interface() -> &'static Interface {
        &table().0
    }

    fn initialize(values: &ValueStore, experiment: &Experiment) -> Result<Self, String> {
        let mut m = Model::from_values(values)?;
        m.start_time = experiment.start_time;
        Ok(m)
    }

    fn compute_outputs(&self, _time: f64, v: &mut ValueStore) {
        let h = vars();
        for (arm, held) in h.links.iter().zip(&self.held) {
            for (lv, w) in arm.iter().zip(held) {
                v.set_real(lv.wrench[0], w.fy);
                v.set_real(lv.wrench[1], w.fz);
                v.set_real(lv.wrench[2], w.mx);
            }
        }
    }

    fn exit_initialization(&mut self, time: f64, values: &ValueStore) {
        self.sample(time - self.start_time, values);
    }

    fn do_step(&mut self, time: f64, _step: f64, values: &ValueStore) -> Result<(), StepFailure> {
        // Cannot fail: the inputs are finite (checked by the export layer) and so is the law.
        self.sample(time - self.start_time, values);
        Ok(())
    }

    fn parameters_changed(&mut self, _values: &ValueStore) -> Result<(), String> {
        // No tunable parameters.
        Ok(())
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.f64(self.start_time);
        for arm in &self.held {
            for x in arm {
                w.f64(x.fy);
                w.f64(x.fz);
                w.f64(x.mx);
            }
        }
    }

    fn load_state(values: &ValueStore, experiment: &Experiment, r: &mut StateReader) -> Result<Self, StateError> {
        let mut m = Model::initialize(values, experiment).map_err(StateError)?;
        m.start_time = r.f64()?;
        for arm in m.held.iter_mut() {
            for x in arm.iter_mut() {
                *x = ExternalWrench { fy: r.f64()?, fz: r.f64()?, mx: r.f64()? };
                if !(x.fy.is_finite() && x.fz.is_finite() && x.mx.is_finite()) {
                    return Err(StateError("non-finite wrench in the state".into()));
                }
            }
        }
        Ok(m)
    }
}

hydroarm_fmi2_export::export_fmu!(Model, "LinkHydrodynamics");
