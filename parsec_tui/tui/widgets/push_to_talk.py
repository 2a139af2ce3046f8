"""Push-to-talk: F2 (or the Talk button) records one utterance.

An explanation goes into the answer box, where the person sends it with Enter or edits it
first. An answer to a pending question is used at once when the recognisers are sure of it
(``Transcript.confident``); when they doubt it, the robot asks back in one short turn ("I
heard “thirty centimetres” — right?") with the readings as choices (Enter takes the heard
one, the other buttons an alternative, "No" asks to say or type it again). A doubtful reading
never reaches the dialogue without the person choosing it.

Terminals send no key-release events, so "push" is a toggle: F2 starts listening, the end
of the utterance is detected by itself (silence after speech), and F2 again stops early.
While a yes/no or value question is pending the recogniser listens for answers only (the
answer grammar of ``parsec_tui.speech``); otherwise for a free explanation.

Without PortAudio or a microphone the first F2 shows a short notice and typed input carries
on (nothing is probed at start-up, so the widget looks the same on every machine). Tests give it a ``source_factory`` that plays a WAV file (``FakeAudioSource``).
"""

from __future__ import annotations

import logging
import threading
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

from textual import on, work
from textual.containers import Horizontal
from textual.message import Message
from textual.widgets import Button, Input, Static

from parsec_tui.logs import record

if TYPE_CHECKING:
    from parsec_tui.core.domain import Domain
    from parsec_tui.core.turns import Question

log = logging.getLogger(__name__)


@runtime_checkable
class SpeechHost(Protocol):
    """What push-to-talk needs of the bar it sits in (the answer bar implements it)."""

    domain: Domain | None  # the scenario's: recognition adapts to its words

    @property
    def input(self) -> Input:
        """The text box an explanation is put in, for the person to send or edit."""

    def pending_question(self) -> Question | None:
        """The question waiting for an answer (None while explaining or busy)."""

    def submit_spoken(self, text: str) -> None:
        """Use ``text`` as if it had been typed and sent."""

IDLE, STARTING, LISTENING, DECODING, OFF, CONFIRMING = "idle", "starting", "listening", "decoding", "off", "confirming"
LABELS = {
    IDLE: "F2 talk",
    STARTING: "starting speech…",
    LISTENING: "● listening… (F2 stops)",
    DECODING: "recognising…",
    OFF: "speech off",
    CONFIRMING: "right?",
}


def default_speech_factory(domain: Any):
    """The engine ``parsec-tui transcribe`` uses too: Vosk when a model is configured
    ($PARSEC_VOSK_MODEL or the config file), else Whisper tiny.en, else Moonshine (English
    models set-up installs), else PocketSphinx."""
    from parsec_tui.speech import SpeechInput
    from parsec_tui.speech.speech_input import default_engine

    return SpeechInput(default_engine(), domain=domain)


def _engine_hint() -> str:
    """Which engine F2 uses and, with no Vosk model set, how to add one (the status tooltip)."""
    try:
        from parsec_tui.speech.config import how_to_add_vosk_model, resolve_vosk_model

        setting = resolve_vosk_model()
    except Exception as exc:  # a broken config file: say so, PocketSphinx still works
        record(log, "the speech configuration", exc, logging.WARNING)
        return f"Speech: PocketSphinx (built-in English). {exc}"
    if setting.path is None:
        from parsec_tui.speech.engines import moonshine_model_dir, whisper_model_dir

        if whisper_model_dir() is not None:
            return ("Speech: Whisper tiny.en (English, offline; prompted with the scene's words and the question; "
                    "doubtful answers are asked back). " + how_to_add_vosk_model().split(". ", 1)[1])
        if moonshine_model_dir() is not None:
            return ("Speech: Moonshine tiny-en (built-in English; answers checked against PocketSphinx's "
                    "answer grammar). " + how_to_add_vosk_model().split(". ", 1)[1])
        return how_to_add_vosk_model()
    return f"Speech: Vosk, model {setting.path} (from {setting.source})"


