"""The Textual TUI. ``run_tui`` is what the CLI calls; textual is imported only then."""
from __future__ import annotations

from pathlib import Path


def run_tui(scenario_path: str | Path = "handoff", method: str | None = None,
            seed: int = 0) -> int:
    """Open the TUI on a scenario (a path, or a name from scenarios/); returns the exit code."""
    from parsec_tui.core.methods import DEFAULT_METHOD, get_method

    method = method or DEFAULT_METHOD
    get_method(method)  # an unknown one raises UnknownMethod, which the CLI says in the one wording
    from parsec_tui.session.lexicon import UserLexicon

    from .app import ParsecApp

    # remember this user's confirmed new words ("the tupperware" -> bowl)
    # (words that name a thing of one scene are kept for the scenario the app opened with)
    app = ParsecApp(scenario_path, method=method, seed=seed,
                    lexicon=UserLexicon(scenario=Path(str(scenario_path)).stem if scenario_path else None))
    result = app.run()
    # The background steps run in daemon threads and the planner in its own process (stopped
    # on quit): nothing keeps the interpreter up.
    return int(app.return_code or result or 0)  # 1 after an internal error
