//! `DualArmDynamics.fmu`: the planar dual-arm underwater manipulator plant
//! ([`hydroarm_plant::Plant`]) behind the FMI 2.0 Co-Simulation export layer.
//!
//! # Links per arm
//! FMI 2.0 has no structural parameters, so the number of links per arm is the compile-time
//! constant [`LINKS`] (2, the Table 2 scenario). Every per-link and per-joint variable is
//! generated in a loop over `1..=LINKS`, so a variant with another number of links is the
//! one-line change of that constant (and a new `[lib] name` / modelIdentifier if both
//! variants must coexist; the GUID changes with the variable table anyway).
//!
//! Variants from this one source: `fmus/dual-arm-dynamics-3` (`DualArmDynamics3`, three
//! links per arm) and `fmus/dual-arm-dynamics-flexible` (`DualArmDynamicsFlexible`, two
//! flexible links per arm, see `flexible.rs`) include this file as a module with their
//! cargo feature `three-links` or `flexible` on; this crate never enables them.
//!
//! # Variable naming (stable: other tools depend on these names)
//! * per arm `A` in `arm_left`, `arm_right`, joint/link index `i` in `1..=LINKS` (shoulder
//!   first):
//!   * parameters `A.r`, `A.beta`, `A.q_start[i]`, `A.qd_start[i]`, link geometry and
//!     coefficients `A.link[i].L`, `.D`, `.m`, `.com`, `.cob`, `.I`, `.C_a`, `.C_d`, `.C_f`,
//!     joint friction `A.joint[i].friction.viscous`, `.coulomb`, `.coulomb_eps`;
//!   * inputs `A.tau[i]`, `A.link[i].wrench.F_y`, `.F_z`, `.M_x`;
//!   * outputs `A.q[i]`, `A.qd[i]`, `A.tip.y`, `.z`, `.v_y`, `.v_z`, `.F_n`, `.F_t`,
//!     `.contact`, `.penetration`, `.slip`, `A.sensor.F_n`, `.F_t`, and for external
//!     hydrodynamics the link kinematics at the mid-length point where the wrench acts,
//!     `A.link[i].y`, `.z`, `.phi`, `.v_y`, `.v_z`, `.omega`, with the water velocity there,
//!     `A.link[i].water.v_y`, `.water.v_z` (appended to the table: the older value references
//!     are unchanged).
//! * water/environment: `g`, `water.*` (the master switch `water.enabled` and one switch per
//!   link force family, `water.buoyancy.enabled`, `water.added_mass.enabled`,
//!   `water.froude_krylov.enabled`, `water.drag.enabled`, `water.skin_friction.enabled`), `wave.*`, `gust.*`, `surface.*`, `contact.*`,
//!   `sensor.*`; inputs `water.current.v_y`, `water.current.v_z`.
//! * base: `base.mode` (Integer: 1 = fixed, 2 = passive_foundation, 3 = floating),
//!   `base.y_start`, `base.z_start`, `base.psi_start`, `base.foundation.*`,
//!   `base.floating.*`; outputs `base.y`, `base.z`, `base.psi`, `base.v_y`, `base.v_z`,
//!   `base.omega`.
//! * energy account: `energy.*`, `work.*` (one per plant work term), `energy.balance_residual`.
//! * integrator: `solver.rtol`, `solver.atol`, `solver.h_max`, `solver.h_min`, `solver.max_steps`.
//!
//! Parameters whose plant value may be infinite or absent use 0 for that case, because FMI
//! values must be finite: `sensor.bandwidth = 0` is an ideal (unfiltered) sensor,
//! `wave.depth = 0` deep water, `base.floating.volume = 0` a neutrally trimmed vehicle.
//!
//! The gust parameters are tunable: a change blends the water velocity from its present
//! value to the new gust over the new `gust.ramp` (at least 1 ms), so it is never a step of
//! the flow; everything else is fixed at initialization. No output depends directly on an input: all
//! outputs are functions of the state at the communication point.
#![allow(non_snake_case)]

use hydroarm_fmi2_export::schema::DefaultExperiment;
use hydroarm_fmi2_export::snapshot::{StateError, StateReader, StateWriter};
use hydroarm_fmi2_export::params::{Bound, Group, Ix, Param, Section};
use hydroarm_fmi2_export::schema::Causality;
use hydroarm_fmi2_export::variables::{BaseType, Boolean, Real};
use hydroarm_fmi2_export::{Experiment, FmuModel, InitialDependencies, Interface, StepFailure, TableBuilder, ValueStore};
use hydroarm_plant::{BaseMode, Gust, GustChange, GustSchedule, Plant, PlantOutputs, PlantParams, PlantSnapshot, Work, MIN_GUST_RAMP, NWORK};
use std::sync::OnceLock;

// The two variant switches select different models under different identifiers; a build
// with both would be neither (cargo unifies features, so `--all-features` would make one).
#[cfg(all(feature = "three-links", feature = "flexible"))]
compile_error!("the cargo features `three-links` and `flexible` of the DualArmDynamics source select two different FMUs (DualArmDynamics3, DualArmDynamicsFlexible): enable at most one");

/// Links (= joints) per arm, fixed at compile time (FMI 2.0 has no structural parameters).
///
/// cbindgen:ignore
#[cfg(not(feature = "three-links"))]
pub const LINKS: usize = 2;
/// Links (= joints) per arm of the `DualArmDynamics3` variant.
///
/// cbindgen:ignore
#[cfg(feature = "three-links")]
pub const LINKS: usize = 3;
/// Model identifier (= `[lib] name` of the crate that builds it).
#[cfg(not(any(feature = "three-links", feature = "flexible")))]
pub const MODEL_IDENTIFIER: &str = "DualArmDynamics";
#[cfg(feature = "three-links")]
pub const MODEL_IDENTIFIER: &str = "DualArmDynamics3";
#[cfg(feature = "flexible")]
pub const MODEL_IDENTIFIER: &str = "DualArmDynamicsFlexible";
#[cfg(feature = "flexible")]
#[path = "flexible.rs"]
mod flexible;
#[cfg(not(any(feature = "three-links", feature = "flexible")))]
const DESCRIPTION: &str = "Planar dual-arm underwater manipulator (two links per arm): added mass, drag relative to the water, buoyancy, currents, waves, gust, moving tilted contact surface, fixed / passive-foundation / floating base";
#[cfg(feature = "three-links")]
const DESCRIPTION: &str = "Planar dual-arm underwater manipulator (three links per arm): added mass, drag relative to the water, buoyancy, currents, waves, gust, moving tilted contact surface, fixed / passive-foundation / floating base";
#[cfg(feature = "flexible")]
const DESCRIPTION: &str = "Planar dual-arm underwater manipulator with two flexible links per arm (Euler-Bernoulli beams, rigid finite elements with passive segment springs and dampers): added mass, drag relative to the water, buoyancy, currents, waves, gust, moving tilted contact surface, fixed / passive-foundation / floating base";
/// Number of arms of the plant (left, right).
///
/// cbindgen:ignore
pub const ARMS: usize = 2;
/// Name prefixes of the arms, in the plant's arm order.
pub const ARM_NAMES: [&str; ARMS] = ["arm_left", "arm_right"];
/// Values of the Integer parameter `base.mode` (the C header has them as
/// `DualArmDynamics_ITEM_base_mode_*`).
///
/// cbindgen:ignore
pub const BASE_FIXED: i32 = 1;
/// cbindgen:ignore
pub const BASE_PASSIVE_FOUNDATION: i32 = 2;
/// cbindgen:ignore
pub const BASE_FLOATING: i32 = 3;

