"""One definition of body, wheelset, suspension and contact blocks, reused by every schema (issue 12).

The rule (also in docs/vehicles.md, "Shared blocks"). Walk every registered schema: its top-level class and
every sub-model reachable through its fields (lists, optionals, discriminated unions). Classify each sub-model
by the keys it has, in this order:

1. **wheelset**: its class name contains "wheelset", or it has a key ``spin_inertia`` -> derives from
   ``blocks.WheelsetInertia``;
2. **wheel-rail contact**: a key among :data:`CONTACT_KEYS` (profiles, rail inclination, steel constants,
   rolling radius, Hertz coefficient, creep law) -> derives from a block of ``blocks.BLOCKS["contact"]``;
3. **body**: a key ``mass`` -> derives from a block of ``blocks.BLOCKS["body"]`` (``Mass``, ``Payload``);
4. **suspension stage or element**: a key among :data:`SUSPENSION_KEYS` (stiffness and damping names) ->
   derives from a block of ``blocks.BLOCKS["suspension"]``.

And for every sub-model: a key that one of the blocks it derives from declares is declared in
``raildyn/params/schemas/blocks.py`` only (the first class of its MRO that annotates the key is a block), so a
schema cannot re-declare ``mass``, ``roll_inertia``, ``kx``, ``young`` ... with other bounds, units or meaning: it
may only choose which of a block's fields it requires (``Block.variant``).

What the rule does not see: a body or stage whose keys avoid all those names (e.g. lhb_coach's top-level design
data ``unsprung_mass``, ``arrangements.specific_deflection``: seed 001's data from which its case derives the
stages; its bogie is a ``RigidBody`` block, its lateral bodies its ``[lateral]`` block, a bogie_vehicle_lateral
set).
"""

from __future__ import annotations

import typing
import warnings

import pytest
from pydantic import BaseModel

from raildyn import params
from raildyn.params.schema import REGISTRY, Quantity, Schema
from raildyn.params.schemas import blocks, discover

CONTACT_KEYS = {"wheel_profile", "rail_profile", "wheel", "rail", "rail_inclination", "young", "young_modulus",
                "poisson", "rolling_radius", "wheel_radius", "hertz_coefficient", "creep_law"}
SUSPENSION_KEYS = {"k", "kx", "ky", "kz", "c", "cx", "cy", "cz", "stiffness", "damping", "k_series", "k_rot",
                   "c_rot"}


def _submodels(cls, seen=None):
    """``cls`` and every pydantic model reachable through its field annotations."""
    seen = {} if seen is None else seen
    if cls in seen:
        return seen
    seen[cls] = None

    def models_in(ann):
        if isinstance(ann, type) and issubclass(ann, BaseModel):
            yield ann
            return
        for a in typing.get_args(ann):
            yield from models_in(a)

    for info in cls.model_fields.values():
        for sub in models_in(info.annotation):
            _submodels(sub, seen)
    return seen


def kind(cls) -> str | None:
    keys = set(cls.model_fields)
    if "wheelset" in cls.__name__.lower() or "spin_inertia" in keys:
        return "wheelset"
    if keys & CONTACT_KEYS:
        return "contact"
    if "mass" in keys:
        return "body"
    if keys & SUSPENSION_KEYS:
        return "suspension"
    return None


def _declared_by(cls, key):
    for c in cls.__mro__:
        if key in c.__dict__.get("__annotations__", {}):
            return c
    return None


