"""Points 1-4 on the full map with 60 s in the full curve against the bundled 20 s."""

import numpy as np
import xarray as xr

from raildyn.cases import hbbills311_curve as hc

a = hc.map_from_sweep(xr.open_dataset("out/sweep-hbbills311-map/results.nc"))
ds = xr.open_dataset("out/sweep-hbbills311-map-settle60/results.nc")
b = hc.map_from_sweep(ds)
print("status", np.unique(b.status.values, return_counts=True))
for var in ("A_y", "A_y_detrended"):
    m = hc.map_from_sweep(ds, var)
    for c in hc.claims(m):
        print(var, c["point"], c["verdict"], "|", c["numbers"])
A20, A60 = a.A_y.values * 1e3, b.A_y.values * 1e3
R = b.R.values
for k, n in enumerate(("carbody", "leading", "trailing")):
    d = A60[:, :, k] - A20[:, :, k]
    big = R >= 1000
    print(f"{n}: 60-20 s median {np.median(d):+.2f}, mean |d| {np.abs(d).mean():.2f}; R>=1000 mean |d| "
    f"{np.abs(d[big]).mean():.2f}; "
          f"R<1000 {np.abs(d[~big]).mean():.2f}; max 20 s {A20[:, :, k].max():.2f}, 60 s {A60[:, :, k].max():.2f}")
rows = ["R_m,ncla_m_s2,speed_m_s,A_y_carbody_60s_mm,A_y_leading_60s_mm,A_y_trailing_60s_mm,A_y_carbody_20s_mm,"
"A_y_leading_20s_mm,A_y_trailing_20s_mm"]
V = b.speed.values
for i, r in enumerate(R):
    for j, x in enumerate(b.ncla.values):
        rows.append(f"{r:.0f},{x:.1f},{V[i, j]:.2f}," + ",".join(f"{A60[i, j, k]:.3f}" for k in range(3)) + ","
                    + ",".join(f"{A20[i, j, k]:.3f}" for k in range(3)))
open("docs/cases/data/hbbills311-map-settle60.csv", "w").write("\n".join(rows) + "\n")
