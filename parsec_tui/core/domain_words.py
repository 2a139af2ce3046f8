"""Domain words the way people say them: an expansion of a domain's exact words E from
WordNet, for a person to review (``parsec-tui words propose DOMAIN.yaml``).

PARSEC's feedback scoring (Sec. III-C) gives 1 to a word in an element's E and a
WordNet similarity to its N. Similarity only reaches words in the same part of speech
and hierarchy, so a concept a person names with a verb, an adjective or a set phrase
("tilt", "slanted", "upside down" for an angle; "near", "keep away" for a distance)
gets nothing unless its author listed it. This module proposes those words from the
senses the author already chose (the synsets in N), along WordNet's own relations:

* synonym      the other lemmas of a seed synset (multi-word lemmas become phrases);
* derivation   derivationally related forms of a seed's lemmas (tilt.n -> tilt.v, near -> nearness);
* verb group   verbs WordNet groups with a seed verb;
* similar to   adjectives similar to a seed adjective (vertical -> upright, plumb);
* attribute    the adjectives of a seed noun's scale and the scale of a seed adjective
               (speed -> fast, slow; far -> distance);
* antonym      the other end of a seed's scale: accepted for a quantity (lifted type:
               "near" names the distance as much as "far" does), rejected for a thing;
* adverb       adverbs derived from a seed adjective (slow -> slowly; WordNet's pertainyms).

Only one step is taken from each seed. Each proposal says where it came from and is
accepted or rejected by a rule a reviewer can read: a word is rejected when the sense
that reached it is not one of its usual senses (WordNet's sense order and SemCor
counts), when it already names another element exactly (it would tie there), or when
it is a stop word (it would only ever match inside a phrase). Rejected words are shown
too, commented out, so accepting one is a one-line edit.
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass, field
from functools import lru_cache

import yaml

from parsec_tui.core.domain import Domain, ParamType, ParamValue
from parsec_tui.core.text import STOP_WORDS, words

RELATIONS = ("synonym", "derivation", "verb group", "similar to", "attribute", "antonym", "adverb")

# A reached sense must be among a word's USUAL_SENSES most frequent senses of its part of
# speech (the scorer's own max_senses) and, when SemCor has counts for the word, carry at
# least MIN_SHARE of them: "list" reaches the angle through tilt.n.04, but a list is
# almost always something else.
USUAL_SENSES = 3
MIN_SHARE = 0.1


@dataclass(frozen=True)
class Proposal:
    """One word or phrase proposed for an element's E."""

    element: str  # element name (a type or a value)
    word: str  # as it would be written in the domain file ("tip over")
    relation: str  # one of RELATIONS
    via: str  # the synset the word is a lemma of
    seed: str  # the element's N synset it was reached from
    accepted: bool
    reason: str = ""  # why it was rejected (empty when accepted)

    @property
    def comment(self) -> str:
        if self.relation == "synonym":
            how = f"synonym in {self.via}"
        elif self.relation == "similar to":
            how = f"similar to {self.seed} ({self.via})"
        else:
            how = f"{self.relation} of {self.seed} ({self.via})"
        return how if self.accepted else f"rejected: {self.reason}; {how}"


@dataclass
class ElementProposals:
    element: str
    field: str  # dotted path of the element in the file (types.angle, types.objects.values.cup)
    seeds: list[tuple[str, str]]  # (synset, definition) the words were reached from
    proposals: list[Proposal] = field(default_factory=list)

    @property
    def accepted(self) -> list[Proposal]:
        return [p for p in self.proposals if p.accepted]


def _word(lemma_name: str) -> str:
    return lemma_name.replace("_", " ").lower()


def _key(word: str) -> tuple[str, ...]:
    return tuple(words(word))


