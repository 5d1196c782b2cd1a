"""The link-characteristic variants of the lead in docs/cases/hbbills311.md, defined once for its scripts.

Exploratory, not bundled and not fitted: round factors on the bundled UIC double-link values of hbbills311.toml
(lateral threshold T0 = 0.053, lateral k1 = 10.38 1/m, lateral k = 3.41 1/m).
"""

ALL = {
    "bundled": {},
    "lateral T0 x0.3": {"uic_link.lateral_T0": 0.0159},
    "lateral T0 x3 (last session)": {"uic_link.lateral_T0": 0.159},
    "lateral k1 x0.5": {"uic_link.lateral_k1": "5.19 1/m"},
    "lateral k1 x0.25": {"uic_link.lateral_k1": "2.595 1/m"},
    "lateral T0 x0.3, k1 x0.5": {"uic_link.lateral_T0": 0.0159, "uic_link.lateral_k1": "5.19 1/m"},
    "all thresholds x0.3": {"uic_link.lateral_T0": 0.0159,
                            "uic_link.longitudinal_T0i": [0.006309, 0.004275, 0.000834, 0.006177]},
    "lateral k1 x0.5, k x0.5": {"uic_link.lateral_k1": "5.19 1/m", "uic_link.lateral_k": "1.705 1/m"},
    "Bouc-Wen n = 4 (rounded loop)": {"numerics.bouc_wen_n": 4.0},
}


def pick(*names: str) -> dict:
    """The named variants, in the order given."""
    return {n: ALL[n] for n in names}
