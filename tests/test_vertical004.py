"""Seed 004: rigid plate on springs, two-axle vehicle, 9-DOF bogie vehicle (vertical dynamics with asymmetry).

Validation references are closed forms cited in each test (seed 004 = "Vertical vibration of vehicles with
asymmetry", Acta Mechanica et Automatica 2025; equation numbers as in the seed's text).
"""

from __future__ import annotations

import json
import tomllib

import numpy as np
import pytest

from raildyn import params
from raildyn.analysis import frequency_response, modes, time_response
from raildyn.contact import hertz_coefficient, hertz_compression, hertz_linear_stiffness
from raildyn.inertia import RigidBody
from raildyn.models.bogie_vertical import BogieVehicleVertical
from raildyn.models.plate import RigidPlate, Support
from raildyn.models.two_axle import TwoAxleVehicle
from raildyn.models.vertical import VerticalAssembly
from raildyn.track.signals import Step
from raildyn.units import G0

LX, LY, K = 0.4, 0.25, 15e3


def corners(k=K, c=0.0, lx=LX, ly=LY):
    # A front left, B rear left, C rear right, D front right (quadrants 1-4, seed 004 Figs. 1, 6)
    return [Support(lx, ly, k, c, "A"), Support(-lx, ly, k, c, "B"), Support(-lx, -ly, k, c, "C"),
            Support(lx, -ly, k, c, "D")]


def sym_plate(c=0.0):
    return RigidPlate(RigidBody.box(75.36, (1.0, 0.6, 0.016)), corners(c=c))


def energy(sys, r):
    """Mechanical energy 1/2 v'Mv + 1/2 q'Kq of the dynamic motion (no inputs)."""
    return 0.5 * np.einsum("ti,ij,tj->t", r.v, sys.M, r.v) + 0.5 * np.einsum("ti,ij,tj->t", r.q, sys.K, r.q)


# ------------------------------------------------------------------------------------------------- plate
def test_symmetric_plate_decouples_and_matches_closed_form():
    """Seed 004, eq. 7: with D_xy = 0 and symmetric springs M and K are diagonal and the three motions are
    independent, f = sqrt(4k/m), sqrt(k sum y^2 / Jx), sqrt(k sum x^2 / Jy) / 2 pi. Tolerance 1e-10."""
    pl = sym_plate()
    s = pl.linear_system()
    assert np.allclose(s.M, np.diag(np.diag(s.M)), atol=0)
    assert np.allclose(s.K, np.diag(np.diag(s.K)), atol=1e-9 * s.K.max())
    m, J = pl.body.mass, pl.body.inertia
    ref = sorted([np.sqrt(4 * K / m), np.sqrt(4 * K * LY**2 / J[0, 0]), np.sqrt(4 * K * LX**2 / J[1, 1])])
    f = modes(s).frequencies
    assert np.all(np.diff(f) >= 0)
    np.testing.assert_allclose(f, np.array(ref) / (2 * np.pi), rtol=1e-10)


def test_eccentric_plate_couples_through_k_and_m():
    """Offset centre of mass -> K couples w with phi_x and phi_y (K_w,phix = -sum k y_i); D_xy -> M_phix,phiy
    = -D_xy (seed 004, eq. 8, s23 = -Dyx/Jx)."""
    J = np.array([[3.0, -0.5, 0], [-0.5, 7.0, 0], [0, 0, 10.0]])
    body = RigidBody(95.0, (0.04, 0.03, 0.0), J)
    s = RigidPlate(body, corners()).linear_system()
    y = np.array([LY, LY, -LY, -LY]) - 0.03
    x = np.array([LX, -LX, -LX, LX]) - 0.04
    assert s.K[0, 1] == pytest.approx(K * y.sum(), rel=1e-12) and abs(s.K[0, 1]) > 0
    assert s.K[0, 2] == pytest.approx(-K * x.sum(), rel=1e-12) and abs(s.K[0, 2]) > 0
    assert s.M[1, 2] == pytest.approx(-0.5)
    assert s.is_symmetric()


