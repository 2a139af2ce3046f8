"""``parsec-tui words``: domain words the way people say them, proposed from WordNet.

    parsec-tui words propose DOMAIN.yaml [--write] [--hide-rejected] [--element NAME ...]
    parsec-tui words senses DOMAIN.yaml

``propose`` prints a unified diff of the domain file with WordNet's words for every
element written into its ``exact`` list, one per line with where it came from; words
the rules reject are there too, commented out. Review it, then apply it (``--write``, or
``patch -p1``) and delete what you reject. ``senses`` lists the synsets each element's
``similar`` list stands for, with WordNet's definitions, so a wrong sense (``tilt.n.01``
is a joust) is seen before it is expanded. The rules are in ``core/domain_words.py``;
the guide for scenario authors is docs/DOMAIN_WORDS.md.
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


def _domain_file(path: Path):
    """(file holding the domain, its text, the Domain). A scenario with a domain path leads
    to that file; an inline domain is edited in the scenario file itself."""
    from parsec_tui.core.domain import domain_from_doc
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
        return path, text, domain_from_doc(doc, "domain")
    return path, text, domain_from_doc(doc)


def run(args: argparse.Namespace) -> int:
    from parsec_tui.core.domain_words import DomainWordProposer, proposal_diff, proposed_text

    path, text, domain = _domain_file(Path(args.domain))
    proposer = DomainWordProposer(domain)
    if args.words_command == "senses":
        for el in domain.elements():
            print(f"{el.name}:")
            for synset in proposer.seeds(el):
                print(f"  {synset.name():28} {', '.join(l.name() for l in synset.lemmas())}: {synset.definition()}")
        return 0
    unknown = [e for e in args.element if e not in {el.name for el in domain.elements()}]
    if unknown:
        raise FileError(path, f"no element named {', '.join(unknown)} "
                              f"(elements: {', '.join(el.name for el in domain.elements())})")
    groups = proposer.propose(text)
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
