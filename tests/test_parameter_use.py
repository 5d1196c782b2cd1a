"""Every parameter of every bundled set is used (issue 10): read by its model or its case, and, where the model
reads it, changing the linear system when perturbed by 10 %; else flagged informational in its schema.

The hbbills311 family is checked with the vehicle assembly (tests/test_assembly.py). Reads are recorded by wrapping
the validated values (``_Tracked``), so a parameter that is validated and never read is found; perturbations
(+10 %, or -10 % where the schema rejects the increase) show that what is read also matters.
"""

import dataclasses

import numpy as np
import pytest
from pydantic import BaseModel

from raildyn import cases, params
from raildyn.cases import CaseOptions
from raildyn.models import BogieVehicleLateral, BogieVehicleVertical, FreightWagonVertical, RigidPlate, TwoAxleVehicle

# vehicle descriptions and scenarios (schemas "vehicle", "scenario": coach003, gondola000_wagon, bogie_coach_curve,
# and the hbbills311_wagon / _train files the preset emits) have no case to run: tests/test_parameter_use_vehicles.py
# checks them against the assembled model and the run; the hbbills311 set is checked in tests/test_assembly.py
SETS = [n for n in params.available()
        if not n.startswith(("hbbills311", "bogie_coach", "coach003", "gondola000_wagon"))]
# a part of a set (lhb_coach's [lateral] block, a bogie_vehicle_lateral set) is checked as a set of its own, under
# its deprecated alias (params.ALIASES: "lhb_coach_lateral" -> params.load("lhb_coach").part("lateral")); an alias
# of a whole set ("bogie_coach" -> "coach003") is that set, checked under its own name
SETS += sorted(n for n, (_, part) in params.ALIASES.items() if part is not None)


class _Tracked:
    """A validated parameter model whose field reads are logged by dotted path."""

    __slots__ = ("_obj", "_path", "_log")

    def __init__(self, obj, path, log):
        object.__setattr__(self, "_obj", obj)
        object.__setattr__(self, "_path", path)
        object.__setattr__(self, "_log", log)

    def __getattr__(self, name):
        obj = object.__getattribute__(self, "_obj")
        val = getattr(obj, name)
        if name in type(obj).model_fields:
            return _wrap(val, f"{self._path}{name}", self._log)
        return val

    def __eq__(self, other):
        return self._obj == (other._obj if isinstance(other, _Tracked) else other)

    def __hash__(self):
        return hash(self._obj)


def _wrap(val, path, log):
    if isinstance(val, BaseModel):
        return _Tracked(val, path + ".", log)
    if isinstance(val, list | tuple) and val and all(isinstance(v, BaseModel) for v in val):
        return type(val)(_wrap(v, f"{path}.{i}", log) for i, v in enumerate(val))
    log.add(path)
    return val


def _read(p, fn):
    """Dotted leaf keys of ``p`` read while ``fn(tracked p)`` runs."""
    log: set = set()
    fn(dataclasses.replace(p, values=_Tracked(p.values, "", log)))
    return {k for k in p.provenance if any(k == u or k.startswith(u + ".") for u in log)}


#: the linear systems each set's model builds (cheap), by set: one builder per system
MODELS = {
    "bogie004": [lambda p: BogieVehicleVertical.from_params(p).linear_system(speed=20.0),
                 lambda p: BogieVehicleVertical.from_params(p, unsprung=False).linear_system(speed=20.0)],
    "dumitriu2015": [lambda p: BogieVehicleLateral(p).linear_system(200 / 3.6)],
    "lhb_coach_lateral": [lambda p: BogieVehicleLateral(p).linear_system(100 / 3.6)],
    "gondola000": [lambda p: FreightWagonVertical.from_params(p).linear_system(20.0),
                   lambda p: FreightWagonVertical.from_params(p).linear_system(20.0, inputs="wheels")],
    "plate004": [lambda p: RigidPlate.from_params(p).linear_system()],
    "twoaxle004": [lambda p: TwoAxleVehicle.from_params(p).linear_system(speed=20.0)],
}


def _build_all(name):
    return lambda p: [b(p) for b in MODELS[name]]


