#!/usr/bin/env python3
"""docs block fmu-variables-<id>: the variable counts of a packaged FMU (target/fmu/<ID>.fmu)
per causality and type, read from its modelDescription.xml, and the connections by name to
a partner FMU (outputs of one that are inputs of the other). Only the standard library.

  fmu_variables.py ID [PARTNER_ID]
"""
import collections
import pathlib
import sys
import xml.etree.ElementTree as ET
import zipfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
TYPES = ("Real", "Integer", "Boolean", "String", "Enumeration")


def variables(fmu_id):
    path = ROOT / "target" / "fmu" / f"{fmu_id}.fmu"
    with zipfile.ZipFile(path) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    out = []
    for sv in root.iter("ScalarVariable"):
        kind = next(c.tag for c in sv if c.tag in TYPES)
        out.append((sv.get("name"), sv.get("causality", "local"), kind))
    return out


def main(argv):
    if len(argv) not in (1, 2):
        sys.exit(__doc__)
    vs = variables(argv[0])
    count = collections.defaultdict(collections.Counter)
    for _, causality, kind in vs:
        count[causality][kind] += 1
    lines = [f"`{argv[0]}.fmu` has {len(vs)} variables:", "", "| causality | count |", "| --- | --- |"]
    for causality in sorted(count):
        c = count[causality]
        parts = ", ".join(f"{c[k]} {k}" for k in TYPES if c[k])
        total = sum(c.values())
        lines.append(f"| {causality} | {parts}" + (f" ({total})" if len(c) > 1 else "") + " |")
    if len(argv) == 2:
        other = variables(argv[1])
        ins = {n for n, c, _ in vs if c == "input"}
        outs = {n for n, c, _ in vs if c == "output"}
        o_ins = {n for n, c, _ in other if c == "input"}
        o_outs = {n for n, c, _ in other if c == "output"}
        lines += ["", f"Coupled by name with `{argv[1]}`: {len(ins & o_outs)} of its outputs feed inputs of "
                      f"`{argv[0]}`, {len(outs & o_ins)} outputs of `{argv[0]}` feed its inputs."]
    print("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv[1:])
