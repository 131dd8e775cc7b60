"""``python -m jerkplan``: the same as the ``jerkplan`` command."""

import sys

from jerkplan.cli import main

sys.exit(main())
