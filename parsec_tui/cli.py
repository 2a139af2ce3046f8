"""``parsec-tui``: the TUI by default, plus ask / run / eval / transcribe / words subcommands.

Each subcommand lives beside the code it drives and exposes ``add_parser(subparsers)``
and ``run(args) -> int``; this module only wires them and turns expected failures
(bad files, missing data) into one clear line instead of a stack trace.
"""

from __future__ import annotations

import argparse
import importlib
import sys

# subcommand -> (module providing add_parser() and run(), one-line help). Modules are
# imported only for the subcommand being run: `run` pulls in Drake (~0.5 s), which the
# TUI's first screen must not wait for.
SUBCOMMANDS = {
    "ask": ("parsec_tui.ask", "find one constraint from an explanation (no planning)"),
    "run": ("parsec_tui.planning.cli_run", "plan, repair and verify a scenario without the TUI"),
    "eval": ("parsec_tui.evaluation.cli_eval", "the paper's study: methods x explanations x trials"),
    "transcribe": ("parsec_tui.speech.cli_transcribe", "speech to text from a WAV file"),
    "words": ("parsec_tui.commands.words", "propose a domain's words from WordNet, for review"),
}
DEFAULT_SCENARIO = "handoff"


def output_problem(path: str, directory: bool = False, force: bool = False) -> str | None:
    """Why an output file (or, with ``directory``, folder) cannot be written at ``path``, or None.

    Missing parent folders are created, so a subcommand can say so before its long work. An
    existing file is never replaced silently (``force`` allows it); a report folder is reused.
    """
    import os
    from pathlib import Path

    target = Path(path)
    if target.exists() and target.is_dir() != directory:
        return "it is a directory" if target.is_dir() else "it is a file, not a folder"
    if not directory and target.exists() and not force:
        return "a file of that name already exists (add --force to replace it)"
    folder = target if directory else target.parent
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        return exc.strerror or str(exc)
    if not os.access(folder, os.W_OK) or not directory and target.exists() and not os.access(target, os.W_OK):
        return "permission denied"
    return None


def version() -> str:
    """The installed distribution's version (a checkout run without installing has none)."""
    from importlib.metadata import PackageNotFoundError
    from importlib.metadata import version as dist_version

    try:
        return dist_version("parsec-tui")
    except PackageNotFoundError:
        return "unknown (not installed)"


def build_parser(load: set[str] | None = None) -> tuple[argparse.ArgumentParser, dict[str, object]]:
    """The argument parser; subcommands in ``load`` (default: all) get their full arguments."""
    parser = argparse.ArgumentParser(
        prog="parsec-tui",
        description="Repair a robot skill by saying what went wrong. With no subcommand, "
                    "opens the terminal app on the default scenario (handoff).",
    )
    parser.add_argument("--version", action="version", version=f"parsec-tui {version()}")
    parser.add_argument("--scenario", default=DEFAULT_SCENARIO,
                        help="scenario file or name for the TUI (default: handoff)")
    parser.add_argument("--method", default=None, help="query method for the TUI dialogue")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    modules: dict[str, object] = {}
    for name, (module_name, help_text) in SUBCOMMANDS.items():
        if load is not None and name not in load:
            sub.add_parser(name, help=help_text)
            continue
        module = importlib.import_module(module_name)
        module.add_parser(sub)
        modules[name] = module
    return parser, modules


def main(argv: list[str] | None = None) -> int:
    from parsec_tui.core.answers import AnswerError
    from parsec_tui.core.wordnet_data import WordNetMissing
    from parsec_tui.yamlio import FileError

    argv = sys.argv[1:] if argv is None else list(argv)
    command = next((a for a in argv if a in SUBCOMMANDS), None)
    parser, modules = build_parser(None if command is None and {"-h", "--help"} & set(argv)
                                   else {command} - {None})
    args = parser.parse_args(argv)
    try:
        if args.command is None:
            from parsec_tui.tui import run_tui

            return run_tui(args.scenario, method=args.method)
        return modules[args.command].run(args)
    except FileError as exc:
        print(f"parsec-tui: {exc}", file=sys.stderr)
        return 2
    except AnswerError as exc:  # an answer no driver caught: still one line, bad input
        print(f"parsec-tui: {exc}", file=sys.stderr)
        return 2
    except WordNetMissing as exc:
        print(f"parsec-tui: {exc}", file=sys.stderr)
        return 3
    except KeyboardInterrupt:
        print("parsec-tui: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
