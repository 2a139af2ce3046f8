"""``parsec-tui``: the TUI by default, plus ask / run / eval / transcribe subcommands.

Each subcommand lives beside the code it drives and exposes ``add_parser(subparsers)``
and ``run(args) -> int``; this module only wires them and turns expected failures
(bad files, missing data) into one clear line instead of a stack trace.
"""

from __future__ import annotations

import argparse
import importlib
import sys

# subcommand -> module providing add_parser() and run()
SUBCOMMANDS = {
    "ask": "parsec_tui.ask",
    "run": "parsec_tui.planning.cli_run",
    "eval": "parsec_tui.evaluation.cli_eval",
    "transcribe": "parsec_tui.speech.cli_transcribe",
}
DEFAULT_SCENARIO = "handoff"


def build_parser() -> tuple[argparse.ArgumentParser, dict[str, object]]:
    parser = argparse.ArgumentParser(
        prog="parsec-tui",
        description="Repair a robot skill by saying what went wrong. With no subcommand, "
                    "opens the terminal app on the default scenario (handoff).",
    )
    parser.add_argument("--scenario", default=DEFAULT_SCENARIO,
                        help="scenario file or name for the TUI (default: handoff)")
    parser.add_argument("--method", default=None, help="query method for the TUI dialogue")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    modules: dict[str, object] = {}
    for name, module_name in SUBCOMMANDS.items():
        try:
            module = importlib.import_module(module_name)
        except ModuleNotFoundError as exc:
            if not exc.name or not module_name.startswith(exc.name):
                raise
            continue  # a subpackage not built yet
        module.add_parser(sub)
        modules[name] = module
    return parser, modules


def main(argv: list[str] | None = None) -> int:
    from parsec_tui.core.wordnet_data import WordNetMissing
    from parsec_tui.yamlio import FileError

    parser, modules = build_parser()
    args = parser.parse_args(argv)
    try:
        if args.command is None:
            from parsec_tui.tui import run_tui

            return run_tui(args.scenario, method=args.method)
        return modules[args.command].run(args)
    except FileError as exc:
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
