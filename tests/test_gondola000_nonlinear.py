"""The gondola of seed 000 as a multibody vehicle (issue 13): the friction-wedge law against closed forms, the
assembled vehicle's statics against a hand calculation, the harmonic track irregularity, the case."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from raildyn import params
from raildyn.elements.friction_wedge import (
    dissipated_per_cycle,
    hysteresis_jump,
    wedge_force,
    wedge_stick_rate,
)
from raildyn.units import G0

VEHICLE = "gondola000_wagon"


# ------------------------------------------------------------------ the wedge law (seed 000: friction ~ spring force)
def test_wedge_dissipates_4_mu_F0_A_per_cycle_closed_form():
    """d = A sin(w t), sliding throughout (w A >> v_eps): the friction mu |F0 - k d| dissipates 4 mu F0 A per
    cycle, the k d part cancelling over the two strokes (closed form; Den Hartog's dry-friction damper with a
    normal force proportional to the spring force)."""
    k, F0, mu, A, w = 2e6, 9e4, 0.1, 0.01, 2 * np.pi * 2.0  # k A = 20 kN < F0
    v_eps = 1e-5
    t = np.linspace(0.0, 2 * np.pi / w, 200001)
    d, v = A * np.sin(w * t), A * w * np.cos(w * t)
    F = np.array([wedge_force(di, vi, k, F0, mu, v_eps) for di, vi in zip(d[::10], v[::10])])
    fric = F - (F0 - k * d[::10])  # the friction part
    E = -np.trapezoid(fric * v[::10], t[::10])  # energy taken from the motion
    assert E == pytest.approx(dissipated_per_cycle(mu, F0, A), rel=2e-3)
    assert dissipated_per_cycle(mu, F0, A) == pytest.approx(4 * 0.1 * 9e4 * 0.01)


def test_wedge_force_jumps_by_2_mu_Fs_on_reversal():
    """Static hysteresis: at the same deflection the force moving up and moving down differ by 2 mu |F_s|."""
    k, F0, mu = 2e6, 9e4, 0.1
    for d in (-0.02, 0.0, 0.01):
        up = wedge_force(d, 0.5, k, F0, mu, 1e-3)
        down = wedge_force(d, -0.5, k, F0, mu, 1e-3)
        assert down - up == pytest.approx(hysteresis_jump(mu, F0 - k * d), rel=1e-9)
        assert down - up == pytest.approx(2 * mu * (F0 - k * d), rel=1e-9)


def test_stick_wedge_is_a_jenkins_element_closed_form():
    """With a stick stiffness k_s and a constant threshold T0 = mu F0 (k = 0) the friction state is a Jenkins
    element: a cycle of amplitude A dissipates 4 T0 (A - T0 / k_s) (the elastic-plastic loop; closed form),
    and the force never exceeds the threshold by more than the Bouc-Wen regularisation allows."""
    F0, mu, ks, A, w, n = 9e4, 0.1, 1e7, 0.01, 2 * np.pi * 2.0, 20.0
    T0 = mu * F0

    def f(t, y):
        v = A * w * math.cos(w * t)
        return [wedge_stick_rate(y[0], v, ks, F0, mu, n), -y[0] * v]  # T, and the work done on the motion

    period = 2 * np.pi / w
    sol = solve_ivp(f, (0.0, 3 * period), [0.0, 0.0], rtol=1e-9, atol=[1e-3, 1e-6], max_step=period / 2000,
                    dense_output=True)
    E = sol.sol(3 * period)[1] - sol.sol(2 * period)[1]  # one cycle after the first
    exact = 4 * T0 * (A - T0 / ks)
    assert E == pytest.approx(exact, rel=0.02)
    assert np.max(np.abs(sol.y[0])) <= T0 * 1.001


# ------------------------------------------------------------------ the assembled vehicle
@pytest.fixture(scope="module")
def gondola():
    from raildyn.assembly import assemble

    return assemble(VEHICLE)


def _hand_wheel_loads(p, xc=None, yc=None, carbody_mass=None, e=0.75):
    """Static wheel loads [N] by statics alone: carbody (with freight) on the two centre bowls (lever rule along
    the wagon, its roll moment shared equally by the two bogies, as two equal roll supports under a rigid
    body), each bolster's load and moment on its two spring sets (2.036 m apart), each side frame's load
    halved onto its two axle boxes, each wheelset's two axle-box loads (at +-1.018 m) and its weight onto the
    wheels at +-e (0.75 m: half the 1.5 m rail-centre distance). ``xc``, ``yc`` [m] and ``carbody_mass`` [kg]
    default to the vehicle file's carbody."""
    v = p.values
    b = {x.name: x for x in v.bodies}
    car = b["carbody"]
    Wc = (car.mass if carbody_mass is None else carbody_mass) * G0
    xc = car.cog[0] if xc is None else xc
    yc = car.cog[1] if yc is None else yc
    L = 4.325
    bowl = {1: Wc * (0.5 + xc / (2 * L)), 2: Wc * (0.5 - xc / (2 * L))}
    M = Wc * yc / 2  # roll moment on each bogie
    h = 1.018
    Q = {}
    for k, ws in ((1, ("wheelset1", "wheelset2")), (2, ("wheelset3", "wheelset4"))):
        Vk = bowl[k] + b[f"bolster{k}"].mass * G0
        S = {"L": Vk / 2 + M / (2 * h), "R": Vk / 2 - M / (2 * h)}
        box = {sd: (S[sd] + b[f"sideframe{k}{sd}"].mass * G0) / 2 for sd in "LR"}
        for name in ws:
            mw = next(w.mass for w in v.wheelsets if w.name == name) * G0
            tot = box["L"] + box["R"] + mw
            Q[f"{name}.left"] = tot / 2 + (box["L"] - box["R"]) * h / (2 * e)
            Q[f"{name}.right"] = tot / 2 - (box["L"] - box["R"]) * h / (2 * e)
    return Q