/// Output names of the cumulative works, indexed like [`hydroarm_plant::Work`].
const WORK_NAMES: [(&str, &str); NWORK] = [
    ("work.actuators", "Cumulative work of the joint actuator torques"),
    ("work.joint_friction", "Cumulative work of the joint viscous and Coulomb friction (<= 0)"),
    ("work.drag", "Cumulative work of the Morison normal drag and tangential skin friction on the links, relative to the water"),
    ("work.froude_krylov", "Cumulative work of the moving water's inertia: Froude-Krylov and flow-acceleration added-mass forces on the links, and the added-mass terms of the velocity relative to the water (links and floating base)"),
    ("work.contact_damping", "Cumulative work of the Hunt-Crossley contact damping (<= 0)"),
    ("work.contact_friction", "Cumulative work of the contact friction against the slip (<= 0)"),
    ("work.surface", "Cumulative work of the moving surface (contact forces times the surface velocity)"),
    ("work.external", "Cumulative work of the external link wrench inputs"),
    ("work.foundation_damping", "Cumulative work of the passive-foundation dampers (<= 0)"),
    ("work.base_hydro", "Cumulative work of the floating base's hydrodynamic drag and Froude-Krylov forces"),
];

/// Handles of the variables the model reads or writes one by one (the Real inputs and
/// outputs are copied as runs of slots).
pub struct Vars {
    /// Per arm, `A.tip.contact`.
    contact: Vec<Boolean>,
    /// Every parameter, from [`parameter_table`] and [`family_table`] (and the flexible
    /// variant's beams).
    params: Bound<PlantParams>,
    #[cfg(feature = "flexible")]
    flex: flexible::FlexVars,
    /// The Real slots of [`Inputs`] in their flat order, as runs of consecutive slots.
    input_runs: Vec<SlotRun>,
    /// The Real slots of [`Outputs`] in their flat order, as runs of consecutive slots.
    output_runs: Vec<SlotRun>,
}

/// The Real inputs in one array: per arm the torques, then the link wrenches (F_y, F_z,
/// M_x per link); then the current (v_y, v_z).
const NIN: usize = ARMS * 4 * LINKS + 2;
type Inputs = [f64; NIN];
/// The Real outputs of [`gather_outputs`] in one array.
const NOUT: usize = ARMS * (2 * LINKS + 10) + 6 + 6 + NWORK + 2 + ARMS * 8 * LINKS;
type Outputs = [f64; NOUT];

/// `len` consecutive value-store slots from `slot` holding the flat values from `at`.
#[derive(Clone, Copy, Debug)]
struct SlotRun {
    slot: usize,
    at: usize,
    len: usize,
}

/// The runs of consecutive slots in `slots` (listed in flat order).
fn slot_runs(slots: &[Real]) -> Vec<SlotRun> {
    let mut runs: Vec<SlotRun> = Vec::new();
    for (at, r) in slots.iter().enumerate() {
        match runs.last_mut() {
            Some(run) if run.slot + run.len == r.0 => run.len += 1,
            _ => runs.push(SlotRun { slot: r.0, at, len: 1 }),
        }
    }
    runs
}

const SIDE: [&str; ARMS] = ["left", "right"];
const AXES: [&str; 3] = ["y", "z", "psi"];

/// `[min, max]` of `solver.rtol` (and `solver.stiff_rtol`): below 1e-14 the error test asks
/// for less than the rounding of the state; above 0.1 the integration has no accuracy left.
pub const RTOL_RANGE: (f64, f64) = (1e-14, 0.1);
/// `[min, max]` of `solver.atol` (mixed units of the state: rad, rad/s, m, m/s).
pub const ATOL_RANGE: (f64, f64) = (1e-15, 1.0);

type Row = Param<PlantParams>;

/// Units along the base axes y, z, psi.
const K_UNITS: &[&str] = &["N/m", "N/m", "N.m/rad"];
const R_UNITS: &[&str] = &["N.s/m", "N.s/m", "N.m.s/rad"];
const ADDED_UNITS: &[&str] = &["kg", "kg", "kg.m2"];
const QUAD_UNITS: &[&str] = &["N.s2/m2", "N.s2/m2", "N.m.s2/rad2"];

/// Items of `base.mode`.
const BASE_ITEMS: &[(i32, &str)] = &[(BASE_FIXED, "fixed"), (BASE_PASSIVE_FOUNDATION, "passive_foundation"), (BASE_FLOATING, "floating")];

/// What `{key}` stands for in the rows' names and descriptions, at index (arm or 0, link
/// or axis).
fn subst(key: &str, [o, i]: Ix) -> Option<String> {
    Some(match key {
        "arm" => ARM_NAMES[o].to_string(),
        "side" => SIDE[o].to_string(),
        "i" => (i + 1).to_string(),
        "axis" => AXES[i].to_string(),
        _ => return None,
    })
}

/// The FMU's 0 for "none" (infinite depth or bandwidth, no displaced volume).
fn zero_is_inf(x: f64) -> f64 {
    if x == 0.0 {
        f64::INFINITY
    } else {
        x
    }
}
fn inf_is_zero(x: f64) -> f64 {
    if x.is_finite() {
        x
    } else {
        0.0
    }
}

