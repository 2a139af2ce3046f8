"""A simulated user who wants one (or several) known constraints and answers truthfully.

A type node is relevant when the intended constraint has a parameter of that type; a
combination when it is a subset of the intended constraint's parameters; a leaf when it
is the intended constraint. ``same_fix``: leaves that are one repair with an intended
constraint in this scene (``core.grounding.same_fix``: "move the bottle more slowly" when
the fix is the arm's speed and the hand holds the bottle); the user wants them as the
intended one, as a person would, who asked "Should I move the bottle more slowly?" while the
robot carries it in its hand says yes. Follow-ups get the intended lifted value. With ``noise`` > 0
each yes/no answer is flipped with that probability, and with ``unsure`` > 0 the user
says "not sure" with that probability (for robustness studies).
"""

from __future__ import annotations

import random
from collections.abc import Sequence

from parsec_tui.core.domain import Constraint, Domain
from parsec_tui.core.grounding import gives
from parsec_tui.core.units import format_quantity
from parsec_tui.core.turns import CHOICE, VALUE, Answer, Question
from parsec_tui.core.tree import Node, covers


# "Still too ...": a quantity of this dimension (its SI unit) that breaks a minimum / a maximum.
STILL_WRONG = {
    ("m", "min"): "Still too close.", ("m", "max"): "Still too far.",
    ("m/s", "min"): "Still too slow.", ("m/s", "max"): "Still too fast.",
    ("deg", "max"): "It still tilts too much.", ("deg", "min"): "It still does not tilt enough.",
    ("", "min"): "Still not enough.", ("", "max"): "Still too much.",
}


