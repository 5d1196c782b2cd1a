"""Lead "the link characteristic", ramps: the case's R = 300 m ramps (1 m/s^2, 15 s hold; up 10 -> 30 m/s, kicked
down 22 -> 8 m/s) for the soft-link variants; carbody and trailing-wheelset A_y in 1 s windows (drift removed).

``nice .venv/bin/python docs/cases/data/hbbills311-scripts/link_characteristic_ramps.py``; appends JSON lines to
``out/link_characteristic_ramps.jsonl``.
"""

import json

import numpy as np
from link_variants import pick  # this folder's shared variants

from raildyn import params
from raildyn.cases.hbbills311_curve import ramp
from raildyn.models.freight_wagon import FreightWagon

VARIANTS = pick('bundled', 'lateral k1 x0.5', 'lateral k1 x0.25')
p0 = params.load("hbbills311")
for name, ch in VARIANTS.items():
    m = FreightWagon(p0.with_values(ch) if ch else p0)
    rec = {"variant": name}
    for label, (v0, v1), kick in (("up", (10.0, 30.0), 0.0), ("down", (22.0, 8.0), 0.3)):
        r, _ = ramp(m, 300.0, v0, v1, hold=15.0, kick=kick)
        a = r.amplitudes(window=1.0, start=r.t_entry, detrend="linear")
        v = a["speed"].values
        sel = (v - v0) * np.sign(v1 - v0) > 0.25  # windows on the ramp (not the hold)
        cb = a["A_y"].sel(body="carbody").values[sel] * 1e3
        tr = a["A_y"].sel(body="wheelset2").values[sel] * 1e3
        rec[label] = {"status": r.status if hasattr(r, "status") else None,
                      "speed": [round(float(x), 1) for x in v[sel]],
                      "carbody_mm": [round(float(x), 2) for x in cb], "trailing_mm": [round(float(x), 2) for x in tr]}
    print(json.dumps(rec), flush=True)
    with open("out/link_characteristic_ramps.jsonl", "a") as f:
        f.write(json.dumps(rec) + "\n")
