"""Lead "the link characteristic", long constant-speed runs at R = 300 m, 14 / 18 / 22 m/s: (a) curve entry at that
speed and 60 s in the full curve, (b) from the large attractor (curve entry at 28 m/s, 12 s) switched to that
speed and held 60 s; A_y over the last 4 s and the 4 s before (a) / last 3 s (b).

``nice .venv/bin/python docs/cases/data/hbbills311-scripts/link_characteristic_long.py``; appends JSON lines to
``out/link_characteristic_long.jsonl``.
"""

import json

from link_variants import pick  # this folder's shared variants

from raildyn import params
from raildyn.cases.hbbills311_curve import continuation, steady_map
from raildyn.models.freight_wagon import FreightWagon
from raildyn.track.layout import speed_for_ncla

VARIANTS = pick('bundled', 'lateral k1 x0.5', 'lateral T0 x3 (last session)')
BODIES = ("carbody", "wheelset1", "wheelset2")
p0 = params.load("hbbills311")
cant = p0.values.track.cant
v0 = float(speed_for_ncla(0.0, 300.0, cant))
for name, ch in VARIANTS.items():
    m = FreightWagon(p0.with_values(ch) if ch else p0)
    for v in (14.0, 18.0, 22.0):
        a = (v * v - v0 * v0) / 300.0
        sm = steady_map(m, [300.0], [a], settle=60.0)
        ds = continuation(m, 300.0, (28.0, v), start=28.0, settle=12.0, hold=60.0, window=3.0)
        rec = {"variant": name, "speed": round(float(sm["speed"].values[0, 0]), 2),
               "entry_60s_mm": {b: round(float(sm["A_y"].sel(body=b).values[0, 0]) * 1e3, 2) for b in BODIES},
               "entry_prev_mm": {b: round(float(sm["A_y_previous"].sel(body=b).values[0, 0]) * 1e3, 2)
                                 for b in BODIES},
               "entry_freq_carbody_Hz": round(float(sm["frequency"].sel(body="carbody").values[0, 0]), 2),
               "from_attractor_60s_mm": {b: round(float(ds["A_y"].sel(body=b).values[-1]) * 1e3, 2) for b in BODIES},
               "at_28_trailing_mm": round(float(ds["A_y"].sel(body="wheelset2").values[0]) * 1e3, 2)}
        print(json.dumps(rec), flush=True)
        with open("out/link_characteristic_long.jsonl", "a") as f:
            f.write(json.dumps(rec) + "\n")
