"""The seed 003 coach as a vehicle file (coach003.toml), assembled in full (carbody, two bogie frames, four
wheelsets), against the independent 17-DOF linear model (raildyn.models.BogieVehicleLateral, seed 003 eqs. 1-10)
and the paper: linearised with the 17-DOF model's own contact assumptions (EquivalentContact.from_bogie_lateral:
its conicity, creep coefficients chi_x, chi_y, chi_s and gravitational stiffness), the two models are different
codes (compiled nonlinear right-hand side differentiated numerically vs hand-written matrices) of the same
vehicle."""

import numpy as np
import pytest

from raildyn import params
from raildyn.analysis.stability import critical_speed, stability_map
from raildyn.assembly import assemble
from raildyn.assembly.linear_contact import EquivalentContact
from raildyn.models import BogieVehicleLateral

KMH = 3.6
RANGE = (200 / KMH, 320 / KMH)


@pytest.fixture(scope="module")
def coach():
    return assemble("coach003")


@pytest.fixture(scope="module")
def reference():
    return BogieVehicleLateral("dumitriu2015")


def _linear(model, contact):
    return lambda V: model.linear_system(V, contact=contact)


def test_linear_critical_speed_matches_17dof_and_paper(coach, reference):
    # seed 003, sec. 5: 261.56 km/h (ref. [26]); the 17-DOF model's wheelset yaw inertia is fitted to it
    ec = EquivalentContact.from_bogie_lateral(reference)
    cs = critical_speed(_linear(coach, ec), RANGE, n_bracket=4)
    assert cs.status == "ok", cs.status
    assert cs.speed_kmh == pytest.approx(261.56, rel=0.005)
    cs17 = critical_speed(reference, RANGE, n_bracket=4)
    assert cs.speed_kmh == pytest.approx(cs17.speed_kmh, rel=0.005)
    assert cs.frequency == pytest.approx(cs17.frequency, rel=0.01)


def _lateral_carbody_modes(sys, fmax=3.0):
    """Damped frequencies [Hz] of the modes below ``fmax`` whose carbody motion is lateral (y, roll, yaw) rather
    than vertical (z, pitch): the full model has the vertical modes too, which the 17-DOF model has not."""
    import scipy.linalg

    A, _ = sys.state_space()
    lam, X = scipy.linalg.eig(A)
    n = len(sys.dofs)
    lat = [sys.dofs.index(f"carbody.{c}") for c in ("y", "phi_x", "psi")]
    ver = [sys.dofs.index(f"carbody.{c}") for c in ("z", "phi_y")]
    out = []
    for k in np.flatnonzero((lam.imag > 0) & (lam.imag < 2 * np.pi * fmax)):
        q = X[:n, k]
        e = np.abs(q) ** 2 * np.diag(sys.K).clip(min=0)
        if e[lat].sum() > e[ver].sum() and e[lat].sum() > 0.3 * e.sum():
            out.append(lam[k].imag / (2 * np.pi))
    return sorted(out)


def test_carbody_modes_at_100kmh_match_paper(coach, reference):
    # seed 003, Fig. 8: carbody lateral-roll 0.46 Hz, yaw 0.78 Hz, lateral-roll (upper) 1.21 Hz
    ec = EquivalentContact.from_bogie_lateral(reference)
    f = _lateral_carbody_modes(coach.linear_system(100 / KMH, contact=ec))
    assert len(f) == 3, f
    np.testing.assert_allclose(f, [0.46, 0.78, 1.21], rtol=0.02)
    # and the 17-DOF model's own modes, to a tighter tolerance (same vehicle, same contact)
    smap = stability_map(reference, [100 / KMH])
    f17 = [smap.family(fam, 100 / KMH)[0] for fam in ("carbody lateral-roll (lower)", "carbody yaw",
                                                      "carbody lateral-roll (upper)")]
    np.testing.assert_allclose(f, f17, rtol=0.002)