class SimulatedUser:
    def __init__(self, domain: Domain, intended: Constraint | Sequence[Constraint], *,
                 noise: float = 0.0, unsure: float = 0.0, seed: int | None = None,
                 same_fix: dict[str, Sequence[Constraint]] | None = None):
        self.domain = domain
        self.intended = [intended] if isinstance(intended, Constraint) else list(intended)
        if not self.intended:
            raise ValueError("a simulated user needs at least one intended constraint")
        self._in_force: list[Constraint] = []  # what a re-plan fixed (``still_missing``)
        self.same_fix = dict(same_fix or {})  # intended key -> the leaves that are one fix with it
        self.noise = noise
        self.unsure = unsure
        self.rng = random.Random(seed)

    def fulfils(self, found: Constraint, wanted: Constraint) -> bool:
        """Does ``found`` give the person the intended constraint ``wanted``? The one
        predicate that decides "found" (the eval's yardstick and the simulated person's
        wish to go on): the same leaf, or one the scene makes one fix with it; its value may
        be the one the sentence said. A constraint that gives it through a whole
        (``core.grounding.gives``: the arm at least 30 cm from Alex keeps it from Alex's
        head) gives the person what they want, so it fulfils it too."""
        return any(gives(self.domain, found, leaf) for leaf in self.leaves(wanted))

    def leaves(self, wanted: Constraint) -> list[Constraint]:
        """The leaves that give the person ``wanted``: itself, then those one fix with it."""
        return [wanted] + list(self.same_fix.get(wanted.key, ()))

    def missing(self, found: Sequence[Constraint]) -> list[Constraint]:
        """The intended constraints none of ``found`` fulfils (empty: all found)."""
        return [c for c in self.intended if not any(self.fulfils(f, c) for f in found)]

    def still_missing(self, in_force: Sequence[Constraint]) -> list[Constraint]:
        """The skill was re-planned with ``in_force`` and the person explains again: from now
        on they answer about what is still missing (what they see still going wrong), not
        about what is fixed. Returns it (empty: nothing more is wanted)."""
        self._in_force = list(in_force)
        return self.missing(in_force)

    def still_wrong(self, measured) -> str | None:
        """What the person says in a later round when every constraint they want is in force
        and the skill still fails its intent: the fault they still see, in the words a person
        uses for a quantity that is still off ("Still too close.", "Still too fast."). It is
        said of the first intended constraint whose value the plan in force does not keep
        (``measured(constraint)``: the plan's worst value of its quantity, SI, or None): a
        person who wanted 30 cm and sees 26 cm says "still too close", and a person whose
        wish the plan keeps says nothing of it. The words are the quantity's dimension (its
        type's SI unit: m, m/s, deg) and the side the value is off on, no more: they do not
        say how much, which thing, or the value, since a person who watched says no more
        than that. None: no intended value is broken (the fault is something the person
        cannot put as "still too ..."; they say their first sentence again)."""
        from parsec_tui.core.grounding import FAMILY_BOUND

        for c in self.intended:
            lifted = c.lifted_types(self.domain)
            bound = FAMILY_BOUND.get(c.function.name)
            if len(lifted) != 1 or bound is None or c.value(lifted[0]) is None:
                continue
            try:
                value = measured(c)
            except Exception:  # noqa: BLE001 - a planner fault: nothing seen of this one
                value = None
            wanted = c.value(lifted[0])
            if value is None or (value >= wanted if bound == "min" else value <= wanted):
                continue
            unit = self.domain.types[lifted[0]].unit or ""
            return STILL_WRONG.get((unit, bound), STILL_WRONG[("", bound)])
        return None

    @property
    def wanted(self) -> list[Constraint]:
        """What the person asks for now: what is not yet in force (all of it at first)."""
        return self.missing(self._in_force) or list(self.intended)

    def wants(self, node: Node) -> bool:
        """The truthful answer: is ``node`` part of some constraint the person still wants?"""
        return any(self._part_of(node, leaf) for c in self.wanted for leaf in self.leaves(c))

    def _part_of(self, node: Node, c: Constraint) -> bool:
        # a leaf that gives the wanted one through a whole is a yes: asked "Should the robot
        # arm stay away from Alex?", a person who wants it away from Alex's head says yes
        if node.constraint is not None:
            return gives(self.domain, node.constraint, c)
        return covers(node, c)

    def _value(self, question: Question, value: float) -> Answer:
        """A value said the way a person says it ("30 cm", not "0.3")."""
        unit = question.unit or self.domain.types[question.lifted_type].unit or ""
        return Answer.of_value(value, format_quantity(unit, value))

    def _choose(self, question: Question) -> Answer:
        """What I noticed: the option that is an intended constraint, else "something
        else"; a noisy user picks another option with probability ``noise``."""
        leaves = [leaf for c in self.wanted for leaf in self.leaves(c)]
        truth = next((i for i, (_, c) in enumerate(question.options)
                      if c is not None and any(gives(self.domain, c, leaf) for leaf in leaves)), None)
        if truth is None:
            truth = next((i for i, (_, c) in enumerate(question.options) if c is None), 0)
        if self.unsure and self.rng.random() < self.unsure:
            return Answer.unsure()
        if self.noise and len(question.options) > 1 and self.rng.random() < self.noise:
            truth = self.rng.choice([i for i in range(len(question.options)) if i != truth])
        return Answer.of_choice(truth, question.options[truth][0])

    def _kept_already(self, question: Question) -> float | None:
        """The value the person gives instead of a yes: asked to add the constraint they
        want with a limit the failed run already keeps ("If I keep the bowl within 50 cm of
        the table: ... the gap reaches 45 cm; this already holds"), a person who watched
        knows it would change nothing and says the limit they want ("no, 15 cm"), as the
        protocol's "no, 40 cm" allows. None: answer yes or no as usual."""
        if not question.keeps_limit_already:
            return None
        proposed, lifted = question.proposed, question.lifted_type
        value = proposed.value(lifted)
        for c in self.wanted:
            if self.fulfils(proposed, c) and c.value(lifted) is not None and c.value(lifted) != value:
                return c.value(lifted)
        return None

    def respond(self, question: Question) -> Answer:
        if question.kind == VALUE:
            for c in self.intended:
                if question.proposed is not None and self.fulfils(question.proposed, c):
                    value = c.value(question.lifted_type)
                    if value is None:
                        raise ValueError(f"the intended {c.key} has no {question.lifted_type} value")
                    return self._value(question, value)
            if self.noise or self.unsure:
                # A noisy user can confirm a wrong leaf; asked its value, they give one
                # of the same kind rather than the run stopping.
                same_kind = [c.value(question.lifted_type) for c in self.intended
                             if c.value(question.lifted_type) is not None]
                return self._value(question, question.suggested or (same_kind[0] if same_kind else 1.0))
            raise ValueError(f"asked a value for {question.proposed}, which is not intended")
        if question.kind == CHOICE:
            return self._choose(question)
        if self.unsure and self.rng.random() < self.unsure:
            return Answer.unsure()
        if question.parts:
            # the whole reading ("So: keep the cup upright, and ... Both right?"): yes only when
            # the person would say yes to every part alone (each a constraint they want, with
            # no value they would correct); otherwise a plain no, which does not say which
            # (a yardstick addition of session 9: no earlier question proposed two at once)
            truth = all(self._kept_already(part) is None and self.wants(part.node) for part in question.parts)
            if self.noise and self.rng.random() < self.noise:
                truth = not truth
            return Answer.yes() if truth else Answer.no()
        kept = self._kept_already(question)
        if kept is not None and not (self.noise and self.rng.random() < self.noise):
            return self._value(question, kept)
        truth = self.wants(question.node)
        if self.noise and self.rng.random() < self.noise:
            truth = not truth
        return Answer.yes() if truth else Answer.no()
