"""The planning sections of a scenario file (``scene``, ``skill``, ``intent``) as dataclasses.

No Drake here: this module only reads and validates what a person wrote, reporting a
wrong field with its file, line and name (``doc.error(field, msg)``). The file format is
documented in the comments of ``scenarios/handoff.yaml``.
"""

from __future__ import annotations

import math
from pathlib import Path
from dataclasses import dataclass
from typing import Any

from parsec_tui.resources import models_dir
from parsec_tui.yamlio import Doc, FileError

# The named metrics of the first scenarios (kept so their files and numbers stay as they
# were); any other intent is stated with the domain's own predicates (IntentCheck.constraint).
METRICS = {
    "max_cup_tilt_deg": "largest tilt of the held cup from upright, in degrees",
    "closest_to_person_m": "smallest distance between the robot and the seated person, in metres",
    "pour_offset_m": "largest horizontal distance of the cup from the target's centre during the action, in metres",
}

# The robot parts the domain can name, and which Sawyer links make them up.
ROBOT_PARTS = {
    "arm": ("right_l0", "right_l1", "right_l2", "right_l3", "right_l4", "right_l5", "right_l6", "right_hand"),
    "gripper": ("right_hand",),
    "elbow": ("right_l2", "right_l3"),
}
# The frame whose z axis a robot part "points" along, and its reference point.
ROBOT_PART_FRAMES = {"arm": "right_hand", "gripper": "right_hand", "elbow": "right_l3"}


@dataclass(frozen=True)
class Placement:
    """A scene model welded to the world at ``position`` (its frame origin) turned by ``yaw_deg``."""

    name: str
    model: str  # package://parsec_models/... URL
    position: tuple[float, float, float]
    yaw_deg: float = 0.0
    radius: float = 0.0  # footprint radius used by above/below (objects only)
    height: float = 0.0  # top = position z + height (objects only)


@dataclass(frozen=True)
class BodyPart:
    """A named part of a person: the person's collision geometries whose name starts with ``prefix``."""

    name: str
    person: str
    prefix: str


@dataclass(frozen=True)
class SceneSpec:
    objects: dict[str, Placement]
    humans: dict[str, Placement]
    body_parts: dict[str, BodyPart]
    held: str | None  # the object the gripper holds (its frame is the gripper's held_cup frame)
    held_model: str | None
    person: str  # the person the closest_to_person_m metric measures against
    robot_model: str


@dataclass(frozen=True)
class CupPose:
    """Where the held cup's centre should be, and how far it is tilted from upright."""

    position: tuple[float, float, float]
    tilt_deg: float = 0.0
    s: float = 0.0


@dataclass(frozen=True)
class SkillSpec:
    """The trained skill: hard parts (start, goal set, limits) plus soft learned costs."""

    kind: str
    start: CupPose
    goal: CupPose
    goal_tolerance: tuple[float, float, float]
    demonstration: tuple[CupPose, ...]
    demonstration_weight: float
    action_segment: tuple[float, float]
    target: str | None
    seed_deg: tuple[float, ...]
    goal_tilt_deg: float | None = None  # when given, the cup must end at this tilt (+-10 deg)
    duration_min: float = 1.0
    duration_max: float = 8.0
    duration_cost: float = 1.0
    path_energy_cost: float = 1.0
    control_points: int = 10
    constraint_samples: int = 10
    verify_samples: int = 120
    timeout_s: float = 5.0
    keep_clear: tuple[str, ...] = ()  # hard: robot and held cup never closer than clearance to these
    clearance: float = 0.01

    @property
    def clear_of(self) -> str:
        """The keep_clear objects as one geometry group name ("table+laptop")."""
        return "+".join(self.keep_clear)


# Where a predicate intent is checked: over the whole motion, or the skill's action segment.
INTENT_SEGMENTS = ("whole", "action")


