"""Audio in: WAV files, synthetic speech for tests, a fake source and the microphone.

The engines want 16 kHz mono 16-bit PCM. WAV files in another format are converted with
sox when it is installed. Audio sources deliver blocks of int16 samples; the microphone
ends an utterance by itself once speech has been followed by silence (PocketSphinx's
voice-activity ``Endpointer``), or when push-to-talk is released / ``stop()`` is called.
"""

from __future__ import annotations

import logging
import shutil
import subprocess
import tempfile
import threading
import time
import wave
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np

from parsec_tui.logs import record

from .errors import AudioFileError, AudioTooLong, MicrophoneUnavailable

log = logging.getLogger(__name__)

SAMPLE_RATE = 16000
BLOCK = 480  # 30 ms at 16 kHz: the Endpointer's frame
# One turn is one explanation or one answer: a bound on decoding time and memory (a 10-minute
# file took 78-299 s and 770 MB before). Longer audio is refused with a clear message.
MAX_AUDIO_SECONDS = 60.0


def _too_long(path: Path, seconds: float) -> AudioTooLong:
    return AudioTooLong(f"{path}: {seconds:.0f} s of audio; one turn takes at most {MAX_AUDIO_SECONDS:.0f} s "
                        f"(cut it, e.g. sox IN.wav OUT.wav trim 0 {MAX_AUDIO_SECONDS:.0f})")


def _sox_duration(path: Path) -> float | None:
    """The length in seconds sox reads from the file's header, or None when it cannot tell."""
    try:
        proc = subprocess.run(["soxi", "-D", str(path)], capture_output=True, text=True, timeout=30)
        return float(proc.stdout.strip()) if proc.returncode == 0 else None
    except (OSError, ValueError, subprocess.TimeoutExpired):
        return None


def read_wav(path: str | Path, max_seconds: float | None = MAX_AUDIO_SECONDS) -> np.ndarray:
    """Samples of a WAV file as int16 at 16 kHz mono (converted with sox if needed).

    Audio longer than ``max_seconds`` is refused (``AudioTooLong``) before it is read.
    """
    path = Path(path)
    if not path.is_file():
        raise AudioFileError(f"{path}: no such audio file")
    try:
        with wave.open(str(path), "rb") as w:
            seconds = w.getnframes() / max(1, w.getframerate())
            if max_seconds is not None and seconds > max_seconds:
                raise _too_long(path, seconds)
            if w.getframerate() == SAMPLE_RATE and w.getnchannels() == 1 and w.getsampwidth() == 2:
                return np.frombuffer(w.readframes(w.getnframes()), dtype=np.int16).copy()
    except (wave.Error, EOFError) as exc:
        if shutil.which("sox") is None:
            raise AudioFileError(f"{path}: not a PCM WAV file ({exc})") from None
        seconds = _sox_duration(path)
        if max_seconds is not None and seconds is not None and seconds > max_seconds:
            raise _too_long(path, seconds) from None
    if shutil.which("sox") is None:
        raise AudioFileError(f"{path}: needs 16 kHz mono 16-bit audio; install sox to convert it "
                             "(apt-get install sox) or run: sox IN.wav -r 16000 -c 1 -b 16 OUT.wav")
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "converted.wav"
        # trim: a header that under-states the length never makes sox convert hours of audio
        trim = ["trim", "0", f"{max_seconds + 1:.0f}"] if max_seconds is not None else []
        proc = subprocess.run(["sox", "-R", str(path), "-r", str(SAMPLE_RATE), "-c", "1", "-b", "16", str(out)] + trim,
                              capture_output=True, text=True)
        if proc.returncode != 0:
            raise AudioFileError(f"{path}: sox cannot read it ({proc.stderr.strip().splitlines()[-1:]})")
        with wave.open(str(out), "rb") as w:
            if max_seconds is not None and w.getnframes() / SAMPLE_RATE > max_seconds:
                raise _too_long(path, w.getnframes() / SAMPLE_RATE)  # a header that said less
            return np.frombuffer(w.readframes(w.getnframes()), dtype=np.int16).copy()


