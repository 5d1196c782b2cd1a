"""Lead "the link characteristic" (docs/cases/hbbills311.md): variants of the lateral UIC link's stick-slip
element that dissipate less than Table 1 (a new link, seed 002 citing Jönsson [12]), continued at R = 300 m from
the large attractor (curve entry at 28 m/s, as ``continuation()`` of the case) down to 12 m/s, plus curve-entry
map points at R = 300 m (+0.8 m/s^2) and R = 1500 m (0 and +0.4 m/s^2).

Run from the worktree root: ``nice .venv/bin/python docs/cases/data/hbbills311-scripts/link_characteristic.py
[variant ...]``; appends one JSON line per variant to ``out/link_characteristic.jsonl``.
"""

import json
import sys
import time

from link_variants import pick  # this folder's shared variants

from raildyn import params
from raildyn.cases.hbbills311_curve import continuation, steady_map
from raildyn.models.freight_wagon import FreightWagon

VARIANTS = pick('bundled', 'lateral T0 x0.3', 'lateral k1 x0.5', 'lateral T0 x0.3, k1 x0.5', 'all thresholds x0.3')
SPEEDS = (28.0, 26.0, 24.0, 22.0, 20.0, 18.0, 16.0, 14.0, 12.0)

names = sys.argv[1:] or list(VARIANTS)
p0 = params.load("hbbills311")
for name in names:
    t0 = time.process_time()
    p = p0.with_values(VARIANTS[name]) if VARIANTS[name] else p0
    m = FreightWagon(p)
    ds = continuation(m, 300.0, SPEEDS, start=28.0, settle=12.0, hold=10.0, window=3.0)
    cont = {b: [round(float(x) * 1e3, 2) for x in ds["A_y"].sel(body=b).values]
            for b in ("carbody", "wheelset1", "wheelset2")}
    pts = {}
    for R, a in ((300.0, 0.8), (1500.0, 0.0), (1500.0, 0.4)):
        sm = steady_map(m, [R], [a], settle=20.0)
        pts[f"R{R:.0f}_a{a:+.1f}"] = {
            "speed": round(float(sm["speed"].values[0, 0]), 1), "status": str(sm["status"].values[0, 0]),
            "A_y_mm": {b: round(float(sm["A_y"].sel(body=b).values[0, 0]) * 1e3, 2)
                       for b in ("carbody", "wheelset1", "wheelset2")},
            "freq_Hz": {b: round(float(sm["frequency"].sel(body=b).values[0, 0]), 2)
                        for b in ("carbody", "wheelset2")}}
    rec = {"variant": name, "changes": VARIANTS[name], "speeds": list(SPEEDS), "continuation_A_y_mm": cont,
           "points": pts, "cpu_s": round(time.process_time() - t0, 1)}
    print(json.dumps(rec), flush=True)
    with open("out/link_characteristic.jsonl", "a") as f:
        f.write(json.dumps(rec) + "\n")