def test_lever_rule_statics():
    """Three supports: statically determinate, the lever rule gives each force; four equal springs at
    (+/-Lx, +/-Ly) under a rigid plate: R_i = W/4 (1 + e_x x_i / Lx^2 + e_y y_i / Ly^2) (seed 000's
    static-deflection formula as the lever rule)."""
    W = 100.0 * G0
    body = RigidBody.point(100.0, (0.1, 0.05, 0.0))
    tri = [Support(0.5, 0.0, 1e4, name="A"), Support(-0.5, 0.4, 2e4, name="B"), Support(-0.5, -0.4, 3e4, name="C")]
    s = RigidPlate(RigidBody(100.0, (0.1, 0.05, 0.0), np.eye(3)), tri).linear_system()
    R = s.static_outputs(["force.A", "force.B", "force.C"])
    # moments about the line x = -0.5: R_A * 1.0 = W * 0.6; about x: 0.4 (R_B - R_C) = W * 0.05
    RA = W * 0.6
    RB = 0.5 * ((W - RA) + W * 0.05 / 0.4)
    np.testing.assert_allclose([R["force.A"], R["force.B"], R["force.C"]], [RA, RB, W - RA - RB], rtol=1e-12)
    s4 = RigidPlate(RigidBody(body.mass, body.cog, np.eye(3)), corners()).linear_system()
    R4 = s4.static_outputs([f"force.{n}" for n in "ABCD"])
    for sup in corners():
        ref = W / 4 * (1 + 0.1 * sup.x / LX**2 + 0.05 * sup.y / LY**2)
        assert R4[f"force.{sup.name}"] == pytest.approx(ref, rel=1e-12)


def test_single_spring_drop_symmetric_plate_closed_form_and_mirror():
    """Seed 004, eq. 7 and Fig. 4: a drop h at spring A of the symmetric undamped plate gives
    w_1(t) = -h/4 sum_k (1 - cos w_k t) over bounce, roll and pitch; the responses mirror by symmetry
    (w_1 for A = w_2 for B = w_3 for C = w_4 for D; w_1 for B = w_4 for C) and the four single drops add up to
    the drop of all four (w1A-D = -h (1 - cos w_z t)). Tolerance 1e-9 relative."""
    pl = sym_plate()
    s = pl.linear_system()
    h = 0.01
    t = np.linspace(0, 1.0, 2001)
    r = {n: time_response(s, {f"support.{n}": Step(-h)}, t, outputs=[f"point.{i}" for i in "1234"])
         for n in "ABCD"}
    r["all"] = time_response(s, {"all": Step(-h)}, t, outputs=["point.1"])
    w = 2 * np.pi * modes(s).frequencies
    ref = -h / 4 * sum(1 - np.cos(wk * t) for wk in w)
    tol = 1e-9 * h
    np.testing.assert_allclose(r["A"].output("point.1"), ref, atol=tol)
    for n, p in zip("BCD", "234"):
        np.testing.assert_allclose(r[n].output(f"point.{p}"), ref, atol=tol)
    np.testing.assert_allclose(r["B"].output("point.1"), r["C"].output("point.4"), atol=tol)
    total = sum(r[n].output("point.1") for n in "ABCD")
    np.testing.assert_allclose(total, r["all"].output("point.1"), atol=tol)
    wz = np.sqrt(4 * K / pl.body.mass)
    np.testing.assert_allclose(r["all"].output("point.1"), -h * (1 - np.cos(wz * t)), atol=tol)


def test_modal_exact_ivp_agree_asymmetric_damped_plate():
    """The seed's sum of convolution integrals (modal), the matrix exponential and solve_ivp give the same
    step response (1e-6 relative, seed 004 eq. 6 vs numerical integration)."""
    p = params.load("plate004")
    s = RigidPlate.from_params(p).linear_system()
    t = np.linspace(0, 1.0, 1001)
    exc = {"support.A": Step(-0.018, 0.05)}
    ys = {m: time_response(s, exc, t, method=m).y for m in ("modal", "exact", "ivp")}
    scale = np.abs(ys["ivp"]).max()
    assert np.abs(ys["modal"] - ys["ivp"]).max() / scale < 1e-6
    assert np.abs(ys["exact"] - ys["ivp"]).max() / scale < 1e-6


def test_undamped_free_vibration_conserves_energy():
    """Without damping the energy 1/2 v'Mv + 1/2 q'Kq of a free vibration stays constant (1e-9 relative),
    for the asymmetric plate and the undamped two-axle vehicle."""
    p = RigidPlate.from_params(params.load("plate004")).linear_system()
    v = TwoAxleVehicle.from_params(params.load("twoaxle004")).linear_system()
    for s, dt in ((p, 1e-3), (v, 1e-4)):
        s0 = s.with_damping(np.zeros_like(s.C))
        q0 = np.linspace(0.001, 0.002, s0.n)
        r = time_response(s0, {}, np.arange(0, 0.5, dt), x0=q0)
        E = energy(s0, r)
        assert np.ptp(E) / E[0] < 1e-9


def test_plate_from_params_counterweights():
    """plate004: the counterweights move the centre of mass (mass-weighted mean) and create D_xy."""
    p = params.load("plate004")
    pl = RigidPlate.from_params(p)
    assert pl.body.mass == pytest.approx(75.36 + 20.0)
    assert pl.body.cog[0] == pytest.approx((10 * 0.30 + 10 * 0.05) / 95.36)
    assert pl.body.cog[1] == pytest.approx((10 * 0.18 + 10 * 0.22) / 95.36)
    assert pl.body.products["Dxy"] != 0.0
    assert [s.name for s in pl.supports] == ["A", "B", "C", "D"]


