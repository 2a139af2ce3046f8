"""``parsec-tui words``: domain words the way people say them, proposed from WordNet.

    parsec-tui words propose DOMAIN.yaml [--write] [--hide-rejected] [--element NAME ...]
    parsec-tui words senses DOMAIN.yaml
    parsec-tui words list [--scenario S]
    parsec-tui words forget (WORD | --all) [--scenario S]

``propose`` prints a unified diff of the domain file with WordNet's words for every
element written into its ``exact`` list, one per line with where it came from; words
the rules reject are there too, commented out. Review it, then apply it (``--write``, or
``patch -p1``) and delete what you reject. ``senses`` lists the synsets each element's
``similar`` list stands for, with WordNet's definitions, so a wrong sense (``tilt.n.01``
is a joust) is seen before it is expanded. The rules are in ``core/domain_words.py``;
the guide for scenario authors is docs/DOMAIN_WORDS.md.

``list`` shows the words you taught in dialogues (per domain, and per scenario for a
word that names a thing of one scene); ``forget`` removes one, or all of them.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from parsec_tui.yamlio import FileError, read_text_file


def add_parser(sub) -> None:
    p = sub.add_parser("words", help="propose a domain's words from WordNet, for review",
                       description=__doc__.split("\n\n")[0])
    actions = p.add_subparsers(dest="words_command", metavar="ACTION", required=True)
    propose = actions.add_parser("propose", help="print the proposed words as a reviewable diff")
    propose.add_argument("domain", help="a domain file (or a scenario file, for its domain)")
    propose.add_argument("--write", action="store_true",
                         help="write the proposals into the file instead of printing the diff")
    propose.add_argument("--hide-rejected", action="store_true",
                         help="leave out the words the rules reject (shown commented out by default)")
    propose.add_argument("--element", action="append", default=[], metavar="NAME",
                         help="only this element (a type or value name; repeatable)")
    senses = actions.add_parser("senses", help="list the WordNet senses behind each element's 'similar'")
    senses.add_argument("domain", help="a domain file (or a scenario file, for its domain)")
    listing = actions.add_parser("list", help="list the words you taught in dialogues")
    listing.add_argument("--scenario", metavar="S", help="only the domain of this scenario (and its words)")
    forget = actions.add_parser("forget", help="forget a word you taught (or --all)")
    forget.add_argument("word", nargs="?", help="the word to forget")
    forget.add_argument("--all", action="store_true", help="forget every word you taught")
    forget.add_argument("--scenario", metavar="S", help="only in this scenario's domain (and its words)")


def _domain_file(path: Path):
    """(file holding the domain, its text, the Domain, the elements the file itself defines
    or None for all). A scenario with a domain path leads to that file; an inline domain is
    edited in the scenario file itself. A domain that extends another (``extends:
    kitchen.yaml`` plus ``add_values``) is read merged, and its own elements are the values it
    adds, found at ``add_values.TYPE.VALUE``: the base's words are the base file's."""
    from dataclasses import replace

    from parsec_tui.core.domain import domain_from_doc, extended_doc
    from parsec_tui.yamlio import parse_yaml

    text = read_text_file(path, "a domain file")
    doc = parse_yaml(text, path)
    data = doc.data
    if isinstance(data, dict) and "types" not in data and "domain" in data:
        if isinstance(data["domain"], str):
            target = path.parent / data["domain"]
            if not target.is_file():
                raise doc.error("domain", f"no domain file at '{data['domain']}' (looked for {target})")
            return _domain_file(target)
        return path, text, domain_from_doc(doc, "domain"), None
    if isinstance(data, dict) and "extends" in data:
        domain = domain_from_doc(extended_doc(doc, path))
        added = {v: f"add_values.{t}.{v}.similar" for t, vals in (data.get("add_values") or {}).items()
                 for v in (vals or {})}
        return path, text, replace(domain, similar_fields={**domain.similar_fields, **added}), set(added)
    return path, text, domain_from_doc(doc), None


def _taught_domains(scenario: str | None):
    """(scenario name or None, Domain) for the scenario given, else every shipped scenario's domain once."""
    from parsec_tui.resources import scenarios_dir
    from parsec_tui.scenario import load_scenario

    if scenario:
        found = load_scenario(scenario)
        return [(found.name, found.domain)]
    out, seen = [], set()
    for path in sorted(scenarios_dir().glob("*.yaml")):
        try:
            found = load_scenario(path)
        except FileError:
            continue
        if found.domain.name not in seen:
            seen.add(found.domain.name)
            out.append((None, found.domain))
    return out


def _taught(args: argparse.Namespace) -> int:
    from parsec_tui.commands.common import fail, note
    from parsec_tui.session.lexicon import UserLexicon

    if args.words_command == "forget" and bool(args.word) == bool(args.all):
        return fail("give a word to forget, or --all")
    lexicon = UserLexicon()
    total = 0
    for scenario, domain in _taught_domains(args.scenario):
        if args.words_command == "list":
            rows = lexicon.entries(domain)
            if args.scenario:
                rows = [r for r in rows if r[0] in ("domain", f"scenario {scenario}")]
            for scope, word, element, count in rows:
                label = domain.values[element].label if element in domain.values else element
                print(f"{domain.name:16} {scope:24} {word:16} -> {label} (taught {count:g}x)")
            total += len(rows)
        else:
            total += lexicon.forget(domain, None if args.all else args.word.lower())
    for message in lexicon.notices:
        note(message)
    if args.words_command == "list":
        if not total:
            print(f"no taught words (they are kept in {lexicon.directory})")
    else:
        print(f"forgot {total} entr{'y' if total == 1 else 'ies'}" + ("" if total or args.all else
              f": '{args.word}' was not a taught word"))
    return 0


def run(args: argparse.Namespace) -> int:
    if args.words_command in ("list", "forget"):
        return _taught(args)
    from parsec_tui.core.domain_words import DomainWordProposer, proposal_diff, proposed_text

    path, text, domain, own = _domain_file(Path(args.domain))
    proposer = DomainWordProposer(domain)
    elements = [el for el in domain.elements() if own is None or el.name in own]
    if args.words_command == "senses":
        for el in elements:
            print(f"{el.name}:")
            for name, meaning in proposer.senses(el):
                print(f"  {name:28} {meaning}")
        return 0
    unknown = [e for e in args.element if e not in {el.name for el in elements}]
    if unknown:
        raise FileError(path, f"no element named {', '.join(unknown)} "
                              f"(elements: {', '.join(el.name for el in elements)})")
    groups = [g for g in proposer.propose(text) if own is None or g.element in own]
    if args.element:
        groups = [g for g in groups if g.element in args.element]
    accepted = sum(len(g.accepted) for g in groups)
    rejected = sum(len(g.proposals) for g in groups) - accepted
    if args.write:
        try:
            path.write_text(proposed_text(text, groups, rejected=not args.hide_rejected), encoding="utf-8")
        except OSError as exc:
            raise FileError(path, f"cannot be written ({exc.strerror})") from None
        print(f"wrote {accepted} proposed words ({rejected} rejected, commented out) into {path}; "
              "review them with your version control's diff", file=sys.stderr)
        return 0
    sys.stdout.write(proposal_diff(text, groups, str(path), rejected=not args.hide_rejected))
    sys.stdout.flush()
    print(f"{accepted} words proposed, {rejected} rejected (commented out) for "
          f"{len(groups)} elements", file=sys.stderr)
    return 0