@dataclass(frozen=True)
class IntentCheck:
    """One thing the motion must do.

    Either a named metric (``METRICS``) with a bound, or a domain predicate
    (``constraint``, a core Constraint whose lifted value is left empty): its measure's
    worst value over the segment is bounded (``at_most``/``at_least``), or, with neither,
    the predicate itself must hold at every state (``never``: at no state).
    """

    metric: str  # the name the metric is reported under
    at_most: float | None = None
    at_least: float | None = None
    constraint: Any = None  # core.domain.Constraint for a predicate intent, else None
    during: str | None = None  # "whole" | "action" | None (the predicate's own segment)
    never: bool = False

    @property
    def predicate(self) -> bool:
        return self.constraint is not None

    @property
    def bounded(self) -> bool:
        return self.at_most is not None or self.at_least is not None

    def holds(self, value: float) -> bool:
        if self.at_most is not None and value > self.at_most:
            return False
        if self.at_least is not None and value < self.at_least:
            return False
        return True

    def bound_words(self) -> str:
        return f"at most {self.at_most:g}" if self.at_most is not None else f"at least {self.at_least:g}"


@dataclass(frozen=True)
class IntentSpec:
    summary: str
    checks: tuple[IntentCheck, ...]


@dataclass(frozen=True)
class PlanningSpec:
    scene: SceneSpec
    skill: SkillSpec
    intent: IntentSpec


# --- reading helpers -------------------------------------------------------------------

class _Reader:
    def __init__(self, doc: Doc):
        self.doc = doc

    def err(self, where: str, msg: str) -> FileError:
        return self.doc.error(where, msg)

    def mapping(self, value: Any, where: str, required: bool = True) -> dict:
        if value is None and not required:
            return {}
        if not isinstance(value, dict):
            raise self.err(where, "expected a mapping of 'name: value' lines")
        return value

    def get(self, mapping: dict, key: str, where: str, default: Any = ..., ) -> Any:
        if key in mapping:
            return mapping[key]
        if default is ...:
            raise self.err(where, f"missing field '{key}'")
        return default

    def number(self, value: Any, where: str, lo: float = -math.inf, hi: float = math.inf) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.err(where, f"expected a number, got {value!r}")
        if not math.isfinite(value):  # .inf / .nan: no limit, position or weight means that
            raise self.err(where, f"expected a finite number, got {value}")
        if not lo <= value <= hi:
            raise self.err(where, f"{value:g} is outside the allowed range [{lo:g}, {hi:g}]")
        return float(value)

    def integer(self, value: Any, where: str, lo: int, hi: int) -> int:
        number = self.number(value, where, lo, hi)
        if number != int(number):
            raise self.err(where, f"expected a whole number, got {value!r}")
        return int(number)

    def numbers(self, value: Any, where: str, n: int, lo: float = -math.inf, hi: float = math.inf
                ) -> tuple[float, ...]:
        if not isinstance(value, list) or len(value) != n:
            raise self.err(where, f"expected a list of {n} numbers like [0.5, 0.0, 1.0]")
        return tuple(self.number(v, f"{where}[{i}]", lo, hi) for i, v in enumerate(value))

    def text(self, value: Any, where: str) -> str:
        if not isinstance(value, str) or not value.strip():
            raise self.err(where, "expected some text")
        return value.strip()

    def unknown(self, mapping: dict, allowed: set[str], where: str) -> None:
        for key in mapping:
            if key not in allowed:
                prefix = f"{where}.{key}" if where else key
                raise self.err(prefix, f"unknown field '{key}'; expected one of: {', '.join(sorted(allowed))}")


# Every position lies within this many metres of the robot's base: a table-top scene fits
# easily, and a typo such as 1e300 is refused here instead of failing inside Drake.
ROOM_M = 10.0

MODELS_DIR = models_dir()
_PACKAGE = "package://parsec_models/"


def _model_url(r: _Reader, value: Any, where: str) -> str:
    """A URL Drake can load: a URL as written; a path looked for beside the scenario file
    first (so a scenario kept with its own model still works when its folder moves, as
    ``domain:`` does), then among the project's ``models/``."""
    text = r.text(value, where)
    if "://" in text and not text.startswith(_PACKAGE):
        return text
    name = text.removeprefix(_PACKAGE)
    if not text.startswith(_PACKAGE):
        beside = (Path(r.doc.path).parent / name).resolve()
        if beside.is_file():
            return beside.as_uri()
    if not (MODELS_DIR / name).is_file():
        known = ", ".join(sorted(p.name for p in MODELS_DIR.glob("*.*") if p.suffix in (".sdf", ".urdf")))
        folder = Path(r.doc.path).parent.resolve()
        # a models/ folder of the author's own is not searched: its path must say models/ (a
        # docs-only author read "in models/" as their own folder)
        own = folder / "models" / name
        hint = f" There is {own}: write 'model: models/{name}'." if own.is_file() else ""
        raise r.err(where, f"no model file '{name}': a path is read from the scenario file's folder "
                           f"({folder / name} is not there), then among the project's models ({known}).{hint}")
    return _PACKAGE + name


