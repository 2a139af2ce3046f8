"""The robot's vocabulary for one scene (PARSEC Sec. III): parameter types, their
values, the constraint functions over them, and the parameterised constraints.

Notation follows the paper: S̄ are the parameter types, P maps each type to its valid
values, C̄ are the constraint functions, and every element d of the working
dictionary D = S̄ ∪ P carries exact-match words E and WordNet similarity words N.
A domain is loaded from a YAML file (see ``scenarios/domains/kitchen.yaml`` for the
documented format).
"""

from __future__ import annotations

import re
import string
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from parsec_tui.core.units import LIFTED_UNITS, PLAUSIBLE_MAX, format_quantity
from parsec_tui.yamlio import Doc, FileError, load_yaml

# The predicate families the planner can encode (planning/constraints.py implements each;
# a test keeps the two lists equal). A domain function must name one of them.
DEFAULT_ACTION = "the motion"  # {action} when no scenario names its skill's main motion
PREDICATE_FAMILIES = ("upright", "above", "below", "min_distance", "max_distance", "max_speed")


@dataclass(frozen=True)
class ParamValue:
    """One element of P: a grounded value (``cup``) or a lifted identifier (``distance``)."""

    name: str
    type: str
    label: str
    exact: frozenset[str]
    similar: tuple[str, ...]
    part_of: str | None = None  # a value of the same type this one is a part of (alex_head -> alex)


@dataclass(frozen=True)
class ParamType:
    """One element of S̄: a discrete type (objects) or a lifted quantity (distance)."""

    name: str
    kind: str  # "discrete" | "lifted"
    noun: str
    exact: frozenset[str]
    similar: tuple[str, ...]
    values: tuple[str, ...]  # value names; a lifted type has exactly one, itself
    unit: str | None = None
    phrase: str | None = None
    max_value: float | None = None  # lifted only: the largest plausible value, in ``unit``

    @property
    def lifted(self) -> bool:
        return self.kind == "lifted"

    def implausible(self, value: float) -> str | None:
        """Why ``value`` (SI, in ``unit``) cannot be meant, in words; None when it can."""
        if not self.lifted:
            return None
        if not value > 0 or value != value:
            return "it has to be greater than zero"
        top = self.max_value if self.max_value is not None else PLAUSIBLE_MAX.get(self.unit or "")
        if top is not None and value > top:
            return (f"{format_quantity(self.unit or '', value)} is more than any {self.name} "
                    f"that means something here (at most {format_quantity(self.unit or '', top)})")
        return None


@dataclass(frozen=True)
class ConstraintFunction:
    """One constraint variant of C̄: a predicate family over typed parameters."""

    name: str
    params: tuple[str, ...]
    question: str
    render_template: str
    followup: str | None = None
    symmetric: bool = False
    # Its quantity is the motion of one argument's reference point (top speed), not that
    # thing's shape or place: on points the motion carries rigidly together (a held thing
    # and the hand holding it) it is one quantity, up to the hand's turn over the few
    # centimetres between them, so one fix (core.grounding.one_fix).
    point_motion: bool = False
    # A bound on a whole holds for each of its parts the same way (``part_of``): the distance
    # between two shapes is the least over their parts, so a minimum from Alex is one from
    # Alex's head too (core.grounding.gives).
    whole_bounds_parts: bool = False
    exact: frozenset[str] = frozenset()
    similar: tuple[str, ...] = ()

    @property
    def variant(self) -> str:
        return f"{self.name}({', '.join(self.params)})"


