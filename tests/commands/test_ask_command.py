"""`parsec-tui ask` end to end, as a user runs it."""

import json
import subprocess
import sys

import pytest

CASES = [
    ("handoff", "keep the cup upright", "upright(cup, angle)"),
    ("pouring", "pour it into the bowl, not onto the table", "above(cup, bowl)"),
    ("cleaning", "you came way too close to me", "min_distance(arm, alex, distance)"),
]


def _ask(*args, stdin=""):
    return subprocess.run([sys.executable, "-m", "parsec_tui.cli", "ask", *args],
                          capture_output=True, text=True, input=stdin, timeout=120)


@pytest.mark.parametrize("scenario, explanation, expected", CASES)
def test_simulated_ask_finds_the_intended_constraint(scenario, explanation, expected):
    result = _ask(f"scenarios/{scenario}.yaml", explanation, "--simulate", "--json")
    assert result.returncode == 0, result.stderr
    record = json.loads(result.stdout)
    assert record["found"] and record["constraint"] == expected
    assert record["yes_no_questions"] == len([q for q in record["questions"] if q["kind"] == "yes_no"])


def test_interactive_ask_reads_answers_from_stdin():
    # tree method on handoff: answer "no" to everything until input runs out -> clear error
    result = _ask("handoff", "keep the cup upright", "--method", "nlp", stdin="yep\n20 degrees\n")
    assert result.returncode == 0, result.stderr
    assert "keep the cup upright" in result.stdout.lower()


def test_bad_input_gets_a_message_not_a_traceback():
    for args, stdin in [(("handoff", "   "), ""), (("nowhere", "x"), ""),
                        (("handoff", "keep the cup upright"), "banana\n")]:
        result = _ask(*args, stdin=stdin)
        assert result.returncode != 0
        assert "Traceback" not in result.stderr + result.stdout
        assert result.stderr.strip() or "robot:" in result.stdout


def test_interactive_json_keeps_stdout_pure_json():
    # the questions go to stderr so that stdout parses as the one JSON record
    result = _ask("cleaning", "you came way too close to me", "--json", "--method", "tree-nlp",
                  stdin="yes\nyes\n30 cm\n")
    assert result.returncode == 0, result.stderr
    record = json.loads(result.stdout)
    assert record["constraint"] == "min_distance(arm, alex, distance)"
    assert "robot:" in result.stderr and "robot:" not in result.stdout


def test_simulate_without_intended_fix_is_bad_input(tmp_path):
    from pathlib import Path

    domain = Path(__file__).resolve().parents[2] / "scenarios" / "domains" / "kitchen.yaml"
    scenario = tmp_path / "bare.yaml"
    scenario.write_text(f"name: bare\ntitle: Bare\ndomain: {domain}\n", encoding="utf-8")
    result = _ask(str(scenario), "keep the cup upright", "--simulate")
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert "intended" in result.stderr


def test_an_answer_that_is_not_yes_or_no_is_asked_again():
    result = _ask("cleaning", "you came way too close to me", "--method", "tree-nlp",
                  stdin="banana\nyes\nyes\n30 cm\n")
    assert result.returncode == 0, result.stderr
    assert "didn't catch a yes or a no in \"banana\"" in result.stdout
    assert result.stdout.count("Is it about Alex, the robot arm and a distance?") == 2


def test_cli_turns_an_uncaught_answer_error_into_one_line(monkeypatch, capsys):
    from parsec_tui import cli
    from parsec_tui.commands import ask
    from parsec_tui.core.answers import AnswerError

    def bad_run(args):
        raise AnswerError("The value has to be greater than zero.")

    monkeypatch.setattr(ask, "run", bad_run)
    assert cli.main(["ask", "handoff", "x"]) == 2
    err = capsys.readouterr().err
    assert err.strip() == "parsec-tui: The value has to be greater than zero."
