"""``parsec-tui eval`` with a simulated person who does not know the numbers:
``python -m bench.unknown_values EVAL-ARGUMENTS...`` (the arguments of ``parsec-tui eval``).

Every value question ("How fast may the varnish tin move, at most?") is answered "no idea,
you decide", so the robot picks the value (``core.answers.unsure_value``) and the person goes
on while the skill fails its intent (the default yardstick), as they would. Everything else
is eval's simulated person. A person who says the value never reaches the robot's pick, so
this is how a change to that pick is measured. Not a test: numbers only, e.g.
``python -m bench.unknown_values /work/dev8/varnish_bench.yaml --sets /work/dev8/explanations
--methods eig-multi --trials 3 --seed 0 --jobs 1 --json FILE --force --quiet``.
"""

from __future__ import annotations

import sys

from parsec_tui.core import simulated_user
from parsec_tui.core.turns import VALUE, Answer

ANSWER = "no idea, you decide"


def install() -> None:
    """Patch the simulated person of this process (eval's --jobs 1 runs in it; workers forked
    after this inherit it)."""
    respond = simulated_user.SimulatedUser.respond
    if getattr(respond, "unknown_values", False):
        return

    def knows_no_number(self, question):
        if question.kind == VALUE:
            return Answer("unsure", text=ANSWER)
        return respond(self, question)

    knows_no_number.unknown_values = True
    simulated_user.SimulatedUser.respond = knows_no_number


def main(argv: list[str] | None = None) -> int:
    from parsec_tui.cli import main as cli

    install()
    return cli(["eval", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":
    sys.exit(main())
