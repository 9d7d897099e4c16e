//! The per-parameter sweep of `HybridImpedanceController` in its default experiment (`dual-arm-dynamics/tests/sweep`):
//! every Real parameter +10 % (zero: 0.01), every output compared over the whole run. A
//! parameter that moves no output must be one of `INACTIVE` (each with the reason), and each of
//! those must still move nothing: the list in `docs/verification.md` stays true.
use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::Library;
use HybridImpedanceController::Model;

#[path = "../../dual-arm-dynamics/tests/sweep/mod.rs"]
mod sweep;

/// The parameters that move no output in the default experiment, and why (`*` matches any
/// part of a name).
const INACTIVE: &[(&str, &str)] = &[
    ("surface.v_t", "contact never comes in the default experiment (the inputs hold the start posture with zero rates and zero force): the controller stays in the Eq. 20 approach, where the force loop, the contact detection, the friction feed-forward and the tangential motion do nothing"),
    ("impedance.K_Fq.*", "contact never comes in the default experiment (the inputs hold the start posture with zero rates and zero force): the controller stays in the Eq. 20 approach, where the force loop, the contact detection, the friction feed-forward and the tangential motion do nothing"),
    ("impedance.K_Ft.*", "contact never comes in the default experiment (the inputs hold the start posture with zero rates and zero force): the controller stays in the Eq. 20 approach, where the force loop, the contact detection, the friction feed-forward and the tangential motion do nothing"),
    ("impedance.position_shift_limit", "contact never comes in the default experiment (the inputs hold the start posture with zero rates and zero force): the controller stays in the Eq. 20 approach, where the force loop, the contact detection, the friction feed-forward and the tangential motion do nothing"),
    ("impedance.velocity_shift_limit", "contact never comes in the default experiment (the inputs hold the start posture with zero rates and zero force): the controller stays in the Eq. 20 approach, where the force loop, the contact detection, the friction feed-forward and the tangential motion do nothing"),
    ("hybrid.force_pid.*", "contact never comes in the default experiment (the inputs hold the start posture with zero rates and zero force): the controller stays in the Eq. 20 approach, where the force loop, the contact detection, the friction feed-forward and the tangential motion do nothing"),
    ("hybrid.tangential_pid.*", "contact never comes in the default experiment (the inputs hold the start posture with zero rates and zero force): the controller stays in the Eq. 20 approach, where the force loop, the contact detection, the friction feed-forward and the tangential motion do nothing"),
    ("hybrid.friction.*", "contact never comes in the default experiment (the inputs hold the start posture with zero rates and zero force): the controller stays in the Eq. 20 approach, where the force loop, the contact detection, the friction feed-forward and the tangential motion do nothing"),
    ("arm_*.reference.F_d", "contact never comes in the default experiment (the inputs hold the start posture with zero rates and zero force): the controller stays in the Eq. 20 approach, where the force loop, the contact detection, the friction feed-forward and the tangential motion do nothing"),
    ("arm_*.reference.force_ramp_duration", "contact never comes in the default experiment (the inputs hold the start posture with zero rates and zero force): the controller stays in the Eq. 20 approach, where the force loop, the contact detection, the friction feed-forward and the tangential motion do nothing"),
    ("arm_*.reference.tangential_*", "contact never comes in the default experiment (the inputs hold the start posture with zero rates and zero force): the controller stays in the Eq. 20 approach, where the force loop, the contact detection, the friction feed-forward and the tangential motion do nothing"),
    ("arm_*.reference.contact_*", "contact never comes in the default experiment (the inputs hold the start posture with zero rates and zero force): the controller stays in the Eq. 20 approach, where the force loop, the contact detection, the friction feed-forward and the tangential motion do nothing"),
    ("arm_*.reference.force_tare_time", "contact never comes in the default experiment (the inputs hold the start posture with zero rates and zero force): the controller stays in the Eq. 20 approach, where the force loop, the contact detection, the friction feed-forward and the tangential motion do nothing"),
    ("impedance.K_p.t", "no tangential error in the approach with the tip held at its start point and at rest"),
    ("impedance.K_v.t", "no tangential error in the approach with the tip held at its start point and at rest"),
    ("impedance.joint_damping", "the measured joint rates stay at their start value 0: tau_v = -b q' = 0 and the rate filter passes 0; the nominal link inertia I acts nowhere in the controller (a constant of the nominal M, which C(q, q') q', made of dM/dq, does not see; the added-mass feed-forward uses M_A alone)"),
    ("rate_filter.cutoff", "the measured joint rates stay at their start value 0: tau_v = -b q' = 0 and the rate filter passes 0; the nominal link inertia I acts nowhere in the controller (a constant of the nominal M, which C(q, q') q', made of dM/dq, does not see; the added-mass feed-forward uses M_A alone)"),
    ("nominal.arm_*.I", "the measured joint rates stay at their start value 0: tau_v = -b q' = 0 and the rate filter passes 0; the nominal link inertia I acts nowhere in the controller (a constant of the nominal M, which C(q, q') q', made of dM/dq, does not see; the added-mass feed-forward uses M_A alone)"),
    ("nominal.arm_*.C_d", "drag at rest in the assumed still water is zero"),
    ("nominal.arm_*.C_f", "drag at rest in the assumed still water is zero"),
    ("boundary.safety_distance", "the tips stay farther than safety_distance from the six half-planes"),
    ("boundary.stiffness", "the tips stay farther than safety_distance from the six half-planes"),
    ("boundary.damping", "the tips stay farther than safety_distance from the six half-planes"),
    ("boundary.max_force", "the tips stay farther than safety_distance from the six half-planes"),
    ("boundary.plane*", "the tips stay farther than safety_distance from the six half-planes"),
];

#[test]
fn every_real_parameter_moves_an_output_or_is_listed_inactive() {
    let md = Model::interface().model_description().unwrap();
    let lib = Library::load(&hydroarm_fmi2_import::built_library("HybridImpedanceController"), "").unwrap();
    let rows = sweep::sweep(&lib, &md);
    sweep::report("HybridImpedanceController", &rows);
    sweep::check(&rows, INACTIVE);
}
