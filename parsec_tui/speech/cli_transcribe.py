"""``parsec-tui transcribe FILE.wav``: recognise a WAV file with the scenario's domain model."""

from __future__ import annotations

import argparse
import json
import sys

from .errors import SpeechError


def add_parser(subparsers) -> argparse.ArgumentParser:
    p = subparsers.add_parser(
        "transcribe", help="recognise speech in a WAV file (offline)",
        description="Recognise one utterance in a WAV file with Moonshine (English, set-up installs it), PocketSphinx (built in) or Vosk, "
                    "adapted to the scenario's vocabulary.")
    p.add_argument("wav", metavar="FILE.wav", help="audio file (converted to 16 kHz mono with sox if needed)")
    p.add_argument("--scenario", dest="speech_scenario", metavar="S", default=None,
                   help="scenario file or name whose domain adapts the recogniser (default: kitchen domain)")
    p.add_argument("--engine", choices=("pocketsphinx", "vosk", "moonshine"), default=None,
                   help="default: vosk when a model is set, else moonshine when installed, else pocketsphinx")
    p.add_argument("--vosk-model", metavar="DIR", default=None,
                   help="Vosk model directory (else $PARSEC_VOSK_MODEL or vosk_model in the config file)")
    from .engines import MODES

    p.add_argument("--mode", choices=MODES, default="free",
                   help="free explanation (default), or the answer grammar of a yes/no or value question")
    p.add_argument("--json", action="store_true", help='print {"text", "engine", "audio_seconds", "decode_seconds"}')
    return p


def _domain_for(scenario_arg):
    if scenario_arg is None:
        return None
    from parsec_tui.scenario import load_scenario

    return load_scenario(scenario_arg).domain  # FileError is reported by cli.main


def run(args) -> int:
    from .speech_input import SpeechInput, default_engine

    try:
        speech = SpeechInput(args.engine or default_engine(), domain=_domain_for(getattr(args, "speech_scenario", None)),
                             vosk_model=args.vosk_model)
        speech.start()  # a bad model directory is reported before the audio file
        transcript = speech.transcribe_wav(args.wav, args.mode)
    except SpeechError as exc:
        print(f"parsec-tui transcribe: {exc}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(transcript.as_json(), ensure_ascii=False))
    else:
        print(transcript.text)
        print(f"({transcript.engine}, {transcript.audio_seconds:.2f} s of audio decoded in "
              f"{transcript.decode_seconds:.2f} s)", file=sys.stderr)
    return 0
