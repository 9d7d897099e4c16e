#!/usr/bin/env python3
"""docs blocks of docs/calibration.md.

`calibrated.py` (block paper-calibrated): runs `hydroarm compare -s paper_calibrated`
on the packaged FMUs and prints the conventional controller's (C0, the preset `conventional`)
five Table 2 values, the mean of the arms and per arm, beside the paper's conventional column
with the deviation and whether it is within the calibration's 10 %; then the table2
scenario's for contrast.

`calibrated.py --values` (block paper-calibrated-values): the free quantities of
scenarios/paper_calibrated.toml's [calibration] table with their bounds, table2's value and the
calibrated value written by `hydroarm calibrate --write` (read from the file), and where in its
range the calibrated value sits. Only the standard library.
"""
import math
import tomllib
import json
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = ROOT / "target" / "release" / "hydroarm"
# key, label, paper's conventional value (crates/harness/src/metrics.rs TABLE2), format
METRICS = [
    ("settling_time", "settling time, s", 2.00, "{:.3f}"),
    ("force_error", "force-tracking error, N", 0.25, "{:.4f}"),
    ("overshoot", "overshoot, %", 12.0, "{:.2f}"),
    ("trajectory_error", "trajectory-tracking error, m", 0.040, "{:.4f}"),
    ("disturbance_response", "max disturbance response", 0.65, "{:.4f}"),
]
TOLERANCE = 0.10


def conventional(scenario, tmp):
    out = pathlib.Path(tmp) / f"{scenario}.json"
    r = subprocess.run([str(BIN), "compare", "-s", scenario, "--json", str(out), "--out", str(pathlib.Path(tmp) / scenario)],
                       cwd=ROOT, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"hydroarm compare -s {scenario} exited with {r.returncode}:\n{r.stdout[-2000:]}{r.stderr[-2000:]}")
    report = json.loads(out.read_text())
    for c in report["comparisons"]:
        if c["conventional"]["preset"] == "conventional":
            return c["conventional"]
    sys.exit(f"{scenario}: no comparison with the preset conventional")


def fmt(m, f):
    return "n/a" if m.get("value") is None else f.format(m["value"])


def main():
    with tempfile.TemporaryDirectory() as tmp:
        cal, t2 = conventional("paper_calibrated", tmp), conventional("table2", tmp)
    # The report flattens the arms into the controller's object, beside "mean".
    arms = [k for k, v in cal.items() if k != "mean" and isinstance(v, dict) and "settling_time" in v]
    print("| metric | paper | paper_calibrated C0 (mean) | deviation | within 10 % | " + " | ".join(arms) + " | table2 C0 (mean) |")
    print("| --- |" + " --- |" * (5 + len(arms)))
    for key, label, paper, f in METRICS:
        m = cal["mean"][key]
        v = m.get("value")
        dev = "n/a" if v is None else f"{100 * (v / paper - 1):+.1f} %"
        ok = "n/a" if v is None else ("yes" if abs(v / paper - 1) <= TOLERANCE else "**no**")
        per_arm = " | ".join(fmt(a[key], f) for a in (cal[k] for k in arms))
        print(f"| {label} | {paper:g} | {fmt(m, f)} | {dev} | {ok} | {per_arm} | {fmt(t2['mean'][key], f)} |")


def values():
    cal = tomllib.loads((ROOT / "scenarios" / "paper_calibrated.toml").read_text())
    base = tomllib.loads((ROOT / "scenarios" / "table2.toml").read_text())
    spec = cal["calibration"]
    preset = spec["preset"]

    def lookup(doc, comp, var, presets):
        if presets:
            v = doc.get("presets", {}).get(preset, {}).get("parameters", {}).get(var)
        else:
            v = doc.get("components", {}).get(comp, {}).get("parameters", {}).get(var)
        return None if v is None else float(v["value"])

    print("| free quantity | min | max | table2 | calibrated | position in the range |")
    print("| --- | --- | --- | --- | --- | --- |")
    for p in spec["parameters"]:
        comp, var = p["name"].split(".", 1)
        lo, hi = p["min"], p["max"]
        log = p.get("scale", "log" if lo > 0 else "linear") == "log"
        t2 = lookup(base, comp, var, p.get("presets"))
        x = lookup(cal, comp, var, p.get("presets"))
        if x is None:
            sys.exit(f"{p['name']}: no calibrated value in scenarios/paper_calibrated.toml (run hydroarm calibrate --write)")
        u = (math.log(x) - math.log(lo)) / (math.log(hi) - math.log(lo)) if log else (x - lo) / (hi - lo)
        where = "on the lower bound" if u <= 1e-9 else "on the upper bound" if u >= 1 - 1e-9 else f"{100 * u:.0f} %" + (" (log)" if log else "")
        print(f"| `{p['name']}` | {lo:g} | {hi:g} | {'n/a' if t2 is None else f'{t2:g}'} | {x:.4g} | {where} |")


if __name__ == "__main__":
    values() if sys.argv[1:] == ["--values"] else main()