class PushToTalk(Horizontal):
    """Mounted in the answer bar's #speech-slot."""

    DEFAULT_CSS = """
    PushToTalk { width: auto; height: 3; align: center middle; }
    PushToTalk Button { min-width: 10; margin: 0 1 0 0; }
    PushToTalk #speech-status { width: auto; max-width: 48; color: $text-muted; }
    PushToTalk.-listening #speech-status { color: $error; text-style: bold; }
    PushToTalk #ptt-confirm { width: auto; height: 3; display: none; }
    PushToTalk.-confirming #ptt-confirm { display: block; }
    PushToTalk.-confirming #ptt-button { display: none; }
    PushToTalk #ptt-confirm Button { min-width: 6; margin: 0 1 0 0; }
    """

    @dataclass
    class Heard(Message):
        """An utterance was recognised (already placed in the answer box)."""

        transcript: Any

    @dataclass
    class Confirming(Message):
        """A doubtful answer is being asked back: ``choices[0]`` is what was heard."""

        transcript: Any
        choices: tuple[str, ...]

    @dataclass
    class Notice(Message):
        """Speech cannot be used (no microphone, bad model): shown, typed input carries on."""

        text: str

    def __init__(self, speech_factory: Callable[[Any], Any] | None = None,
                 source_factory: Callable[[], Any] | None = None, **kwargs) -> None:
        kwargs.setdefault("id", "push-to-talk")
        super().__init__(**kwargs)
        self.speech_factory = speech_factory or default_speech_factory
        self.source_factory = source_factory
        self.speech: Any = None
        self._speech_domain: Any = None
        self.state = IDLE
        self.notice: str | None = None
        self.last_transcript: Any = None
        self.choices: tuple[str, ...] = ()  # readings offered while confirming
        self.confirmations = 0  # doubtful answers asked back this session

    def on_unmount(self) -> None:
        # The decoder process goes with the widget (a new app, or a test's, starts its own);
        # off the UI thread, as close() waits for a decode in progress.
        speech, self.speech = self.speech, None
        if speech is not None:
            threading.Thread(target=speech.close, name="speech-close", daemon=True).start()

    def compose(self):
        yield Button("Talk", id="ptt-button")
        yield Horizontal(id="ptt-confirm")
        # id kept from the answer bar's placeholder, so its set_speech_status() still works
        status = Static(LABELS[IDLE], id="speech-status")
        status.tooltip = _engine_hint()
        yield status

    # ------------------------------------------------------------------ state
    def _set_state(self, state: str, text: str | None = None) -> None:
        self.state = state
        self.set_class(state == LISTENING, "-listening")
        self.set_class(state == CONFIRMING, "-confirming")
        label = text if text is not None else LABELS.get(state, state)
        if state == IDLE and self.speech is not None and text is None:
            label = f"F2 talk · {self.speech.engine_name}"
        self.query_one("#speech-status", Static).update(label)
        self.query_one("#ptt-button", Button).label = "Stop" if state == LISTENING else "Talk"

    def _show_notice(self, text: str, say: bool = True) -> None:
        self.notice = text
        short = "no microphone — type instead" if "microphone" in text else text
        self._set_state(IDLE, short)
        self.query_one("#speech-status", Static).tooltip = text
        if say:
            self.post_message(self.Notice(text))

    # ------------------------------------------------------------------ actions
    @on(Button.Pressed, "#ptt-button")
    def _pressed(self, event: Button.Pressed) -> None:
        event.stop()
        self.toggle()

    @on(Button.Pressed, "#ptt-confirm Button")
    def _chosen(self, event: Button.Pressed) -> None:
        event.stop()
        name = event.button.name or ""
        if name.startswith("choice-"):
            self.choose(int(name.split("-", 1)[1]))
        else:
            self.choose(None)

    def toggle(self) -> None:
        """Start listening, or stop the utterance being recorded."""
        if self.state == CONFIRMING:
            self.clear_confirmation()  # say it again instead
        if self.state in (LISTENING, STARTING):
            if self.speech is not None:
                self.speech.stop()
            return
        if self.state == DECODING:
            return
        self._set_state(STARTING)
        self.listen_worker(self._current_mode(), self._current_domain(), self._current_question())

    def _question(self) -> Question | None:
        """The question the answer bar asks now (None while explaining or busy)."""
        bar = self._answer_bar()
        return bar.pending_question() if bar is not None else None

    def _current_mode(self) -> str:
        from parsec_tui.speech import mode_for

        question = self._question()
        return mode_for(question) if question is not None else "free"

    def _current_question(self) -> str | None:
        """The pending question's text: Whisper is prompted with it."""
        question = self._question()
        return question.text if question is not None else None

    def _current_domain(self) -> Domain | None:
        bar = self._answer_bar()
        return bar.domain if bar is not None else None

    @work(thread=True, exclusive=True, group="speech", exit_on_error=False, description="listen")
    def listen_worker(self, mode: str, domain: Any, question: str | None = None) -> None:
        from parsec_tui.speech import SpeechError

        call = self.app.call_from_thread
        try:
            if self.speech is None or self._speech_domain is not domain:
                if self.speech is not None:
                    self.speech.close()  # the old scene's decoder process goes with it
                self.speech = self.speech_factory(domain)
                self._speech_domain = domain
                self.speech.start()
            source = self.source_factory() if self.source_factory is not None else None
            transcript = self.speech.listen(mode, on_state=lambda s: call(self._set_state, s), source=source,
                                            question=question)
        except SpeechError as exc:
            call(self._show_notice, str(exc))
            return
        except Exception as exc:  # an engine fault must not take the app down
            record(log, "speech recognition", exc, logging.WARNING)
            call(self._show_notice, f"speech failed ({exc.__class__.__name__}: {exc}); type instead")
            return
        call(self._heard, transcript)

    def _heard(self, transcript: Any) -> None:
        self.last_transcript = transcript
        if not transcript.text:
            self._set_state(IDLE, "didn't catch that — F2 to try again, or type")
            return
        bar = self._answer_bar()
        asking = self._question() is not None and getattr(transcript, "mode", "free") != "free"
        if asking and getattr(transcript, "confident", False) and bar is not None:
            self._set_state(IDLE, f"heard ({transcript.engine})")
            self.post_message(self.Heard(transcript))
            bar.submit_spoken(transcript.text)  # sure of it: used like a typed answer
            return
        if asking:
            self.ask_back(transcript)
            return
        box = self._answer_input()
        if box is not None:
            box.value = transcript.text  # an explanation: shown for sending (Enter) or editing
            box.cursor_position = len(box.value)
            box.focus()
        self._set_state(IDLE, f"heard ({transcript.engine}) — Enter to use, or edit")
        self.post_message(self.Heard(transcript))

    # ------------------------------------------------------------------ confirmation
    def ask_back(self, transcript: Any) -> None:
        """One short turn: "I heard “X” — right?", with X and the alternatives as choices."""
        choices = tuple(dict.fromkeys([transcript.text, *getattr(transcript, "alternatives", ())]))[:3]
        self.choices = choices
        self.confirmations += 1
        # the screen says it in the conversation ("I heard “X” or “Y”: which is right?")
        panel = self.query_one("#ptt-confirm", Horizontal)
        panel.remove_children()
        buttons = [Button(f"{c}", name=f"choice-{i}", variant="success" if i == 0 else "default")
                   for i, c in enumerate(choices)]
        buttons.append(Button("No", name="none", variant="error"))
        panel.mount_all(buttons)
        self._set_state(CONFIRMING)
        self.post_message(self.Confirming(transcript, choices))
        self.call_after_refresh(self._focus_first_choice, buttons[0])

    def _focus_first_choice(self, button: Button) -> None:
        """Enter takes the heard reading, unless the person already began typing an answer
        (the refresh comes later on a loaded machine: it must not steal the text box)."""
        box = self._answer_input()
        if self.state == CONFIRMING and button.is_attached and not (box is not None and box.value.strip()):
            button.focus()

    def choose(self, index: int | None) -> None:
        """The person picked ``choices[index]`` (None: none of them)."""
        if self.state != CONFIRMING:
            return
        choices = self.choices
        self.clear_confirmation()
        bar = self._answer_bar()
        if index is None or not (0 <= index < len(choices)):
            self._set_state(IDLE, "say it again (F2) or type it")
            box = self._answer_input()
            if box is not None:
                box.focus()
            return
        if bar is not None:
            bar.submit_spoken(choices[index])

    def clear_confirmation(self) -> None:
        """Drop the choices (an answer was typed, the question changed, or F2 again)."""
        if self.state != CONFIRMING:
            return
        self.choices = ()
        self.query_one("#ptt-confirm", Horizontal).remove_children()
        self._set_state(IDLE)

    def _answer_bar(self) -> SpeechHost | None:
        for node in self.ancestors:
            if isinstance(node, SpeechHost):
                return node
        return None

    def _answer_input(self) -> Input | None:
        bar = self._answer_bar()
        return bar.input if bar is not None else None