def test_primary_longitudinal_stiffness_moves_both_models_alike(coach, reference):
    # a suspension change (primary longitudinal stiffness x 0.5) in both descriptions: the relative change of
    # the critical speed agrees within 1 %
    ec = EquivalentContact.from_bogie_lateral(reference)
    d = coach.description
    prim = [i for i, c in enumerate(d.values.connections) if c.name.endswith(".primary")]
    assert len(prim) == 8
    kx = d.values.connections[prim[0]].k[0]
    soft = assemble(d.with_values({f"connections.{i}.k.0": kx / 2 for i in prim}))
    ref_soft = reference.with_values({"primary.kx": reference.values.k_xb / 2})
    rng = (100 / KMH, 320 / KMH)
    v3 = [critical_speed(_linear(m, ec), rng, n_bracket=6).speed_kmh for m in (coach, soft)]
    v17 = [critical_speed(m, rng, n_bracket=6).speed_kmh for m in (reference, ref_soft)]
    assert abs(v17[1] / v17[0] - 1) > 0.02  # the change matters (261.6 -> 250.2 km/h in the 17-DOF model)
    print("critical speeds [km/h], full model:", v3, "17-DOF:", v17)
    assert v3[1] / v3[0] == pytest.approx(v17[1] / v17[0], rel=0.01)


def test_preload_geometric_stiffness_is_m_g_h(coach):
    # the carbody on its vertical secondary springs, h = 1.302 m below its centre of mass: the linearised roll
    # stiffness of the carbody alone is the springs' 2 * 2 k_z b^2 minus m g h (and the lateral springs' share)
    ec = EquivalentContact.from_bogie_lateral("dumitriu2015")
    sys = coach.linear_system(30.0, contact=ec)
    i = sys.dofs.index("carbody.phi_x")
    v = params.load("dumitriu2015").values
    h = v.carbody.cog_above_secondary
    k_roll = 2 * (2 * v.secondary.kz * v.secondary.half_base**2) + 2 * 2 * v.secondary.ky * h**2
    expected = k_roll - v.carbody.mass * 9.80665 * h
    assert sys.K[i, i] == pytest.approx(expected, rel=0.01)


def test_equivalent_contact_rejects_bad_values():
    with pytest.raises(ValueError, match="f22"):
        EquivalentContact(conicity=0.1, f11=1e7, f22=-1.0, f23=0.0, gravitational_stiffness=0.0,
                          contact_half_distance=0.75, rolling_radius=0.46)
    with pytest.raises(ValueError, match="a, b"):
        EquivalentContact.from_kalker(conicity=0.1, a=0.0, b=0.005, normal_force=5e4, gravitational_stiffness=0.0,
                                      contact_half_distance=0.75, rolling_radius=0.46)


def test_from_kalker_gives_the_17dof_creep_coefficients():
    # seed 003 eq. (10) by BogieVehicleLateral's own function vs EquivalentContact.from_kalker from the same
    # ellipse (two code paths onto Kalker's table)
    from raildyn.models.bogie_lateral import hertz_semi_axes, kalker_creep_coefficients

    Q, r0 = 56898.0, 0.4598
    a, b = hertz_semi_axes(Q, r0, 0.5, 0.3)
    chi = kalker_creep_coefficients(a, b, Q, r0)
    ec = EquivalentContact.from_kalker(conicity=0.1237, a=a, b=b, normal_force=Q, gravitational_stiffness=0.0,
                                       contact_half_distance=0.754, rolling_radius=r0)
    np.testing.assert_allclose([ec.f11, ec.f22, ec.f23], [chi[0] * Q, chi[1] * Q, chi[2] * r0 * Q], rtol=1e-12)


@pytest.mark.slow
def test_case_quick_hunting_above_the_linear_critical_speed(tmp_path):
    """The case's quick mode (a few minutes on a loaded machine): the nonlinear coach, kicked, hunts at 75 m/s,
    above the linear critical speed that the eigenvalues of its own contact-table linearisation give (a second
    method: eigenvalues vs time integration); the curving wheelset runs towards the outer (right) rail of the
    left-hand curve and loads the outer wheel."""
    import matplotlib

    matplotlib.use("Agg")
    from raildyn import cases
    from raildyn.cases import CaseOptions

    res = cases.get("coach003-nonlinear").run(options=CaseOptions(quick=True, figures=False))
    assert res.status == "ok", res.status
    s = res.summary
    v_lin = s["linear_critical_speed, full model, contact tables [km/h]"]
    co = res.datasets["bifurcation_continuation"]
    assert float(co["speed"][0]) * 3.6 > v_lin
    assert float(co["A_y"].sel(body="wheelset1")[0]) > 2e-3
    cu = res.datasets["curving"].isel(radius=0, deficiency=0)
    assert float(cu["y"].sel(wheelset="wheelset1")) < -1e-3
    assert float(cu["Q"].sel(wheel="wheelset1.right")) > float(cu["Q"].sel(wheel="wheelset1.left"))