def _placement(r: _Reader, name: str, value: Any, where: str, is_object: bool) -> Placement:
    m = r.mapping(value, where)
    allowed = {"model", "position", "yaw_deg"} | ({"radius", "height"} if is_object else set())
    r.unknown(m, allowed, where)
    return Placement(
        name=name,
        model=_model_url(r, r.get(m, "model", where), f"{where}.model"),
        position=r.numbers(r.get(m, "position", where), f"{where}.position", 3, -ROOM_M, ROOM_M),
        yaw_deg=r.number(m.get("yaw_deg", 0.0), f"{where}.yaw_deg", -360, 360),
        radius=r.number(r.get(m, "radius", where), f"{where}.radius", 0.0, 5.0) if is_object else 0.0,
        height=r.number(r.get(m, "height", where), f"{where}.height", 0.0, 5.0) if is_object else 0.0,
    )


def _cup_pose(r: _Reader, value: Any, where: str, with_s: bool) -> CupPose:
    m = r.mapping(value, where)
    r.unknown(m, {"cup", "tilt_deg"} | ({"s"} if with_s else set()), where)
    return CupPose(
        position=r.numbers(r.get(m, "cup", where), f"{where}.cup", 3, -ROOM_M, ROOM_M),
        tilt_deg=r.number(m.get("tilt_deg", 0.0), f"{where}.tilt_deg", 0.0, 180.0),
        s=r.number(r.get(m, "s", where), f"{where}.s", 0.0, 1.0) if with_s else 0.0,
    )


def load_planning_spec(doc: Doc, domain: Any) -> PlanningSpec:
    """Read and check ``scene``, ``skill`` and ``intent``; every domain value must exist in the scene."""
    r = _Reader(doc)
    top = r.mapping(doc.data, "")
    scene = _load_scene(r, r.get(top, "scene", ""), domain)
    skill = _load_skill(r, r.get(top, "skill", ""), scene)
    intent = _load_intent(r, r.get(top, "intent", ""), scene, skill, domain)
    return PlanningSpec(scene, skill, intent)


def _load_scene(r: _Reader, value: Any, domain: Any) -> SceneSpec:
    m = r.mapping(value, "scene")
    r.unknown(m, {"robot", "held", "objects", "humans", "body_parts", "person"}, "scene")
    objects_m = r.mapping(r.get(m, "objects", "scene"), "scene.objects")
    humans_m = r.mapping(r.get(m, "humans", "scene"), "scene.humans")
    held_m = r.mapping(m.get("held"), "scene.held", required=False)
    held = None
    held_model = None
    if held_m:
        r.unknown(held_m, {"object", "model"}, "scene.held")
        held = r.text(r.get(held_m, "object", "scene.held"), "scene.held.object")
        held_model = _model_url(r, r.get(held_m, "model", "scene.held"), "scene.held.model")
    objects = {n: _placement(r, n, v, f"scene.objects.{n}", True) for n, v in objects_m.items()}
    humans = {n: _placement(r, n, v, f"scene.humans.{n}", False) for n, v in humans_m.items()}
    parts: dict[str, BodyPart] = {}
    for n, v in r.mapping(m.get("body_parts"), "scene.body_parts", required=False).items():
        where = f"scene.body_parts.{n}"
        pm = r.mapping(v, where)
        r.unknown(pm, {"person", "prefix"}, where)
        person = r.text(r.get(pm, "person", where), f"{where}.person")
        if person not in humans:
            raise r.err(f"{where}.person", f"'{person}' is not one of scene.humans ({', '.join(humans)})")
        parts[n] = BodyPart(n, person, r.text(r.get(pm, "prefix", where), f"{where}.prefix"))
    person = r.text(m.get("person", "alex"), "scene.person")
    if person not in humans:
        raise r.err("scene.person", f"'{person}' is not one of scene.humans")
    robot_model = _model_url(r, m.get("robot", "sawyer.urdf"), "scene.robot")

    # Every value the domain can talk about needs geometry here, or predicates cannot be evaluated.
    for type_name, kind_place in (("objects", "scene.objects"), ("humans", "scene.humans")):
        ptype = domain.types.get(type_name)
        if ptype is None:
            continue
        for value_name in ptype.values:
            placed = value_name in objects or value_name == held if type_name == "objects" else (
                value_name in humans or value_name in parts)
            if not placed:
                raise r.err(kind_place, f"the domain's {type_name} value '{value_name}' has no place in the scene; "
                                        f"add it under {kind_place}" + (" or scene.body_parts" if type_name == "humans" else ""))
    robots = domain.types.get("robots")
    for value_name in (robots.values if robots else ()):
        if value_name not in ROBOT_PARTS:
            raise r.err("scene.robot", f"the domain's robot part '{value_name}' is unknown to the Sawyer model "
                                       f"(known: {', '.join(ROBOT_PARTS)})")
    if held is not None and held in objects:
        raise r.err("scene.held.object", f"'{held}' is both held and placed under scene.objects")
    return SceneSpec(objects, humans, parts, held, held_model, person, robot_model)