def write_wav(path: str | Path, samples: np.ndarray) -> None:
    with wave.open(str(path), "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(SAMPLE_RATE)
        w.writeframes(np.asarray(samples, dtype=np.int16).tobytes())


def synthesis_available() -> str | None:
    """None when espeak-ng and sox are both installed, else what is missing (a skip reason)."""
    missing = [tool for tool in ("espeak-ng", "sox") if shutil.which(tool) is None]
    if missing:
        return f"{' and '.join(missing)} not installed (apt-get install espeak-ng sox)"
    return None


def synthesize(text: str, path: str | Path, voice: str = "en-us", speed: int = 150,
               pitch: int | None = None) -> Path:
    """Speak ``text`` with espeak-ng into a 16 kHz mono 16-bit WAV at ``path``."""
    path = Path(path)
    with tempfile.TemporaryDirectory() as tmp:
        raw = Path(tmp) / "espeak.wav"
        cmd = ["espeak-ng", "-v", voice, "-s", str(speed), "-w", str(raw)]
        if pitch is not None:
            cmd += ["-p", str(pitch)]
        subprocess.run(cmd + [text], check=True, capture_output=True)
        # pad with silence: real push-to-talk audio starts and ends with some
        # -R: sox's dither is random otherwise, and the same text would give different audio
        subprocess.run(["sox", "-R", str(raw), "-r", str(SAMPLE_RATE), "-c", "1", "-b", "16", str(path),
                        "pad", "0.3", "0.4"], check=True, capture_output=True)
    return path


class AudioSource:
    """A source of 16 kHz int16 blocks; ``blocks()`` ends when the utterance does."""

    name = "audio"

    def blocks(self) -> Iterator[np.ndarray]:  # pragma: no cover - interface
        raise NotImplementedError

    def stop(self) -> None:
        """Push-to-talk released: end the utterance now."""


class FakeAudioSource(AudioSource):
    """Plays a WAV file (or samples) as if from a microphone; for tests and scripts.

    ``realtime`` sleeps between blocks like a live device would, so a TUI test sees the
    listening state; by default blocks come as fast as they are consumed.
    """

    name = "fake"

    def __init__(self, source: str | Path | np.ndarray, realtime: bool = False, block: int = BLOCK * 4,
                 hold_after: int | None = None):
        self.samples = read_wav(source) if not isinstance(source, np.ndarray) else source.astype(np.int16)
        self.realtime = realtime
        self.block = block
        # hold_after=N: give N blocks, then wait for stop() like a person who has not finished
        # speaking yet (a test then stops it at a known point, independent of timing)
        self.hold_after = hold_after
        self._stopped = threading.Event()

    def blocks(self) -> Iterator[np.ndarray]:
        for i, start in enumerate(range(0, len(self.samples), self.block)):
            if self.hold_after is not None and i == self.hold_after:
                self._stopped.wait()
            if self._stopped.is_set():
                return
            if self.realtime:
                time.sleep(self.block / SAMPLE_RATE)
            yield self.samples[start:start + self.block]

    def stop(self) -> None:
        self._stopped.set()


def _import_sounddevice():
    try:
        import sounddevice
    except OSError as exc:  # the Python package is there but libportaudio2 is not
        raise MicrophoneUnavailable(
            f"no microphone input: {exc} (apt-get install libportaudio2); typed input still works") from None
    except ImportError:
        raise MicrophoneUnavailable(
            "no microphone input: the sounddevice package is missing (pip install sounddevice); "
            "typed input still works") from None
    return sounddevice


def microphone_status() -> str | None:
    """None when an input device can be opened, else a notice the UI can show."""
    try:
        sd = _import_sounddevice()
        try:
            sd.check_input_settings(samplerate=SAMPLE_RATE, channels=1, dtype="int16")
        except Exception as exc:  # PortAudioError, ValueError: no default input device
            record(log, "the microphone", exc)
            return f"no microphone found ({exc}); type your answer instead"
    except MicrophoneUnavailable as exc:
        return str(exc)
    return None


class MicrophoneSource(AudioSource):
    """Push-to-talk capture from the default input device via sounddevice.

    Ends when speech has been followed by ``silence`` seconds of non-speech, when ``stop()``
    is called, or after ``max_seconds``; ``no_speech_timeout`` gives up if nobody speaks.
    """

    name = "microphone"

    def __init__(self, max_seconds: float = 15.0, no_speech_timeout: float = 6.0,
                 device: int | str | None = None):
        self.sd = _import_sounddevice()
        self.max_seconds = max_seconds
        self.no_speech_timeout = no_speech_timeout
        self.device = device
        self._stopped = threading.Event()

    def blocks(self) -> Iterator[np.ndarray]:
        import queue

        from pocketsphinx import Endpointer

        q: queue.Queue[np.ndarray] = queue.Queue()
        endpointer = Endpointer(window=0.5, ratio=0.8)
        frame = endpointer.frame_bytes // 2

        def callback(indata, frames, time_info, status):  # runs on PortAudio's thread
            q.put(indata[:, 0].copy())

        try:
            stream = self.sd.InputStream(samplerate=SAMPLE_RATE, channels=1, dtype="int16",
                                         blocksize=frame, callback=callback, device=self.device)
            stream.start()
        except Exception as exc:  # sounddevice.PortAudioError or ValueError: no usable device
            record(log, "opening the microphone", exc)
            raise MicrophoneUnavailable(f"no microphone found ({exc}); type your answer instead") from None
        started = time.monotonic()
        heard_speech = False
        pending = np.zeros(0, dtype=np.int16)
        try:
            while not self._stopped.is_set():
                elapsed = time.monotonic() - started
                if elapsed > self.max_seconds or (not heard_speech and elapsed > self.no_speech_timeout):
                    break
                try:
                    block = q.get(timeout=0.1)
                except queue.Empty:
                    continue
                yield block
                pending = np.concatenate([pending, block])
                while len(pending) >= frame:
                    chunk, pending = pending[:frame], pending[frame:]
                    endpointer.process(chunk.tobytes())
                    if endpointer.in_speech:
                        heard_speech = True
                    elif heard_speech:
                        return  # speech then silence: the utterance is over
        finally:
            stream.stop()
            stream.close()

    def stop(self) -> None:
        self._stopped.set()


def collect(source: AudioSource, on_block: Callable[[np.ndarray], None] | None = None) -> np.ndarray:
    """All samples of one utterance from ``source``."""
    parts = []
    for block in source.blocks():
        parts.append(block)
        if on_block is not None:
            on_block(block)
    return np.concatenate(parts) if parts else np.zeros(0, dtype=np.int16)
