"""Seed 002's A_y map (Fig. 4) as a first-class result: the statements of the paper about it (issue 16, points
1-5) as criteria, the Fig. 4 layout drawn by ``raildyn report`` of the map sweep, and (slow, ``make validate``)
the reproduction checks against the paper.

The fast tests check the criteria on maps constructed to satisfy or to violate each statement, so that they can
fail; the slow ones run the model. Reference: seed 002 sec. 4 (Figs. 4-6), ../shared/reference/wagon-hbbills311.md.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from raildyn.cases import hbbills311_curve as hc
from raildyn.track.layout import speed_for_ncla

RADII = np.arange(250.0, 2001.0, 50.0)
NCLA = np.linspace(-0.8, 0.8, 9)
ROOT = Path(__file__).resolve().parents[1]


def _paper_like_map(*, peak_radius=400.0):
    """A map with seed 002's features: leading wheelset 0 for R < 1000 m; carbody and trailing wheelset rising
    with speed for R <= 750 m; for R > 1000 m a maximum at an intermediate n.c.l.a. index that moves up with R;
    the largest amplitudes around ``peak_radius``."""
    V = np.array([[float(speed_for_ncla(a, R, 0.15)) for a in NCLA] for R in RADII])
    A = np.zeros((len(RADII), len(NCLA), 3))
    for i, R in enumerate(RADII):
        size = 8e-3 * np.exp(-((R - peak_radius) / 300.0) ** 2) + 1e-3
        if R <= 1000.0:
            shape = np.linspace(0.1, 1.0, len(NCLA))  # rising with speed
        else:
            top = 1 + int(round(6 * (R - 1000.0) / 1000.0))  # intermediate index 1..7, rising with R
            shape = 1.0 - 0.15 * np.abs(np.arange(len(NCLA)) - top)
        A[i, :, 0] = size * shape
        A[i, :, 2] = 0.8 * size * shape
        A[i, :, 1] = 0.0 if R < 1000.0 else 0.3 * size * shape
    return xr.Dataset({"A_y": (("R", "ncla", "body"), A), "speed": (("R", "ncla"), V)},
                      coords={"R": RADII, "ncla": NCLA, "body": list(hc.BODIES)})


def _verdicts(smap, **kw):
    return {c["point"]: c["verdict"] for c in hc.claims(smap, **kw)}


def test_claims_hold_on_a_map_with_the_papers_features():
    v = _verdicts(_paper_like_map(), onset_up=22.5, lowest_down=12.5)
    assert v == {1: "holds", 2: "holds", 3: "holds", 4: "holds", 5: "holds"}


def test_claims_fail_where_the_map_differs():
    smap = _paper_like_map(peak_radius=1500.0)  # largest amplitudes at large radius (the inversion)
    assert _verdicts(smap)[4] == "not"
    lead = smap.copy(deep=True)
    lead["A_y"][dict(body=1)] = 2e-3  # leading wheelset oscillating everywhere
    assert _verdicts(lead)[1] == "not"
    falling = smap.copy(deep=True)
    falling["A_y"].values[:, :, [0, 2]] = falling["A_y"].values[:, ::-1][:, :, [0, 2]]  # falling with speed
    assert _verdicts(falling)[2] == "not"
    flat = smap.copy(deep=True)
    big = flat["R"].values > 1000.0
    flat["A_y"].values[big] = flat["A_y"].values[big][:, :, :] * 0 + np.linspace(0, 1e-3, 9)[None, :, None]
    assert _verdicts(flat)[3] == "not"  # maximum at the highest speed for every large radius
    # point 5: the state (ramp up leaves at 30 m/s, kicked ramp down periodic to 17.5 m/s)
    assert _verdicts(smap, onset_up=30.0, lowest_down=17.5)[5] == "partly"
    assert _verdicts(smap, onset_up=None, lowest_down=17.5)[5] == "not"


def test_sweep_results_in_fig4_layout_and_report_hook():
    """The map sweep's results.nc (radius x ncla, summary figures in mm) turn into the case's map, and the
    report of the sweep gets the Fig. 4 layout (three panels, one line per radius) and the map."""
    from raildyn import cases
    from raildyn.report.sweep import _case_figures

    smap = _paper_like_map()
    mm = {f"A_y_{b}": (("radius", "ncla"), smap["A_y"].values[:, :, k] * 1e3, {"units": "mm"})
          for k, b in enumerate(hc.BODIES)}
    mm |= {f"A_y_detrended_{b}": (("radius", "ncla"), 0.5 * smap["A_y"].values[:, :, k] * 1e3)
           for k, b in enumerate(hc.BODIES)}
    res = xr.Dataset(mm | {"speed": (("radius", "ncla"), smap["speed"].values),
                           "status": (("radius", "ncla"), np.full(smap["speed"].shape, "ok"))},
                     coords={"radius": RADII, "ncla": NCLA, "radius_si": ("radius", RADII),
                             "ncla_si": ("ncla", NCLA)})
    back = hc.map_from_sweep(res)
    np.testing.assert_allclose(back["A_y"].values, smap["A_y"].values, rtol=1e-12)
    assert hc.map_from_sweep(res, "A_y_detrended")["A_y"].values[5, 3, 0] == pytest.approx(
        0.5 * smap["A_y"].values[5, 3, 0])
    figs = hc.sweep_figures(res)
    fig4 = next(f for cap, f in figs.items() if cap.startswith("Fig. 4 layout: A_y"))
    panels = [ax for ax in fig4.axes if ax.get_ylabel().startswith("A_y")]
    assert [ax.get_ylabel() for ax in panels] == ["A_y carbody [mm]", "A_y leading wheelset [mm]",
                                                  "A_y trailing wheelset [mm]"]
    assert all(len(ax.lines) == len(RADII) for ax in panels)
    assert len(figs) == 3
    assert cases.get("hbbills311-curve").sweep_figures is hc.sweep_figures
    html = "".join(_case_figures("hbbills311-curve", res))
    assert html.count("<img") == 3 and "Figures of case hbbills311-curve" in html
    assert _case_figures("no-such-case", res) == []
    with pytest.raises(ValueError, match="lack"):
        hc.map_from_sweep(res.drop_vars("A_y_carbody"))


def test_shipped_train_map_sweep_and_point_case():
    """examples/sweeps/hbbills311-train-map.toml spans the paper's grid (Figs. 9-10 as Fig. 4), and a point of
    the train case gives every figure the sweep keeps, inner buffer loaded and outer idle in the curve."""
    from raildyn import cases
    from raildyn.sweep import load_spec

    spec = load_spec(ROOT / "examples" / "sweeps" / "hbbills311-train-map.toml")
    assert spec.shape == (36, 9) and spec.extra == {"grid": "point"}
    res = cases.run("hbbills311-train", quick=True, figures=False, extra={"grid": "point"},
                    overrides={"study.radius": "300 m", "study.ncla": "0.4 m/s**2"})
    for key in spec.keep:
        assert np.isfinite(res.summary[key]), key
    assert res.summary["inner_buffer_force_2_3 [kN]"] > 1.0
    assert res.summary["outer_buffer_force_2_3 [kN]"] == pytest.approx(0.0, abs=0.1)


# ------------------------------------------------------------------------------ slow: reproduction checks
@pytest.fixture(scope="module")
def full_map(tmp_path_factory):
    """The coarse map sweep (examples/sweeps/hbbills311-map-coarse.toml: 11 radii x the paper's 9 speeds, 99
    points, about 3 min on two free cores), the grid docs/cases/hbbills311.md reports."""
    from raildyn.sweep import run_sweep

    out = tmp_path_factory.mktemp("map") / "sweep"
    ds = run_sweep(ROOT / "examples" / "sweeps" / "hbbills311-map-coarse.toml", out, workers=2)
    return hc.map_from_sweep(ds), hc.map_from_sweep(ds, "A_y_detrended")


#: verdicts of the bundled (unfitted) set on the coarse map, as docs/cases/hbbills311.md reports them (the full
#: map's coarse-grid subset, current physics: point 2 went from "partly" to "not" with the corrections of
#: 2026-12-23, the carbody's rank correlation with speed at 1 of the 6 radii R <= 750 m instead of 4)
EXPECTED = {1: "not", 2: "not", 3: "not", 4: "not"}


def _point(n):
    marks = [pytest.mark.slow]
    if EXPECTED[n] != "holds":  # strict: passes (and so fails) once the model reproduces the statement
        marks.append(pytest.mark.xfail(strict=True, reason=f"docs/cases/hbbills311.md: point {n} "
                                                          f"{EXPECTED[n]} on the bundled set"))
    return pytest.param(n, marks=marks, id=f"point{n}")


@pytest.mark.parametrize("point", [_point(n) for n in (1, 2, 3, 4)])
def test_map_against_seed002(full_map, point):
    """Points 1-4 of issue 16 on the coarse map, criteria of :func:`raildyn.cases.hbbills311_curve.claims`, the
    paper's statements the reference (seed 002 sec. 4, Fig. 4)."""
    smap, _ = full_map
    verdict = {c["point"]: c for c in hc.claims(smap)}[point]
    assert verdict["verdict"] == "holds", verdict["numbers"]


