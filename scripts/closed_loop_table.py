#!/usr/bin/env python3
"""Closed-loop numbers of docs/fmus.md (HybridImpedanceController), from the packaged FMUs (target/fmu, built by
`cargo xtask package`) coupled by fmpy exactly as tests/python/test_closed_loop.py does:

* the default scenario's metrics per mode and arm (the committed values of
  tests/closed_loop_expected.csv, asserted by the tests);
* the sensitivity of the disturbance metric to the gust's ramp;
* the paper's Eq. 15-16 gain preset in the default scenario;
* the virtual-boundary runs (closest approach of the tips).

Usage: python="$(scripts/venv.sh)"; "$python" scripts/closed_loop_table.py [--block NAME]
(the blocks closed-loop-* of docs/fmus.md are written by `scripts/docs.sh`, which runs this).
"""
import math
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "python"))

import numpy as np  # noqa: E402

from closed_loop_sim import ARMS, F_D, force_metrics, run  # noqa: E402

FMU = ROOT / "target" / "fmu"
PLANT, CTRL = FMU / "DualArmDynamics.fmu", FMU / "HybridImpedanceController.fmu"
MODES = ("conventional", "hybrid")
PAPER = {"impedance.K_p.n": 15.0, "impedance.K_p.t": 0.0, "impedance.K_v.n": 200.0, "impedance.K_v.t": 200.0,
         "impedance.K_Fq.n": 0.02, "impedance.K_Fq.t": 1.0, "impedance.K_Ft.n": 0.01, "impedance.K_Ft.t": 1.0}


def fmt_s(x):
    return "never" if math.isnan(x) else f"{x:.3f} s"


def main_table():
    rows = ["| mode, arm | first contact | settling | overshoot | RMS force error [t_c + 0.5 s, 3 s) | gust response |",
            "| --- | --- | --- | --- | --- | --- |"]
    for mode in MODES:
        r = run(PLANT, CTRL, mode)
        for arm in ARMS:
            m = force_metrics(r, arm)
            rows.append(f"| {mode}, {arm.removeprefix('arm_')} | {m['t_c_s']:.3f} s | {fmt_s(m['settling_s'])} | "
                        f"{m['overshoot_pct']:.1f} % | {m['rms_force_N']:.3f} N | {m['gust_response']:.3f} |")
    return "\n".join(rows) + "\n"


def ramp_table():
    cases = [("0.05 s ramps, 0.5 s", {"gust.ramp": 0.05, "gust.duration": 0.5}),
             ("0.25 s ramps, 0.5 s", {"gust.ramp": 0.25, "gust.duration": 0.5}),
             ("1 s ramps, 2 s (default)", {}),
             ("no gust", {"gust.speed": 0.0})]
    rows = ["| gust (0.5 m/s from 3 s) | peak flow acceleration | " + " | ".join(f"{m}, {a.removeprefix('arm_')}" for m in MODES for a in ARMS) + " |",
            "| --- | --- |" + " --- |" * 4]
    for name, reals in cases:
        ramp = reals.get("gust.ramp", 1.0)
        acc = "0" if reals.get("gust.speed") == 0.0 else f"{math.pi * 0.5 / (2 * ramp):.2f} m/s^2"
        vals = []
        for mode in MODES:
            r = run(PLANT, CTRL, mode, t_end=4.1, plant_reals=reals)
            vals += [f"{force_metrics(r, arm)['gust_response']:.3f}" for arm in ARMS]
        rows.append(f"| {name} | {acc} | " + " | ".join(vals) + " |")
    return "\n".join(rows) + "\n"


def paper_table():
    rows = ["| mode, arm | first contact | largest tangential error | mean F_n on [2.5 s, 3 s) |", "| --- | --- | --- | --- |"]
    for mode in MODES:
        r = run(PLANT, CTRL, mode, ctrl_reals=PAPER)
        for arm in ARMS:
            m = force_metrics(r, arm)
            es = np.abs(r[f"ctrl.{arm}.error.s"]).max()
            t, f = r["time"], r[f"{arm}.tip.F_n"]
            late = f[(t >= 2.5) & (t < 3.0)].mean()
            tc = "never" if m is None else f"{m['t_c_s']:.3f} s"
            rows.append(f"| {mode}, {arm.removeprefix('arm_')} | {tc} | {es:.3f} m | {late:.2f} N |")
    return "\n".join(rows) + "\n"


