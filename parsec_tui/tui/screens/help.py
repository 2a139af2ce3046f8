"""The help screen: what the robot is doing and every key (taken from the live bindings)."""
from __future__ import annotations

from rich.table import Table
from rich.text import Text
from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Static

INTRO = (
    "The robot ran a skill and it failed. Tell it in your own words what went wrong; "
    "it then asks yes/no questions, one at a time, to find the rule it broke, adds that rule "
    "as a constraint and plans the skill again. If the skill still fails it asks you again. "
    "You can type at any time: what you send while the robot works is queued and used in order."
)

# (keys, what) for keys that belong to widgets, shown next to the app's own bindings.
WIDGET_KEYS = [
    ("y / n / u", "answer Yes / No / Not sure (when a yes/no question is asked)"),
    ("i", "type an answer in words instead (\"yes\", \"nope\", \"not sure\")"),
    ("enter", "send what you typed"),
    ("1 … 9", "pick a numbered choice (when the robot offers choices)"),
    ("tab / shift+tab", "move between the panes (the pane with the keys has a bright border)"),
    ("x / delete", "remove the selected constraint (in the Constraints pane)"),
    ("m", "bound/cost of the selected constraint (in the Constraints pane; ctrl+t anywhere)"),
    ("ctrl+p", "command palette: every action by name"),
]


class HelpScreen(ModalScreen[None]):
    BINDINGS = [Binding("escape,q,f1,question_mark", "dismiss", "Close help", id="help.close")]

    def __init__(self, app_bindings: list[tuple[str, str]], session: str = "") -> None:
        super().__init__()
        self.app_bindings = app_bindings
        self.session = session

    def compose(self):
        table = Table(show_header=False, box=None, padding=(0, 2, 0, 0))
        table.add_column(style="bold")
        table.add_column()
        for keys, what in [*self.app_bindings, *WIDGET_KEYS]:
            table.add_row(keys, what)
        with VerticalScroll(id="help-box") as box:
            box.border_title = "Help — esc closes"
            yield Static(Text(INTRO), id="help-intro")
            yield Static(table, id="help-keys")
            if self.session:
                yield Static(Text(f"This session is written as it goes to {self.session}", style="dim"),
                             id="help-session")

    def action_dismiss(self) -> None:
        self.dismiss(None)