@dataclass(frozen=True)
class Constraint:
    """A fully parameterised constraint: a leaf of the PARSEC tree.

    ``args`` holds value names in the predicate's argument order; a lifted argument
    holds its type name until the user gives a value, which lands in ``lifted``
    (SI units, keyed by lifted type).
    """

    function: ConstraintFunction
    args: tuple[str, ...]
    lifted: tuple[tuple[str, float], ...] = ()

    @property
    def name(self) -> str:
        return self.function.name

    @property
    def key(self) -> str:
        """Identity of the leaf, independent of lifted values."""
        return f"{self.function.name}({', '.join(self.args)})"

    @property
    def parameters(self) -> frozenset[str]:
        """The node's parameter set V (as a set, the way tree nodes compare)."""
        return frozenset(self.args)

    def lifted_types(self, domain: "Domain") -> list[str]:
        return [t for t in self.function.params if domain.types[t].lifted]

    def value(self, lifted_type: str) -> float | None:
        return dict(self.lifted).get(lifted_type)

    def with_value(self, lifted_type: str, value: float) -> "Constraint":
        values = dict(self.lifted)
        values[lifted_type] = float(value)
        return Constraint(self.function, self.args, tuple(sorted(values.items())))

    def is_resolved(self, domain: "Domain") -> bool:
        return all(self.value(t) is not None for t in self.lifted_types(domain))

    def _labels(self, domain: "Domain") -> list[str]:
        labels = []
        for arg, ptype in zip(self.args, self.function.params):
            t = domain.types[ptype]
            if t.lifted:
                v = self.value(ptype)
                labels.append(format_quantity(t.unit or "", v) if v is not None else (t.phrase or t.noun))
            else:
                labels.append(domain.values[arg].label)
        things = [i for i, p in enumerate(self.function.params) if not domain.types[p].lifted]
        for i, label in zip(things, self.in_words_order(domain, [labels[i] for i in things])):
            labels[i] = label
        return labels

    def in_words_order(self, domain: "Domain", things: list) -> list:
        """``things`` (one per non-lifted argument, in argument order) in the order words name
        them: a symmetric predicate names the scenario's held thing first (``Domain.figure``),
        the thing that moves, wherever the domain's value order put it. Words only: the key and
        the argument order stay the domain's."""
        if (self.function.symmetric and domain.figure is not None and len(things) == 2
                and [a for a, p in zip(self.args, self.function.params)
                     if not domain.types[p].lifted][1:] == [domain.figure]):
            return [things[1], things[0]]
        return list(things)

    def question(self, domain: "Domain") -> str:
        return _capitalise(self.function.question.format(*self._labels(domain), action=domain.action))

    def followup(self, domain: "Domain") -> str:
        template = self.function.followup or "What value should I use?"
        return _capitalise(template.format(*self._labels(domain), action=domain.action))

    def render(self, domain: "Domain") -> str:
        return self.function.render_template.format(*self._labels(domain), action=domain.action)

    def to_json(self) -> dict[str, Any]:
        return {"key": self.key, "function": self.function.name, "args": list(self.args),
                "values": dict(self.lifted)}


# How the planner uses a constraint: "bound" (must hold) or "cost" (preferred, traded off).
MODES = ("bound", "cost")


@dataclass(frozen=True)
class ActiveConstraint:
    """A constraint added to the skill, and how the planner should use it. The one type
    for it everywhere: the repair session, the planner, scripts and the TUI."""

    constraint: Constraint
    mode: str = "bound"

    def __post_init__(self):
        if self.mode not in MODES:
            raise ValueError(f"mode must be one of {MODES}, not {self.mode!r}")

    @property
    def key(self) -> str:
        return self.constraint.key


def _capitalise(text: str) -> str:
    return text[:1].upper() + text[1:]


