"""The Drake world of one scenario: Sawyer + scene models in MultibodyPlant + SceneGraph.

Built once per scenario (~10 ms). Knows, for every value name of the domain, which
geometries make it up (for distances), which frame and point stand for it (for positions
and tilts), and for static objects their footprint (for above/below).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.geometry import CollisionFilterDeclaration, GeometrySet, Role, SceneGraph
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlantSceneGraph, MultibodyPlant
from pydrake.systems.framework import DiagramBuilder

from parsec_tui.planning.spec import ROBOT_PART_FRAMES, ROBOT_PARTS, SceneSpec
from parsec_tui.resources import models_dir
from parsec_tui.yamlio import FileError

MODELS_DIR = models_dir()


@dataclass(frozen=True)
class Footprint:
    """A static object's extent as above/below see it."""

    centre: np.ndarray  # xy
    bottom: float
    top: float
    radius: float


@dataclass
class DistanceContext:
    """A diagram context whose collision filters leave only pairs between two geometry sets.

    Kept alive for the whole program: Drake constraints hold raw pointers into it.
    """

    diagram_context: object
    plant_context: object
    scene_graph_context: object
    pairs: int


def _add_model(parser: Parser, url: str):
    """Load one model file; a file Drake cannot read is a FileError naming it, not a RuntimeError."""
    try:
        return parser.AddModels(url=url)[0]
    except RuntimeError as exc:
        text = (str(exc).strip().splitlines() or [""])[0].removeprefix("error: ")
        raise FileError(url, f"Drake could not load this model ({text}); fix the file or name another "
                             "model in the scenario") from None


