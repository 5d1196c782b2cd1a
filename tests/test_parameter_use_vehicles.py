"""Every parameter of the bundled vehicle and scenario files is used (issue 10): the vehicle descriptions
(schema "vehicle": coach003, gondola000_wagon, hbbills311_wagon, hbbills311_train) by the assembly, the scenario
(bogie_coach_curve) by the run it defines. tests/test_parameter_use.py does the same for the model sets, and
tests/test_assembly.py for the hbbills311 preset set.

A value counts as used when the assembly reads it (reads recorded on the validated values, as in
test_parameter_use.py) or, where it is read inside a schema method (e.g. an inertia tensor built from roll,
pitch and yaw), when perturbing it changes the assembled model: its tables, its initial state, or its
right-hand side and diagnostics at a displaced state. The slow test perturbs every numeric value.
"""

import re

import numpy as np
import pytest
from test_parameter_use import _informational, _perturbed, _read

from raildyn import params

VEHICLES = ["coach003", "gondola000_wagon", "hbbills311_wagon", "hbbills311_train"]


#: Values that are checks of the file, not terms of the equations, while their schema field is not yet flagged
#: ``informational`` (params/schemas/blocks.py belongs to the schema work): key pattern -> reason. Each has a test
#: below that it does check something.
CHECK_ONLY = {
    r"wheelsets\.\d+\.half_length": "half the axle length: the lateral extent in which a wheelset's connection "
                                      "points must lie (like a body's box); changes no equation",
}


def _check_only(p) -> set:
    return {k for k in p.provenance if any(re.fullmatch(pat, k) for pat in CHECK_ONLY)}


def _assemble(p):
    from raildyn.assembly import assemble

    return assemble(p)


def _state(m, scale=1.0):
    """A displaced state: every coordinate of the initial state moved by a fixed pseudo-random amount (5 mm /
    5 mrad on positions, 50 mm/s on rates, times ``scale``)."""
    x = m.initial_state().copy()
    rng = np.random.default_rng(7)
    for i, name in enumerate(m.state_names):
        x[i] += scale * (5e-2 if name.endswith(":vel") else 5e-3) * rng.uniform(-1.0, 1.0)
    return x


def _fingerprint(m):
    tables = [np.asarray(getattr(m, k), float) for k in ("B", "EI", "EG", "PI", "EP", "WI", "WC", "GL")]
    tables.append(np.asarray(m.G, float)[np.isfinite(m.G)])
    out = [*tables, m.initial_state()]
    for scale in (0.2, 1.0):
        dx, d, _ = m.evaluate(_state(m, scale), 20.0)
        out += [np.asarray(dx, float), np.asarray(d, float)]
    return out


def _same(a, b):
    return all(x.shape == y.shape and np.array_equal(x, y) for x, y in zip(a, b))


_TENSOR = re.compile(r"^(bodies\.\d+\.inertia\.tensor)\.(\d)\.(\d)$")


def _perturbed_value(p, key, first=1, size=0.1):
    """``_perturbed`` of test_parameter_use, with an off-diagonal entry of an inertia tensor perturbed together
    with its mirror entry (the schema accepts symmetric tensors only, so one entry alone cannot change)."""
    m = _TENSOR.match(key)
    if m is None or m.group(2) == m.group(3):
        return _perturbed(p, key, first=first, size=size)
    v = p.get(key)
    mirror = f"{m.group(1)}.{m.group(3)}.{m.group(2)}"
    for new in ((v * (1 + size) if v else 1.0), (v * (1 - size) if v else -1.0))[::first]:
        try:
            return p.with_values({key: new, mirror: new}, source="user: symmetric perturbation (test)")
        except params.ParameterError:
            continue
    return None


def _changes(p, key, base):
    """True if perturbing ``key`` (+-10 %, else +-1 %) changes the assembled model; None if no perturbation
    gives a valid vehicle."""
    for first, size in ((1, 0.1), (-1, 0.1), (1, 0.01), (-1, 0.01)):
        q = _perturbed_value(p, key, first=first, size=size)
        if q is None:
            return None
        try:
            fp = _fingerprint(_assemble(q))
        except (ValueError, params.ParameterError):
            continue
        return not _same(fp, base)
    return None


@pytest.mark.parametrize("name", [pytest.param(n, marks=pytest.mark.slow) if n == "hbbills311_train" else n
                                  for n in VEHICLES])
