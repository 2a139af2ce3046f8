"""The run --script format (parsec_tui/session/script.py): read and written in one place."""

from __future__ import annotations

import pytest

from parsec_tui.session.script import load_script, parse_script, script_lines
from parsec_tui.yamlio import FileError


def test_iterations_answers_modes_and_undo():
    script = parse_script("""
# saved session
explain: you spilled it
answer: yes
answer: 20 degrees
mode: cost
undo
explain: also slower please
answer: no
give up
""", "x.txt")
    assert [i.explanation.text for i in script.iterations] == ["you spilled it", "also slower please"]
    assert [a.text for a in script.iterations[0].answers] == ["yes", "20 degrees"]
    assert script.iterations[0].answers[1].line == 5
    assert script.iterations[0].mode == "cost" and script.iterations[1].mode == "bound"
    assert script.iterations[1].undo_before == 1
    assert script.gives_up


@pytest.mark.parametrize("text,line,words", [
    ("answer: yes\n", 1, "before any 'explain:'"),
    ("explain: x\nsay: hello\n", 2, "expected 'explain: ...'"),
    ("explain: x\nmode: maybe\n", 2, "bound' or 'cost"),
    ("explain:\n", 1, "needs some text"),
    ("explain: x\ngive up\nanswer: yes\n", 3, "nothing may follow"),
    ("feasibility: maybe\nexplain: x\n", 1, "'on' or 'off'"),
    ("explain: x\nfeasibility: on\n", 2, "before the first 'explain:'"),
])
def test_bad_lines_name_their_line(text, line, words):
    with pytest.raises(FileError) as err:
        parse_script(text, "bad.txt")
    assert f"line {line}" in str(err.value) and words in str(err.value)


def test_empty_and_missing_scripts(tmp_path):
    with pytest.raises(FileError, match="no 'explain:' line"):
        parse_script("# nothing\n", "empty.txt")
    with pytest.raises(FileError, match="file not found"):
        load_script(tmp_path / "nope.txt")


def test_script_module_does_not_import_drake():
    import subprocess
    import sys

    code = "import sys, parsec_tui.session.script; sys.exit(1 if any(m.startswith('pydrake') for m in sys.modules) else 0)"
    assert subprocess.run([sys.executable, "-c", code]).returncode == 0


def test_a_script_names_the_method_its_answers_were_given_to():
    script = parse_script("method: tree\nexplain: the cup spilled\nanswer: yes\n", "s.txt")
    assert script.method == "tree"
    with pytest.raises(FileError, match="line 2.*before the first 'explain:'"):
        parse_script("explain: the cup spilled\nmethod: tree\n", "s.txt")


def test_a_script_says_whether_the_first_dialogue_used_the_feasibility_check():
    assert parse_script("feasibility: off\nexplain: x\n").feasibility is False
    assert parse_script("screen: off\nexplain: x\n").feasibility is False  # the older spelling still reads
    assert parse_script("explain: x\n").feasibility is None
    records = [{"event": "scenario", "name": "handoff", "path": "h.yaml", "method": "eig"},
               {"event": "explanation", "text": "you spilled it"}, {"event": "feasibility", "used": True},
               {"event": "answer", "text": "yes"}, {"event": "explanation", "text": "and slower"},
               {"event": "feasibility", "used": False}]
    lines = script_lines(records)
    assert lines.index("feasibility: on") == lines.index("explain: you spilled it") - 1
    assert "feasibility: off" not in lines  # only the first dialogue can use the check
    assert parse_script("\n".join(lines)).feasibility is True


@pytest.mark.parametrize("kind", ["missing", "empty", "corrupt", "text", "traversal"])
def test_a_bad_wav_line_fails_with_its_line_before_any_planning(tmp_path, monkeypatch, capsys, kind):
    """load_script opens every WAV a script names, so a bad one is one line with exit 2
    before the skill is planned (reliability review SC05-SC07, SC21, SC22)."""
    import os

    from parsec_tui.cli import main
    from parsec_tui.planning import scenario_planner

    names = {"missing": "nosuch.wav", "empty": "empty.wav", "corrupt": "corrupt.wav", "text": "text.wav",
             "traversal": "../../../../../../etc/passwd.wav"}
    (tmp_path / "empty.wav").write_bytes(b"")
    (tmp_path / "corrupt.wav").write_bytes(os.urandom(4096))
    (tmp_path / "text.wav").write_text("root:x:0:0:root:/root:/bin/bash\n" * 20)
    script = tmp_path / "s.txt"
    script.write_text(f"explain: the cup spilled\nanswer: {names[kind]}\n")

    def no_planning(*args, **kwargs):
        raise AssertionError("planned before the script was checked")

    monkeypatch.setattr(scenario_planner.ScenarioPlanner, "from_scenario", no_planning)
    assert main(["run", "handoff", "--script", str(script), "--screen", "off"]) == 2
    err = capsys.readouterr().err
    assert f"{script}, line 2:" in err and "Traceback" not in err
    assert ("no such audio file" in err) if kind in ("missing", "traversal") else ("cannot read" in err or "not a PCM WAV" in err)


def test_a_wav_script_is_read_without_opening_its_audio_when_asked(tmp_path):
    script = tmp_path / "s.txt"
    script.write_text("explain: the cup spilled\nanswer: nosuch.wav\n")
    with pytest.raises(FileError, match="line 2"):
        load_script(script)
    assert load_script(script, check_audio=False).iterations[0].answers[0].text == "nosuch.wav"
