mod common;
use common::*;
use hydroarm_control::*;

#[test]
#[ignore]
fn explore() {
    for (name, mode, imp) in [
        ("conv-eng", Mode::Conventional, ImpedanceParams::default()),
        ("hyb-eng", Mode::Hybrid, ImpedanceParams::default()),
        ("conv-paper", Mode::Conventional, ImpedanceParams::paper()),
        ("hyb-paper", Mode::Hybrid, ImpedanceParams::paper()),
    ] {
        let world = World::floor(-0.70, 0.0);
        let mut p = ControllerParams::default();
        p.mode = mode;
        p.impedance = imp;
        p.surface = world.surface.clone();
        let plant = [TwoLink::brief(-std::f64::consts::FRAC_PI_2), TwoLink::brief(std::f64::consts::FRAC_PI_2)];
        let mut nominal = plant.clone();
        for n in nominal.iter_mut() { n.m = [2.2, 2.2]; n.c = [2.0, 2.0]; }
        let mut c = Controller::new(p, nominal[0].clone(), nominal[1].clone()).unwrap();
        let log = simulate(&mut c, &plant, &world, initial_q(), 4.0, true);
        let f = &log.fn_[0];
        let tc = f.iter().position(|x| *x > 0.0).unwrap();
        let peak = f[tc..].iter().cloned().fold(0.0, f64::max);
        let st = settling(&log, 0, 10.0, 4.0);
        let late: Vec<f64> = f[tc + 500..].iter().map(|x| x - 10.0).collect();
        let et: Vec<f64> = log.out[tc..].iter().map(|o| o.left.err_tangential).collect();
        println!("{name}: tc={:.3} peak={peak:.2} settle={st:?} rmsF={:.4} rmsT={:.5} final={:.3} tipz={:.4}", log.t[tc], rms(&late), rms(&et), f.last().unwrap(), log.tip[0].last().unwrap()[1]);
        for k in (0..4000).step_by(200) { print!("{:.2} ", f[k]); }
        println!();
    }
}
