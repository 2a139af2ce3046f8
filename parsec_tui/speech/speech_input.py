"""``SpeechInput``: the one speech front the TUI, the CLI and the script runner use.

    speech = SpeechInput("pocketsphinx", domain=scenario.domain)   # cheap; engine loads on first use
    speech.start()                                 # optional: load now (in a worker thread)
    t = speech.listen("free", on_state=print)      # blocks until the utterance ends
    t.text, t.engine, t.audio_seconds, t.decode_seconds

Recognised text is noisy: show ``t.text`` to the user to confirm or edit before the
dialogue uses it. No microphone / no PortAudio raises ``MicrophoneUnavailable`` (a
``SpeechError``): show its message and carry on with typed input.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .audio import MAX_AUDIO_SECONDS, SAMPLE_RATE, AudioSource, MicrophoneSource, collect, microphone_status, read_wav
from .config import config_path, how_to_add_vosk_model, resolve_vosk_model
from .decoder_process import DecoderProcess, EngineSpec
from .engines import MODES, Engine, build_engine, moonshine_model_dir, whisper_model_dir
from .errors import AudioTooLong, SpeechError
from .vocabulary import DomainWords, load_domain_words

ENGINES = ("whisper", "moonshine", "pocketsphinx", "vosk")
LABELS = {"whisper": "whisper (tiny.en English)", "moonshine": "moonshine (tiny-en English)",
          "pocketsphinx": "pocketsphinx (built-in English)"}


def default_engine(vosk_model: str | Path | None = None) -> str:
    """The engine to use when none is named: Vosk when a model is set (flag/env/config), else
    Whisper tiny.en when set-up installed it, else Moonshine, else PocketSphinx (always there)."""
    if resolve_vosk_model(vosk_model).path is not None:
        return "vosk"
    if whisper_model_dir() is not None:
        return "whisper"
    return "moonshine" if moonshine_model_dir() is not None else "pocketsphinx"


def run_interruptible(fn: Callable[[], Any]) -> Any:
    """``fn()``, but Ctrl-C stops the wait within ~0.1 s even while a C decoder holds the thread.

    A signal is handled only between Python bytecodes of the main thread, so a 30 s window in
    CTranslate2 or PocketSphinx would delay Ctrl-C until it returns; the decode runs in a daemon
    thread and the main thread waits in short steps. Off the main thread (the TUI's workers),
    ``fn`` just runs.
    """
    if threading.current_thread() is not threading.main_thread():
        return fn()
    box: dict[str, Any] = {}

    def run() -> None:
        try:
            box["value"] = fn()
        except BaseException as exc:  # handed to the waiting thread
            box["error"] = exc

    worker = threading.Thread(target=run, name="speech-decode", daemon=True)
    worker.start()
    while worker.is_alive():
        worker.join(0.1)  # KeyboardInterrupt is raised here; the daemon thread dies with the process
    if "error" in box:
        raise box["error"]
    return box.get("value")

# listening states passed to on_state, in order
LISTENING, DECODING, DONE = "listening", "decoding", "done"


@dataclass(frozen=True)
class Transcript:
    """What was heard: ``text`` to show (a partial grammar path completed to a whole answer), ``heard`` raw."""

    text: str
    engine: str
    audio_seconds: float
    decode_seconds: float
    mode: str = "free"
    heard: str = ""
    # False when an answer should be confirmed before use (see answers.fuse_readings)
    confident: bool = True
    # other readings with another meaning, offered as choices when the answer is confirmed
    alternatives: tuple[str, ...] = ()

    def as_json(self) -> dict[str, Any]:
        """The ``transcribe --json`` object (answers also say whether they need confirming)."""
        d = asdict(self)
        keys = ["text", "engine", "audio_seconds", "decode_seconds"]
        if self.mode != "free":
            keys += ["mode", "confident", "alternatives"]
        return {k: list(d[k]) if k == "alternatives" else d[k] for k in keys}


def mode_for(question: Any) -> str:
    """Listening mode for a pending core ``Question`` (or None when the user explains freely)."""
    kind = getattr(question, "kind", None)
    if kind == "value":
        lifted = getattr(question, "lifted_type", None)
        return f"value:{lifted}" if f"value:{lifted}" in MODES else "value"
    return "yes_no" if kind == "yes_no" else "free"


class SpeechInput:
    """One speech engine adapted to one domain, plus the microphone.

    The engine runs in a child process (``decoder_process``) unless ``isolated=False``: a
    decode then never holds the caller's main thread, whatever the engine does with the GIL.
    ``builder`` ("module:function", tests) builds another engine in its place.
    """

    def __init__(self, engine: str = "pocketsphinx", domain: Any = None,
                 vosk_model: str | Path | None = None, isolated: bool = True, builder: str | None = None):
        if engine not in ENGINES:
            raise SpeechError(f"unknown speech engine '{engine}' (choose {', '.join(ENGINES)})")
        self.engine_name = engine
        self.domain = domain
        self.vosk_setting = resolve_vosk_model(vosk_model) if engine == "vosk" else None
        if engine == "vosk" and self.vosk_setting.path is None:
            raise SpeechError("the Vosk engine needs a model directory: unpack a Vosk model (e.g. "
                              "vosk-model-small-en-us) and pass --vosk-model DIR, set $PARSEC_VOSK_MODEL, "
                              f"or put vosk_model = \"DIR\" in {config_path()}")
        self.isolated = isolated
        self.builder = builder
        self._words: DomainWords | None = None
        self._engine: Engine | DecoderProcess | None = None
        self._lock = threading.Lock()
        self._source: AudioSource | None = None

    # --- engine ---------------------------------------------------------------------------
    @property
    def words(self) -> DomainWords:
        if self._words is None:
            self._words = load_domain_words(self.domain)
        return self._words

    def start(self) -> Engine | DecoderProcess:
        """Start the engine (blocks until it can decode an explanation; call it in a worker).

        Only what an explanation needs is loaded now; what answers add (PocketSphinx's
        grammars, Whisper's second reading) loads in the background right after."""
        with self._lock:
            if self._engine is None:
                vosk = str(self.vosk_setting.path) if self.vosk_setting is not None else None

                def spec() -> EngineSpec:
                    return EngineSpec(self.engine_name, self.words, vosk, self.builder)

                if self.isolated:  # the child imports its engine while the domain is read here
                    self._engine = DecoderProcess(spec, self.engine_name).start()
                else:
                    from .decoder_process import _build

                    self._engine = _build(spec())
            return self._engine

    def close(self) -> None:
        """Stop the engine (its process, when isolated); the next use starts it again."""
        with self._lock:
            engine, self._engine = self._engine, None
        if isinstance(engine, DecoderProcess):
            engine.close()

    @property
    def started(self) -> bool:
        return self._engine is not None

    @property
    def start_seconds(self) -> float:
        return self._engine.start_seconds if self._engine else 0.0

    def describe(self) -> str:
        """Engine label for the UI, e.g. 'pocketsphinx (built-in English)'."""
        if self.engine_name in LABELS:
            return LABELS[self.engine_name]
        return f"vosk ({self.vosk_setting.path})"

    def status_hint(self) -> str:
        """What the UI shows about speech: the active engine, and how to add Vosk if not set."""
        if self.engine_name == "vosk":
            return f"Speech: Vosk, model {self.vosk_setting.path} (from {self.vosk_setting.source})"
        setting = resolve_vosk_model()
        if self.engine_name == "whisper":
            return ("Speech: Whisper tiny.en (English, offline; prompted with this scene's words and the "
                    "question; doubtful answers are asked back)"
                    + ("" if setting.path is None else f"; a Vosk model is set ({setting.path}): "
                       "start with --engine vosk to use it"))
        if self.engine_name == "moonshine":
            return ("Speech: Moonshine tiny-en (English; answers checked against PocketSphinx's grammar)"
                    + ("" if setting.path is None else f"; a Vosk model is set ({setting.path}): "
                       "start with --engine vosk to use it"))
        if setting.path is None:
            return how_to_add_vosk_model()
        return (f"Speech: PocketSphinx (built-in English); a Vosk model is set ({setting.path}): "
                "start with --engine vosk to use it")

    # --- recognition ------------------------------------------------------------------------
    def transcribe_samples(self, samples: np.ndarray, mode: str = "free", question: str | None = None) -> Transcript:
        """Recognise one utterance; ``question`` is the pending question's text (Whisper's prompt)."""
        if mode not in MODES:
            raise SpeechError(f"unknown listening mode '{mode}' (expected one of {', '.join(MODES)})")
        seconds = len(samples) / SAMPLE_RATE
        if seconds > MAX_AUDIO_SECONDS:
            raise AudioTooLong(f"{seconds:.0f} s of audio: one turn takes at most {MAX_AUDIO_SECONDS:.0f} s; "
                               "say it in shorter parts")
        engine = self.start()
        if isinstance(engine, DecoderProcess):
            result = engine.decode(samples, mode, question)  # waits on a pipe: Ctrl-C ends the wait
        else:
            result = run_interruptible(lambda: engine.decode(samples, mode, question))
        return Transcript(text=result.text, engine=self.engine_name, audio_seconds=round(seconds, 3),
                          decode_seconds=round(result.decode_seconds, 3), mode=mode, heard=result.text,
                          confident=result.confident, alternatives=tuple(result.nbest if mode != "free" else ()))

    def transcribe_wav(self, path: str | Path, mode: str = "free", question: str | None = None) -> Transcript:
        return self.transcribe_samples(read_wav(path), mode, question)

    def listen(self, mode: str = "free", on_state: Callable[[str], None] | None = None,
               source: AudioSource | None = None, question: str | None = None) -> Transcript:
        """Record one utterance (microphone unless ``source`` is given) and recognise it.

        Blocks: call it from a worker thread. ``on_state`` gets "listening", "decoding",
        "done". Raises ``MicrophoneUnavailable`` when there is no usable microphone.
        """
        notify = on_state or (lambda state: None)
        self.start()
        source = source or MicrophoneSource()
        self._source = source
        try:
            notify(LISTENING)
            samples = collect(source)
        finally:
            self._source = None
        notify(DECODING)
        transcript = self.transcribe_samples(samples, mode, question)
        notify(DONE)
        return transcript

    def stop(self) -> None:
        """Push-to-talk released: end the current utterance now (safe from any thread)."""
        source = self._source
        if source is not None:
            source.stop()

    @staticmethod
    def microphone_notice() -> str | None:
        """None when a microphone can be used, else the notice to show (typed input carries on)."""
        return microphone_status()


# The engines script turns reuse, newest last. Each holds a decoder process (and a model in
# memory), so only the last few are kept: a process that reads many scenarios in turn (a
# test run, a batch of scripts) would otherwise keep one process per scenario alive.
_CACHE: OrderedDict[tuple, SpeechInput] = OrderedDict()
_CACHE_SIZE = 2


def transcribe_file(path: str | Path, scenario: Any = None, mode: str = "free",
                    engine: str | None = None, vosk_model: str | Path | None = None,
                    question: str | None = None) -> Transcript:
    """Recognise one WAV file (script turns that name a WAV); engines are reused per process.

    ``scenario`` may be a Scenario, a Domain, a domain YAML path, or None (kitchen domain);
    ``engine`` None is the product's default (``default_engine``, as push-to-talk and
    ``transcribe``); ``question`` the pending question's text (Whisper is prompted with it).
    """
    engine = engine or default_engine(vosk_model)
    domain = getattr(scenario, "domain", scenario)  # a Scenario adapts speech through its domain
    key = (engine, str(vosk_model), id(domain) if domain is not None and not isinstance(domain, (str, Path))
           else str(domain))
    speech = _CACHE.pop(key, None) or SpeechInput(engine, domain=domain, vosk_model=vosk_model)
    _CACHE[key] = speech  # the cached one holds its domain, so the id in the key is not reused
    while len(_CACHE) > _CACHE_SIZE:
        _CACHE.popitem(last=False)[1].close()
    return speech.transcribe_wav(path, mode, question)


def script_turn_text(text: str, base_dir: str | Path = ".", scenario: Any = None, mode: str = "free",
                     engine: str | None = None, vosk_model: str | Path | None = None,
                     question: str | None = None) -> str:
    """A script turn's text: itself, or what is heard in the WAV file it names.

    ``explain: recordings/spilled.wav`` or ``answer: yes.wav`` (paths relative to the script's
    folder, ``base_dir``); ``mode`` is ``mode_for(question)`` and ``question`` its text for an
    answer. The engine is the product's default unless named. Raises SpeechError (e.g.
    AudioFileError for a missing file) with a message fit for the user.
    """
    stripped = text.strip()
    if not stripped.lower().endswith(".wav"):
        return text
    path = Path(stripped)
    if not path.is_absolute():
        path = Path(base_dir) / path
    return transcribe_file(path, scenario=scenario, mode=mode, engine=engine, vosk_model=vosk_model,
                           question=question).text
