"""Value changes said in the dialogue, read by the product's one reader, on held-out rows.

    .venv/bin/python -m bench.value_corrections            # data/value_corrections.tsv
    .venv/bin/python -m bench.value_corrections --show     # every row, read and expected

``data/value_corrections.tsv`` (40 rows, written by someone who never saw the code;
see data/README.md): the constraint in force (its wording, with D/A/S for its value), its
value, what the person says, and what should happen: a value ("40 cm"), a direction
("smaller" / "larger": the number goes down / up), or "none" (no change of the value).
It is a held-out test: the reader was built on examples of our own, and this script
reports its accuracy, it does not tune anything.

Each row is read in the two places a value change meets the product:

- **at the proposal**: the constraint is proposed with that value (a yes/no question,
  ``core.answers.parse_answer``): a value answer is a change, any other answer is none;
- **after a plan**: the constraint is in force and the person speaks
  (``session.RepairSession.value_change_in_play``, what ``explain`` and a non-proposal
  answer use): a change found, or none (then a new search would start).

A value is right within 5% or one display step (1 cm, 1 deg, 1 cm/s); a direction is right
when the new value moves that way from the current one.
"""

from __future__ import annotations

import argparse
import csv
import re
from dataclasses import dataclass
from pathlib import Path

from parsec_tui.core.answers import parse_answer
from parsec_tui.core.domain import ActiveConstraint
from parsec_tui.core.grounding import FAMILY_BOUND
from parsec_tui.core.quantities import parse_quantity
from parsec_tui.core.tree import ParsecTree
from parsec_tui.core.turns import YES_NO, Question
from parsec_tui.core.units import SI_UNITS
from parsec_tui.errors import AnswerError
from parsec_tui.scenario import load_scenario
from parsec_tui.session.repair import RepairSession

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "data" / "value_corrections.tsv"
SCENARIOS = ("handoff", "pouring", "cleaning")
PLACEHOLDER = {"D": "distance", "A": "angle", "S": "speed"}
STEP = {"distance": 0.01, "angle": 1.0, "speed": 0.01}


@dataclass
class Row:
    constraint: str
    current: str
    utterance: str
    expected: str


class NoPlanner:
    """Reading needs no planning; a session built for reading must never plan."""

    def plan(self, *args, **kwargs):
        raise AssertionError("the reader planned")

    def grounding(self, plan):
        return None

    def with_feasibility(self, baseline, *, compute, live=True, on_compute=None):
        return None


def rows(path: Path) -> list[Row]:
    with path.open(encoding="utf-8", newline="") as f:
        return [Row(*(cell.strip() for cell in r[:4])) for r in csv.reader(f, delimiter="\t")
                if len(r) >= 4 and not r[0].startswith("#")]


def find_constraint(wording: str):
    """(scenario, constraint) whose wording without a value matches ``wording``."""
    token = next(t for t in PLACEHOLDER if re.search(rf"\b{t}\b", wording))
    pattern = re.compile("^" + re.escape(wording).replace(token, ".+?", 1) + "$")
    for name in SCENARIOS:
        scenario = load_scenario(name)
        for leaf in ParsecTree.build(scenario.domain).leaves:
            c = leaf.constraint
            if c is not None and PLACEHOLDER[token] in c.lifted_types(scenario.domain) \
                    and pattern.match(c.render(scenario.domain)):
                return scenario, c, PLACEHOLDER[token]
    raise SystemExit(f"no constraint reads like '{wording}'")


def si(text: str, lifted: str) -> float:
    q = parse_quantity(text, lifted)
    if q is None or q.value is None:
        raise SystemExit(f"cannot read the value '{text}'")
    return float(q.value)


def judge(expected: str, current: float, new: float | None, lifted: str) -> bool:
    if expected == "none":
        return new is None
    if new is None:
        return False
    if expected in ("smaller", "larger"):
        return new < current if expected == "smaller" else new > current
    want = si(expected, lifted)
    return abs(new - want) <= max(0.05 * want, STEP[lifted] * 0.51)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", type=Path, default=DATA)
    ap.add_argument("--show", action="store_true", help="print every row")
    args = ap.parse_args()
    data = rows(args.data)
    sessions: dict[str, RepairSession] = {}
    right = {"proposal": 0, "after a plan": 0}
    by_kind: dict[str, list[int]] = {}
    for row in data:
        scenario, c, lifted = find_constraint(row.constraint)
        current = si(row.current, lifted)
        proposed = c.with_value(lifted, current)
        bound = FAMILY_BOUND.get(c.function.name)
        tree_leaf = ParsecTree.build(scenario.domain).leaf(c.key)
        question = Question(YES_NO, f"Should I {proposed.render(scenario.domain)}?", tree_leaf, proposed=proposed,
                            lifted_type=lifted, unit=SI_UNITS[lifted], bound=bound)
        try:
            answer = parse_answer(row.utterance, question)
            at_proposal = answer.value if answer.kind == "value" else None
            if at_proposal is not None and abs(at_proposal - current) < 1e-9:
                at_proposal = None  # "yes, 50 cm": the value asked, no change
        except AnswerError:
            at_proposal = None
        session = sessions.get(scenario.name)
        if session is None:
            session = sessions[scenario.name] = RepairSession(NoPlanner(), scenario)
        session.active[:] = [ActiveConstraint(proposed)]
        session.last_dropped = ()
        found = session.value_change_in_play(row.utterance)
        after_plan = found[1].value if found is not None else None
        ok = (judge(row.expected, current, at_proposal, lifted), judge(row.expected, current, after_plan, lifted))
        right["proposal"] += ok[0]
        right["after a plan"] += ok[1]
        kind = row.expected if row.expected in ("none", "smaller", "larger") else "value"
        by_kind.setdefault(kind, [0, 0, 0])
        by_kind[kind][0] += 1
        by_kind[kind][1] += ok[0]
        by_kind[kind][2] += ok[1]
        if args.show:
            def shown(v):
                return "none" if v is None else f"{v:g}"
            print(f"{'ok ' if ok[0] else 'XX '}{'ok ' if ok[1] else 'XX '} {row.utterance!r:55} now {row.current:>8}"
                  f"  expected {row.expected:>8}  proposal {shown(at_proposal):>6}  after {shown(after_plan):>6}")
    n = len(data)
    print(f"{n} rows from {args.data.relative_to(ROOT) if args.data.is_relative_to(ROOT) else args.data}")
    for where, k in right.items():
        print(f"  {where:13} {k}/{n} right ({100 * k / n:.0f}%)")
    print("  by expected kind (rows, right at the proposal, right after a plan):")
    for kind, (m, a, b) in sorted(by_kind.items()):
        print(f"    {kind:8} {m:3}  {a:3}  {b:3}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
