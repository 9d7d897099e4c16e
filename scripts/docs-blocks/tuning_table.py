#!/usr/bin/env python3
"""docs blocks of the tuned gains, read from the `# BEGIN tuned <preset>` blocks that
`hydroarm tune --scenario scenarios/<scenario>.toml --write` wrote into the scenario files
(each block's first line records the ITAE objective, its start value and the number of runs)
and the search bounds of the files' `[tuning]` sections. Only the standard library.

  tuning_table.py equal-effort SCENARIO...   the equal-effort presets' tuning, one column per
                                             scenario, and which gains ended on a bound
  tuning_table.py bounds SCENARIO            one paragraph: every tuned gain of the file that
                                             ended on (or within 5 % of) a search bound
"""
import sys

sys.path.insert(0, __import__("os").path.dirname(__file__))
import runs  # noqa: E402

SHORT = {"hybrid.force_pid.K_P": "force `K_P`", "hybrid.force_pid.K_I": "force `K_I`",
         "hybrid.tangential_pid.K_P": "tangential `K_P`", "hybrid.tangential_pid.K_I": "tangential `K_I`",
         "hybrid.tangential_pid.K_D": "tangential `K_D`"}
ROWS = [("impedance `K_p.n`, `K_p.t` (N/m)", "conventional_itae", ["impedance.K_p.n", "impedance.K_p.t"]),
        ("impedance `K_v.n`, `K_v.t` (N s/m)", "conventional_itae", ["impedance.K_v.n", "impedance.K_v.t"]),
        ("impedance `K_Ft.n`", "conventional_itae", ["impedance.K_Ft.n"]),
        ("force PID `K_P`, `K_I`", "hybrid_equal_effort", ["hybrid.force_pid.K_P", "hybrid.force_pid.K_I"]),
        ("tangential PID `K_P`, `K_I`, `K_D`", "hybrid_equal_effort",
         ["hybrid.tangential_pid.K_P", "hybrid.tangential_pid.K_I", "hybrid.tangential_pid.K_D"])]


def gain(value, bounds):
    b = runs.on_bound(value, bounds)
    s = runs.num(value)
    if b in ("lower", "upper"):
        return f"{s} ({b} bound)"
    if b:
        side, r = b
        return f"{s} ({100 * abs(r):.1f} % {'above' if side == 'lower' else 'below'} the {side} bound {runs.num(bounds[0 if side == 'lower' else 1])})"
    return s


def bounded(value, bounds):
    return runs.on_bound(value, bounds) in ("lower", "upper")


def equal_effort(scenarios):
    t = {s: runs.tuned(s) for s in scenarios}
    bnd = {s: runs.tuning_bounds(s) for s in scenarios}
    lines = ["| | " + " | ".join(f"`{s}`" for s in scenarios) + " |", "|" + " --- |" * (1 + len(scenarios))]
    lines.append("| runs, `conventional_itae` + `hybrid_equal_effort` | " +
                 " | ".join(f"{t[s]['conventional_itae']['runs']} + {t[s]['hybrid_equal_effort']['runs']}" for s in scenarios) + " |")
    for p in ("conventional_itae", "hybrid_equal_effort"):
        lines.append(f"| ITAE objective, `{p}`, start -> tuned | " +
                     " | ".join(f"{t[s][p]['start']:.3f} -> {t[s][p]['objective']:.3f}" for s in scenarios) + " |")
    for label, preset, names in ROWS:
        lines.append(f"| {label} | " + " | ".join(", ".join(gain(t[s][preset]["gains"][n], bnd[s][n]) for n in names)
                                                  for s in scenarios) + " |")
    lines.append("")
    notes = []
    for s in scenarios:
        imp = [n for n in ROWS[0][2] + ROWS[1][2] + ROWS[2][2] if bounded(t[s]["conventional_itae"]["gains"][n], bnd[s][n])]
        pid = [n for r in ROWS[3:] for n in r[2]]
        on = [n for n in pid if bounded(t[s]["hybrid_equal_effort"]["gains"][n], bnd[s][n])]
        notes.append(f"`{s}`: {len(imp)} of 5 impedance gains of `conventional_itae`"
                     + (f" ({', '.join('`' + n.removeprefix('impedance.') + '`' for n in imp)})" if imp else "")
                     + f", {len(on)} of {len(pid)} PID gains of `hybrid_equal_effort`"
                     + (f" ({', '.join(SHORT[n] for n in on)})" if on else ""))
    lines.append("Gains on a search bound of `[tuning]`: " + "; ".join(notes) + ".")
    return "\n".join(lines)


def bounds_paragraph(scenario):
    t, bnd = runs.tuned(scenario), runs.tuning_bounds(scenario)
    parts, seen = [], {}
    for preset, block in t.items():
        on = []
        for n, v in block["gains"].items():
            if seen.get(n) == v:
                continue  # the impedance of hybrid_equal_effort: conventional_itae's, listed there
            b = runs.on_bound(v, bnd[n])
            if b in ("lower", "upper"):
                on.append(f"`{n}` = {runs.num(v)} ({b})")
        if preset == "conventional_itae":
            seen.update(block["gains"])
        parts.append(f"`{preset}` " + (", ".join(on) if on else "none"))
    return (f"Tuned gains of `scenarios/{scenario}.toml` that ended on a search bound of its `[tuning]` section: "
            + "; ".join(parts) + ".")


def main(argv):
    if len(argv) >= 2 and argv[0] == "equal-effort":
        print(equal_effort(argv[1:]))
    elif len(argv) == 2 and argv[0] == "bounds":
        print(bounds_paragraph(argv[1]))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
