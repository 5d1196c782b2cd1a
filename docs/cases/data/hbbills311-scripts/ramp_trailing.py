import xarray as xr

from raildyn.analysis.bifurcation import window_amplitudes

for tag in ("R300", "R1000"):
    for k in ("up", "down") + (("down_high",) if tag == "R300" else ()):
        ds = xr.open_dataset(f"out/hbbills311-curve/ramp_{k}_{tag}.nc")
        w = window_amplitudes(
            ds, ["carbody", "wheelset1", "wheelset2"], start=float(ds.attrs["t_ramp"]), window=1.0, detrend="linear"
        )
        V = w["speed"].values
        for b in ("carbody", "wheelset2"):
            a = w["A_y"].sel(body=b).values * 1e3
            out = []
            for thr in (0.2, 0.5, 1.0, 3.0):
                s = V[a > thr]
                out.append(f">{thr}mm: {s.min():.1f}-{s.max():.1f}" if len(s) else f">{thr}mm: none")
            print(tag, k, b, f"max {a.max():.2f}", "; ".join(out))
        a = w["A_y"].sel(body="wheelset2").values * 1e3
        print("   trailing:", " ".join(f"{v:.1f}:{x:.2f}" for v, x in zip(V[::2], a[::2])))