# ------------------------------------------------------------------------------------------------- loss of contact
def test_loss_of_contact_instant_one_dof_closed_form():
    """1 DOF on a spring, base stepped up by h > static deflection d: x(t) = h (1 - cos w t); the spring force
    R_s + k (h - x) reaches zero when x - h reaches d, i.e. t* = arccos(-d/h) / w (hand computation)."""
    m, k, h = 50.0, 2e4, 0.05
    a = VerticalAssembly()
    a.add_body("mass", RigidBody.point(m, (0, 0, 0)), dofs=("z",))
    a.add_spring("S", k, 0.0, upper=("mass", (0.0, 0.0)), input="base")
    s = a.build()
    d = m * G0 / k
    w = np.sqrt(k / m)
    t = np.linspace(0, 0.5, 50001)
    r = time_response(s, {"base": Step(h)}, t, outputs=["force.S"])
    np.testing.assert_allclose(r.output("force.S") + m * G0, m * G0 + k * h * np.cos(w * t), atol=1e-6 * k * h)
    assert r.loss_of_contact(["force.S"])["force.S"] == pytest.approx(np.arccos(-d / h) / w, abs=1e-6)
    small = time_response(s, {"base": Step(0.5 * d)}, t, outputs=["force.S"])
    assert small.loss_of_contact(["force.S"])["force.S"] is None


def test_loss_of_contact_symmetric_plate_all_springs_step_up():
    """Symmetric plate, all four bases stepped up by h: every support force is R_s + k h cos(w_z t); the
    contact is lost at arccos(-d/h)/w_z with d = m g / 4k (seed 004, eq. 8)."""
    pl = sym_plate()
    s = pl.linear_system()
    d = pl.body.mass * G0 / (4 * K)
    h = 2 * d
    wz = np.sqrt(4 * K / pl.body.mass)
    r = time_response(s, {"all": Step(h)}, np.linspace(0, 0.5, 20001))
    loss = r.loss_of_contact()
    for n in "ABCD":
        assert loss[f"force.{n}"] == pytest.approx(np.arccos(-0.5) / wz, abs=1e-5)


# ------------------------------------------------------------------------------------------------- two-axle
def quarter_pset(payload=False):
    p = params.load("twoaxle004")
    ch = {"carbody.added_masses.0.x": 0.0, "carbody.added_masses.0.y": 0.0, "carbody.added_masses.0.z": 0.0,
          "suspension.3.k": "1.0 MN/m", "suspension.3.c": "15 kN*s/m", "contact.stiffness": "1.5e9 N/m"}
    if not payload:
        ch["carbody.added_masses.0.mass"] = "1e-6 kg"
    return p.with_values(ch)


def test_two_axle_reduces_to_quarter_vehicle():
    """Symmetric two-axle vehicle, all wheels in phase (no delay): the bounce modes and the transmissibility
    carbody.z / track.vertical are those of the 2-DOF quarter vehicle m_s = M/4, m_u = m_ws/2 on k_s, c_s and
    the contact k_t: m_s m_u w^4 - (m_s (k_s + k_t) + m_u k_s) w^2 + k_s k_t = 0 and
    H = k_t (k_s + i w c) / [(k_s + i w c - m_s w^2)(k_s + k_t + i w c - m_u w^2) - (k_s + i w c)^2]
    (standard quarter-car closed form, e.g. Wickens / seed 001). Tolerance 1e-8 relative."""
    veh = TwoAxleVehicle.from_params(quarter_pset())
    s = veh.linear_system()
    ms, mu, ks, cs, kt = veh.carbody.mass / 4, 1490.0 / 2, 1.0e6, 15e3, 1.5e9
    und = s.with_damping(np.zeros_like(s.C))
    disc = (ms * (ks + kt) + mu * ks) ** 2 - 4 * ms * mu * ks * kt
    w2 = ((ms * (ks + kt) + mu * ks) + np.array([-1, 1]) * np.sqrt(disc)) / (2 * ms * mu)
    f = modes(und).frequencies
    for fr in np.sqrt(w2) / (2 * np.pi):
        assert np.min(np.abs(f - fr) / fr) < 1e-8
    freqs = np.linspace(0.2, 30, 200)
    H = frequency_response(s, freqs, inputs="track.vertical", outputs="carbody.z")["carbody.z", "track.vertical"]
    w = 2 * np.pi * freqs
    z = ks + 1j * w * cs
    ref = kt * z / ((z - ms * w**2) * (z + kt - mu * w**2) - z**2)
    np.testing.assert_allclose(H, ref, rtol=1e-8)


