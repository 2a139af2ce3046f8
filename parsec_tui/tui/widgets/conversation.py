"""The conversation pane: robot and user turns, newest at the bottom (elia-style transcript)."""
from __future__ import annotations

from dataclasses import dataclass

from rich.text import Text
from textual.containers import VerticalScroll
from textual.widgets import Static

SPEAKERS = {"robot": "Robot", "user": "You", "note": "", "error": ""}


@dataclass(frozen=True)
class Turn:
    who: str  # "robot" | "user" | "note" (status lines) | "error" (a friendly inline problem)
    text: str


class TurnView(Static):
    def __init__(self, turn: Turn) -> None:
        label = SPEAKERS.get(turn.who, "")
        body = Text()
        if label:
            body.append(f"{label}: ", style="bold")
        body.append(turn.text)
        super().__init__(body, classes=f"turn {turn.who}")
        self.turn = turn


class ConversationPane(VerticalScroll):
    """Holds the turns as data (``turns``) and shows them; tests read ``turns``."""

    can_focus = True
    BORDER_TITLE = "Conversation"

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.turns: list[Turn] = []

    def add(self, who: str, text: str) -> Turn:
        turn = Turn(who, text)
        self.turns.append(turn)
        self.mount(TurnView(turn))
        self.call_after_refresh(self.follow)
        return turn

    def follow(self) -> None:
        """Show the latest turn (max_scroll_y is never below 0, unlike an early scroll_end)."""
        self.scroll_to(y=self.max_scroll_y, animate=False, immediate=True)

    def on_resize(self) -> None:
        self.call_after_refresh(self.follow)  # a narrower pane wraps longer: still the latest turn

    def watch_virtual_size(self) -> None:
        # The turns' height can change after the follow that came with them (a scrollbar that
        # appears narrows them and they wrap longer; a turn's text is updated): still the latest.
        self.call_after_refresh(self.follow)

    def clear_turns(self) -> None:
        self.turns.clear()
        self.remove_children()

    def plain_text(self) -> str:
        """The transcript as plain lines (screen readers, export)."""
        return "\n".join(
            f"{SPEAKERS.get(t.who) + ': ' if SPEAKERS.get(t.who) else ''}{t.text}" for t in self.turns
        )
