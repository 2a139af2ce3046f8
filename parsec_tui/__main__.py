"""``python -m parsec_tui``: the same program as the ``parsec-tui`` command."""

import sys

from parsec_tui.cli import main

if __name__ == "__main__":  # the planner process is spawned: it imports this module again
    sys.exit(main())
