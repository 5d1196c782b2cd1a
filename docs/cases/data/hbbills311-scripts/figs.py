import sys

import matplotlib
import xarray as xr

matplotlib.use("Agg")
from raildyn.cases import hbbills311_curve as hc

d = sys.argv[1]
ds = xr.open_dataset(f"{d}/results.nc")
figs = hc.sweep_figures(ds)
for i, (name, f) in enumerate(figs.items()):
    f.savefig(f"{d}/fig{i}.png", dpi=80)
    print(i, name)
