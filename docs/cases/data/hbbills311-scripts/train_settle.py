"""Train: the reduced grid with 60 s in the full curve against the same points of the 20 s full map."""

import glob
import json
import sys

import numpy as np


def load(d):
    out = {}
    for f in glob.glob(f"{d}/cases/*.json"):
        r = json.load(open(f))
        p = r["point"]
        out[(round(p["radius"]), round(p["ncla"], 1))] = r["summary"]
    return out


a = load("out/sweep-hbbills311-train-map")
b = load(sys.argv[1] if len(sys.argv) > 1 else "out/sweep-train-reduced-settle60")
rows = []
print(
    "R ncla V | trailing carbody det 20s -> 60s (prev 60s, f) | central carbody 20 -> 60 | trailing wagon trailing "
    "ws 20 -> 60 (f)"
)
for k in sorted(b):
    s, t = a[k], b[k]
    def g(d, n):
        return d[f"A_y_detrended_{n} [mm]"]
    rows.append(
        [
            k[0],
            k[1],
            t["speed [m/s]"],
            g(s, "trailing_carbody"),
            g(t, "trailing_carbody"),
            t["A_y_previous_trailing_carbody [mm]"],
            t["frequency_trailing_carbody [Hz]"],
            g(s, "central_carbody"),
            g(t, "central_carbody"),
            g(s, "trailing_wheelset2"),
            g(t, "trailing_wheelset2"),
            t["frequency_trailing_wheelset2 [Hz]"],
            g(s, "central_wheelset2"),
            g(t, "central_wheelset2"),
        ]
    )
    print(
        "{:5.0f} {:+.1f} {:5.1f} | {:.2f} -> {:.2f} ({:.2f}, {:.2f} Hz) | {:.2f} -> {:.2f} | {:.2f} -> {:.2f} "
        "({:.1f} Hz) | central T {:.2f} -> {:.2f}".format(*rows[-1])
    )
X = np.array(rows)
np.savetxt(
    sys.argv[2] if len(sys.argv) > 2 else "docs/cases/data/hbbills311-train-settle60.csv",
    X,
    delimiter=",",
    fmt="%.4g",
    comments="",
    header="R_m,ncla_m_s2,speed_m_s,Ay_det_trailing_carbody_20s_mm,Ay_det_trailing_carbody_60s_mm,Ay_prev_trailing_carbody_60s_mm,freq_trailing_carbody_60s_Hz,Ay_det_central_carbody_20s_mm,Ay_det_central_carbody_60s_mm,Ay_det_trailing_wagon_trailing_ws_20s_mm,Ay_det_trailing_wagon_trailing_ws_60s_mm,freq_trailing_wagon_trailing_ws_60s_Hz,Ay_det_central_trailing_ws_20s_mm,Ay_det_central_trailing_ws_60s_mm",
)
print(
    f"trailing carbody <=0.3 mm: 20 s {(X[:, 3] <= 0.3).sum()}, 60 s {(X[:, 4] <= 0.3).sum()} of {len(X)}; "
    f"median 20 s {np.median(X[:, 3]):.2f}, 60 s {np.median(X[:, 4]):.2f}"
)
