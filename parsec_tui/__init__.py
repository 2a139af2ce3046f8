"""parsec-tui: repair a robot skill by saying what went wrong."""

import logging as _logging

# A library logs nowhere until the program says where (parsec_tui.logs.setup); without a
# handler Python would print warnings to stderr, under the TUI.
_logging.getLogger("parsec_tui").addHandler(_logging.NullHandler())
