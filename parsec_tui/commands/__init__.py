"""Thin command-line drivers: each module exposes ``add_parser(subparsers)`` and ``run(args)``.

``parsec_tui.cli`` wires them (importing only the one being run) and catches
``ParsecError`` once. Nothing below this package imports it or the CLI.
"""
