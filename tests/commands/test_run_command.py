"""parsec-tui run: JSON record, exit codes, clear one-line errors."""

from __future__ import annotations

import json
import logging

import pytest

from parsec_tui.cli import main


def test_run_simulate_json_repairs_pouring(capsys):
    rc = main(["run", "pouring", "--simulate", "--explanation", "Pour it into the bowl, not on the table.",
               "--json"])
    out = capsys.readouterr().out
    record = json.loads(out)
    assert rc == 0
    assert record["baseline"]["success"] is False and "pour_offset_m" in record["baseline"]["metrics"]
    assert record["repaired"] is True
    (iteration,) = record["iterations"]
    assert iteration["constraint"] == "above(cup, bowl)"
    assert {"explanation", "yes_no_questions", "followups", "plan"} <= set(iteration)
    assert iteration["plan"]["success"] is True and iteration["plan"]["solve_seconds"] > 0


def test_run_simulate_answers_as_eval_s_person_a_leaf_that_is_one_fix_with_the_intended(capsys):
    # the held bottle's top speed is one fix with the arm's (measured at the hand): eval's
    # simulated person says yes to it; run --simulate's said no and asked on
    rc = main(["run", "bottle_to_sam", "--simulate", "--explanation", "move the bottle more slowly, 25 cm/s at most",
               "--json"])
    record = json.loads(capsys.readouterr().out)
    assert rc == 0 and record["repaired"] is True
    (iteration,) = record["iterations"]
    assert iteration["constraint"] == "max_speed(bottle, speed)" and iteration["yes_no_questions"] == 1


def test_run_writes_an_html_replay(tmp_path, capsys):
    out = tmp_path / "replay.html"
    rc = main(["run", "pouring", "--simulate", "--html", str(out)])
    text = capsys.readouterr().out
    assert rc == 0 and "repaired" in text
    html = out.read_text()
    assert html.startswith("<") and "meshcat" in html.lower() and len(html) > 100_000


def test_bad_script_is_one_clear_line_with_exit_2(tmp_path, capsys):
    script = tmp_path / "s.txt"
    script.write_text("explain: it spilled\nplease: be careful\n")
    rc = main(["run", "handoff", "--script", str(script)])
    err = capsys.readouterr().err
    assert rc == 2 and "line 2" in err and "Traceback" not in err


def test_unknown_scenario_and_method_exit_2(capsys):
    assert main(["run", "no-such-scenario", "--simulate"]) == 2
    assert "no such scenario" in capsys.readouterr().err
    assert main(["run", "handoff", "--simulate", "--method", "guess"]) == 2
    assert "unknown method" in capsys.readouterr().err


def test_bad_planning_section_names_field_and_line(tmp_path, capsys):
    from pathlib import Path

    source = Path(__file__).resolve().parents[2] / "scenarios" / "handoff.yaml"
    text = source.read_text().replace("domain: domains/kitchen.yaml", f"domain: {source.parent}/domains/kitchen.yaml")
    text = text.replace("  control_points: 10", "  control_points: ten")
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    line = next(i for i, l in enumerate(text.splitlines(), 1) if "control_points: ten" in l)
    assert main(["run", str(bad), "--simulate"]) == 2
    err = capsys.readouterr().err
    assert f"line {line}" in err and "skill.control_points" in err and "expected a number" in err


def test_unwritable_html_path_is_said_before_planning(tmp_path, capsys):
    # a directory, or a folder that cannot be made: one line and exit 2, no traceback
    blocker = tmp_path / "file"
    blocker.write_text("x")
    for target in (tmp_path, blocker / "sub" / "replay.html"):
        rc = main(["run", "pouring", "--simulate", "--html", str(target)])
        captured = capsys.readouterr()
        assert rc == 2
        assert "cannot write the replay" in captured.err and "Traceback" not in captured.err
        assert "loading the robot" not in captured.out  # nothing was planned


def test_script_lines_the_session_never_used_are_noted_on_stderr(tmp_path, capsys):
    # the dialogue ends after line 4; lines 5-6 and a second iteration would be silently ignored
    script = tmp_path / "s.txt"
    script.write_text("explain: you came way too close to me\nanswer: yes\nanswer: yes\nanswer: 30 cm\n"
                      "answer: yes\nanswer: no\nexplain: and keep the cup upright\nanswer: yes\nundo\n")
    rc = main(["run", "cleaning", "--script", str(script), "--method", "tree-nlp", "--json"])
    captured = capsys.readouterr()
    assert rc == 0 and json.loads(captured.out)["repaired"] is True
    assert "lines 5, 6, 7, 8 and the final 1 'undo' not used" in captured.err