def problems(cls) -> list[str]:
    """What breaks the rule in the sub-model ``cls`` (module docstring)."""
    out = []
    k = kind(cls)
    allowed = {"wheelset": (blocks.WheelsetInertia,)}.get(k, blocks.BLOCKS.get(k, ()))
    if k is not None and not issubclass(cls, allowed):
        out.append(f"{cls.__module__}.{cls.__qualname__} describes a {k} but derives from none of "
                   f"{', '.join(b.__name__ for b in allowed)} (raildyn.params.schemas.blocks)")
    block_keys = {f for c in cls.__mro__ if c.__module__ == blocks.__name__ and isinstance(c, type)
                  and issubclass(c, BaseModel) and c is not blocks.Block for f in c.model_fields}
    # keys of the blocks it derives from, not the keys of blocks its own fields happen to share
    for key in sorted(set(cls.model_fields) & block_keys):
        owner = _declared_by(cls, key)
        if owner is not None and owner.__module__ != blocks.__name__:
            out.append(f"{cls.__module__}.{cls.__qualname__}.{key} re-declares the key of a block (declared in "
                       f"{owner.__module__}.{owner.__qualname__}, not in blocks.py)")
    return out


def _package_schemas() -> dict:
    """The registered schemas of raildyn's own schema modules (tests may register throw-away ones)."""
    discover()
    return {n: s for n, s in REGISTRY.items() if s.__module__.startswith("raildyn.params.schemas.")}


def _all_submodels():
    """(schema name, sub-model) for every registered schema of the package."""
    return [(name, c) for name, schema in sorted(_package_schemas().items()) for c in _submodels(schema)]


def test_every_schema_builds_on_the_shared_blocks():
    subs = _all_submodels()
    assert len({n for n, _ in subs}) == len(_package_schemas()) >= 10
    bad = sorted({f"[{schema}] {p}" for schema, c in subs for p in problems(c)})
    assert not bad, "\n".join(bad)
    # the rule sees what it is about: each kind occurs, across the older linear schemas too
    kinds = {}
    for schema, c in subs:
        kinds.setdefault(kind(c), set()).add(schema)
    assert {"bogie_vehicle_lateral", "vehicle", "freight_wagon_2axle", "two_axle_vertical"} <= kinds["wheelset"]
    assert {"bogie_vehicle_lateral", "vehicle", "freight_wagon_vertical", "bogie_vertical9",
            "rigid_plate"} <= kinds["body"]
    assert {"bogie_vehicle_lateral", "vehicle", "freight_wagon_vertical", "rigid_plate",
            "two_axle_vertical", "freight_wagon_2axle"} <= kinds["suspension"]
    assert {"bogie_vehicle_lateral", "vehicle", "wheel_rail_contact", "two_axle_vertical",
            "freight_wagon_2axle"} <= kinds["contact"]


def test_a_schema_that_redeclares_a_block_fails_the_rule():
    # the checker is not vacuous: a carbody, a stage and a contact declared from scratch, and a block's key
    # re-declared with other bounds, are each reported
    class MyCarbody(Schema):
        mass: Quantity("kg", gt=0, doc="carbody mass")
        roll_inertia: Quantity("kg*m**2", gt=0, doc="roll")

    class MyStage(Schema):
        kx: Quantity("N/m", ge=0, doc="kx")
        half_base: Quantity("m", gt=0, doc="b")

    class MyContact(Schema):
        wheel_profile: str
        young: Quantity("Pa", gt=0, doc="E")

    class Narrowed(blocks.RigidBody):
        mass: Quantity("kg", gt=1000, doc="a heavy body")

    class Fine(blocks.RigidBody.variant("_Fine", required=("yaw_inertia",))):
        cog_height: Quantity("m", gt=0, doc="above the top of rail")

    assert "describes a body" in " ".join(problems(MyCarbody))
    assert "describes a suspension" in " ".join(problems(MyStage))
    assert "describes a contact" in " ".join(problems(MyContact))
    assert "Narrowed.mass re-declares" in " ".join(problems(Narrowed))
    assert problems(Fine) == []
    assert Fine.model_fields["yaw_inertia"].is_required()