def _load_skill(r: _Reader, value: Any, scene: SceneSpec) -> SkillSpec:
    m = r.mapping(value, "skill")
    allowed = {"kind", "action_name", "start", "goal", "demonstration", "action_segment", "target", "seed_deg", "duration", "keep_clear",
               "path_energy_cost", "control_points", "constraint_samples", "verify_samples", "timeout_s"}
    r.unknown(m, allowed, "skill")
    if scene.held is None:
        raise r.err("scene.held", "the skills move a held cup: add scene.held")
    goal_m = r.mapping(r.get(m, "goal", "skill"), "skill.goal")
    r.unknown(goal_m, {"cup", "tilt_deg", "tolerance"}, "skill.goal")
    tolerance = r.numbers(r.get(goal_m, "tolerance", "skill.goal"), "skill.goal.tolerance", 3)
    if any(t < 0 for t in tolerance):
        raise r.err("skill.goal.tolerance", "tolerances must not be negative")
    goal = _cup_pose(r, {k: v for k, v in goal_m.items() if k != "tolerance"}, "skill.goal", False)
    demo_m = r.mapping(r.get(m, "demonstration", "skill"), "skill.demonstration")
    r.unknown(demo_m, {"weight", "waypoints"}, "skill.demonstration")
    waypoints_v = r.get(demo_m, "waypoints", "skill.demonstration")
    if not isinstance(waypoints_v, list) or not waypoints_v:
        raise r.err("skill.demonstration.waypoints", "expected a list of {s, cup, tilt_deg} waypoints")
    waypoints = tuple(_cup_pose(r, w, f"skill.demonstration.waypoints[{i}]", True) for i, w in enumerate(waypoints_v))
    if any(b.s <= a.s for a, b in zip(waypoints, waypoints[1:])) or waypoints[0].s <= 0.0:
        raise r.err("skill.demonstration.waypoints", "waypoint s values must increase and lie in (0, 1]")
    segment = r.numbers(m.get("action_segment", [0.8, 1.0]), "skill.action_segment", 2)
    if not 0.0 <= segment[0] < segment[1] <= 1.0:
        raise r.err("skill.action_segment", "expected [start, end] with 0 <= start < end <= 1")
    target = m.get("target")
    if target is not None:
        target = r.text(target, "skill.target")
        if target not in scene.objects:
            raise r.err("skill.target", f"'{target}' is not one of scene.objects")
    clear_m = r.mapping(m.get("keep_clear"), "skill.keep_clear", required=False)
    r.unknown(clear_m, {"objects", "clearance"}, "skill.keep_clear")
    keep_clear = clear_m.get("objects", [])
    if not isinstance(keep_clear, list) or not all(isinstance(o, str) for o in keep_clear):
        raise r.err("skill.keep_clear.objects", "expected a list of object names like [table, laptop]")
    for i, name in enumerate(keep_clear):
        if name not in scene.objects:
            raise r.err(f"skill.keep_clear.objects[{i}]", f"'{name}' is not one of scene.objects")
    duration = r.mapping(m.get("duration", {}), "skill.duration")
    r.unknown(duration, {"min", "max", "cost"}, "skill.duration")
    d_min = r.number(duration.get("min", 1.0), "skill.duration.min", 0.1, 60)
    d_max = r.number(duration.get("max", 8.0), "skill.duration.max", d_min, 120)
    return SkillSpec(
        kind=r.text(m.get("kind", "move"), "skill.kind"),
        start=_cup_pose(r, r.get(m, "start", "skill"), "skill.start", False),
        goal=goal,
        goal_tolerance=tolerance,
        demonstration=waypoints,
        demonstration_weight=r.number(demo_m.get("weight", 10.0), "skill.demonstration.weight", 0.0, 1e6),
        action_segment=segment,
        target=target,
        seed_deg=r.numbers(m.get("seed_deg", [0, -45, 0, 90, 0, 45, 0]), "skill.seed_deg", 7, -360, 360),
        goal_tilt_deg=goal.tilt_deg if "tilt_deg" in goal_m else None,
        duration_min=d_min,
        duration_max=d_max,
        duration_cost=r.number(duration.get("cost", 1.0), "skill.duration.cost", 0.0, 1e6),
        path_energy_cost=r.number(m.get("path_energy_cost", 1.0), "skill.path_energy_cost", 0.0, 1e6),
        control_points=r.integer(m.get("control_points", 10), "skill.control_points", 5, 40),
        constraint_samples=r.integer(m.get("constraint_samples", 10), "skill.constraint_samples", 2, 100),
        verify_samples=r.integer(m.get("verify_samples", 120), "skill.verify_samples", 100, 2000),
        timeout_s=r.number(m.get("timeout_s", 5.0), "skill.timeout_s", 0.1, 600),
        keep_clear=tuple(keep_clear),
        clearance=r.number(clear_m.get("clearance", 0.01), "skill.keep_clear.clearance", 0.0, 1.0),
    )


