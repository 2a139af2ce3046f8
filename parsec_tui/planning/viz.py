"""Meshcat visualisation: live plans on localhost (loopback only), and a self-contained HTML replay.

The replay records the faulty and the repaired trajectory one after the other
(Meshcat's animation recording), then writes ``Meshcat.StaticHtml()`` to a file.
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np


class PlanViewer:
    def __init__(self, problem, live: bool = True):
        """``live``: the person watches in a browser. Without it (the HTML replay only) Drake
        still serves, but its "Meshcat listening for connections at ..." line is not shown: a
        ``run --html`` author read it as Meshcat started against the options."""
        from pydrake.geometry import Meshcat, MeshcatParams, MeshcatVisualizer, MeshcatVisualizerParams, Role
        from pydrake.systems.framework import DiagramBuilder

        self.problem = problem
        # Meshcat always serves (even when only the HTML replay is wanted): on loopback only,
        # never on every interface of the machine.
        params = MeshcatParams()
        params.host = "localhost"
        drake_log = logging.getLogger("drake")  # pydrake passes this level on to Drake's C++ log
        level = drake_log.level
        if not live:
            drake_log.setLevel(logging.WARNING)
        try:
            self.meshcat = Meshcat(params)
        finally:
            drake_log.setLevel(level)
        # A second diagram over the same scene, with a visualiser; the planning world stays untouched.
        from parsec_tui.planning.world import PlanningWorld

        builder = DiagramBuilder()
        self.world = PlanningWorld(problem.spec.scene, builder=builder)
        params = MeshcatVisualizerParams()
        params.role = Role.kIllustration
        self.visualizer = MeshcatVisualizer.AddToBuilder(builder, self.world.scene_graph, self.meshcat, params)
        self.diagram = builder.Build()
        self.context = self.diagram.CreateDefaultContext()
        self.plant_context = self.world.plant.GetMyMutableContextFromRoot(self.context)
        self.show_configuration(problem.q_start)

    @property
    def url(self) -> str:
        return self.meshcat.web_url()

    def show_configuration(self, q: np.ndarray) -> None:
        self.world.plant.SetPositions(self.plant_context, q)
        self.diagram.ForcedPublish(self.context)

    def record(self, plans: list[tuple[str, object]], fps: float = 30.0) -> None:
        """Record each (label, PlanResult) after the other into one Meshcat animation."""
        self.visualizer.StartRecording(set_transforms_while_recording=True)
        offset = 0.0
        for label, plan in plans:
            trajectory = getattr(plan, "trajectory", None)
            if trajectory is None:
                continue
            times = np.arange(trajectory.start_time(), trajectory.end_time() + 1e-9, 1.0 / fps)
            for t in times:
                self.context.SetTime(offset + t - trajectory.start_time())
                self.world.plant.SetPositions(self.plant_context, trajectory.value(t)[:, 0])
                self.diagram.ForcedPublish(self.context)
            offset += trajectory.end_time() - trajectory.start_time() + 1.0  # a pause between the two
        self.visualizer.StopRecording()
        self.visualizer.PublishRecording()

    def write_html(self, path: str | Path) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(self.meshcat.StaticHtml(), encoding="utf-8")
        return path
