import numpy as np

S = np.genfromtxt("docs/cases/data/hbbills311-map.csv", delimiter=",", names=True, dtype=None, encoding=None)
T = np.genfromtxt("docs/cases/data/hbbills311-train-map.csv", delimiter=",", names=True)
def key(R, a):
    return (int(round(R)), round(float(a), 1))
s = {key(r["R_m"], r["ncla_m_s2"]): r for r in S}
pairs = [(s[key(t["R_m"], t["ncla_m_s2"])], t) for t in T]
for wag in ("central", "trailing"):
    for b, sb in (("carbody", "carbody"), ("trailing", "trailing")):
        x = np.array([p[0][f"A_y_det_{sb}_mm"] for p in pairs])
        y = np.array([p[1][f"Ay_det_{wag}_{b}_mm"] for p in pairs])
        R = np.array([p[1]["R_m"] for p in pairs])
        for lab, m in (("all", R > 0), ("R 300-800", (R >= 300) & (R <= 800)), ("R>=1000", R >= 1000)):
            print(
                f"{wag:8s} {b:8s} {lab:9s} single median {np.median(x[m]):.2f} train median {np.median(y[m]):.2f}  "
                f"max {x[m].max():.2f} vs {y[m].max():.2f}; train < single at {np.mean(y[m] < x[m]) * 100:.0f}%"
            )
