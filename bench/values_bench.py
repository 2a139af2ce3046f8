"""Value-reading accuracy of ``find_quantities`` on a held-out set of sentences.

    .venv/bin/python -m bench.values_bench                      # reader only
    .venv/bin/python -m bench.values_bench --dialogue           # and the eig dialogue

Each row of the TSV (type, value_si, vague, sentence) is read with ``find_quantities``:

- correct: the first quantity of the intended lifted type has the intended SI value
  within 5% (a range "lo..hi" is correct when that value lies in [lo, hi] within 5%). A
  row marked "+v" asks for a change ("another 10 cm further"): there the reading must be
  relative with offset v; elsewhere a relative reading is wrong, since the dialogue would
  resolve it against the failed plan's measurement;
- wrong:   something was read, but not a quantity of that type with that value;
- missing: no quantity at all.

Accuracy is over the non-vague rows; vague rows ("an arm's length") are listed with what
the reader made of them.

``--dialogue`` drives the real ``eig`` Dialogue on the kitchen domain with a truthful
SimulatedUser that wants the sentence's value in one constraint per type: angle ->
handoff's upright(cup, angle), distance -> cleaning's min_distance(arm, alex, distance),
speed -> max_speed(arm, speed) (cleaning scenario). It counts the value as landed when
the dialogue finds that constraint, with the sentence's value (within 5%), and asked no
follow-up (value) question. "+v" rows are skipped there (their value depends on the
failed plan's measurement).
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

from parsec_tui.core.quantities import find_quantities

DEFAULT = ROOT / "data" / "values" / "heldout_values.tsv"


@dataclass
class Row:
    lifted_type: str
    lo: float
    hi: float
    vague: bool
    sentence: str
    relative: bool = False  # '+0.1': the person asks for a change by that much

    @property
    def is_range(self) -> bool:
        return self.lo != self.hi

    @property
    def value(self) -> float:
        return self.lo if not self.is_range else (self.lo + self.hi) / 2

    def matches(self, got: float | None) -> bool:
        if got is None:
            return False
        return self.lo * 0.95 <= got <= self.hi * 1.05


def load(path: Path) -> list[Row]:
    rows = []
    for line in path.read_text(encoding="utf-8").splitlines():
        if not line.strip() or line.startswith("#") or line.startswith("type\t"):
            continue
        kind, value, vague, sentence = line.split("\t", 3)
        relative = value.startswith("+")
        lo, _, hi = value.lstrip("+").partition("..")
        rows.append(Row(kind, float(lo), float(hi or lo), vague.strip() == "yes", sentence.strip(),
                        relative))
    return rows


def reading(q, relative: bool) -> float | None:
    """The value read, if it is of the kind asked: a change (relative) or a plain value."""
    if q.relative is not None:
        return q.relative.offset if relative else None
    return None if relative else q.value


def describe(qs) -> str:
    if not qs:
        return "nothing"
    parts = []
    for q in qs:
        v = q.relative.offset if q.relative is not None else q.value
        rel = " rel" if q.relative is not None else ""
        approx = " ~" if q.approximate else ""
        parts.append(f"{q.lifted_type}={v if v is None else round(v, 4)}{rel}{approx} [{q.text!r}]")
    return "; ".join(parts)


def judge(row: Row) -> tuple[str, list]:
    qs = find_quantities(row.sentence)
    same = [q for q in qs if q.lifted_type == row.lifted_type]
    if same and row.matches(reading(same[0], row.relative)):
        return "correct", qs
    return ("wrong" if qs else "missing"), qs


def run_dialogues(rows: list[Row], method: str) -> None:
    from parsec_tui.core.dialogue import Dialogue
    from parsec_tui.core.turns import VALUE
    from parsec_tui.core.feedback import FeedbackScorer
    from parsec_tui.core.simulated_user import SimulatedUser
    from parsec_tui.core.tree import ParsecTree
    from parsec_tui.scenario import load_scenario

    setups = {}
    for kind, task, spec in (("angle", "handoff", None), ("distance", "cleaning", None),
                             ("speed", "cleaning", "max_speed(arm, speed)")):
        scenario = load_scenario(ROOT / "scenarios" / f"{task}.yaml")
        intended = scenario.domain.constraint(spec) if spec else scenario.intended[0]
        setups[kind] = (scenario.domain, ParsecTree.build(scenario.domain),
                        FeedbackScorer(scenario.domain), intended)
    landed = n = 0
    print(f"\ndialogue ({method}): value lands in the proposed constraint without a follow-up")
    for row in rows:
        if row.vague or row.relative:
            continue
        domain, tree, scorer, intended = setups[row.lifted_type]
        want = intended.with_value(row.lifted_type, row.value)
        user = SimulatedUser(domain, want, seed=0)
        d = Dialogue(tree, scorer, row.sentence, method, seed=0)
        q = d.question
        while q is not None:
            q = d.answer(user.respond(q))
        o = d.outcome
        found = o.constraint is not None and o.constraint.key == want.key
        got = o.constraint.value(row.lifted_type) if found else None
        asked_value = any(q.kind == VALUE for q, _ in o.turns)
        ok = found and row.matches(got) and not asked_value
        n += 1
        landed += ok
        if not ok:
            why = ("wrong constraint " + str(o.constraint and o.constraint.key)) if not found else \
                ("asked a follow-up" if asked_value else f"value {got}")
            print(f"  MISS {why}: {row.sentence}")
    print(f"dialogue: {landed}/{n} = {100 * landed / max(1, n):.1f}% landed without a follow-up")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("tsv", nargs="?", default=str(DEFAULT))
    p.add_argument("--dialogue", action="store_true", help="also run the eig dialogue")
    p.add_argument("--method", default="eig")
    args = p.parse_args(argv)
    rows = load(Path(args.tsv))
    counts = {"correct": 0, "wrong": 0, "missing": 0}
    failures, vague = [], []
    for row in rows:
        verdict, qs = judge(row)
        if row.vague:
            vague.append((verdict, row, qs))
            continue
        counts[verdict] += 1
        if verdict != "correct":
            failures.append((verdict, row, qs))
    scored = sum(counts.values())
    print(f"{args.tsv}: {len(rows)} sentences, {scored} scored, {len(vague)} vague")
    print(f"correct {counts['correct']}  wrong {counts['wrong']}  missing {counts['missing']}  "
          f"accuracy {100 * counts['correct'] / max(1, scored):.1f}%")
    if failures:
        print("\nfailures:")
        for verdict, row, qs in failures:
            want = f"{row.lo}..{row.hi}" if row.is_range else f"{'+' if row.relative else ''}{row.lo:g}"
            print(f"  {verdict:7} want {row.lifted_type}={want}: {row.sentence}\n          got {describe(qs)}")
    print("\nvague (not scored):")
    for verdict, row, qs in vague:
        print(f"  {verdict:7} typical {row.lifted_type}={row.lo:g}: {row.sentence}\n          got {describe(qs)}")
    if args.dialogue:
        run_dialogues(rows, args.method)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
