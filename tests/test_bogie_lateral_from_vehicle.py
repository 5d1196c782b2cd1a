"""One file per vehicle for the 17-DOF coach: the seed 003 coach is described once, in coach003.toml (schema
``vehicle``); ``BogieVehicleLateral.from_vehicle`` derives the 17-DOF model's parameters from it and a linear
contact. dumitriu2015.toml (schema ``bogie_vehicle_lateral``, the case's file) is the same vehicle written in the
17-DOF model's own keys; the two routes must give the same model.

Tolerances. Both routes hold the same numbers, but the vehicle file gives heights above the top of rail and
positions from the carbody centre, so the 17-DOF heights and lengths are differences (``2.162 - 0.86 = 1.302``,
``10.78 - 9.5 = 1.28``) exact only to float rounding (1e-16 relative), and the equivalent contact's profile
radii come back from Brent's method to 1e-15: matrices agree to 1e-12 relative (measured: 2e-17), eigenvalues to
1e-9 (conditioning of the non-symmetric creep matrices), the critical speed to 1e-3 km/h, a tenth of
``critical_speed``'s own tolerance (its Brent iterates see the same values to 1e-13). A different vehicle (primary
longitudinal stiffness halved in one file only) moves the critical speed by some 11 km/h, far outside them.
"""

import numpy as np
import pytest

from raildyn import params
from raildyn.analysis.stability import critical_speed, stability_map
from raildyn.assembly.linear_contact import EquivalentContact
from raildyn.models import BogieVehicleLateral
from raildyn.models.bogie_lateral import lateral_params_from_vehicle

KMH = 3.6
H_P = 0.10  # dumitriu2015 carbody.floor_depth: a vehicle file has no floor (outputs of eqs. 20-21)


@pytest.fixture(scope="module")
def reference():
    return BogieVehicleLateral("dumitriu2015")


@pytest.fixture(scope="module")
def derived(reference):
    return BogieVehicleLateral.from_vehicle("coach003", EquivalentContact.from_bogie_lateral(reference),
                                            floor_depth=H_P)


def _rel(a, b):
    return float(np.max(np.abs(a - b)) / np.max(np.abs(a)))


@pytest.mark.parametrize("speed_kmh", [50.0, 200.0, 261.56, 320.0])
def test_same_matrices_from_the_vehicle_file(reference, derived, speed_kmh):
    a, b = reference.linear_system(speed_kmh / KMH), derived.linear_system(speed_kmh / KMH)
    assert a.dofs == b.dofs
    for k in ("M", "C", "K"):
        assert _rel(getattr(a, k), getattr(b, k)) < 1e-12, k
    for name in ("floor.front", "relative.1", "creepage_x.2", "creepage_y.3"):
        np.testing.assert_allclose(b.outputs[name].dq, a.outputs[name].dq, rtol=1e-12, atol=1e-15)


def test_same_critical_speed_and_modes(reference, derived):
    rng = (200 / KMH, 320 / KMH)
    cs_ref, cs = critical_speed(reference, rng, n_bracket=4), critical_speed(derived, rng, n_bracket=4)
    assert cs.status == cs_ref.status == "ok"
    assert cs.speed_kmh == pytest.approx(cs_ref.speed_kmh, abs=1e-3)
    assert cs.speed_kmh == pytest.approx(261.56, rel=0.005)  # and the paper's (seed 003, sec. 5)
    assert cs.frequency == pytest.approx(cs_ref.frequency, rel=1e-9)
    for V in (100 / KMH, cs_ref.speed):
        la = np.sort_complex(np.linalg.eigvals(reference.linear_system(V).state_space()[0]))
        lb = np.sort_complex(np.linalg.eigvals(derived.linear_system(V).state_space()[0]))
        np.testing.assert_allclose(lb, la, rtol=1e-9, atol=1e-9)
    fam = ("carbody lateral-roll (lower)", "carbody yaw", "carbody lateral-roll (upper)")
    f_ref = [stability_map(reference, [100 / KMH]).family(f, 100 / KMH)[0] for f in fam]
    f_der = [stability_map(derived, [100 / KMH]).family(f, 100 / KMH)[0] for f in fam]
    np.testing.assert_allclose(f_der, f_ref, rtol=1e-9)
    np.testing.assert_allclose(f_der, [0.46, 0.78, 1.21], rtol=0.02)  # seed 003, Fig. 8


def test_contact_table_route_gives_the_reference_values(reference):
    # with the 17-DOF contact table itself (dumitriu2015's [contact]), every resolved value equals the
    # reference's to rounding: the bodies and suspension come from coach003.toml only
    ct = params.load("dumitriu2015").raw["contact"]
    m = BogieVehicleLateral.from_vehicle("coach003", ct, floor_depth=H_P)
    a, b = reference.values, m.values
    for f in a.__dataclass_fields__:
        assert getattr(b, f) == pytest.approx(getattr(a, f), rel=1e-14, abs=1e-15), f


