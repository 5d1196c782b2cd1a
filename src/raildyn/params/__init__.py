"""Parameter sets: TOML files with units and provenance, validated by pydantic schemas.

A parameter file names its schema and gives every value, with a unit where it is not SI, and where it came from::

    schema = "rigid_plate"
    description = "Laboratory plate of seed 004"

    [body]
    mass = { value = "120 kg", source = "paper: seed 004, sec. 3" }

A value may be written plainly (``mass = 120.0``, read in the schema's SI unit) or as an inline table with
``value`` and ``source``; ``source`` starts with one of :data:`SOURCE_KINDS` and a colon. Every bundled set gives
a source for every value (a test checks it).

>>> from raildyn import params
>>> p = params.load("gondola000")                      # bundled set by name, or a path to a file
>>> p2 = p.with_values({"suspension.stiffness": "600 t/m"})
>>> p2.get("suspension.stiffness")                        # SI inside
5883990.0
"""

from __future__ import annotations

import copy
import difflib
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import tomli_w
from pydantic import BaseModel, ValidationError

from raildyn.params.schema import (
    PLAUSIBLE,
    REGISTRY,
    ParameterWarning,
    Quantity,
    Schema,
    register_schema,
    unusual_values,
)
from raildyn.params.schemas import discover as _discover

__all__ = [
    "load",
    "loads",
    "available",
    "ParameterSet",
    "ParameterError",
    "Schema",
    "Quantity",
    "register_schema",
    "SOURCE_KINDS",
    "ParameterWarning",
    "PLAUSIBLE",
]

#: Allowed provenance kinds: the start of every ``source`` string.
SOURCE_KINDS = ("paper", "derived", "fitted", "assumed", "standard", "public", "user")

#: Keys that name or type a part of the structure (a body, a connection and its ends) rather than give a value:
#: they need no provenance.
STRUCTURE_KEYS = ("name", "type", "body", "direction", "load", "load_spring", "axis", "cant_acceleration")

#: Top-level keys that describe the file rather than the vehicle.
META_KEYS = ("schema", "name", "description", "references", "case")


class ParameterError(ValueError):
    """One or more problems in a parameter file; ``.problems`` lists them all."""

    def __init__(self, source: str, problems: list[str]):
        self.source = source
        self.problems = list(problems)
        lines = "\n".join(f"  - {p}" for p in self.problems)
        n = len(self.problems)
        super().__init__(f"{source}: {n} problem{'s' if n != 1 else ''}\n{lines}")


def _bundled_dir():
    return resources.files("raildyn") / "data" / "params"


def available() -> list[str]:
    """Names of the bundled parameter sets."""
    return sorted(p.name[:-5] for p in _bundled_dir().iterdir() if p.name.endswith(".toml"))


def _dotted(loc) -> str:
    return ".".join(str(p) for p in loc)


def _is_leaf_table(v) -> bool:
    return isinstance(v, dict) and "value" in v and set(v) <= {"value", "source", "note"}


def _strip(raw):
    """Split values from provenance: returns (plain values, {dotted path: source})."""
    prov: dict[str, str] = {}

    def walk(v, path, inherited=None):
        if _is_leaf_table(v):
            if "source" in v:
                prov[_dotted(path)] = v["source"]
            return walk(v["value"], path, inherited)
        if isinstance(v, dict):
            # a table with its own 'source' string (e.g. a connection point) gives it to its plain values
            own = v.get("source") if isinstance(v.get("source"), str) else None
            return {k: (x if (k == "source" and own is not None) else walk(x, (*path, k), own or inherited))
                    for k, x in v.items()}
        if isinstance(v, list):
            return [walk(x, (*path, i), inherited) for i, x in enumerate(v)]
        if inherited is not None:
            prov.setdefault(_dotted(path), inherited)
        elif path and path[-1] in STRUCTURE_KEYS and isinstance(v, str | bool):
            pass  # names and types describe the structure, not a value
        else:
            prov.setdefault(_dotted(path), None)
        return v

    return walk(raw, ()), prov


