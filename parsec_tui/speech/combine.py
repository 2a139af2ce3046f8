"""Combining two recognisers' readings of one explanation, word by word.

Whisper and Moonshine err in different places on the same audio ("keep the car upright" /
"keep the cup upright"). The readings are aligned word by word (edit distance); where they
differ, the primary's word is kept unless the other reading has a word of the *scene's*
vocabulary there (an object, person, robot part or constraint word of the domain) and the
primary's word is not one. Nothing comes from test sentences: the vocabulary is the domain's.
"""

from __future__ import annotations

from collections.abc import Collection


def align(a: list[str], b: list[str]) -> list[tuple[str | None, str | None]]:
    """Word alignment of ``a`` and ``b`` (None on the side that has no word there)."""
    n, m = len(a), len(b)
    cost = [[0] * (m + 1) for _ in range(n + 1)]
    for i in range(n + 1):
        cost[i][0] = i
    for j in range(m + 1):
        cost[0][j] = j
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            cost[i][j] = min(cost[i - 1][j] + 1, cost[i][j - 1] + 1, cost[i - 1][j - 1] + (a[i - 1] != b[j - 1]))
    pairs: list[tuple[str | None, str | None]] = []
    i, j = n, m
    while i > 0 or j > 0:
        if i > 0 and j > 0 and cost[i][j] == cost[i - 1][j - 1] + (a[i - 1] != b[j - 1]):
            pairs.append((a[i - 1], b[j - 1]))
            i, j = i - 1, j - 1
        elif i > 0 and cost[i][j] == cost[i - 1][j] + 1:
            pairs.append((a[i - 1], None))
            i -= 1
        else:
            pairs.append((None, b[j - 1]))
            j -= 1
    return pairs[::-1]


def combine(primary: str, other: str, scene_words: Collection[str], insert: bool = False) -> str:
    """``primary`` with the scene words ``other`` heard where ``primary`` heard a non-scene word
    (``insert``: also where ``primary`` heard nothing at all)."""
    if not other.strip():
        return primary
    out: list[str] = []
    for mine, theirs in align(primary.split(), other.split()):
        if mine is not None and theirs is not None and mine != theirs:
            out.append(theirs if theirs in scene_words and mine not in scene_words else mine)
        elif mine is None:
            if insert and theirs in scene_words:
                out.append(theirs)
        else:
            out.append(mine)
    return " ".join(out)
