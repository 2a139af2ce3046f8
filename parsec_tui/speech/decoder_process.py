"""Decoding in a child process, so that no engine ever holds the caller's main thread.

PocketSphinx's decoder keeps Python's GIL for the whole utterance (measured: 1.3 s on a 5 s
utterance, with the main thread unable to run a single bytecode), and Moonshine's binding
converts audio under it; in the TUI that is a frozen screen and unread keys. A worker thread
is therefore not enough: ``SpeechInput`` runs its engine in ``python -m
parsec_tui.speech.decoder_process``, which builds the engine from an ``EngineSpec`` and
answers decode requests over its stdin/stdout. The caller's thread only waits on a pipe,
which releases the GIL and is interrupted by Ctrl-C.

The wire format is length-prefixed pickles (both ends are this module, from the same
install). The child sends nothing else on stdout: its own stdout is moved to stderr, and its
stderr goes to the speech log file, so a chatty native library cannot break a frame.
A child that dies (crash, killed) is a ``SpeechError``; the next request starts a new one.
"""

from __future__ import annotations

import importlib
import logging
import os
import pickle
import signal
import struct
import subprocess
import sys
import threading
import time
import weakref
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, BinaryIO

import numpy as np

from parsec_tui.logs import record

from . import errors
from .errors import SpeechError

log = logging.getLogger(__name__)

_HEADER = struct.Struct("!I")


@dataclass(frozen=True)
class EngineSpec:
    """What the child builds: an engine by name for a domain's words (``builder``: a
    ``"module:function"`` taking the spec and returning an Engine, for tests)."""

    engine: str
    words: Any  # vocabulary.DomainWords (picklable)
    vosk_model: str | None = None
    builder: str | None = None


def _send(stream: BinaryIO, obj: Any) -> None:
    data = pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL)
    stream.write(_HEADER.pack(len(data)) + data)
    stream.flush()


def _receive(stream: BinaryIO) -> Any:
    header = stream.read(_HEADER.size)
    if len(header) < _HEADER.size:
        raise EOFError
    (size,) = _HEADER.unpack(header)
    data = stream.read(size)
    if len(data) < size:
        raise EOFError
    return pickle.loads(data)


def _error_reply(exc: BaseException) -> tuple:
    if isinstance(exc, SpeechError):
        return ("error", type(exc).__name__, str(exc))
    return ("error", "SpeechError", f"the speech engine failed ({type(exc).__name__}: {exc})")


def _raise(reply: tuple) -> None:
    cls = getattr(errors, reply[1], SpeechError)
    if not (isinstance(cls, type) and issubclass(cls, SpeechError)):
        cls = SpeechError
    raise cls(reply[2])


class DecoderProcess:
    """An engine in a child process: ``start()`` (blocks until it can decode an explanation),
    ``decode(samples, mode, question)`` (blocks on a pipe, GIL released), ``close()``.
    Thread-safe: one request at a time.

    ``spec`` may be a function that makes the EngineSpec: it is called once the child is
    launched, so reading the domain here overlaps the child's imports."""

    def __init__(self, spec: EngineSpec | Callable[[], EngineSpec], engine: str | None = None):
        self.spec = spec
        self.engine = engine or getattr(spec, "engine", None)
        self.start_seconds = 0.0
        self._proc: subprocess.Popen | None = None
        self._lock = threading.Lock()

    @property
    def pid(self) -> int | None:
        return self._proc.pid if self._proc is not None else None

    def start(self) -> DecoderProcess:
        with self._lock:
            if self._proc is None or self._proc.poll() is not None:
                self._spawn()
        return self

    def _spawn(self) -> None:
        started = time.perf_counter()
        env = dict(os.environ, HF_HUB_OFFLINE="1", HF_HUB_DISABLE_TELEMETRY="1")
        from parsec_tui.resources import import_root

        root = str(import_root())  # first on the child's path: it runs this same code
        env["PYTHONPATH"] = root + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
        stderr = _child_log()
        try:
            command = [sys.executable, "-m", "parsec_tui.speech.decoder_process"] + ([self.engine] if self.engine else [])
            self._proc = subprocess.Popen(command,
                                          stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=stderr, env=env,
                                          start_new_session=False)
        except OSError as exc:
            raise SpeechError(f"could not start the speech process ({exc})") from None
        finally:
            if stderr not in (None, subprocess.DEVNULL):
                stderr.close()
        # at exit (or when this object goes), the child goes too, even in the middle of a decode
        self._finalizer = weakref.finalize(self, _kill_process, self._proc)
        try:
            if callable(self.spec):
                self.spec = self.spec()
            reply = self._call_locked(("start", self.spec))
        except BaseException:
            self._kill()
            raise
        self.start_seconds = time.perf_counter() - started
        self.child_start_seconds = reply

    def _call_locked(self, request: tuple) -> Any:
        proc = self._proc
        try:
            _send(proc.stdin, request)
            reply = _receive(proc.stdout)
        except (EOFError, BrokenPipeError, OSError, pickle.UnpicklingError):
            code = proc.poll()
            self._kill()
            raise SpeechError("the speech engine stopped unexpectedly"
                              + (f" (exit code {code})" if code is not None else "")
                              + "; press F2 to try again, or type") from None
        except BaseException:  # Ctrl-C mid-frame: the pipe's state is unknown, start afresh next time
            self._kill()
            raise
        if reply[0] == "error":
            _raise(reply)
        return reply[1]

    def call(self, request: tuple) -> Any:
        with self._lock:
            if self._proc is None or self._proc.poll() is not None:
                self._spawn()
            return self._call_locked(request)

    def decode(self, samples: np.ndarray, mode: str = "free", question: str | None = None):
        data = np.asarray(samples, dtype=np.int16).tobytes()
        return self.call(("decode", data, mode, question))

    def warm(self) -> None:
        """Build what answers need (grammar engine, second reading) now rather than at the first answer."""
        self.call(("warm",))

    def _kill(self) -> None:
        proc, self._proc = self._proc, None
        if proc is not None:
            _kill_process(proc)

    def close(self) -> None:
        with self._lock:
            self._kill()


