"""Shared by the docs-block scripts: `hydroarm compare` and `hydroarm run` on the packaged
FMUs (target/fmu) with the release harness (target/release/hydroarm), and the tuned blocks
of the scenario files. Only the standard library.

Within one `scripts/docs.py` run (which sets HYDROARM_DOCS_CACHE to a fresh temporary
directory), a compare report is computed once per scenario text and reused by every block
that needs it; the runs are deterministic, so this changes no number. Without the variable
every call runs the harness.
"""
import hashlib
import json
import math
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import tomllib

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = ROOT / "target" / "release" / "hydroarm"
METRICS = ("settling_time", "force_error", "overshoot", "trajectory_error", "disturbance_response")


def _key(*parts):
    h = hashlib.sha256()
    for p in parts:
        h.update(p.encode() + b"\0")
    return h.hexdigest()[:20]


def compare(scenario, text=None):
    """The JSON report of `hydroarm compare -s SCENARIO` (a built-in name or a file); with
    `text`, the scenario is that TOML text (written to a temporary file named SCENARIO.toml)."""
    cache = os.environ.get("HYDROARM_DOCS_CACHE")
    path = None
    if cache:
        src = text if text is not None else (ROOT / scenario).read_text() if (ROOT / scenario).is_file() else scenario
        path = pathlib.Path(cache) / f"compare-{_key(scenario, src)}.json"
        if path.exists():
            return json.loads(path.read_text())
    with tempfile.TemporaryDirectory() as tmp:
        arg = scenario
        if text is not None:
            arg = str(pathlib.Path(tmp) / f"{pathlib.Path(scenario).stem}.toml")
            pathlib.Path(arg).write_text(text)
        out = pathlib.Path(tmp) / "report.json"
        r = subprocess.run([str(BIN), "compare", "-s", arg, "--json", str(out), "--out", str(pathlib.Path(tmp) / "plots")],
                           cwd=ROOT, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"hydroarm compare -s {scenario} exited with {r.returncode}:\n{r.stdout[-2000:]}{r.stderr[-2000:]}")
        report = json.loads(out.read_text())
    if path:
        path.write_text(json.dumps(report))
    return report


def comparison(report, name):
    for c in report["comparisons"]:
        if c["name"] == name:
            return c
    sys.exit(f"no comparison {name!r} in the report of {report.get('scenario')}")


def mean(c, side, metric):
    """A comparison's mean-of-arms value of `metric` for side conventional/hybrid (None: n/a)."""
    return c[side]["mean"][metric].get("value")


def arm(c, side, a, metric):
    return c[side][a][metric].get("value")


def improvement(c, metric):
    for row in c["table"]:
        if row["metric"] == metric:
            return row.get("improvement", {}).get("value")
    return None


def run_csv(scenario, preset):
    """`hydroarm run -s SCENARIO -p PRESET --csv FILE`: the recorded signals as {name: [floats]}."""
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "run.csv"
        r = subprocess.run([str(BIN), "run", "-s", scenario, "-p", preset, "--csv", str(out)], cwd=ROOT,
                           capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"hydroarm run -s {scenario} -p {preset} exited with {r.returncode}:\n{r.stdout[-2000:]}{r.stderr[-2000:]}")
        lines = out.read_text().splitlines()
    head = lines[0].split(",")
    cols = list(zip(*(map(float, l.split(",")) for l in lines[1:])))
    return dict(zip(head, cols))


TUNED = re.compile(r"^# BEGIN tuned (\S+)\n(.*?)^# END tuned \1$", re.M | re.S)
WRITTEN = re.compile(r"ITAE objective ([0-9.eE+-]+) \(start ([0-9.eE+-]+)\), (\d+) runs")


def tuned(scenario):
    """{preset: {"objective", "start", "runs", "gains": {name: value}}} of the `# BEGIN tuned`
    blocks of scenarios/<scenario>.toml (what `hydroarm tune --write` wrote; the ablation
    rungs' blocks, written by `hydroarm ablation tune` on another cost, are docs/ablation.md's)."""
    text = (ROOT / "scenarios" / f"{scenario}.toml").read_text()
    out = {}
    for m in TUNED.finditer(text):
        body = m.group(2)
        if "hydroarm ablation tune" in body.split("\n", 2)[0] + body.split("\n", 2)[1]:
            continue
        w = WRITTEN.search(body)
        if not w:
            sys.exit(f"scenarios/{scenario}.toml: tuned block {m.group(1)} has no 'ITAE objective ... runs' line")
        gains = tomllib.loads(body)
        out[m.group(1)] = {"objective": float(w.group(1)), "start": float(w.group(2)), "runs": int(w.group(3)),
                           "gains": {k: v["value"] for k, v in gains.items()}}
    return out


def tuning_bounds(scenario):
    """{gain: (min, max)} of the scenario's [tuning] section (table2's when a file extends it
    without one)."""
    t = tomllib.loads((ROOT / "scenarios" / f"{scenario}.toml").read_text())
    if "tuning" not in t:
        base = t.get("extends")
        if not base:
            sys.exit(f"scenarios/{scenario}.toml has no [tuning] and extends nothing")
        return tuning_bounds(base)
    return {g["name"]: (g["min"], g["max"]) for part in ("hybrid_pid", "impedance") for g in t["tuning"].get(part, [])}


def on_bound(value, bounds, near=0.05):
    """'lower' / 'upper' when `value` is on a bound (to 1e-9 relative), ('lower', r) / ('upper', r)
    when within `near` relative of one, else None."""
    lo, hi = bounds
    for side, b in (("lower", lo), ("upper", hi)):
        r = abs(math.log(value / b))
        if r < 1e-9:
            return side
        if r < near:
            return (side, value / b - 1)
    return None


def num(v):
    """A gain or objective for the docs: 3 significant digits, thousands grouped."""
    if v == 0:
        return "0"
    a = abs(v)
    if a >= 1000:
        return f"{round(v):,}".replace(",", " ")
    return f"{v:.3g}"