class PlanningWorld:
    def __init__(self, scene: SceneSpec, builder: DiagramBuilder | None = None):
        """Build the world; with ``builder`` the caller adds more systems (a visualiser) and builds."""
        self.scene = scene
        self.carried: dict[str, frozenset[str]] = {}  # carried_with's answers: the scene's, each found once
        own_builder = builder is None
        builder = builder or DiagramBuilder()
        plant, scene_graph = AddMultibodyPlantSceneGraph(builder, time_step=0.0)
        self.plant: MultibodyPlant = plant
        self.scene_graph: SceneGraph = scene_graph
        parser = Parser(plant)
        parser.package_map().AddPackageXml(str(MODELS_DIR / "package.xml"))
        self.robot = _add_model(parser, scene.robot_model)
        plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("pedestal", self.robot))
        self.instances: dict[str, object] = {}
        for placement in list(scene.objects.values()) + list(scene.humans.values()):
            instance = _add_model(parser, placement.model)
            plant.RenameModelInstance(instance, placement.name)
            body = plant.get_body(plant.GetBodyIndices(instance)[0])
            pose = RigidTransform(RollPitchYaw(0, 0, math.radians(placement.yaw_deg)), list(placement.position))
            plant.WeldFrames(plant.world_frame(), body.body_frame(), pose)
            self.instances[placement.name] = instance
        if scene.held is not None:
            instance = _add_model(parser, scene.held_model)
            plant.RenameModelInstance(instance, scene.held)
            body = plant.get_body(plant.GetBodyIndices(instance)[0])
            plant.WeldFrames(plant.GetFrameByName("held_cup", self.robot), body.body_frame())
            self.instances[scene.held] = instance
        plant.Finalize()
        self.nq = plant.num_positions()
        self._distance_contexts: dict[tuple, DistanceContext] = {}
        self._geometry_cache: dict[str, tuple] = {}
        self._distance_memo: dict[tuple, float] = {}  # verification asks the same (pair, q) several times
        self._tables: dict[bytes, dict] = {}  # q -> {(geometry, geometry): distance}, see tabulate_distances
        self._table_context = None
        if own_builder:
            self.diagram = builder.Build()
            self.diagram_context = self.diagram.CreateDefaultContext()
            self.plant_context = plant.GetMyMutableContextFromRoot(self.diagram_context)
        # a footprint stands on its model's lowest point, not on its origin: every shipped model
        # has its origin at its base except cup.sdf (centred: a held cup's poses are its centre),
        # so a cup on the table at z 0.8 is 0.75-0.85, not 0.8-0.9
        self.footprints = {}
        for name, p in scene.objects.items():
            bottom = self._lowest_point(name, p)
            self.footprints[name] = Footprint(np.array(p.position[:2]), bottom, bottom + p.height, p.radius)

    def _lowest_point(self, name: str, placement) -> float:
        """The world height of the lowest corner of the object's collision geometry (its
        placement's z when it has none)."""
        from pydrake.geometry import CalcObb

        inspector = self.scene_graph.model_inspector()
        X_WB = RigidTransform(RollPitchYaw(0, 0, math.radians(placement.yaw_deg)), list(placement.position))
        lowest = None
        for body_index in self.plant.GetBodyIndices(self.instances[name]):
            for gid in self.plant.GetCollisionGeometriesForBody(self.plant.get_body(body_index)):
                box = CalcObb(inspector.GetShape(gid))
                if box is None:
                    continue
                X_WO = X_WB @ inspector.GetPoseInFrame(gid) @ box.pose()
                corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
                z = min(float((X_WO @ (c * box.half_width()))[2]) for c in corners)
                lowest = z if lowest is None else min(lowest, z)
        z = float(placement.position[2])
        # a model standing on its origin keeps the placement's height exactly: the corner sums'
        # 1e-17 noise alone moved SNOPT to another result on a shipped scenario
        return z if lowest is None or abs(lowest - z) < 1e-9 else lowest

    def held_top(self) -> float | None:
        """How far above its origin, along its own axis, the held thing's collision geometry
        reaches (its top: a cup's 5 cm from its centre, a bottle's 25 cm from its base), or
        None with nothing held or no geometry. Where a pour leaves it, tipped."""
        from pydrake.geometry import CalcObb

        if self.scene.held is None:
            return None
        inspector = self.scene_graph.model_inspector()
        top = None
        for body_index in self.plant.GetBodyIndices(self.instances[self.scene.held]):
            for gid in self.plant.GetCollisionGeometriesForBody(self.plant.get_body(body_index)):
                box = CalcObb(inspector.GetShape(gid))
                if box is None:
                    continue
                X_BO = inspector.GetPoseInFrame(gid) @ box.pose()
                corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
                z = max(float((X_BO @ (c * box.half_width()))[2]) for c in corners)
                top = z if top is None else max(top, z)
        return top

    # --- what a value name stands for ---------------------------------------------------

    def moves(self, value: str) -> bool:
        """Whether the robot's motion changes this value's pose ("a+b" groups: any part)."""
        if "+" in value:
            return any(self.moves(part) for part in value.split("+"))
        return value in ROBOT_PARTS or value == self.scene.held

    def reference(self, value: str) -> tuple[object, np.ndarray]:
        """(frame, point in it) that stands for ``value`` in position-based predicates."""
        plant = self.plant
        if value in ROBOT_PART_FRAMES:
            frame = plant.GetFrameByName(ROBOT_PART_FRAMES[value], self.robot)
            point = np.array([0.0, 0.0, 0.1]) if value == "gripper" else np.zeros(3)
            return frame, point
        if value == self.scene.held:
            return plant.get_body(plant.GetBodyIndices(self.instances[value])[0]).body_frame(), np.zeros(3)
        if value in self.scene.objects:
            body = plant.get_body(plant.GetBodyIndices(self.instances[value])[0])
            placement = self.scene.objects[value]
            # half way up from the footprint's bottom, in the body's frame (its origin is at
            # the placement; the model may stand below it, see footprints)
            up = self.footprints[value].bottom - placement.position[2] + placement.height / 2
            return body.body_frame(), np.array([0.0, 0.0, up])
        person = self._person_of(value)
        body = plant.get_body(plant.GetBodyIndices(self.instances[person])[0])
        return body.body_frame(), np.array([0.0, 0.0, 1.0])

    def carried_with(self, value: str) -> frozenset[str]:
        """The values whose reference point the motion carries rigidly with ``value``'s:
        points on one body or on bodies welded together (the held thing and the robot's
        hand that holds it, the arm and the gripper measured at that hand). Their speeds
        are one quantity up to the turn of the hand over the few centimetres between them;
        a point on another link (the elbow) moves otherwise. Empty for a value the motion
        does not move, or one without a reference point (a "a+b" group). Found once per
        value (``carried``): every plan and grounding of this world reads the same."""
        known = self.carried.get(value)
        if known is None:
            known = self.carried[value] = self._welded_with(value)
        return known

    def _welded_with(self, value: str) -> frozenset[str]:
        if "+" in value or not self.moves(value):
            return frozenset()
        plant = self.plant
        welded = {body.index() for body in plant.GetBodiesWeldedTo(self.reference(value)[0].body())}
        candidates = list(ROBOT_PART_FRAMES) + ([self.scene.held] if self.scene.held else [])
        return frozenset(v for v in candidates if self.reference(v)[0].body().index() in welded)

    def _person_of(self, value: str) -> str:
        if value in self.scene.humans:
            return value
        return self.scene.body_parts[value].person

    def geometries(self, value: str) -> tuple:
        """Proximity geometry ids that make up ``value`` (or the group "a+b+...")."""
        if value in self._geometry_cache:
            return self._geometry_cache[value]
        if "+" in value:
            ids = {gid for part in value.split("+") for gid in self.geometries(part)}
            self._geometry_cache[value] = tuple(sorted(ids, key=lambda g: g.get_value()))
            return self._geometry_cache[value]
        plant = self.plant
        inspector = self.scene_graph.model_inspector()
        if value in ROBOT_PARTS:
            bodies = [plant.GetBodyByName(name, self.robot) for name in ROBOT_PARTS[value]]
            prefix = ""
        else:
            person_or_object = self._person_of(value) if value not in self.instances else value
            bodies = [plant.get_body(i) for i in plant.GetBodyIndices(self.instances[person_or_object])]
            prefix = self.scene.body_parts[value].prefix if value in self.scene.body_parts else ""
        ids = []
        for body in bodies:
            for gid in plant.GetCollisionGeometriesForBody(body):
                # Plant-scoped names look like "alex::hand_left"; match the local part.
                local = inspector.GetName(gid).split("::")[-1]
                if local.startswith(prefix):
                    ids.append(gid)
        if not ids:
            raise ValueError(f"no collision geometry stands for '{value}' in the scene")
        self._geometry_cache[value] = tuple(ids)
        return self._geometry_cache[value]

    def distance_context(self, a: str, b: str) -> DistanceContext:
        """A context where only (a, b) geometry pairs are checked (robot self-pairs, table, ... filtered)."""
        key = tuple(sorted((a, b)))
        if key in self._distance_contexts:
            return self._distance_contexts[key]
        diagram_context = self.diagram.CreateDefaultContext()
        sg_context = self.scene_graph.GetMyMutableContextFromRoot(diagram_context)
        all_ids = GeometrySet(list(self.scene_graph.model_inspector().GetAllGeometryIds(Role.kProximity)))
        set_a, set_b = GeometrySet(list(self.geometries(a))), GeometrySet(list(self.geometries(b)))
        manager = self.scene_graph.collision_filter_manager(sg_context)
        manager.Apply(CollisionFilterDeclaration().ExcludeWithin(all_ids))
        manager.Apply(CollisionFilterDeclaration().AllowBetween(set_a, set_b))
        ctx = DistanceContext(diagram_context, self.plant.GetMyMutableContextFromRoot(diagram_context), sg_context,
                              len(self.geometries(a)) * len(self.geometries(b)))
        self._distance_contexts[key] = ctx
        return ctx

    # --- evaluations at a configuration ---------------------------------------------------

    def forget_distances(self) -> None:
        """Drop remembered distances (so a benchmark measures real queries)."""
        self._distance_memo.clear()

    def signed_distance(self, a: str, b: str, q: np.ndarray) -> float:
        """Smallest signed distance between the geometries of a and b at configuration q (m)."""
        if not (self.moves(a) or self.moves(b)):
            q = np.zeros(0)  # fixed by the scene: one answer for every configuration
        memo_key = (a, b, q.tobytes())
        if memo_key in self._distance_memo:
            return self._distance_memo[memo_key]
        table = self._tables.get(q.tobytes())
        if table is not None:
            distance = self._from_table(table, a, b)
        else:
            distance = None
        if distance is None:
            distance = self._query_pair(a, b, q if len(q) else np.zeros(self.nq))
        if len(self._distance_memo) > 4096:
            self._distance_memo.clear()
        self._distance_memo[memo_key] = distance
        return distance

    def _query_pair(self, a: str, b: str, q: np.ndarray) -> float:
        if not (self.moves(a) or self.moves(b)):
            # Pair queries ignore collision filters, so the default context serves static pairs
            # without building a filtered context for each.
            sg_context = self.scene_graph.GetMyContextFromRoot(self.diagram_context)
            query = self.scene_graph.get_query_output_port().Eval(sg_context)
            return min(query.ComputeSignedDistancePairClosestPoints(ga, gb).distance
                       for ga in self.geometries(a) for gb in self.geometries(b))
        ctx = self.distance_context(a, b)
        self.plant.SetPositions(ctx.plant_context, q)
        query = self.scene_graph.get_query_output_port().Eval(ctx.scene_graph_context)
        # A short search radius lets the broad phase skip far pairs; widen only if nothing is near.
        pairs = query.ComputeSignedDistancePairwiseClosestPoints(max_distance=0.6) or \
            query.ComputeSignedDistancePairwiseClosestPoints(max_distance=100.0)
        if pairs:
            return min(p.distance for p in pairs)
        # Both sets static (anchored pairs are always filtered): measure pair by pair.
        return min(query.ComputeSignedDistancePairClosestPoints(ga, gb).distance
                   for ga in self.geometries(a) for gb in self.geometries(b))

    def nearest_within(self, a: str, b: str, q: np.ndarray, limit: float) -> float | None:
        """The smallest a-b distance if it is below ``limit``, else None (only near pairs are computed)."""
        ctx = self.distance_context(a, b)
        self.plant.SetPositions(ctx.plant_context, q)
        query = self.scene_graph.get_query_output_port().Eval(ctx.scene_graph_context)
        pairs = query.ComputeSignedDistancePairwiseClosestPoints(max_distance=limit)
        return min(p.distance for p in pairs) if pairs else None

    def tabulate_distances(self, qs) -> None:
        """Measure every moving-vs-other geometry pair at each q in one query per q.

        Grounding asks about hundreds of (a, b) pairs on the same few dozen states; one
        all-pairs query per state and table look-ups are ~50x cheaper than a query per pair.
        """
        if self._table_context is None:
            diagram_context = self.diagram.CreateDefaultContext()
            sg_context = self.scene_graph.GetMyMutableContextFromRoot(diagram_context)
            inspector = self.scene_graph.model_inspector()
            robot = set(self.geometries("arm"))
            held = set(self.geometries(self.scene.held)) if self.scene.held else set()
            others = set(inspector.GetAllGeometryIds(Role.kProximity)) - robot - held
            manager = self.scene_graph.collision_filter_manager(sg_context)
            manager.Apply(CollisionFilterDeclaration().ExcludeWithin(
                GeometrySet(list(inspector.GetAllGeometryIds(Role.kProximity)))))
            manager.Apply(CollisionFilterDeclaration().AllowBetween(GeometrySet(list(robot | held)),
                                                                    GeometrySet(list(others))))
            if held:
                manager.Apply(CollisionFilterDeclaration().AllowBetween(GeometrySet(list(robot)),
                                                                        GeometrySet(list(held))))
            self._table_context = (diagram_context, self.plant.GetMyMutableContextFromRoot(diagram_context),
                                   sg_context)
        _, plant_context, sg_context = self._table_context
        if len(self._tables) > 512:
            self._tables.clear()
        for q in qs:
            self.plant.SetPositions(plant_context, q)
            query = self.scene_graph.get_query_output_port().Eval(sg_context)
            table = {}
            for pair in query.ComputeSignedDistancePairwiseClosestPoints(max_distance=100.0):
                table[(pair.id_A, pair.id_B)] = pair.distance
                table[(pair.id_B, pair.id_A)] = pair.distance
            self._tables[q.tobytes()] = table

    def _from_table(self, table: dict, a: str, b: str) -> float | None:
        values = [table[(ga, gb)] for ga in self.geometries(a) for gb in self.geometries(b) if (ga, gb) in table]
        return min(values) if values else None

    def point(self, value: str, q: np.ndarray) -> np.ndarray:
        frame, p = self.reference(value)
        self.plant.SetPositions(self.plant_context, q)
        return self.plant.CalcPointsPositions(self.plant_context, frame, p.reshape(3, 1), self.plant.world_frame())[:, 0]

    def axis(self, value: str, q: np.ndarray) -> np.ndarray:
        """The z axis of the value's frame, in world coordinates."""
        frame, _ = self.reference(value)
        self.plant.SetPositions(self.plant_context, q)
        return self.plant.CalcRelativeTransform(self.plant_context, self.plant.world_frame(), frame).rotation().matrix()[:, 2]

    def point_velocity(self, value: str, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        from pydrake.multibody.tree import JacobianWrtVariable
        frame, p = self.reference(value)
        self.plant.SetPositions(self.plant_context, q)
        jac = self.plant.CalcJacobianTranslationalVelocity(
            self.plant_context, JacobianWrtVariable.kV, frame, p, self.plant.world_frame(), self.plant.world_frame())
        return jac @ v
