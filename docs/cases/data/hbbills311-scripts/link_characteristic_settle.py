"""Lead "the link characteristic", settling check: map points of the soft-link variants with 20 and 60 s in the
full curve (A_y of the last 4 s and of the 4 s before, dominant frequency), to tell a settled oscillation from a
slowly decaying curve-entry transient.

``nice .venv/bin/python docs/cases/data/hbbills311-scripts/link_characteristic_settle.py``; appends JSON lines to
``out/link_characteristic_settle.jsonl``.
"""

import json
import time

from link_variants import pick  # this folder's shared variants

from raildyn import params
from raildyn.cases.hbbills311_curve import steady_map
from raildyn.models.freight_wagon import FreightWagon

VARIANTS = pick('bundled', 'lateral k1 x0.5', 'lateral k1 x0.25')
POINTS = ((300.0, -0.4), (300.0, 0.4), (300.0, 0.8), (1500.0, -0.6), (1500.0, 0.0), (1500.0, 0.4))
BODIES = ("carbody", "wheelset1", "wheelset2")

p0 = params.load("hbbills311")
for name, ch in VARIANTS.items():
    t0 = time.process_time()
    m = FreightWagon(p0.with_values(ch) if ch else p0)
    for settle in (20.0, 60.0):
        for R, a in POINTS:
            sm = steady_map(m, [R], [a], settle=settle)
            sel = {k: sm[k].isel(R=0, ncla=0) for k in ("A_y", "A_y_previous", "frequency")}
            rec = {"variant": name, "R": R, "ncla": a, "settle": settle,
                   "speed": round(float(sm["speed"].values[0, 0]), 2), "status": str(sm["status"].values[0, 0]),
                   **{f"{k}_{b}": round(float(sel[k].sel(body=b)) * (1e3 if k != "frequency" else 1), 2)
                      for k in sel for b in BODIES}}
            print(json.dumps(rec), flush=True)
            with open("out/link_characteristic_settle.jsonl", "a") as f:
                f.write(json.dumps(rec) + "\n")
    print(name, "cpu", round(time.process_time() - t0, 1), flush=True)
