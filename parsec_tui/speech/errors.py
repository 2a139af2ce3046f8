"""Speech errors whose message is fit to show a user as one line (no traceback)."""

from __future__ import annotations

from parsec_tui.errors import SpeechError

__all__ = ["SpeechError", "EngineMissing", "ModelDirError", "MicrophoneUnavailable", "AudioFileError"]


class EngineMissing(SpeechError):
    """The Python package of a speech engine is not installed."""


class ModelDirError(SpeechError):
    """A Vosk model directory is missing, unreadable or not a Vosk model."""


class MicrophoneUnavailable(SpeechError):
    """No PortAudio library or no input device: typed input carries on."""


class AudioFileError(SpeechError):
    """A WAV file cannot be read or converted to 16 kHz mono 16-bit."""


class AudioTooLong(AudioFileError):
    """More audio than one turn may take (a bound on decoding time and memory)."""
