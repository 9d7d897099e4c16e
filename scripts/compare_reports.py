#!/usr/bin/env python3
"""The largest relative change of each Table 2 metric between two `hydroarm compare --json`
reports (over both comparisons and both controllers; the improvements are left out):

    scripts/compare_reports.py BEFORE.json AFTER.json
"""
import json
import sys


def table(report):
    for c in report["comparisons"]:
        for row in c["table"]:
            for col in ("conventional", "hybrid"):
                yield (c.get("name", "?"), row["metric"], col), row[col]["value"]


def main(before, after):
    a, b = dict(table(json.load(open(before)))), dict(table(json.load(open(after))))
    worst = {}
    for key, x in a.items():
        y = b.get(key)
        if not isinstance(x, (int, float)) or not isinstance(y, (int, float)):
            continue
        rel = abs(y - x) / abs(x) if x != 0 else (0.0 if y == 0 else float("inf"))
        m = key[1]
        if m not in worst or rel > worst[m][0]:
            worst[m] = (rel, key, x, y)
    print("| metric | largest relative change | where | before | after |")
    print("| --- | --- | --- | --- | --- |")
    for m, (rel, (comp, _, col), x, y) in worst.items():
        print(f"| {m} | {rel:.2e} | {comp}, {col} | {x:.6g} | {y:.6g} |")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