def boundary_table():
    alpha = math.radians(10.0)
    n = (-math.sin(alpha), math.cos(alpha))
    offset = -0.70 * math.cos(alpha) + 0.015
    params = {"boundary.plane[5].n_y": n[0], "boundary.plane[5].n_z": n[1], "boundary.plane[5].offset": offset,
              "boundary.safety_distance": 0.02, "boundary.stiffness": 5000.0}
    rows = ["| base | mode | closest true tip (left / right) | closest in the controller's kinematics | largest F_n |",
            "| --- | --- | --- | --- | --- |"]
    for base, code in (("fixed", 1), ("passive foundation", 2)):
        for mode in MODES:
            r = run(PLANT, CTRL, mode, ctrl_reals=params, ctrl_bools={"boundary.plane[5].enabled": True},
                    plant_ints={"base.mode": code})
            d = [n[0] * r[f"{a}.tip.y"] + n[1] * r[f"{a}.tip.z"] - offset for a in ARMS]
            dc = min(r[f"ctrl.{a}.boundary.distance"].min() for a in ARMS)
            fmax = max(r[f"{a}.tip.F_n"].max() for a in ARMS)
            rows.append(f"| {base} | {mode} | {1e3 * d[0].min():.2f} mm / {1e3 * d[1].min():.2f} mm | {1e3 * dc:.2f} mm | {fmax:.1f} N |")
    return "\n".join(rows) + "\n"


def noisy_sensor_table():
    """The sensor model of tests/python/test_closed_loop.py's noisy-sensor test against the ideal sensor."""
    noisy = {"sensor.noise_std": 0.5, "sensor.bias_n": 0.3, "sensor.bandwidth": 100.0}
    rows = ["| mode, arm | first contact, ideal / noisy sensor | overshoot, ideal / noisy | mean true F_n on [2.5 s, 3 s), ideal / noisy |",
            "| --- | --- | --- | --- |"]
    for mode in MODES:
        ideal, r = run(PLANT, CTRL, mode, t_end=3.0), run(PLANT, CTRL, mode, t_end=3.0, plant_reals=noisy)
        for arm in ARMS:
            m0, m = force_metrics(ideal, arm), force_metrics(r, arm)
            tc = lambda x: "never" if x is None else f"{x['t_c_s']:.3f} s"  # noqa: E731
            ov = lambda x: "n/a" if x is None else f"{x['overshoot_pct']:.1f} %"  # noqa: E731
            late = lambda x: "n/a" if x is None else f"{x['mean_last']:.3f} N"  # noqa: E731
            rows.append(f"| {mode}, {arm.removeprefix('arm_')} | {tc(m0)} / {tc(m)} | {ov(m0)} / {ov(m)} | {late(m0)} / {late(m)} |")
    return "\n".join(rows) + "\n"


TABLES = {"closed-loop-noisy-sensor": lambda: noisy_sensor_table(), "closed-loop-metrics": lambda: main_table(), "closed-loop-gust-ramp": lambda: ramp_table(),
          "closed-loop-paper-preset": lambda: paper_table(), "closed-loop-boundary": lambda: boundary_table()}


def main():
    """`--block NAME` prints that table alone (what scripts/docs.py runs); no argument prints all."""
    args = sys.argv[1:]
    if args[:1] == ["--block"] and len(args) == 2:
        if args[1] not in TABLES:
            sys.exit(f"no table {args[1]!r} (known: {', '.join(TABLES)})")
        sys.stdout.write(TABLES[args[1]]())
        return
    for k, f in TABLES.items():
        print(f"{k}:\n{f()}")


if __name__ == "__main__":
    main()
