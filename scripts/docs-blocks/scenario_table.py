#!/usr/bin/env python3
"""docs blocks of scenario comparisons: runs `hydroarm compare -s SCENARIO --json ...` on the
packaged FMUs for each scenario given and prints one Markdown table of the Table 2 means of
the arms per comparison, conventional / hybrid (improvement where both exist).

  scenario_table.py [--metrics settling_time,force_error,...] [--comparison NAME] SCENARIO...

A scenario is a built-in name or a file (scenarios/<name>.toml). Only the standard library.
"""
import json
import pathlib
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import runs  # noqa: E402  (the compare reports, shared within one scripts/docs.py run)

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = ROOT / "target" / "release" / "hydroarm"
METRICS = {
    "settling_time": ("settling time, s", "{:.3f}"),
    "force_error": ("force error, N", "{:.4f}"),
    "overshoot": ("overshoot, %", "{:.2f}"),
    "trajectory_error": ("trajectory error, m", "{:.2e}"),
    "disturbance_response": ("disturbance response", "{:.4f}"),
}


def value(m, fmt):
    return "n/a" if m.get("value") is None else fmt.format(m["value"])


def main(argv):
    metrics, only, scenarios = list(METRICS), None, []
    it = iter(argv)
    for a in it:
        if a == "--metrics":
            metrics = next(it).split(",")
        elif a == "--comparison":
            only = next(it)
        else:
            scenarios.append(a)
    head = "| scenario | comparison | " + " | ".join(METRICS[k][0] for k in metrics) + " |"
    rows = [head, "|" + " --- |" * (2 + len(metrics))]
    with tempfile.TemporaryDirectory() as tmp:
        for s in scenarios:
            report = runs.compare(s)
            name = pathlib.Path(s).stem
            for c in report["comparisons"]:
                if only and c["name"] != only:
                    continue
                table = {row["metric"]: row for row in c["table"]}
                cells = []
                for k in metrics:
                    fmt = METRICS[k][1]
                    conv, hyb = c["conventional"]["mean"][k], c["hybrid"]["mean"][k]
                    cell = f"{value(conv, fmt)} / {value(hyb, fmt)}"
                    imp = table.get(k, {}).get("improvement", {}).get("value")
                    if imp is not None:
                        cell += f" ({100 * imp:.1f} %)"
                    cells.append(cell)
                rows.append(f"| `{name}` | {c['name']} | " + " | ".join(cells) + " |")
    print("\n".join(rows))
    print()
    print("Means of both arms, conventional / hybrid (improvement `(c - h) / c`); "
          "`n/a`: not computable (see the JSON report's reason).")


if __name__ == "__main__":
    main(sys.argv[1:])