@dataclass
class Domain:
    """The working dictionary D = S̄ ∪ P plus the constraint functions C̄."""

    name: str
    types: dict[str, ParamType]
    values: dict[str, ParamValue]
    functions: list[ConstraintFunction]
    path: Path | None = None
    _constraints: dict[str, Constraint] = field(default_factory=dict, repr=False)
    source: Doc | None = field(default=None, repr=False, compare=False)  # the file, for errors
    similar_fields: dict[str, str] = field(default_factory=dict, repr=False, compare=False)
    # What ``{action}`` says in a template: the scenario's name for its skill's main motion
    # ("the pour", "the carry"), so one domain serves pouring and carrying scenarios alike.
    action: str = DEFAULT_ACTION
    # The scenario's held thing: a symmetric predicate's words name it first, as the thing that
    # moves ("keep the sponge within 10 cm of the table", not "keep the table within 10 cm of
    # the sponge"); the constraint, its key and its argument order stay the domain's.
    figure: str | None = None

    def similar_error(self, element: str, message: str) -> FileError:
        """A FileError at the ``similar`` list of ``element`` (file, line, field when known)."""
        where = self.similar_fields.get(element, "")
        if self.source is not None:
            return self.source.error(where, message)
        return FileError(self.path or "<domain>", message, None, where or None)

    def element(self, name: str) -> ParamType | ParamValue:
        """An element of D by name: a value first (lifted values share their type's name)."""
        return self.values.get(name) or self.types[name]

    def elements(self) -> list[ParamType | ParamValue]:
        """Every element of D that carries E and N words: types and discrete values."""
        out: list[ParamType | ParamValue] = list(self.types.values())
        out += [v for v in self.values.values() if not self.types[v.type].lifted]
        return out

    def type_of(self, value_name: str) -> ParamType:
        return self.types[self.values[value_name].type]

    def constraint(self, spec: str) -> Constraint:
        """Parse ``"min_distance(arm, alex, distance)"`` into a leaf constraint."""
        m = re.fullmatch(r"\s*([A-Za-z_]\w*)\s*\(([^()]*)\)\s*", spec)
        if not m:
            raise ValueError(f"'{spec}' is not of the form name(arg, arg, ...)")
        name, args = m.group(1), tuple(a.strip() for a in m.group(2).split(",") if a.strip())
        for arg in args:
            if arg not in self.values:
                raise ValueError(f"'{arg}' in '{spec}' is not a value of the domain")
        fn = self._variant(name, args)
        if fn is not None and fn.symmetric:
            # one leaf per unordered pair: the tree keeps the arguments in the domain's value
            # order, so "max_distance(sponge, table, d)" is its leaf "max_distance(table, sponge, d)"
            # (written the other way, an intended fix matched no leaf and was never found)
            ordered = tuple(sorted(args, key=self.value_order()))
            same = self._variant(name, ordered)
            if same is not None and same.symmetric:
                fn, args = same, ordered
        if fn is not None:
            return Constraint(fn, args)
        names = sorted({fn.variant for fn in self.functions if fn.name == name})
        if not names:
            raise ValueError(f"'{name}' is not a constraint function of the domain")
        raise ValueError(f"'{spec}' matches no variant of {name}: {', '.join(names)}")

    def related_things(self, names) -> set[str]:
        """``names``, their parts and their wholes (one level of parts: alex, alex_head,
        alex_hands; the arm and its gripper): what a mention of one of them is about. A
        name the domain does not hold stays itself."""
        names = set(names)
        out = set(names)
        for name, value in self.values.items():
            if value.part_of in names:
                out.add(name)
            if name in names and value.part_of:
                out.add(value.part_of)
        return out

    def value_order(self):
        """Sort key of values in domain order (the order a person wrote them), not alphabetically."""
        index = {name: i for i, name in enumerate(self.values)}
        return lambda name: index[name]

    def _variant(self, name: str, args: tuple[str, ...]) -> ConstraintFunction | None:
        types = tuple(self.values[a].type for a in args)
        return next((fn for fn in self.functions if fn.name == name and fn.params == types), None)

    def vocabulary(self) -> set[str]:
        """Every word the domain knows (E words, labels, synset lemmas): for speech LMs."""
        words: set[str] = set()

        def add_text(text: str) -> None:
            for w in re.findall(r"[a-z']+", text.lower()):
                words.add(w.strip("'"))

        for el in self.elements():
            words.update(el.exact)
            for s in el.similar:
                add_text(s.split(".")[0].replace("_", " "))
            add_text(getattr(el, "label", "") or el.name.replace("_", " "))
        for t in self.types.values():
            add_text(t.noun)
            if t.phrase:
                add_text(t.phrase)
        for fn in self.functions:
            words.update(fn.exact)
            for template in (fn.question, fn.render_template, fn.followup or ""):
                add_text(re.sub(r"\{\w+\}", " ", template))
        words.discard("")
        return words


# ---------------------------------------------------------------- loading


def _words(doc: Doc, where: str, value: Any) -> frozenset[str]:
    if value is None:
        return frozenset()
    if not isinstance(value, list) or not all(isinstance(w, str) for w in value):
        raise doc.error(where, "expected a list of words, e.g. [cup, mug]")
    return frozenset(w.strip().lower() for w in value if w.strip())


def _similar(doc: Doc, where: str, value: Any) -> tuple[str, ...]:
    if value is None:
        return ()
    if not isinstance(value, list) or not all(isinstance(w, str) for w in value):
        raise doc.error(where, "expected a list of WordNet synsets or lemmas, e.g. [cup.n.01]")
    for w in value:
        if not re.fullmatch(r"[a-z_\-']+(\.[nvasr]\.\d\d)?", w):
            raise doc.error(where, f"'{w}' is neither a lemma nor a synset name like cup.n.01")
    return tuple(value)


def _text(doc: Doc, where: str, mapping: dict, key: str, required: bool = True) -> str | None:
    value = mapping.get(key)
    if value is None:
        if required:
            raise doc.error(where, f"missing '{key}'")
        return None
    if not isinstance(value, str):
        raise doc.error(f"{where}.{key}", "expected text")
    return value


