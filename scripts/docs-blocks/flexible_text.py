#!/usr/bin/env python3
"""docs blocks of docs/flexible-links.md that state in prose what `hydroarm compare` gives on
the flexible scenarios (from the JSON reports of the packaged FMUs; only the standard library):

  flexible_text.py protocol       the paper protocol on three links and the flexible arms
  flexible_text.py limit-cycle    the unfiltered soft arm's torque and hub rate (hydroarm run --csv)
  flexible_text.py cutoff         the rate filter's cutoff on flexible_soft, and on the rigid plant
  flexible_text.py equal-effort   the re-tuned equal-effort gains on the flexible arms
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import runs  # noqa: E402

NAMES = {"settling_time": "settling", "force_error": "force error", "overshoot": "overshoot",
         "trajectory_error": "trajectory error", "disturbance_response": "disturbance response"}
UNITS = {"settling_time": ("s", 3), "force_error": ("N", 4), "overshoot": ("%", 2),
         "trajectory_error": ("m", None), "disturbance_response": ("", 4)}
FLEX = ("flexible_aluminium", "flexible_soft")
ARMS = ("arm_left", "arm_right")


def pct(x):
    return f"{100 * x:.1f} %"


def val(metric, v):
    if v is None:
        return "n/a"
    unit, d = UNITS[metric]
    s = f"{v:.2e}" if d is None else f"{v:.{d}f}"
    return f"{s} {unit}".rstrip() if unit != "%" else f"{s} %"


def settled(c):
    """How many arms each controller settles on (settling time computable)."""
    return {side: sum(runs.arm(c, side, a, "settling_time") is not None for a in ARMS) for side in ("conventional", "hybrid")}


def settle_phrase(c):
    n = settled(c)
    if n["conventional"] == n["hybrid"] == len(ARMS):
        return "both controllers settle on both arms"
    if n["conventional"] == n["hybrid"] == 0:
        return "neither controller settles on either arm"
    return f"the conventional controller settles on {n['conventional']} of 2 arms, the hybrid on {n['hybrid']}"


def span(xs):
    xs = [x for x in xs if x is not None]
    if not xs:
        return "n/a"
    lo, hi = min(xs), max(xs)
    return pct(lo) if f"{100 * lo:.1f}" == f"{100 * hi:.1f}" else f"{100 * lo:.1f}-{100 * hi:.1f} %"


def on_each(rep, scenarios, lead):
    """`lead` + how each scenario settles, in one clause when they all settle alike."""
    phrases = [settle_phrase(rep[s]) for s in scenarios]
    if len(set(phrases)) == 1:
        return f"{lead} {phrases[0]} of " + " and of ".join(f"`{s}`" for s in scenarios) + "."
    return f"{lead} " + "; ".join(f"on `{s}` {p}" for s, p in zip(scenarios, phrases)) + "."


def protocol():
    rep = {s: runs.comparison(runs.compare(s), "paper protocol") for s in ("table2", "three_links") + FLEX}
    out = [on_each(rep, FLEX, "Under the paper's protocol")]
    better = [m for m in runs.METRICS if (runs.improvement(rep["table2"], m) or 0) > 0]
    worse = [m for m in runs.METRICS if m not in better]
    kept = [m for m in better if all((runs.improvement(rep[s], m) or 0) > 0 for s in FLEX)]
    lost = [m for m in better if m not in kept]
    txt = "Of the metrics where the hybrid is better on the rigid table2 plant, it stays better on both flexible arms in "
    txt += ", ".join(f"{NAMES[m]} ({span([runs.improvement(rep[s], m) for s in FLEX])})" for m in kept) if kept else "none"
    if lost:
        txt += "; not in " + ", ".join(NAMES[m] for m in lost)
    out.append(txt + ".")
    for m in worse:
        against = [s for s in FLEX if (runs.improvement(rep[s], m) or 0) <= 0]
        out.append(f"Its {NAMES[m]} is worse than the conventional controller's on the rigid plant and on "
                   + (" and ".join(f"`{s}`" for s in against) if against else "neither flexible arm") + ".")
    h = lambda s, m: runs.mean(rep[s], "hybrid", m)  # noqa: E731
    out.append("The soft arm against the rigid one, the hybrid's means: force error "
               f"{val('force_error', h('table2', 'force_error'))} -> {val('force_error', h('flexible_soft', 'force_error'))}, "
               f"overshoot {val('overshoot', h('table2', 'overshoot'))} -> {val('overshoot', h('flexible_soft', 'overshoot'))}.")
    pairs = {m: (runs.improvement(rep["three_links"], m), runs.improvement(rep["table2"], m)) for m in runs.METRICS}
    diffs = {m: abs(a - b) for m, (a, b) in pairs.items() if a is not None and b is not None}
    rest = [diffs[m] for m in diffs if m != "overshoot"]
    missing = [NAMES[m] for m in runs.METRICS if m not in diffs]
    out.append("On `three_links` the improvements differ from table2's by at most "
               + (f"{100 * max(rest):.1f} percentage points" if rest else "n/a")
               + (f" (overshoot: {100 * diffs['overshoot']:.1f})" if "overshoot" in diffs else "")
               + (f"; not computable in both for {', '.join(missing)}" if missing else "") + ".")
    return " ".join(out)


def limit_cycle():
    r = runs.run_csv("scenarios/flexible_soft_unfiltered.toml", "conventional")
    t, tau, qd = r["time"], r["controller.arm_left.tau[1]"], r["plant.arm_left.qd[1]"]
    idx = [i for i in range(1, len(t)) if 1.0 <= t[i] < 3.0]
    limit = max(abs(x) for x in tau)
    at_limit = sum(abs(abs(tau[i]) - limit) < 1e-9 * limit and tau[i] * tau[i - 1] < 0 for i in idx)
    flips = sum(qd[i] * qd[i - 1] < 0 for i in idx)
    rms = math.sqrt(sum(qd[i] ** 2 for i in idx) / len(idx))
    return (f"Over [1 s, 3 s) of that run, {at_limit} of {len(idx)} samples of `controller.arm_left.tau[1]` are at "
            f"the torque limit ({limit:g} N m) with the sign opposite to the previous sample's, and "
            f"`plant.arm_left.qd[1]` changes sign at {flips} of {len(idx)} samples (RMS {rms:.2f} rad/s).")


def scenario_text(cutoff):
    return (f'extends = "flexible_soft"\nname = "flexible_soft_cutoff_{cutoff:g}"\n'
            f'description = "flexible_soft with the rate filter at {cutoff:g} Hz (docs/flexible-links.md)"\n'
            f'[components.controller.parameters]\n"rate_filter.cutoff" = {{ value = {float(cutoff)!r}, '
            f'why = "the cutoff study of docs/flexible-links.md" }}\n'
            # only the paper protocol is reported: its two presets alone are run
            '[[comparisons]]\nname = "paper protocol"\n'
            'description = "the paper protocol of flexible_soft, at another rate-filter cutoff"\n'
            'conventional = "conventional"\nhybrid = "hybrid_itae"\n')


def cutoff():
    rows = ["| `rate_filter.cutoff` on `flexible_soft` | arms settled, conventional / hybrid | force error, N, conventional / hybrid |",
            "| --- | --- | --- |"]
    for fc in (0, 10, 20, 50):
        if fc == 0:
            rep = runs.compare("scenarios/flexible_soft_unfiltered.toml")
        elif fc == 20:
            rep = runs.compare("flexible_soft")
        else:
            rep = runs.compare(f"flexible_soft_cutoff_{fc}", scenario_text(fc))
        c = runs.comparison(rep, "paper protocol")
        n = settled(c)
        name = "0 (off: `flexible_soft_unfiltered`)" if fc == 0 else f"{fc} Hz" + (" (`flexible_soft`)" if fc == 20 else "")
        rows.append(f"| {name} | {n['conventional']} / {n['hybrid']} of 2 | "
                    f"{val('force_error', runs.mean(c, 'conventional', 'force_error')).removesuffix(' N')} / "
                    f"{val('force_error', runs.mean(c, 'hybrid', 'force_error')).removesuffix(' N')} |")
    rows.append("")
    rigid, filt = runs.compare("table2"), runs.compare("scenarios/table2_rate_filter.toml")
    parts = []
    for name in ("paper protocol", "equal effort"):
        a, b = runs.comparison(rigid, name), runs.comparison(filt, name)
        d = {}
        for m in ("settling_time", "force_error", "overshoot"):
            xs = [(runs.mean(a, side, m), runs.mean(b, side, m)) for side in ("conventional", "hybrid")]
            d[m] = None if any(x is None or y is None for x, y in xs) else max(abs(x - y) for x, y in xs)
        f = lambda m, spec, unit: "n/a" if d[m] is None else f"{d[m]:{spec}}{unit}"  # noqa: E731
        parts.append(f"the {name} means by at most {f('settling_time', '.3f', ' s')} of settling, "
                     f"{f('force_error', '.4f', ' N')} of force error and {f('overshoot', '.2f', ' %')} of overshoot")
    rows.append("Paper protocol, means of the arms. On the rigid table2 plant the same 20 Hz filter "
                "(`scenarios/table2_rate_filter.toml`, the last rows of the table below) moves " + "; ".join(parts) + ".")
    return "\n".join(rows)


def equal_effort():
    rep = {s: runs.comparison(runs.compare(s), "equal effort") for s in ("table2",) + FLEX}
    out = [on_each(rep, FLEX, "With these gains, under equal effort,")]
    for s in FLEX:
        c = rep[s]
        better = [m for m in runs.METRICS if (runs.improvement(c, m) or 0) > 0]
        cells = ", ".join(f"{NAMES[m]} {val(m, runs.mean(c, 'conventional', m))} / {val(m, runs.mean(c, 'hybrid', m))} "
                          f"({pct(runs.improvement(c, m))})" for m in runs.METRICS if runs.improvement(c, m) is not None)
        verdict = "in every metric" if len(better) == len(runs.METRICS) else \
            ("in " + ", ".join(NAMES[m] for m in better) if better else "in no metric")
        out.append(f"On `{s}` the hybrid is better {verdict} (conventional / hybrid, improvement: {cells}).")
    c0 = rep["table2"]
    larger = [m for m in runs.METRICS if all((runs.improvement(rep[s], m) or -math.inf) > (runs.improvement(c0, m) or math.inf) for s in FLEX)]
    out.append("On the rigid table2 plant the equal-effort improvements are "
               + ", ".join(f"{NAMES[m]} {pct(runs.improvement(c0, m))}" for m in runs.METRICS)
               + "; both flexible arms give the hybrid a larger margin in "
               + (", ".join(NAMES[m] for m in larger) if larger else "no metric") + ".")
    un = {s: runs.comparison(runs.compare(f"scenarios/{s}_unfiltered.toml"), "equal effort") for s in FLEX}
    un = {f"{s}_unfiltered": c for s, c in un.items()}
    out.append(on_each(un, list(un), "Without the filter (the equal-effort rows of the table above)"))
    return " ".join(out)


BLOCKS = {"protocol": protocol, "limit-cycle": limit_cycle, "cutoff": cutoff, "equal-effort": equal_effort}

if __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1] not in BLOCKS:
        sys.exit(__doc__)
    print(BLOCKS[sys.argv[1]]())
