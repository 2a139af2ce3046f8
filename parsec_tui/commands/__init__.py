"""Thin command-line drivers: each module exposes ``add_parser(subparsers)`` and ``run(args)``."""
