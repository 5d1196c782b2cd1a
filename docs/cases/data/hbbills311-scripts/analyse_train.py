"""Seed 002 sec. 5 (Figs. 9-10) against the train map sweep's finished records (partial or full)."""

import glob
import json
import sys

import numpy as np

d = sys.argv[1] if len(sys.argv) > 1 else "out/sweep-hbbills311-train-map"
var = sys.argv[2] if len(sys.argv) > 2 else "A_y_detrended"
recs = [json.load(open(f)) for f in glob.glob(f"{d}/cases/*.json")]
recs = [r for r in recs if str(r["status"]).startswith("ok")]
R = np.array(sorted({r["point"]["radius"] for r in recs}))
A = np.array(sorted({round(r["point"]["ncla"], 6) for r in recs}))
print(f"{len(recs)} ok records; radii {R.min():.0f}-{R.max():.0f} ({len(R)}), ncla {A}")
keys = ["carbody", "wheelset1", "wheelset2"]


def get(r, wag, b, v=var):
    return r["summary"][f"{v}_{wag}_{b} [mm]"]


rows = []
for r in recs:
    s = r["summary"]
    p = r["point"]
    rows.append(
        [p["radius"], p["ncla"], s["speed [m/s]"]]
        + [get(r, w, b) for w in ("central", "trailing") for b in keys]
        + [get(r, w, b, "A_y") for w in ("central", "trailing") for b in keys]
        + [get(r, w, b, "A_y_previous") for w in ("central", "trailing") for b in keys]
        + [
            s["frequency_central_carbody [Hz]"],
            s["frequency_trailing_carbody [Hz]"],
            s["frequency_trailing_wheelset2 [Hz]"],
            s["inner_buffer_force_2_3 [kN]"],
            s["outer_buffer_force_2_3 [kN]"],
            s["inner_buffer_force_1_2 [kN]"],
        ]
    )
X = np.array(sorted(rows))
Rr, Vv = X[:, 0], X[:, 2]
cC, cL, cT, tC, tL, tT = (X[:, 3 + k] for k in range(6))
pC, pL, pT, qC, qL, qT = (X[:, 9 + k] for k in range(6))
prev = X[:, 15:21]
fcc, ftc, ftt, Fin, Fout, Fin12 = (X[:, 21 + k] for k in range(6))
thr = 0.5
print(f"measure: {var}; 'oscillating' = above {thr} mm")
# central
for name, a in (
    ("central carbody", cC),
    ("central trailing ws", cT),
    ("central leading ws", cL),
    ("trailing carbody", tC),
    ("trailing trailing ws", tT),
    ("trailing leading ws", tL),
):
    i = int(np.argmax(a))
    osc = a > thr
    ins = osc & (Rr >= 300) & (Rr <= 800)
    print(
        f"{name:22s} max {a[i]:.2f} mm at R={Rr[i]:.0f}, {Vv[i]:.1f} m/s; <=3 mm at {np.mean(a <= 3) * 100:.0f}%; "
        f"<=0.3 mm at {np.mean(a <= 0.3) * 100:.0f}%; >{thr} mm at {osc.sum()} of {len(a)} pts, of them in R "
        f"300-800: {ins.sum()}; "
        f"median {np.median(a):.2f}; R<1000: max {a[Rr < 1000].max():.2f}, <=0.5 at "
        f"{np.mean(a[Rr < 1000] <= 0.5) * 100:.0f}%"
    )
print("outer buffer 2-3 > 0 at", int((Fout > 0).sum()), "of", len(Fout), "; inner 2-3 range", Fin.min(), Fin.max())
print(
    f"trailing carbody: A_prev - A median {np.median(prev[:, 3] - qC):.2f}, frac prev > A "
    f"{np.mean(prev[:, 3] > qC):.2f}; freq median {np.median(ftc):.2f}"
)
print(
    f"printed vs detrended, max diff: central C {np.max(np.abs(pC - cC)):.2f}, trailing C {np.max(np.abs(qC - tC)):.2f}"
)
# per radius max table
print("R | central C/L/T max | trailing C/L/T max | inner buffer 2-3 [kN] range")
for r in R:
    m = Rr == r
    print(
        f"{r:.0f} | {cC[m].max():.2f} / {cL[m].max():.2f} / {cT[m].max():.2f} | {tC[m].max():.2f} / "
        f"{tL[m].max():.2f} / {tT[m].max():.2f} | {Fin[m].min():.0f}-{Fin[m].max():.0f} | n={m.sum()}"
    )
hdr = (
    "R_m,ncla_m_s2,speed_m_s,"
    + ",".join(
        f"{v}_{w}_{b}_mm"
        for v in ("Ay_det", "Ay", "Ay_prev")
        for w in ("central", "trailing")
        for b in ("carbody", "leading", "trailing")
    )
    + ",freq_central_carbody_Hz,freq_trailing_carbody_Hz,freq_trailing_trailing_ws_Hz,inner_buffer_2_3_kN,"
    "outer_buffer_2_3_kN,inner_buffer_1_2_kN"
)
if var == "A_y_detrended":
    np.savetxt(f"{d}/train_map_summary.csv", X, delimiter=",", header=hdr, comments="", fmt="%.4g")
