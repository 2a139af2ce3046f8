"""Speech benchmark: ``python -m bench.speech_bench [--quick] [--vosk-model DIR] [--json FILE]``.

Synthesizes the held-out utterances of speech_data.py with espeak-ng (several voices and
speeds, converted with sox), none of which is in the LM's training sentences, and reports:

- explanations: content-word recall (every reference word outside a stop list), domain-word
  recall (content words the domain lists), content-word precision, WER and real-time factor,
  for several recogniser configurations (plain recipe -> this package's default);
- answers: yes/no/value answers right in *meaning* (read by the core's parse_answer) and
  exactly, in the grammar mode the TUI uses for the question;
- engine start (domain adaptation + decoder, cold: no cached LM);
- end to end: yes/no questions PARSEC asks (core Dialogue + SimulatedUser) from the spoken vs
  the typed explanation, on the held-out explanations in data/heldout/.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from bench.speech_data import (ANSWERS, EXPLANATIONS, HELD2_ANSWERS, HELD2_VOICES, HELD_ANSWERS, HELD_VOICES,
                               STOP_WORDS, VOICES)
from parsec_tui.speech.adaptation import build_adaptation, normalise
from parsec_tui.speech.audio import read_wav, synthesis_available, synthesize
from parsec_tui.speech.engines import PocketSphinxEngine, PocketSphinxSettings
from parsec_tui.speech.vocabulary import load_domain_words

ROOT = Path(__file__).resolve().parents[1]
UNIT_TYPE = {"centimetres": "distance", "foot": "distance", "feet": "distance", "inches": "distance",
             "metres": "distance", "degrees": "angle", "centimetres per second": "speed"}


def machine() -> str:
    cpu = platform.processor() or "cpu"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import pocketsphinx

    version = getattr(pocketsphinx, "__version__", "5.1.1")
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}, pocketsphinx {version}"


def wer(ref: list[str], hyp: list[str]) -> tuple[int, int]:
    prev = list(range(len(hyp) + 1))
    for i, r in enumerate(ref, 1):
        cur = [i] + [0] * len(hyp)
        for j, h in enumerate(hyp, 1):
            cur[j] = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (r != h))
        prev = cur
    return prev[-1], len(ref)


@dataclass
class Score:
    hits: int = 0
    total: int = 0
    domain_hits: int = 0
    domain_total: int = 0
    hyp_content: int = 0
    false_content: int = 0
    errors: int = 0
    words: int = 0
    audio: float = 0.0
    decode: float = 0.0
    per_voice: dict[str, list[int]] = field(default_factory=dict)

    def add(self, ref_text: str, hyp_text: str, domain_words: set[str], voice: str, audio: float, decode: float):
        ref = normalise(ref_text).split()
        hyp = hyp_text.split()
        content = [w for w in ref if w not in STOP_WORDS]
        hits = sum(w in hyp for w in content)
        self.hits += hits
        self.total += len(content)
        dom = [w for w in content if w in domain_words]
        self.domain_hits += sum(w in hyp for w in dom)
        self.domain_total += len(dom)
        hyp_content = [w for w in hyp if w not in STOP_WORDS]
        self.hyp_content += len(hyp_content)
        self.false_content += sum(w not in content for w in hyp_content)
        e, n = wer(ref, hyp)
        self.errors += e
        self.words += n
        self.audio += audio
        self.decode += decode
        pv = self.per_voice.setdefault(voice, [0, 0])
        pv[0] += hits
        pv[1] += len(content)

    def row(self) -> dict:
        return {
            "content_recall": round(self.hits / max(self.total, 1), 3),
            "domain_recall": round(self.domain_hits / max(self.domain_total, 1), 3),
            "content_precision": round(1 - self.false_content / max(self.hyp_content, 1), 3),
            "wer": round(self.errors / max(self.words, 1), 3),
            "rtf": round(self.decode / max(self.audio, 1e-9), 3),
            "per_voice": {v: round(h / max(t, 1), 2) for v, (h, t) in self.per_voice.items()},
        }


def synthesize_set(folder: Path, name: str, texts: list[str]) -> list:
    out = []
    for i, text in enumerate(texts):
        voice, speed = VOICES[i % len(VOICES)]
        path = folder / f"{name}{i:02d}.wav"
        synthesize(text, path, voice, speed)
        out.append((text, f"{voice}@{speed}", read_wav(path)))
    return out


def synthesize_answers(folder: Path, answers: list, voices: list, name: str = "answer") -> list:
    out = []
    for vi, (voice, speed) in enumerate(voices):
        for ai, (text, kind, meaning) in enumerate(answers):
            path = folder / f"{name}{vi}_{ai}.wav"
            synthesize(text, path, voice, speed)
            out.append((text, kind, meaning, f"{voice}@{speed}", read_wav(path)))
    return out


def synthesize_all(folder: Path, quick: bool) -> tuple[dict, list]:
    heldout = [text for _, text in load_heldout()]
    explanations = {
        "heldout": synthesize_set(folder, "heldout", heldout[::3] if quick else heldout),
        "bench_data": synthesize_set(folder, "mine", EXPLANATIONS[::3] if quick else EXPLANATIONS),
    }
    answers = []
    voices = VOICES[:2] if quick else VOICES
    for vi, (voice, speed) in enumerate(voices):
        for ai, (text, kind, meaning) in enumerate(ANSWERS):
            path = folder / f"answer{vi}_{ai}.wav"
            synthesize(text, path, voice, speed)
            answers.append((text, kind, meaning, f"{voice}@{speed}", read_wav(path)))
    return explanations, answers


class _Question:
    """Enough of a core Question for parse_answer and mode_for."""

    def __init__(self, kind: str, lifted_type: str | None = None):
        self.kind, self.lifted_type = kind, lifted_type
        self.proposed = self.node = self.unit = None
        self.measured = None


def meaning_of(text: str, question: _Question):
    from parsec_tui.core.answers import AnswerError, parse_answer

    try:
        answer = parse_answer(text, question)
    except AnswerError:
        return None
    return (answer.kind, round(answer.value, 4)) if answer.kind == "value" else (answer.kind,)


def expected_meaning(kind: str, meaning, question: _Question):
    if kind == "yes_no" or isinstance(meaning, str):  # a value question answered "not sure"
        return (meaning,)
    value, unit = meaning
    spoken = f"{value} {unit}"
    return meaning_of(spoken, question)


def bench_explanations(explanations, words, configs, out: dict, key: str) -> None:
    adaptation = build_adaptation(words)
    domain_words = adaptation.content_words
    rows = {}
    for name, settings, adapt_kw in configs:
        adapt = adaptation if not adapt_kw else build_adaptation(words, **adapt_kw)
        engine = PocketSphinxEngine(words, adapt, settings)
        score = Score()
        for text, voice, samples in explanations:
            result = engine.decode(samples, "free")
            score.add(text, result.text, domain_words, voice, len(samples) / 16000, result.decode_seconds)
        rows[name] = score.row()
        print(f"  {name:58s} recall {rows[name]['content_recall']:.3f}  domain {rows[name]['domain_recall']:.3f}"
              f"  precision {rows[name]['content_precision']:.3f}  WER {rows[name]['wer']:.3f}"
              f"  RTF {rows[name]['rtf']:.3f}", flush=True)
    out[key] = rows


def moonshine_engine(words):
    """The Moonshine engine, or None (printed) when its model is not installed."""
    from parsec_tui.speech.engines import MoonshineEngine
    from parsec_tui.speech.errors import SpeechError

    try:
        return MoonshineEngine(words)
    except SpeechError as exc:
        print(f"  moonshine: {exc}")
        return None


def bench_moonshine_explanations(explanations, words, out: dict, key: str) -> None:
    engine = moonshine_engine(words)
    if engine is None:
        return
    domain_words = build_adaptation(words).content_words
    score = Score()
    for text, voice, samples in explanations:
        result = engine.decode(samples, "free")
        score.add(text, result.text, domain_words, voice, len(samples) / 16000, result.decode_seconds)
    row = out.setdefault(key, {})["moonshine tiny-en, free decoding"] = score.row()
    print(f"  {'moonshine tiny-en, free decoding':58s} recall {row['content_recall']:.3f}  domain "
          f"{row['domain_recall']:.3f}  precision {row['content_precision']:.3f}  WER {row['wer']:.3f}"
          f"  RTF {row['rtf']:.3f}  per voice {row['per_voice']}", flush=True)


def bench_answers(answers, words, out: dict, key: str = "answers", engine=None) -> None:
    from parsec_tui.speech.speech_input import mode_for

    engine = engine or PocketSphinxEngine(words)
    key = key if engine.name == "pocketsphinx" else f"{key}_{engine.name}"
    right = exact = 0
    sure = sure_wrong = 0
    wrong = []
    audio = decode = 0.0
    for text, kind, meaning, voice, samples in answers:
        question = (_Question("yes_no") if kind == "yes_no" else
                    _Question("value", "distance" if isinstance(meaning, str) else UNIT_TYPE[meaning[1]]))
        result = engine.decode(samples, mode_for(question))
        audio += len(samples) / 16000
        decode += result.decode_seconds
        got = meaning_of(result.text, question)
        ok = got == expected_meaning(kind, meaning, question)
        right += ok
        exact += result.text == text
        sure += result.confident
        sure_wrong += result.confident and not ok
        if not ok:
            wrong.append(f"{voice}: '{text}' -> '{result.text}'" + ("" if result.confident else " (would confirm)"))
    n = len(answers)
    yes_no = [a for a in answers if a[1] == "yes_no"]
    out[key] = {"n": n, "meaning_right": round(right / n, 3), "exact": round(exact / n, 3),
                      "rtf": round(decode / audio, 3), "wrong": wrong,
                      "yes_no_n": len(yes_no), "confident": sure, "confident_wrong": sure_wrong}
    print(f"  {key} right in meaning {right}/{n} ({right / n:.1%}), exact text {exact}/{n}, "
          f"RTF {decode / audio:.3f}; marked confident {sure}/{n}, of them wrong {sure_wrong}"
          + ("" if engine.name == "pocketsphinx" else
             f"; with a confirmation of the other {n - sure}, wrong meanings reaching the dialogue: {sure_wrong}"))
    for w in wrong:
        print(f"    wrong: {w}")


def bench_start(words, out: dict) -> None:
    times = []
    for _ in range(3):
        with tempfile.TemporaryDirectory() as tmp:  # cold: nothing cached
            started = time.perf_counter()
            PocketSphinxEngine(words, build_adaptation(words, directory=Path(tmp)))
            times.append(time.perf_counter() - started)
    build_adaptation(words)  # fill the user cache once
    warm = []
    for _ in range(3):
        started = time.perf_counter()
        PocketSphinxEngine(words, build_adaptation(words))
        warm.append(time.perf_counter() - started)
    from parsec_tui.speech.engines import MoonshineEngine, moonshine_model_dir

    if moonshine_model_dir() is not None:
        ms = []
        for _ in range(3):
            with tempfile.TemporaryDirectory() as tmp:
                started = time.perf_counter()
                MoonshineEngine(grammar_engine=PocketSphinxEngine(words, build_adaptation(words, directory=Path(tmp))))
                ms.append(time.perf_counter() - started)
        out["start_seconds_moonshine"] = round(max(ms), 3)
        print(f"  moonshine start (model + PocketSphinx answer grammars, cold), worst of 3: {max(ms):.3f} s")
    out["start_seconds_cold"] = round(max(times), 3)
    out["start_seconds_warm"] = round(max(warm), 3)
    print(f"  engine start, worst of 3: cold (builds LM + dictionary) {max(times):.3f} s, "
          f"warm (cached build) {max(warm):.3f} s")


def bench_vosk(model_dir: str, explanations, out: dict) -> None:
    from parsec_tui.speech.engines import VoskEngine
    from parsec_tui.speech.errors import SpeechError

    try:
        engine = VoskEngine(model_dir)
    except SpeechError as exc:
        print(f"  vosk: {exc}")
        return
    audio = decode = 0.0
    score = Score()
    for text, voice, samples in explanations:
        result = engine.decode(samples, "free")
        audio += len(samples) / 16000
        decode += result.decode_seconds
        score.add(text, result.text, set(), voice, len(samples) / 16000, result.decode_seconds)
    out["vosk"] = {"model": str(model_dir), "load_seconds": round(engine.start_seconds, 2),
                   "rtf": round(decode / audio, 3), **{k: v for k, v in score.row().items() if k != "per_voice"}}
    print(f"  vosk {model_dir}: load {engine.start_seconds:.2f} s, RTF {decode / audio:.3f}, "
          f"content recall {out['vosk']['content_recall']:.3f} (meaningless for a non-English model)")


def spoken_form(text: str) -> str:
    """How a person says a written explanation: "30 cm" -> "thirty centimetres", "20°" -> "twenty degrees"."""
    import re

    from parsec_tui.speech.vocabulary import ONES, TENS

    def number(m: re.Match) -> str:
        n = int(m.group(0))
        if n < 20:
            return ONES[n]
        if n < 100:
            return TENS[n // 10 - 2] + ("" if n % 10 == 0 else " " + ONES[n % 10])
        return m.group(0)

    text = text.replace("°", " degrees ")
    text = re.sub(r"\b\d+\b", number, text)
    text = re.sub(r"\bcm\b", "centimetres", text)
    return text


def load_heldout() -> list[tuple[str, str]]:
    """data/heldout/*.txt: explanations written by another helper, never seen by corpus.py."""
    out = []
    for path in sorted((ROOT / "data" / "heldout").glob("*.txt")):
        for line in path.read_text(encoding="utf-8").splitlines():
            if line.strip() and not line.startswith("#"):
                out.append((path.stem, spoken_form(line.split("|", 1)[-1].strip())))
    return out


def bench_end_to_end(folder: Path, quick: bool, out: dict) -> None:
    """Yes/no questions from the spoken vs the typed explanation (same Dialogue, same user),
    for the paper's tree-nlp and for the product's default method with the failed plan's
    evidence, and for each engine that can run (PocketSphinx with the domain LM; Moonshine
    when set-up installed it)."""
    try:
        from parsec_tui.core.dialogue import Dialogue
        from parsec_tui.core.feedback import FeedbackScorer
        from parsec_tui.core.methods import DEFAULT_METHOD
        from parsec_tui.core.simulated_user import SimulatedUser
        from parsec_tui.core.tree import ParsecTree
        from parsec_tui.scenario import load_scenario
    except ImportError as exc:
        print(f"  end to end: core not available ({exc})")
        return
    from parsec_tui.speech.engines import MoonshineEngine, moonshine_model_dir

    items = load_heldout()
    if quick:
        items = items[::4]
    scenarios, trees, scorers, grounding, engines = {}, {}, {}, {}, {}
    for name, _ in items:
        if name in scenarios:
            continue
        scenarios[name] = load_scenario(name)
        trees[name] = ParsecTree.build(scenarios[name].domain)
        scorers[name] = FeedbackScorer(scenarios[name].domain)
        try:
            from parsec_tui.evaluation.runner import failed_plan_grounding

            grounding[name] = failed_plan_grounding(scenarios[name])
        except Exception as exc:  # noqa: BLE001 - no Drake: the default method runs without it
            print(f"  end to end: no failed-plan evidence for {name} ({exc})")
            grounding[name] = None
        words = load_domain_words(scenarios[name].domain)
        engines[name] = {"pocketsphinx": PocketSphinxEngine(words)}
        if moonshine_model_dir() is not None:
            engines[name]["moonshine"] = MoonshineEngine(words)
    methods = list(dict.fromkeys(["tree-nlp", DEFAULT_METHOD]))
    rows = []
    for i, (name, text) in enumerate(items):
        scenario = scenarios[name]
        voice, speed = VOICES[i % len(VOICES)]
        path = folder / f"e2e{i:02d}.wav"
        synthesize(text, path, voice, speed)
        samples = read_wav(path)
        heard = {engine: e.decode(samples, "free").text for engine, e in engines[name].items()}
        row = {"scenario": name, "typed": text, "heard": heard, "voice": f"{voice}@{speed}", "questions": {}}
        for method in methods:
            for source, explanation in (("typed", text), *heard.items()):
                dialogue = Dialogue(trees[name], scorers[name], explanation, method=method, seed=0,
                                    grounding=grounding[name] if method != "tree-nlp" else None)
                user = SimulatedUser(scenario.domain, scenario.intended, seed=0)
                q = dialogue.question
                while q is not None:
                    q = dialogue.answer(user.respond(q))
                outcome = dialogue.outcome
                found = {c.key for c in outcome.constraints} >= {c.key for c in scenario.intended}
                row["questions"][f"{method}/{source}"] = (outcome.yes_no_questions, found)
        rows.append(row)
    n = len(rows)
    summary = {}
    for key in rows[0]["questions"]:
        summary[key] = {"mean_yes_no": round(sum(r["questions"][key][0] for r in rows) / n, 2),
                        "found": sum(r["questions"][key][1] for r in rows)}
    out["end_to_end"] = {"n": n, "summary": summary, "rows": rows}
    print(f"  end to end ({n} held-out explanations, truthful simulated user; mean yes/no questions, "
          f"intended fix found):")
    for key, v in summary.items():
        print(f"    {key:28} {v['mean_yes_no']:6.2f}  found {v['found']}/{n}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m bench.speech_bench", description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="12 explanations, 2 answer voices, a quarter of e2e")
    parser.add_argument("--vosk-model", metavar="DIR", help="also time Vosk with this model")
    parser.add_argument("--no-e2e", action="store_true", help="skip the end-to-end dialogue comparison")
    parser.add_argument("--json", metavar="FILE", help="write all numbers to FILE")
    parser.add_argument("--answers-only", action="store_true",
                        help="only the yes/no/value answers: the tuned set and the two held-out sets (~1 min)")
    parser.add_argument("--e2e-only", action="store_true",
                        help="only the end-to-end comparison: questions from typed vs spoken explanations")
    args = parser.parse_args(argv)
    reason = synthesis_available()
    if reason:
        print(f"bench: cannot synthesize speech: {reason}", file=sys.stderr)
        return 2
    print(f"machine: {machine()}")
    words = load_domain_words()
    out: dict = {"machine": machine()}
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        if args.e2e_only:
            bench_end_to_end(folder, args.quick, out)
            if args.json:
                Path(args.json).write_text(json.dumps(out, indent=2, ensure_ascii=False))
            return 0
        if args.answers_only:
            sets = [("answers", synthesize_answers(folder, ANSWERS, VOICES[:2] if args.quick else VOICES)),
                    ("answers_heldout", synthesize_answers(folder, HELD_ANSWERS, HELD_VOICES, "held")),
                    ("answers_heldout2", synthesize_answers(folder, HELD2_ANSWERS, HELD2_VOICES, "heldtwo"))]
            ms = moonshine_engine(words)
            for key, items in sets:
                bench_answers(items, words, out, key)
                if ms is not None:
                    bench_answers(items, words, out, key, ms)
            if args.json:
                Path(args.json).write_text(json.dumps(out, indent=2, ensure_ascii=False))
            return 0
        explanations, answers = synthesize_all(folder, args.quick)
        print(f"voices {', '.join(f'{v}@{s}' for v, s in VOICES)}, one per utterance in turn")
        plain = PocketSphinxSettings(topn=4)
        for key, items, title in (
                ("heldout", explanations["heldout"], "data/heldout (another helper's sentences)"),
                ("bench_data", explanations["bench_data"], "speech_data.py (mine; templates written after it)")):
            print(f"explanations, {title}: {len(items)} utterances")
            configs = [
                ("plain: generated-template trigram LM, decoder defaults", plain, {"shipped_weight": 0}),
                ("+ people's explanations (scenarios/explanations) in the LM", plain, None),
                ("+ topn 24 Gaussians per frame (the default)", PocketSphinxSettings(), None),
                ("diagnostic ceiling: LM trained on these test sentences", PocketSphinxSettings(),
                 {"extra_sentences": [t for t, _, _ in items] * 20}),
            ]
            bench_explanations(items, words, configs, out, key)
            bench_moonshine_explanations(items, words, out, key)
        ms = moonshine_engine(words)
        for key, items in (("answers", answers),
                           ("answers_heldout", synthesize_answers(folder, HELD_ANSWERS, HELD_VOICES, "held")),
                           ("answers_heldout2", synthesize_answers(folder, HELD2_ANSWERS, HELD2_VOICES, "heldtwo"))):
            bench_answers(items, words, out, key)
            if ms is not None:
                bench_answers(items, words, out, key, ms)
        bench_start(words, out)
        if args.vosk_model:
            bench_vosk(args.vosk_model, explanations["heldout"][:6], out)
        if not args.no_e2e:
            bench_end_to_end(folder, args.quick, out)
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=2, ensure_ascii=False))
    return 0


if __name__ == "__main__":
    sys.exit(main())