/// Every parameter of the plant but the force-family switches, one row each, in the order
/// of their value references: per arm (`{arm}`, `{side}`) its shoulder, per link `{i}` its
/// geometry, coefficients and joint friction, the start angles and rates; then the water,
/// waves, gust, surface and contact, sensor, base and integrator.
fn parameter_table() -> [Section<PlantParams>; 2] {
    let arms = Section {
        outer: ARMS,
        groups: vec![
            Group::once(vec![
                Row::real("{arm}.r", "m", "Distance of the {side} shoulder from the base centre (Eq. 11-12)", |p, [a, _]| &mut p.arms[a].r),
                Row::real("{arm}.beta", "rad", "Base angle of the {side} shoulder, measured from +Z towards +Y (Eq. 11-12)", |p, [a, _]| &mut p.arms[a].beta),
            ]),
            Group {
                count: LINKS,
                rows: vec![
                    Row::real("{arm}.link[{i}].L", "m", "Length of link {i} of the {side} arm", |p, [a, k]| &mut p.arms[a].links[k].length),
                    Row::real("{arm}.link[{i}].D", "m", "Diameter of link {i} of the {side} arm (circular cylinder)", |p, [a, k]| &mut p.arms[a].links[k].diameter),
                    Row::real("{arm}.link[{i}].m", "kg", "Mass of link {i} of the {side} arm", |p, [a, k]| &mut p.arms[a].links[k].mass),
                    Row::real("{arm}.link[{i}].com", "m", "Centre of mass of link {i} of the {side} arm, distance from its joint along the link", |p, [a, k]| &mut p.arms[a].links[k].com),
                    Row::real("{arm}.link[{i}].cob", "m", "Centre of buoyancy of link {i} of the {side} arm, distance from its joint along the link", |p, [a, k]| &mut p.arms[a].links[k].cob),
                    Row::real("{arm}.link[{i}].I", "kg.m2", "Rotational inertia of link {i} of the {side} arm about its centre of mass", |p, [a, k]| &mut p.arms[a].links[k].inertia),
                    Row::real("{arm}.link[{i}].C_a", "1", "Added-mass coefficient normal to the axis of link {i} of the {side} arm", |p, [a, k]| &mut p.arms[a].links[k].c_a).min(0.0),
                    Row::real("{arm}.link[{i}].C_d", "1", "Normal drag coefficient of link {i} of the {side} arm (Morison, incl. finite-length factor)", |p, [a, k]| &mut p.arms[a].links[k].c_d).min(0.0),
                    Row::real("{arm}.link[{i}].C_f", "1", "Tangential skin-friction coefficient of link {i} of the {side} arm, on the wetted perimeter pi D", |p, [a, k]| &mut p.arms[a].links[k].c_f).min(0.0),
                    Row::real("{arm}.joint[{i}].friction.viscous", "N.m.s/rad", "Viscous friction of joint {i} of the {side} arm", |p, [a, k]| &mut p.arms[a].links[k].joint_viscous).min(0.0),
                    Row::real("{arm}.joint[{i}].friction.coulomb", "N.m", "Coulomb friction torque of joint {i} of the {side} arm (smoothed with tanh)", |p, [a, k]| &mut p.arms[a].links[k].joint_coulomb).min(0.0),
                    Row::real(
                        "{arm}.joint[{i}].friction.coulomb_eps",
                        "rad/s",
                        "Smoothing rate of the Coulomb friction of joint {i} of the {side} arm: tanh(qd / coulomb_eps)",
                        |p, [a, k]| &mut p.arms[a].links[k].joint_coulomb_eps,
                    ),
                ],
            },
            Group {
                count: LINKS,
                rows: vec![Row::real(
                    "{arm}.q_start[{i}]",
                    "rad",
                    "Initial angle of joint {i} of the {side} arm (relative to the previous link; joint 1 relative to beta + psi)",
                    |p, [a, k]| &mut p.q0[a][k],
                )],
            },
            Group { count: LINKS, rows: vec![Row::real("{arm}.qd_start[{i}]", "rad/s", "Initial rate of joint {i} of the {side} arm", |p, [a, k]| &mut p.qd0[a][k])] },
        ],
    };
    let environment = Section::once(vec![
        Group::once(vec![
            Row::real("water.rho", "kg/m3", "Water density (sea water)", |p, _| &mut p.fluid.rho),
            Row::real("g", "m/s2", "Gravitational acceleration (acts along -Z)", |p, _| &mut p.fluid.g),
            Row::boolean("water.enabled", "Water on: added mass, buoyancy, drag and Froude-Krylov forces; off: the arms are in vacuum", |p, _| &mut p.fluid.water),
            Row::integer(
                "water.quadrature_points",
                1,
                64,
                "Gauss-Legendre points per link for the strip integral with waves (uniform water: closed form)",
                |p, _| p.fluid.quadrature_points as i32,
                |p, _, n| {
                    p.fluid.quadrature_points = n as usize;
                    Ok(())
                },
            ),
            Row::real("wave.height", "m", "Airy wave height H, crest to trough (0 = no waves)", |p, _| &mut p.wave.height).min(0.0),
            Row::real("wave.period", "s", "Airy wave period T", |p, _| &mut p.wave.period),
            Row::real("wave.direction", "1", "Wave propagation direction: +1 towards +Y, -1 towards -Y (sign only)", |p, _| &mut p.wave.direction).range(-1.0, 1.0),
            Row::real_with("wave.depth", "m", "Mean water depth for the dispersion relation (0 = deep water)", |p, _| inf_is_zero(p.wave.depth), |p, _, x| p.wave.depth = zero_is_inf(x)).min(0.0),
            Row::real("wave.surface_z", "m", "Z of the mean free surface in the world frame", |p, _| &mut p.wave.surface_z),
            Row::real("wave.phase", "rad", "Phase offset of the wave", |p, _| &mut p.wave.phase),
            Row::real("gust.onset", "s", "Current gust onset time (from the experiment start)", |p, _| &mut p.gust.onset).tunable(),
            Row::real("gust.duration", "s", "Current gust duration, onset to the end of the down-ramp", |p, _| &mut p.gust.duration).tunable().min(0.0),
            Row::real("gust.speed", "m/s", "Current gust peak speed (0 = no gust)", |p, _| &mut p.gust.speed).tunable(),
            Row::real("gust.direction", "rad", "Current gust direction in the Y-Z plane, from +Y towards +Z", |p, _| &mut p.gust.direction).tunable(),
            Row::real(
                "gust.ramp",
                "s",
                "Raised-cosine ramp time of the gust, at least 1 ms (clamped to half the duration); a change of any gust.* parameter during the run blends the water velocity over this ramp",
                |p, _| &mut p.gust.ramp,
            )
            .tunable()
            .min(MIN_GUST_RAMP),
            Row::boolean("contact.enabled", "Contact between the tips and the surface on/off", |p, _| &mut p.surface.enabled),
            Row::real("surface.tilt", "rad", "Surface tilt: tangent (cos tilt, sin tilt), normal (-sin tilt, cos tilt) into the water", |p, _| &mut p.surface.tilt),
            Row::real("surface.offset", "m", "Z where the surface crosses Y = 0 at the experiment start", |p, _| &mut p.surface.offset),
            Row::real("surface.v_n", "m/s", "Surface velocity along its normal", |p, _| &mut p.surface.velocity_normal),
            Row::real("surface.v_t", "m/s", "Surface velocity along its tangent", |p, _| &mut p.surface.velocity_tangential),
            Row::real("contact.K_e", "N/m", "Contact stiffness K_e", |p, _| &mut p.surface.stiffness).min(0.0),
            Row::real("contact.lambda", "s/m", "Hunt-Crossley damping lambda: F_n = K_e delta (1 + lambda d delta/dt)", |p, _| &mut p.surface.hc_damping).min(0.0),
            Row::real("contact.mu", "1", "Contact friction coefficient mu", |p, _| &mut p.surface.friction).min(0.0),
            Row::real("contact.v_eps", "m/s", "Friction smoothing velocity: F_t = -mu F_n tanh(v_slip / v_eps)", |p, _| &mut p.surface.friction_eps),
            Row::real_with("sensor.bandwidth", "Hz", "Force-sensor first-order low-pass cut-off (0 = ideal, no filter)", |p, _| inf_is_zero(p.sensor.bandwidth_hz), |p, _, x| p.sensor.bandwidth_hz = zero_is_inf(x)).min(0.0),
            Row::real("sensor.bias_n", "N", "Force-sensor bias of the normal reading", |p, _| &mut p.sensor.bias_n),
            Row::real("sensor.bias_t", "N", "Force-sensor bias of the tangential reading", |p, _| &mut p.sensor.bias_t),
            Row::real("sensor.noise_std", "N", "Standard deviation of the force-sensor's Gaussian white noise (per output sample)", |p, _| &mut p.sensor.noise_std).min(0.0),
            Row::integer(
                "sensor.seed",
                0,
                i32::MAX,
                "Seed of the force-sensor noise generator (SplitMix64)",
                |p, _| p.sensor.seed as i32,
                |p, _, n| {
                    p.sensor.seed = n as u64;
                    Ok(())
                },
            ),
            Row::selection(
                "base.mode",
                BASE_ITEMS,
                "Base model (fixed: clamped at its start pose; passive_foundation: on linear spring-dampers in Y, Z and rotation, paper Fig. 2; floating: free planar vehicle with rigid-body and added mass, buoyancy and quadratic drag)",
                |p, _| match p.base_mode {
                    BaseMode::Fixed => BASE_FIXED,
                    BaseMode::PassiveFoundation => BASE_PASSIVE_FOUNDATION,
                    BaseMode::Floating => BASE_FLOATING,
                },
                |p, _, m| {
                    p.base_mode = match m {
                        BASE_FIXED => BaseMode::Fixed,
                        BASE_PASSIVE_FOUNDATION => BaseMode::PassiveFoundation,
                        BASE_FLOATING => BaseMode::Floating,
                        m => return Err(format!("{m} is not a base model (1 = fixed, 2 = passive_foundation, 3 = floating)")),
                    };
                    Ok(())
                },
            ),
            Row::real("base.y_start", "m", "Initial (for a fixed base: permanent) base Y; the foundation springs rest here", |p, _| &mut p.base_pose.y),
            Row::real("base.z_start", "m", "Initial (for a fixed base: permanent) base Z; the foundation springs rest here", |p, _| &mut p.base_pose.z),
            Row::real("base.psi_start", "rad", "Initial (for a fixed base: permanent) base angle psi", |p, _| &mut p.base_pose.psi),
            Row::real("base.foundation.mass", "kg", "Passive-foundation base mass", |p, _| &mut p.foundation.mass),
            Row::real("base.foundation.inertia", "kg.m2", "Passive-foundation base rotational inertia about its centre", |p, _| &mut p.foundation.inertia),
        ]),
        Group { count: 3, rows: vec![Row::real("base.foundation.K_{axis}", "", "Passive-foundation stiffness along {axis}", |p, [_, i]| &mut p.foundation.stiffness[i]).units(K_UNITS).min(0.0)] },
        Group { count: 3, rows: vec![Row::real("base.foundation.R_{axis}", "", "Passive-foundation damping along {axis}", |p, [_, i]| &mut p.foundation.damping[i]).units(R_UNITS).min(0.0)] },
        Group::once(vec![
            Row::real("base.floating.mass", "kg", "Floating vehicle mass", |p, _| &mut p.floating.mass),
            Row::real("base.floating.inertia", "kg.m2", "Floating vehicle rotational inertia about its centre", |p, _| &mut p.floating.inertia),
        ]),
        Group { count: 3, rows: vec![Row::real("base.floating.added_{axis}", "", "Floating vehicle added mass along the vehicle axis {axis}'", |p, [_, i]| &mut p.floating.added[i]).units(ADDED_UNITS)] },
        Group::once(vec![
            Row::real_with(
                "base.floating.volume",
                "m3",
                "Floating vehicle displaced volume (0 = neutral trim of vehicle + arms)",
                |p, _| p.floating.volume.unwrap_or(0.0),
                |p, _, x| p.floating.volume = (x != 0.0).then_some(x),
            )
            .min(0.0),
            Row::real("base.floating.cob_height", "m", "Centre of buoyancy above the vehicle's centre of mass (righting moment)", |p, _| &mut p.floating.cob_height),
        ]),
        Group { count: 3, rows: vec![Row::real("base.floating.drag_linear_{axis}", "", "Floating vehicle linear drag along the vehicle axis {axis}'", |p, [_, i]| &mut p.floating.drag_linear[i]).units(R_UNITS)] },
        Group { count: 3, rows: vec![Row::real("base.floating.drag_quadratic_{axis}", "", "Floating vehicle quadratic drag along the vehicle axis {axis}'", |p, [_, i]| &mut p.floating.drag_quadratic[i]).units(QUAD_UNITS)] },
        Group::once(vec![
            Row::real("solver.rtol", "1", "Relative tolerance of the internal Dormand-Prince 5(4) integrator", |p, _| &mut p.rtol).range(RTOL_RANGE.0, RTOL_RANGE.1),
            Row::real("solver.atol", "1", "Absolute tolerance of the internal integrator (mixed units of the state)", |p, _| &mut p.atol).range(ATOL_RANGE.0, ATOL_RANGE.1),
            Row::real("solver.h_max", "s", "Largest internal integration step", |p, _| &mut p.h_max),
            Row::real("solver.h_min", "s", "Smallest internal integration step (the step is discarded below it)", |p, _| &mut p.h_min).min(0.0),
            Row::integer(
                "solver.max_steps",
                1,
                i32::MAX,
                "Largest number of internal steps per communication step",
                |p, _| p.max_steps.min(i32::MAX as u64) as i32,
                |p, _, n| {
                    p.max_steps = n as u64;
                    Ok(())
                },
            ),
        ]),
    ]);
    [arms, environment]
}

