"""The explanations corpus: what survey participants said to the robot, one per line.

Format (UTF-8): one explanation per line; blank lines and lines starting with ``#`` are
skipped; an optional ``high|`` or ``low|`` prefix labels the explanation's quality (the
paper's high/low bins). Unlabelled lines have quality ``None`` and count only in the
combined bin.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from parsec_tui.yamlio import FileError, read_text_file

QUALITIES = ("high", "low")


@dataclass(frozen=True)
class Explanation:
    text: str
    quality: str | None  # "high", "low" or None (unlabelled)
    line: int = 0


def parse_corpus(text: str, path: str | Path = "<string>") -> list[Explanation]:
    explanations: list[Explanation] = []
    first_seen: dict[str, int] = {}
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        quality: str | None = None
        label, bar, rest = line.partition("|")
        # Only a single bare word before the bar is a label; a sentence may contain "|".
        if bar and re.fullmatch(r"[A-Za-z]+", label.strip()):
            label = label.strip().lower()
            if label not in QUALITIES:
                raise FileError(
                    path,
                    f"unknown quality label '{label}' (use 'high|' or 'low|', or no prefix)",
                    number,
                )
            quality, line = label, rest.strip()
        if not line:
            raise FileError(path, f"'{quality}|' is followed by no explanation", number)
        same = " ".join(line.lower().split())
        if same in first_seen:  # a repeat would count one person twice in the statistics
            raise FileError(path, f"repeats the explanation of line {first_seen[same]}; "
                                  "list each explanation once", number)
        first_seen[same] = number
        explanations.append(Explanation(line, quality, number))
    if not explanations:
        raise FileError(path, "no explanations in the file (one per line; '#' lines are comments)")
    return explanations


def load_corpus(path: str | Path) -> list[Explanation]:
    return parse_corpus(read_text_file(path, "an explanations file"), Path(path))
