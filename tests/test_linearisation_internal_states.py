"""Linearisation of assembled vehicles with internal element states (issue 12, 'Linearisation'): the bundled
bogie coach with its secondary longitudinal (yaw) damping as dampers with series stiffness (damper elongation
``u``, a first-order state), and the Hbbills 311 wagon (leaf-spring and link friction states).

References, independent of the linearisation code:
- a damper with a very stiff series spring is the plain viscous damper: the coach's linear critical speed with
  ``k_series = 1e9 N/m`` equals that of the bundled coach (viscous ``c_x``), within 0.3 % (measured 0.007 %);
- the nonlinear simulation: below the linear critical speed of the coach with soft series springs a small
  lateral perturbation decays, above it it grows (the test of tests/test_assembly.py, on this vehicle);
- for the wagon, tests/test_bifurcation.py compares its linear critical speed (``linear_system(V,
  x0="running")``) with the ramping method's stability limit (within 1 m/s).
"""

import numpy as np
import pytest
import tomli_w

from raildyn import params, simulate
from raildyn.analysis import critical_speed
from raildyn.assembly import assemble
from raildyn.track.layout import TrackLayout


def coach_with_series_dampers(k_series: str):
    """The bundled seed 003 coach (coach003) with each secondary spring's longitudinal damping (25 kN s/m per
    side, seed 003) moved into a damper with series stiffness ``k_series`` at the same points."""
    raw = params.load("coach003").to_dict()
    extra = []
    for conn in raw["connections"]:
        if conn["name"].endswith(".secondary"):
            cx = conn["c"][0]
            conn["c"][0] = {"value": "0 N*s/m", "source": "user: moved into the series damper (test)"}
            extra.append({"name": conn["name"].replace("secondary", "yaw_damper"), "type": "damper", "axis": "x",
                          "a": conn["a"], "b": conn["b"], "c": cx,
                          "k_series": {"value": k_series, "source": "assumed: test of the series stiffness"}})
    raw["connections"] += extra
    return assemble(params.loads(tomli_w.dumps(raw), source="coach003 with series dampers (test)"))


@pytest.fixture(scope="module")
def soft():
    return coach_with_series_dampers("2 MN/m")


def test_linear_system_keeps_the_damper_states_and_has_the_jacobians_eigenvalues(soft):
    V = 40.0
    sys = soft.linear_system(V)
    assert sys.n_internal == 4 and all(n.endswith(".u") for n in sys.internal)
    assert set(sys.internal_units) == {"m"}
    lam = np.linalg.eigvals(sys.state_space()[0])
    lam_j = np.linalg.eigvals(soft.jacobian(V)[0])
    for mu in lam_j[np.abs(lam_j) > 1e-3]:
        assert np.min(np.abs(lam - mu)) < 1e-6 * abs(mu)


def test_stiff_series_spring_is_the_viscous_damper_and_soft_moves_the_critical_speed(soft):
    base = critical_speed(assemble("coach003"), (10.0, 120.0))
    stiff = critical_speed(coach_with_series_dampers("1e9 N/m"), (10.0, 120.0))
    s = critical_speed(soft, (10.0, 120.0))
    assert base.status == stiff.status == s.status == "ok"
    assert stiff.speed == pytest.approx(base.speed, rel=3e-3)
    # at 2 MN/m the series spring matters (measured on coach003: 66.35 -> 67.82 m/s, +2.2 %; near the 6 Hz
    # hunting frequency the damper of 25 kN s/m works as 20 kN s/m in parallel with 0.4 MN/m)
    assert abs(s.speed - base.speed) > 0.01 * base.speed


def test_small_perturbations_decay_below_and_grow_above_the_linear_critical_speed(soft):
    vc = critical_speed(soft, (10.0, 120.0)).speed
    x0 = soft.initial_state()
    for name in ("wheelset1.y", "wheelset3.y"):
        x0[soft.state_index(name)] = 1e-4
    amps = {}
    for f in (0.85, 1.15):
        r = simulate(soft, TrackLayout().tangent(vc * 12.0 + 200.0), f * vc, 10.0, x0=x0, dt_out=0.01,
                     outputs=("bodies",))
        assert r.status == "ok", r.message
        amps[f] = (r.amplitude("wheelset1", window=(0.0, 2.0)), r.amplitude("wheelset1", window=(8.0, 10.0)))
    assert amps[0.85][1] < 0.5 * amps[0.85][0]
    assert amps[1.15][1] > amps[1.15][0]
