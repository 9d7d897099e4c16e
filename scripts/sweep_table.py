#!/usr/bin/env python3
"""The README's robustness tables: a `hydroarm sweep` of a scenario's [sweep] table (500
draws of scenarios/table2.toml by default) beside the paper's Table 2 and our nominal run.

  scripts/sweep_table.py            # package the FMUs, build, sweep, print the block
  scripts/sweep_table.py --figures  # ... and copy the figures to docs/figures/sweep_<scenario>_*.png
                                    # (scripts/docs.sh sweep-<scenario> runs this and writes the
                                    # block into docs/robustness.md or docs/flexible-links.md)
  scripts/sweep_table.py --no-run   # format the last result (target/hydroarm/sweep/<scenario>.json)

Options: -s/--scenario (default table2), --draws (default: the file's sweep.draws),
--threads (default: every core). The sweep is resumable: an interrupted run continues from
its checkpoint when the script is started again with the same arguments.
Only the standard library is needed.
"""
import argparse
import json
import pathlib
import shutil
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
BIN = ROOT / "target" / "release" / "hydroarm"


def pct(x):
    return "n/a" if x is None else f"{100 * x:.1f} %"


def fmt_value(v, unit):
    if v is None:
        return "n/a"
    return f"{v:.3g}" + ("" if unit == "1" else f" {unit}")


def losses(c):
    """The draw where the hybrid loses most in each metric (the summary's worst draws)."""
    out = []
    for m in c["metrics"]:
        w = [x for x in (m.get("worst") or []) if x.get("improvement") is not None and x["improvement"] < 0]
        if not w:
            continue
        x = w[0]
        params = ", ".join(f"{k} {v:.3g}" for k, v in x["parameters"].items())
        out.append(f"{m['name']}: draw {x['index']} ({params}), conventional {fmt_value(x['conventional'], m['unit'])}, "
                   f"hybrid {fmt_value(x['hybrid'], m['unit'])}")
    return out


def block(doc, report, command, worst=False):
    h, s = doc["header"], doc["summary"]
    lines = [f"{s['draws']} draws of `{h['scenario']}` (seed {h['seed']}, {len(h['parameters'])} drawn parameters), "
             f"{s['ok']} ran, {s['failed']} failed; command: `{command}`.", ""]
    nominal = {c["name"]: c for c in report["comparisons"]} if report else {}
    for c in s["comparisons"]:
        lines += [f"**{c['name']}** ({c['conventional']} against {c['hybrid']}):", "",
                  "| metric | paper conv. / hybrid | paper impr. | ours, nominal run | sweep: median impr. [5 %, 95 %] | mean impr. [95 % CI] | hybrid wins |",
                  "| --- | --- | --- | --- | --- | --- | --- |"]
        rows = {r["metric"]: r for r in nominal.get(c["name"], {}).get("table", [])}
        outside, against = [], []
        for m in c["metrics"]:
            i = m["improvement"]
            nom = rows.get(m["metric"], {}).get("improvement", {}).get("value")
            med = "n/a" if i is None else f"{pct(i['median'])} [{pct(i['p5'])}, {pct(i['p95'])}]"
            mean = "n/a" if i is None else f"{pct(i['mean'])} [{pct(i['mean_ci95'][0])}, {pct(i['mean_ci95'][1])}]"
            wins = "n/a" if m["win_fraction"] is None else f"{pct(m['win_fraction'])} ({m['hybrid_wins']} of {m['compared']})"
            p = m["paper"]
            unit = "" if m["unit"] == "1" else f" {m['unit']}"
            lines.append(f"| {m['name']} | {p['conventional']:g} / {p['hybrid']:g}{unit} | {pct(p['improvement'])} | "
                         f"{pct(nom)} | {med} | {mean} | {wins} |")
            if i is not None and nom is not None and not (i["p5"] <= nom <= i["p95"]):
                outside.append(f"{m['name']} ({pct(nom)})")
            if i is not None and (p["improvement"] > 0) != (i["median"] > 0):
                against.append(m["name"])
        lines.append("")
        notes = []
        if outside:
            notes.append("the nominal run's improvement lies outside the sweep's 5-95 % range for " + ", ".join(outside))
        if against:
            notes.append("the sweep's median improvement has the opposite sign of the paper's for " + ", ".join(against))
        if notes:
            lines += ["In this comparison " + "; ".join(notes) + ".", ""]
        if worst and losses(c):
            lines += ["The draw where the hybrid loses most, per metric (`hydroarm sweep -s " + h["scenario"]
                      + " --draw I` reruns one): " + "; ".join(losses(c)) + ".", ""]
    return "\n".join(lines)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("-s", "--scenario", default="table2")
    p.add_argument("--draws", type=int)
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--figures", action="store_true")
    p.add_argument("--no-run", action="store_true")
    p.add_argument("--worst", action="store_true", help="list the draw where the hybrid loses most, per metric")
    a = p.parse_args()
    name = pathlib.Path(a.scenario).stem
    out = ROOT / "target" / "hydroarm" / "sweep" / f"{name}.json"
    plots = ROOT / "target" / "hydroarm" / "sweep" / name
    report = ROOT / "target" / "hydroarm" / "sweep" / f"{name}.nominal.json"
    command = f"hydroarm sweep -s {a.scenario}" + (f" --draws {a.draws}" if a.draws else "")
    if not a.no_run:
        subprocess.run(["cargo", "xtask", "package"], cwd=ROOT, check=True, stdout=sys.stderr)
        subprocess.run(["cargo", "build", "--release", "--quiet", "-p", "hydroarm"], cwd=ROOT, check=True, stdout=sys.stderr)
        if out.exists():
            out.unlink()
        cmd = [str(BIN), "sweep", "-s", a.scenario, "--out", str(out), "--plots", str(plots), "--threads", str(a.threads)]
        if a.draws:
            cmd += ["--draws", str(a.draws)]
        subprocess.run(cmd, cwd=ROOT, check=True, stdout=sys.stderr)
        subprocess.run([str(BIN), "compare", "-s", a.scenario, "--json", str(report), "--out", str(plots / "nominal")],
                       cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    doc = json.loads(out.read_text())
    nominal = json.loads(report.read_text()) if report.exists() else None
    text = block(doc, nominal, command, a.worst)
    print(text)
    if a.figures:
        figures = ROOT / "docs" / "figures"
        shutil.copyfile(plots / "win_fraction.png", figures / f"sweep_{name}_win_fraction.png")
        for c in doc["summary"]["comparisons"]:
            slug = "".join(ch if ch.isalnum() or ch == "-" else "_" for ch in c["name"])
            shutil.copyfile(plots / slug / "improvement.png", figures / f"sweep_{name}_{slug}_improvement.png")
        print(f"figures copied into {figures}", file=sys.stderr)


if __name__ == "__main__":
    main()
