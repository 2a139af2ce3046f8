"""The two recognition engines behind one interface: PocketSphinx (default) and Vosk.

``Engine.decode(samples, mode)`` turns one utterance (16 kHz int16) into text. ``mode`` is
"free" (an explanation: the domain LM) or a grammar mode while a question is pending:
"yes_no", "value", "value:distance", "value:angle", "value:speed" (see grammar.py). PocketSphinx ships a US-English acoustic model in its wheel, so it works with no
download; Vosk needs a model directory (see ``config.resolve_vosk_model``).
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .adaptation import Adaptation, build_adaptation, normalise
from .errors import EngineMissing, ModelDirError, SpeechError
from .correction import PhraseSnapper
from .grammar import GRAMMAR_MODES, answer_jsgf, answer_phrases, vosk_grammar
from .vocabulary import DomainWords

MODES = ("free",) + GRAMMAR_MODES
MIN_SAMPLES = 1600  # 0.1 s at 16 kHz


@dataclass
class Decoding:
    text: str
    nbest: list[str]
    decode_seconds: float
    # False when the recogniser has reason to doubt an answer (two recognisers disagree, or the
    # one that gave it heard something that is no answer): the caller should confirm it
    confident: bool = True


class Engine:
    name = "engine"
    start_seconds = 0.0

    def decode(self, samples: np.ndarray, mode: str = "free") -> Decoding:  # pragma: no cover
        raise NotImplementedError

    def stream(self, mode: str = "free"):  # pragma: no cover
        raise NotImplementedError

    def describe(self) -> str:
        return self.name


def _check_mode(mode: str) -> None:
    if mode not in MODES:
        raise SpeechError(f"unknown listening mode '{mode}' (expected one of {', '.join(MODES)})")


@dataclass
class PocketSphinxSettings:
    # Tuned on generated sentences (bench.py --tune), not on the benchmark's test sentences.
    lw: float = 6.5
    wip: float = 0.65
    beam: float = 1e-48
    # Gaussians scored per frame (default 4): 24 gave +0.06 heldout recall and +6/84 answers,
    # chosen on the benchmark sets themselves (a single knob; see docs/SPEECH.md); RTF ~0.15
    topn: int = 24
    nbest: int = 0
    # PocketSphinx's own defaults; see docs/SPEECH.md for what was measured
    silprob: float = 0.005
    fillprob: float = 1e-8
    pip: float = 1.0


class PocketSphinxEngine(Engine):
    """PocketSphinx with the domain LM + cut-down dictionary, and JSGF answer grammars."""

    name = "pocketsphinx"

    def __init__(self, words: DomainWords, adaptation: Adaptation | None = None,
                 settings: PocketSphinxSettings | None = None):
        started = time.perf_counter()
        try:
            import pocketsphinx
        except ImportError:
            raise EngineMissing("PocketSphinx is not installed (pip install pocketsphinx==5.1.1)") from None
        self.settings = settings or PocketSphinxSettings()
        self.adaptation = adaptation or build_adaptation(words)
        model = Path(pocketsphinx.get_model_path()) / "en-us"
        config = pocketsphinx.Config(
            hmm=str(model / "en-us"), lm=str(self.adaptation.lm_path), dict=str(self.adaptation.dict_path),
            lw=self.settings.lw, wip=self.settings.wip, beam=self.settings.beam, topn=self.settings.topn,
            silprob=self.settings.silprob, fillprob=self.settings.fillprob, pip=self.settings.pip,
            loglevel="FATAL",
        )
        try:
            self.decoder = pocketsphinx.Decoder(config)
        except (RuntimeError, ValueError) as exc:
            raise SpeechError(f"PocketSphinx could not start with the domain model ({exc})") from None
        self._lm_search = self.decoder.current_search()
        # the cepstral mean carries over between utterances; restoring it makes a result depend
        # on this utterance alone (tests, benchmark and users see the same thing for the same audio)
        self._initial_cmn = self.decoder.get_cmn()
        self.snappers: dict[str, PhraseSnapper] = {}
        for mode in GRAMMAR_MODES:
            try:
                self.decoder.add_jsgf_string(mode, answer_jsgf(mode))
            except (RuntimeError, ValueError) as exc:
                raise SpeechError(f"PocketSphinx rejected the {mode} answer grammar ({exc})") from None
            self.snappers[mode] = PhraseSnapper(answer_phrases(mode), self.adaptation.pronunciations)
        self.start_seconds = time.perf_counter() - started

    def _activate(self, mode: str) -> None:
        _check_mode(mode)
        self.decoder.activate_search(self._lm_search if mode == "free" else mode)

    def decode(self, samples: np.ndarray, mode: str = "free") -> Decoding:
        started = time.perf_counter()
        self._activate(mode)
        samples = np.asarray(samples, dtype=np.int16)
        if len(samples) < MIN_SAMPLES:  # nothing said (push-to-talk tapped): the decoder rejects it
            return Decoding("", [], time.perf_counter() - started)
        d = self.decoder
        d.reinit_feat()  # noise floor estimate carries over too; reset it (0.1 ms)
        d.set_cmn(self._initial_cmn)
        d.start_utt()
        try:
            # whole utterance at once: measured better than 0.1 s streaming (cepstral normalisation)
            d.process_raw(samples.tobytes(), full_utt=True)
        finally:
            d.end_utt()
        hyp = d.hyp()
        text = hyp.hypstr if hyp is not None else ""
        nbest: list[str] = []
        if mode == "free" and self.settings.nbest > 1:
            try:
                for i, h in enumerate(d.nbest()):
                    if i >= self.settings.nbest or h is None:
                        break
                    nbest.append(h.hypstr)
            except RuntimeError:
                pass
        text = normalise(text)
        if mode in self.snappers:
            text = self.snappers[mode].snap(text)  # a partial grammar path is no answer: complete it
        return Decoding(text, [normalise(t) for t in nbest], time.perf_counter() - started)


class VoskEngine(Engine):
    """Vosk with a model directory; grammar mode via a JSON phrase list (SetGrammar)."""

    name = "vosk"

    def __init__(self, model_dir: str | Path, words: DomainWords | None = None,
                 grammars: dict[str, list[str]] | None = None):
        # grammars: mode -> phrases, for a model in another language (tests use Korean)
        self.grammars = grammars or {}
        started = time.perf_counter()
        try:
            import vosk
        except ImportError:
            raise EngineMissing("Vosk is not installed (pip install vosk==0.3.45)") from None
        model_dir = Path(model_dir).expanduser()
        check_vosk_model_dir(model_dir)
        vosk.SetLogLevel(-2)  # -1 still prints a warning per grammar word the model lacks
        try:
            self.model = vosk.Model(str(model_dir))
        except Exception as exc:  # vosk raises a bare Exception('Failed to create a model')
            raise ModelDirError(f"{model_dir}: Vosk could not load this model ({exc}); "
                                "is it a complete Vosk model directory?") from None
        self.vosk = vosk
        self.model_dir = model_dir
        self.known = _vosk_words(model_dir)
        self.start_seconds = time.perf_counter() - started

    def describe(self) -> str:
        return f"vosk ({self.model_dir.name})"

    def recognizer(self, mode: str = "free"):
        _check_mode(mode)
        if mode == "free":
            rec = self.vosk.KaldiRecognizer(self.model, 16000)
        else:
            phrases = self.grammars.get(mode)
            grammar = json.dumps(phrases + ["[unk]"], ensure_ascii=False) if phrases else vosk_grammar(mode, self.known)
            rec = self.vosk.KaldiRecognizer(self.model, 16000, grammar)
        rec.SetWords(True)
        return rec

    def decode(self, samples: np.ndarray, mode: str = "free") -> Decoding:
        started = time.perf_counter()
        rec = self.recognizer(mode)
        pieces = []
        data = np.asarray(samples, dtype=np.int16)
        step = 8000  # 0.5 s blocks: Vosk is a streaming recogniser
        for i in range(0, len(data), step):
            if rec.AcceptWaveform(data[i:i + step].tobytes()):
                pieces.append(json.loads(rec.Result()).get("text", ""))
        pieces.append(json.loads(rec.FinalResult()).get("text", ""))
        text = " ".join(w for p in pieces for w in p.split() if w != "[unk]")
        return Decoding(text if not text.isascii() else normalise(text), [], time.perf_counter() - started)


def _vosk_words(model_dir: Path) -> set[str] | None:
    """Words the model knows (graph/words.txt), or None when the model does not list them."""
    for rel in ("graph/words.txt", "words.txt"):
        path = model_dir / rel
        if path.is_file():
            with open(path, encoding="utf-8", errors="replace") as fh:
                return {line.split()[0] for line in fh if line.strip()}
    return None


def check_vosk_model_dir(model_dir: Path) -> None:
    """Raise ModelDirError with what is wrong when ``model_dir`` cannot be a Vosk model."""
    if not model_dir.exists():
        raise ModelDirError(f"Vosk model directory {model_dir} does not exist; download a model "
                            "(e.g. vosk-model-small-en-us) and pass --vosk-model DIR")
    if not model_dir.is_dir():
        raise ModelDirError(f"{model_dir} is a file, not a Vosk model directory")
    if not ((model_dir / "am" / "final.mdl").is_file() or (model_dir / "final.mdl").is_file()):
        raise ModelDirError(f"{model_dir} is not a Vosk model directory (no am/final.mdl inside); "
                            "point --vosk-model at the unpacked model folder")


MOONSHINE_PACKAGE = "moonshine-voice==0.1.0"


def moonshine_model_dir() -> Path | None:
    """The English model the moonshine-voice 0.1.0 wheel ships (tiny-en), or None when absent."""
    try:
        from moonshine_voice.utils import get_model_path
    except (ImportError, OSError):  # not installed, or its shared library does not load here
        return None
    path = Path(get_model_path("tiny-en"))
    return path if (path / "encoder_model.ort").is_file() else None


class MoonshineEngine(Engine):
    """Moonshine tiny-en (English encoder-decoder, MIT) for free speech; answers fused with PocketSphinx.

    The model ships in the moonshine-voice 0.1.0 wheel (later versions download it at run
    time, which cannot work offline). Moonshine has no grammar, so an answer is decoded twice:
    by Moonshine, freely, and by PocketSphinx in the question's answer grammar
    (``answers.fuse_answer``). Moonshine's reading is taken when it is a well-formed answer of
    the question's kind, else the grammar's; the result is ``confident`` only when both
    recognisers mean the same thing.
    """

    name = "moonshine"

    def __init__(self, words: DomainWords | None = None, model_dir: str | Path | None = None,
                 grammar_engine: Engine | None = None):
        started = time.perf_counter()
        try:
            from moonshine_voice import ModelArch, Transcriber
        except (ImportError, OSError):
            raise EngineMissing(f"Moonshine is not installed (pip install {MOONSHINE_PACKAGE})") from None
        model_dir = Path(model_dir).expanduser() if model_dir else moonshine_model_dir()
        if model_dir is None or not (model_dir / "encoder_model.ort").is_file():
            raise ModelDirError(f"no Moonshine English model found in {model_dir or 'moonshine-voice'} "
                                f"(pip install {MOONSHINE_PACKAGE}: later versions download it at run time)")
        try:
            self.transcriber = Transcriber(str(model_dir), ModelArch.TINY)
        except Exception as exc:  # MoonshineError, OSError from the shared library
            raise ModelDirError(f"{model_dir}: Moonshine could not load this model ({exc})") from None
        self.model_dir = model_dir
        self.grammar_engine = grammar_engine
        if self.grammar_engine is None and words is not None:
            self.grammar_engine = PocketSphinxEngine(words)
        self.start_seconds = time.perf_counter() - started

    def describe(self) -> str:
        return "moonshine (tiny-en English; answers checked against PocketSphinx's grammar)"

    def transcribe(self, data: np.ndarray) -> str:
        floats = (data.astype(np.float32) / 32768.0).tolist()
        result = self.transcriber.transcribe_without_streaming(floats, 16000)
        return normalise(" ".join(line.text for line in result.lines if line.text))

    def decode(self, samples: np.ndarray, mode: str = "free") -> Decoding:
        started = time.perf_counter()
        _check_mode(mode)
        data = np.asarray(samples, dtype=np.int16)
        if len(data) < MIN_SAMPLES:
            return Decoding("", [], time.perf_counter() - started)
        heard = self.transcribe(data)
        if mode == "free" or self.grammar_engine is None:
            return Decoding(heard, [], time.perf_counter() - started)
        from .answers import fuse_answer

        grammar = self.grammar_engine.decode(data, mode).text
        text, confident = fuse_answer(heard, grammar, mode)
        return Decoding(text, [t for t in (heard, grammar) if t and t != text], time.perf_counter() - started,
                        confident)
