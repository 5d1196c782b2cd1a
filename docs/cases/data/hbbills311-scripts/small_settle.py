"""Point 2 (R <= 750 m) with 60 s in the full curve against the full map's 20 s."""

import sys

import numpy as np
import xarray as xr

from raildyn.cases import hbbills311_curve as hc

a = hc.map_from_sweep(xr.open_dataset("out/sweep-hbbills311-map/results.nc")).sel(R=slice(250, 750))
ds = xr.open_dataset(sys.argv[1] if len(sys.argv) > 1 else "out/sweep-hbbills311-small-settle60/results.nc")
b = hc.map_from_sweep(ds)
bd = hc.map_from_sweep(ds, "A_y_detrended")
print("status", np.unique(b.status.values, return_counts=True))
R = b.R.values
V = b.speed.values
A20 = a.A_y.values * 1e3
A60 = b.A_y.values * 1e3
for name, k in (("carbody", 0), ("trailing", 2)):
    r20 = [hc._rank_corr(V[i], A20[i, :, k]) for i in range(len(R))]
    r60 = [hc._rank_corr(V[i], A60[i, :, k]) for i in range(len(R))]
    print(
        name,
        f"rho>0.5 at 20 s: {np.sum(np.array(r20) > 0.5)}, at 60 s: {np.sum(np.array(r60) > 0.5)} of {len(R)}",
    )
    print("   ", " ".join(f"{r:.0f}:{x:+.2f}->{y:+.2f}" for r, x, y in zip(R, r20, r60)))
c20, c60 = A20[:, :, 0], A60[:, :, 0]
print(
    f"carbody 20 -> 60 s: median {np.median(c20):.2f} -> {np.median(c60):.2f} mm, max {c20.max():.2f} -> "
    f"{c60.max():.2f}; <=0.3 mm at {(c20 <= 0.3).sum()} -> {(c60 <= 0.3).sum()} of {c20.size}"
)
t20, t60 = A20[:, :, 2], A60[:, :, 2]
print(
    f"trailing 20 -> 60 s: median |diff| {np.median(np.abs(t60 - t20)):.3f}, max |diff| {np.abs(t60 - t20).max():.2f}"
)
for i, r in enumerate(R):
    print(
        f"{r:.0f} C "
        + " ".join(f"{x:.2f}>{y:.2f}" for x, y in zip(c20[i], c60[i]))
        + " | T "
        + " ".join(f"{y:.2f}" for y in t60[i])
    )
print("claims on the 60 s small-radii map:")
for c in hc.claims(b):
    if c["point"] in (1, 2):
        print(c["point"], c["verdict"], c["numbers"])
rows = [
    "R_m,ncla_m_s2,speed_m_s,A_y_carbody_20s_mm,A_y_carbody_60s_mm,A_y_trailing_20s_mm,A_y_trailing_60s_mm,A_y_leading_60s_mm"
]
for i, r in enumerate(R):
    for j, x in enumerate(b.ncla.values):
        rows.append(
            f"{r:.0f},{x:.1f},{V[i, j]:.2f},{c20[i, j]:.3f},{c60[i, j]:.3f},{t20[i, j]:.3f},{t60[i, j]:.3f},"
            f"{A60[i, j, 1]:.3f}"
        )
open("docs/cases/data/hbbills311-map-small-radii-settle60.csv", "w").write("\n".join(rows) + "\n")