def _fingerprint(systems):
    parts = []
    for s in systems:
        parts += [s.M, s.C, s.K, s.Ku, s.Cu, s.load, s.input_positions]
        parts += [s.excitations[k] for k in sorted(s.excitations)]
        for k in sorted(s.outputs):
            o = s.outputs[k]
            parts += [o.dq, o.dv, o.du, o.dud]
    return np.concatenate([np.ravel(np.asarray(x, float)) for x in parts])


def _informational(p) -> set:
    """Keys whose schema field is flagged ``informational`` (json_schema_extra), e.g. labels."""
    out = set()
    for key in p.provenance:
        model, field = type(p.values), None
        obj = p.values
        for part in key.split("."):
            if part.isdigit():
                obj = obj[int(part)]
                if isinstance(obj, BaseModel):
                    model = type(obj)
                continue
            field = model.model_fields.get(part) if model is not None else None
            obj = getattr(obj, part)
            model = type(obj) if isinstance(obj, BaseModel) else None
        if field is not None and _flagged(field):
            out.add(key)
    return out


def _flagged(field) -> bool:
    """The field's ``informational`` flag, also inside ``Quantity(...) | None`` (Annotated in a Union)."""
    import typing

    extra = getattr(field, "json_schema_extra", None)
    if isinstance(extra, dict) and extra.get("informational"):
        return True
    stack = [field.annotation]
    while stack:
        a = stack.pop()
        for meta in getattr(a, "__metadata__", ()):
            e = getattr(meta, "json_schema_extra", None)
            if isinstance(e, dict) and e.get("informational"):
                return True
        stack.extend(typing.get_args(a))
    return False


def _case_for(name):
    p = params.load(name)
    return cases.get(p.raw["case"]) if p.raw.get("case") else cases.case_for(p)


@pytest.mark.parametrize("name", SETS)
def test_every_parameter_is_read(name):
    p = params.load(name)
    parts = getattr(type(p.values), "PARTS", {})
    keys = {k for k in p.provenance if k.split(".")[0] not in parts}  # parts: checked as sets of their own
    read = _read(p, _build_all(name)) if name in MODELS else set()
    left = keys - read - _informational(p)
    if left:  # read by the case runner? (quick run, no figures)
        case = _case_for(name)
        read |= _read(p, lambda tp: case.run(tp, CaseOptions(quick=True, figures=False)))
    unused = sorted(keys - read - _informational(p))
    assert not unused, f"{name}: parameters validated but never read by the model or the case: {unused}"


def _perturbed(p, key, first=1, size=0.1):
    v = p.get(key)
    if isinstance(v, bool) or not isinstance(v, int | float):
        return None
    if isinstance(v, int):  # an index or a count: the next one up or down
        steps = (v + 1, v - 1)
    else:
        steps = ((v * (1 + size) if v else 1e-3), (v * (1 - size) if v else -1e-3))
    for new in steps[::first]:
        try:
            return p.with_values({key: new})
        except params.ParameterError:
            continue
    return None


@pytest.mark.parametrize("name", sorted(MODELS))
def test_every_model_parameter_changes_the_linear_system(name):
    """Each parameter the model reads, perturbed (+10 %; where that gives an impossible vehicle, e.g. a primary
    spring moved off its wheelset's axle, -10 % or +-1 %, else that system is left out for this key), changes
    the matrices of at least one of the set's linear systems."""
    p = params.load(name)
    refs = [_fingerprint([b(p)]) for b in MODELS[name]]
    read = _read(p, _build_all(name)) - _informational(p)
    inert, impossible = [], []
    for key in sorted(read):
        changed, built = False, 0
        for b, ref in zip(MODELS[name], refs):
            for first, size in ((1, 0.1), (-1, 0.1), (1, 0.01), (-1, 0.01)):
                q = _perturbed(p, key, first=first, size=size)
                if q is None:
                    break
                try:
                    fp = _fingerprint([b(q)])
                except ValueError:
                    continue
                built += 1
                changed |= fp.shape != ref.shape or not np.allclose(fp, ref, rtol=1e-12, atol=0)
                break
        if _perturbed(p, key) is None:
            continue
        if not built:
            impossible.append(key)
        elif not changed:
            inert.append(key)
    assert not impossible, f"{name}: no perturbation of {impossible} gives a valid vehicle"
    assert not inert, f"{name}: read by the model but changing none of its matrices when perturbed: {inert}"
