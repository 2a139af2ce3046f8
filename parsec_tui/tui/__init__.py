"""The Textual TUI. ``run_tui`` is what the CLI calls; textual is imported only then."""
from __future__ import annotations

from pathlib import Path


def run_tui(scenario_path: str | Path = "handoff", method: str | None = "tree-nlp",
            seed: int = 0) -> int:
    """Open the TUI on a scenario (a path, or a name from scenarios/); returns the exit code."""
    import sys

    from parsec_tui.core.methods import available_methods

    method = method or "tree-nlp"
    if method not in available_methods():
        print(f"parsec-tui: unknown method '{method}' (choose from: {', '.join(available_methods())})",
              file=sys.stderr)
        return 2
    from .app import ParsecApp

    app = ParsecApp(scenario_path, method=method, seed=seed)
    result = app.run()
    return int(result or 0)
