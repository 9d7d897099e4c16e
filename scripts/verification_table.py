#!/usr/bin/env python3
"""Build docs/verification.md's parameter table from the per-parameter sweeps.

Inputs (run these first; each writes its Markdown table into target/parameter_sweep/):

* every FMU in its default experiment: `cargo test --release -p <fmu crate> --test parameter_sweep`
  (fmus/*/tests/parameter_sweep.rs; the inactive parameters and their reasons are the
  `INACTIVE` list of that file, which the test checks against the sweep);
* the coupled Table 2 run (hybrid_itae preset), optional:
  `cargo run --release -p hydroarm --example parameter_sweep -- table2 hybrid_itae target/fmu`.

The parameters are grouped into families (arm_left/arm_right -> A, link[1], link[2], ... ->
link[i], and so on); each family gets the tests that pin its law (PINS below) and, where it
moves no output, the reason from the test's INACTIVE list.

Usage: python3 scripts/verification_table.py [--check]   (--check: fail if the page differs)
"""
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SWEEPS = ROOT / "target" / "parameter_sweep"
DOC = ROOT / "docs" / "verification.md"
BEGIN = "<!-- BEGIN parameter table (scripts/verification_table.py) -->"
END = "<!-- END parameter table -->"

FMUS = [
    ("DualArmDynamics", "dual-arm-dynamics"),
    ("DualArmDynamics3", "dual-arm-dynamics-3"),
    ("DualArmDynamicsFlexible", "dual-arm-dynamics-flexible"),
    ("HybridImpedanceController", "hybrid-impedance-controller"),
    ("HybridImpedanceController3", "hybrid-impedance-controller-3"),
    ("LinkHydrodynamics", "link-hydrodynamics"),
    ("PassiveFoundation", "passive-foundation"),
]

P = "crates/plant/tests/"
C = "crates/control/tests/"
F = "crates/passive-foundation/tests/"

