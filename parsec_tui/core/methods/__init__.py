"""Query methods: how a dialogue walks the PARSEC tree (see ``base.QueryMethod``).

The built-in methods are listed here, explicitly: the paper's three (``paper``: nlp,
tree, tree-nlp) and the Bayesian questioner (``eig``: eig, eig-multi, eig-robust).
Another method can be added with ``@register_method("name")``; it then appears in
``eval`` and every ``--method`` option.
"""

from __future__ import annotations

from collections.abc import Callable

from parsec_tui.core.methods import eig, paper
from parsec_tui.errors import ParsecError
from parsec_tui.core.methods.base import QueryMethod, Run

METHODS: dict[str, QueryMethod] = {cls.name: cls() for cls in (*paper.METHODS, *eig.METHODS)}

# What the product uses unless told otherwise: the method that needs the fewest questions
# at a 100% found-rate in our eval (docs/results/report.md); it asks what eig asks when a
# sentence wants one constraint and also finds a second one ("... and stay away from my
# head"). The paper's baselines stay selectable.
DEFAULT_METHOD = "eig-multi"


class UnknownMethod(ParsecError, ValueError):
    """No query method of that name; the message lists the known ones."""

    def __init__(self, name: str):
        super().__init__(unknown_method_message(name))


def unknown_method_message(name: str) -> str:
    """The one wording of "unknown method" (CLI, TUI, scripts, eval)."""
    return f"unknown method '{name}' (choose from: {', '.join(METHODS)})"


def register_method(name: str, description: str = "") -> Callable[[type[QueryMethod]], type[QueryMethod]]:
    def decorate(cls: type[QueryMethod]) -> type[QueryMethod]:
        cls.name = name
        cls.description = description or (cls.__doc__ or "").strip().splitlines()[0]
        METHODS[name] = cls()
        return cls
    return decorate


def available_methods() -> list[str]:
    return list(METHODS)


def uses_grounding(names) -> bool:
    """Does any of these methods read the failed plan's evidence?"""
    return any(get_method(name).uses_grounding for name in names)


def get_method(name: str) -> QueryMethod:
    try:
        return METHODS[name]
    except KeyError:
        raise UnknownMethod(name) from None


__all__ = ["DEFAULT_METHOD", "METHODS", "QueryMethod", "Run", "UnknownMethod", "available_methods",
           "get_method", "register_method", "unknown_method_message", "uses_grounding"]