def _field_names(model: type[BaseModel], loc) -> list[str]:
    """Valid keys of the sub-schema at ``loc`` (best effort, for 'did you mean')."""
    import typing

    cls: Any = model
    for part in loc:
        if isinstance(part, int):
            continue
        if not (isinstance(cls, type) and issubclass(cls, BaseModel)) or part not in cls.model_fields:
            return []
        ann = cls.model_fields[part].annotation
        for _ in range(3):  # unwrap list[X], X | None, tuple[X, ...]
            args = [a for a in typing.get_args(ann) if a is not type(None)]
            if isinstance(ann, type) and issubclass(ann, BaseModel):
                break
            if not args:
                break
            ann = args[0]
        cls = ann
    if isinstance(cls, type) and issubclass(cls, BaseModel):
        return [f.alias or n for n, f in cls.model_fields.items()]
    return []


def _field_info(model: type[BaseModel], loc):
    import typing

    cls: Any = model
    info = None
    for part in loc:
        if isinstance(part, int):
            continue
        if not (isinstance(cls, type) and issubclass(cls, BaseModel)) or part not in cls.model_fields:
            return None
        info = cls.model_fields[part]
        ann = info.annotation
        for _ in range(3):
            if isinstance(ann, type) and issubclass(ann, BaseModel):
                break
            args = [a for a in typing.get_args(ann) if a is not type(None)]
            if not args:
                break
            ann = args[0]
        cls = ann
    return info


def _expected(model, loc) -> str:
    info = _field_info(model, loc)
    if info is None:
        return ""
    unit = (info.json_schema_extra or {}).get("unit") if isinstance(info.json_schema_extra, dict) else None
    parts = []
    if info.description:
        parts.append(info.description)
    if unit:
        from raildyn.units import dimension_name

        parts.append(f"a {dimension_name(unit)} in {unit} or a string with a unit")
    bounds = []
    for meta in info.metadata:
        for attr, sym in (("gt", ">"), ("ge", ">="), ("lt", "<"), ("le", "<=")):
            b = getattr(meta, attr, None)
            if b is not None:
                bounds.append(f"{sym} {b:g}" + (f" {unit}" if unit else ""))
    if bounds:
        parts.append("allowed: " + ", ".join(bounds))
    return "; ".join(parts)


def _format_errors(model: type[BaseModel], err: ValidationError, raw: dict) -> list[str]:
    out = []
    for e in err.errors():
        loc = e["loc"]
        key = _dotted(loc)
        kind = e["type"]
        if kind == "missing":
            exp = _expected(model, loc)
            out.append(f"missing key '{key}'" + (f" ({exp})" if exp else ""))
        elif kind == "extra_forbidden":
            valid = _field_names(model, loc[:-1])
            close = difflib.get_close_matches(str(loc[-1]), valid, n=1, cutoff=0.5)
            hint = f"; did you mean '{_dotted((*loc[:-1], close[0]))}'?" if close else ""
            allowed = f" (allowed here: {', '.join(valid)})" if valid and not close else ""
            out.append(f"unknown key '{key}'{hint}{allowed}")
        else:
            given = e.get("input")
            if _is_leaf_table(given):
                given = given["value"]
            msg = e["msg"].removeprefix("Value error, ")
            if isinstance(given, dict):  # a check across the keys of a table: its message names them
                out.append(f"table '{key}': {msg}" if key else msg)
                continue
            exp = _expected(model, loc)
            out.append(f"key '{key}': given {given!r}: {msg}" + (f" (expected {exp})" if exp else ""))
    return out


