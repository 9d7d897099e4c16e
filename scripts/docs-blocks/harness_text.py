#!/usr/bin/env python3
"""docs blocks of docs/harness.md that state in prose what `hydroarm compare` gives (from the
JSON reports of the packaged FMUs, and the tuned blocks of scenarios/table2.toml; only the
standard library):

  harness_text.py tuning     which tuned gains of table2 ended on a bound, and their price
                             in the overshoot
  harness_text.py variants   what the scenario variants change (fixed_base, floating_base,
                             stiff_surface, no_gust)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import runs  # noqa: E402
import tuning_table  # noqa: E402
from flexible_text import ARMS, NAMES, settle_phrase, val  # noqa: E402


def tuning():
    rep = runs.compare("table2")
    out = [tuning_table.bounds_paragraph("table2")]
    pp, ee = runs.comparison(rep, "paper protocol"), runs.comparison(rep, "equal effort")
    for c in (pp, ee):
        lost = [NAMES[m] for m in runs.METRICS if (runs.improvement(c, m) or 0) <= 0]
        out.append(f"In the {c['name']} comparison the hybrid is not better in " + (", ".join(lost) if lost else "no metric") + ".")
    ov = lambda c, side, a="mean": (runs.mean(c, side, "overshoot") if a == "mean" else runs.arm(c, side, a, "overshoot"))  # noqa: E731
    worst = max(((a, side) for a in ARMS for side in ("conventional", "hybrid")), key=lambda x: ov(ee, x[1], x[0]) or 0.0)
    out.append(f"Overshoot, means of the arms: paper protocol {val('overshoot', ov(pp, 'conventional'))} (documented "
               f"conventional) / {val('overshoot', ov(pp, 'hybrid'))} (ITAE-tuned hybrid); equal effort "
               f"{val('overshoot', ov(ee, 'conventional'))} / {val('overshoot', ov(ee, 'hybrid'))}, the largest "
               f"{val('overshoot', ov(ee, worst[1], worst[0]))} ({worst[1]}, {worst[0]}).")
    return " ".join(out)


def arm_agreement(rep):
    worst = 0.0
    for c in rep["comparisons"]:
        for side in ("conventional", "hybrid"):
            for m in runs.METRICS:
                a, b = (runs.arm(c, side, x, m) for x in ARMS)
                if a is None or b is None:
                    continue
                if max(abs(a), abs(b)) > 0:
                    worst = max(worst, abs(a - b) / max(abs(a), abs(b)))
    return worst


def variants():
    base = runs.compare("table2")
    fixed, floating = runs.compare("fixed_base"), runs.compare("floating_base")
    stiff, calm = runs.compare("stiff_surface"), runs.compare("no_gust")
    out = [f"On `fixed_base` the two arms' metrics agree to {arm_agreement(fixed):.1e} relative, on the passive "
           f"foundation (`table2`) they are up to {100 * arm_agreement(base):.0f} % apart."]
    for c in floating["comparisons"]:
        fe = [runs.mean(c, side, "force_error") for side in ("conventional", "hybrid")]
        out.append(f"On `floating_base`, {c['name']}: {settle_phrase(c)}; force errors "
                   f"{val('force_error', fe[0])} / {val('force_error', fe[1])}.")
    for c in stiff["comparisons"]:
        ovs = [v for v in (runs.arm(c, side, a, "overshoot") for side in ("conventional", "hybrid") for a in ARMS) if v is not None] or [float("nan")]
        st = [runs.mean(c, side, "settling_time") for side in ("conventional", "hybrid")]
        c0 = runs.comparison(base, c["name"])
        st0 = [runs.mean(c0, side, "settling_time") for side in ("conventional", "hybrid")]
        out.append(f"On `stiff_surface`, {c['name']}: overshoot {min(ovs):.0f}-{max(ovs):.0f} % over both controllers and "
                   f"arms; settling {val('settling_time', st[0])} / {val('settling_time', st[1])} "
                   f"(`table2`: {val('settling_time', st0[0])} / {val('settling_time', st0[1])}).")
    reasons = {c["conventional"]["mean"]["disturbance_response"].get("reason") for c in calm["comparisons"]}
    values = {runs.mean(c, side, "disturbance_response") for c in calm["comparisons"] for side in ("conventional", "hybrid")}
    out.append("On `no_gust` the disturbance response is " + ("not computable (" + "; ".join(sorted(r for r in reasons if r)) + ")"
                                                             if values == {None} else "computed") + ".")
    return " ".join(out)


BLOCKS = {"tuning": tuning, "variants": variants}

if __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1] not in BLOCKS:
        sys.exit(__doc__)
    print(BLOCKS[sys.argv[1]]())