def test_a_scripts_method_line_is_used_and_checked(tmp_path, capsys):
    script = tmp_path / "s.txt"
    script.write_text("method: bogus\nexplain: the cup spilled\nanswer: yes\n")
    assert main(["run", "handoff", "--script", str(script)]) == 2
    err = capsys.readouterr().err
    assert "unknown method 'bogus'" in err and str(script) in err and "Traceback" not in err


def test_an_existing_replay_or_results_file_is_not_replaced_without_force(tmp_path, capsys):
    precious = tmp_path / "precious.html"
    precious.write_text("PRECIOUS CONTENT")
    assert main(["run", "pouring", "--simulate", "--html", str(precious)]) == 2
    captured = capsys.readouterr()
    assert "already exists (add --force to replace it)" in captured.err
    assert "loading the robot" not in captured.out and precious.read_text() == "PRECIOUS CONTENT"
    results = tmp_path / "results.json"
    results.write_text("{}")
    assert main(["eval", "handoff", "--methods", "nlp", "--trials", "1", "--json", str(results)]) == 2
    assert "already exists" in capsys.readouterr().err and results.read_text() == "{}"
    assert main(["eval", "handoff", "--methods", "nlp", "--trials", "1", "--grounding", "none",
                 "--quiet", "--json", str(results), "--force"]) == 0
    assert results.read_text() != "{}"


def test_meshcat_serves_on_loopback_only(problem):
    import socket
    from urllib.parse import urlparse

    from parsec_tui.planning.viz import PlanViewer

    viewer = PlanViewer(problem("handoff"))
    url = urlparse(viewer.url)
    assert url.hostname in ("localhost", "127.0.0.1")
    # reachable on loopback, refused on every other address of this machine
    with socket.create_connection(("127.0.0.1", url.port), timeout=5):
        pass
    others = {info[4][0] for info in socket.getaddrinfo(socket.gethostname(), None, socket.AF_INET)}
    for address in others - {"127.0.0.1"}:
        if address.startswith("127."):
            continue
        with pytest.raises(OSError):
            socket.create_connection((address, url.port), timeout=5).close()


def _handoff_copy(tmp_path, old: str, new: str):
    from pathlib import Path

    source = Path(__file__).resolve().parents[2] / "scenarios" / "handoff.yaml"
    text = source.read_text().replace("domain: domains/kitchen.yaml", f"domain: {source.parent}/domains/kitchen.yaml")
    assert old in text
    path = tmp_path / "changed.yaml"
    path.write_text(text.replace(old, new))
    return path


@pytest.mark.parametrize("json_flag", [[], ["--json"]])
def test_a_skill_that_cannot_reach_its_goal_is_bad_input_and_runs_no_dialogue(tmp_path, capsys, json_flag):
    """The trained skill alone cannot be planned (its goal 4 m away): no constraint a person
    adds can repair that, so no dialogue runs, nothing claims a 'last good plan', and the
    one line names skill.goal (reliability review S40/S41)."""
    scenario = _handoff_copy(tmp_path, "    cup: [0.97, 0.0, 0.95]\n", "    cup: [3.0, 3.0, 3.0]\n")
    line = next(i for i, l in enumerate(scenario.read_text().splitlines(), 1) if l.strip().startswith("goal:"))
    assert main(["run", str(scenario), "--simulate", "--screen", "off", *json_flag]) == 2
    captured = capsys.readouterr()
    assert f"line {line}, field 'skill.goal': the trained skill cannot reach its goal" in captured.err
    assert "Traceback" not in captured.err
    output = captured.out + captured.err
    assert "robot:" not in output and "Should I" not in output  # no doomed dialogue
    assert "last good plan" not in output and "last plan that worked" not in output


def test_run_without_a_responder_plans_and_shows_only_the_trained_skill(tmp_path, capsys):
    """What a scenario's author watches: the trained failure, and its replay, with no dialogue."""
    out = tmp_path / "trained.html"
    rc = main(["run", "handoff", "--json", "--html", str(out)])
    record = json.loads(capsys.readouterr().out)
    assert rc == 0 and record["trained"]["success"] is False and "questions" not in record
    assert out.stat().st_size > 0 and record["html"] == str(out)
    assert main(["run", "handoff", "--explanation", "you spilled it"]) == 2
    assert "--explanation needs --simulate or --script" in capsys.readouterr().err


def test_an_html_replay_alone_does_not_say_meshcat_listens(problem, caplog):
    # `run --html FILE` printed Drake's "Meshcat listening for connections at ..." (seen by a
    # docs-only author, session 12): read as Meshcat started though --meshcat was not given
    from parsec_tui.planning.viz import PlanViewer

    caplog.set_level(logging.INFO, logger="drake")
    PlanViewer(problem("handoff"), live=False)
    assert not any("listening" in r.getMessage() for r in caplog.records)
    PlanViewer(problem("handoff"), live=True)
    assert any("listening" in r.getMessage() for r in caplog.records)