def test_block_variant_keeps_unit_and_bounds():
    V = blocks.LinearStage.variant("_V", required=("cz",), informational=("cx",))
    with pytest.raises(Exception, match="cz"):
        V.model_validate({"kx": 1, "ky": 1, "kz": 1, "half_base": 1})
    v = V.model_validate({"kx": "1 kN/m", "ky": 1, "kz": 1, "cz": "2 kN*s/m", "half_base": 1})
    assert (v.kx, v.cz, v.cx) == (1000.0, 2000.0, None)
    assert V.model_fields["cx"].json_schema_extra["informational"] is True
    assert blocks.LinearStage.model_fields["cx"].json_schema_extra["informational"] is False
    with pytest.raises(Exception, match="greater than or equal to 0"):
        V.model_validate({"kx": -1, "ky": 1, "kz": 1, "cz": 1, "half_base": 1})
    with pytest.raises(KeyError):
        blocks.LinearStage.variant("_W", required=("kq",))


def _renamed(raw: dict, table: str | None, old_new: dict) -> dict:
    import copy

    raw = copy.deepcopy(raw)
    node = raw if table is None else raw[table]
    for old, new in old_new.items():
        node[old] = node.pop(new)
    return raw


@pytest.mark.parametrize("name, table, old_new", [
    ("twoaxle004", "carbody", {"Jx": "roll_inertia", "Jy": "pitch_inertia", "Jz": "yaw_inertia"}),
    ("twoaxle004", "wheelset", {"Jx": "roll_inertia"}),
    ("bogie004", "bogie", {"Jx": "roll_inertia", "Jy": "pitch_inertia"}),
    ("s1002_uic60", None, {"wheel": "wheel_profile", "rail": "rail_profile", "mu": "friction"}),
    ("dumitriu2015", "carbody", {"cog_height": "cog_above_secondary"}),
])
def test_deprecated_keys_load_with_a_warning_and_equal_values(name, table, old_new):
    import tomli_w

    p = params.load(name)
    raw = _renamed(p.raw, table, old_new)
    with pytest.warns(DeprecationWarning, match="deprecated: it is now") as rec:
        old = params.loads(tomli_w.dumps(raw), source="old.toml")
    assert {o for o in old_new if any(f"'{o}'" in str(w.message) for w in rec)} == set(old_new)
    assert old.values == p.values
    # the old attribute name still reads the value
    node = p.values if table is None else getattr(p.values, table)
    for o, n in old_new.items():
        with pytest.warns(DeprecationWarning):
            assert getattr(node, o) == getattr(node, n)


def test_flat_bogie_keys_of_lhb_coach_are_deprecated_aliases():
    import tomli_w

    p = params.load("lhb_coach")
    raw = p.to_dict()
    bogie = raw.pop("bogie")
    raw.update(bogie_mass=bogie["mass"], bogie_roll_inertia=bogie["roll_inertia"],
               bogie_pitch_inertia=bogie["pitch_inertia"])
    with pytest.warns(DeprecationWarning, match="'bogie_mass'"):
        old = params.loads(tomli_w.dumps(raw), source="old.toml")
    assert old.values == p.values
    with pytest.warns(DeprecationWarning):
        assert old.values.bogie_pitch_inertia == p.values.bogie.pitch_inertia == 1900.0
    raw["bogie"] = {"mass": "3 t"}
    with pytest.raises(params.ParameterError, match="both given"):
        params.loads(tomli_w.dumps(raw), source="both.toml")


def test_young_modulus_of_the_lateral_contact_is_a_deprecated_alias():
    import tomli_w

    p = params.load("lhb_coach")
    raw = p.to_dict()
    raw["lateral"]["contact"]["young_modulus"] = raw["lateral"]["contact"].pop("young")
    with pytest.warns(DeprecationWarning, match="'young_modulus'"):
        old = params.loads(tomli_w.dumps(raw), source="old.toml")
    assert old.part("lateral").values == p.part("lateral").values
    raw["lateral"]["contact"]["young"] = "200 GPa"
    with pytest.raises(params.ParameterError, match="both given"):
        params.loads(tomli_w.dumps(raw), source="both.toml")


def test_bundled_sets_use_the_current_keys():
    # no bundled file relies on a deprecated key
    with warnings.catch_warnings():
        warnings.simplefilter("error", DeprecationWarning)
        for name in params.available():
            params.load(name)