def _kill_process(proc: subprocess.Popen) -> None:
    try:
        if proc.poll() is None:
            proc.kill()
        proc.wait(timeout=30)
    except (OSError, subprocess.TimeoutExpired) as exc:
        record(log, "stopping the speech process", exc)
    for stream in (proc.stdin, proc.stdout):
        try:
            stream.close()
        except OSError:
            pass


def _child_log():
    """Where the child's stderr goes: the log directory's speech-process.log (else nowhere)."""
    try:
        from parsec_tui.logs import log_dir

        folder = log_dir()
        folder.mkdir(parents=True, exist_ok=True)
        return open(folder / "speech-process.log", "ab")
    except Exception as exc:  # no writable log dir: the child's chatter is dropped
        record(log, "the speech process log", exc, logging.DEBUG)
        return subprocess.DEVNULL


# ------------------------------------------------------------------------------ the child


def _build(spec: EngineSpec):
    if spec.builder:
        module, _, name = spec.builder.partition(":")
        return getattr(importlib.import_module(module), name)(spec)
    from .engines import build_engine

    return build_engine(spec.engine, spec.words, spec.vosk_model)


def serve(requests: BinaryIO, replies: BinaryIO) -> None:
    """The child's loop: build the engine on "start", then decode until stdin closes."""
    engine = None
    while True:
        try:
            request = _receive(requests)
        except EOFError:
            return  # the parent closed the pipe or died
        kind = request[0]
        try:
            if kind == "start":
                started = time.perf_counter()
                engine = _build(request[1])
                reply: tuple = ("ok", time.perf_counter() - started)
                # answers' extra recognisers load in the background, after the engine is ready
                warm = getattr(engine, "warm", None)
                if callable(warm):
                    threading.Thread(target=warm, name="speech-warm", daemon=True).start()
            elif kind == "decode":
                if engine is None:
                    raise SpeechError("the speech engine was not started")
                samples = np.frombuffer(request[1], dtype=np.int16)
                reply = ("ok", engine.decode(samples, request[2], request[3]))
            elif kind == "warm":
                warm = getattr(engine, "warm", None)
                if callable(warm):
                    warm()
                reply = ("ok", None)
            else:
                reply = ("error", "SpeechError", f"unknown request {kind!r}")
        except Exception as exc:  # sent back; the parent raises it as a SpeechError
            reply = _error_reply(exc)
        _send(replies, reply)


# what each engine imports before it can load a model: imported while the parent reads the domain
_PRELOAD = {"whisper": "faster_whisper", "moonshine": "moonshine_voice", "pocketsphinx": "pocketsphinx",
            "vosk": "vosk"}


def main() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle; it ends us
    replies = os.fdopen(os.dup(1), "wb")
    os.dup2(2, 1)  # anything printed goes to the log, never into a frame
    os.environ["HF_HUB_OFFLINE"] = "1"
    module = _PRELOAD.get(sys.argv[1]) if len(sys.argv) > 1 else None
    if module:
        try:
            importlib.import_module(module)
        except Exception as exc:  # not installed or broken: building the engine says so properly
            record(log, f"preloading {module}", exc, logging.DEBUG)
    serve(sys.stdin.buffer, replies)


if __name__ == "__main__":
    main()