# (kind, family glob, tests). kind: "plant" (DualArmDynamics*, LinkHydrodynamics), "controller", "foundation".
PINS = [
    ("plant", "water.rho", P + "plant.rs pendulum_in_water_period_and_static_angle; " + P + "hydrostatics.rs (rho g V, all tests); " + P + "force_laws.rs normal_drag_of_a_uniform_current_on_one_link"),
    ("plant", "g", P + "plant.rs pendulum_period_in_air; " + P + "force_laws.rs gravity_and_buoyancy_moments_with_separate_centres; " + P + "hydrostatics.rs"),
    ("plant", "A.r", P + "chain.rs tip_matches_paper_eq_11_12_for_two_links; " + P + "coupling.rs link_outputs_follow_eq_11_12_and_their_velocities_are_the_time_derivatives"),
    ("plant", "A.beta", P + "chain.rs tip_matches_paper_eq_11_12_for_two_links"),
    ("plant", "A.link[i].L", P + "chain.rs tip_matches_paper_eq_11_12_for_two_links, mass_matrix_two_link_closed_form_air_and_water; fmus/link-hydrodynamics/tests/drag_law.rs"),
    ("plant", "A.link[i].D", P + "chain.rs mass_matrix_two_link_closed_form_air_and_water; " + P + "force_laws.rs normal_drag_of_a_uniform_current_on_one_link; fmus/link-hydrodynamics/tests/drag_law.rs"),
    ("plant", "A.link[i].m", P + "force_laws.rs mass_matrix_matches_the_closed_form_used_for_the_bias_reference, bias_torques_in_air_are_the_textbook_two_link_coriolis_terms; " + P + "plant.rs pendulum_period_in_air"),
    ("plant", "A.link[i].com", P + "force_laws.rs gravity_and_buoyancy_moments_with_separate_centres, mass_matrix_matches_the_closed_form_used_for_the_bias_reference"),
    ("plant", "A.link[i].cob", P + "force_laws.rs gravity_and_buoyancy_moments_with_separate_centres"),
    ("plant", "A.link[i].I", P + "force_laws.rs mass_matrix_matches_the_closed_form_used_for_the_bias_reference; " + P + "plant.rs pendulum_period_in_air"),
    ("plant", "A.link[i].C_a", P + "force_laws.rs bias_torques_in_still_water_include_the_munk_terms_of_the_added_mass, froude_krylov_force_of_an_accelerating_flow; " + P + "relative_flow.rs link_in_a_current_feels_the_munk_moment_of_the_relative_velocity; " + P + "beam.rs in_water_the_frequency_drops_by_the_added_mass"),
    ("plant", "A.link[i].C_d", P + "force_laws.rs normal_drag_of_a_uniform_current_on_one_link; " + P + "plant.rs steady_rotation_equals_strip_theory_drag; fmus/link-hydrodynamics/tests/drag_law.rs"),
    ("plant", "A.link[i].C_f", P + "force_laws.rs skin_friction_of_a_uniform_current_along_the_second_link; fmus/link-hydrodynamics/tests/drag_law.rs link_at_rest_in_a_uniform_current_feels_normal_drag_and_skin_friction"),
    ("plant", "A.link[i].EI", P + "beam.rs static_tip_deflection_matches_p_l3_over_3ei_and_converges_in_n, first_clamped_free_frequency_matches_euler_bernoulli_and_converges_in_n, beams_start_at_their_static_sag_under_the_net_weight, a_soft_beam_starts_at_its_sag_beside_a_link_1e9_times_stiffer"),
    ("plant", "A.link[i].damping_ratio", P + "beam.rs the_damping_ratio_is_the_first_modes_logarithmic_decrement, energy_balance_closes_with_segment_springs_and_dampers"),
    ("plant", "A.link[i].hub_inertia", P + "beam.rs self_weight_start (a 1e6 kg m^2 hub holds the root); " + C + "rate_filter.rs the_rate_low_pass_lets_a_kicked_soft_link_hub_decay; no closed-form test of its own"),
    ("plant", "A.joint[i].friction.*", P + "force_laws.rs joint_friction_is_viscous_plus_smoothed_coulomb"),
    ("plant", "A.q_start[i]", "initial condition (no law of its own); the sweep shows it acts"),
    ("plant", "A.qd_start[i]", "initial condition (no law of its own); the sweep shows it acts"),
    ("plant", "wave.*", P + "water.rs airy_dispersion_decay_continuity"),
    ("plant", "gust.*", P + "water.rs gust_profile; " + P + "gust.rs (all five tests); fmus/dual-arm-dynamics/tests/gust_change.rs"),
    ("plant", "surface.*", P + "force_laws.rs contact_normal_damping_and_friction_follow_hunt_crossley_and_coulomb; " + P + "sensor.rs filter_ramp_response_has_the_time_constant_of_the_bandwidth_in_hz (v_n, v_t through the plant)"),
    ("plant", "contact.*", P + "force_laws.rs contact_normal_damping_and_friction_follow_hunt_crossley_and_coulomb; " + P + "sensor.rs filter_ramp_response_has_the_time_constant_of_the_bandwidth_in_hz (K_e v t (1 + lambda v) and -mu F_n tanh(slip / v_eps) through the plant); " + P + "plant.rs static_contact_force_equals_j_inverse_transpose_tau"),
    ("plant", "sensor.bandwidth", P + "sensor.rs filter_ramp_response_has_the_time_constant_of_the_bandwidth_in_hz, filter_is_minus_3_db_at_the_configured_bandwidth_in_hz"),
    ("plant", "sensor.bias_*", P + "sensor.rs ideal_sensor_reads_the_contact_force_plus_the_bias, noise_is_white_gaussian_with_the_configured_standard_deviation_on_the_bias"),
    ("plant", "sensor.noise_std", P + "sensor.rs noise_is_white_gaussian_with_the_configured_standard_deviation_on_the_bias, seed_selects_the_splitmix64_stream_and_its_box_muller_normals"),
    ("plant", "base.*_start", P + "hydrostatics.rs floating_base_has_no_heave_stiffness_and_the_net_buoyancy_of_its_volume (depths), floating_base_righting_moment_is_rho_g_v_gz_in_both_signs_of_the_cob_offset (tilts)"),
    ("plant", "base.foundation.*", P + "hydrostatics.rs foundation_springs_and_dampers_follow_the_damped_step_response_per_axis"),
    ("plant", "base.floating.drag_*", P + "hydrostatics.rs floating_base_drag_is_linear_plus_quadratic_in_the_velocity_relative_to_the_water (Y, Z), floating_base_spins_up_to_the_rate_where_its_rotational_drag_balances_the_moment (psi)"),
    ("plant", "base.floating.added_y", P + "hydrostatics.rs floating_base_drag_is_linear_plus_quadratic_in_the_velocity_relative_to_the_water; " + P + "relative_flow.rs floating_base_and_link_at_rest_in_a_current_equal_moving_through_still_water"),
    ("plant", "base.floating.*", P + "hydrostatics.rs floating_base_righting_moment_is_rho_g_v_gz_in_both_signs_of_the_cob_offset, floating_base_small_angle_roll_period_and_capsizing_growth, floating_base_has_no_heave_stiffness_and_the_net_buoyancy_of_its_volume, floating_base_drag_is_linear_plus_quadratic_in_the_velocity_relative_to_the_water"),
    ("plant", "solver.*", P + "plant.rs results_independent_of_communication_step_and_tolerance; " + P + "stiff.rs rosenbrock_w_matches_dopri5_on_a_moderately_flexible_plant"),
    ("controller", "surface.*", "crates/control/src/task.rs frame_follows_a_changed_tilt; " + C + "hydrodynamic_terms.rs friction_part_opposes_the_slip_with_mu_times_the_measured_normal_force (v_t); " + C + "closed_loop.rs both_modes_settle_on_the_force_target_against_a_spring_wall"),
    ("controller", "impedance.*", C + "controller.rs paper_preset_maps_eq_15_16_onto_the_task_axes; " + C + "closed_loop.rs both_modes_settle_on_the_force_target_against_a_spring_wall, paper_gains_are_stable_in_both_modes"),
    ("controller", "hybrid.force_pid.*", C + "pid.rs (all seven tests)"),
    ("controller", "hybrid.tangential_pid.*", C + "pid.rs (all seven tests)"),
    ("controller", "hybrid.friction.*", C + "hydrodynamic_terms.rs friction_part_opposes_the_slip_with_mu_times_the_measured_normal_force"),
    ("controller", "boundary.*", C + "closed_loop.rs virtual_boundary_keeps_the_tip_outside, minimum_tip_distance_is_kept"),
    ("controller", "torque_limit", C + "controller.rs torque_saturation_preserves_direction"),
    ("controller", "dls_damping", C + "hydrodynamic_terms.rs added_mass_part_is_m_a_times_the_dls_reference_joint_acceleration"),
    ("controller", "rate_filter.cutoff", C + "rate_filter.rs the_rate_low_pass_answers_a_rate_step_as_the_first_order_lag"),
    ("controller", "water.current.*", C + "hydrodynamic_terms.rs drag_part_is_the_morison_load_of_the_measured_current_with_its_sign, coriolis_part_in_a_current_is_the_munk_moment_of_the_velocity_relative_to_the_water (the default current)"),
    ("controller", "A.reference.a", C + "reference.rs eq20_velocity_matches_closed_form_and_position_is_its_integral"),
    ("controller", "A.reference.T", C + "reference.rs eq20_velocity_matches_closed_form_and_position_is_its_integral"),
    ("controller", "A.reference.t_start", C + "reference.rs eq20_velocity_matches_closed_form_and_position_is_its_integral"),
    ("controller", "A.reference.contact_*", C + "contact_detection.rs (all three tests)"),
    ("controller", "A.reference.force_tare_time", C + "contact_detection.rs noisy_biased_band_limited_sensor_reaches_contact_and_regulates_the_force"),
    ("controller", "A.reference.*", C + "reference.rs ramps_are_continuous_and_reach_targets, quintic_shape_is_c2"),
    ("controller", "nominal.A.r", C + "plant_nominal.rs plant_jacobian_matches_finite_differences_n1_n2_n3; " + C + "kinematics.rs planar_chain_agrees_with_closed_form_two_link_and_eq11_12"),
    ("controller", "nominal.A.beta", C + "plant_nominal.rs plant_jacobian_matches_finite_differences_n1_n2_n3; " + C + "kinematics.rs planar_chain_agrees_with_closed_form_two_link_and_eq11_12"),
    ("controller", "nominal.A.link[i].L", C + "kinematics.rs planar_chain_agrees_with_closed_form_two_link_and_eq11_12; " + C + "hydrodynamic_terms.rs (every closed form)"),
    ("controller", "nominal.A.link[i].C_a", C + "hydrodynamic_terms.rs coriolis_part_is_the_christoffel_bias_of_rigid_plus_added_mass, added_mass_part_is_m_a_times_the_dls_reference_joint_acceleration, coriolis_part_in_a_current_is_the_munk_moment_of_the_velocity_relative_to_the_water"),
    ("controller", "nominal.A.link[i].C_d", C + "hydrodynamic_terms.rs drag_part_is_the_morison_load_of_the_measured_current_with_its_sign"),
    ("controller", "nominal.A.link[i].C_f", C + "hydrodynamic_terms.rs drag_part_is_the_morison_load_of_the_measured_current_with_its_sign"),
    ("controller", "nominal.A.link[i].I", "no law of its own in the controller: a constant of the nominal M that no term reads (" + C + "hydrodynamic_terms.rs coriolis_part_is_the_christoffel_bias_of_rigid_plus_added_mass: no I in dM/dq)"),
    ("controller", "nominal.A.link[i].*", C + "plant_nominal.rs plant_gravity_buoyancy_matches_closed_form_two_link; " + C + "hydrodynamic_terms.rs (every closed form)"),
    ("controller", "nominal.water.rho", C + "plant_nominal.rs plant_gravity_buoyancy_matches_closed_form_two_link; " + C + "hydrodynamic_terms.rs (every closed form)"),
    ("controller", "nominal.g", C + "plant_nominal.rs plant_gravity_buoyancy_matches_closed_form_two_link"),
    ("controller", "nominal.base.*", C + "hydrodynamic_terms.rs (every closed form, base at psi = 0.1)"),
    ("foundation", "base.M_b", F + "physics.rs free_foundation_follows_the_damped_oscillator_solution, free_foundation_period_and_logarithmic_decrement"),
    ("foundation", "foundation.*", F + "physics.rs free_foundation_follows_the_damped_oscillator_solution, free_foundation_period_and_logarithmic_decrement, steady_contact_force_is_the_series_spring_balance"),
    ("foundation", "link.m_p", F + "physics.rs energy_balance_closes_over_the_whole_run, steady_contact_force_is_the_series_spring_balance"),
    ("foundation", "impedance.*", F + "physics.rs steady_contact_force_is_the_series_spring_balance"),
    ("foundation", "reference.*", F + "physics.rs reference_is_the_integral_of_eq_20, contact_starts_where_the_reference_reaches_the_wall"),
    ("foundation", "environment.*", F + "environment_law.rs (all three tests); " + F + "physics.rs the_wall_never_pulls"),
    ("foundation", "*_start", F + "physics.rs free_foundation_follows_the_damped_oscillator_solution (initial conditions)"),
    ("foundation", "solver.*", F + "physics.rs halving_the_communication_step_changes_results_by_less_than_1e_8; fmus/passive-foundation/tests/fmu_state.rs communication_step_does_not_change_results_beyond_1e_8"),
]