def _load_intent(r: _Reader, value: Any, scene: SceneSpec, skill: SkillSpec, domain: Any = None) -> IntentSpec:
    m = r.mapping(value, "intent")
    r.unknown(m, {"summary", "require"}, "intent")
    checks_v = r.get(m, "require", "intent")
    if not isinstance(checks_v, list) or not checks_v:
        raise r.err("intent.require", "expected a list of checks like {holds: \"upright(cup)\", at_most: 25 deg} "
                                      "or {metric: max_cup_tilt_deg, at_most: 25}")
    checks = []
    for i, c in enumerate(checks_v):
        where = f"intent.require[{i}]"
        cm = r.mapping(c, where)
        if "holds" in cm or "never" in cm:
            check = _predicate_check(r, cm, where, domain)
        else:
            check = _metric_check(r, cm, where, skill)
        if check.metric in {c.metric for c in checks}:
            raise r.err(where, f"'{check.metric}' is checked twice; give one bound per check")
        checks.append(check)
    return IntentSpec(r.text(r.get(m, "summary", "intent"), "intent.summary"), tuple(checks))


def _metric_check(r: _Reader, cm: dict, where: str, skill: SkillSpec) -> IntentCheck:
    r.unknown(cm, {"metric", "at_most", "at_least"}, where)
    if "metric" not in cm:
        raise r.err(where, "give holds: \"predicate(args)\", never: \"predicate(args)\" or metric: NAME")
    metric = r.text(cm["metric"], f"{where}.metric")
    if metric not in METRICS:
        raise r.err(f"{where}.metric", f"unknown metric '{metric}'; known: {', '.join(METRICS)} "
                                       "(or state the intent as holds: \"predicate(args)\")")
    if metric == "pour_offset_m" and skill.target is None:
        raise r.err(f"{where}.metric", "pour_offset_m needs skill.target (the object poured into)")
    if ("at_most" in cm) == ("at_least" in cm):
        raise r.err(where, "give exactly one of at_most or at_least")
    return IntentCheck(
        metric,
        at_most=r.number(cm["at_most"], f"{where}.at_most") if "at_most" in cm else None,
        at_least=r.number(cm["at_least"], f"{where}.at_least") if "at_least" in cm else None,
    )