class DomainWordProposer:
    """Proposes E words for every element of a domain from its N synsets."""

    def __init__(self, domain: Domain, wordnet=None, *, usual_senses: int = USUAL_SENSES,
                 min_share: float = MIN_SHARE):
        self.domain = domain
        self._wn = wordnet
        self.usual_senses = usual_senses
        self.min_share = min_share

    @property
    def wn(self):
        if self._wn is None:
            from parsec_tui.core.wordnet_data import load_wordnet

            self._wn = load_wordnet()
        return self._wn

    # ------------------------------------------------------------ WordNet
    def seeds(self, element: ParamType | ParamValue) -> list:
        """The element's N as synsets (a plain lemma stands for its first sense)."""
        out = []
        for name in element.similar:
            if re.search(r"\.[nvasr]\.\d\d$", name):
                try:
                    out.append(self.wn.synset(name))
                except Exception:  # NLTK raises WordNetError or ValueError
                    raise self.domain.similar_error(
                        element.name, f"'{name}' is not a WordNet 3.0 synset") from None
            else:
                senses = self.wn.synsets(name)
                if senses:
                    out.append(senses[0])
        return list(dict.fromkeys(out))

    def senses(self, element: ParamType | ParamValue) -> list[tuple[str, str]]:
        """(name, what it means) for each of the element's N, as an author checks them: a sense
        by its synset's name, lemmas and gloss ("pedestal.n.01" is WordNet's base.n.08, "base,
        pedestal, stand: a support or foundation"); a plain word by its first sense; a word
        WordNet lacks said so, not left out (``check`` refuses it; ``words senses`` used to skip it)."""
        out = []
        for name in element.similar:
            if re.search(r"\.[nvasr]\.\d\d$", name):
                try:
                    synsets = [self.wn.synset(name)]
                except Exception:  # NLTK raises WordNetError or ValueError
                    out.append((name, "not a WordNet 3.0 synset: check the sense number"))
                    continue
            else:
                synsets = self.wn.synsets(name)[:1]
                if not synsets:
                    out.append((name, "not a word WordNet knows: check the spelling, or move it to 'exact'"))
                    continue
            for synset in synsets:
                shown = synset.name() if synset.name() == name else f"{name} = {synset.name()}"
                out.append((shown, f"{', '.join(l.name() for l in synset.lemmas())}: {synset.definition()}"))
        return out

    @lru_cache(maxsize=None)  # noqa: B019 - one proposer per command run
    def _adverbs_of(self) -> dict:
        """adjective lemma (synset, name) -> adverb lemmas whose pertainym it is."""
        out: dict = {}
        for synset in self.wn.all_synsets("r"):
            for lemma in synset.lemmas():
                for p in lemma.pertainyms():
                    out.setdefault((p.synset(), p.name()), []).append(lemma)
        return out

    def reached(self, seed, lifted: bool) -> list[tuple[str, object, str]]:
        """(relation, synset, lemma name) one WordNet step from ``seed``. A thing (a
        discrete value or type) is named by the synonyms of its senses only: the words
        derived from "cup" or "person" name something else ("cupful", "personify")."""
        out = [("synonym", seed, lemma.name()) for lemma in seed.lemmas()]
        if not lifted:
            return out
        for lemma in seed.lemmas():
            for rel in lemma.derivationally_related_forms():
                out.append(("derivation", rel.synset(), rel.name()))
            for ant in lemma.antonyms():
                out.append(("antonym", ant.synset(), ant.name()))
            for adv in self._adverbs_of().get((seed, lemma.name()), []):
                out.append(("adverb", adv.synset(), adv.name()))
        for group in seed.verb_groups():
            out += [("verb group", group, lemma.name()) for lemma in group.lemmas()]
        for similar in seed.similar_tos():
            out += [("similar to", similar, lemma.name()) for lemma in similar.lemmas()]
        for attr in seed.attributes():
            out += [("attribute", attr, lemma.name()) for lemma in attr.lemmas()]
        return out

    def _pos_senses(self, name: str, pos: str) -> list:
        if pos in ("a", "s"):  # satellites are adjectives too
            return list(dict.fromkeys(self.wn.synsets(name, "a") + self.wn.synsets(name, "s")))
        return self.wn.synsets(name, pos)

    def sense_family(self, name: str, synset) -> set:
        """``synset`` and the senses of the same word derivationally tied to it: the
        noun "lean" (tilt.n.04) and the verb "lean" (lean.v.01) are one meaning."""
        family = {synset}
        for lemma in synset.lemmas():
            if lemma.name().lower() == name.lower():
                family.update(rel.synset() for rel in lemma.derivationally_related_forms()
                              if rel.name().lower() == name.lower())
        return family

    def usual_sense(self, word: str, synset) -> str:
        """Why ``synset`` is not one of ``word``'s usual senses, or "" when it is."""
        name = word.replace(" ", "_")
        family = self.sense_family(name, synset)
        ranks = []
        for s in family:
            senses = self._pos_senses(name, s.pos())
            if s in senses:
                ranks.append((senses.index(s), len(senses), s.pos()))
        if not ranks:
            return "not a sense WordNet lists for it"
        rank, count, pos = min(ranks)
        if rank >= self.usual_senses:
            return f"sense {rank + 1} of {count} of the {_POS_NAME[pos]}"
        # uses of the word in any form: "walking" is mostly the verb "walk"
        forms = {name.lower()}
        for p in ("n", "v", "a", "r"):
            forms.update(f.lower() for f in self.wn._morphy(name, p))
        counts: dict = {}
        for form in forms:
            for s in self.wn.synsets(form):
                for lemma in s.lemmas():
                    if lemma.name().lower() in forms:
                        counts[s] = counts.get(s, 0) + lemma.count()
        total = sum(counts.values())
        ours = sum(counts.get(s, 0) for s in family)
        if total and ours / total < self.min_share:
            return f"{ours} of its {total} uses in SemCor"
        return ""

    # ------------------------------------------------------------ proposals
    def propose(self, text: str | None = None) -> list[ElementProposals]:
        """Proposals for every element. With the file's ``text``, words commented out in
        an element's ``exact`` list count as reviewed and are not proposed again."""
        domain = self.domain
        reviewed = reviewed_words(text, domain) if text is not None else {}
        exact_words: dict[tuple[str, ...], set[str]] = {}
        for el in domain.elements():
            for w in el.exact:
                exact_words.setdefault(_key(w), set()).add(el.name)
        out = []
        for el in domain.elements():
            lifted = isinstance(el, ParamType) and el.lifted
            seeds = self.seeds(el)
            group = ElementProposals(el.name, domain.similar_fields.get(el.name, "").rpartition(".")[0],
                                     [(s.name(), s.definition()) for s in seeds])
            seen: set[tuple[str, ...]] = {_key(w) for w in el.exact} | reviewed.get(el.name, set())
            # every way WordNet reaches a word; it is accepted when one of them passes
            paths: dict[tuple[str, ...], list[Proposal]] = {}
            for seed in seeds:
                reached = self.reached(seed, lifted)
                reached.sort(key=lambda r: (RELATIONS.index(r[0]), r[1].name(), r[2]))
                for relation, synset, lemma_name in reached:
                    word = _word(lemma_name)
                    key = _key(word)
                    if not key or key in seen or self._covered(key, el):
                        continue
                    reason = self._rejection(word, key, synset, relation, el, lifted, exact_words)
                    paths.setdefault(key, []).append(Proposal(el.name, word, relation, synset.name(),
                                                              seed.name(), not reason, reason))
            for options in paths.values():
                group.proposals.append(next((p for p in options if p.accepted), options[0]))
            if group.proposals:
                out.append(group)
        return out

    def _covered(self, key: tuple[str, ...], element) -> bool:
        """The word already matches one of the element's E words through its lemmas."""
        if len(key) != 1:
            return False
        forms = {key[0]}
        for pos in ("n", "v", "a", "r"):
            forms.update(self.wn._morphy(key[0], pos))
        return any(_key(w) == (f,) for w in element.exact for f in forms)

    def _rejection(self, word, key, synset, relation, element, lifted, exact_words) -> str:
        if relation == "antonym" and not lifted:
            return "an antonym names a different thing"
        if lifted and synset.lexname() in _NOT_A_QUANTITY:
            return f"names {_NOT_A_QUANTITY[synset.lexname()]}, not the quantity"
        if len(key) == 1 and key[0] in STOP_WORDS:
            return "a stop word (would only match inside a phrase)"
        if len(key) == 1 and len(key[0]) < 3:
            return "too short to be a word people type for it"
        others = exact_words.get(key, set()) - {element.name}
        if others:
            return f"already names {', '.join(sorted(others))}"
        return self.usual_sense(word, synset)


