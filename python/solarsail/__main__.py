"""``python -m solarsail``: the ``solarsail`` command (:mod:`solarsail.cli`)."""

import sys

from .cli import main

sys.exit(main())
