//! The figures: every file is a valid PNG of the documented size, the same traces give the
//! same bytes, a missing signal is an error naming it.

use hydroarm_trace::{draw_figures, MetricBar, PlotSpec, Run, Signal, Trace};

const ARMS: [&str; 2] = ["arm_left", "arm_right"];

/// A force step response shaped like a contact: zero until t_c, then F_d (1 - e^{-t/tau}
/// cos) with a bump during the gust; the controller's tangential error decays.
fn trace(gain: f64) -> Trace {
    let mut names = Vec::new();
    for a in ARMS {
        for s in ["tip.contact", "tip.F_n", "tip.y", "tip.z", "tip.v_y", "tip.v_z"] {
            names.push(format!("plant.{a}.{s}"));
        }
        names.push(format!("controller.{a}.error.s"));
    }
    let mut tr = Trace::new(names.iter().map(|n| Signal { name: n.clone(), ..Default::default() }).collect());
    for k in 0..=5000 {
        let t = k as f64 * 1e-3;
        let mut row = Vec::new();
        for (i, _) in ARMS.iter().enumerate() {
            let tc = 0.5 + 0.01 * i as f64;
            let on = t >= tc;
            let u = (t - tc).max(0.0);
            let gust = if (3.0..3.5).contains(&t) { gain * (std::f64::consts::PI * (t - 3.0) / 0.5).sin() } else { 0.0 };
            let f = if on { 10.0 * (1.0 - (-u / 0.1).exp() * (8.0 * u).cos()) + gust } else { 0.0 };
            row.extend([on as u8 as f64, f, 0.5 - 0.2 * u, -0.6 - 0.01 * t, -0.2, -0.01, 0.02 * (-u).exp(), ]);
        }
        tr.push(t, row);
    }
    tr
}

fn spec() -> PlotSpec {
    let bar = |name: &str, unit: &str, c: Option<f64>, h: Option<f64>, pc: f64, ph: f64| MetricBar {
        name: name.into(),
        unit: unit.into(),
        conventional: c,
        hybrid: h,
        paper_conventional: pc,
        paper_hybrid: ph,
    };
    PlotSpec {
        arms: ARMS.iter().map(|s| s.to_string()).collect(),
        f_d: 10.0,
        t_dist: 3.0,
        dist_duration: 0.5,
        metrics: vec![
            bar("settling time", "s", Some(0.39), Some(0.35), 2.0, 1.6),
            bar("force-tracking error", "N", Some(0.068), Some(0.066), 0.25, 0.20),
            bar("overshoot", "%", Some(1.3), Some(2.6), 12.0, 7.0),
            bar("trajectory-tracking error", "m", None, Some(0.01), 0.040, 0.029),
            bar("max. disturbance response", "", Some(1.79), None, 0.65, 0.39),
        ],
    }
}

fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR");
    let be = |i: usize| u32::from_be_bytes(bytes[i..i + 4].try_into().unwrap());
    (be(16), be(20))
}

fn tmp(name: &str) -> std::path::PathBuf {
    std::env::temp_dir().join(format!("hydroarm-plots-{}-{name}", std::process::id()))
}

#[test]
fn figures_exist_with_their_sizes_and_are_deterministic() {
    let (a, b) = (trace(2.0), trace(0.8));
    let runs = [Run { label: "conventional", trace: &a }, Run { label: "hybrid", trace: &b }];
    let (d1, d2) = (tmp("one"), tmp("two"));
    let files = draw_figures(&d1, &runs, &spec()).unwrap();
    let names: Vec<String> = files.iter().map(|p| p.file_name().unwrap().to_string_lossy().into_owned()).collect();
    assert_eq!(
        names,
        ["contact_state.png", "normal_force.png", "tip_position.png", "tip_velocity.png", "tangential_error.png", "gust_response.png", "metrics.png"]
    );
    let sizes = [(1200, 500), (1200, 800), (1200, 800), (1200, 800), (1200, 500), (1200, 500), (1200, 900)];
    let again = draw_figures(&d2, &runs, &spec()).unwrap();
    for ((f, g), size) in files.iter().zip(&again).zip(sizes) {
        let bytes = std::fs::read(f).unwrap();
        println!("{}: {} bytes", f.display(), bytes.len());
        assert_eq!(png_size(&bytes), size, "{}", f.display());
        assert_eq!(bytes, std::fs::read(g).unwrap(), "{} differs between two identical draws", f.display());
        // a drawn figure is not a blank canvas: the compressed image carries lines and text
        assert!(bytes.len() > 15_000, "{}: only {} bytes", f.display(), bytes.len());
    }
    // a different trace gives a different force figure
    let c = trace(4.0);
    let d3 = tmp("three");
    let other = draw_figures(&d3, &[Run { label: "conventional", trace: &c }, runs[1]], &spec()).unwrap();
    assert_ne!(std::fs::read(&files[1]).unwrap(), std::fs::read(&other[1]).unwrap());
    if std::env::var_os("HYDROARM_KEEP_PLOTS").is_none() {
        for d in [d1, d2, d3] {
            std::fs::remove_dir_all(d).unwrap();
        }
    } else {
        println!("kept {}", d1.display());
    }
}

#[test]
fn a_missing_signal_is_named() {
    let mut a = trace(1.0);
    let j = a.index("controller.arm_right.error.s").unwrap();
    a.signals[j].name = "controller.arm_right.error.other".into();
    let d = tmp("missing");
    let e = draw_figures(&d, &[Run { label: "hybrid", trace: &a }], &spec()).unwrap_err();
    assert!(e.contains("controller.arm_right.error.s") && e.contains("hybrid"), "{e}");
    let _ = std::fs::remove_dir_all(d);
}
