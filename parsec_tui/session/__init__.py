"""One repair session (Algorithm 1) and what a session owns: the person's lexicon, the
script format, the session log. Drivers (``run``, scripts, eval, the TUI) use this
layer; it uses core, and planning only through the planner it is given."""
