#!/usr/bin/env python3
"""docs block claims-answer: for each of the paper's five Table 2 claims, what `hydroarm compare`
on the default scenario finds, per comparison of the scenario (from its JSON report)."""
import json
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = ROOT / "target" / "release" / "hydroarm"

with tempfile.TemporaryDirectory() as tmp:
    out = pathlib.Path(tmp) / "report.json"
    subprocess.run([str(BIN), "compare", "--json", str(out), "--out", tmp], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    report = json.loads(out.read_text())

claims = {}
for c in report["comparisons"]:
    for row in c["table"]:
        claims.setdefault((row["metric"], row["name"], row["paper_improvement"]), []).append((c["name"], row["verdict"]))
print("| the paper's claim (hybrid better than conventional) | " + " | ".join(c["name"] for c in report["comparisons"]) + " |")
print("|" + " --- |" * (1 + len(report["comparisons"])))
for (metric, name, paper), verdicts in claims.items():
    print(f"| {name} (paper: {100 * paper:.1f} % better) | " + " | ".join(v for _, v in verdicts) + " |")