# Derived nouns of a quantity's words that name who or what, not how much ("spiller",
# "tipper" the dump truck).
_NOT_A_QUANTITY = {"noun.person": "a person", "noun.artifact": "a thing", "noun.animal": "an animal",
                   "noun.plant": "a plant", "noun.food": "a food", "noun.body": "a body part",
                   "noun.substance": "a substance", "noun.group": "a group"}

_POS_NAME = {"n": "noun", "v": "verb", "a": "adjective", "s": "adjective", "r": "adverb"}


# ---------------------------------------------------------------- the YAML diff


def _yaml_item(word: str) -> str:
    """The word as a flow-sequence item (quoted when YAML would misread it)."""
    dumped = yaml.safe_dump([word], default_flow_style=True, width=1000).strip()
    return dumped[1:-1]


def proposed_text(text: str, groups: list[ElementProposals], *, rejected: bool = True) -> str:
    """The domain file's text with every proposal written into its element's ``exact`` list:
    accepted words as items, rejected ones as comments, each with its provenance."""
    root = yaml.compose(text)
    lines = text.splitlines(keepends=True)
    edits: list[tuple[int, int, str]] = []  # (line index, column, text to insert there)
    for group in groups:
        shown = [p for p in group.proposals if p.accepted or rejected]
        if not shown:
            continue
        element_node, key_node = _find(root, group.field)
        if element_node is None:
            continue
        exact = _child(element_node, "exact")
        indent = " " * (key_node.start_mark.column + 2)
        body = [f"{indent}  # proposed by `parsec-tui words propose` from WordNet; delete what you reject\n"]
        for p in shown:
            item = f"{_yaml_item(p.word)},"
            body.append(f"{indent}  {'' if p.accepted else '# '}{item:<22} # {p.comment}\n")
        if exact is None and element_node.flow_style:  # {label: the bowl}: add it inside
            end = element_node.end_mark
            line = lines[end.line]
            close = line.rindex("}", 0, end.column)
            new = line[:close].rstrip() + ",\n" + f"{indent}exact: [\n" + "".join(body) \
                + f"{indent}]" + line[close:]
            edits.append((end.line, -1, new))
        elif exact is None:  # no exact list yet: add one under the element's key
            at = key_node.end_mark.line + 1
            edits.append((at, 0, f"{indent}exact: [\n" + "".join(body) + f"{indent}]\n"))
        elif exact.flow_style:
            end = exact.end_mark  # just after the closing bracket
            line = lines[end.line]
            close = line.rindex("]", 0, end.column)
            before = line[:close].rstrip()
            sep = "" if before.endswith("[") or before.endswith(",") else ","
            new = before + sep + "\n" + "".join(body) + f"{indent}]" + line[close + 1:]
            edits.append((end.line, -1, new))
        else:  # a block list: append items after its last line
            at = exact.end_mark.line if exact.end_mark.column == 0 else exact.end_mark.line + 1
            block = [f"{indent}  {'' if p.accepted else '# '}- {_yaml_item(p.word):<20} # {p.comment}\n"
                     for p in shown]
            edits.append((at, 0, "".join(block)))
    for index, column, new in sorted(edits, key=lambda e: -e[0]):
        if column == -1:
            lines[index] = new
        else:
            lines.insert(index, new)
    return "".join(lines)