def test_two_axle_symmetric_zero_coupling_and_statics():
    """Symmetric vehicle (payload at the centre, equal corners): no K/M coupling between carbody w, phi_x,
    phi_y; equal wheel loads (M + 2 m_ws) g / 4; cross level excites no carbody bounce."""
    veh = TwoAxleVehicle.from_params(quarter_pset(payload=True))
    s = veh.linear_system(speed=20.0)
    i = [s.dof_index(f"carbody.{d}") for d in ("z", "phi_x", "phi_y")]
    blk = s.K[np.ix_(i, i)]
    assert np.allclose(blk - np.diag(np.diag(blk)), 0, atol=1e-9 * blk.max())
    W = (veh.carbody.mass + 2 * 1490.0) * G0
    for v in s.static_outputs(veh.wheel_forces).values():
        assert v == pytest.approx(W / 4, rel=1e-10)
    H = frequency_response(s, [0.5, 1.8, 3.0], inputs="track.crosslevel", outputs="carbody.z").H
    assert np.abs(H).max() < 1e-12


def test_two_axle_asymmetric_statics_and_excitations():
    """The loaded wagon: wheel loads sum to the weight; the light corner is 2R (payload front left, soft 2R);
    inputs at x = +/-a with delays 2a/V; cross level weights +/-b; Hertz stiffness at each wheel's load."""
    p = params.load("twoaxle004")
    veh = TwoAxleVehicle.from_params(p)
    s = veh.linear_system(speed=20.0)
    N = s.static_outputs(veh.wheel_forces)
    assert sum(N.values()) == pytest.approx((27176.0 + 2 * 1490.0) * G0, rel=1e-10)
    assert min(N, key=N.get) == "force.wheel.2R"
    np.testing.assert_allclose(s.delays(), [0, 0, 10.0 / 20.0, 10.0 / 20.0])
    np.testing.assert_allclose(s.excitations["track.crosslevel"], [0.75, -0.75, 0.75, -0.75])
    G = hertz_coefficient(0.46)
    for w, n in N.items():
        assert veh.contact_stiffness[w] == pytest.approx(hertz_linear_stiffness(n, G), rel=1e-8)
    K = s.K
    i, j = s.dof_index("carbody.z"), s.dof_index("carbody.phi_x")
    assert abs(K[i, j]) > 0 and abs(s.M[j, s.dof_index("carbody.phi_y")]) > 0


def test_hertz_linearisation():
    """k_H = dN/d delta of delta = G N^(2/3) (Zhai 2020, sec. 2.4.1): compare with a central difference
    (1e-6); G(0.46 m) = 3.86e-8 * 0.46^-0.115."""
    G = hertz_coefficient(0.46)
    assert G == pytest.approx(3.86e-8 * 0.46**-0.115)
    N0, dN = 7e4, 1.0
    dd = hertz_compression(N0 + dN, G) - hertz_compression(N0 - dN, G)
    assert hertz_linear_stiffness(N0, G) == pytest.approx(2 * dN / dd, rel=1e-6)
    with pytest.raises(ValueError, match="wheel_radius must be > 0 m"):
        hertz_coefficient(-0.1)
    with pytest.raises(ValueError, match="static wheel load must be > 0 N"):
        hertz_linear_stiffness(0.0, G)
    with pytest.raises(ValueError, match="load must be >= 0 N"):
        hertz_compression(-1.0, G)


def test_two_axle_errors():
    body = RigidBody(20000.0, (0, 0, 0), np.diag([3e4, 4e5, 4e5]))
    susp = {c: (1e6, 1e4) for c in ("1L", "1R", "2L")}
    with pytest.raises(ValueError, match=r"corners 1L, 1R, 2L, 2R; missing: \['2R'\]"):
        TwoAxleVehicle(body, wheelset_mass=1490, wheelset_Jx=988, wheelbase=10, spring_spacing=2,
                       suspension=susp, contact_stiffness=1.5e9)
    susp["2R"] = (1e6, 1e4)
    with pytest.raises(ValueError, match="give contact_stiffness"):
        TwoAxleVehicle(body, wheelset_mass=1490, wheelset_Jx=988, wheelbase=10, spring_spacing=2, suspension=susp)
    p = params.load("twoaxle004").with_values({"carbody.added_masses.0.x": "20 m", "carbody.added_masses.0.mass":
                                               "60 t"})
    with pytest.raises(ValueError, match="carry no static load: the vehicle tips over"):
        TwoAxleVehicle.from_params(p)


