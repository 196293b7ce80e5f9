#!/usr/bin/env python3
"""The IfcOpenShell side of the `elem` benchmark: the same file, `ifcopenshell.open` plus a loop
over the walls' openings (placement matrices included), timed on this machine.

Usage: python ifcopenshell_compare.py [$TMPDIR/asmrep-bench-elem.ifc]
(run `cargo bench -p asmrep --bench elem` first: it writes that file). Needs `pip install
ifcopenshell`; test-side only, nothing at run time needs Python.
"""
import os
import sys
import tempfile
import time

import ifcopenshell
import ifcopenshell.util.placement

path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(tempfile.gettempdir(), "asmrep-bench-elem.ifc")
size = os.path.getsize(path)
t0 = time.perf_counter()
f = ifcopenshell.open(path)
t1 = time.perf_counter()
walls = openings = 0
for wall in f.by_type("IfcWall"):
    walls += 1
    ifcopenshell.util.placement.get_local_placement(wall.ObjectPlacement)
    for rel in wall.HasOpenings:
        opening = rel.RelatedOpeningElement
        ifcopenshell.util.placement.get_local_placement(opening.ObjectPlacement)
        openings += 1
t2 = time.perf_counter()
print(
    f"ifcopenshell {ifcopenshell.version}: {size / 1e6:.1f} MB, {walls} walls, {openings} openings; "
    f"open {t1 - t0:.2f} s, walls + openings {t2 - t1:.2f} s, total {t2 - t0:.2f} s ({size / 1e6 / (t2 - t0):.1f} MB/s)"
)
