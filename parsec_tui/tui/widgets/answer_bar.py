"""The input bar: a text box, Yes / No / Not sure buttons, numbered choices, and the slot
for push-to-talk.

What it asks for is one ``Prompt``: ``explain`` (free text), ``yes_no`` (buttons focused
so the y / n / u keys answer at once; ``i`` moves to the text box for typed words),
``value`` (text box for "30 cm"), ``choice`` (numbered options, focused: a digit key, Enter or a
click on one, or words typed),
``busy`` (the robot is working) and ``done``. The text box takes typing in every mode:
what is sent while the robot works is queued by the screen and shown here as pending.

Speech (parsec_tui/speech) plugs in here: its push-to-talk widget sits in
``#speech-slot``, reads the pending question from ``prompt`` and hands recognised text to
``submit_spoken(text)``, which goes the same way as typed text.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from rich.text import Text
from textual import on
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.message import Message
from textual.widgets import Button, Input, OptionList, Static

from .push_to_talk import PushToTalk

if TYPE_CHECKING:
    from parsec_tui.core.domain import Domain
    from parsec_tui.core.turns import Question

PLACEHOLDERS = {
    "explain": "what went wrong? (Enter)",
    "yes_no": "y / n / u, or i to type",
    "value": "type a value, then Enter",
    "choice": "a number, or say it in words",
    "busy": "type ahead: it is queued",
    "done": "more feedback? (Enter)",
    "off": "",
}

VALUE_EXAMPLES = {
    "m": "e.g. 30 cm, a foot, 0.3 m",
    "deg": "e.g. 20 degrees, 15°",
    "m/s": "e.g. 10 cm/s, 0.1 m/s",
}


@dataclass(frozen=True)
class Prompt:
    """What the bar asks for now."""

    mode: str = "busy"  # explain | yes_no | value | choice | busy | done | off
    question: Question | None = None  # the pending question (speech listens for its answers)
    unit: str | None = None  # value questions: the SI unit
    suggested: str | None = None  # value questions: a value read from the explanation ("30 cm");
    # explain: the last explanation, heard again on an empty Enter
    options: tuple[str, ...] = ()  # choice questions, numbered from 1


class AnswerBar(Vertical):
    BINDINGS = [
        # the buttons show their keys ("Yes (y)"): the footer keeps its room for the rest
        Binding("y", "choose('yes')", "Yes", id="answer.yes", show=False),
        Binding("n", "choose('no')", "No", id="answer.no", show=False),
        Binding("u", "choose('unsure')", "Not sure", id="answer.unsure", show=False),
        Binding("i", "type_answer", "Type", id="answer.type", show=False),
        Binding("question_mark", "choose('why')", "Why?", id="answer.why", show=False),
        *[Binding(str(i), f"option({i})", f"Choice {i}", show=False, id=f"answer.option{i}") for i in range(1, 10)],
        Binding("escape", "to_buttons", "Back to buttons", show=False, id="answer.buttons"),
        Binding("f2", "talk", "Talk", priority=True, id="answer.talk", show=False),  # the Talk button shows it
        # before the focused list or button: the Enter a person types after an option's digit
        Binding("enter", "absorb_enter", show=False, priority=True, id="answer.absorb_enter"),
    ]

    @dataclass
    class Submitted(Message):
        """The person sent text (Enter in the box, or speech)."""

        text: str

    @dataclass
    class Chosen(Message):
        """A button or key gave an answer: "yes", "no", "unsure", option ``index`` (from 1), or
        "why" (not an answer: the reason for the question)."""

        kind: str
        index: int | None = None

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.prompt = Prompt()
        self.domain: Domain | None = None  # the scenario's (speech adapts to its words)
        # an option's digit answered: the Enter typed after it (as after a number anywhere)
        # belongs to that answer, not to the next question's focused button or list
        self._digit_answered = False

    @property
    def mode(self) -> str:
        return self.prompt.mode

    def compose(self):
        yield OptionList(id="choice-list")
        with Horizontal(id="answer-row"):
            # no select-on-focus: the first key typed from another pane would be selected
            # by the focus it gives the box, and the next key would replace it
            yield Input(placeholder=PLACEHOLDERS["busy"], id="answer-input", select_on_focus=False)
            with Horizontal(id="speech-slot"):
                yield PushToTalk()
        with Horizontal(id="choice-row"):
            yield Button("Yes (y)", id="btn-yes", variant="success", classes="choice")
            yield Button("No (n)", id="btn-no", variant="error", classes="choice")
            yield Button("Not sure (u)", id="btn-unsure", classes="choice")
            yield Button("Why (?)", id="btn-why", classes="choice")
        yield Static("", id="pending")

    @property
    def input(self) -> Input:
        return self.query_one("#answer-input", Input)

    def ask(self, prompt: Prompt) -> None:
        """Show ``prompt``; focus goes where the answer is given (buttons or the text box)."""
        before, self.prompt = self.prompt, prompt
        mode = prompt.mode
        if mode != "busy":  # a new question or phase: a doubtful spoken reading of the last one is moot
            self.query_one(PushToTalk).clear_confirmation()
            # while busy the buttons stay, so a y typed ahead still answers the next question
            self.set_class(mode == "yes_no", "-yes-no")
            self.set_class(mode == "choice", "-choice")
        if prompt.options != before.options or mode != before.mode:
            choices = self.query_one("#choice-list", OptionList)
            choices.clear_options()
            choices.add_options([f"{i}. {o}" for i, o in enumerate(prompt.options, start=1)])
            choices.highlighted = 0 if prompt.options else None
        box = self.input
        if mode == "value" and prompt.suggested:
            box.placeholder = f"Enter or “yes” keeps {prompt.suggested}; or type another value"
        elif mode == "value":
            box.placeholder = VALUE_EXAMPLES.get(prompt.unit or "", PLACEHOLDERS["value"])
        elif mode == "explain" and prompt.suggested:
            box.placeholder = "Enter: use what you said"
        else:
            box.placeholder = PLACEHOLDERS.get(mode, "")
        # Focus after the class change has been laid out (a hidden widget cannot take focus).
        if mode == "yes_no" and not box.value:
            self.call_after_refresh(self.query_one("#btn-yes", Button).focus)
        elif mode == "choice" and not box.value:  # digits choose; other keys go to the text box
            self.call_after_refresh(self.query_one("#choice-list", OptionList).focus)
        elif mode in ("explain", "value", "choice", "done") or (mode == "busy" and before.mode != "yes_no"):
            self.call_after_refresh(box.focus)
        self.refresh_bindings()

    def pending_question(self) -> Question | None:
        """The question waiting for an answer (push-to-talk listens for its answers)."""
        return self.prompt.question if self.mode in ("yes_no", "value", "choice") else None

    def show_pending(self, texts: Sequence[str]) -> None:
        """What the person sent while the robot worked, in the order it will be used."""
        pending = self.query_one("#pending", Static)
        pending.update(Text("queued: " + " · ".join(f"“{t}”" for t in texts), style="italic") if texts else "")
        pending.display = bool(texts)

    def submit_spoken(self, text: str) -> None:
        """Recognised speech: treated exactly like text typed and sent with Enter."""
        text = text.strip()
        if text:
            self.post_message(self.Submitted(text))

    def action_talk(self) -> None:
        self.query_one(PushToTalk).toggle()

    def set_speech_status(self, text: str) -> None:
        self.query_one("#speech-status", Static).update(text)

    def _buttons_shown(self) -> bool:
        return self.has_class("-yes-no") and self.mode in ("yes_no", "busy")

    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        if action == "choose" and parameters and parameters[0] == "why":  # any open question, a key away
            return self.mode in ("yes_no", "value", "choice") and not self.input.has_focus
        if action in ("choose", "type_answer"):
            return self._buttons_shown() and not self.input.has_focus
        if action == "option":
            index = parameters[0] if parameters else 0
            return self.mode == "choice" and isinstance(index, int) and index <= len(self.prompt.options) \
                and not self.input.has_focus
        if action == "absorb_enter":  # else Enter goes on to the focused widget
            return self._digit_answered and not (self.input.has_focus and self.input.value)
        if action == "to_buttons":  # otherwise escape goes on to the screen (cancel plan)
            return self._buttons_shown() and self.input.has_focus and not self.input.value
        return True

    def action_choose(self, kind: str) -> None:
        self._digit_answered = False
        self.post_message(self.Chosen(kind))

    def action_option(self, index: int) -> None:
        self._digit_answered = True
        self.post_message(self.Chosen("option", index))

    def action_absorb_enter(self) -> None:
        self._digit_answered = False  # one Enter: the next one is the person's again

    def action_type_answer(self) -> None:
        self.input.focus()

    def action_to_buttons(self) -> None:
        self.query_one("#btn-yes", Button).focus()

    @on(Button.Pressed, ".choice")
    def _button(self, event: Button.Pressed) -> None:
        event.stop()
        kind = {"btn-yes": "yes", "btn-no": "no", "btn-unsure": "unsure", "btn-why": "why"}[event.button.id or ""]
        self._digit_answered = False
        self.post_message(self.Chosen(kind))

    @on(OptionList.OptionSelected, "#choice-list")
    def _option(self, event: OptionList.OptionSelected) -> None:
        event.stop()
        if self.mode == "choice":
            self._digit_answered = False
            self.post_message(self.Chosen("option", event.option_index + 1))

    @on(Input.Submitted, "#answer-input")
    def _submitted(self, event: Input.Submitted) -> None:
        event.stop()
        text = event.value.strip()
        if not text and self.mode == "value" and self.prompt.suggested:
            text = "yes"  # Enter on an empty box keeps the suggested value, as the placeholder says
        if not text and self.mode == "explain" and self.prompt.suggested:
            text = self.prompt.suggested  # the last explanation again, as the placeholder says
        if not text:
            event.input.value = ""  # only spaces: the box shows its hint again
            return
        event.input.value = ""
        self._digit_answered = False
        self.query_one(PushToTalk).clear_confirmation()  # typed instead of choosing
        self.post_message(self.Submitted(text))
