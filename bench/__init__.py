"""Benchmarks: numbers, not pass/fail, and not shipped in the wheel.

Run from the repository root as ``python -m bench.<name>`` (``make bench`` runs the main
ones); their data is in ``data/`` and ``scenarios/``.
"""