/// The link force-family switches (`water.<family>.enabled`), appended after the original
/// table (the older value references are unchanged).
fn family_table() -> Section<PlantParams> {
    Section::once(vec![Group::once(vec![
        Row::boolean("water.buoyancy.enabled", "Link buoyancy rho V g at each centre of buoyancy (paper Eq. 2, G(q)); off with water.enabled = true: an external tool supplies it through the link wrench inputs", |p, _| &mut p.families.buoyancy),
        Row::boolean("water.added_mass.enabled", "Link added mass C_a rho pi D^2/4 normal to the axis in M = M_RB + M_A (paper Eq. 3), with its velocity terms relative to the water and its flow-acceleration force; keep it on: an added mass of the order of the link's own cannot be exchanged explicitly between co-simulation units (README, Coupling your own hydrodynamics)", |p, _| &mut p.families.added_mass),
        Row::boolean("water.froude_krylov.enabled", "Froude-Krylov force rho A du/dt of accelerating water on the links (gust ramps, waves)", |p, _| &mut p.families.froude_krylov),
        Row::boolean("water.drag.enabled", "Morison normal drag 1/2 rho C_d D |v_rn| v_rn on the links, relative to the water; off: an external tool (e.g. LinkHydrodynamics.fmu) supplies it through the link wrench inputs", |p, _| &mut p.families.drag),
        Row::boolean("water.skin_friction.enabled", "Tangential skin friction 1/2 rho C_f pi D |v_rt| v_rt on the links, relative to the water; off: an external tool supplies it through the link wrench inputs", |p, _| &mut p.families.skin_friction),
    ])])
}

