"""One file per vehicle (issue 13): the seed 000 gondola is the vehicle file ``gondola000_wagon``; the set of the
linear case ``gondola000`` (schema ``freight_wagon_vertical``) is derivable from it
(``raildyn.models.wagon000.vertical_parameters``), given what the vehicle file does not describe separately: the
empty body (the vehicle file's carbody is body and freight as one rigid body) and the equivalent viscous
resistance of the friction damper (its wedges are dry friction).

Reference: the bundled ``gondola000.toml``, written independently of the vehicle file from seed 000 and the
public data of the 12-132 gondola (freight block on the floor, the largest that fits with its centre at x0, b0).
The vehicle file's carbody values are rounded to 6-8 significant digits, so the derived freight agrees to
relative 2e-4 (measured: 1.2e-5, the block's height, from differences of moments of inertia); the case's
results (every number of its summary and datasets) to relative 1e-5 (measured: 2.2e-7).
"""

import numpy as np
import pytest

from raildyn import cases, params
from raildyn.cases import CaseOptions
from raildyn.models.wagon000 import FreightWagonVertical, vertical_parameters

RTOL_VALUES = 2e-4
RTOL_RESULTS = 1e-5


@pytest.fixture(scope="module")
def pair():
    g = params.load("gondola000")
    return g, vertical_parameters("gondola000_wagon", body=g.raw["body"], damping=g.raw["suspension"]["damping"])


def test_derived_set_equals_the_bundled_linear_set(pair):
    g, d = pair
    assert d.schema == "freight_wagon_vertical" and d.missing_provenance() == []
    assert set(d.provenance) == set(g.provenance)
    for key in sorted(g.provenance):
        assert d.get(key) == pytest.approx(g.get(key), rel=RTOL_VALUES, abs=1e-9), key
    # what is derived says so, and from which file
    for key in ("freight.mass", "freight.x0", "freight.z0", "freight.height", "suspension.stiffness",
                "geometry.bogie_centre_distance", "geometry.bogie_wheelbase"):
        assert d.provenance[key].startswith("derived: bundled:gondola000_wagon"), key
    # the freight's height above the body centre comes from the products of inertia, and lands where the
    # linear set puts the block: on the floor, z0 = -(body height - block height) / 2 (within 1e-4: gondola000
    # gives z0 rounded to 5 digits, -1.0496 m for -1.049575 m, and the vehicle file was written from it)
    v = d.values
    assert v.freight.z0 == pytest.approx(-(v.body.height - v.freight.height) / 2, rel=1e-4)


def test_the_case_gives_the_same_results_from_the_derived_set(pair):
    g, d = pair
    case = cases.get("gondola000")
    r0, r1 = (case.run(p, CaseOptions(quick=True, figures=False)) for p in (g, d))
    assert r0.status == r1.status == "ok"

    def flat(s, pre=""):
        for k, x in s.items():
            if isinstance(x, dict):
                yield from flat(x, f"{pre}{k}.")
            elif isinstance(x, list) and all(isinstance(e, int | float) for e in x):
                yield from ((f"{pre}{k}.{i}", float(e)) for i, e in enumerate(x))
            elif isinstance(x, int | float) and not isinstance(x, bool):
                yield f"{pre}{k}", float(x)

    a, b = dict(flat(r0.summary)), dict(flat(r1.summary))
    assert set(a) == set(b) and len(a) > 50
    for k in a:
        assert b[k] == pytest.approx(a[k], rel=RTOL_RESULTS, abs=1e-12), k
    assert set(r0.datasets) == set(r1.datasets)
    for name, ds in r0.datasets.items():
        for var in ds.data_vars:
            np.testing.assert_allclose(r1.datasets[name][var].values, ds[var].values, rtol=RTOL_RESULTS,
                                       atol=1e-12 * float(np.abs(ds[var].values).max() or 1.0),
                                       err_msg=f"{name}.{var}")
    # and the model built from it is the same model
    w0, w1 = FreightWagonVertical.from_params(g), FreightWagonVertical.from_params(d)
    np.testing.assert_allclose(w1.combined.inertia, w0.combined.inertia, rtol=1e-6, atol=1e-3)


def test_what_does_not_fit_the_linear_model_is_a_clear_error(pair):
    g, _ = pair
    body, damping = g.raw["body"], g.raw["suspension"]["damping"]
    with pytest.raises(TypeError, match=r"body must be the \[body\] table"):
        vertical_parameters("gondola000_wagon", body=g.values.body, damping=damping)
    with pytest.raises(ValueError, match=r"hbbills311_wagon: 0 spring sets with friction wedges.*four"):
        vertical_parameters("hbbills311_wagon", body=body, damping=damping)
    with pytest.raises(ValueError, match=r"gondola000_wagon: no body 'car'.*bodies: carbody, bolster1"):
        vertical_parameters("gondola000_wagon", body=body, damping=damping, carbody="car")
    heavy = {**body, "mass": {"value": "80 t", "source": "user: test"}}
    with pytest.raises(ValueError, match=r"not more than the empty body's 80000 kg: no freight"):
        vertical_parameters("gondola000_wagon", body=heavy, damping=damping)
    # one spring set softer than the others: the linear model has four equal sets
    w = params.load("gondola000_wagon")
    i = next(i for i, c in enumerate(w.values.connections) if c.type == "friction_wedge")
    soft = w.with_values({f"connections.{i}.k": "150 t/m"})
    with pytest.raises(ValueError, match=r"spring-set stiffnesses .* differ"):
        vertical_parameters(soft, body=body, damping=damping)
    # a body box that cannot leave a freight block
    wide = {**body, "width": {"value": "10 m", "source": "user: test"}}
    with pytest.raises(ValueError, match=r"not that of an axis-parallel freight block"):
        vertical_parameters("gondola000_wagon", body=wide, damping=damping)