@dataclass(frozen=True)
class ParameterSet:
    """A validated parameter set.

    Attributes
    ----------
    schema : str
        Name of the schema the file declares (``schema = ...``).
    values : pydantic model
        The validated values, SI floats (``p.values.suspension.stiffness``).
    raw : dict
        The file's content as written (units and provenance kept), used by :meth:`to_toml`.
    provenance : dict
        Dotted key -> source string (``None`` where the file gives none).
    warnings : tuple of str
        Values that are possible but unusual for their quantity (also issued as :class:`ParameterWarning`).
    source : str
        Where the set came from (file path or ``bundled:<name>``).
    """

    schema: str
    values: Any
    raw: dict
    provenance: dict = field(repr=False)
    source: str = ""
    name: str = ""
    warnings: tuple = field(default=(), repr=False, compare=False)

    @property
    def description(self) -> str:
        return self.raw.get("description", "")

    def __getattr__(self, item):
        # delegate p.body -> p.values.body for convenience
        if item.startswith("_") or item in ("values",):
            raise AttributeError(item)
        return getattr(self.values, item)

    def get(self, path: str):
        """Value at a dotted path, SI (``"suspension.stiffness"``, ``"supports.0.k"``)."""
        obj: Any = self.values
        for part in path.split("."):
            try:
                obj = obj[int(part)] if part.isdigit() else getattr(obj, part)
            except (AttributeError, IndexError, KeyError):
                raise KeyError(f"{self.source}: no parameter '{path}' (stopped at '{part}')") from None
        return obj

    def with_values(self, changes: dict[str, Any], *, source: str = "user: set by with_values") -> ParameterSet:
        """A new, validated set with ``{"dotted.path": value}`` changed (values may carry units)."""
        raw = copy.deepcopy(self.raw)
        for path, value in changes.items():
            parts = [int(p) if p.isdigit() else p for p in path.split(".")]
            if len(parts) > 1 and parts[-1] in ("value", "source", "note"):
                leaf = raw
                for part in parts[:-1]:
                    try:
                        leaf = leaf[part]
                    except (KeyError, IndexError, TypeError):
                        leaf = None
                        break
                if _is_leaf_table(leaf) or (leaf is not None and not isinstance(leaf, dict | list)):
                    if parts[-1] != "value":
                        raise ParameterError(self.source, [
                            f"cannot set '{path}': set the value ('{_dotted(parts[:-1])}'); its source is "
                            f"recorded for you ({source!r})"])
                    parts = parts[:-1]  # "k.value" means the value of k; the provenance is replaced too
                    path = _dotted(parts)
            node: Any = raw
            for i, part in enumerate(parts[:-1]):
                try:
                    node = node[part]
                except (KeyError, IndexError, TypeError):
                    if isinstance(part, str) and isinstance(node, dict):
                        node[part] = {}
                        node = node[part]
                    else:
                        raise ParameterError(
                            self.source, [f"cannot set '{path}': '{_dotted(parts[: i + 1])}' does not exist"]
                        ) from None
            last = parts[-1]
            old = node.get(last) if isinstance(node, dict) else None
            if hasattr(value, "magnitude") and hasattr(value, "units"):  # pint quantity
                value = f"{value.magnitude!r} {value.units:~}"
            new = {"value": value, "source": source}
            if _is_leaf_table(old) and "note" in old:
                new["note"] = old["note"]
            try:
                node[last] = new
            except (IndexError, TypeError):
                raise ParameterError(self.source, [f"cannot set '{path}'"]) from None
        return _build(raw, self.source, name=self.name)

    def part(self, key: str) -> ParameterSet:
        """The sub-table ``key`` as a parameter set of its own schema (a schema's ``PARTS``, e.g.
        ``params.load("lhb_coach").part("lateral")``, the coach's ``bogie_vehicle_lateral`` set)."""
        parts = getattr(self.values, "_parts", None) or {}
        if key not in parts:
            have = ", ".join(parts) or "none"
            raise KeyError(f"{self.source}: no part {key!r} (schema {self.schema!r} has parts: {have})")
        return parts[key]

    def to_dict(self) -> dict:
        """The raw content (units and provenance as written)."""
        return copy.deepcopy(self.raw)

    def to_toml(self) -> str:
        """TOML text that :func:`loads` reads back into an equal set."""
        return tomli_w.dumps(self.raw)

    def save(self, path) -> Path:
        """Write :meth:`to_toml` to ``path`` atomically."""
        from raildyn.results import atomic_write_text

        return atomic_write_text(Path(path), self.to_toml())

    def missing_provenance(self) -> list[str]:
        """Dotted keys without a ``source`` or whose source does not start with a known kind."""
        bad = []
        for k, s in self.provenance.items():
            if not s or s.split(":")[0].strip() not in SOURCE_KINDS:
                bad.append(k)
        return [k for k in bad if k.split(".")[0] not in META_KEYS]

    def __eq__(self, other):
        if not isinstance(other, ParameterSet):
            return NotImplemented
        return self.schema == other.schema and self.values == other.values

    def __hash__(self):
        return hash(self.to_toml())


