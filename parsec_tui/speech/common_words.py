"""Writes data/common_words.txt: the most frequent English words by the unigram probabilities
of PocketSphinx's bundled general LM (en-us.lm.bin), for the domain LM's general backbone.

    python -m parsec_tui.speech.common_words [N]

Shipped as a file because probing 126k dictionary words takes ~1 s, too slow for start-up.
"""

from __future__ import annotations

import sys
from pathlib import Path

OUT = Path(__file__).parent / "data" / "common_words.txt"


def load_common_words(limit: int) -> list[str]:
    if limit <= 0 or not OUT.is_file():
        return []
    words = []
    with open(OUT, encoding="utf-8") as fh:
        for line in fh:
            if not line.startswith("#") and line.strip():
                words.append(line.strip())
                if len(words) >= limit:
                    break
    return words


def main(argv: list[str] | None = None) -> int:
    import pocketsphinx

    argv = sys.argv[1:] if argv is None else argv
    n = int(argv[0]) if argv else 5000
    model = Path(pocketsphinx.get_model_path()) / "en-us"
    lm = pocketsphinx.NGramModel.readfile(str(model / "en-us.lm.bin"))
    scored = []
    with open(model / "cmudict-en-us.dict", encoding="utf-8") as fh:
        for line in fh:
            word = line.split(" ", 1)[0]
            if "(" in word or not word.replace("'", "").isalpha():
                continue
            scored.append((lm.prob([word]), word))
    scored.sort(reverse=True)
    OUT.parent.mkdir(exist_ok=True)
    OUT.write_text(f"# {n} most frequent words by the unigram of pocketsphinx en-us.lm.bin "
                   "(python -m parsec_tui.speech.common_words)\n" + "\n".join(w for _, w in scored[:n]) + "\n")
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
