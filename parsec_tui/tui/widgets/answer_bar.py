"""The input bar: a text box, Yes / No / Not sure buttons, and the slot for push-to-talk.

Modes: ``explain`` (free text), ``yes_no`` (buttons focused so the y / n / u keys answer at
once; ``i`` moves to the text box for typed words), ``value`` (text box for "30 cm"),
``busy`` (the robot is thinking; typing is kept but not submitted).

Speech (parsec_tui/speech) plugs in here: mount its push-to-talk widget into
``#speech-slot`` (replacing ``#speech-status``) and hand recognised text to
``submit_spoken(text)``; it then goes the same way as typed text (core parse_answer).
"""
from __future__ import annotations

from dataclasses import dataclass

from textual import on
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.message import Message
from textual.widgets import Button, Input, Static

from .push_to_talk import PushToTalk

PLACEHOLDERS = {
    "explain": "say what went wrong, then Enter",
    "yes_no": "y / n / u — or i to type",
    "value": "type a value, then Enter",
    "busy": "one moment…",
    "done": "it works — more feedback? or ctrl+r",
}

VALUE_EXAMPLES = {
    "m": "a distance, e.g. 30 cm, a foot, 0.3 m — then Enter",
    "deg": "an angle, e.g. 20 degrees, 15° — then Enter",
    "m/s": "a speed, e.g. 10 cm/s, 0.1 m/s — then Enter",
}


class AnswerBar(Vertical):
    BINDINGS = [
        Binding("y", "choose('yes')", "Yes", id="answer.yes"),
        Binding("n", "choose('no')", "No", id="answer.no"),
        Binding("u", "choose('unsure')", "Not sure", id="answer.unsure"),
        Binding("i", "type_answer", "Type", id="answer.type"),
        Binding("escape", "to_buttons", "Back to buttons", show=False, id="answer.buttons"),
        Binding("f2", "talk", "Talk", priority=True, id="answer.talk"),  # push-to-talk (speech)
    ]

    @dataclass
    class Submitted(Message):
        """The person pressed Enter in the text box."""

        text: str

    @dataclass
    class Chosen(Message):
        """A button or key gave a yes/no/unsure answer."""

        kind: str

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.mode = "busy"

    def compose(self):
        with Horizontal(id="answer-row"):
            yield Input(placeholder=PLACEHOLDERS["busy"], id="answer-input")
            # Push-to-talk lands here (parsec_tui/speech mounts its widget into #speech-slot).
            with Horizontal(id="speech-slot"):
                yield PushToTalk()
        with Horizontal(id="choice-row"):
            yield Button("Yes (y)", id="btn-yes", variant="success", classes="choice")
            yield Button("No (n)", id="btn-no", variant="error", classes="choice")
            yield Button("Not sure (u)", id="btn-unsure", classes="choice")

    @property
    def input(self) -> Input:
        return self.query_one("#answer-input", Input)

    def set_mode(self, mode: str, unit: str | None = None, suggested: str | None = None) -> None:
        self.mode = mode
        if mode != "busy":  # a new question or phase: a doubtful reading of the last one is moot
            self.query_one(PushToTalk).clear_confirmation()
        if mode != "busy":  # while thinking the buttons stay put, so focus does not jump away
            self.set_class(mode == "yes_no", "-yes-no")
        box = self.input
        if mode == "value" and suggested:
            box.placeholder = f"“yes” keeps {suggested}, or type another value"
        elif mode == "value":
            box.placeholder = VALUE_EXAMPLES.get(unit or "", PLACEHOLDERS["value"])
        else:
            box.placeholder = PLACEHOLDERS.get(mode, "")
        # Focus after the class change has been laid out (a hidden widget cannot take focus).
        if mode == "yes_no":
            self.call_after_refresh(self.query_one("#btn-yes", Button).focus)
        elif mode in ("explain", "value"):
            self.call_after_refresh(box.focus)
        self.refresh_bindings()

    def submit_spoken(self, text: str) -> None:
        """Recognised speech: treated exactly like text typed and sent with Enter."""
        text = text.strip()
        if text and self.mode != "busy":
            self.post_message(self.Submitted(text))

    def action_talk(self) -> None:
        self.query_one(PushToTalk).toggle()

    def set_speech_status(self, text: str) -> None:
        self.query_one("#speech-status", Static).update(text)

    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        if action in ("choose", "type_answer"):
            return self.mode == "yes_no"
        if action == "to_buttons":  # otherwise escape goes on to the app (cancel plan)
            return self.mode == "yes_no" and self.input.has_focus
        return True

    def action_choose(self, kind: str) -> None:
        self.post_message(self.Chosen(kind))

    def action_type_answer(self) -> None:
        self.input.focus()

    def action_to_buttons(self) -> None:
        self.query_one("#btn-yes", Button).focus()

    @on(Button.Pressed, ".choice")
    def _button(self, event: Button.Pressed) -> None:
        event.stop()
        kind = {"btn-yes": "yes", "btn-no": "no", "btn-unsure": "unsure"}[event.button.id or ""]
        self.post_message(self.Chosen(kind))

    @on(Input.Submitted, "#answer-input")
    def _submitted(self, event: Input.Submitted) -> None:
        event.stop()
        text = event.value.strip()
        if not text or self.mode == "busy":
            return
        event.input.value = ""
        self.query_one(PushToTalk).clear_confirmation()  # typed instead of choosing
        self.post_message(self.Submitted(text))