# ------------------------------------------------------------------------------------------------- bogie vehicle
def test_bogie_vehicle_nine_dof_statics_and_symmetry():
    """9 DOF; wheel loads (primary forces) sum to the sprung weight; a symmetric vehicle has no carbody
    coupling and cross level does not excite bounce; the asymmetric one couples (D_xy, e_x, e_y)."""
    p = params.load("bogie004")
    veh = BogieVehicleVertical.from_params(p, unsprung=False)
    s = veh.linear_system(speed=30.0)
    assert s.n == 9 and s.m == 8
    N = s.static_outputs(veh.wheel_forces)
    assert sum(N.values()) == pytest.approx((38000.0 + 2 * 3200.0) * G0, rel=1e-10)
    assert abs(s.M[1, 2]) > 0
    np.testing.assert_allclose(sorted(set(np.round(s.delays() * 30.0, 9))), [0.0, 2.56, 19.0, 21.56])
    from raildyn.cases._vertical004 import symmetric_changes

    sym = BogieVehicleVertical.from_params(p.with_values(symmetric_changes(p, ("primary", "secondary"))),
                                           unsprung=False).linear_system(30.0)
    assert np.allclose(sym.M, np.diag(np.diag(sym.M)))
    H = frequency_response(sym, [0.5, 1.1, 7.0], inputs="track.crosslevel",
                           outputs=["carbody.z", "bogie1.z"]).H
    assert np.abs(H).max() < 1e-12
    full = BogieVehicleVertical.from_params(p)
    sf = full.linear_system()
    assert sf.n == 17 and len(full.wheel_forces) == 8
    Nf = sf.static_outputs(full.wheel_forces)
    assert sum(Nf.values()) == pytest.approx((38000.0 + 2 * 3200.0 + 4 * 1500.0) * G0, rel=1e-10)


def test_bogie_modal_vs_ivp_step():
    """A 10 mm step on the right rail at 32 m/s (wheelbase delays): modal, exact and ivp agree to 1e-6.

    The modal / exact solutions take the input linear between samples, so the delayed steps must fall on
    samples: dt = 1/3200 s is 10 mm of track, and every wheel position is a multiple of 10 mm."""
    V = 32.0
    s = BogieVehicleVertical.from_params(params.load("bogie004"), unsprung=False).linear_system(V)
    t = np.arange(4801) / 3200.0
    ys = {m: time_response(s, {"rail.right": Step(0.01, 0.02)}, t, method=m, speed=V,
                           outputs=["point.body.2R", "point.body.1L"]).y for m in ("modal", "exact", "ivp")}
    scale = np.abs(ys["ivp"]).max()
    assert np.abs(ys["modal"] - ys["ivp"]).max() / scale < 1e-6
    assert np.abs(ys["exact"] - ys["ivp"]).max() / scale < 1e-6


def test_bogie_errors():
    body = RigidBody(3e4, (0, 0, 0), np.diag([5e4, 2e6, 2e6]))
    prim = [dict(name=f"p{i}", bogie=1, x=x, y=y, k=1e6) for i, (x, y) in enumerate([(1, 1), (1, -1), (-1, 1)])]
    sec = [dict(name="s1", bogie=1, x=0, y=1, k=6e5), dict(name="s2", bogie=1, x=0, y=-1, k=6e5)]
    with pytest.raises(ValueError, match="bogie 2 needs at least 3 primary springs"):
        BogieVehicleVertical(body, bogie_mass=3200, bogie_Jx=1800, bogie_Jy=2800, bogie_distance=19,
                             primary=prim, secondary=sec)
    p = params.load("bogie004")
    bad = dict(p.to_dict())
    del bad["contact"]
    with pytest.raises(params.ParameterError, match="give both wheelset and contact"):
        params.loads(__import__("tomli_w").dumps(bad))


# ------------------------------------------------------------------------------------------------- parameter files
def _plate_raw():
    return tomllib.loads(params.load("plate004").to_toml())


def test_bundled_sets_have_provenance_and_round_trip():
    for name in ("plate004", "twoaxle004", "bogie004"):
        p = params.load(name)
        assert p.missing_provenance() == []
        assert params.loads(p.to_toml()) == p


def test_bad_plate_file_reports_every_problem(tmp_path):
    """Missing, unknown (with the nearest name), invalid and unit-mismatched keys reported together."""
    import tomli_w

    raw = _plate_raw()
    del raw["drop_height"]
    raw["body"]["mas"] = raw["body"].pop("mass")
    raw["supports"][0]["k"] = "-15 kN/m"
    raw["supports"][1]["c"] = "20 kg"
    f = tmp_path / "bad_plate.toml"
    f.write_text(tomli_w.dumps(raw))
    with pytest.raises(params.ParameterError) as ei:
        params.load(f)
    msg = str(ei.value)
    assert str(f) in msg
    assert "missing key 'drop_height'" in msg
    assert "missing key 'body.mass'" in msg
    assert "unknown key 'body.mas'; did you mean 'body.mass'?" in msg
    assert "key 'supports.0.k': given '-15 kN/m'" in msg and "greater than 0" in msg
    assert "key 'supports.1.c': given '20 kg'" in msg and "[mass]" in msg and "N*s/m" in msg
    assert len(ei.value.problems) == 5


