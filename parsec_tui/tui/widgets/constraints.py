"""The constraints pane: the active constraints in plain words, their value, bound or cost."""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from textual.binding import Binding
from textual.containers import Vertical
from textual.message import Message
from textual.widgets import DataTable, Static

from parsec_tui.core.units import format_quantity

if TYPE_CHECKING:
    from parsec_tui.core.domain import ActiveConstraint, Domain


def value_words(item: "ActiveConstraint", domain: "Domain") -> str:
    """"30 cm", or "" when the constraint has no lifted value."""
    values = []
    for lifted_type in item.constraint.lifted_types(domain):
        v = item.constraint.value(lifted_type)
        if v is not None:
            values.append(format_quantity(domain.types[lifted_type].unit or "", v))
    return ", ".join(values)


class ConstraintTable(DataTable):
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

    def on_mount(self) -> None:
        self.cursor_type = "row"
        self.zebra_stripes = False
        self.add_columns("constraint", "value", "as")

    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        if action in ("remove", "toggle_mode"):
            return self.row_count > 0
        return True

    def action_remove(self) -> None:
        if self.row_count:
            self.post_message(self.RemoveRequested(self.cursor_row))

    def action_toggle_mode(self) -> None:
        if self.row_count:
            self.post_message(self.ModeToggled(self.cursor_row))


class ConstraintsPane(Vertical):
    BORDER_TITLE = "Constraints"

    def compose(self):
        yield Static("none yet — the robot adds one when you confirm it", id="constraints-empty")
        yield ConstraintTable(id="constraints-table")

    def show(self, active: "list[ActiveConstraint]", domain: "Domain | None" = None) -> None:
        table = self.query_one(ConstraintTable)
        row = table.cursor_row
        table.clear()
        for item in active:
            table.add_row(item.constraint.render(domain), value_words(item, domain) or "—", item.mode)
        self.query_one("#constraints-empty").display = not active
        table.display = bool(active)
        if active:
            table.move_cursor(row=min(row, len(active) - 1))
        table.refresh_bindings()