def glob(pattern, name):
    rx = "^" + ".*".join(re.escape(p) for p in pattern.split("*")) + "$"
    return re.match(rx, name) is not None


def family(name):
    f = re.sub(r"^(nominal\.)?arm_(left|right)\.", lambda m: (m.group(1) or "") + "A.", name)
    f = re.sub(r"\[\d+\]", "[i]", f)
    f = re.sub(r"_(y|z|psi)$", r"_*", f) if f.startswith("base.floating.") or f.startswith("base.foundation.") else f
    f = re.sub(r"\.(K|R)_(y|z|psi)$", r".\1_*", f)
    return f


def kind(model):
    if model.startswith("HybridImpedance"):
        return "controller"
    if model == "PassiveFoundation":
        return "foundation"
    return "plant"


def pins(model, fam, name):
    k = kind(model)
    for kk, pat, tests in PINS:
        if kk == k and (glob(pat, fam) or glob(pat, name)):
            return tests
    return "**none found**"


def read_table(path):
    rows = {}
    if not path.is_file():
        return None
    for line in path.read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 4 or not cells[0].startswith("`") and not (len(cells) > 1 and cells[1].startswith("`")):
            continue
        if cells[0].startswith("`"):
            name, rest = cells[0].strip("`"), cells[1:]
        else:
            # the coupled sweep's rows name the component first
            name, rest = cells[0] + "." + cells[1].strip("`"), cells[2:]
        # rest: start, tried, moved, largest, of
        moved = rest[2]
        if moved == "refused":
            rows[name] = ("refused", rest[3])
        elif moved.startswith("0 /"):
            rows[name] = ("none", "")
        else:
            rows[name] = ("moves", f"{moved.split('/')[0].strip()} outputs, up to {rest[3]}")
    return rows