@pytest.mark.parametrize("change, message", [
    (lambda r: r["body"].update(roll_inertia="3 kg*m**2"),
     "give either size (a uniform box) or roll_inertia and pitch_inertia (Jx, Jy), not both"),
    (lambda r: r["body"].update(Jx="3 kg*m**2"),  # the deprecated key, same rule
     "give either size (a uniform box) or roll_inertia and pitch_inertia (Jx, Jy), not both"),
    (lambda r: r["body"].pop("size"), "give the moments of inertia roll_inertia and pitch_inertia (Jx, Jy), or size"),
    (lambda r: r["supports"][1].update(name="A"), "support names must be unique, repeated: A"),
    (lambda r: r.update(supports=r["supports"][:2]), "List should have at least 3 items"),
    (lambda r: r["body"]["added_masses"][0].update(size=["1 m"]), "size needs 3 edges"),
])
def test_plate_schema_rules(change, message):
    raw = _plate_raw()
    change(raw)
    with pytest.raises(params.ParameterError, match=None) as ei:
        params.loads(__import__("tomli_w").dumps(raw), source="plate.toml")
    assert message in str(ei.value) and "plate.toml" in str(ei.value)


def test_two_axle_schema_rules():
    import tomli_w

    raw = tomllib.loads(params.load("twoaxle004").to_toml())
    raw["suspension"][3]["name"] = "3R"
    with pytest.raises(params.ParameterError) as ei:
        params.loads(tomli_w.dumps(raw), source="wagon.toml")
    assert "suspension corners must be exactly 1L, 1R, 2L, 2R, got 1L, 1R, 2L, 3R" in str(ei.value)
    raw["suspension"][3]["name"] = "2R"
    raw["excitation"]["track_quality"] = "medium"
    raw["excitation"]["speeds"] = []
    with pytest.raises(params.ParameterError) as ei:
        params.loads(tomli_w.dumps(raw), source="wagon.toml")
    msg = str(ei.value)
    assert "wagon.toml: 2 problems" in msg
    assert "key 'excitation.track_quality': given 'medium'" in msg and "low or high" in msg
    assert "key 'excitation.speeds': given []" in msg


# ------------------------------------------------------------------------------------------------- cases
@pytest.mark.parametrize("name", ["plate004", "twoaxle004", "bogie004"])
def test_case_runs_quick(name, tmp_path):
    from raildyn import cases

    res = cases.run(name, tmp_path / name, quick=True, figures=(name == "plate004"))
    assert res.status == "ok"
    summary = json.loads((tmp_path / name / "summary.json").read_text())
    for k, v in summary.items():
        if isinstance(v, float):
            assert "[" in k, f"summary key {k!r} has no unit"
    assert summary["max_rel_diff_modal_vs_exact [-]"] < 1e-9
    if name == "plate004":
        assert summary["drop_A_loss_of_contact_support"] == "C"
        assert (tmp_path / name / "support_forces_loss_of_contact.png").is_file()
    if name == "twoaxle004":
        assert summary["unsprung_asymmetric_obstacle_right_rail_loss_of_contact_wheel"] == "wheel.2R"
        assert summary["unsprung_symmetric_obstacle_right_rail_loss_of_contact_wheel"] == "none"
        # wedge drops of 10 mm: far above the 0.03-0.06 mm contact deflections, every dropped wheel leaves the
        # rail at the step; the lightest (2R) is named first
        assert summary["unsprung_asymmetric_drop_all_loss_of_contact_wheel"] == "wheel.2R"
        assert summary["unsprung_asymmetric_drop_all_loss_of_contact_time_after_drop [s]"] == 0.0
        assert summary["unsprung_asymmetric_drop_all_loss_of_contact_x [m]"] == -5.0
        assert summary["unsprung_symmetric_drop_1L_loss_of_contact_wheels_at_that_instant"] == "wheel.1L"
        assert summary["unsprung_asymmetric_drop_all_point_min [mm]"] < -10.0
    if name == "bogie004":
        # 20 mm drops at the primary spring bases stay below the 40-50 mm static deflections
        assert summary["9dof_asymmetric_drop_all_loss_of_contact_wheel"] == "none"
        assert summary["9dof_asymmetric_drop_all_critical_drop_height [mm]"] > 20.0
        assert summary["unsprung_asymmetric_drop_all_loss_of_contact_wheel"].startswith("wheel.")


# ------------------------------------------------------------------------------------------ wedge drops of vehicles
def _twoaxle(symmetric: bool):
    from raildyn.cases._vertical004 import symmetric_changes

    p = params.load("twoaxle004")
    if symmetric:
        p = p.with_values(symmetric_changes(p, ("suspension",)), source="derived: symmetric variant")
    return TwoAxleVehicle.from_params(p)


