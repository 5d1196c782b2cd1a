"""R = 300 m: the small trailing-wheelset flange oscillation (7-8 Hz) followed at constant speed down from a
curve entry at 23.1 m/s and up from one at 14 m/s (10 s per step, A_y over the last 3 s, drift removed)."""

import json

from raildyn.analysis.bifurcation import continuation
from raildyn.cases.hbbills311_curve import _layout
from raildyn.models.freight_wagon import FreightWagon

if __name__ == "__main__":
    m = FreightWagon("hbbills311")
    down = [23.1, 22.0, 21.0, 20.0, 19.0, 18.0, 17.0, 16.0, 15.0, 14.0, 12.0]
    up = [14.0, 15.0, 16.0, 17.0, 18.0, 19.0, 20.0, 21.0, 22.0, 23.1]
    out = {}
    for name, sp in (("down from 23.1", down), ("up from 14", up)):
        lay = _layout(300.0, m.params, 200.0 + max(sp) * (12.0 + len(sp) * 10.0 + 20.0))
        r = continuation(m, lay, sp, settle=12.0, hold=10.0, window=3.0)
        ds = r.to_xarray()
        out[name] = {
            b: [round(float(x) * 1e3, 3) for x in ds["A_y"].sel(body=b).values]
            for b in ("carbody", "wheelset1", "wheelset2")
        }
        out[name]["speed"] = [float(s) for s in ds["speed"].values]
        print(name)
        for b in ("carbody", "wheelset2"):
            print("  ", b, " ".join(f"{s:.1f}:{a:.2f}" for s, a in zip(out[name]["speed"], out[name][b])))
    json.dump(out, open("out/cont_small_R300.json", "w"), indent=1)
