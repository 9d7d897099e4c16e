#!/usr/bin/env python3
"""The figures that docs/limits-and-safety.md compares the unpacking limits with: for every
packaged FMU (target/fmu, or the directory given), the archive size, entry count, inflated
total, largest entry, largest compression ratio, modelDescription.xml size, number of
ScalarVariable elements and element depth. Standard library only.

    python3 scripts/fmu_sizes.py [DIR]
"""
import pathlib
import sys
import xml.etree.ElementTree as ET
import zipfile


def depth(e):
    return 1 + max([depth(c) for c in e] or [0])


root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[1] / "target" / "fmu")
print("fmu archive_bytes entries inflated_bytes largest_entry_bytes max_ratio md_bytes variables depth")
for f in sorted(root.glob("*.fmu")):
    z = zipfile.ZipFile(f)
    il = z.infolist()
    md = z.read("modelDescription.xml")
    ratio = max(i.file_size / max(i.compress_size, 1) for i in il)
    print(f.name, f.stat().st_size, len(il), sum(i.file_size for i in il), max(i.file_size for i in il),
          f"{ratio:.1f}", len(md), md.count(b"<ScalarVariable"), depth(ET.fromstring(md)))
