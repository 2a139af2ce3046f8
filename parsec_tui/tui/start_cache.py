"""The trained skill's plan and the first dialogue's evidence, kept on disk per scenario, so
the TUI's first question never waits for its planner process to start.

The planner process makes both before it is asked (``planner_process.Prefetch``: ~1.5 CPU
seconds from launch, most of it importing pydrake and building the problem) and writes
them here; the next start reads them in the TUI's own process, without Drake, and answers
the session's first calls (``RepairSession.start``, then ``with_feasibility`` of its
baseline) at once. The calls and their arguments are the session's, unchanged, and the
answers are what the planner gave for the same data, so the questions are ``run``'s.
The planner process still makes the plan and keeps it under the same number
(``PREFETCHED_PLAN``), so what the table does not answer is asked of it as before.

Only settled evidence is kept: the trained plan that did not run out of time, and either
no feasibility check or a complete one (a check being made changes what ``feasible``
says). The key is built from data and declared versions, never from source code: the
feasibility cache's key (the scenario, domain and model files, the planner's, violation
model's, package's and drake's versions), ``START_VERSION`` (bump it when what the
evidence table holds changes), whether previews are live, and the complete check's own
digest. A file that cannot be read is a notice for the person (said once), and is made
again; one of another key is simply made again.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import logging
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from parsec_tui.core.disk_cache import Notices, cache_dir, write_json

from .planners import PlanRecord
from .ports import MetricLimit

if TYPE_CHECKING:
    from parsec_tui.scenario import Scenario

log = logging.getLogger(__name__)

START_VERSION = 5  # 3: plans say failed_checks; 4: a first metric an intent check restates is left out; 5: at_ends in the table, no pour metric an intent does not judge. Bump when what the prefetched evidence table holds changes (planner_process.table)

Answered = tuple[str, str, tuple[tuple[str, float], ...], object]  # (method, constraint key, its values, answer)
_NOTICES = Notices(log)  # a damaged start file, said once
notice, take_notices = _NOTICES.notice, _NOTICES.take


@dataclass(frozen=True)
class StartEvidence:
    """What a first start of the scenario's session asks the planner for, answered."""

    plan: PlanRecord  # the trained skill's plan (no trajectory: the planner process holds it)
    limits: tuple[MetricLimit, ...]  # the intent's checks (the plan pane's limits)
    has_check: bool  # the evidence carries the feasibility check
    answers: tuple[Answered, ...]  # the settled answers to what a first dialogue asks of every candidate


def key(scenario: Scenario, live: bool, checks: bool = False) -> str | None:
    """The key of the scenario's start evidence now; None when it would not be settled
    (a partial feasibility check in the cache: one is being made, or was interrupted; or
    none at all with ``checks``: the TUI starts one then)."""
    return _key_and_check(scenario, live, checks)[0]


def _key_and_check(scenario: Scenario, live: bool, checks: bool) -> tuple[str | None, bool]:
    """(``key``, is a complete feasibility check cached), read together (the same files)."""
    from parsec_tui.planning import feasibility_cache  # no Drake (planning loads lazily)

    data = feasibility_cache.cache_key(scenario)  # the files and versions (read once: ~0.1 s)
    state = feasibility_cache.check_state(scenario, data)
    complete = state not in (None, "none")
    if state is None or (checks and state == "none"):
        return None, complete
    h = hashlib.sha256(f"start v{START_VERSION} live {bool(live)} check {state} ".encode())
    h.update(data.encode())
    return h.hexdigest()[:20], complete


def path(scenario: Scenario) -> Path:
    return cache_dir("start") / f"{scenario.name}.json"


def _payload(evidence: StartEvidence) -> dict[str, object]:
    plan = dataclasses.asdict(dataclasses.replace(evidence.plan, trajectory=None))
    return {"plan": plan, "limits": [dataclasses.asdict(limit) for limit in evidence.limits],
            "has_check": evidence.has_check, "answers": [list(a) for a in evidence.answers]}


def _evidence_of(payload: object) -> StartEvidence:
    """The payload read back; TypeError/ValueError/KeyError when it has the wrong shape."""
    if not isinstance(payload, dict):
        raise ValueError("not a mapping")
    fields = dict(payload["plan"])
    fields["metric_views"] = {k: tuple(v) for k, v in fields.get("metric_views", {}).items()}
    fields["trajectory"] = None
    plan = PlanRecord(**fields)
    if not isinstance(plan.metrics, dict) or not isinstance(plan.success, bool):
        raise ValueError("the plan has the wrong fields")
    limits = tuple(MetricLimit(**limit) for limit in payload["limits"])
    answers = []
    for method, constraint_key, lifted, value in payload["answers"]:
        if not (isinstance(method, str) and isinstance(constraint_key, str)):
            raise ValueError("an answer has the wrong fields")
        answers.append((method, constraint_key, tuple((str(t), float(v)) for t, v in lifted), value))
    has_check = payload["has_check"]
    if not isinstance(has_check, bool):
        raise ValueError("has_check is not true or false")
    return StartEvidence(plan, limits, has_check, tuple(answers))


def load(scenario: Scenario, live: bool = True, checks: bool = False) -> StartEvidence | None:
    """The scenario's start evidence for the data as it is now, or None (none kept, another
    key, not settled, or a file that cannot be read: said once, and made again).
    ``checks``: a feasibility check is started when none is cached (the evidence would change)."""
    return lookup(scenario, live, checks)[0]


def lookup(scenario: Scenario, live: bool = True, checks: bool = False) -> tuple[StartEvidence | None, bool]:
    """(``load``, is a complete feasibility check cached): what the start needs to know
    at once, from one reading of the files (a check to be made starts then)."""
    wanted, complete = _key_and_check(scenario, live, checks)
    return (_load(scenario, wanted) if wanted is not None else None), complete


def _load(scenario: Scenario, wanted: str) -> StartEvidence | None:
    where = path(scenario)
    try:
        record = json.loads(where.read_text(encoding="utf-8"))
    except FileNotFoundError:
        return None
    except (OSError, ValueError, UnicodeDecodeError, RecursionError) as exc:
        notice(f"The saved start of this scenario ({where}) cannot be read ({type(exc).__name__}); I plan it "
               "again.", once_per=f"unreadable {where}")
        return None
    if not isinstance(record, dict) or record.get("key") != wanted:
        return None  # made for other data or versions: made again, nothing to say
    body = json.dumps(record.get("payload"), sort_keys=True, ensure_ascii=True)
    try:
        if record.get("digest") != hashlib.sha256(body.encode()).hexdigest():
            raise ValueError("its content does not match its digest")
        return _evidence_of(record["payload"])
    except (TypeError, ValueError, KeyError, AttributeError) as exc:
        notice(f"The saved start of this scenario ({where}) is damaged ({exc}); I plan it again.",
               once_per=f"damaged {where}")
        return None


def store(scenario: Scenario, wanted: str, evidence: StartEvidence) -> bool:
    """Keep ``evidence`` under ``wanted`` (the key read before it was made) unless the same
    is kept already; False when it cannot be written (the next start waits for the planner)."""
    where = path(scenario)
    payload = _payload(evidence)
    try:
        record = json.loads(where.read_text(encoding="utf-8"))
        if record.get("key") == wanted and record.get("payload") == json.loads(json.dumps(payload)):
            return True
    except (OSError, ValueError, AttributeError):
        pass
    return write_json(where, wanted, payload)