def test_twoaxle_symmetric_single_drops_superpose_and_mirror():
    """Seed 004, eq. 6: the response is a sum of convolution integrals over the inputs, so the four single-wheel
    drops must add up to the all-wheel drop (tolerance 1e-9 of the peak); the symmetric wagon (load centred, equal
    corners) is symmetric about the x-z plane, so the drop at 1L mirrors the drop at 1R (same tolerance). At the
    step the contact (c = 0) force jumps by -k_H h exactly, since the wheelset cannot move in zero time."""
    from raildyn.cases._vertical004 import DROP_T0, wedge_drops

    veh = _twoaxle(True)
    h = 0.01
    t = np.arange(0.0, 0.6, 5e-4)
    right = (5.0, -0.75)
    d = wedge_drops(veh, h, t)
    dm = wedge_drops(veh, h, t, point_xy=right)
    assert d["_point_xy"] == (5.0, 0.75)
    singles = ["1L", "1R", "2L", "2R"]
    assert [k for k in d if not k.startswith("_")] == ["all"] + singles
    peak = np.abs(d["all"]["resp"].q).max()
    assert np.abs(sum(d[s]["resp"].q for s in singles) - d["all"]["resp"].q).max() < 1e-9 * peak
    zp = np.abs(d["all"]["point"]).max()
    assert np.abs(sum(d[s]["point"] for s in singles) - d["all"]["point"]).max() < 1e-9 * zp
    ypk = np.abs(d["all"]["resp"].y).max()
    assert np.abs(sum(d[s]["resp"].y for s in singles) - d["all"]["resp"].y).max() < 1e-9 * ypk
    # mirror left / right: floor point above 1L under the 1L drop = above 1R under the 1R drop; forces swap
    for a, b in (("1L", "1R"), ("2L", "2R")):
        assert np.abs(d[a]["point"] - dm[b]["point"]).max() < 1e-9 * zp
        for wa, wb in (("1L", "1R"), ("2L", "2R")):
            ya, yb = d[a]["resp"].output(f"force.wheel.{wa}"), d[b]["resp"].output(f"force.wheel.{wb}")
            assert np.abs(ya - yb).max() < 1e-9 * ypk
        assert np.abs(d[a]["resp"].dof("carbody.phi_x") + d[b]["resp"].dof("carbody.phi_x")).max() < 1e-9 * peak
    # the jump at the step: -k_H h at the dropped wheel, nothing at the others
    k = int(np.searchsorted(t, DROP_T0 - 1e-9))  # the sample at the step: the input has jumped, w not yet
    kH = veh.contact_stiffness["force.wheel.1L"]
    assert d["1L"]["resp"].output("force.wheel.1L")[k] == pytest.approx(-kH * h, rel=1e-9)
    assert abs(d["1L"]["resp"].output("force.wheel.2R")[k]) < 1e-3 * kH * h
    # the symmetric wagon: every wheel equal, the all-wheel drop unloads them all at the step
    assert all(d["all"]["loss"][w] == pytest.approx(DROP_T0, abs=1e-12) for w in veh.wheel_forces)


def test_twoaxle_asymmetric_drop_loses_contact_at_lightest_wheel():
    """The linearised contact (no contact damping) under wheel i is compressed by R_s,i / k_H,i; a wedge drop h
    takes k_H,i h off the wheel force at the instant of the step (seed 004, eq. 8: R = R_s + k (u - w)), so a
    wheel loses contact at the drop exactly when h exceeds its static deflection, and with a drop between the
    lightest and the next-lightest deflection only the lightest wheel (2R of the loaded wagon) does, at t0."""
    from raildyn.cases._vertical004 import DROP_T0, wedge_drops

    veh = _twoaxle(False)
    s = veh.linear_system()
    static = s.static_outputs(veh.wheel_forces)
    defl = {w: static[w] / veh.contact_stiffness[w] for w in veh.wheel_forces}
    order = sorted(defl, key=defl.get)
    assert order[0] == min(static, key=static.get) == "force.wheel.2R"  # the lightest wheel
    t = np.arange(0.0, 0.4, 5e-4)
    h = 0.5 * (defl[order[0]] + defl[order[1]])
    d = wedge_drops(veh, h, t)
    for drop in ("all", "2R"):
        assert d[drop]["first"] == ("force.wheel.2R", pytest.approx(DROP_T0, abs=1e-12))
        assert [w for w, tl in d[drop]["loss"].items() if tl is not None] == ["force.wheel.2R"]
    # the carbody floor above 1L sinks after the all-wheel drop (static limit: -h, the whole wagon lowered)
    assert d["all"]["point"].min() < -0.5 * h
    # just below the static deflection nothing leaves the rail; a drop at 2R alone neither
    d = wedge_drops(veh, 0.98 * defl[order[0]], t)
    assert d["all"]["first"] == (None, None) and d["2R"]["first"] == (None, None)
    # well above every deflection: all wheels leave at the step; the lightest is reported first
    d = wedge_drops(veh, 0.01, t)
    assert d["all"]["first"][0] == "force.wheel.2R"
    assert all(tl == pytest.approx(DROP_T0, abs=1e-12) for tl in d["all"]["loss"].values())


