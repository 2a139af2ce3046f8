"""The words speech recognition must get right, taken from a domain.

The domain (scenarios/domains/*.yaml) names objects, people, robot parts and constraint
words; questions and renders add phrasing. Numbers and units are added here, because
explanations and value answers say "thirty centimetres" or "a foot".
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from parsec_tui.resources import scenarios_dir

DEFAULT_DOMAIN = scenarios_dir() / "domains" / "kitchen.yaml"

ONES = ["zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten",
        "eleven", "twelve", "thirteen", "fourteen", "fifteen", "sixteen", "seventeen", "eighteen",
        "nineteen"]
TENS = ["twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety"]
NUMBER_WORDS = ONES + TENS + ["hundred", "half", "quarter", "point", "and", "a", "an"]

# unit words by lifted type; British spellings are kept (the dictionary maps them)
UNIT_WORDS = {
    "distance": ["centimetre", "centimetres", "centimeter", "centimeters", "metre", "metres",
                 "meter", "meters", "millimetre", "millimetres", "millimeter", "millimeters",
                 "inch", "inches", "foot", "feet", "cm", "mm"],
    "angle": ["degree", "degrees"],
    "speed": ["centimetres", "centimeters", "metres", "meters", "per", "second", "a", "inches"],
}

ANSWER_WORDS = ["yes", "yeah", "yep", "sure", "right", "correct", "no", "nope", "not", "sure",
                "don't", "know", "maybe"]

_WORD = re.compile(r"[a-z]+(?:'[a-z]+)?")


def words_of(text: str) -> list[str]:
    """Lower-case words of ``text`` (apostrophes kept: "don't", "alex's")."""
    return _WORD.findall(text.lower().replace("_", " "))


@dataclass
class DomainWords:
    """Words of one domain, grouped the way the sentence generator and LM classes need them."""

    name: str
    # value name -> spoken words that can name it (label words first, then 'exact' words)
    objects: dict[str, list[str]] = field(default_factory=dict)
    humans: dict[str, list[str]] = field(default_factory=dict)
    robots: dict[str, list[str]] = field(default_factory=dict)
    # lifted type -> words that evoke it ("tilt", "close", "slowly")
    lifted: dict[str, list[str]] = field(default_factory=dict)
    # function family -> words that describe it ("above", "over")
    functions: dict[str, list[str]] = field(default_factory=dict)
    # every word of labels, questions and renders
    phrasing: set[str] = field(default_factory=set)
    extra: set[str] = field(default_factory=set)  # from Domain.vocabulary() when the core has it
    # labels written with a capital ("Alex", "Sam"): names, spelt so in a recogniser's prompt
    proper_names: set[str] = field(default_factory=set)

    def content_words(self) -> set[str]:
        """The words that carry the meaning of an explanation (for recall and snapping)."""
        out: set[str] = set()
        for group in (self.objects, self.humans, self.robots, self.lifted, self.functions):
            for words in group.values():
                out.update(words)
        return out

    def all_words(self) -> set[str]:
        out = self.content_words() | self.phrasing | self.extra
        out.update(NUMBER_WORDS)
        for units in UNIT_WORDS.values():
            out.update(units)
        out.update(ANSWER_WORDS)
        return out


def _spoken(words: list[Any]) -> list[str]:
    out: list[str] = []
    for w in words:
        for part in words_of(str(w)):
            if part not in out:
                out.append(part)
    return out


def domain_words_from_data(data: dict[str, Any]) -> DomainWords:
    """Read the YAML data of a domain file (schema at the top of kitchen.yaml)."""
    dw = DomainWords(name=str(data.get("name", "domain")))
    types = data.get("types") or {}
    for tname, t in types.items():
        t = t or {}
        dw.phrasing.update(_spoken([t.get("noun", ""), t.get("phrase", "")]))
        if t.get("kind") == "lifted":
            dw.lifted[tname] = _spoken(t.get("exact") or [])
            continue
        group = {"objects": dw.objects, "humans": dw.humans, "robots": dw.robots}.get(tname)
        for vname, v in (t.get("values") or {}).items():
            v = v or {}
            label = [w for w in words_of(str(v.get("label", ""))) if w not in ("the", "s")]
            raw_label = str(v.get("label", "")).strip()
            if raw_label[:1].isupper() and label:
                dw.proper_names.add(label[0].split("'")[0])
            names = _spoken(label[:1] + [vname.split("_")[0]] + list(v.get("exact") or []))
            dw.phrasing.update(words_of(str(v.get("label", ""))))
            if group is not None:
                group[vname] = names
            else:
                dw.extra.update(names)
    for f in data.get("functions") or []:
        fam = str(f.get("name", ""))
        dw.functions.setdefault(fam, [])
        for w in _spoken(f.get("exact") or []):
            if w not in dw.functions[fam]:
                dw.functions[fam].append(w)
        for key in ("question", "followup", "render"):
            dw.phrasing.update(words_of(re.sub(r"\{\w+\}", " ", str(f.get(key, "")))))
    return dw


def load_domain_words(domain: Any = None) -> DomainWords:
    """Domain words from a core ``Domain``, a scenario, a domain YAML path, or the kitchen default.

    The core's ``Domain`` keeps its source YAML; when it offers ``vocabulary()`` those words are
    added too, so the LM never lacks a word the core scores on.
    """
    from parsec_tui.yamlio import load_yaml

    if domain is None:
        return domain_words_from_data(load_yaml(DEFAULT_DOMAIN).data)
    if isinstance(domain, (str, Path)):
        return domain_words_from_data(load_yaml(domain).data)
    inner = getattr(domain, "domain", None)  # a Scenario
    if inner is not None and not isinstance(domain, dict):
        domain = inner
    if isinstance(domain, dict):
        return domain_words_from_data(domain)
    data = None
    for attr in ("doc", "source", "path"):
        obj = getattr(domain, attr, None)
        if obj is None:
            continue
        if hasattr(obj, "data"):
            data = obj.data
        elif isinstance(obj, (str, Path)) and Path(obj).is_file():
            data = load_yaml(obj).data
        if isinstance(data, dict) and isinstance(data.get("domain"), dict):
            data = data["domain"]  # a scenario with an inline domain
        if data is not None:
            break
    dw = domain_words_from_data(data) if isinstance(data, dict) else _from_domain_object(domain)
    vocab = getattr(domain, "vocabulary", None)
    if callable(vocab):
        for w in vocab():
            dw.extra.update(words_of(str(w)))
    return dw


def _from_domain_object(domain: Any) -> DomainWords:
    """Fallback for a core Domain without its YAML: use its types and values."""
    dw = DomainWords(name=str(getattr(domain, "name", "domain")))
    for tname, t in (getattr(domain, "types", {}) or {}).items():
        kind = getattr(t, "kind", "discrete")
        exact = list(getattr(t, "exact", []) or [])
        if kind == "lifted":
            dw.lifted[tname] = _spoken(exact)
        group = {"objects": dw.objects, "humans": dw.humans, "robots": dw.robots}.get(tname)
        for vname, v in (getattr(t, "values", {}) or {}).items():
            names = _spoken([vname.split("_")[0]] + list(getattr(v, "exact", []) or []))
            if group is not None:
                group[vname] = names
            else:
                dw.extra.update(names)
    return dw