def test_static_wheel_loads_of_the_offset_freight_match_a_hand_calculation(gondola):
    p = params.load(VEHICLE)
    hand = _hand_wheel_loads(p)
    model = dict(zip(gondola.wheel_names(), gondola.Q0))
    total = (sum(x.mass for x in p.values.bodies) + sum(w.mass for w in p.values.wheelsets)) * G0
    assert sum(model.values()) == pytest.approx(total, rel=1e-9)
    for name, q in hand.items():
        assert model[name] == pytest.approx(q, rel=5e-3), name
    # the offset freight loads the front bogie and the left side
    assert model["wheelset1.left"] > model["wheelset1.right"] > model["wheelset4.left"] > model["wheelset4.right"]


def test_static_wheel_loads_from_x0_b0_of_seed_000_by_levers(gondola):
    """The chain from seed 000's freight offset to the wheel loads, closed form: the carbody's centre of mass
    from the body (14.2 t, centred) and the freight (60.82 t at x0 = 1.0 m, b0 = 0.1 m) by moments,
    x_c = m_f x0 / (m_b + m_f), y_c = m_f b0 / (m_b + m_f); then the levers of _hand_wheel_loads. Checks the four
    wheelset loads, the left / right split of each and the bogie split against the assembly's statics."""
    g = params.load("gondola000").values
    mb, mf, x0, b0 = g.body.mass, g.freight.mass, g.freight.x0, g.freight.b0
    xc, yc = mf * x0 / (mb + mf), mf * b0 / (mb + mf)
    assert (xc, yc) == (pytest.approx(0.8107, abs=1e-4), pytest.approx(0.08107, abs=1e-5))
    # the wheel loads act at the contact points of S1002 on UIC60 1:20 (centred wheelset), not at the rail
    # centres: their half distance from the profiles' contact geometry
    g0 = gondola.wheelset_geometry[0]
    i0 = int(np.argmin(np.abs(g0.y)))
    e = float(g0.e[i0, 0, int(g0.first_point(0)[i0])])
    assert 0.74 < e < 0.77
    hand = _hand_wheel_loads(params.load(VEHICLE), xc=xc, yc=yc, carbody_mass=mb + mf, e=e)
    model = dict(zip(gondola.wheel_names(), gondola.Q0))
    for k in range(1, 5):
        ws = f"wheelset{k}"
        hl, hr = hand[f"{ws}.left"], hand[f"{ws}.right"]
        ml, mr = model[f"{ws}.left"], model[f"{ws}.right"]
        assert ml + mr == pytest.approx(hl + hr, rel=1e-3), ws  # the wheelset load
        assert (ml - mr) == pytest.approx(hl - hr, rel=3e-3), ws  # the left / right split (about 20 kN)
    front = sum(model[f"wheelset{k}.{sd}"] for k in (1, 2) for sd in ("left", "right"))
    rear = sum(model[f"wheelset{k}.{sd}"] for k in (3, 4) for sd in ("left", "right"))
    hand_front = sum(hand[f"wheelset{k}.{sd}"] for k in (1, 2) for sd in ("left", "right"))
    hand_rear = sum(hand[f"wheelset{k}.{sd}"] for k in (3, 4) for sd in ("left", "right"))
    assert front / rear == pytest.approx(hand_front / hand_rear, rel=1e-3)
    # the lever rule alone for the bogie split of the carbody: (L + x_c) / (L - x_c), L = 4.325 m
    Wc = (mb + mf) * G0
    assert hand_front - hand_rear == pytest.approx(Wc * xc / 4.325, rel=1e-9)


