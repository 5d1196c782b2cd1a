"""Lead "the link characteristic", second part: for link variants, (a) the R = 300 m and R = 1500 m rows of the
map (9 n.c.l.a. from -0.8 to +0.8 m/s^2, curve entry, 20 s in the full curve, as ``study.settle``), (b) direct
jumps from the large attractor (curve entry at 28 m/s, 12 s) to 22, 18 and 14 m/s (20 s there, A_y over the last
3 s), (c) the continuation down from 28 m/s in 1 m/s steps.

``nice .venv/bin/python docs/cases/data/hbbills311-scripts/link_characteristic_rows.py [variant ...]``;
appends JSON lines to ``out/link_characteristic_rows.jsonl``.
"""

import json
import sys
import time

import numpy as np
from link_variants import pick  # this folder's shared variants

from raildyn import params
from raildyn.cases.hbbills311_curve import continuation, steady_map
from raildyn.models.freight_wagon import FreightWagon

VARIANTS = pick('bundled', 'lateral k1 x0.5', 'lateral k1 x0.25', 'lateral k1 x0.5, k x0.5',
                'Bouc-Wen n = 4 (rounded loop)')
NCLA = tuple(np.round(np.linspace(-0.8, 0.8, 9), 2))
BODIES = ("carbody", "wheelset1", "wheelset2")


def mm(x):
    return round(float(x) * 1e3, 2)


names = sys.argv[1:] or list(VARIANTS)
p0 = params.load("hbbills311")
for name in names:
    t0 = time.process_time()
    m = FreightWagon(p0.with_values(VARIANTS[name]) if VARIANTS[name] else p0)
    rec = {"variant": name, "changes": VARIANTS[name], "ncla": list(NCLA)}
    for R in (300.0, 1500.0):
        sm = steady_map(m, [R], list(NCLA), settle=20.0)
        rec[f"row_R{R:.0f}"] = {"speed": [round(float(v), 2) for v in sm["speed"].values[0]],
                                "status": [str(s) for s in sm["status"].values[0]],
                                "A_y_mm": {b: [mm(x) for x in sm["A_y"].sel(body=b).values[0]] for b in BODIES},
                                "freq_carbody_Hz": [round(float(x), 2) for x in
                                                    sm["frequency"].sel(body="carbody").values[0]]}
    jumps = {}
    for v in (22.0, 18.0, 14.0):
        ds = continuation(m, 300.0, (28.0, v), start=28.0, settle=12.0, hold=20.0, window=3.0)
        jumps[str(v)] = {b: mm(ds["A_y"].sel(body=b).values[-1]) for b in BODIES}
        jumps[str(v)]["at_28"] = mm(ds["A_y"].sel(body="wheelset2").values[0])
    rec["jumps_from_28"] = jumps
    speeds = tuple(float(s) for s in range(28, 11, -1))
    ds = continuation(m, 300.0, speeds, start=28.0, settle=12.0, hold=10.0, window=3.0)
    rec["continuation_1ms"] = {"speeds": list(speeds),
                               **{b: [mm(x) for x in ds["A_y"].sel(body=b).values] for b in BODIES}}
    rec["cpu_s"] = round(time.process_time() - t0, 1)
    print(json.dumps(rec), flush=True)
    with open("out/link_characteristic_rows.jsonl", "a") as f:
        f.write(json.dumps(rec) + "\n")