def inactive(crate):
    text = (ROOT / "fmus" / crate / "tests" / "parameter_sweep.rs").read_text()
    body = text[text.index("const INACTIVE"):]
    body = body[: body.index("];")]
    return re.findall(r'\(\s*"([^"]+)",\s*"((?:[^"\\]|\\.)*)"\s*\)', body)


def summary(entries):
    kinds = {e[0] for e in entries}
    if kinds == {"none"}:
        return "moves nothing"
    if kinds == {"refused"}:
        return "refused: " + entries[0][1][:90]
    if kinds == {"moves"}:
        n = [int(e[1].split()[0]) for e in entries]
        return f"moves {min(n)}-{max(n)} outputs" if min(n) != max(n) else f"moves {n[0]} outputs"
    return "; ".join(sorted(kinds))


def build():
    coupled = read_table(SWEEPS / "coupled_table2_hybrid_itae.md")
    out = [BEGIN, ""]
    missing = []
    for model, crate in FMUS:
        rows = read_table(SWEEPS / f"{model}.md")
        if rows is None:
            missing.append(model)
            continue
        reasons = inactive(crate)
        fams = {}
        for name, r in rows.items():
            fams.setdefault(family(name), []).append((name, r))
        comp = "plant" if kind(model) == "plant" else "controller"
        out.append(f"### {model}")
        out.append("")
        out.append(f"{len(rows)} Real parameters in {len(fams)} families; sweep: `cargo test --release -p {crate}-fmu --test parameter_sweep`.")
        out.append("")
        head = "| parameter (family) | n | default experiment, +10 % | " + ("Table 2 (hybrid_itae), +10 % | " if model in ("DualArmDynamics", "HybridImpedanceController") and coupled else "") + "law pinned by | inactive because |"
        out.append(head)
        out.append("|" + " --- |" * (head.count("|") - 1))
        for fam, members in fams.items():
            names = [m[0] for m in members]
            why = sorted({w for p, w in reasons if any(glob(p, n) for n in names)})
            cells = [f"`{fam}`", str(len(members)), summary([m[1] for m in members])]
            if model in ("DualArmDynamics", "HybridImpedanceController") and coupled:
                c = [coupled.get(f"{comp}.{n}") for n in names]
                c = [x for x in c if x]
                cells.append(summary(c) if c else "")
            cells.append(pins(model, fam, names[0]))
            cells.append(" / ".join(why))
            out.append("| " + " | ".join(cells) + " |")
        out.append("")
    if coupled is not None:
        quiet = sorted(n for n, r in coupled.items() if r[0] == "none")
        out.append("### Parameters that move no output in the coupled Table 2 run")
        out.append("")
        out.append("`cargo run --release -p hydroarm --example parameter_sweep -- table2 hybrid_itae target/fmu` "
                   f"({len(coupled)} Real parameters of the plant and the controller): " + (", ".join(f"`{n}`" for n in quiet) if quiet else "none") + ".")
        out.append("")
    out.append(END)
    return "\n".join(out), missing


def main():
    table, missing = build()
    if missing:
        print("no sweep table for " + ", ".join(missing) + " in target/parameter_sweep (run the sweeps first)", file=sys.stderr)
        return 1
    text = DOC.read_text()
    if BEGIN not in text or END not in text:
        print(f"{DOC} has no parameter-table markers", file=sys.stderr)
        return 1
    new = text[: text.index(BEGIN)] + table + text[text.index(END) + len(END):]
    if "--check" in sys.argv:
        if new != text:
            print(f"{DOC} is stale: run python3 scripts/verification_table.py", file=sys.stderr)
            return 1
        return 0
    DOC.write_text(new)
    print(f"wrote {DOC}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
