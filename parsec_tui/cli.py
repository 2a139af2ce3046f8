"""``parsec-tui``: the TUI by default, plus the subcommands in ``parsec_tui.commands``.

This module only wires argparse and turns expected failures into one clear line: every
error a person can act on is a ``ParsecError`` and is caught here, once.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from parsec_tui.errors import ParsecError

# subcommand -> (module providing add_parser() and run(), one-line help). Modules are
# imported only for the subcommand being run: `run` pulls in Drake (~0.5 s), which the
# TUI's first screen must not wait for.
SUBCOMMANDS = {
    "ask": ("parsec_tui.commands.ask", "find one constraint from an explanation (no planning)"),
    "run": ("parsec_tui.commands.run", "plan, repair and verify a scenario without the TUI"),
    "eval": ("parsec_tui.commands.eval", "the paper's study: methods x explanations x trials"),
    "transcribe": ("parsec_tui.commands.transcribe", "speech to text from a WAV file"),
    "feasibility": ("parsec_tui.commands.feasibility", "fill the feasibility-check cache of scenarios"),
    "check": ("parsec_tui.commands.check", "validate a scenario, plan its baseline and intended fix"),
    "words": ("parsec_tui.commands.words", "propose a domain's words from WordNet; list or forget taught words"),
}
DEFAULT_SCENARIO = "handoff"
PREFIX = "parsec-tui:"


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
                    "opens the terminal app on the default scenario (handoff); "
                    "`parsec-tui SCENARIO` opens it on another (a name or a file).",
    )
    parser.add_argument("--version", action="version", version=f"parsec-tui {version()}")
    parser.add_argument("--scenario", default=DEFAULT_SCENARIO,
                        help="scenario file or name for the TUI (default: handoff)")
    parser.add_argument("--method", default=None, help="query method for the TUI dialogue")
    parser.add_argument("--log-level", default=None, metavar="LEVEL",
                        help="debug, info, warning or error (default: $PARSEC_LOG, else info); the log is "
                             "parsec-tui.log in the user log dir, never the terminal")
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


def scenario_as_option(argv: list[str]) -> list[str]:
    """``parsec-tui bowl_past_sam`` (or ``parsec-tui my_scene.yaml``) opens the TUI on that
    scenario, as ``--scenario`` does: argparse answered "invalid choice" and listed the
    subcommands. A word that is neither a subcommand nor a scenario keeps argparse's error."""
    if not argv or argv[0].startswith("-") or argv[0] in SUBCOMMANDS:
        return argv
    from parsec_tui.scenario import resolve_path
    from parsec_tui.yamlio import FileError

    try:
        resolve_path(argv[0])
    except FileError:
        return argv
    return ["--scenario", argv[0], *argv[1:]]


def main(argv: list[str] | None = None) -> int:
    from parsec_tui import logs

    argv = scenario_as_option(sys.argv[1:] if argv is None else list(argv))
    command = next((a for a in argv if a in SUBCOMMANDS), None)
    parser, modules = build_parser(None if command is None and {"-h", "--help"} & set(argv)
                                   else {command} - {None})
    args = parser.parse_args(argv)
    try:
        logs.setup(args.log_level)
    except ValueError as exc:  # an unknown level, from --log-level or $PARSEC_LOG
        print(f"{PREFIX} {exc}", file=sys.stderr)
        return 2
    log = logs.logging.getLogger("parsec_tui.cli")
    log.info("parsec-tui %s: %s", version(), " ".join(argv) or "(the TUI)")
    try:
        if args.command is None:
            from parsec_tui.tui import leave, run_tui

            leave(run_tui(args.scenario, method=args.method))  # no interpreter teardown to wait for
        return modules[args.command].run(args)
    except ParsecError as exc:  # bad files, answers, missing WordNet, planner faults: one line
        log.info("%s: %s", type(exc).__name__, exc.user_message)
        print(f"{PREFIX} {exc.user_message}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print(f"{PREFIX} interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
