"""The Textual TUI. ``run_tui`` is what the CLI calls; textual is imported only then."""
from __future__ import annotations

from pathlib import Path


def run_tui(scenario_path: str | Path = "scenarios/handoff.yaml", method: str = "tree-nlp",
            seed: int = 0) -> int:
    """Open the TUI on a scenario; returns the process exit code."""
    from .app import ParsecApp

    app = ParsecApp(scenario_path, method=method, seed=seed)
    result = app.run()
    return int(result or 0)