def _build(raw: dict, source: str, name: str = "") -> ParameterSet:
    _discover()
    problems: list[str] = []
    if not isinstance(raw.get("schema"), str):
        known = ", ".join(sorted(REGISTRY))
        raise ParameterError(source, [f"missing key 'schema' (the model family, one of: {known})"])
    schema_name = raw["schema"]
    if schema_name not in REGISTRY:
        close = difflib.get_close_matches(schema_name, list(REGISTRY), n=1)
        hint = f"; did you mean '{close[0]}'?" if close else ""
        raise ParameterError(
            source, [f"key 'schema': unknown schema {schema_name!r}{hint} (known: {', '.join(sorted(REGISTRY))})"]
        )
    model = REGISTRY[schema_name]
    body = {k: v for k, v in raw.items() if k not in META_KEYS}
    plain, prov = _strip(body)
    try:
        values = model.model_validate(plain)
    except ValidationError as err:
        problems.extend(_format_errors(model, err, plain))
        values = None
    if problems:
        raise ParameterError(source, problems)
    unusual = tuple(unusual_values(values))
    if unusual:
        import warnings

        for msg in unusual:
            warnings.warn(ParameterWarning(f"{source}: {msg}"), stacklevel=3)
    # parts: sub-tables that are parameter sets of a schema of their own (e.g. the [lateral] block of
    # lhb_coach, a bogie_vehicle_lateral set), built with their units and provenance (ParameterSet.part)
    for key, part_schema in getattr(model, "PARTS", {}).items():
        if isinstance(body.get(key), dict):
            sub = {"schema": part_schema, **{k: raw[k] for k in ("references", "case") if k in raw},
                   "description": f"the [{key}] block of {source}", **body[key]}
            values._parts[key] = _build(sub, f"{source} [{key}]", name=f"{name}.{key}" if name else key)
    return ParameterSet(schema=schema_name, values=values, raw=raw, provenance=prov, source=source, name=name,
                        warnings=unusual)


#: bundled names kept as deprecated aliases (one file per vehicle, issue 13): name -> (set, part), ``part`` None
#: when the old name was the same vehicle as ``set`` as a whole, else the name of the part (a sub-table that is a
#: set of its own schema). ``bogie_coach`` was the seed 003 coach of ``coach003`` with the carbody's centre of
#: mass assumed at 1.80 m above rail instead of the 2.162 m derived from the 17-DOF model's heights.
ALIASES = {"lhb_coach_lateral": ("lhb_coach", "lateral"), "bogie_coach": ("coach003", None)}


#: Deepest nesting of tables and lists a parameter file may have (the schemas need a handful of levels).
MAX_DEPTH = 16


def _depth_problem(raw) -> str | None:
    """A message if ``raw`` nests deeper than :data:`MAX_DEPTH` (checked without recursion)."""
    stack = [(raw, 0, "")]
    while stack:
        v, d, path = stack.pop()
        if d > MAX_DEPTH:
            return (f"key '{path.lstrip('.') or '(top)'}': tables and lists nested more than {MAX_DEPTH} levels deep "
                    "(a parameter file has a few levels: [section] key = value)")
        if isinstance(v, dict):
            stack.extend((x, d + 1, f"{path}.{k}") for k, x in v.items())
        elif isinstance(v, list):
            stack.extend((x, d + 1, f"{path}.{i}") for i, x in enumerate(v))
    return None


