"""The vehicle assembly (issue 12): parity with the hand-coded Hbbills 311 wagon, the bundled vehicle files,
bad input, a four-axle bogie coach from its file alone, linearisation, the keyed numba cache.

Parity reference: tests/data/hbbills311_reference.json, recorded with the hand-coded model of commit 035b197
by benchmarks/record_hbbills311_reference.py (same script, same public calls, same creep law). Tolerances
from issue 12: mean offsets within 0.2 mm, A_y within 0.3 mm or 5 %, buffer forces within 5 %.
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from raildyn import params, simulate
from raildyn.assembly import assemble
from raildyn.params import ParameterError
from raildyn.track.layout import TrackLayout, speed_for_ncla
from raildyn.units import G0

HERE = Path(__file__).parent
REF = json.loads((HERE / "data" / "hbbills311_reference.json").read_text())
BENCH = HERE.parent / "benchmarks"


def _record():
    import importlib.util

    spec = importlib.util.spec_from_file_location("record_ref", BENCH / "record_hbbills311_reference.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _check_point(ref, new):
    assert new["status"] == "ok"
    for b in ("carbody", "wheelset1", "wheelset2"):
        assert new[f"{b}.y_mean"] == pytest.approx(ref[f"{b}.y_mean"], abs=0.2e-3), b
        tol = max(0.3e-3, 0.05 * ref[f"{b}.A_y"])
        assert new[f"{b}.A_y"] == pytest.approx(ref[f"{b}.A_y"], abs=tol), b


@pytest.fixture(scope="module")
def wagon():
    from raildyn.models import FreightWagon

    return FreightWagon(params.load("hbbills311"))


PARITY_SUPERSEDED = (
    "the reference values were recorded with the hand-coded model of 035b197, before two corrections of the "
    "physics merged after the parity check: Polach's creep law with spin (issue 10) and the frame-roll sign of "
    "the suspension kinematics in cant transitions (the assessment found it; tests/test_assessment_twist.py). "
    "Parity with the same physics was verified on the assembly branch before they landed (all points within "
    "tolerance; table in docs/vehicles.md); the hand-coded model no longer exists to compare against")


@pytest.mark.skip(reason=PARITY_SUPERSEDED)
@pytest.mark.slow
def test_parity_with_hand_coded_wagon_all_points_and_train(wagon):
    rec = _record()
    for ref in REF["points"]:
        _check_point(ref, rec.point(wagon, ref["R"], ref["V"]))
    from raildyn.models import FreightWagon

    tr = rec.train(FreightWagon("hbbills311", n_wagons=3), REF["train"]["R"], REF["train"]["V"])
    for key, val in REF["train"].items():
        if key.endswith(("buffer_left", "buffer_right")):
            assert tr[key] == pytest.approx(val, rel=0.05, abs=100.0), key


@pytest.mark.parametrize("n, name", [(1, "hbbills311_wagon"), (3, "hbbills311_train")])
def test_bundled_vehicle_files_are_the_preset(n, name):
    """The bundled vehicle files hold the same description as the FreightWagon preset emits."""
    from raildyn.models.freight_wagon import wagon_description
    from raildyn.params import _build

    p = params.load("hbbills311")
    emitted = _build(wagon_description(p, n), "preset")
    assert params.load(name).values == emitted.values


def test_vehicle_file_assembles_like_the_preset(wagon):
    v = assemble("hbbills311_wagon")
    assert v.state_names == wagon.state_names
    np.testing.assert_array_equal(v.EP, wagon.EP)
    x = wagon.initial_state()
    x[wagon.state_index("wheelset1.y")] = 2e-3
    np.testing.assert_allclose(v.evaluate(x, 15.0)[0], wagon.evaluate(x, 15.0)[0], rtol=1e-12, atol=1e-12)


def test_protocol_state_names_and_static_equilibrium(wagon):
    """Contract names; at rest on tangent track the wheels carry the weight (vehicle weight / 4 each)."""
    assert wagon.bodies == ["carbody", "wheelset1", "wheelset2"]
    assert "wheelset1.y:vel" in wagon.state_names and wagon.state_names[-1] == "track.s"
    assert wagon.wheel_names() == ["wheelset1.left", "wheelset1.right", "wheelset2.left", "wheelset2.right"]
    p = wagon.params.values
    np.testing.assert_allclose(wagon.Q0, (p.carbody.mass / 2 + p.wheelset.mass) * G0 / 2, rtol=1e-12)
    res = simulate(wagon, TrackLayout().tangent(500.0), 1.0, 0.5, dt_out=0.05)
    ds = res.dataset
    assert "wear_number" in ds and "Q0" in ds and ds.attrs["friction_coefficient"] == 0.4
    assert set(("y", "z", "phi_x", "phi_y", "psi")) <= set(ds.data_vars)


# ------------------------------------------------------------------------------------------- bad input
def _raw_bogie():
    import tomllib

    from raildyn.params import _bundled_dir

    return tomllib.loads((_bundled_dir() / "coach003.toml").read_text())


def _assemble_raw(raw, tmp_path):
    import tomli_w

    f = tmp_path / "my_vehicle.toml"
    f.write_text(tomli_w.dumps(raw))
    return assemble(str(f))


def test_error_connection_to_missing_body(tmp_path):
    raw = _raw_bogie()
    raw["connections"][0]["b"]["body"] = "wheelset9"
    with pytest.raises(ParameterError, match=r"(?s)my_vehicle.toml.*connections\.0\.b\.body.*'wheelset9', "
                                             r"which does not exist; did you mean 'wheelset\d'"):
        _assemble_raw(raw, tmp_path)


def test_error_point_outside_body(tmp_path):
    raw = _raw_bogie()
    raw["connections"][2]["a"]["z"] = 3.0
    with pytest.raises(ParameterError, match=r"(?s)connections\.2\.a: point .* lies outside body 'bogie1'.*allowed"):
        _assemble_raw(raw, tmp_path)


def test_error_missing_profile(tmp_path):
    raw = _raw_bogie()
    raw["contact"]["wheel_profile"]["value"] = "S1003"
    with pytest.raises(ParameterError, match=r"(?s)contact\.wheel_profile: profile 'S1003' is neither.*did you mean "
                                             r"'S1002'.*bundled: S1002, UIC60"):
        _assemble_raw(raw, tmp_path)


def test_error_misspelt_profile_in_wagon_set_lists_bundled():
    """issue 10: a misspelt profile is an error listing the bundled profiles (no silent stand-in)."""
    from raildyn.models import FreightWagon

    p = params.load("hbbills311").with_values({"contact.wheel_profile": "S1003"})
    with pytest.raises(ParameterError, match=r"contact\.wheel_profile: profile 'S1003'.*bundled: S1002"):
        FreightWagon(p)


def test_error_negative_stiffness(tmp_path):
    raw = _raw_bogie()
    raw["connections"][0]["k"][1] = {"value": "-2.5 MN/m", "source": "user: test"}
    with pytest.raises(ParameterError, match=r"(?s)connections\.0\.spring_damper\.k\.1.*greater than or equal to 0"):
        _assemble_raw(raw, tmp_path)


def test_error_vehicle_not_held(tmp_path):
    """Secondary springs without lateral stiffness: the carbody is free laterally."""
    raw = _raw_bogie()
    for c in raw["connections"]:
        if c["name"].endswith("secondary"):
            c["k"][1] = {"value": 0.0, "source": "user: test"}
    with pytest.raises(ParameterError, match=r"body 'carbody' is not held in y"):
        _assemble_raw(raw, tmp_path)


# ------------------------------------------------------------------------------------------- bogie coach
@pytest.fixture(scope="module")
def coach():
    """The seed 003 coach (coach003; the former bundled ``bogie_coach`` is its deprecated alias)."""
    return assemble("coach003")


def test_bogie_coach_is_a_deprecated_alias_of_coach003():
    """Issue 13, one file per vehicle: the former bundled ``bogie_coach`` was the seed 003 coach of coach003
    (same bodies, wheelsets, suspension and contact) with the carbody's centre of mass assumed at 1.80 m instead
    of coach003's 2.162 m; the old name loads coach003, with a DeprecationWarning naming it, from Python, from a
    scenario file and in ``assemble``."""
    with pytest.warns(DeprecationWarning, match=r"'bogie_coach' is the same vehicle as 'coach003'.*"
                                                r"params\.load\('coach003'\)"):
        old = params.load("bogie_coach")
    assert old == params.load("coach003") and old.name == "coach003"
    assert "bogie_coach" not in params.available() and "bogie_coach" in params.ALIASES
    with pytest.warns(DeprecationWarning, match="same vehicle as 'coach003'") as rec:
        assert assemble("bogie_coach").bodies == assemble("coach003").bodies
    assert rec[0].filename == __file__  # the warning points at the user's call, not into raildyn


def test_bogie_coach_topology_and_static_loads(coach):
    assert coach.bodies == ["carbody", "bogie1", "bogie2", "wheelset1", "wheelset2", "wheelset3", "wheelset4"]
    assert [c.a.z for c in coach.description.values.connections if c.name.endswith("secondary")] == [0.86] * 4
    v = coach.description.values
    weight = (sum(b.mass for b in v.bodies) + sum(w.mass for w in v.wheelsets)) * G0
    np.testing.assert_allclose(coach.Q0, weight / 8, rtol=1e-9)  # symmetric coach: lever rule by hand


def test_bogie_coach_curve_balance_speed_wheel_forces_and_chord_offset(coach):
    """Full curve R = 600 m, 100 mm cant, at the balance speed: the wheel forces normal to the canted track
    add up to m (g cos(phi) + V^2/R sin(phi)) (closed form, 0.5 %); the lateral forces nearly cancel (a
    tenth of the weight); the carbody sits as a chord of the bogie pivots, 2 a^2/(2R)... i.e. a^2/(2R) = 75 mm
    inside relative to the mean of the bogies (a = 9.5 m), within 1 mm once the secondary deflections and roll
    are added."""
    R, cant = 600.0, 0.10
    V = float(speed_for_ncla(0.0, R, cant))
    lay = TrackLayout.curve_entry(R, cant, tangent=20.0, transition=60.0, curve=1500.0)
    res = simulate(coach, lay, V, 12.0, dt_out=0.05)
    assert res.status == "ok"
    ds = res.dataset.isel(time=slice(-20, None)).mean("time")
    v = coach.description.values
    m = sum(b.mass for b in v.bodies) + sum(w.mass for w in v.wheelsets)
    phi = math.asin(cant / 1.5)
    assert float(ds["Q"].sum()) == pytest.approx(m * (G0 * math.cos(phi) + V**2 / R * math.sin(phi)), rel=5e-3)
    assert abs(float(ds["Y"].values[0::2].sum() - ds["Y"].values[1::2].sum())) < 0.1 * m * G0
    y = ds["y"]
    a = 9.5
    ybog = 0.5 * (float(y.sel(body="bogie1")) + float(y.sel(body="bogie2")))
    sec = [n for n in ds["element"].values if n.endswith("secondary.y")]
    dsec = float(ds["deflection"].sel(element=sec).mean())
    z_sec, z_car, z_bog = 0.86, v.bodies[0].cog[2], v.bodies[1].cog[2]  # secondary springs, centres of mass [m]
    hand = a**2 / (2 * R) + ybog + dsec + float(ds["phi_x"].sel(body="carbody")) * (z_sec - z_car) \
        - 0.5 * (float(ds["phi_x"].sel(body="bogie1")) + float(ds["phi_x"].sel(body="bogie2"))) * (z_sec - z_bog)
    assert float(y.sel(body="carbody")) == pytest.approx(hand, abs=1e-3)
    assert a**2 / (2 * R) == pytest.approx(75.2e-3, abs=0.1e-3)


def test_bogie_coach_mirror_symmetry_of_left_and_right_curves(coach):
    """A right-hand curve gives the mirror image of the left-hand one (y, roll, yaw change sign, z does not),
    to 20 um in offsets of about 37 mm: the contact tables of the two wheels are mirror images only to within
    their interpolation (7.7 um left at rtol 1e-7), and the step-size control sees the two runs' round-off
    differently (at the default rtol 1e-5: 32 um since the element moments turn their arms with the bodies),
    so the two runs use rtol 1e-7."""
    V = 25.0
    left = simulate(coach, TrackLayout.curve_entry(800.0, 0.08, tangent=20.0, transition=50.0, curve=600.0), V, 6.0,
                    dt_out=0.05, outputs=("bodies",), rtol=1e-7)
    right = simulate(coach, TrackLayout.curve_entry(-800.0, -0.08, tangent=20.0, transition=50.0, curve=600.0), V,
                     6.0, dt_out=0.05, outputs=("bodies",), rtol=1e-7)
    for dof, sign in (("y", -1), ("z", 1), ("phi_x", -1), ("psi", -1)):
        np.testing.assert_allclose(right.dataset[dof].values, sign * left.dataset[dof].values, atol=2e-5,
                                   err_msg=dof)


def test_bogie_coach_linearisation_and_critical_speed(coach):
    """(1) the LinearSystem's eigenvalues equal those of the finite-difference Jacobian of the rhs (1 %);
    (2) below the linear critical speed a small lateral perturbation decays in the nonlinear simulation, above
    it it grows."""
    import scipy.linalg

    from raildyn.analysis import critical_speed

    V = 40.0
    sys = coach.linear_system(V)
    n = sys.n
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-np.linalg.solve(sys.M, sys.K), -np.linalg.solve(sys.M, sys.C)]])
    lam_ls = np.linalg.eigvals(A)
    lam_j = np.linalg.eigvals(coach.jacobian(V)[0])
    big = lam_j[np.abs(lam_j) > 1e-3]
    for lam in big:
        assert np.min(np.abs(lam_ls - lam)) < 0.01 * abs(lam)
    del scipy
    cs = critical_speed(coach, (10.0, 120.0))
    assert cs.status == "ok"
    vc = cs.speed
    x0 = coach.initial_state()
    for name in ("wheelset1.y", "wheelset3.y"):
        x0[coach.state_index(name)] = 1e-4
    amps = {}
    for f in (0.85, 1.15):
        r = simulate(coach, TrackLayout().tangent(vc * 12.0 + 200.0), f * vc, 10.0, x0=x0, dt_out=0.01,
                     outputs=("bodies",))
        amps[f] = (r.amplitude("wheelset1", window=(0.0, 2.0)), r.amplitude("wheelset1", window=(8.0, 10.0)))
    assert amps[0.85][1] < 0.5 * amps[0.85][0]
    assert amps[1.15][1] > amps[1.15][0]


# ------------------------------------------------------------------------------------------- numba cache
def test_numba_cache_directory_keyed_on_sources(tmp_path):
    """A change in any raildyn source selects another cache directory (no stale cross-module kernels)."""
    from raildyn import jit

    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "a.py").write_text("x = 1\n")
    (pkg / "sub" / "b.py").write_text("y = 2\n")
    k1 = jit.source_key(pkg)
    assert jit.source_key(pkg) == k1
    (pkg / "sub" / "b.py").write_text("y = 3\n")
    assert jit.source_key(pkg) != k1
    import numba

    # the directory in use is the one keyed at import (sources may be edited while the process runs)
    assert numba.config.CACHE_DIR == str(jit.CACHE_DIR)
    assert jit.CACHE_DIR.name.startswith("raildyn-") and len(jit.CACHE_DIR.name) == len("raildyn-") + 16


# ------------------------------------------------------------------------------- every parameter is used
#: parameters of the hbbills311 set that the model does not read, and why
INFORMATIONAL = {
    "track.": "the case's track layout (scenario, not vehicle)",
    "study.": "one map point of the case (scenario)",
    "contact.creep_law": "a name (checked: FreightWagon(creep_law=...) tests)",
    "contact.wheel_profile": "a name", "contact.rail_profile": "a name",
    "contact.fastsim_grid": "read by the FASTSIM law only (creep_law = 'fastsim')",
    "buffers.": "train only (checked with n_wagons = 3)", "draw_gear.": "train only (checked with n_wagons = 3)",
}


def _fingerprint(m):
    x = m.initial_state()
    ws, cb = [b for b in m.bodies if b.endswith("wheelset1")][0], m.bodies[0]
    x[m.state_index(f"{ws}.y")] = 1e-3
    x[m.state_index(f"{cb}.psi:vel")] = 1e-3
    for name in m.state_names:
        if name.endswith("buffers.xi_left"):
            x[m.state_index(name)] = 2e-3
    dx, d, _ = m.evaluate(x, 15.0)
    return [m.B, m.EP, m.WC, m.GL, m.G[np.isfinite(m.G)], x, dx, d]


@pytest.mark.slow
def test_every_hbbills311_parameter_changes_the_model():
    """issue 10: each value of the bundled set, perturbed by 7 %, changes the tables, the initial state, the
    right-hand side or its diagnostics (single wagon; buffers and draw gear in the train), or is listed in
    INFORMATIONAL with the reason."""
    from raildyn.models import FreightWagon

    p = params.load("hbbills311")
    base1 = _fingerprint(FreightWagon(p))
    base3 = _fingerprint(FreightWagon(p, n_wagons=3))
    unused = []
    for key in sorted(p.provenance):
        val = p.get(key)
        train = key.startswith(("buffers.", "draw_gear.")) or key == "carbody.half_length"  # wagon spacing
        skip = key in INFORMATIONAL or any(key.startswith(k) for k in INFORMATIONAL if k.endswith("."))
        if not isinstance(val, float) or (skip and not train):
            continue
        new = val * 1.07 if val != 0 else 1e-3
        try:
            q = p.with_values({key: new})
        except ParameterError:
            q = p.with_values({key: val * 0.93 if val != 0 else 1e-3})
        fp = _fingerprint(FreightWagon(q, n_wagons=3 if train else 1))
        base = base3 if train else base1
        if all(a.shape == b.shape and np.array_equal(a, b) for a, b in zip(fp, base)):
            unused.append(key)
    assert unused == []


def test_docs_vehicles_example_runs_from_any_directory(tmp_path, monkeypatch):
    """The python snippets of docs/vehicles.md run as written (bundled names only), from another directory."""
    import re

    text = (HERE.parent / "docs" / "vehicles.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert blocks
    monkeypatch.chdir(tmp_path)
    for code in blocks:
        exec(compile(code, "docs/vehicles.md", "exec"), {})


def test_scenario_apart_from_vehicle_and_its_errors(coach):
    """A scenario file runs its vehicle (same answer as the direct calls), and a speed programme that is
    neither constant nor a ramp is refused naming the key."""
    from raildyn.assembly import run_scenario

    sc = params.load("bogie_coach_curve").with_values({"duration": "1 s"})
    res = run_scenario(sc)
    lay = TrackLayout.from_dict({"segments": [{"tangent": 50.0}, {"transition": 60.0, "radius": 600.0, "cant": 0.1},
                                              {"curve": 500.0, "radius": 600.0, "cant": 0.1}]})
    ref = simulate(coach, lay, 30.0, 1.0)
    np.testing.assert_allclose(res.dataset["y"].values, ref.dataset["y"].values, atol=1e-12)
    with pytest.raises(ParameterError, match=r"(?s)speed.*either 'constant' or both 'ramp_from' and 'ramp_to'"):
        params.load("bogie_coach_curve").with_values({"speed.ramp_from": "10 m/s"})
