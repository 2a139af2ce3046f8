"""`parsec-tui SCENARIO` opens the TUI on it, as `--scenario SCENARIO` does."""

import pytest

from parsec_tui.cli import main, scenario_as_option


def test_a_scenario_name_or_file_is_the_tui_s_scenario(tmp_path):
    # `parsec-tui bowl_past_sam` answered "invalid choice: 'bowl_past_sam'" and listed the subcommands
    assert scenario_as_option(["bowl_past_sam"]) == ["--scenario", "bowl_past_sam"]
    own = tmp_path / "mine.yaml"
    own.write_text("name: mine\n")  # resolved as a file; its content is the TUI's to judge
    assert scenario_as_option([str(own), "--method", "eig"]) == ["--scenario", str(own), "--method", "eig"]
    # subcommands, options and no arguments are left alone
    for argv in (["run", "handoff"], ["--scenario", "pouring"], [], ["-h"]):
        assert scenario_as_option(list(argv)) == argv


def test_a_word_that_is_neither_keeps_argparse_s_error(capsys):
    assert scenario_as_option(["rnu"]) == ["rnu"]
    with pytest.raises(SystemExit) as stop:
        main(["rnu"])
    assert stop.value.code == 2 and "invalid choice: 'rnu'" in capsys.readouterr().err
