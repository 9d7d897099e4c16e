//! LinkHydrodynamics through its C ABI against closed forms of the Morison strip drag and
//! skin friction (written out here from DNV-RP-C205 Sec. 6.2, every parameter set in the
//! test), and its sampling: the outputs after `fmi2DoStep(t_k)` are the wrench of the inputs
//! and the water at `t_k`.

use hydroarm_fmi2_export::FmuModel;
use hydroarm_fmi2_import::{Instance, Library};
use std::f64::consts::PI;
use LinkHydrodynamics::Model;

const RHO: f64 = 1000.0;
const L: f64 = 0.5;
const D: f64 = 0.1;
const CD: f64 = 1.1;
const CF: f64 = 0.01;

fn vr(name: &str) -> u32 {
    Model::interface().table.by_name(name).unwrap_or_else(|| panic!("no variable {name}")).0 .0
}

fn library() -> Library {
    Library::load(&hydroarm_fmi2_import::built_library("LinkHydrodynamics"), "").unwrap()
}

const LINK: &str = "arm_left.link[2]";

/// An instance with the test's link and water, no gust; `extra` start values on top.
fn instance<'a>(lib: &'a Library, extra: &[(&str, f64)]) -> Instance<'a> {
    let inst = Instance::new(&lib.api, "law", &Model::interface().guid, None, false).unwrap();
    let mut starts = vec![("water.rho", RHO), ("gust.speed", 0.0), ("arm_left.link[2].L", L), ("arm_left.link[2].D", D), ("arm_left.link[2].C_d", CD), ("arm_left.link[2].C_f", CF)];
    starts.extend_from_slice(extra);
    for (n, v) in starts {
        inst.set_real(&[vr(n)], &[v]).unwrap();
    }
    inst.initialize(0.0, None).unwrap();
    inst
}

fn set_kinematics(inst: &Instance, k: [f64; 6]) {
    let names: Vec<u32> = ["y", "z", "phi", "v_y", "v_z", "omega"].iter().map(|s| vr(&format!("{LINK}.{s}"))).collect();
    inst.set_real(&names, &k).unwrap();
}

fn wrench(inst: &Instance) -> [f64; 3] {
    let w = inst.get_real(&[vr(&format!("{LINK}.wrench.F_y")), vr(&format!("{LINK}.wrench.F_z")), vr(&format!("{LINK}.wrench.M_x"))]).unwrap();
    [w[0], w[1], w[2]]
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    println!("{what}: {a:.12e} vs closed form {b:.12e}");
    assert!((a - b).abs() <= tol * b.abs().max(1e-12), "{what}: {a} vs {b}");
}

#[test]
fn link_at_rest_in_a_uniform_current_feels_normal_drag_and_skin_friction() {
    let lib = library();
    // Current (u_y, u_z) on a link at phi = 0.3 rad.
    let (uy, uz, phi) = (0.4, -0.25, 0.3);
    let inst = instance(&lib, &[]);
    inst.set_real(&[vr("water.current.v_y"), vr("water.current.v_z")], &[uy, uz]).unwrap();
    set_kinematics(&inst, [0.2, -0.4, phi, 0.0, 0.0, 0.0]);
    inst.do_step(0.0, 1e-3).unwrap();
    let [fy, fz, mx] = wrench(&inst);
    let (a, n) = ((phi.sin(), phi.cos()), (phi.cos(), -phi.sin()));
    // relative velocity of every strip: -u
    let (vn, vt) = (-(uy * n.0 + uz * n.1), -(uy * a.0 + uz * a.1));
    let fn_ = -0.5 * RHO * CD * D * vn.abs() * vn * L;
    let ft = -0.5 * RHO * CF * PI * D * vt.abs() * vt * L;
    close(fy, fn_ * n.0 + ft * a.0, 1e-12, "F_y");
    close(fz, fn_ * n.1 + ft * a.1, 1e-12, "F_z");
    // uniform load: no moment about the mid-length point
    println!("M_x {mx:e}");
    assert!(mx.abs() < 1e-12 * fn_.abs(), "M_x = {mx}");
}

#[test]
fn rotating_link_in_still_water_feels_a_drag_moment_and_no_force() {
    let lib = library();
    // omega about the mid-length point: the strip at offset s moves normal to the link at
    // -omega s along n = (cos phi, -sin phi) (v = omega (r_z, -r_y), r = s a), so
    // f(s) = cn |omega s| omega s n and M_phi = int s (a x f) = -cn |omega| omega 2 (L/2)^4 / 4.
    // The integrand |s|^3 has a kink at s = 0, where v_n changes sign: in still water the FMU
    // integrates exactly (split at the root), as the plant does; water.quadrature_points
    // (set to 64 here) applies only with waves.
    let (phi, omega) = (-0.7, 1.5);
    let inst = Instance::new(&lib.api, "rot", &Model::interface().guid, None, false).unwrap();
    for (n, v) in [("water.rho", RHO), ("gust.speed", 0.0), ("arm_left.link[2].L", L), ("arm_left.link[2].D", D), ("arm_left.link[2].C_d", CD), ("arm_left.link[2].C_f", CF)] {
        inst.set_real(&[vr(n)], &[v]).unwrap();
    }
    inst.set_integer(&[vr("water.quadrature_points")], &[64]).unwrap();
    inst.initialize(0.0, None).unwrap();
    set_kinematics(&inst, [0.0, -0.3, phi, 0.0, 0.0, omega]);
    inst.do_step(0.0, 1e-3).unwrap();
    let [fy, fz, mx] = wrench(&inst);
    let cn = 0.5 * RHO * CD * D;
    let m_phi = -cn * omega.abs() * omega * 2.0 * (L / 2.0).powi(4) / 4.0;
    println!("F = ({fy:e}, {fz:e})");
    assert!(fy.abs() < 1e-12 && fz.abs() < 1e-12);
    // the 64-point rule was off by 1.6e-7 here; the closed form agrees to rounding
    close(mx, -m_phi, 1e-13, "M_x");
}

#[test]
fn outputs_are_the_sample_at_the_step_start_in_the_gust() {
    let lib = library();
    // A gust from t = 0 with 1 s ramps and a 3 s duration: full speed U from t = 1 s to 2 s,
    // at t = 0.5 s half of it ((1 - cos(pi/2)) / 2).
    let u = 0.6;
    let inst = instance(&lib, &[("gust.speed", u), ("gust.onset", 0.0), ("gust.ramp", 1.0), ("gust.duration", 3.0), ("gust.direction", 0.0)]);
    let phi = 0.0; // link along +Z: the +Y gust is normal to it
    set_kinematics(&inst, [0.0, -0.5, phi, 0.0, 0.0, 0.0]);
    let h = 1e-3;
    let drag = |speed: f64| 0.5 * RHO * CD * D * speed * speed * L;
    for k in 0..=1000 {
        if k == 500 {
            inst.do_step(k as f64 * h, h).unwrap();
            // the sample of t = 0.5 s
            let held = wrench(&inst)[0];
            close(held, drag(0.5 * u), 1e-9, "F_y at 0.5 s");
            // inputs set after the step do not move the held outputs
            set_kinematics(&inst, [0.0, -0.5, phi, 10.0, 0.0, 0.0]);
            assert_eq!(wrench(&inst)[0].to_bits(), held.to_bits(), "the held sample changed with an input");
            set_kinematics(&inst, [0.0, -0.5, phi, 0.0, 0.0, 0.0]);
        } else {
            inst.do_step(k as f64 * h, h).unwrap();
        }
    }
    close(wrench(&inst)[0], drag(u), 1e-12, "F_y at 1.0 s");
}
