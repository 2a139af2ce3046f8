"""The turns of a dialogue: a Question the robot asks, the Answer it gets, and the
Outcome when the dialogue ends. Plain values: every driver (TUI, ``ask``, scripts,
the simulated user, eval) and every query method passes these around.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

from parsec_tui.core.domain import Constraint, Domain
from parsec_tui.core.tree import Node

YES_NO, VALUE, CHOICE = "yes_no", "value", "choice"
AnswerKind = Literal["yes", "no", "value", "unsure", "correction", "choice", "why"]  # "why": not an answer


@dataclass(frozen=True)
class Question:
    kind: str  # YES_NO | VALUE | CHOICE
    text: str
    node: Node
    proposed: Constraint | None = None  # the constraint a yes would add (leaf questions)
    lifted_type: str | None = None  # VALUE questions: which quantity
    unit: str | None = None  # VALUE questions: SI unit the value is given in
    suggested: float | None = None  # a value already read from the explanation, to confirm
    measured: float | None = None  # the proposal's quantity on the failed plan (SI), for "a bit more"
    bound: str | None = None  # "min" | "max": which way the proposal bounds its value
    # CHOICE questions ("what I noticed"): each option's words and the constraint it
    # points to (None: "something else", always last); answered by number or words
    options: tuple[tuple[str, Constraint | None], ...] = ()
    # YES_NO questions that propose the sentence's whole reading at once ("So: keep the cup
    # upright, and keep the arm 30 cm from Alex's head. Both right?"): each constraint's own
    # proposal, as it would be asked alone. A yes is a yes to every one; a plain no says
    # that one at least is wrong, not which (``verdicts``). ``node`` is the first part's,
    # ``proposed`` None (a yes adds ``proposes``)
    parts: tuple["Question", ...] = ()

    @property
    def proposes(self) -> tuple[Constraint, ...]:
        """The constraints a yes adds: every part's, or the one proposed."""
        if self.parts:
            return tuple(p.proposed for p in self.parts if p.proposed is not None)
        return (self.proposed,) if self.proposed is not None else ()

    @property
    def keeps_limit_already(self) -> bool:
        """Does the proposed limit hold on the failed run already ("within 50 cm" of a run
        that reached 45 cm: a constraint that changes nothing)?"""
        proposed, lifted = self.proposed, self.lifted_type
        if self.kind != YES_NO or proposed is None or lifted is None or self.measured is None \
                or self.bound not in ("min", "max"):
            return False
        value = proposed.value(lifted)
        if value is None:
            return False
        return self.measured >= value if self.bound == "min" else self.measured <= value

    def verdicts(self, answer: "Answer") -> tuple[str, ...]:
        """What ``answer`` to a whole reading says of each part: "yes", "no" or "" (not
        said). A yes, or a value for one part ("yes, but 40 cm"), is a yes to each; a no
        that says which ("no, not the second") says it of each; a plain no, of none."""
        n = len(self.parts)
        if answer.kind in ("yes", "value"):
            return ("yes",) * n
        if len(answer.verdicts) == n:
            return answer.verdicts
        return ("",) * n

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"kind": self.kind, "text": self.text, "node": self.node.id}
        if self.proposed is not None:
            out["proposed"] = self.proposed.key
        if self.lifted_type:
            out["lifted_type"] = self.lifted_type
            out["unit"] = self.unit
        if self.parts:
            out["parts"] = [p.to_json() for p in self.parts]
        if self.options:
            out["options"] = [{"text": text, "constraint": c.key if c is not None else None}
                              for text, c in self.options]
        return out


@dataclass(frozen=True)
class Answer:
    kind: AnswerKind
    value: float | None = None  # SI units (m, deg, m/s)
    text: str = ""
    note: str = ""  # how a value the person did not say was chosen, to tell them
    choice: int | None = None  # CHOICE questions: the option chosen (0-based)
    # a whole reading's answer (``Question.parts``): the value for each part, None where
    # none was said ("yes, but 40 cm"), and what a no says of each part ("no, not the
    # second": "yes", "no", or "" for not said)
    part_values: tuple[float | None, ...] = ()
    verdicts: tuple[str, ...] = ()
    # the value is the robot's own pick: the person left it to it ("no idea, you decide",
    # ``answers.unsure_value``), so a nearer value the planner can do is theirs too
    chosen: bool = False

    @classmethod
    def yes(cls, text: str = "yes") -> "Answer":
        return cls("yes", text=text)

    @classmethod
    def no(cls, text: str = "no") -> "Answer":
        return cls("no", text=text)

    @classmethod
    def unsure(cls, text: str = "not sure") -> "Answer":
        return cls("unsure", text=text)

    @classmethod
    def of_value(cls, value: float, text: str = "") -> "Answer":
        return cls("value", value=float(value), text=text or f"{value:g}")

    @classmethod
    def of_choice(cls, index: int, text: str = "") -> "Answer":
        return cls("choice", text=text or str(index + 1), choice=index)

    @classmethod
    def correction(cls, text: str) -> "Answer":
        return cls("correction", text=text)

    def __str__(self) -> str:
        return self.text or self.kind


@dataclass
class Outcome:
    """How a dialogue ended: the constraint(s) found, or nothing, and what it cost."""

    constraints: list[Constraint]
    yes_no_questions: int
    followups: int
    turns: list[tuple[Question, Answer]]
    method: str
    explanation: str
    choice_questions: int = 0  # "what I noticed" questions (one question, several options)

    @property
    def all_questions(self) -> int:
        """Every question the person answered: yes/no, value and choice questions."""
        return self.yes_no_questions + self.followups + self.choice_questions

    @property
    def found(self) -> bool:
        return bool(self.constraints)

    @property
    def constraint(self) -> Constraint | None:
        return self.constraints[0] if self.constraints else None

    def to_json(self, domain: Domain | None = None) -> dict[str, Any]:
        out: dict[str, Any] = {
            "constraint": self.constraint.key if self.constraint else None,
            "questions": [{"text": q.text, "kind": q.kind, "answer": a.text or a.kind} for q, a in self.turns],
            "yes_no_questions": self.yes_no_questions,
            "followups": self.followups,
            "choice_questions": self.choice_questions,
            "found": self.found,
            "method": self.method,
        }
        if self.constraints:
            out["constraints"] = [c.to_json() for c in self.constraints]
            if domain is not None:
                out["rendered"] = [c.render(domain) for c in self.constraints]
        return out
