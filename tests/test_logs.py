"""Logging goes to one file in the user log dir, never to the terminal; every broad
except says what it caught."""

from __future__ import annotations

import logging

import pytest

from parsec_tui import logs
from parsec_tui.cli import main


@pytest.fixture
def log_file(tmp_path, monkeypatch):
    monkeypatch.setattr(logs, "log_dir", lambda: tmp_path)
    yield tmp_path / "parsec-tui.log"
    for handler in list(logging.getLogger("parsec_tui").handlers):
        if isinstance(handler, logging.FileHandler):
            logging.getLogger("parsec_tui").removeHandler(handler)
            handler.close()


def test_a_caught_fault_is_one_line_and_its_traceback_at_debug(log_file, capsys):
    log = logging.getLogger("parsec_tui.test")
    logs.setup("info")
    try:
        raise RuntimeError("the planner fell over")
    except RuntimeError as exc:
        logs.record(log, "violated(upright(cup, angle))", exc, logging.WARNING)
    text = log_file.read_text()
    assert "WARNING parsec_tui.test: violated(upright(cup, angle)): RuntimeError: the planner fell over" in text
    assert "Traceback" not in text
    logs.setup("debug")
    try:
        raise RuntimeError("again")
    except RuntimeError as exc:
        logs.record(log, "again", exc)
    assert "Traceback" in log_file.read_text()
    captured = capsys.readouterr()
    assert captured.out == captured.err == ""  # never the terminal


def test_the_level_comes_from_the_option_or_the_environment(log_file, monkeypatch, capsys):
    monkeypatch.setenv("PARSEC_LOG", "warning")
    assert logs.level_from(None) == logging.WARNING
    assert logs.level_from("debug") == logging.DEBUG
    assert main(["--log-level", "chatty", "ask", "handoff", "x"]) == 2
    assert capsys.readouterr().err.strip() == \
        "parsec-tui: log level must be one of debug, info, warning, error, not 'chatty'"


def test_a_command_error_is_logged_as_well_as_said(log_file, capsys):
    assert main(["ask", "no-such-scenario", "the cup spilled"]) == 2
    assert "no such scenario" in capsys.readouterr().err
    assert "FileError" in log_file.read_text()


def test_an_unwritable_log_dir_is_no_log_not_a_crash(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    assert logs.setup("info", directory=blocker / "logs") is None
