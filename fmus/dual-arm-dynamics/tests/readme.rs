//! README.md lists every parameter with its default, unit and source, and every input and
//! output: the tables between the `<!-- ...:begin -->` / `<!-- ...:end -->` markers are
//! generated from the variable table. Regenerate them with
//! `UPDATE_README=1 cargo test --release -p dual-arm-dynamics-fmu --test readme`.

use hydroarm_fmi2_export::variables::TypeSpec;
use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_schema::{Causality, Variability};
use DualArmDynamics::Model;

/// Where the default value of a parameter comes from (taken from hydroarm-plant's docs).
fn source(name: &str) -> &'static str {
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
        "water.quadrature_points" => "8 Gauss-Legendre points per link, used only with waves (in a uniform current and gust the strip integral is exact, in closed form)",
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

fn fmt_f64(x: f64) -> String {
    format!("{x}")
}

fn tables() -> (String, String) {
    let iface = Model::interface();
    let mut params = String::from("| name | default | unit | description | source of the default |\n| --- | --- | --- | --- | --- |\n");
    let mut io = String::from("| name | causality | type | unit | description |\n| --- | --- | --- | --- | --- |\n");
    for v in &iface.table.vars {
        let (ty, default, unit) = match &v.ty {
            TypeSpec::Real { start, unit, .. } => ("Real", start.map(fmt_f64).unwrap_or_default(), unit.unwrap_or("")),
            TypeSpec::Integer { start, .. } => ("Integer", start.map(|s| s.to_string()).unwrap_or_default(), ""),
            TypeSpec::Enumeration { start, declared_type } => {
                let item = iface
                    .enumerations
                    .iter()
                    .find(|t| t.name == *declared_type)
                    .and_then(|t| t.enumeration.items.iter().find(|i| Some(i.value) == *start))
                    .map(|i| format!("{} ({})", i.value, i.name))
                    .unwrap_or_default();
                ("Enumeration", item, "")
            }
            TypeSpec::Boolean { start } => ("Boolean", start.map(|s| s.to_string()).unwrap_or_default(), ""),
            TypeSpec::String { start } => ("String", start.clone().unwrap_or_default(), ""),
        };
        match v.causality {
            Causality::Parameter => {
                let src = source(&v.name);
                assert!(!src.is_empty(), "no source for {}", v.name);
                let tunable = if v.variability == Variability::Tunable { " (tunable)" } else { "" };
                params.push_str(&format!("| `{}` | {default} | {unit} | {}{tunable} | {src} |\n", v.name, v.description));
            }
            Causality::Input | Causality::Output => {
                let c = if v.causality == Causality::Input { "input" } else { "output" };
                io.push_str(&format!("| `{}` | {c} | {ty} | {unit} | {} |\n", v.name, v.description));
            }
            _ => {}
        }
    }
    (params, io)
}

fn splice(text: &str, marker: &str, table: &str) -> String {
    let begin = format!("<!-- {marker}:begin -->\n");
    let end = format!("<!-- {marker}:end -->");
    let i = text.find(&begin).unwrap_or_else(|| panic!("README has no {begin:?}")) + begin.len();
    let j = text.find(&end).unwrap_or_else(|| panic!("README has no {end:?}"));
    format!("{}{}{}", &text[..i], table, &text[j..])
}

#[test]
fn readme_tables_match_the_variable_table() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md");
    let text = std::fs::read_to_string(&path).unwrap();
    let (params, io) = tables();
    let fresh = splice(&splice(&text, "parameters", &params), "variables", &io);
    if std::env::var_os("UPDATE_README").is_some() {
        std::fs::write(&path, &fresh).unwrap();
    } else {
        assert!(fresh == text, "README.md tables are stale: rerun with UPDATE_README=1");
    }
}
