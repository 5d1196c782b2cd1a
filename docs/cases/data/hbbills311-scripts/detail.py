import numpy as np
import xarray as xr

from raildyn.cases import hbbills311_curve as hc

ds = xr.open_dataset("out/sweep-hbbills311-map/results.nc")
sm = hc.map_from_sweep(ds)
R = sm.R.values
V = sm.speed.values
A = sm.A_y.values * 1e3
det = hc.map_from_sweep(ds, "A_y_detrended").A_y.values * 1e3
prev = hc.map_from_sweep(ds, "A_y_previous").A_y.values * 1e3
fc = ds.frequency_carbody.values
ft = ds.frequency_wheelset2.values
nc = sm.ncla.values
print("ncla", nc)
# point 1
for lim in (500, 750, 1000):
    m = R < lim
    L = A[m, :, 1]
    print(f"R<{lim}: leading below 0.5 mm {np.mean(L < 0.5) * 100:.0f}% of {L.size}, max {L.max():.2f}")
for i in np.flatnonzero(R < 1000):
    j = np.flatnonzero(A[i, :, 1] > 0.5)
    if len(j):
        print(
            f"  R={R[i]:.0f}: leading > 0.5 mm from {V[i, j[0]]:.1f} m/s (ncla {nc[j[0]]:+.1f}), max "
            f"{A[i, :, 1].max():.2f}"
        )
# point 2
print("point 2 per radius: rho carbody, rho trailing; carbody A (prev) at each ncla")
for i in np.flatnonzero(R <= 750):
    rc = hc._rank_corr(V[i], A[i, :, 0])
    rt = hc._rank_corr(V[i], A[i, :, 2])
    print(
        f"R={R[i]:.0f} rho_c={rc:+.2f} rho_t={rt:+.2f} | C "
        + " ".join(f"{a:.2f}({p:.2f},{f:.1f}Hz)" for a, p, f in zip(A[i, :, 0], prev[i, :, 0], fc[i]))
    )
    print("        T " + " ".join(f"{a:.2f}({f:.1f})" for a, f in zip(A[i, :, 2], ft[i])))
m = R <= 750
print(
    f"carbody R<=750: A_prev > A at {(prev[m, :, 0] > A[m, :, 0]).sum()} of {A[m, :, 0].size} points; "
    f"median ratio A/A_prev {np.median(A[m, :, 0] / prev[m, :, 0]):.2f}; freq median {np.median(fc[m]):.2f}"
)
# point 3
print("point 3: R>1000 per radius argmax ncla idx carbody/trailing, values at ncla -0.4")
for i in np.flatnonzero(R > 1000):
    print(
        f"R={R[i]:.0f} jc={np.argmax(A[i, :, 0])} jt={np.argmax(A[i, :, 2])} | C "
        + " ".join(f"{a:.1f}" for a in A[i, :, 0])
        + " | T "
        + " ".join(f"{a:.1f}" for a in A[i, :, 2])
        + " | fC "
        + " ".join(f"{f:.1f}" for f in fc[i])
    )