fn build() -> (Interface, Vars) {
    let d = default_params();
    let mut t = TableBuilder::new();
    let mut params = Bound::default();
    for section in parameter_table() {
        section.declare(&mut t, &mut d.clone(), &subst, &mut params);
    }

    // ---- inputs, in the flat order of [`Inputs`]
    for (a, arm_name) in ARM_NAMES.iter().enumerate() {
        let side = SIDE[a];
        for k in 0..LINKS {
            t.input(&format!("{arm_name}.tau[{}]", k + 1), 0.0, "N.m", &format!("Actuator torque of joint {} of the {side} arm (positive increases the joint angle)", k + 1));
        }
        for k in 0..LINKS {
            let p = format!("{arm_name}.link[{}].wrench", k + 1);
            let which = format!("link {} of the {side} arm, at mid-length", k + 1);
            t.input(&format!("{p}.F_y"), 0.0, "N", &format!("External force along world Y on {which}"));
            t.input(&format!("{p}.F_z"), 0.0, "N", &format!("External force along world Z on {which}"));
            t.input(&format!("{p}.M_x"), 0.0, "N.m", &format!("External moment about world +X on {which} (positive turns +Y towards +Z)"));
        }
    }
    t.input("water.current.v_y", 0.0, "m/s", "Uniform current velocity along Y (held over each step; adds to gust and waves)");
    t.input("water.current.v_z", 0.0, "m/s", "Uniform current velocity along Z (held over each step; adds to gust and waves)");

    // ---- outputs: the Real ones (but the flexible variant's own) in the flat order of
    // [`gather_outputs`] (checked by name in the tests)
    let mut contact = Vec::new();
    for (a, arm_name) in ARM_NAMES.iter().enumerate() {
        let side = SIDE[a];
        for k in 0..LINKS {
            t.output(&format!("{arm_name}.q[{}]", k + 1), "rad", &format!("Angle of joint {} of the {side} arm", k + 1));
        }
        for k in 0..LINKS {
            t.output(&format!("{arm_name}.qd[{}]", k + 1), "rad/s", &format!("Rate of joint {} of the {side} arm", k + 1));
        }
        t.output(&format!("{arm_name}.tip.y"), "m", &format!("{side} tip position Y (world)"));
        t.output(&format!("{arm_name}.tip.z"), "m", &format!("{side} tip position Z (world)"));
        t.output(&format!("{arm_name}.tip.v_y"), "m/s", &format!("{side} tip velocity Y (world)"));
        t.output(&format!("{arm_name}.tip.v_z"), "m/s", &format!("{side} tip velocity Z (world)"));
        t.output(&format!("{arm_name}.tip.F_n"), "N", &format!("True normal contact force on the {side} tip (>= 0)"));
        t.output(&format!("{arm_name}.tip.F_t"), "N", &format!("True tangential contact force on the {side} tip, along the surface tangent"));
        contact.push(t.boolean_output(&format!("{arm_name}.tip.contact"), &format!("True while the {side} tip penetrates the surface")));
        t.output(&format!("{arm_name}.tip.penetration"), "m", &format!("Penetration of the {side} tip into the surface (0 out of contact)"));
        t.output(&format!("{arm_name}.tip.slip"), "m/s", &format!("Slip velocity of the {side} tip relative to the surface along its tangent (0 out of contact)"));
        t.output(&format!("{arm_name}.sensor.F_n"), "N", &format!("Force-sensor normal reading at the {side} tip (filter, bias, noise)"));
        t.output(&format!("{arm_name}.sensor.F_t"), "N", &format!("Force-sensor tangential reading at the {side} tip (filter, bias, noise)"));
    }
    t.output("base.y", "m", "Base centre Y");
    t.output("base.z", "m", "Base centre Z");
    t.output("base.psi", "rad", "Base angle psi (same sense as the joint angles)");
    t.output("base.v_y", "m/s", "Base centre velocity Y");
    t.output("base.v_z", "m/s", "Base centre velocity Z");
    t.output("base.omega", "rad/s", "Base angular rate d psi/dt");
    t.output("energy.kinetic", "J", "Kinetic energy 1/2 qd^T M qd, rigid body + added mass");
    t.output("energy.potential", "J", "Gravity minus buoyancy potential of links and base");
    t.output("energy.spring_contact", "J", "Energy stored in the contact springs, 1/2 K_e delta^2");
    t.output("energy.spring_foundation", "J", "Energy stored in the foundation springs (incl. the preload balancing the initial weight)");
    t.output("energy.total", "J", "Stored energy: kinetic + potential + contact springs + foundation springs");
    t.output("energy.initial", "J", "Stored energy at the experiment start");
    for (n, desc) in WORK_NAMES {
        t.output(n, "J", desc);
    }
    t.output("work.total", "J", "Sum of all cumulative works done on the system");
    t.output("energy.balance_residual", "J", "energy.total - energy.initial - work.total (zero up to the integration error)");
    #[cfg(feature = "flexible")]
    let flex = flexible::build(&mut t, &d, &mut params);

    // ---- appended after the original table (their value references stay): link kinematics
    // for external hydrodynamics, and the force-family switches.
    for (a, arm_name) in ARM_NAMES.iter().enumerate() {
        let side = SIDE[a];
        for k in 0..LINKS {
            let p = format!("{arm_name}.link[{}]", k + 1);
            let at = format!("link {} of the {side} arm at mid-length, where its wrench input acts", k + 1);
            t.output(&format!("{p}.y"), "m", &format!("Position Y (world) of {at} (Eq. 11-12)"));
            t.output(&format!("{p}.z"), "m", &format!("Position Z (world) of {at} (Eq. 11-12)"));
            t.output(&format!("{p}.phi"), "rad", &format!("Absolute angle phi = beta + psi + theta_1..{} of link {} of the {side} arm, from +Z towards +Y: the link points along (sin phi, cos phi)", k + 1, k + 1));
            t.output(&format!("{p}.v_y"), "m/s", &format!("Velocity Y (world) of {at}"));
            t.output(&format!("{p}.v_z"), "m/s", &format!("Velocity Z (world) of {at}"));
            t.output(&format!("{p}.omega"), "rad/s", &format!("Angular rate d phi/dt of link {} of the {side} arm (phi sense; the wrench input M_x is about +X, the opposite sense)", k + 1));
            t.output(&format!("{p}.water.v_y"), "m/s", &format!("Water velocity Y the plant uses at {at} (current input + gust + waves)"));
            t.output(&format!("{p}.water.v_z"), "m/s", &format!("Water velocity Z the plant uses at {at} (current input + gust + waves)"));
        }
    }
    family_table().declare(&mut t, &mut d.clone(), &subst, &mut params);

    // No input reaches an output in initialization mode: the torques, disturbances and
    // sensor inputs act only through fmi2DoStep (tested by the misuse suite's perturbation).
    t.initial_dependencies(|_| InitialDependencies::ParametersAnd(Vec::new()));
    let table = t.finish();
    // The flat layouts are the table's Real inputs and outputs in declaration order.
    #[cfg(feature = "flexible")]
    let own = flex.slots();
    #[cfg(not(feature = "flexible"))]
    let own: Vec<usize> = Vec::new();
    let real_slots = |c: Causality| -> Vec<Real> {
        table.vars.iter().filter(|v| v.causality == c && v.ty.base_type() == BaseType::Real && !own.contains(&v.slot)).map(|v| Real(v.slot)).collect()
    };
    let (inputs, outputs) = (real_slots(Causality::Input), real_slots(Causality::Output));
    assert_eq!((inputs.len(), outputs.len()), (NIN, NOUT), "the flat input and output layouts");
    let vars = Vars {
        contact,
        params,
        #[cfg(feature = "flexible")]
        flex,
        input_runs: slot_runs(&inputs),
        output_runs: slot_runs(&outputs),
    };
    let interface = Interface::new(
        MODEL_IDENTIFIER,
        MODEL_IDENTIFIER,
        DESCRIPTION,
        table,
        Vec::new(),
        DefaultExperiment { start_time: Some(0.0), stop_time: Some(5.0), tolerance: Some(d.rtol), step_size: Some(1e-3) },
    );
    (interface, vars)
}