def test_carbody_mass_and_centre_follow_from_the_gondola000_parameters():
    """The vehicle file's carbody is the gondola000 body plus freight, combined by raildyn.inertia (the method
    its provenance states), with the body's centre of mass 1.45 + 2.365 / 2 m above rail."""
    from raildyn.models.wagon000 import FreightWagonVertical

    w = FreightWagonVertical.from_params("gondola000")
    car = next(b for b in params.load(VEHICLE).values.bodies if b.name == "carbody")
    assert car.mass == pytest.approx(w.combined.mass, rel=1e-6)
    np.testing.assert_allclose(car.cog, w.combined.cog + [0, 0, 1.45 + 2.365 / 2], atol=1e-5)
    np.testing.assert_allclose(car.inertia.matrix(), w.combined.inertia, rtol=1e-6, atol=1e-3)


def test_bodies_off_the_centre_line_rest_in_equilibrium(gondola):
    """A body whose centre of mass lies off the centre line (the loaded carbody, the side frames) has no
    acceleration at the static equilibrium: the connection points are placed with its lateral position."""
    x = gondola.initial_state()
    dx, _, st = gondola.evaluate(x, 16.0)
    assert st == 0
    nb = len(gondola.bodies)
    acc = dx[5 * nb:10 * nb].reshape(nb, 5)
    for i, name in enumerate(gondola.bodies):
        if name.startswith("wheelset"):
            continue
        assert np.all(np.abs(acc[i, :2]) < 1e-3), (name, acc[i])  # y, z [m/s^2]
        assert abs(acc[i, 2]) < 1e-2, (name, acc[i])  # roll [rad/s^2]


