"""The constraints pane: the active constraints in plain words, their value, bound or cost."""
from __future__ import annotations

from dataclasses import dataclass

from textual.binding import Binding
from textual.containers import Vertical
from textual.message import Message
from textual.widgets import DataTable, Static


@dataclass
class ActiveConstraint:
    constraint: object  # core Constraint (frozen)
    text: str  # constraint.render(): plain words with the value filled in
    value: str  # "30 cm", or "" when the constraint has no lifted value
    mode: str = "bound"  # "bound" (must hold) | "cost" (preferred, traded off)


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

    def show(self, active: list[ActiveConstraint]) -> None:
        table = self.query_one(ConstraintTable)
        row = table.cursor_row
        table.clear()
        for i, item in enumerate(active, 1):
            table.add_row(item.text, item.value or "—", item.mode)
        self.query_one("#constraints-empty").display = not active
        table.display = bool(active)
        if active:
            table.move_cursor(row=min(row, len(active) - 1))
        table.refresh_bindings()
