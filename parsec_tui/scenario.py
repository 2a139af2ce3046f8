"""Scenario files: one faulty skill, its scene, its domain and the fix it needs.

The fields every driver needs are read here (no Drake):

    name: handoff                       # short id
    title: Hand the cup to Alex         # one line shown to the user
    description: ...                    # what the robot does and how it fails
    domain: domains/kitchen.yaml        # the vocabulary (relative to this file, else to the shipped scenarios/)
    intended:                           # the fix a truthful simulated user asks for
      - constraint: upright(cup, angle)
        values: {angle: 20 deg}         # lifted values, with units (deg, cm, m, m/s, ...)
    example_explanation: keep the cup upright

The planning sections (``scene``, ``skill``, ``intent``) are validated by
``parsec_tui.planning`` from ``Scenario.doc``, so their errors carry line numbers too.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

from parsec_tui.core.domain import PREDICATE_FAMILIES, Constraint, Domain, domain_from_doc, load_domain
from parsec_tui.core.units import FILE_EXAMPLES, file_value
from parsec_tui.resources import scenarios_dir
from parsec_tui.errors import NotAScenarioError
from parsec_tui.yamlio import Doc, FileError, load_yaml

COMMON_FIELDS = {"name", "title", "description", "domain", "intended", "example_explanation",
                 "failure_summary"}
PLANNING_FIELDS = {"scene", "skill", "intent", "planner"}
SCENARIO_DIR = scenarios_dir()

# How questions name a skill's main motion (its action_segment) when the file does not
# say (skill.action_name): by the skill's kind; any other kind is "the motion".
ACTION_NAMES = {"pour": "the pour", "handoff": "the handover", "carry": "the carry", "move": "the move",
                "place": "the placing", "clear": "the clearing", "wipe": "the wipe"}


@dataclass
class Scenario:
    name: str
    title: str
    description: str
    domain: Domain
    intended: list[Constraint]
    example_explanation: str
    path: Path
    doc: Doc = field(repr=False)
    failure_summary: str = ""
    domain_path: Path | None = None  # the domain file (None: inline in the scenario)


def _held(data: dict) -> str | None:
    """The scene's held thing (``scene.held.object``) when the file names one: its words come
    first in a symmetric predicate's (Domain.figure). The scene's own checks say what is wrong."""
    scene = data.get("scene")
    held = scene.get("held") if isinstance(scene, dict) else None
    name = held.get("object") if isinstance(held, dict) else None
    return name if isinstance(name, str) else None


def _action_name(doc: Doc, skill, default: str) -> str:
    """``{action}`` in the domain's texts: skill.action_name, else a name for skill.kind."""
    if not isinstance(skill, dict):
        return default  # planning validates the skill section, with its line
    name = skill.get("action_name")
    if name is None:
        return ACTION_NAMES.get(str(skill.get("kind", "move")).strip().lower(), default)
    if not isinstance(name, str) or not name.strip():
        raise doc.error("skill.action_name", "expected a few words naming the main motion, e.g. 'the carry'")
    return " ".join(name.split())


def resolve_path(path: str | Path) -> Path:
    """A scenario by path, or by name from the project's scenarios/ ("handoff")."""
    p = Path(path)
    if p.exists():
        return p
    for candidate in (SCENARIO_DIR / p, SCENARIO_DIR / f"{p}.yaml"):
        if candidate.exists():
            return candidate
    known = ", ".join(sorted(x.stem for x in SCENARIO_DIR.glob("*.yaml")))
    raise FileError(p, f"no such scenario file (the project's scenarios: {known})")