def test_assembled_wedge_hysteresis_is_2_mu_Fs(gondola):
    """Wiring of the element in the assembly (tanh form): the force of a wedge moving down and up at the static
    position differs by 2 mu F_s, F_s its static spring force."""
    from raildyn.assembly import assemble

    p = params.load(VEHICLE)
    zero = {f"connections.{i}.k_stick": 0.0 for i, c in enumerate(p.values.connections) if c.type == "friction_wedge"}
    m = assemble(p.with_values(zero, source="user: tanh form"))
    x = m.initial_state()
    i_b = m.state_index("bolster1.z:vel")
    off, names, _ = m.diagnostics["elements"]
    e = names.index("bolster1.springsetL.front")
    forces = []
    for v in (-0.5, 0.5):
        xx = x.copy()
        xx[i_b] = v
        _, d, _ = m.evaluate(xx, 16.0)
        forces.append(d[off + 2 * e + 1])
    Fs = m.static_element_force[e]
    mu = next(c.mu for c in p.values.connections if c.type == "friction_wedge")
    assert forces[0] - forces[1] == pytest.approx(2 * mu * Fs, rel=1e-6)


def test_gondola_spring_sets_lift_off_without_tension_or_friction(gondola):
    """The vehicle file's wedges have lift_off = true: a bolster raised by more than its springs' static
    deflection gets no force from them (no tension, no friction, whatever the friction state and the rate),
    while at the static position the force is the static preload."""
    names = gondola.element_names
    off, dnames, _ = gondola.diagnostics["elements"]
    wedges = [n for n, k in zip(names, gondola.element_kinds) if k == "friction_wedge"]
    assert len(wedges) == 8
    x = gondola.initial_state()
    _, d, _ = gondola.evaluate(x, 16.0)
    for w in wedges:
        e = names.index(w)
        assert d[off + 2 * dnames.index(w) + 1] == pytest.approx(gondola.static_element_force[e], rel=1e-6)
    e = names.index(wedges[0])
    lift = gondola.static_element_force[e] / gondola._par[e][0] + 0.02  # 20 mm above the free length
    xx = x.copy()
    xx[gondola.state_index("bolster1.z")] += lift
    xx[gondola.state_index("bolster1.z:vel")] = 0.3
    for w in wedges[:4]:
        xx[gondola.state_index(f"{w}.T_ratio")] = 0.7
    _, d, _ = gondola.evaluate(xx, 16.0)
    for w in wedges[:4]:  # the front bogie's spring sets
        f = d[off + 2 * dnames.index(w) + 1]
        assert 0.0 <= f < 1e-6, (w, f)
    assert gondola.state_units()[gondola.state_index(f"{wedges[0]}.T_ratio")] == "1"


def test_lift_off_needs_a_static_deflection_and_a_vertical_axis():
    from raildyn.assembly import assemble
    from raildyn.params import ParameterError

    p = params.load(VEHICLE)
    i = next(i for i, c in enumerate(p.values.connections) if c.type == "friction_wedge")
    with pytest.raises(ParameterError, match="static deflection .* 30 lift_off_eps"):
        assemble(p.with_values({f"connections.{i}.lift_off_eps": "5 mm"}, source="user: test"))
    with pytest.raises(ParameterError, match="lift_off = true needs axis = 'z'"):
        p.with_values({f"connections.{i}.axis": "y"}, source="user: test")


def test_gondola_lifts_off_its_springs_at_20_mm_near_resonance_and_balances_its_weight(gondola):
    """2.0 Hz, 20 mm (above Den Hartog's bound for the wedge friction, A_unbounded = 10.4 mm): the run completes,
    the front bolster lifts off its springs for part of each period, no spring set pulls, the wheels of the front
    bogie leave the rail briefly, and the vertical momentum balance of the whole vehicle holds (mean of the wheel
    loads against the weight, with the change of the bodies' momentum; independent of the element laws)."""
    from raildyn.cases.gondola000_nonlinear import _contact_loss, _den_hartog_bound

    assert _den_hartog_bound(0.1, 2.0, 60 / 3.6, gondola) == pytest.approx(
        4 / np.pi * 0.1 * G0 / (4 * np.pi) ** 2 / abs(np.cos(2 * np.pi * 4.325 / (60 / 3.6 / 2.0))
                                                      * np.cos(2 * np.pi * 0.925 / (60 / 3.6 / 2.0))), rel=1e-9)
    wedges = [n for n, k in zip(gondola.element_names, gondola.element_kinds) if k == "friction_wedge"]
    r = _contact_loss(gondola, 60 / 3.6, 2.0, 0.02, 3.0, 4.0, wedges, float("nan"))
    assert r["status"] == "ok", r.get("message")
    unloaded = r["spring_unloaded_fraction [-]"]
    assert min(unloaded[w] for w in wedges[:4]) > 0.2  # the front bogie's spring sets
    assert max(r["lift_above_free_length_max [mm]"].values()) > 20.0
    assert r["wheel_Q_min / Q0 [-]"] < 0.05
    assert abs(r["force_balance [-]"]) < 5e-3