def test_equivalent_contact_inversion_round_trip(reference):
    # the equivalent contact the derived model hands back is the one it was built from
    ec = EquivalentContact.from_bogie_lateral(reference)
    m = BogieVehicleLateral.from_vehicle("coach003", ec, floor_depth=H_P, wheel_load=reference.values.Q_o)
    back = EquivalentContact.from_bogie_lateral(m)
    for f in ("conicity", "f11", "f22", "f23", "gravitational_stiffness", "lateral_creep_factor",
              "gyroscopic_roll", "contact_half_distance", "rolling_radius"):
        assert getattr(back, f) == pytest.approx(getattr(ec, f), rel=1e-10), f
    # gamma_e and k_g fix rho_w - rho_r and rho_w / (rho_w - rho_r): Table 2's gamma_e = 0.1237 is rounded
    # (0.5 * 0.0495 / 0.2 = 0.12375), so the radii that reproduce it and k_g are within 0.1 % of 0.5 / 0.3 m
    assert m.values.rho_w == pytest.approx(0.5, rel=1e-3)
    assert m.values.rho_r == pytest.approx(0.3, rel=1e-3)


def test_a_changed_vehicle_file_changes_the_derived_model(reference):
    # halve the primary longitudinal stiffness in coach003.toml only: the derived model equals dumitriu2015
    # with primary.kx halved, and differs from the unchanged one
    ec = EquivalentContact.from_bogie_lateral(reference)
    d = params.load("coach003")
    prim = [i for i, c in enumerate(d.values.connections) if c.name.endswith(".primary")]
    kx = d.values.connections[prim[0]].k[0]
    soft = BogieVehicleLateral.from_vehicle(d.with_values({f"connections.{i}.k.0": kx / 2 for i in prim}), ec,
                                            floor_depth=H_P)
    ref_soft = reference.with_values({"primary.kx": reference.values.k_xb / 2})
    V = 250 / KMH
    assert _rel(ref_soft.linear_system(V).K, soft.linear_system(V).K) < 1e-12
    assert _rel(reference.linear_system(V).K, soft.linear_system(V).K) > 1e-3


def test_what_the_17dof_model_cannot_represent_is_an_error():
    ec = EquivalentContact.from_bogie_lateral("dumitriu2015")
    d = params.load("coach003")
    # an asymmetric primary stage
    with pytest.raises(params.ParameterError, match="primary stiffnesses k\\[0\\] differ"):
        lateral_params_from_vehicle(d.with_values({"connections.0.k.0": "30 MN/m"}), ec, floor_depth=H_P)
    # another element type: a lateral bump stop between carbody and bogie
    import copy

    import tomli_w

    raw = copy.deepcopy(d.raw)
    stop = {k: v for k, v in raw["connections"][8].items() if k in ("a", "b")}
    raw["connections"].append({"name": "bogie1.bump_stop", "type": "bump_stop", "axis": "y",
                               "k": {"value": "1 MN/m", "source": "assumed: test"},
                               "clearance": {"value": "30 mm", "source": "assumed: test"}, **stop})
    with pytest.raises(params.ParameterError, match="bogie1.bump_stop: the 17-DOF model has linear spring-dampers"):
        lateral_params_from_vehicle(params.loads(tomli_w.dumps(raw), source="stop.toml"), ec, floor_depth=H_P)
    # a two-axle vehicle
    with pytest.raises(params.ParameterError, match="4 wheelsets, the file has 2"):
        lateral_params_from_vehicle("hbbills311_wagon", ec, floor_depth=H_P)
    # not a vehicle file
    with pytest.raises(params.ParameterError, match="needs a vehicle description"):
        lateral_params_from_vehicle("dumitriu2015", ec, floor_depth=H_P)
    # contact terms seed 003's eq. 8 has not
    with pytest.raises(ValueError, match="spin-creep yaw"):
        lateral_params_from_vehicle(d, ec.with_values(spin_in_yaw=True), floor_depth=H_P)
    with pytest.raises(ValueError, match="lambda = phi - 1"):
        lateral_params_from_vehicle(d, ec.with_values(gyroscopic_roll=0.5), floor_depth=H_P)


def test_derived_set_has_provenance():
    p = lateral_params_from_vehicle("coach003", EquivalentContact.from_bogie_lateral("dumitriu2015"),
                                    floor_depth=H_P)
    assert p.schema == "bogie_vehicle_lateral"
    assert p.missing_provenance() == []
    assert p.provenance["carbody.cog_above_secondary"].startswith("derived: coach003 bodies.carbody.cog z")
