"""Recognise speech in a WAV file (offline) with the scenario's domain model."""

from __future__ import annotations

import argparse
import json
import sys


def add_parser(subparsers) -> argparse.ArgumentParser:
    p = subparsers.add_parser(
        "transcribe", help="recognise speech in a WAV file (offline)",
        description="Recognise one utterance (at most 60 s) in a WAV file with Whisper tiny.en or Moonshine "
                    "(English models set-up installs), PocketSphinx (built in) or Vosk, adapted to the scenario's "
                    "vocabulary. Prints the text, and on stderr the engine that heard it.")
    p.add_argument("wav", metavar="FILE.wav", help="audio file (converted to 16 kHz mono with sox if needed)")
    p.add_argument("--scenario", dest="speech_scenario", metavar="S", default=None,
                   help="scenario file or name whose domain adapts the recogniser (default: kitchen domain)")
    from parsec_tui.speech.speech_input import ENGINES

    p.add_argument("--engine", choices=ENGINES, default=None,
                   help="default: vosk when a model is set, else whisper, else moonshine (when installed), "
                        "else pocketsphinx")
    p.add_argument("--vosk-model", metavar="DIR", default=None,
                   help="Vosk model directory (else $PARSEC_VOSK_MODEL or vosk_model in the config file)")
    from parsec_tui.speech.engines import MODES

    p.add_argument("--mode", choices=MODES, default="free",
                   help="free explanation (default), or the answer grammar of a yes/no or value question")
    p.add_argument("--question", metavar="TEXT", default=None,
                   help="the question being answered (with --mode yes_no/value: Whisper is prompted with it)")
    p.add_argument("--json", action="store_true",
                   help='print {"text", "engine", "audio_seconds", "decode_seconds"} (answers: also "confident", '
                        '"alternatives")')
    return p


def _domain_for(scenario_arg):
    if scenario_arg is None:
        return None
    from parsec_tui.scenario import load_scenario

    return load_scenario(scenario_arg).domain  # FileError is reported by cli.main


def run(args) -> int:
    from parsec_tui.speech.speech_input import SpeechInput, default_engine

    # a SpeechError (no engine, bad model, unreadable audio) is said in one line by the CLI
    speech = SpeechInput(args.engine or default_engine(args.vosk_model),
                         domain=_domain_for(getattr(args, "speech_scenario", None)), vosk_model=args.vosk_model)
    speech.start()  # a bad model directory is reported before the audio file
    transcript = speech.transcribe_wav(args.wav, args.mode, getattr(args, "question", None))
    if args.json:
        print(json.dumps(transcript.as_json(), ensure_ascii=False))
    else:
        print(transcript.text)
        doubt = ""
        if transcript.mode != "free" and not transcript.confident:
            doubt = "; not sure" + (f", or: {' / '.join(transcript.alternatives)}" if transcript.alternatives else "")
        print(f"({speech.describe()}: {transcript.audio_seconds:.2f} s of audio decoded in "
              f"{transcript.decode_seconds:.2f} s{doubt})", file=sys.stderr)
    return 0