# ------------------------------------------------------------------ harmonic irregularity
def test_harmonic_irregularity_in_a_track_table():
    from raildyn.track.irregularity import HarmonicIrregularity
    from raildyn.track.layout import TrackLayout

    h = HarmonicIrregularity(0.004, 8.0, start=10.0, ramp=16.0)
    lay = TrackLayout().tangent(200.0)
    lay.irregularities = {"vertical": h}
    tab = lay.tabulate(ds=0.25, s_min=-20.0, s_max=100.0)
    s = tab.s
    expect = np.where(s < 10, 0.0, 0.004 * np.sin(0.5 * np.pi * np.clip((s - 10) / 16, 0, 1)) ** 2
                      * np.sin(2 * np.pi * (s - 10) / 8.0))
    np.testing.assert_allclose(tab.vertical, expect, atol=1e-15)
    assert np.max(np.abs(tab.vertical[s > 26])) == pytest.approx(0.004, rel=1e-3)
    assert np.all(tab.alignment == 0) and np.all(tab.crosslevel == 0)
    with pytest.raises(ValueError, match="wavelength"):
        HarmonicIrregularity(0.004, -1.0)
    with pytest.raises(ValueError, match="ramp"):
        HarmonicIrregularity(0.004, 5.0, ramp=-2.0)


def test_first_harmonic_recovers_amplitude_and_phase():
    from raildyn.analysis.harmonic import first_harmonic

    t = np.linspace(0, 4, 4000, endpoint=False)  # whole periods of both components
    x = 0.3 + 2.0 * np.cos(2 * np.pi * 1.5 * t - 0.4) + 0.5 * np.cos(2 * np.pi * 4.0 * t)
    h = first_harmonic(t, x, 1.5)
    assert abs(h) == pytest.approx(2.0, rel=1e-6)
    assert np.angle(h) == pytest.approx(-0.4, abs=1e-6)


# ------------------------------------------------------------------ the case
@pytest.mark.slow
def test_case_quick_runs_and_locks_up_at_small_amplitude(tmp_path):
    """Quick case: at 1.5 Hz (below the resonances) the viscous multibody vehicle's bounce and pitch are within
    5 % of seed 000's linear model (same wheel inputs and delays); at 3.2 Hz with the wedges the 2 mm input
    (below A_lock = mu g / w^2 = 2.4 mm) moves the wedge less, per metre of input, than the 10 mm one."""
    import matplotlib

    matplotlib.use("Agg")
    from raildyn import cases

    res = cases.run("gondola000-nonlinear", tmp_path / "g", quick=True)
    low, high = res.summary["harmonic_table"]
    assert low["f [Hz]"] == 1.5 and high["f [Hz]"] == 3.2
    assert low["viscous_multibody_bounce [m/m]"] == pytest.approx(low["linear_bounce [m/m]"], rel=0.05)
    assert low["viscous_multibody_pitch [rad/m]"] == pytest.approx(low["linear_pitch [rad/m]"], rel=0.05)
    assert high["wedge_deflection_A2mm [m/m]"] < 0.5 * high["wedge_deflection_A10mm [m/m]"]
    assert set(res.captions) == set(res.figures)