_COMMENTED_ITEM = re.compile(r"#\s*-?\s*(['\"]?)([^,#'\"]+)\1\s*,?\s*(#|$)")


def reviewed_words(text: str, domain: Domain) -> dict[str, set[tuple[str, ...]]]:
    """element -> words commented out inside its ``exact`` list (a reviewer's rejections)."""
    root = yaml.compose(text)
    lines = text.splitlines()
    out: dict[str, set[tuple[str, ...]]] = {}
    for el in domain.elements():
        where = domain.similar_fields.get(el.name, "").rpartition(".")[0]
        node, _ = _find(root, where) if where else (None, None)
        exact = _child(node, "exact") if node is not None else None
        if exact is None:
            continue
        for line in lines[exact.start_mark.line: exact.end_mark.line + 1]:
            comment = line[line.index("#"):] if "#" in line else ""
            m = _COMMENTED_ITEM.match(comment)
            if m and m.group(2).strip() and not m.group(2).strip().startswith(("proposed", "from ")):
                out.setdefault(el.name, set()).add(_key(m.group(2)))
    return out


def _child(mapping, key: str):
    for k, v in mapping.value:
        if k.value == key:
            return v
    return None


def _find(root, dotted: str):
    """(mapping node, key node) of the element at ``types.angle`` or ``types.objects.values.cup``."""
    node, key_node = root, None
    for part in dotted.split("."):
        if not isinstance(node, yaml.MappingNode):
            return None, None
        for k, v in node.value:
            if k.value == part:
                node, key_node = v, k
                break
        else:
            return None, None
    return (node, key_node) if isinstance(node, yaml.MappingNode) else (None, None)


def proposal_diff(text: str, groups: list[ElementProposals], path: str = "domain.yaml", *,
                  rejected: bool = True) -> str:
    """A unified diff from the domain file to the file with the proposals written in."""
    new = proposed_text(text, groups, rejected=rejected)
    return "".join(difflib.unified_diff(text.splitlines(keepends=True), new.splitlines(keepends=True),
                                        f"a/{path}", f"b/{path} (proposed)"))
