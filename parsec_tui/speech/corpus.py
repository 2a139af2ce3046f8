"""Explanation-style sentences generated from a domain, to train the recognition LM.

The sentences are the ways a person tells a robot what went wrong ("you tipped the cup",
"keep the arm away from my hands", "stay at least thirty centimetres from Alex"). They are
generated from templates over the domain's objects, people, robot parts and constraint words,
never from the benchmark's test sentences (bench/speech_bench.py keeps those apart).
"""

from __future__ import annotations

import random
from collections.abc import Iterator
from pathlib import Path

from parsec_tui.resources import scenarios_dir

from .vocabulary import DomainWords

# Spoken quantities by lifted type: what people say for a value.
DISTANCES = ["ten centimetres", "twenty centimetres", "thirty centimetres", "forty centimetres",
             "fifty centimetres", "fifteen centimetres", "twenty five centimetres", "half a metre",
             "a metre", "one metre", "a foot", "two feet", "six inches", "ten inches", "five centimetres",
             "thirty centimeters", "twenty centimeters", "one meter", "half a meter", "forty five centimetres"]
ANGLES = ["five degrees", "ten degrees", "fifteen degrees", "twenty degrees", "thirty degrees",
          "forty five degrees", "two degrees", "three degrees", "twelve degrees", "ninety degrees"]
SPEEDS = ["ten centimetres per second", "five centimetres a second", "half a metre per second",
          "twenty centimetres per second", "a metre per second", "thirty centimeters per second"]

# Templates: {o} object phrase, {o2} second object, {h} person phrase, {r} robot phrase,
# {d} distance, {a} angle, {s} speed, {up} an uprightness word, {near} a closeness word.
TEMPLATES = {
    "upright": [
        "keep {o} upright", "keep {o} {up}", "{o} should stay upright", "don't tilt {o}",
        "you tilted {o}", "you tipped {o}", "you spilled the {liquid}", "the {liquid} spilled",
        "don't spill the {liquid}", "hold {o} straight", "keep {o} level", "do not tip {o} over",
        "{o} tilted too much", "{o} should not tilt more than {a}", "keep {o} within {a} of upright",
        "you spilled the {liquid} out of {o}", "keep {r} pointing straight down",
        "{r} should stay vertical", "carry {o} without tipping it", "the {liquid} spilt everywhere",
    ],
    "above": [
        "keep {o} above {o2}", "{o} should be over {o2} while you pour", "pour into {o2}",
        "hold {o} over {o2}", "you missed {o2}", "{o} was not above {o2}", "pour the {liquid} into {o2}",
        "keep {r} above {o2}", "move {o} on top of {o2}", "the {liquid} went outside {o2}",
    ],
    "below": [
        "keep {o} below {o2}", "{o} should stay under {o2}", "keep {r} lower", "keep {o} low",
        "don't lift {o} above {o2}", "hold {o} underneath {o2}", "{r} should stay beneath {o2}",
    ],
    "min_distance": [
        "stay away from {h}", "keep {r} away from {h}", "you came too close to {h}",
        "don't get so close to {h}", "keep {o} away from {h}", "keep {o} away from {o2}",
        "you nearly hit {h}", "you hit {o2}", "don't bump into {o2}", "you knocked {o2}",
        "keep at least {d} from {h}", "stay at least {d} away from {h}", "keep {r} {d} from {h}",
        "{r} got too close to {h}", "give {h} more space", "keep your distance from {h}",
        "don't come near {h}", "keep {o} far from {o2}", "move {o} further from {h}",
        "keep {o} at least {d} from {o2}", "you almost knocked over {o2}", "the arm hit {o2}",
        "stay clear of {h}", "keep more clearance from {h}", "back away from {h}",
        "you were too close to {h}", "{r} came within {d} of {h}", "don't touch {h}",
    ],
    "max_distance": [
        "keep {o} close to {o2}", "stay near {o2}", "keep {o} next to {o2}", "keep {o} within {d} of {o2}",
        "{o} should stay beside {o2}", "hold {o} closer to {o2}", "don't move {o} far from {o2}",
    ],
    "max_speed": [
        "move more slowly", "slow down", "slow down near {h}", "you moved too fast", "move {o} slowly",
        "move {o} more slowly", "{r} moved too quickly", "go slower", "be more careful with {o}",
        "move gently", "don't rush", "move slower near {h}", "you were too fast with {o}",
        "move {o} no faster than {s}", "keep the speed under {s}", "carry {o} slowly",
        "{r} should move more slowly", "that was too quick", "slow down when you carry {o}",
    ],
}
# More ways people phrase the same complaints: the subject first, modal verbs, progressive
# and past tenses ("you are tilting", "it tipped"), "make sure", "do not let".
TEMPLATES["upright"] += [
    "{o} must stay upright", "{o} has to stay level", "make sure {o} stays upright", "you are tilting {o}",
    "you are tipping {o}", "{o} is tilting", "{o} tipped over", "{o} is leaning", "stop tilting {o}",
    "do not let {o} tip over", "the {liquid} is spilling", "you are spilling the {liquid}",
    "{o} must not tilt", "hold {o} upright when you hand it to me", "keep {o} straight up",
    "{o} should not lean", "you tilted {o} too far", "keep {o} from tipping", "{o} was tilted",
    "{r} must stay vertical", "keep {r} straight", "you poured the {liquid} out of {o}",
]
TEMPLATES["above"] += [
    "{o} must be above {o2}", "{o} has to be over {o2}", "make sure {o} is over {o2}",
    "pour the {liquid} over {o2}", "you are pouring next to {o2}", "you poured onto {o2}",
    "hold {o} above {o2} when you pour", "{o} should be on top of {o2}", "keep {o} over {o2} while pouring",
]
TEMPLATES["below"] += [
    "{o} must stay below {o2}", "{o} has to be under {o2}", "keep {o} lower than {o2}",
]
TEMPLATES["min_distance"] += [
    "{r} must stay away from {h}", "do not come so close to {h}", "you are too close to {h}",
    "you came too near {h}", "stop hitting {o2}", "you are hitting {o2}", "do not hit {o2}",
    "{r} hit {o2}", "{r} bumped {o2}", "{r} knocked {o2} over", "you knocked over {o2}",
    "you bumped into {h}", "keep {o} away from {o2}", "{r} nearly hit {h}", "{r} almost touched {h}",
    "stay at least {d} from {h}", "do not get closer than {d} to {h}", "keep your distance from {h}", "keep {r} clear of {o2}",
    "{r} got too close to {h}", "you were within {d} of {h}", "move {r} further away from {h}",
]
TEMPLATES["max_distance"] += [
    "{o} must stay close to {o2}", "keep {o} near {o2}", "{o} has to be next to {o2}",
]
TEMPLATES["max_speed"] += [
    "you are moving too fast", "you moved {o} too fast", "{r} is too fast", "slow down when you carry {o}",
    "move {r} slowly near {h}", "do not rush with {o}", "you were way too quick", "go slower near {h}",
    "{r} must move slowly", "you moved much too quickly", "move {o} more carefully", "slow {r} down",
    "be gentle with {o}", "do not move so fast near {h}", "you are rushing",
]
OPENERS = ["", "", "", "please ", "you should ", "next time ", "i want you to ", "you need to ",
           "no ", "careful ", "it would be better to ", "can you ", "try to ", "always "]