def _flag(doc: Doc, where: str, value: Any) -> bool:
    if not isinstance(value, bool):  # bool("false") is True: only a real true/false will do
        raise doc.error(where, f"expected true or false, got {value!r}")
    return value


def _check_keys(doc: Doc, where: str, mapping: dict, allowed: set[str]) -> None:
    for key in mapping:
        if key not in allowed:
            raise doc.error(f"{where}.{key}" if where else key,
                            f"unknown field '{key}' (expected one of: {', '.join(sorted(allowed))})")


def _template(doc: Doc, where: str, template: str, arity: int) -> str:
    usage = f"template '{template}' may only use {{0}}..{{{arity - 1}}} and {{action}}"
    try:
        parts = list(string.Formatter().parse(template))
    except ValueError:  # "{0 upright", a lone "}"
        raise doc.error(where, f"{usage}, each brace closed (write {{{{ and }}}} for a literal brace)") from None
    fields = [f for _, f, _, _ in parts if f is not None]
    if any(f != "action" and (not f.isdigit() or int(f) >= arity) for f in fields):
        raise doc.error(where, usage)
    if any(spec or conv for _, f, spec, conv in parts if f is not None):
        # arguments are filled in as words ("the cup", "30 cm"): no number formats
        raise doc.error(where, f"{usage}, without a format such as ':.2f' or '!r'")
    return template


def _part_of(doc: Doc, where: str, value: Any, name: str, siblings: dict) -> str | None:
    """``part_of``: another value of the same type, itself a whole (one level of parts)."""
    if value is None:
        return None
    if not isinstance(value, str) or value not in siblings or value == name:
        others = ", ".join(k for k in siblings if k != name)
        raise doc.error(where, f"part_of must name another value of the same type ({others})")
    whole = siblings[value] or {}
    if isinstance(whole, dict) and whole.get("part_of"):
        raise doc.error(where, f"'{value}' is itself a part of '{whole['part_of']}'; name the whole")
    return value


