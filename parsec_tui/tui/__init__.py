"""The Textual TUI. ``run_tui`` is what the CLI calls; textual is imported only then."""
from __future__ import annotations

from pathlib import Path


def run_tui(scenario_path: str | Path = "handoff", method: str | None = "tree-nlp",
            seed: int = 0) -> int:
    """Open the TUI on a scenario (a path, or a name from scenarios/); returns the exit code."""
    from .app import ParsecApp

    app = ParsecApp(scenario_path, method=method or "tree-nlp", seed=seed)
    result = app.run()
    return int(result or 0)