def load_scenario(path: str | Path) -> Scenario:
    path = resolve_path(path)
    doc = load_yaml(path)
    data = doc.data
    if not isinstance(data, dict):
        raise doc.error("", "a scenario must be a mapping of fields (name, title, domain, ...)")
    domain_keys = set(data) & {"types", "functions", "extends", "add_values"}
    if domain_keys and not set(data) & (PLANNING_FIELDS | {"domain", "intended"}):
        raise NotAScenarioError(path, f"this is a domain file (it has '{sorted(domain_keys)[0]}'), not a "
                                      "scenario; a scenario names it in its 'domain:' field")
    for key in data:
        if key not in COMMON_FIELDS | PLANNING_FIELDS:
            raise doc.error(key, f"unknown field '{key}' (expected: "
                                 f"{', '.join(sorted(COMMON_FIELDS | PLANNING_FIELDS))})")
    for key in ("name", "title", "domain"):
        if key not in data:
            raise doc.error("", f"missing field '{key}'")
        if data[key] is None or (isinstance(data[key], str) and not data[key].strip()):
            raise doc.error(key, f"'{key}' is empty; it is required")
    domain_field = data["domain"]
    domain_path = None
    if isinstance(domain_field, str):
        domain_path = path.parent / domain_field
        if not domain_path.is_file():
            # a scenario kept anywhere may name a shipped domain as the shipped ones do
            shipped = scenarios_dir() / domain_field
            if not shipped.is_file():
                raise doc.error("domain", f"no domain file at '{domain_field}' (looked for {domain_path}, "
                                          f"relative to this scenario file, and for {shipped}, the shipped "
                                          "domains)")
            domain_path = shipped
        domain = load_domain(domain_path, families=PREDICATE_FAMILIES)
    elif isinstance(domain_field, dict):
        domain = domain_from_doc(doc, "domain", families=PREDICATE_FAMILIES)
    else:
        raise doc.error("domain", "expected a path to a domain file or an inline domain mapping")

    intended: list[Constraint] = []
    items = data.get("intended") or []
    if not isinstance(items, list):
        raise doc.error("intended", "expected a list of {constraint: ..., values: {...}}")
    for i, item in enumerate(items):
        where = f"intended[{i}]"
        if isinstance(item, str):
            item = {"constraint": item}
        if not isinstance(item, dict) or "constraint" not in item:
            raise doc.error(where, "expected {constraint: name(arg, ...), values: {type: value}}")
        unknown = sorted(set(item) - {"constraint", "values"})
        if unknown:
            # e.g. `during:`, which an intent check takes but a constraint does not: it holds
            # over its predicate's own segment (above: the action; the others: the whole motion)
            raise doc.error(f"{where}.{unknown[0]}", f"unknown field '{unknown[0]}' (an intended entry has "
                                                     "'constraint' and 'values'; it holds over its predicate's "
                                                     "own segment)")
        try:
            constraint = domain.constraint(str(item["constraint"]))
        except ValueError as exc:
            raise doc.error(f"{where}.constraint", str(exc)) from None
        values = item.get("values") or {}
        if not isinstance(values, dict):
            raise doc.error(f"{where}.values", "expected a mapping like {distance: 30 cm}")
        for lifted_type, raw in values.items():
            if lifted_type not in constraint.lifted_types(domain):
                raise doc.error(f"{where}.values.{lifted_type}",
                                f"{constraint.key} has no lifted parameter '{lifted_type}'")
            try:
                value = file_value(raw, domain.types[lifted_type].unit)
            except ValueError as exc:
                raise doc.error(f"{where}.values.{lifted_type}", str(exc)) from None
            if not value > 0:  # the dialogue takes only positive values from a user
                raise doc.error(f"{where}.values.{lifted_type}",
                                f"'{raw}' must be greater than zero (e.g. {lifted_type}: "
                                f"{FILE_EXAMPLES.get(domain.types[lifted_type].unit, '1')})")
            why = domain.types[lifted_type].implausible(value)
            if why:
                raise doc.error(f"{where}.values.{lifted_type}", f"'{raw}' cannot be meant: {why}")
            constraint = constraint.with_value(lifted_type, value)
        missing = [t for t in constraint.lifted_types(domain) if constraint.value(t) is None]
        if missing:
            raise doc.error(where, f"needs a value for {', '.join(missing)} (e.g. values: {{{missing[0]}: ...}})")
        intended.append(constraint)

    def text(key: str) -> str:
        value = data.get(key, "")
        if value is None:
            return ""
        if not isinstance(value, str):
            raise doc.error(key, "expected text")
        return value.strip()

    domain = replace(domain, action=_action_name(doc, data.get("skill"), domain.action), figure=_held(data))
    return Scenario(
        name=text("name"), title=text("title"), description=text("description"), domain=domain,
        intended=intended, example_explanation=text("example_explanation"), path=path, doc=doc,
        failure_summary=text("failure_summary"), domain_path=domain_path,
    )
