"""The constraints pane: the active constraints in plain words, their value, bound or cost.

A list whose rows wrap, so a long constraint stays readable in a narrow terminal. ``x``
removes the selected one, ``m`` switches it between bound and cost (ctrl+t does that from
any pane).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from rich.text import Text
from textual.binding import Binding
from textual.containers import Vertical
from textual.message import Message
from textual.widgets import OptionList, Static

if TYPE_CHECKING:
    from parsec_tui.core.domain import ActiveConstraint, Domain


MODE_WORDS = {"bound": "must hold", "cost": "preferred"}


class ConstraintTable(OptionList):
    BINDINGS = [
        Binding("x,delete", "remove", "Remove", id="constraints.remove"),
        Binding("m", "toggle_mode", "Bound/cost", id="constraints.mode"),
    ]

    @dataclass
    class RemoveRequested(Message):
        index: int

    @dataclass
    class ModeToggled(Message):
        index: int

    @property
    def row_count(self) -> int:
        return self.option_count

    @property
    def cursor_row(self) -> int:
        return self.highlighted if self.highlighted is not None else 0

    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        if action in ("remove", "toggle_mode"):
            return True if self.option_count else None
        return True

    def action_remove(self) -> None:
        if self.option_count:
            self.post_message(self.RemoveRequested(self.cursor_row))

    def action_toggle_mode(self) -> None:
        if self.option_count:
            self.post_message(self.ModeToggled(self.cursor_row))


class ConstraintsPane(Vertical):
    BORDER_TITLE = "Constraints"

    def compose(self):
        yield Static("none yet: the robot adds one when you confirm it", id="constraints-empty")
        yield ConstraintTable(id="constraints-table")

    def show(self, active: list[ActiveConstraint], domain: Domain | None = None) -> None:
        table = self.query_one(ConstraintTable)
        row = table.cursor_row
        table.clear_options()
        for item in active:
            text = Text(item.constraint.render(domain) if domain is not None else item.key)
            text.append(f"  ({MODE_WORDS[item.mode]})", style="dim" if item.mode == "bound" else "italic")
            table.add_option(text)
        self.query_one("#constraints-empty").display = not active
        table.display = bool(active)
        if active:
            table.highlighted = min(row, len(active) - 1)
        table.refresh_bindings()
