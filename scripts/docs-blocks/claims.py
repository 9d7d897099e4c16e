#!/usr/bin/env python3
"""docs block claims-answer (README.md): the paper's five Table 2 claims judged on the committed
ablation studies (docs/ablation.md), from the JSON files that `hydroarm ablation study` writes,
one per scenario (table2, then paper_calibrated):

  claims.py STUDY.json [STUDY.json ...]

For each claim and scenario: the full hybrid C5 against the documented conventional controller
C0 (the paper's protocol), against the tuned conventional C1 and against C2 (conventional plus
force integral action), each as the verdict with the median improvement; then which components'
pairs are better on that metric (verdict "better": interval excluding 0 and beyond the metric's
resolution)."""
import json
import sys

docs = [json.load(open(p)) for p in sys.argv[1:]]


def cell(c, unit):
    d = c["median_difference"]
    v = c["verdict"].lower()
    if d is None:
        return v
    return f"{v} ({d:+.3g} {unit})"


for doc in docs:
    print(f"- `{doc['scenario']}`: {doc['heldout']['draws']} held-out draws (seed {doc['heldout']['seed']}), "
          f"every tuned rung tuned on this scenario's {doc['training']['draws']} training draws (seed {doc['training']['seed']}), "
          f"{doc['stop']:g} s runs.")
print()
print("A verdict is \"better\" only when the 95 % bootstrap interval of the paired median improvement excludes 0 "
      "and the improvement exceeds the metric's resolution. Improvement = baseline - C5 (> 0: C5 better).")
print()
print("| the paper's claim | scenario | C5 vs C0 (paper's protocol) | C5 vs C1 (tuned conventional) | C5 vs C2 (conventional + force integral) | components better on it |")
print("| --- | --- | --- | --- | --- | --- |")
for i, c0 in enumerate(docs[0]["claims"]):
    key = c0["metric"]
    for doc in docs:
        metrics = {m["key"]: m for m in doc["metrics"]}
        c = next(x for x in doc["claims"] if x["metric"] == key)
        unit = metrics[key]["unit"]
        per = c["full_hybrid_against"]
        carriers = []
        for p in doc["pairs"]:
            m = p["metrics"].get(key)
            if p.get("component") and m and m["verdict"] == "Better":
                carriers.append(f"{p['component']} ({p['candidate']} vs {p['baseline']})")
        first = f"{c['claim']} (`{key}`)" if doc is docs[0] else ""
        print(f"| {first} | `{doc['scenario']}` | {cell(per['C0'], unit)} | {cell(per['C1'], unit)} | {cell(per['C2'], unit)} | "
              + ("; ".join(carriers) if carriers else "none") + " |")