# The families whose predicate holds or not without a value (above, below): they can be
# required as they are; the others need a bound on what they measure.
VALUELESS_FAMILIES = ("above", "below")
# The unit of what each family measures (above/below measure an offset or a height).
FAMILY_UNITS = {"upright": "deg", "above": "m", "below": "m", "min_distance": "m", "max_distance": "m",
                "max_speed": "m/s"}


def intent_constraint(domain: Any, text: str):
    """``"min_distance(cup, laptop)"`` (lifted arguments may be left out) as a domain Constraint."""
    import re

    match = re.fullmatch(r"\s*([A-Za-z_]\w*)\s*\(([^()]*)\)\s*", text)
    if not match:
        raise ValueError(f"'{text}' is not of the form predicate(arg, arg), e.g. min_distance(cup, laptop)")
    name = match.group(1)
    args = [a.strip() for a in match.group(2).split(",") if a.strip()]
    discrete = [a for a in args if not (a in domain.types and domain.types[a].lifted)]
    for fn in domain.functions:
        if fn.name != name:
            continue
        wanted = [p for p in fn.params if not domain.types[p].lifted]
        if len(wanted) == len(discrete) and all(
                a in domain.values and domain.values[a].type == p for a, p in zip(discrete, wanted)):
            full = list(discrete) + [p for p in fn.params if domain.types[p].lifted]
            return domain.constraint(f"{name}({', '.join(full)})")
    return domain.constraint(text)  # raises ValueError with the domain's own explanation


def _predicate_check(r: _Reader, cm: dict, where: str, domain: Any) -> IntentCheck:
    from parsec_tui.core.units import file_value

    r.unknown(cm, {"holds", "never", "at_most", "at_least", "during"}, where)
    if "holds" in cm and "never" in cm:
        raise r.err(where, "give one of holds or never")
    never = "never" in cm
    field = "never" if never else "holds"
    text = r.text(cm[field], f"{where}.{field}")
    if domain is None:
        raise r.err(f"{where}.{field}", "a predicate intent needs the scenario's domain")
    try:
        constraint = intent_constraint(domain, text)
    except ValueError as exc:
        raise r.err(f"{where}.{field}", str(exc)) from None
    family = constraint.function.name
    unit = FAMILY_UNITS.get(family)
    if unit is None:
        raise r.err(f"{where}.{field}", f"the planner cannot measure '{family}'")
    during = cm.get("during")
    if during is not None and during not in INTENT_SEGMENTS:
        raise r.err(f"{where}.during", f"'{during}' is not one of: {', '.join(INTENT_SEGMENTS)}")
    if "at_most" in cm and "at_least" in cm:
        raise r.err(where, "give at most one of at_most or at_least")
    bounds = {}
    for key in ("at_most", "at_least"):
        if key in cm:
            try:
                bounds[key] = file_value(cm[key], unit)
            except ValueError as exc:
                raise r.err(f"{where}.{key}", str(exc)) from None
            if not math.isfinite(bounds[key]):
                raise r.err(f"{where}.{key}", f"expected a finite value, got {cm[key]!r}")
    if never and bounds:
        raise r.err(where, "never takes no bound: the predicate must hold at no moment "
                           "(write holds: ... with at_least/at_most to bound what it measures)")
    if not never and not bounds and family not in VALUELESS_FAMILIES:
        raise r.err(where, f"'{family}' needs a value: add at_most or at_least "
                           f"(e.g. at_most: {'25 deg' if unit == 'deg' else '30 cm/s' if unit == 'm/s' else '20 cm'})")
    if never and family not in VALUELESS_FAMILIES:
        raise r.err(f"{where}.never", f"never needs a predicate that holds or not by itself "
                                      f"({', '.join(VALUELESS_FAMILIES)}); bound '{family}' with holds: instead")
    discrete = [a for a, p in zip(constraint.args, constraint.function.params) if not domain.types[p].lifted]
    name = f"{family}({', '.join(discrete)})"
    if during is not None:
        name += f" during {during}" if during == "action" else ""
    if never:
        name = f"never {name}"
    return IntentCheck(name, at_most=bounds.get("at_most"), at_least=bounds.get("at_least"),
                       constraint=constraint, during=during, never=never)