def test_every_vehicle_value_is_read_or_changes_the_model(name):
    p = params.load(name)
    read = _read(p, _assemble)
    left = sorted(set(p.provenance) - read - _informational(p))
    base = _fingerprint(_assemble(p)) if left else None
    unused = [k for k in left if not _changes(p, k, base)]
    assert not unused, f"{name}: values neither read by the assembly nor changing the model: {unused}"


def test_every_scenario_value_changes_the_run(monkeypatch):
    """bogie_coach_curve: the vehicle name, duration, output step, track and speed are what the run is given
    (simulate's arguments recorded instead of integrating): each value, perturbed, changes them, or is refused
    by the track layout because its neighbour must match (a transition's end cant and the curve's cant)."""
    import importlib

    sim = importlib.import_module("raildyn.simulate")  # the module (raildyn.simulate is also the function)
    from raildyn.assembly import run_scenario

    calls = []

    def record(model, layout, speed, duration, **kw):
        calls.append(repr((vars(layout), getattr(speed, "__dict__", speed), duration, sorted(kw.items()))))
        return None

    monkeypatch.setattr(sim, "simulate", record)
    p = params.load("bogie_coach_curve")
    run_scenario(p)
    base = calls[-1]
    inert = []
    for key in sorted(set(p.provenance) - _informational(p)):
        if key == "vehicle":
            continue  # a name: read by run_scenario (checked below)
        q = _perturbed(p, key)
        assert q is not None, key
        try:
            run_scenario(q)
        except ValueError as e:  # read, and checked against the next segment
            assert "add a transition" in str(e) or "must match" in str(e), e
            continue
        if calls[-1] == base:
            inert.append(key)
    assert not inert, f"bogie_coach_curve: values that do not change the run: {inert}"
    assert "vehicle" in _read(p, lambda tp: run_scenario(tp))


@pytest.mark.slow
@pytest.mark.parametrize("name", VEHICLES)
def test_every_numeric_vehicle_value_changes_the_model(name):
    """Each numeric value (for the train: the couplings between the wagons, whose wagon values are the
    hbbills311_wagon ones), perturbed by 10 % (or 1 %, or downwards where the schema refuses; an off-diagonal
    inertia entry with its mirror), changes the assembled model, or is flagged informational in its schema (or
    here, CHECK_ONLY, with the reason and a test of what it checks). Measured 2026-12-23 on the shared 2-core
    machine: coach003 83 s, gondola000_wagon 337 s (wall, at load 6-8)."""
    p = params.load(name)
    base = _fingerprint(_assemble(p))
    keys = sorted(set(p.provenance) - _informational(p) - _check_only(p))
    if name == "hbbills311_train":  # the couplings: connections after the three wagons' own
        n_own = len(params.load("hbbills311_wagon").values.connections)
        keys = [k for k in keys if not k.startswith("connections.") or int(k.split(".")[1]) >= 3 * n_own]
    inert, impossible = [], []
    for key in keys:
        if _perturbed_value(p, key) is None:
            continue  # a name or a flag
        r = _changes(p, key, base)
        (impossible if r is None else inert if not r else []).append(key)
    assert not impossible, f"{name}: no perturbation of {impossible} gives a valid vehicle"
    assert not inert, f"{name}: values that change nothing in the assembled model: {inert}"


def test_a_body_box_checks_the_connection_points():
    """The box of a body is informational for the equations but not idle: shrinking the carbody's box so
    that a suspension point falls outside is an error naming the connection and the box."""
    p = params.load("coach003")
    x0, x1 = p.get("bodies.0.box.x.0"), p.get("bodies.0.box.x.1")
    q = p.with_values({"bodies.0.box.x.0": 0.5 * (x0 + x1) - 0.01, "bodies.0.box.x.1": 0.5 * (x0 + x1) + 0.01})
    with pytest.raises(params.ParameterError, match=r"connections\.\d+\.[ab]: point .* lies outside body "
                                                    r"'carbody' \(its box x"):
        _assemble(q)


def test_a_wheelset_half_length_checks_the_connection_points():
    """A wheelset's ``half_length`` (gondola000_wagon: 1.2 m, the axle boxes at 1.018 +- 0.09 m) is a check of
    the file (CHECK_ONLY): shortened so that an axle-box point falls outside, it is an error naming the
    connection and the wheelset."""
    p = params.load("gondola000_wagon")
    assert _check_only(p) == {f"wheelsets.{i}.half_length" for i in range(4)}
    with pytest.raises(params.ParameterError, match=r"connections\.\d+\.b: point .* lies outside body "
                                                    r"'wheelset1'"):
        _assemble(p.with_values({"wheelsets.0.half_length": "1.0 m"}))
