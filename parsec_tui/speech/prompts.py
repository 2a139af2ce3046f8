"""What a free English recogniser (Whisper) is told to expect: the scene and the question.

Whisper continues its prompt's text, so a prompt that names the scene's things makes those
spellings likelier ("gripper" rather than "reaper", "Alex" rather than "Alex's"). Everything
here comes from the *domain* (objects, people, robot parts, constraint words, units) and
from the *question being asked* (its own words, and the shapes its answers take); nothing
from any test sentence. The prompt is kept short: Whisper keeps only the last 223 prompt
tokens, and a long word list makes it copy words from the prompt into silence.
"""

from __future__ import annotations

from .grammar import NO, UNIT_RANGES, UNSURE, YES, lifted_of
from .vocabulary import DomainWords

# spoken examples per lifted type: one whole number and one fraction, as people say them
_VALUE_EXAMPLES = {
    "distance": ["thirty centimetres", "half a metre", "a foot"],
    "angle": ["twenty degrees", "forty five degrees"],
    "speed": ["ten centimetres per second", "half a metre per second"],
}


def _names(words: DomainWords, group: dict[str, list[str]], limit: int) -> list[str]:
    """The first (label) word of each value, then more of each value's words, up to ``limit``."""
    skip = {"me", "my", "myself", "you", "yourself", "itself", "robot's", "alex's", "s"}
    out: list[str] = []
    for rank in range(3):
        for names in group.values():
            if rank < len(names) and names[rank] not in skip and names[rank] not in out:
                out.append(names[rank])
    out = out[:limit]
    return [w.capitalize() if w in words.proper_names else w for w in out]


def domain_prompt(words: DomainWords) -> str:
    """A short, sentence-like prompt naming the scene: people, things, robot parts, constraints."""
    people = _names(words, words.humans, 6)
    things = _names(words, words.objects, 18)
    robot = _names(words, words.robots, 5)
    constraint = []
    for family_words in list(words.functions.values()) + list(words.lifted.values()):
        for w in family_words[:4]:
            if w not in constraint and w.isalpha():
                constraint.append(w)
    parts = [", ".join(people), ", ".join(things), "the robot " + ", ".join(w for w in robot if w != "robot"),
             ", ".join(constraint[:24]), "thirty centimetres, twenty degrees, ten centimetres per second"]
    return ". ".join(p[0].upper() + p[1:] for p in parts if p.strip()) + "."


def hotwords(words: DomainWords) -> str:
    """The scene's names and things, for faster-whisper's ``hotwords`` (a second, shorter prompt)."""
    return " ".join(_names(words, words.humans, 4) + _names(words, words.objects, 10) +
                    _names(words, words.robots, 3))


def question_prompt(words: DomainWords, mode: str, question: str | None = None) -> str:
    """The prompt while a question is pending: the question itself, then how answers to it sound."""
    lead = (question or "").strip()
    if mode == "yes_no":
        answers = [YES[0].capitalize(), NO[0].capitalize(), UNSURE[0].capitalize(), "Yeah", "Nope"]
    else:
        answers = [e.capitalize() for t in lifted_of(mode) for e in _VALUE_EXAMPLES.get(t, [])]
        answers += [UNSURE[0].capitalize()]
    body = ". ".join(answers) + "."
    return f"{lead} {body}".strip() if lead else body


def unit_words(mode: str) -> list[str]:
    """Unit words a value answer of ``mode`` may use (for checking a reading)."""
    return sorted({w for t in lifted_of(mode) for s, p, _ in UNIT_RANGES[t] for w in (s + " " + p).split()})