CLOSERS = ["", "", "", " please", " next time", " when you move", " while you pour", " this time",
           " during the handoff", " when you hand it over"]
LIQUIDS = ["water", "coffee", "tea", "drink", "liquid"]


def _phrase(names: list[str], rng: random.Random, possessive_ok: bool = False) -> str:
    word = rng.choice(names)
    if word in ("me", "i", "my", "myself", "you", "yourself", "itself", "him", "her", "he", "she"):
        return "me" if word in ("i", "my", "myself") else word
    if possessive_ok and rng.random() < 0.4:
        return f"my {word}"
    return f"the {word}"


def generate_sentences(words: DomainWords, count: int = 3000, seed: int = 0) -> Iterator[str]:
    """``count`` generated explanation sentences (deterministic for a seed)."""
    rng = random.Random(seed)
    objects = [names for names in words.objects.values() if names]
    robots = [names for names in words.robots.values() if names] or [["robot", "arm"]]
    people: list[tuple[list[str], bool]] = []
    for vname, names in words.humans.items():
        body_part = "_" in vname  # alex_head, alex_hands: "my hands", "Alex's head"
        people.append((names, body_part))
    families = [f for f in TEMPLATES if f in words.functions] or list(TEMPLATES)
    ups = words.lifted.get("angle", ["upright"])
    nears = words.lifted.get("distance", ["close"])
    for _ in range(count):
        fam = rng.choice(families)
        template = rng.choice(TEMPLATES[fam])
        o, o2 = rng.sample(objects, 2) if len(objects) >= 2 else (objects[0], objects[0])
        if people:
            names, body = rng.choice(people)
            if body:
                owner = rng.choice(["my", "alex's", "his", "her", "the"])
                h = f"{owner} {rng.choice(names)}"
            else:
                h = _phrase(names, rng)
                h = {"the alex": "alex", "the sam": "sam", "the seated": "the seated person",
                     "the standing": "the standing person"}.get(h, h)
        else:
            h = "me"
        r = _phrase(rng.choice(robots), rng)
        if r == "the you":
            r = "you"
        sentence = template.format(
            o=_phrase(o, rng), o2=_phrase(o2, rng), h=h, r=r,
            d=rng.choice(DISTANCES), a=rng.choice(ANGLES), s=rng.choice(SPEEDS),
            up=rng.choice(ups), near=rng.choice(nears), liquid=rng.choice(LIQUIDS),
        )
        yield (rng.choice(OPENERS) + sentence + rng.choice(CLOSERS)).strip()


CORPUS_DIR = scenarios_dir() / "explanations"


def shipped_sentences(folder: Path | None = None) -> list[str]:
    """Explanations people wrote for the scenarios (scenarios/explanations/*.txt, "label|text" lines)."""
    folder = folder or CORPUS_DIR
    out: list[str] = []
    if not folder.is_dir():
        return out
    for path in sorted(folder.glob("*.txt")):
        for line in path.read_text(encoding="utf-8", errors="replace").splitlines():
            line = line.strip()
            if line and not line.startswith("#"):
                out.append(line.split("|", 1)[-1])
    return out


def answer_sentences() -> list[str]:
    """Short answers, so the free-text LM also copes when one is spoken outside grammar mode."""
    return ["yes", "yeah", "no", "nope", "not sure", "i don't know", "yes please", "no thanks",
            "yes that's right", "no that's wrong"] + DISTANCES + ANGLES + SPEEDS