fn table() -> &'static (Interface, Vars) {
    static TABLE: OnceLock<(Interface, Vars)> = OnceLock::new();
    TABLE.get_or_init(build)
}

fn vars() -> &'static Vars {
    &table().1
}

/// The plant parameters of the start values.
pub fn default_params() -> PlantParams {
    #[allow(unused_mut)]
    let mut p = PlantParams::with_links(LINKS);
    #[cfg(feature = "flexible")]
    flexible::defaults(&mut p);
    p
}

/// The plant parameters described by the store (the gust is checked here; everything else
/// by [`Plant::new`]).
pub fn plant_params(v: &ValueStore) -> Result<PlantParams, String> {
    let h = vars();
    let mut p = default_params();
    h.params.apply(v, &mut p)?;
    p.wave.g = p.fluid.g;
    p.gust.validate().map_err(|e| format!("gust.*: {e}"))?;
    Ok(p)
}

/// The FMU's model: the plant, whose time starts at 0 at the experiment's start time.
#[derive(Clone, Debug)]
pub struct Model {
    plant: Plant,
    start_time: f64,
    /// The plant's held inputs (always what it holds, in the flat order of [`Inputs`]).
    held: Inputs,
    /// The held inputs before the step in progress, restored if it is not kept.
    before: Inputs,
    /// The outputs of the last successful step ([`gather_outputs`]), if `fresh`.
    outputs: Outputs,
    fresh: bool,
}

/// The plant's held inputs in the flat order of [`Inputs`].
fn held_inputs(plant: &Plant) -> Inputs {
    let i = plant.inputs();
    let mut f = [0.0; NIN];
    let mut k = 0;
    for (tau, wrench) in i.tau.iter().zip(&i.wrench) {
        for x in tau.iter().copied().chain(wrench.iter().flat_map(|w| [w.fy, w.fz, w.mx])) {
            f[k] = x;
            k += 1;
        }
    }
    f[NIN - 2] = i.current.x;
    f[NIN - 1] = i.current.y;
    f
}

/// Hand the inputs `f` to the plant: the torques, and the current and the link wrenches
/// only if `all` (so that unchanged ones keep the plant's cached evaluation).
fn put_inputs(plant: &mut Plant, f: &Inputs, all: bool) {
    let per_arm = 4 * LINKS;
    for (tau, f) in plant.torques_mut().iter_mut().zip(f.chunks_exact(per_arm)) {
        tau.copy_from_slice(&f[..LINKS]);
    }
    if all {
        let inputs = plant.inputs_mut();
        for (wrench, f) in inputs.wrench.iter_mut().zip(f.chunks_exact(per_arm)) {
            for (w, f) in wrench.iter_mut().zip(f[LINKS..].chunks_exact(3)) {
                w.fy = f[0];
                w.fz = f[1];
                w.mx = f[2];
            }
        }
        inputs.current.x = f[NIN - 2];
        inputs.current.y = f[NIN - 1];
    }
}

/// True if `a` and `b` hold the same current and link wrenches, bit for bit (the torques
/// are not compared).
fn same_environment(a: &Inputs, b: &Inputs) -> bool {
    let per_arm = 4 * LINKS;
    let mut same = true;
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        if k >= ARMS * per_arm || k % per_arm >= LINKS {
            same &= x.to_bits() == y.to_bits();
        }
    }
    same
}

/// Every Real output of the plant (the `Real` outputs of the table but the flexible
/// variant's own), in the order of [`Vars::output_runs`].
fn gather_outputs(o: &PlantOutputs, f: &mut Outputs) {
    let mut k = 0;
    let mut put = |x: f64| {
        f[k] = x;
        k += 1;
    };
    for a in &o.arms {
        for &x in a.q.iter().take(LINKS).chain(a.qd.iter().take(LINKS)) {
            put(x);
        }
        for x in [a.tip.x, a.tip.y, a.tip_velocity.x, a.tip_velocity.y, a.contact.f_n, a.contact.f_t, a.contact.penetration, a.contact.slip, a.sensor_f_n, a.sensor_f_t] {
            put(x);
        }
    }
    for x in [o.base_pose.y, o.base_pose.z, o.base_pose.psi, o.base_velocity[0], o.base_velocity[1], o.base_velocity[2]] {
        put(x);
    }
    let e = &o.energy;
    for x in [e.kinetic, e.potential_gravity_buoyancy, e.spring_contact, e.spring_foundation, e.total, e.initial_total] {
        put(x);
    }
    for &x in &e.works {
        put(x);
    }
    put(e.work_total);
    put(e.residual);
    for a in &o.arms {
        for (l, u) in a.links.iter().zip(&a.link_water_velocity).take(LINKS) {
            for x in [l.position.x, l.position.y, l.phi, l.velocity.x, l.velocity.y, l.omega, u.x, u.y] {
                put(x);
            }
        }
    }
}

/// True if every value is finite. A sum of the values is finite only if each is (an infinite
/// or NaN term makes it infinite or NaN), whatever the order of the sum: here four
/// independent sums. Only if it is not (a non-finite value, or an overflow of the sum) are
/// the values tested one by one: a sum of `x * 0` is NaN exactly if one `x` is NaN or
/// infinite.
fn all_finite(f: &[f64]) -> bool {
    let mut s = [0.0; 4];
    let chunks = f.chunks_exact(4);
    for x in chunks.remainder() {
        s[0] += x;
    }
    for c in chunks {
        for (s, x) in s.iter_mut().zip(c) {
            *s += x;
        }
    }
    (s[0] + s[1] + s[2] + s[3]).is_finite() || !f.iter().fold(0.0, |s, x| s + x * 0.0).is_nan()
}

impl Model {
    /// The plant behind the FMU (for tests and tools built on the rlib).
    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    /// The input values into the plant; the current and the link wrenches only when one of
    /// them changed (bit for bit), so that an unchanged set keeps the plant's cached
    /// evaluation. The inputs held before are kept in `before`.
    fn read_inputs(&mut self, v: &ValueStore) {
        let mut f = [0.0; NIN];
        for r in &vars().input_runs {
            f[r.at..r.at + r.len].copy_from_slice(&v.reals[r.slot..r.slot + r.len]);
        }
        self.before = self.held;
        put_inputs(&mut self.plant, &f, !same_environment(&f, &self.held));
        self.held = f;
    }
}