def domain_from_doc(doc: Doc, prefix: str = "", families: tuple[str, ...] | None = None) -> Domain:
    """Build a Domain from parsed YAML; ``prefix`` is the field path of the domain in ``doc``.

    ``families``: the predicate families a function may name (a scenario passes the
    planner's, PREDICATE_FAMILIES); None accepts any name (the algorithm itself does not care)."""
    data = doc.data
    for part in filter(None, prefix.split(".")):
        data = data[part]
    at = (lambda f: f"{prefix}.{f}" if prefix else f)
    if not isinstance(data, dict):
        raise doc.error(prefix, "a domain must be a mapping with 'types' and 'functions'")
    _check_keys(doc, prefix, data, {"name", "types", "functions"})
    types_data = data.get("types")
    if not isinstance(types_data, dict) or not types_data:
        raise doc.error(at("types"), "expected a mapping of parameter types")
    types: dict[str, ParamType] = {}
    values: dict[str, ParamValue] = {}
    similar_fields: dict[str, str] = {}
    for tname, t in types_data.items():
        where = at(f"types.{tname}")
        if not isinstance(t, dict):
            raise doc.error(where, "expected a mapping")
        _check_keys(doc, where, t, {"kind", "noun", "unit", "phrase", "exact", "similar", "values", "max"})
        kind = t.get("kind", "discrete")
        if kind not in ("discrete", "lifted"):
            raise doc.error(f"{where}.kind", f"'{kind}' is not 'discrete' or 'lifted'")
        exact = _words(doc, f"{where}.exact", t.get("exact")) | {tname.lower()}
        similar = _similar(doc, f"{where}.similar", t.get("similar"))
        similar_fields[tname] = f"{where}.similar"
        noun = _text(doc, where, t, "noun", required=False) or tname
        if kind == "lifted":
            unit = t.get("unit")
            if unit not in LIFTED_UNITS:
                raise doc.error(f"{where}.unit", f"lifted types need a unit, one of {sorted(LIFTED_UNITS)}")
            if "values" in t:
                raise doc.error(f"{where}.values", "a lifted type has no listed values")
            top = t.get("max")
            if top is not None and (isinstance(top, bool) or not isinstance(top, (int, float))
                                    or not 0 < top < float("inf")):
                raise doc.error(f"{where}.max", f"expected a positive number in {unit}, got {top!r}")
            types[tname] = ParamType(tname, kind, noun, exact, similar, (tname,), unit,
                                     _text(doc, where, t, "phrase", required=False),
                                     float(top) if top is not None else None)
            values[tname] = ParamValue(tname, tname, noun, exact, similar)
            continue
        if "max" in t:
            raise doc.error(f"{where}.max", "only a lifted type has a largest value")
        vals = t.get("values")
        if not isinstance(vals, dict) or not vals:
            raise doc.error(f"{where}.values", "a discrete type needs a mapping of values")
        for vname, v in vals.items():
            vwhere = f"{where}.values.{vname}"
            v = v or {}
            if not isinstance(v, dict):
                raise doc.error(vwhere, "expected a mapping with label, exact, similar")
            _check_keys(doc, vwhere, v, {"label", "exact", "similar", "part_of"})
            similar_fields[vname] = f"{vwhere}.similar"
            if vname in values or vname in types_data:
                raise doc.error(vwhere, f"value name '{vname}' is used twice in the domain")
            values[vname] = ParamValue(
                vname, tname,
                _text(doc, vwhere, v, "label", required=False) or vname.replace("_", " "),
                _words(doc, f"{vwhere}.exact", v.get("exact")) | {vname.lower()},
                _similar(doc, f"{vwhere}.similar", v.get("similar")),
                _part_of(doc, f"{vwhere}.part_of", v.get("part_of"), vname, vals),
            )
        types[tname] = ParamType(tname, kind, noun, exact, similar, tuple(vals), None, None)

    funcs_data = data.get("functions")
    if not isinstance(funcs_data, list) or not funcs_data:
        raise doc.error(at("functions"), "expected a list of constraint functions")
    functions: list[ConstraintFunction] = []
    seen: set[str] = set()
    for i, f in enumerate(funcs_data):
        where = at(f"functions[{i}]")
        if not isinstance(f, dict):
            raise doc.error(where, "expected a mapping with name, params, question, render")
        _check_keys(doc, where, f, {"name", "params", "symmetric", "point_motion", "whole_bounds_parts", "question",
                                    "followup", "render", "exact", "similar"})
        name = _text(doc, where, f, "name")
        if families is not None and name not in families:
            raise doc.error(f"{where}.name", f"the planner has no predicate '{name}'; the families it can "
                                             f"plan with are {', '.join(families)}")
        params = f.get("params")
        if not isinstance(params, list) or not all(isinstance(p, str) for p in params) or not params:
            raise doc.error(f"{where}.params", "expected a list of one or more parameter types")
        for p in params:
            if p not in types:
                raise doc.error(f"{where}.params", f"'{p}' is not a type of this domain "
                                                  f"({', '.join(types)})")
        arity = len(params)
        lifted = [p for p in params if types[p].lifted]
        followup = _text(doc, where, f, "followup", required=False)
        if lifted and not followup:
            raise doc.error(where, f"has a lifted parameter ({lifted[0]}) so it needs a 'followup' question")
        fn = ConstraintFunction(
            name=name,
            params=tuple(params),
            question=_template(doc, f"{where}.question", _text(doc, where, f, "question"), arity),
            render_template=_template(doc, f"{where}.render", _text(doc, where, f, "render"), arity),
            followup=_template(doc, f"{where}.followup", followup, arity) if followup else None,
            symmetric=_flag(doc, f"{where}.symmetric", f.get("symmetric", False)),
            point_motion=_flag(doc, f"{where}.point_motion", f.get("point_motion", False)),
            whole_bounds_parts=_flag(doc, f"{where}.whole_bounds_parts", f.get("whole_bounds_parts", False)),
            exact=_words(doc, f"{where}.exact", f.get("exact")),
            similar=_similar(doc, f"{where}.similar", f.get("similar")),
        )
        if fn.variant in seen:
            raise doc.error(where, f"{fn.variant} is declared twice")
        seen.add(fn.variant)
        functions.append(fn)
    return Domain(str(data.get("name") or doc.path.stem), types, values, functions, doc.path,
                  source=doc, similar_fields=similar_fields)


def load_domain(path: str | Path, families: tuple[str, ...] | None = None) -> Domain:
    return domain_from_doc(extended_doc(load_yaml(path), Path(path), families), families=families)


EXTENDS_DEPTH = 4  # a domain may extend one that extends another, this deep at most


def domain_files(path: str | Path) -> list[Path]:
    """The domain file and every file it extends (what decides the domain)."""
    files, path = [], Path(path)
    while len(files) <= EXTENDS_DEPTH:
        files.append(path)
        extends = _extends(path)
        if extends is None:
            break
        path = shipped_or_beside(path, extends)
    return files


# (file, modification time, size) -> the file it extends: the caches' keys ask at every
# look-up, and parsing the kitchen domain to find that costs ~80 ms each time
_EXTENDS: dict[tuple[str, int, int], str | None] = {}


