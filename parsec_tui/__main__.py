"""``python -m parsec_tui``: the same program as the ``parsec-tui`` command."""

import sys

from parsec_tui.cli import main

sys.exit(main())
