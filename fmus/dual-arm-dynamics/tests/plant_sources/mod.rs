//! Where the default value of each parameter of the `DualArmDynamics` source comes from
//! (taken from hydroarm-plant's docs), for the README tables of `DualArmDynamics`,
//! `DualArmDynamics3` and `DualArmDynamicsFlexible` (their `tests/readme.rs` include this
//! file).
#![allow(dead_code)]

/// Where the default value of a parameter comes from (taken from hydroarm-plant's docs).
pub fn source(name: &str) -> &'static str {
    let leaf = name.rsplit('.').next().unwrap();
    let has = |s: &str| name.contains(s);
    if has(".link[") {
        return match leaf {
            "L" | "D" => "hydroarm's Table 2 scenario (our choice: a compact work-class arm, 0.40 m x 0.08 m links)",
            "m" => "hydroarm's Table 2 scenario (our choice: 2.0 kg per link against 2.06 kg of displaced water, slightly buoyant as real arms are trimmed)",
            "com" | "cob" => "uniform link: mid-length",
            "I" => "solid cylinder about a transverse axis, m (3 R^2 + L^2) / 12",
            "C_a" => "DNV-RP-C205 Table A-2, finite circular cylinder: 0.96 at L/D = 9 (1.0 for the infinite cylinder, Table A-1), for the effective L/D = 10 of a link with one free end (the joint end is closed by the neighbour, image principle: twice the length); same end condition as C_d",
            "C_d" => "1.2 (DNV-RP-C205 Fig. 6-6, smooth cylinder, subcritical Re = 1.6e4) x 0.68 finite-length factor of DNV-RP-C205 Table 6-2 (after Hoerner, Fluid-Dynamic Drag Ch. 3) for the effective L/D = 10 of a link with one free end (image principle: twice the length); same end condition as C_a",
            "C_f" => "laminar flat-plate skin friction 1.328/sqrt(Re_L) at Re_L = 8e4 (Blasius)",
            "EI" => "aluminium tube: E = 70 GPa, 80 mm outside and 63.6 mm inside (2.0 kg over 0.40 m at 2700 kg/m^3), I = pi (D^4 - d^4) / 64 = 1.209e-6 m^4 (first clamped-free bending mode 455 Hz in vacuum)",
            "damping_ratio" => "2 % structural damping of the first bending mode, the order of a bolted metal structure (our choice); Kelvin-Voigt, higher modes more damped",
            "hub_inertia" => "hydroarm-plant DEFAULT_HUB_INERTIA: joint flange and reflected rotor, 5 % of the link's own inertia about its joint (our choice)",
            _ => "",
        };
    }
    if has(".joint[") {
        return "order of magnitude of a sealed geared joint (our choice)";
    }
    if has(".q_start[") {
        return "hydroarm-plant posture_at_gap: the bent posture whose tip is INITIAL_GAP = 0.05 m above the default surface, so that the Eq. (20) approach makes contact near t = 0.5 s (recompute if you move the surface)";
    }
    if has(".qd_start[") {
        return "at rest";
    }
    if name.starts_with("arm_") {
        return match leaf {
            "r" => "hydroarm's Table 2 scenario (our choice: two arms side by side, shoulders +-0.15 m from the base centre)",
            "beta" => "shoulders on the base's horizontal axis (left -pi/2, right +pi/2), paper Eq. (11)-(12)",
            _ => "",
        };
    }
    match name {
        "water.rho" | "g" => "sea water, 1025 kg/m^3 (typical at salinity 35 and 10-20 deg C); gravity 9.81 m/s^2",
        "water.enabled" => "underwater arm",
        n if n.starts_with("water.") && n.ends_with(".enabled") => "every link force family on: the plant's own hydrodynamics; switch one off to supply it through the link wrench inputs (README, Coupling your own hydrodynamics)",
        "water.quadrature_points" => "0: with waves the strip law linearised about each link's mid-length, in closed form (error (k L)^2/8 of the orbital velocity, crates/plant/tests/linearised.rs); in a uniform current and gust the strip integral is exact, in closed form",
        n if n.starts_with("wave.") => "waves off by default; when enabled T = 6 s, 50 m depth, mean surface 10 m above the base (our choice); linear Airy theory (Dean & Dalrymple, Water Wave Mechanics Ch. 3-4; DNV-RP-C205 Sec. 3.2)",
        "gust.onset" => "hydroarm's Table 2 scenario (our choice: after the force has settled, so that the paper's 'maximum disturbance response' is measured on [3 s, 4 s])",
        "gust.duration" | "gust.ramp" => "1 s raised-cosine ramps up and down: peak flow acceleration pi U / (2 ramp) = 0.79 m/s^2, that of a 0.5 m/s fluctuation at the shortest period (4 s) of the tidal turbulence measured by Kim & Hong 2014 (J. Korean Soc. Fish. Ocean Technol. 50(4) 435-446: 0.1-0.6 m/s amplitudes, 4-10 s periods); at least 1 ms (MIN_GUST_RAMP) so that a gust keeps its inertial impulse",
        "gust.speed" => "hydroarm's Table 2 scenario (our choice: 0.5 m/s, within the 0.1-0.6 m/s fluctuation amplitudes measured by Kim & Hong 2014)",
        "gust.direction" => "horizontal, along +Y (our choice)",
        "contact.enabled" => "Table 2 scenario: contact on",
        "surface.tilt" => "paper Sec. 4.2 and 5: a moving, tilted surface; 10 deg is our choice",
        "surface.offset" => "puts both shoulders (0.72 m and 0.66 m from the tilted line) within the 0.80 m reach of the arms",
        "surface.v_n" => "surface moves along itself only",
        "surface.v_t" => "paper Sec. 5: planar surface moving at -0.2 m/s",
        "contact.K_e" => "hydroarm's Table 2 scenario (our choice: 1e4 N/m, a fouled steel surface with compliance; stiffer values stay stable)",
        "contact.lambda" => "Hunt & Crossley (1975); 3 s/m gives about 10 % of critical damping at the 10 N static load (our choice, 'small damping')",
        "contact.mu" => "hydroarm's Table 2 scenario (our choice: 0.3, steel on fouled steel in water)",
        "contact.v_eps" => "smoothing of the Coulomb friction (our choice)",
        n if n.starts_with("sensor.") => "ideal sensor by default (no filter, bias or noise); seed for reproducible noise",
        "base.mode" => "paper Fig. 2 and Sec. 5.1: a passive foundation, which couples the arms",
        "base.y_start" | "base.z_start" | "base.psi_start" => "base at the world origin",
        "base.foundation.mass" | "base.foundation.K_y" | "base.foundation.K_z" | "base.foundation.R_y" | "base.foundation.R_z" => {
            "paper Sec. 5.1 (foundation M_p, K_p, R_p, values not printed); hydroarm's Table 2 scenario (our choice: 30 kg, 2e4 N/m, 500 N s/m, a soft mount that couples the arms visibly)"
        }
        "base.foundation.inertia" => "a 30 kg, 0.4 m x 0.4 m block, m (a^2 + b^2) / 12 (our choice)",
        "base.foundation.K_psi" => "about 2 k r^2 at the shoulders (our choice)",
        "base.foundation.R_psi" => "a damping ratio similar to the translations, about 0.3 (our choice)",
        "base.floating.added_y" | "base.floating.added_z" | "base.floating.added_psi" => {
            "about 0.5 and 1.0 of the displaced mass for a box-like frame, DNV-RP-C205 Table A-2 order of magnitude"
        }
        "base.floating.drag_quadratic_y" | "base.floating.drag_quadratic_z" => "0.5 rho C_d A with C_d = 1, A = 0.16 m^2",
        n if n.starts_with("base.floating.volume") => "neutral trim of vehicle + arms",
        n if n.starts_with("base.floating.") => "plausible 30 kg mini-ROV frame (our choice)",
        n if n.starts_with("solver.") => "hydroarm-plant defaults: tight enough for the 1e-3 energy-balance and step-halving checks",
        _ => "",
    }
}