def shipped_domain(name: str) -> Path:
    """A shipped domain file by its name ("kitchen.yaml")."""
    from parsec_tui.resources import scenarios_dir

    return scenarios_dir() / "domains" / name


def shipped_or_beside(path: Path, name: str) -> Path:
    """The file a domain at ``path`` extends: beside it, else the shipped one of that name, so
    a domain kept outside the project extends ``kitchen.yaml`` as a shipped one does (as a
    scenario's ``domain:`` falls back to the shipped scenarios/)."""
    beside = path.parent / name
    return beside if beside.is_file() or not shipped_domain(name).is_file() else shipped_domain(name)


def _extends(path: Path) -> str | None:
    """The file a domain file extends (None: none, or it cannot be read), parsed once per
    version of the file."""
    try:
        st = path.stat()
        stamp: tuple[str, int, int] | None = (str(path.resolve()), st.st_mtime_ns, st.st_size)
    except OSError:
        stamp = None
    if stamp is not None and stamp in _EXTENDS:
        return _EXTENDS[stamp]
    try:
        data = load_yaml(path).data
    except FileError:
        extends = None
    else:
        extends = data["extends"] if isinstance(data, dict) and isinstance(data.get("extends"), str) else None
    if stamp is not None:
        _EXTENDS[stamp] = extends
    return extends


def extended_doc(doc: Doc, path: Path, families: tuple[str, ...] | None = None, depth: int = 0) -> Doc:
    """A domain written as another plus values (``extends: kitchen.yaml`` and
    ``add_values: {objects: {shelf: {label: ..., exact: [...]}}}``), merged into one.

    A scenario that needs a thing the kitchen lacks (a shelf) extends it instead of
    copying it, so the kitchen's words stay in one place. The base is checked on its
    own first (its errors name its own file and lines); an error in an added value names
    this file's line."""
    data = doc.data
    if not (isinstance(data, dict) and "extends" in data):
        return doc
    _check_keys(doc, "", data, {"name", "extends", "add_values"})
    base_name = data["extends"]
    if not isinstance(base_name, str) or not base_name.strip():
        raise doc.error("extends", "expected the path of the domain file this one extends")
    base_path = shipped_or_beside(path, base_name)
    if not base_path.is_file():
        raise doc.error("extends", f"no domain file at '{base_name}' (looked for {path.parent / base_name}, "
                                   f"beside this file, and for {shipped_domain(base_name)}, the shipped domains)")
    if depth >= EXTENDS_DEPTH:
        raise doc.error("extends", f"domains extend each other more than {EXTENDS_DEPTH} deep (a loop?)")
    base = extended_doc(load_yaml(base_path), base_path, families, depth + 1)
    domain_from_doc(base, families=families)
    import copy

    merged = copy.deepcopy(base.data)
    merged["name"] = data.get("name") or f"{merged.get('name', 'domain')}+"
    lines = {"": doc.lines.get("", 1), "name": doc.lines.get("name", doc.lines.get("", 1))}
    add = data.get("add_values") or {}
    if not isinstance(add, dict):
        raise doc.error("add_values", "expected a mapping of type name -> {value name: {label, exact, similar}}")
    for tname, vals in add.items():
        where = f"add_values.{tname}"
        t = merged["types"].get(tname)
        if t is None or t.get("kind", "discrete") != "discrete":
            known = ", ".join(n for n, v in merged["types"].items() if v.get("kind", "discrete") == "discrete")
            raise doc.error(where, f"'{tname}' is not a discrete type of {base_name} (there are: {known})")
        if not isinstance(vals, dict) or not vals:
            raise doc.error(where, "expected a mapping of value name -> {label, exact, similar}")
        for vname, spec in vals.items():
            if vname in t["values"]:
                raise doc.error(f"{where}.{vname}", f"'{vname}' is already a value of {base_name}")
            t["values"][vname] = spec
    # this file's lines for what it added; the rest was checked with the base's own lines
    for key, line in doc.lines.items():
        if key.startswith("add_values."):
            tname, _, rest = key.removeprefix("add_values.").partition(".")
            lines[f"types.{tname}.values" + (f".{rest}" if rest else "")] = line
    return Doc(path, merged, lines)


__all__ = [
    "MODES", "ActiveConstraint", "Constraint", "ConstraintFunction", "Domain", "FileError", "ParamType", "ParamValue",
    "domain_from_doc", "load_domain",
]
