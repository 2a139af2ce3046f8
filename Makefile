# The two set-up commands: `make run` (the TUI on the default scenario) and `make test`.
# Both install whatever is missing first (scripts/bootstrap.sh).
VENV := .venv
STAMP := $(VENV)/.bootstrapped

.PHONY: run test bench setup eval
# Every shipped scenario (the paper's three first).
SCENARIOS := scenarios/handoff.yaml scenarios/pouring.yaml scenarios/cleaning.yaml \
	scenarios/bottle_to_sam.yaml scenarios/soup_low.yaml scenarios/under_shelf.yaml \
	scenarios/tea_and_face.yaml scenarios/over_laptop.yaml scenarios/child_nearby.yaml \
	scenarios/bowl_past_sam.yaml

$(STAMP): pyproject.toml scripts/bootstrap.sh
	bash scripts/bootstrap.sh
	touch $(STAMP)

setup: $(STAMP)

# (compileall: the package's bytecode, kept fresh; see scripts/bootstrap.sh)
run: $(STAMP)
	@$(VENV)/bin/python -m compileall -q parsec_tui > /dev/null
	$(VENV)/bin/parsec-tui

test: $(STAMP)
	TEXTUAL_ANIMATIONS=none $(VENV)/bin/python -m pytest -q -n auto

# Benchmarks (numbers, not pass/fail): start-up to the first question, cost by domain size,
# planning re-plan + verification, speech, eval speed.
bench: $(STAMP)
	@$(VENV)/bin/python -m compileall -q parsec_tui > /dev/null
	$(VENV)/bin/python -m bench.startup
	$(VENV)/bin/python -m bench.tui_latency
	$(VENV)/bin/python -m bench.domain_scaling
	$(VENV)/bin/python -m bench.planning_bench
	$(VENV)/bin/python -m bench.speech_bench
	$(VENV)/bin/python -m bench.speech_engines
	$(VENV)/bin/python -m bench.feasibility_bench
	$(VENV)/bin/parsec-tui eval scenarios/handoff.yaml scenarios/pouring.yaml scenarios/cleaning.yaml --methods nlp,tree,tree-nlp --grounding none --trials 100

eval: $(STAMP)
	$(VENV)/bin/parsec-tui eval $(SCENARIOS) --trials 100 --report out/eval
