"""Script turns that name a WAV file: `parsec-tui run SCENARIO --script FILE` transcribes them.

The WAVs are synthesized at test time with espeak-ng + sox (skipped, with the reason, when
either is missing); assertions are on meaning: the same constraint as the typed session.
"""

from __future__ import annotations

import json

import pytest

from parsec_tui.cli import main
from parsec_tui.scenario import load_scenario

EXPLANATION = "Pour it into the bowl, not on the table."


def _typed_answers(scenario) -> list[str]:
    """What the simulated user answers after the typed explanation, as spoken answers."""
    from parsec_tui.planning import ScenarioPlanner
    from parsec_tui.session.repair import RepairSession, SimulatedResponder, drive

    said: list[str] = []

    def record(kind, data):
        if kind == "question":
            a = data["answer"]
            said.append(f"{round(a.value * 100)} centimetres" if a.kind == "value" else
                        {"yes": "yes", "no": "no", "unsure": "not sure"}[a.kind])

    session = RepairSession(ScenarioPlanner.from_scenario(scenario), scenario)
    outcome = drive(session, SimulatedResponder(scenario, EXPLANATION), on_event=record)
    assert outcome.repaired
    return said


def test_script_answers_given_as_wav_files_repair_like_typed_ones(tmp_path, speak, capsys):
    scenario = load_scenario("pouring")
    answers = _typed_answers(scenario)
    assert answers, "the typed session asked nothing: nothing to speak"
    lines = [f"explain: {EXPLANATION}"]
    for i, spoken in enumerate(answers):
        wav = speak(" ".join(f"{n}" for n in spoken.split()))
        target = tmp_path / f"answer{i}.wav"
        target.write_bytes(wav.read_bytes())
        lines.append(f"answer: answer{i}.wav")  # relative to the script's folder
    script = tmp_path / "session.txt"
    script.write_text("\n".join(lines) + "\n")
    rc = main(["run", "pouring", "--script", str(script), "--json"])
    captured = capsys.readouterr()
    assert "Traceback" not in captured.err
    record = json.loads(captured.out)
    assert rc == 0 and record["repaired"] is True, (answers, captured.err)
    assert record["iterations"][0]["constraint"] == "above(cup, bowl)"


def test_a_spoken_explanation_is_transcribed(tmp_path, speak, capsys):
    wav = speak("pour it into the bowl not on the table")
    (tmp_path / "explain.wav").write_bytes(wav.read_bytes())
    script = tmp_path / "s.txt"
    script.write_text("explain: explain.wav\n")  # no answers: the dialogue ends after its first question
    rc = main(["run", "pouring", "--script", str(script), "--json"])
    captured = capsys.readouterr()
    assert rc in (0, 1) and "Traceback" not in captured.err, captured.err  # 1: not repaired
    heard = json.loads(captured.out)["iterations"][0]["explanation"]
    assert heard and not heard.endswith(".wav")  # what was heard (noisy), not the file name


def test_a_missing_wav_is_one_clear_line_naming_it(tmp_path, capsys):
    script = tmp_path / "s.txt"
    script.write_text("# spoken session\nexplain: recordings/missing.wav\n")
    rc = main(["run", "pouring", "--script", str(script)])
    err = capsys.readouterr().err
    assert rc == 2 and "missing.wav" in err and "line 2" in err and "Traceback" not in err
