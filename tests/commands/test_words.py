"""`parsec-tui words` end to end, as a scenario author runs it."""

import subprocess
import sys
from pathlib import Path

from parsec_tui.core.domain import load_domain

ROOT = Path(__file__).resolve().parents[2]

DOMAIN = """\
name: tiny
types:
  objects:
    noun: one of the objects
    values:
      cup: {label: the cup, exact: [cup], similar: [cup.n.01, glass.n.02]}
  angle:
    kind: lifted
    unit: deg
    exact: [angle]
    similar: [tilt.n.04]
functions:
  - name: upright
    params: [objects, angle]
    question: Should I keep {0} upright?
    followup: How far may {0} tilt?
    render: keep {0} upright
"""


def _words(*args):
    return subprocess.run([sys.executable, "-m", "parsec_tui.cli", "words", *args],
                          capture_output=True, text=True, timeout=300)


def test_propose_prints_a_diff_and_changes_nothing(tmp_path):
    path = tmp_path / "tiny.yaml"
    path.write_text(DOMAIN)
    result = _words("propose", str(path))
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith(f"--- a/{path}")
    assert "+      tilt," in result.stdout and "+          drinking glass," in result.stdout
    assert "words proposed" in result.stderr
    assert path.read_text() == DOMAIN


def test_write_puts_the_proposals_in_the_file_and_a_second_run_has_none(tmp_path):
    path = tmp_path / "tiny.yaml"
    path.write_text(DOMAIN)
    assert _words("propose", str(path), "--write").returncode == 0
    assert {"tilt", "lean"} <= load_domain(path).types["angle"].exact
    again = _words("propose", str(path))
    assert again.returncode == 0 and again.stdout == ""


def test_a_scenario_file_leads_to_its_domain_file():
    result = _words("propose", str(ROOT / "scenarios/handoff.yaml"))
    assert result.returncode == 0, result.stderr
    assert result.stdout == ""  # the shipped domain is reviewed: nothing left to propose


def test_senses_lists_what_each_similar_entry_stands_for(tmp_path):
    path = tmp_path / "tiny.yaml"
    path.write_text(DOMAIN)
    result = _words("senses", str(path))
    assert result.returncode == 0, result.stderr
    assert "tilt.n.04" in result.stdout and "departs from the vertical" in result.stdout


def test_bad_input_gets_one_line_not_a_traceback(tmp_path):
    path = tmp_path / "tiny.yaml"
    path.write_text(DOMAIN.replace("tilt.n.04", "tilt.n.99"))
    cases = [("propose", str(tmp_path / "missing.yaml")), ("propose", str(path)),
             ("propose", str(ROOT / "scenarios/domains/kitchen.yaml"), "--element", "teapot")]
    for args in cases:
        result = _words(*args)
        assert result.returncode == 2, (args, result.stderr)
        assert "Traceback" not in result.stderr and len(result.stderr.strip().splitlines()) == 1
    assert "line 11" in _words("propose", str(path)).stderr  # the similar list of angle


def test_a_domain_that_extends_the_kitchen_gets_the_words_of_what_it_adds(tmp_path):
    """A docs-only author's own domain (extends: kitchen.yaml, add_values) was refused with
    "unknown field 'extends'": senses and propose read it merged, and speak of the values it
    adds only (the kitchen's words are the kitchen file's), written where they are."""
    path = tmp_path / "laundry.yaml"
    path.write_text("name: laundry\nextends: kitchen.yaml\nadd_values:\n  objects:\n"
                    "    tub:\n      label: the tub\n      exact: [tub]\n      similar: [tub.n.01]\n")
    senses = _words("senses", str(path))
    assert senses.returncode == 0, senses.stderr
    assert senses.stdout.startswith("tub:\n  tub.n.01 = bathtub.n.01") and "cup.n.01" not in senses.stdout
    proposed = _words("propose", str(path))
    assert proposed.returncode == 0, proposed.stderr
    assert "+        bathtub," in proposed.stdout and "cup" not in proposed.stdout
    assert _words("propose", str(path), "--write").returncode == 0
    assert "bathtub" in load_domain(path).values["tub"].exact and "cup" in load_domain(path).values
    again = _words("propose", str(path))
    assert again.returncode == 0 and again.stdout == ""
