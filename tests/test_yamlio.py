"""The YAML reader for files people write: bounded, YAML 1.2 scalars, errors with a line."""

from __future__ import annotations

import pytest

from parsec_tui.yamlio import MAX_FILE_BYTES, FileError, load_yaml, parse_yaml


def test_an_alias_bomb_is_refused_before_it_expands(tmp_path):
    # "billion laughs": 9 levels of 9 aliases, ~387 million values once expanded
    rows = ['a: &a [' + ','.join(['"lol"'] * 9) + ']']
    rows += [f'{chr(98 + i)}: &{chr(98 + i)} [' + ','.join([f'*{chr(97 + i)}'] * 9) + ']' for i in range(8)]
    path = tmp_path / "bomb.yaml"
    path.write_text("name: b\nplanner:\n" + "".join("  " + r + "\n" for r in rows))
    with pytest.raises(FileError, match="anchors and aliases"):
        load_yaml(path)


def test_a_few_aliases_are_fine():
    doc = parse_yaml("base: &b {radius: 0.1}\ncup: *b\nbowl: [*b, *b]\n")
    assert doc.data["cup"] == {"radius": 0.1}
    assert doc.data["bowl"] == [{"radius": 0.1}, {"radius": 0.1}]


def test_a_huge_file_is_refused_with_its_size(tmp_path):
    path = tmp_path / "huge.yaml"
    path.write_text("# " + "x" * (MAX_FILE_BYTES + 10) + "\nname: x\n")
    with pytest.raises(FileError, match=r"too big for a YAML file \(at most 1 MB\)"):
        load_yaml(path)


@pytest.mark.parametrize("text, expected", [
    ("exact: [on, top, no, yes, off, y, n]", ["on", "top", "no", "yes", "off", "y", "n"]),
    ("exact: [true, false]", [True, False]),
])
def test_only_true_and_false_are_booleans(text, expected):
    assert parse_yaml(text).data["exact"] == expected


@pytest.mark.parametrize("text, expected", [
    ("x: 1e308", 1e308), ("x: -2.5", -2.5), ("x: .5", 0.5), ("x: 12", 12), ("x: 0o17", 15),
    ("x: 0x1f", 31), ("x: 1:20", "1:20"), ("x: 012", 12),
])
def test_numbers_are_read_as_yaml_1_2_does(text, expected):
    assert parse_yaml(text).data["x"] == expected


def test_infinity_and_nan_are_still_numbers_for_the_validators_to_refuse():
    data = parse_yaml("a: .inf\nb: -.inf\nc: .nan\n").data
    assert data["a"] == float("inf") and data["b"] == float("-inf") and data["c"] != data["c"]


def test_a_tag_on_a_list_or_mapping_is_refused_with_its_line():
    with pytest.raises(FileError, match=r"line 2, field 'intended': the YAML tag '!!python/object/new:os.system'"):
        parse_yaml("name: x\nintended: !!python/object/new:os.system\n  - echo hi\n")


def test_a_control_character_in_a_file_is_refused_with_its_line(tmp_path):
    from parsec_tui.yamlio import read_text_file

    path = tmp_path / "script.txt"
    path.write_text("explain: it spilled\nexplain: \x1b[2J\x1b[1;31mboom\n")
    with pytest.raises(FileError, match=r"script.txt, line 2: holds a control character \('\\x1b'\)"):
        read_text_file(path)
    path.write_text("explain: tabs\tand\r\nCRLF are fine\n")
    assert "tabs" in read_text_file(path)