def test_bogie_nine_dof_drop_at_primary_bases():
    """9-DOF vehicle without wheelsets (seed 004, Fig. 6): the drop acts on the primary spring bases. With the
    primary dampers removed the spring force jumps by -k_1 h at the step, so the spring with the smallest static
    deflection R_s / k_1 loses contact first, at t0, once h exceeds that deflection (lever-rule statics of the
    asymmetric carbody); below it, none (checked over 1 s)."""
    from raildyn.cases._vertical004 import DROP_T0, wedge_drops

    p = params.load("bogie004")
    p = p.with_values({f"primary.{i}.c": 0.0 for i in range(len(p.values.primary))}, source="user: test")
    veh = BogieVehicleVertical.from_params(p, unsprung=False)
    s = veh.linear_system()
    assert list(s.inputs) == [f"wheel.{sp.name}" for sp in p.values.primary]
    static = s.static_outputs(veh.wheel_forces)
    k1 = {f"force.primary.{sp.name}": sp.k for sp in p.values.primary}
    defl = {w: static[w] / k1[w] for w in veh.wheel_forces}
    order = sorted(defl, key=defl.get)
    t = np.arange(0.0, 1.0, 2e-3)
    d = wedge_drops(veh, 0.5 * (defl[order[0]] + defl[order[1]]), t)
    assert d["all"]["first"] == (order[0], pytest.approx(DROP_T0, abs=1e-12))
    name = order[0].split(".")[-1]
    assert d[name]["first"][0] == order[0]
    k = int(np.searchsorted(t, DROP_T0 - 1e-9))  # the sample at the step: the input has jumped, w not yet
    assert d[name]["resp"].output(order[0])[k] == pytest.approx(-k1[order[0]] * 0.5 * (defl[order[0]]
                                                                                        + defl[order[1]]), rel=1e-9)
    d = wedge_drops(veh, 0.02, t)
    assert all(d[n]["first"] == (None, None) for n in d if not n.startswith("_"))


def test_drop_errors():
    from raildyn.cases._vertical004 import drop_excitations

    with pytest.raises(ValueError, match=r"drop height must be > 0 m, got -0.01"):
        drop_excitations(_twoaxle(True).linear_system(), -0.01)
    import tomli_w

    raw = tomllib.loads(params.load("twoaxle004").to_toml())
    raw["excitation"]["drop_height"] = "-5 mm"
    with pytest.raises(params.ParameterError) as ei:
        params.loads(tomli_w.dumps(raw), source="wagon.toml")
    msg = str(ei.value)
    assert "wagon.toml" in msg and "excitation.drop_height" in msg and "-5 mm" in msg



def test_twoaxle_symmetric_all_wheel_drop_against_one_dof_closed_form():
    """All four wheels of the symmetric wagon dropped by h excite carbody bounce only; with the wheelsets far
    stiffer on their contacts (200 Hz) than the suspension (2 Hz), bounce is the 1-DOF base step through a spring
    and a viscous damper (seed 004 eq. 6 for one mode): ``w(t) = -h [1 - e^(-zeta w_n t) (cos w_d t -
    zeta w_n / w_d sin w_d t)]`` with w_n, zeta of the bounce mode. Peak of the floor point above 1L (no roll or
    pitch in this drop) within 0.1 % (found 3e-5), and no roll or pitch (their displacement at the corner,
    0.75 m and 5 m away, below 1e-9 of the peak)."""
    from raildyn.cases._vertical004 import DROP_T0, mode_labels, wedge_drops

    veh = _twoaxle(True)
    s = veh.linear_system()
    res = modes(s)
    i = mode_labels(s, res).index("carbody.z")
    wn, zeta = 2 * np.pi * res.frequencies[i], res.damping_ratios[i]
    wd = wn * np.sqrt(1 - zeta**2)
    h = 0.01
    t = np.arange(0.0, 1.0, 2.5e-4)
    d = wedge_drops(veh, h, t)["all"]
    tau = np.clip(t - DROP_T0, 0.0, None)
    w_ref = -h * (1 - np.exp(-zeta * wn * tau) * (np.cos(wd * tau) - zeta * wn / wd * np.sin(wd * tau)))
    assert d["point"].min() == pytest.approx(w_ref.min(), rel=1e-3)
    peak = np.abs(d["point"]).max()
    assert np.abs(d["resp"].dof("carbody.phi_x")).max() * 0.75 < 1e-9 * peak
    assert np.abs(d["resp"].dof("carbody.phi_y")).max() * 5.0 < 1e-9 * peak
