"""The app ends when its terminal goes away (tui.hangup): session 13 found a TUI under
``make run`` spinning at ~95 % CPU after its tmux server was killed."""
from __future__ import annotations

import os
import signal
import threading

from parsec_tui.tui.hangup import terminal_gone, watch_terminal


def test_a_closed_pseudo_terminal_is_gone():
    controller, terminal = os.openpty()
    try:
        assert not terminal_gone(terminal)
        os.close(controller)  # as the tmux server does when it is killed
        assert terminal_gone(terminal)
    finally:
        os.close(terminal)


class Calls:
    def __init__(self) -> None:
        self.count = 0
        self.event = threading.Event()

    def __call__(self) -> None:
        self.count += 1
        self.event.set()


def test_the_watch_calls_back_once_the_terminal_is_gone():
    controller, terminal = os.openpty()
    calls = Calls()
    watch = watch_terminal(terminal, calls, poll_s=0.01)
    try:
        assert watch is not None
        os.close(controller)
        calls.event.wait()  # no time limit: the suite's hang detector bounds a watch that never calls
        os.kill(os.getpid(), signal.SIGHUP)  # a hang-up after it changes nothing: once only
        assert calls.count == 1
    finally:
        watch.close()
        os.close(terminal)


def test_a_hang_up_signal_calls_back_and_close_restores_the_old_handler():
    controller, terminal = os.openpty()
    calls = Calls()
    before = signal.getsignal(signal.SIGHUP)
    watch = watch_terminal(terminal, calls, poll_s=3600)
    try:
        os.kill(os.getpid(), signal.SIGHUP)  # the handler runs in this (the main) thread before kill returns
        assert calls.count == 1
    finally:
        watch.close()
        os.close(controller)
        os.close(terminal)
    assert signal.getsignal(signal.SIGHUP) is before


def test_nothing_is_watched_without_a_terminal():
    read_end, write_end = os.pipe()
    try:
        assert watch_terminal(write_end, lambda: None) is None
    finally:
        os.close(read_end)
        os.close(write_end)
