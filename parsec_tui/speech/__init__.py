"""Offline speech input: Whisper tiny.en (default when installed), Moonshine, PocketSphinx (built-in
English, always there) or Vosk (any model directory), adapted to a domain and to the question.

The API the TUI, CLI and script runner use (see speech_input.py):

    SpeechInput(engine="whisper"|"moonshine"|"pocketsphinx"|"vosk", domain=None, vosk_model=None)
        .start()  .describe()  .status_hint()  .microphone_notice()
        .listen(mode, on_state, source=None, question=None) -> Transcript   (blocking; run in a worker)
        .stop()                                              (push-to-talk released)
        .transcribe_wav(path, mode) / .transcribe_samples(samples, mode)
    Transcript(text, engine, audio_seconds, decode_seconds, mode, heard, confident, alternatives)
        (an answer that is not ``confident`` is asked back with ``alternatives`` as choices)
    transcribe_file(path, scenario=None, mode="free", engine="pocketsphinx", vosk_model=None)
    script_turn_text(text, base_dir, scenario=None, mode="free") -> text, or what a named WAV says
    mode_for(question) -> "free" | "yes_no" | "value"
    FakeAudioSource(wav_or_samples, realtime=False)   MicrophoneSource()
    SpeechError (MicrophoneUnavailable, ModelDirError, EngineMissing, AudioFileError, AudioTooLong)
"""

from .audio import FakeAudioSource, MicrophoneSource
from .errors import AudioFileError, EngineMissing, MicrophoneUnavailable, ModelDirError, SpeechError
from .speech_input import (DECODING, DONE, ENGINES, LISTENING, SpeechInput, Transcript, mode_for, script_turn_text,
                           transcribe_file)

__all__ = [
    "AudioFileError", "DECODING", "DONE", "ENGINES", "EngineMissing", "FakeAudioSource", "LISTENING",
    "MicrophoneSource", "MicrophoneUnavailable", "ModelDirError", "SpeechError", "SpeechInput", "Transcript",
    "mode_for", "script_turn_text", "transcribe_file",
]
