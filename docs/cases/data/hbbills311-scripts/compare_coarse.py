import re

import numpy as np
import xarray as xr

from raildyn.cases import hbbills311_curve as hc

ds = xr.open_dataset("out/sweep-hbbills311-map/results.nc")
sm = hc.map_from_sweep(ds)
det = hc.map_from_sweep(ds, "A_y_detrended")
coarse_R = [250, 300, 400, 500, 600, 750, 1000, 1250, 1500, 1750, 2000]
sub = sm.sel(R=coarse_R)
subd = det.sel(R=coarse_R)
print("== claims on the coarse subset of the NEW map")
for c in hc.claims(sub):
    print(c["point"], c["verdict"], "|", c["numbers"])
for c in hc.claims(subd):
    print("det", c["point"], c["verdict"], "|", c["numbers"])
# old table from docs
txt = open("docs/cases/hbbills311.md").read()
cols = [-0.8, -0.4, 0.0, 0.4, 0.6, 0.8]
old = {}
for line in txt.splitlines():
    m = re.match(r"\| (\d+) \(([\d.]+)-([\d.]+)(?: m/s)?\) \|(.*)\|$", line)
    if m:
        R = int(m.group(1))
        cells = [c.strip() for c in m.group(4).split("|")]
        old[R] = [tuple(float(x) for x in c.split(" / ")) for c in cells]
print("R | ncla | old C/T -> new C/T")
dc, dt = [], []
lines = []
for R in coarse_R:
    row = []
    for k, a in enumerate(cols):
        j = int(np.argmin(np.abs(sm["ncla"].values - a)))
        c = float(sm["A_y"].sel(R=R).values[j, 0] * 1e3)
        t = float(sm["A_y"].sel(R=R).values[j, 2] * 1e3)
        oc, ot = old[R][k]
        dc.append(c - oc)
        dt.append(t - ot)
        row.append(f"{c:.2f} / {t:.2f}")
    lines.append(
        f"| {R} ({sm['speed'].sel(R=R).values[0]:.1f}-{sm['speed'].sel(R=R).values[-1]:.1f} m/s) | "
        + " | ".join(row)
        + " |"
    )
print("\n".join(lines))
dc, dt = np.array(dc), np.array(dt)
print(
    f"carbody new-old: median {np.median(dc):.2f}, max |d| {np.abs(dc).max():.2f}, mean |d| {np.abs(dc).mean():.2f}"
)
print(
    f"trailing new-old: median {np.median(dt):.2f}, max |d| {np.abs(dt).max():.2f}, mean |d| {np.abs(dt).mean():.2f}"
)
print(
    "n points |d|>0.5 carbody", int((np.abs(dc) > 0.5).sum()), "trailing", int((np.abs(dt) > 0.5).sum()), "of", len(dc)
)
