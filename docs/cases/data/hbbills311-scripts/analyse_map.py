"""Claims of issue 16 on the full map sweep; CSV summary for docs."""

import sys

import numpy as np
import xarray as xr

from raildyn.cases import hbbills311_curve as hc

d = sys.argv[1] if len(sys.argv) > 1 else "out/sweep-hbbills311-map"
ds = xr.open_dataset(f"{d}/results.nc")
st = ds["status"].values.astype(str)
print("status counts:", {s: int((st == s).sum()) for s in np.unique(st)})
onset = float(sys.argv[2]) if len(sys.argv) > 2 else None
low = float(sys.argv[3]) if len(sys.argv) > 3 else None
for var in ("A_y", "A_y_detrended"):
    sm = hc.map_from_sweep(ds, var)
    print("==", var)
    for c in hc.claims(sm, onset_up=onset, lowest_down=low):
        print(c["point"], c["verdict"], "|", c["numbers"])
sm = hc.map_from_sweep(ds)
R = sm["R"].values
V = sm["speed"].values
A = sm["A_y"].values * 1e3
det = hc.map_from_sweep(ds, "A_y_detrended")["A_y"].values * 1e3
prev = hc.map_from_sweep(ds, "A_y_previous")["A_y"].values * 1e3
print(
    "max |A - Adet| per body:",
    np.nanmax(np.abs(A - det), axis=(0, 1)),
    "median",
    np.nanmedian(np.abs(A - det), axis=(0, 1)),
)
print(
    "A_prev - A: median",
    np.nanmedian(prev - A, axis=(0, 1)),
    "max",
    np.nanmax(prev - A, axis=(0, 1)),
    "min",
    np.nanmin(prev - A, axis=(0, 1)),
)
# per radius max carbody / trailing and speed
print("R  maxC(V)  maxL  maxT(V)")
for i, r in enumerate(R):
    jc = np.nanargmax(A[i, :, 0])
    jt = np.nanargmax(A[i, :, 2])
    print(
        f"{r:6.0f} {A[i, jc, 0]:5.2f} ({V[i, jc]:4.1f}, j={jc})  {np.nanmax(A[i, :, 1]):5.2f}  {A[i, jt, 2]:5.2f} "
        f"({V[i, jt]:4.1f}, j={jt})"
    )
# CSV
rows = [
    "R_m,ncla_m_s2,speed_m_s,A_y_carbody_mm,A_y_leading_mm,A_y_trailing_mm,A_y_det_carbody_mm,A_y_det_leading_mm,A_y_det_trailing_mm,A_y_prev_carbody_mm,A_y_prev_trailing_mm,freq_carbody_Hz,freq_trailing_Hz,status"
]
fc = ds["frequency_carbody"].values
ft = ds["frequency_wheelset2"].values
for i, r in enumerate(R):
    for j, a in enumerate(sm["ncla"].values):
        rows.append(
            f"{r:.0f},{a:.1f},{V[i, j]:.2f},{A[i, j, 0]:.3f},{A[i, j, 1]:.3f},{A[i, j, 2]:.3f},{det[i, j, 0]:.3f},"
            f"{det[i, j, 1]:.3f},{det[i, j, 2]:.3f},{prev[i, j, 0]:.3f},{prev[i, j, 2]:.3f},{fc[i, j]:.2f},"
            f"{ft[i, j]:.2f},{sm['status'].values[i, j]}"
        )
open(f"{d}/map_summary.csv", "w").write("\n".join(rows) + "\n")
