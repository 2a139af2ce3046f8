# The two set-up commands: `make run` (the TUI on the default scenario) and `make test`.
# Both install whatever is missing first (scripts/bootstrap.sh).
VENV := .venv
STAMP := $(VENV)/.bootstrapped

.PHONY: run test bench setup eval

$(STAMP): pyproject.toml scripts/bootstrap.sh
	bash scripts/bootstrap.sh
	touch $(STAMP)

setup: $(STAMP)

run: $(STAMP)
	$(VENV)/bin/parsec-tui

test: $(STAMP)
	TEXTUAL_ANIMATIONS=none $(VENV)/bin/python -m pytest -q

bench: $(STAMP)
	$(VENV)/bin/python -m parsec_tui.bench

eval: $(STAMP)
	$(VENV)/bin/parsec-tui eval scenarios/handoff.yaml scenarios/pouring.yaml scenarios/cleaning.yaml --trials 100 --report out/eval
