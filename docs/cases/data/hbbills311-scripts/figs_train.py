import sys

import matplotlib
import xarray as xr

matplotlib.use("Agg")
from raildyn.cases import hbbills311_train as ht

d = sys.argv[1]
figs = ht.sweep_figures(xr.open_dataset(f"{d}/results.nc"))
for i, (name, f) in enumerate(figs.items()):
    f.savefig(f"{d}/fig{i}.png", dpi=70)
    print(i, name)