def read_toml_text(text: str, source: str, error=None) -> dict:
    """Parse TOML ``text`` into a dict, turning every failure into ``error(source, [message])``.

    Catches bad TOML, nesting too deep for the parser (:data:`MAX_DEPTH` is also enforced) and anything that is
    not a string. Shared by parameter files and sweep files; the result is plain data (TOML cannot hold code).
    """
    error = error or ParameterError
    if not isinstance(text, str):
        raise error(source, [f"expected TOML text, got {type(text).__name__}"])
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise error(source, [f"not valid TOML: {exc}"]) from None
    except RecursionError:
        raise error(source, [f"tables or arrays nested too deeply to read (a parameter file has at most "
                             f"{MAX_DEPTH} levels)"]) from None
    why = _depth_problem(raw)
    if why:
        raise error(source, [why])
    return raw


def read_text_file(path, error=None) -> str:
    """The text of a UTF-8 file, or ``error(path, [message])`` saying why it cannot be read as text."""
    error = error or ParameterError
    p = Path(path)
    if p.is_dir():
        raise error(str(p), ["is a folder, not a file (give a .toml file)"])
    if not p.is_file():
        raise error(str(p), ["file not found"])
    try:
        data = p.read_bytes()
    except OSError as exc:
        raise error(str(p), [f"cannot read the file ({exc.strerror or exc})"]) from None
    if b"\x00" in data[:8192]:
        raise error(str(p), ["not a text file (it holds binary data); a parameter file is TOML text"])
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise error(str(p), [f"not UTF-8 text (byte 0x{data[exc.start]:02x} at position {exc.start}); save the file "
                             "as UTF-8 TOML"]) from None


def loads(text: str, source: str = "<string>", name: str = "") -> ParameterSet:
    """Read a parameter set from TOML text.

    A parameter file is data only: TOML holds numbers, strings, tables and lists, and nothing in it is imported
    or executed (the ``schema`` key picks one of the registered schemas by name).
    """
    raw = read_toml_text(text, source)
    return _build(raw, source, name=name)


def _user_stacklevel() -> int:
    """The ``stacklevel`` of a warning issued in :func:`load` that points at the first caller outside raildyn
    (``assemble("old_name")`` in a script: the script's line, so that Python's default filters show it)."""
    import sys

    frame, level = sys._getframe(2), 2  # the caller of load()
    while frame is not None and frame.f_globals.get("__name__", "").partition(".")[0] == "raildyn":
        frame, level = frame.f_back, level + 1
    return level


def load(name_or_path) -> ParameterSet:
    """Load a bundled parameter set by name (see :func:`available`) or a TOML file by path."""
    if isinstance(name_or_path, ParameterSet):
        return name_or_path
    p = Path(name_or_path)
    if p.suffix == ".toml" or p.exists() or "/" in str(name_or_path):
        return loads(read_text_file(p), source=str(p), name=p.stem)
    name = str(name_or_path)
    res = _bundled_dir() / f"{name}.toml"
    if not res.is_file() and name in ALIASES:
        import warnings

        owner, key = ALIASES[name]
        if key is None:
            warnings.warn(f"the bundled parameter set {name!r} is the same vehicle as {owner!r} (one file per "
                          f"vehicle, {owner}.toml); params.load({name!r}) returns params.load({owner!r}), use that "
                          "instead", DeprecationWarning, stacklevel=_user_stacklevel())
            return load(owner)
        warnings.warn(f"the bundled parameter set {name!r} is now the [{key}] block of {owner!r} (one file per "
                      f"vehicle, {owner}.toml); params.load({name!r}) returns params.load({owner!r}).part({key!r}), "
                      "use that instead", DeprecationWarning, stacklevel=_user_stacklevel())
        return load(owner).part(key)
    if not res.is_file():
        names = available()
        close = difflib.get_close_matches(name, names, n=1)
        hint = f"did you mean '{close[0]}'? " if close else ""
        raise ParameterError(
            f"bundled:{name}",
            [f"no bundled parameter set {name!r}; {hint}available: {', '.join(names)} "
             "(or give a path to a .toml file)"],
        )
    return loads(res.read_text(encoding="utf-8"), source=f"bundled:{name}", name=name)