@pytest.mark.slow
def test_map_verdicts_are_the_documented_ones(full_map):
    """The documented verdicts (EXPECTED) are those of the current model: a model change that moves one of them
    fails here until docs/cases/hbbills311.md says so."""
    smap, _ = full_map
    got = {c["point"]: c["verdict"] for c in hc.claims(smap)}
    assert {k: got[k] for k in EXPECTED} == EXPECTED


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="docs/cases/hbbills311.md: point 5 not reproduced (the R = 300 m attractor "
                                       "lies above 26 m/s in the model)")
def test_r300_ramps_against_seed002():
    """Point 5 (seed 002 Figs. 5-6): the R = 300 m ramp up leaves the stationary solution at 22 +/- 2 m/s and
    the ramp down stays periodic down to 12 +/- 2 m/s (carbody A_y > 1 mm in 1 s windows, drift removed)."""
    from raildyn.models.freight_wagon import FreightWagon

    m = FreightWagon("hbbills311")
    _, up = hc.ramp(m, 300.0, 10.0, 30.0, hold=15.0)
    _, dn = hc.ramp(m, 300.0, 22.0, 8.0, hold=15.0, kick=0.3)
    on = up["speed"].values[up["A_y"].values > 1e-3]
    lo = dn["speed"].values[dn["A_y"].values > 1e-3]
    c = hc.claims(_paper_like_map(), onset_up=on.min() if len(on) else None,
                  lowest_down=lo.min() if len(lo) else None)[-1]
    assert c["point"] == 5 and c["verdict"] == "holds", c["numbers"]


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="docs/cases/hbbills311.md: the trailing wagon's carbody keeps a 3 Hz "
                                       "oscillation of about 1.3 mm at R = 300 m (paper: below 0.3 mm)")
def test_train_trailing_wagon_against_seed002():
    """Seed 002 sec. 5.2: the trailing wagon's carbody 'settles always on the stationary solution', apart from
    oscillations not exceeding 0.3 mm for small radii. R = 300 m at +0.8 m/s^2, 30 s after the whole train is in
    the full curve, A_y with the linear drift over the last 4 s removed (so that creep does not count)."""
    from raildyn import cases

    res = cases.run("hbbills311-train", figures=False, extra={"grid": "point"},
                    overrides={"study.radius": "300 m", "study.ncla": "0.8 m/s**2", "study.settle": "30 s"})
    assert res.summary["A_y_detrended_trailing_carbody [mm]"] < 0.3
