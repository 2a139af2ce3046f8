from pathlib import Path

import pytest

from parsec_tui.evaluation.corpus import load_corpus, parse_corpus
from parsec_tui.yamlio import FileError

EXPLANATIONS = Path(__file__).resolve().parents[2] / "scenarios" / "explanations"


def test_parse_labels_comments_and_blank_lines():
    text = "# comment\n\nhigh|Keep the cup upright.\n  low| that was bad \nno label | with a bar\n"
    explanations = parse_corpus(text, "c.txt")
    assert [(e.text, e.quality, e.line) for e in explanations] == [
        ("Keep the cup upright.", "high", 3),
        ("that was bad", "low", 4),
        ("no label | with a bar", None, 5),
    ]


@pytest.mark.parametrize(
    "text, line, words",
    [
        ("high|fine\nhihg|typo in the label\n", 2, "unknown quality label 'hihg'"),
        ("low|\n", 1, "followed by no explanation"),
    ],
)
def test_bad_lines_name_file_and_line(text, line, words):
    with pytest.raises(FileError) as err:
        parse_corpus(text, "corpus.txt")
    assert err.value.line == line
    assert str(err.value).startswith(f"corpus.txt, line {line}: ")
    assert words in str(err.value)


def test_empty_file_and_unreadable_files(tmp_path):
    with pytest.raises(FileError, match="no explanations"):
        parse_corpus("# only a comment\n\n", "empty.txt")
    with pytest.raises(FileError, match="file not found"):
        load_corpus(tmp_path / "missing.txt")
    latin1 = tmp_path / "latin1.txt"
    latin1.write_bytes(b"high|ok\nlow|caf\xe9\n")
    with pytest.raises(FileError, match="not UTF-8") as err:
        load_corpus(latin1)
    assert err.value.line == 2


@pytest.mark.parametrize("task", ["handoff", "pouring", "cleaning"])
def test_project_corpus_has_enough_labelled_explanations(task):
    explanations = load_corpus(EXPLANATIONS / f"{task}.txt")
    assert len(explanations) >= 18
    assert {e.quality for e in explanations} == {"high", "low"}


def test_a_byte_order_mark_does_not_hide_the_first_label(tmp_path):
    # editors on Windows start UTF-8 files with a BOM; the first 'high|' must still be a label
    path = tmp_path / "bom.txt"
    path.write_bytes("\ufeffhigh|keep the cup upright\nlow|that was bad\n".encode("utf-8"))
    first, second = load_corpus(path)
    assert (first.text, first.quality) == ("keep the cup upright", "high")
    assert second.quality == "low"


def test_a_repeated_explanation_is_refused_with_both_lines():
    # repeats used to inflate the ANOVA's degrees of freedom silently
    with pytest.raises(FileError, match=r"c.txt, line 3: repeats the explanation of line 1"):
        parse_corpus("high|Keep the cup upright.\nlow|be careful\nhigh|keep the  cup upright.\n", "c.txt")