impl FmuModel for Model {
    fn interface() -> &'static Interface {
        &table().0
    }

    fn initialize(values: &ValueStore, experiment: &Experiment) -> Result<Self, String> {
        let plant = Plant::new(plant_params(values)?).map_err(|e| e.to_string())?;
        let held = held_inputs(&plant);
        let mut m = Model { plant, start_time: experiment.start_time, held, before: held, outputs: [0.0; NOUT], fresh: false };
        m.read_inputs(values);
        Ok(m)
    }

    fn compute_outputs(&self, _time: f64, v: &mut ValueStore) {
        let h = vars();
        let o = self.plant.outputs();
        let mut gathered = [0.0; NOUT];
        let f = if self.fresh {
            &self.outputs
        } else {
            gather_outputs(o, &mut gathered);
            &gathered
        };
        for r in &h.output_runs {
            v.reals[r.slot..r.slot + r.len].copy_from_slice(&f[r.at..r.at + r.len]);
        }
        for (c, ao) in h.contact.iter().zip(&o.arms) {
            v.set_boolean(*c, ao.contact.in_contact);
        }
        #[cfg(feature = "flexible")]
        flexible::outputs(&h.flex, o, v);
    }

    fn do_step(&mut self, time: f64, step: f64, values: &ValueStore) -> Result<(), StepFailure> {
        self.read_inputs(values);
        // The plant's own time when the master's agrees with it (to the export layer's
        // tolerance): the step then starts exactly where the last one ended, and the plant
        // reuses the evaluation of its outputs there.
        let t = time - self.start_time;
        let t = if (t - self.plant.time()).abs() <= 1e-12 * t.abs().max(1.0) { self.plant.time() } else { t };
        let outputs = &mut self.outputs;
        let kept = self.plant.step_if(t, step, |o| {
            gather_outputs(o, outputs);
            all_finite(outputs)
        });
        self.fresh = matches!(kept, Ok(true));
        let e = match kept {
            Ok(true) => return Ok(()),
            Ok(false) => format!("the state diverged: non-finite outputs at t = {}", time + step),
            Err(e) => e.to_string(),
        };
        // The plant is as it was before the step; so are the held inputs and the outputs.
        self.held = self.before;
        put_inputs(&mut self.plant, &self.held, true);
        self.plant.refresh_outputs().map_err(|r| StepFailure::Error(format!("{e}; restoring the state failed: {r}")))?;
        Err(StepFailure::Discard(format!("{e} (step of {step} s; reduce the step, the torques or solver.h_max, or restore an FMU state)")))
    }

    fn parameters_changed(&mut self, values: &ValueStore) -> Result<(), String> {
        // Only the gust is tunable: the plant blends the water velocity to the new gust.
        let p = plant_params(values)?;
        self.fresh = false;
        if p == *self.plant.params() {
            return Ok(());
        }
        self.plant.set_gust(p.gust).map_err(|e| format!("gust.*: {e}"))
    }

    fn save_state(&self, w: &mut StateWriter) {
        let s = self.plant.state_ref();
        w.f64(self.start_time);
        w.f64(s.time);
        w.f64s(&s.x);
        w.f64(s.warm_start[0]);
        w.f64(s.warm_start[1]);
        w.u64(s.rng_state);
        w.f64s(&s.noise);
        w.f64(s.initial_energy);
        for tau in &s.inputs.tau {
            w.f64s(tau);
        }
        w.f64(s.inputs.current.x);
        w.f64(s.inputs.current.y);
        for ws in &s.inputs.wrench {
            w.u64(ws.len() as u64);
            for x in ws {
                w.f64(x.fy);
                w.f64(x.fz);
                w.f64(x.mx);
            }
        }
        write_gust(w, &s.gust.initial);
        w.u64(s.gust.changes.len() as u64);
        for c in &s.gust.changes {
            write_gust(w, &c.gust);
            w.f64(c.start);
        }
    }

    fn load_state(values: &ValueStore, experiment: &Experiment, r: &mut StateReader) -> Result<Self, StateError> {
        let mut m = Model::initialize(values, experiment).map_err(StateError)?;
        let start_time = r.f64()?;
        let time = r.f64()?;
        let x = r.f64s()?;
        let warm_start = [r.f64()?, r.f64()?];
        let rng_state = r.u64()?;
        let noise = r.f64s()?;
        let initial_energy = r.f64()?;
        let mut inputs = m.plant.inputs().clone();
        for tau in inputs.tau.iter_mut() {
            r.f64s_into(tau)?;
        }
        inputs.current.x = r.f64()?;
        inputs.current.y = r.f64()?;
        for ws in inputs.wrench.iter_mut() {
            let n = r.u64()?;
            if n != ws.len() as u64 {
                return Err(StateError(format!("expected {} link wrenches, found {n}", ws.len())));
            }
            for x in ws.iter_mut() {
                x.fy = r.f64()?;
                x.fz = r.f64()?;
                x.mx = r.f64()?;
            }
        }
        let initial = read_gust(r)?;
        let n = r.u64()?;
        if n > 1 << 20 {
            return Err(StateError(format!("{n} gust changes")));
        }
        let mut changes = Vec::with_capacity(n as usize);
        for _ in 0..n {
            let gust = read_gust(r)?;
            changes.push(GustChange { gust, start: r.f64()? });
        }
        let gust = GustSchedule { initial, changes };
        let snap = PlantSnapshot { time, x, warm_start, rng_state, noise, initial_energy, inputs, gust };
        m.plant.restore(&snap).map_err(|e| StateError(e.to_string()))?;
        m.held = held_inputs(&m.plant);
        m.before = m.held;
        m.start_time = start_time;
        Ok(m)
    }
}

fn write_gust(w: &mut StateWriter, g: &Gust) {
    for v in [g.onset, g.duration, g.speed, g.direction, g.ramp] {
        w.f64(v);
    }
}

fn read_gust(r: &mut StateReader) -> Result<Gust, StateError> {
    Ok(Gust { onset: r.f64()?, duration: r.f64()?, speed: r.f64()?, direction: r.f64()?, ramp: r.f64()? })
}

/// Index of a work term in the `work.*` outputs (re-exported for tests).
pub fn work_name(w: Work) -> &'static str {
    WORK_NAMES[w as usize].0
}

#[cfg(not(any(feature = "three-links", feature = "flexible")))]
hydroarm_fmi2_export::export_fmu!(Model, "DualArmDynamics");
#[cfg(feature = "three-links")]
hydroarm_fmi2_export::export_fmu!(Model, "DualArmDynamics3");
#[cfg(feature = "flexible")]
hydroarm_fmi2_export::export_fmu!(Model, "DualArmDynamicsFlexible");

#[cfg(test)]
mod tests {
    use super::*;


