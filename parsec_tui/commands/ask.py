"""Find one constraint from an explanation: one constraint-discovery dialogue in a plain terminal, no planning.

Interactive on stdin/stdout (y/n answers, values for follow-ups), or answered by the
scenario's simulated user with ``--simulate``. Drives the core Dialogue, nothing else.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from parsec_tui.commands.common import description, fail, method_problem, note
from parsec_tui.core.answers import asks_why
from parsec_tui.core.dialogue import Dialogue
from parsec_tui.core.feedback import FeedbackScorer
from parsec_tui.core.methods import DEFAULT_METHOD
from parsec_tui.core.simulated_user import SimulatedUser
from parsec_tui.core.text import explanation_problem
from parsec_tui.core.tree import ParsecTree
from parsec_tui.core.turns import Question
from parsec_tui.errors import AnswerError
from parsec_tui.scenario import load_scenario
from parsec_tui.session.lexicon import UserLexicon


def add_parser(subparsers) -> None:
    from parsec_tui.core.methods import available_methods

    p = subparsers.add_parser("ask", help="find one constraint from an explanation (no planning)",
                              description=description(__doc__))
    p.add_argument("scenario", help="scenario file, or a name from scenarios/ (handoff, pouring, cleaning)")
    p.add_argument("explanation", help="what went wrong, in your own words")
    p.add_argument("--method", default=DEFAULT_METHOD, metavar="METHOD",
                   help=f"query method: {', '.join(available_methods())} (default {DEFAULT_METHOD})")
    p.add_argument("--simulate", action="store_true",
                   help="answer with the simulated user who wants the scenario's intended fix")
    p.add_argument("--seed", type=int, default=0, help="seed for the tie-breaking shuffle")
    p.add_argument("--json", action="store_true", help="print the result as JSON")


def _prompt(question: Question, out=None) -> str:
    hint = {"yes_no": " [y/n]", "choice": f" [1-{len(question.options)}]"}.get(question.kind, "")
    print(f"robot: {question.text}{hint}", file=out or sys.stdout, flush=True)
    line = sys.stdin.readline()
    if line == "":
        raise EOFError
    return line.strip()


def run(args: argparse.Namespace) -> int:
    explanation = args.explanation.strip()
    if not explanation:
        return fail("the explanation is empty; say in a few words what went wrong, e.g. \"you spilled the cup\"")
    too_long = explanation_problem(explanation)
    if too_long:
        return fail(too_long)
    problem = method_problem(args.method)
    if problem:
        return fail(problem)
    scenario = load_scenario(args.scenario)
    if args.simulate and not scenario.intended:
        return fail(f"{scenario.path} names no intended fix for the simulated user to want; "
                    "add an 'intended' list or answer the questions yourself (leave out --simulate)")
    tree = ParsecTree.build(scenario.domain)
    scorer = FeedbackScorer(scenario.domain)
    t0 = time.perf_counter()
    scorer.wn  # load WordNet first, so score_seconds is the scoring alone
    wordnet_seconds = time.perf_counter() - t0
    from parsec_tui.core.wordnet_store import take_notices as wordnet_notices

    for message in wordnet_notices():  # a damaged word store: said once (WordNet is read the slower way)
        note(message)
    t0 = time.perf_counter()
    scores = scorer.score(explanation)
    score_seconds = time.perf_counter() - t0
    if not args.json and not scores.values:
        print("robot: I did not recognise any of those words, so I will ask step by step.")
    user = SimulatedUser(scenario.domain, scenario.intended) if args.simulate else None
    # a person answers: remember the new words they confirm (a simulated user teaches nothing)
    lexicon = UserLexicon(scenario=scenario.name) if user is None else None
    dialogue = Dialogue(tree, scorer, explanation, args.method, seed=args.seed, scores=scores, lexicon=lexicon)
    # with --json, stdout carries only the JSON record: the conversation goes to stderr
    talk = sys.stderr if args.json else sys.stdout

    question = dialogue.question
    while question is not None:
        if user is not None:
            answer = user.respond(question)
            if not args.json:
                print(f"robot: {question.text}\nuser:  {answer}")
            question = dialogue.answer(answer)
            continue
        try:
            text = _prompt(question, talk)
        except EOFError:
            return fail("input ended before the dialogue finished")
        if asks_why(text):  # not an answer: the reason, and the question stays open
            print(f"robot: {dialogue.why()}", file=talk)
            continue
        try:
            question = dialogue.answer(text)
        except AnswerError as exc:
            print(f"robot: {exc}", file=talk)
            continue
        said = dialogue.state.turns[-1][1].note if dialogue.state.turns else ""
        if said:  # a value the robot chose ("not sure") or worked out ("a bit less")
            print(f"robot: {said}", file=talk)

    outcome = dialogue.outcome
    for message in [*(lexicon.notices if lexicon is not None else ()), *wordnet_notices()]:
        note(message)
    if args.json:
        record = outcome.to_json(scenario.domain)
        record["scenario"] = scenario.name
        record["explanation"] = explanation
        record["wordnet_load_seconds"] = round(wordnet_seconds, 3)
        record["score_seconds"] = round(score_seconds, 4)
        if user is not None:
            record["intended"] = [c.key for c in scenario.intended]
            record["correct"] = bool(outcome.constraint and outcome.constraint.key in record["intended"])
        print(json.dumps(record, indent=2))
    elif outcome.found:
        print(f"robot: I will {outcome.constraint.render(scenario.domain)}. "
              f"({outcome.yes_no_questions} yes/no questions, {outcome.followups} follow-ups"
              f"{f', {outcome.choice_questions} choice' if outcome.choice_questions else ''})")
    else:
        print("robot: I could not find a constraint that matches; try explaining it differently.")
    return 0 if outcome.found else 1


__all__ = ["add_parser", "run"]