    /// The plant output a Real output variable names (the FMU's naming, read independently
    /// of the flat order of `gather_outputs`).
    fn field<'a>(o: &'a mut PlantOutputs, name: &str) -> Option<&'a mut f64> {
        if let Some((a, rest)) = name.split_once('.').and_then(|(a, r)| Some((ARM_NAMES.iter().position(|n| *n == a)?, r))) {
            let arm = &mut o.arms[a];
            let index = |r: &str, head: &str| -> Option<(usize, String)> {
                let (i, tail) = r.strip_prefix(head)?.strip_prefix('[')?.split_once(']')?;
                Some((i.parse::<usize>().ok()? - 1, tail.trim_start_matches('.').to_string()))
            };
            if let Some((i, t)) = index(rest, "q").filter(|(_, t)| t.is_empty()) {
                let _ = t;
                return arm.q.get_mut(i);
            }
            if let Some((i, _)) = index(rest, "qd") {
                return arm.qd.get_mut(i);
            }
            if let Some((i, t)) = index(rest, "link") {
                let (l, u) = (arm.links.get_mut(i)?, arm.link_water_velocity.get_mut(i)?);
                return Some(match t.as_str() {
                    "y" => &mut l.position.x,
                    "z" => &mut l.position.y,
                    "phi" => &mut l.phi,
                    "v_y" => &mut l.velocity.x,
                    "v_z" => &mut l.velocity.y,
                    "omega" => &mut l.omega,
                    "water.v_y" => &mut u.x,
                    "water.v_z" => &mut u.y,
                    _ => return None,
                });
            }
            return Some(match rest {
                "tip.y" => &mut arm.tip.x,
                "tip.z" => &mut arm.tip.y,
                "tip.v_y" => &mut arm.tip_velocity.x,
                "tip.v_z" => &mut arm.tip_velocity.y,
                "tip.F_n" => &mut arm.contact.f_n,
                "tip.F_t" => &mut arm.contact.f_t,
                "tip.penetration" => &mut arm.contact.penetration,
                "tip.slip" => &mut arm.contact.slip,
                "sensor.F_n" => &mut arm.sensor_f_n,
                "sensor.F_t" => &mut arm.sensor_f_t,
                _ => return None,
            });
        }
        if let Some(w) = WORK_NAMES.iter().position(|(n, _)| *n == name) {
            return Some(&mut o.energy.works[w]);
        }
        let e = &mut o.energy;
        Some(match name {
            "base.y" => &mut o.base_pose.y,
            "base.z" => &mut o.base_pose.z,
            "base.psi" => &mut o.base_pose.psi,
            "base.v_y" => &mut o.base_velocity[0],
            "base.v_z" => &mut o.base_velocity[1],
            "base.omega" => &mut o.base_velocity[2],
            "energy.kinetic" => &mut e.kinetic,
            "energy.potential" => &mut e.potential_gravity_buoyancy,
            "energy.spring_contact" => &mut e.spring_contact,
            "energy.spring_foundation" => &mut e.spring_foundation,
            "energy.total" => &mut e.total,
            "energy.initial" => &mut e.initial_total,
            "work.total" => &mut e.work_total,
            "energy.balance_residual" => &mut e.residual,
            _ => return None,
        })
    }

    /// The output order is defined once, by the table: every Real output (but the flexible
    /// variant's own) gets a distinct value in the plant outputs by its name, and
    /// `gather_outputs` with the output runs must put each one into that variable's slot.
    #[test]
    fn gathered_outputs_land_in_the_variables_of_their_names() {
        let table = &Model::interface().table;
        let values = table.start_values();
        let m = Model::initialize(&values, &Experiment::default()).unwrap();
        let mut o = m.plant().outputs().clone();
        #[cfg(feature = "flexible")]
        let own = vars().flex.slots();
        #[cfg(not(feature = "flexible"))]
        let own: Vec<usize> = Vec::new();
        let named: Vec<_> = table.vars.iter().filter(|v| v.causality == Causality::Output && v.ty.base_type() == BaseType::Real && !own.contains(&v.slot)).collect();
        assert_eq!(named.len(), NOUT);
        for (k, v) in named.iter().enumerate() {
            *field(&mut o, &v.name).unwrap_or_else(|| panic!("no plant output for {}", v.name)) = 1000.0 + k as f64;
        }
        let mut flat = [0.0; NOUT];
        gather_outputs(&o, &mut flat);
        let mut store = table.start_values();
        for r in &vars().output_runs {
            store.reals[r.slot..r.slot + r.len].copy_from_slice(&flat[r.at..r.at + r.len]);
        }
        for (k, v) in named.iter().enumerate() {
            assert_eq!(store.reals[v.slot], 1000.0 + k as f64, "{} got another output's value", v.name);
        }
        println!("{} outputs in their named slots", named.len());
    }

    #[test]
    fn start_values_are_the_plant_defaults() {
        let values = Model::interface().table.start_values();
        let p = plant_params(&values).unwrap();
        assert_eq!(p, default_params());
    }

    /// The finiteness check against `is_finite` value by value: one NaN, +inf or -inf at
    /// any place, and finite values whose sum overflows (still all finite).
    #[test]
    fn all_finite_is_each_value_finite() {
        let mut cases = 0;
        for len in [0, 1, 3, 4, 5, 8, 9, NOUT] {
            for base in [0.0, -0.0, 1.5, 1e308, -1e308] {
                let mut f = vec![base; len];
                assert!(all_finite(&f), "{len} x {base}");
                for k in 0..len {
                    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                        f[k] = bad;
                        assert!(!all_finite(&f), "{len} x {base}, {bad} at {k}");
                        cases += 1;
                    }
                    f[k] = base;
                }
            }
        }
        println!("{cases} arrays with a non-finite value refused");
    }

    /// A discarded step (absurd torques the integrator cannot take) leaves the model as it
    /// was: the plant's state, its held inputs (torques, current, wrenches) and outputs, and
    /// the outputs it writes, bit for bit; the steps after it are those of a twin model that
    /// never tried the failing step.
    #[test]
    fn a_discarded_step_keeps_the_state_the_held_inputs_and_the_outputs() {
        let experiment = Experiment { start_time: 0.0, stop_time: None, tolerance: None, resource_dir: None };
        let slot = |name: &str| Real(Model::interface().table.by_name(name).unwrap().1.slot);
        let mut values = Model::interface().table.start_values();
        for (n, x) in [("arm_left.tau[1]", 0.5), ("arm_right.tau[2]", -0.5), ("water.current.v_y", 0.1), ("arm_left.link[2].wrench.F_z", -20.0)] {
            values.set_real(slot(n), x);
        }
        let mut m = Model::initialize(&values, &experiment).unwrap();
        let mut twin = Model::initialize(&values, &experiment).unwrap();
        let h = 1e-3;
        for k in 0..10 {
            m.do_step(k as f64 * h, h, &values).unwrap();
            twin.do_step(k as f64 * h, h, &values).unwrap();
        }
        let bits = |m: &Model| {
            let s = m.plant().state_ref();
            let i = s.inputs;
            let mut f: Vec<f64> = [s.time].into_iter().chain(s.x.iter().copied()).chain(i.tau.iter().flatten().copied()).collect();
            f.extend([i.current.x, i.current.y]);
            f.extend(i.wrench.iter().flatten().flat_map(|w| [w.fy, w.fz, w.mx]));
            f.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        };
        let written = |m: &Model| {
            let mut v = Model::interface().table.start_values();
            m.compute_outputs(0.0, &mut v);
            v
        };
        let (state, outputs, store) = (bits(&m), m.plant().outputs().clone(), written(&m));
        let mut absurd = values.clone();
        absurd.set_real(slot("arm_left.tau[1]"), 1e12);
        absurd.set_real(slot("arm_right.tau[2]"), -1e12);
        absurd.set_real(slot("water.current.v_y"), 0.3);
        absurd.set_real(slot("arm_right.link[1].wrench.M_x"), 5.0);
        match m.do_step(10.0 * h, h, &absurd) {
            Err(StepFailure::Discard(e)) => println!("discarded: {e}"),
            r => panic!("the step should be discarded, got {r:?}"),
        }
        assert!(bits(&m) == state, "the state or the held inputs changed");
        assert!(*m.plant().outputs() == outputs, "the plant's outputs changed");
        assert!(written(&m) == store, "the outputs written changed");
        for k in 10..20 {
            m.do_step(k as f64 * h, h, &values).unwrap();
            twin.do_step(k as f64 * h, h, &values).unwrap();
            assert!(bits(&m) == bits(&twin) && written(&m) == written(&twin), "step {k} differs from the twin's");
        }
        println!("20 steps bit-identical to the twin after the discard, left tip y {}", m.plant().outputs().arms[0].tip.x);
    }
}
