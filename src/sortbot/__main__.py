"""``python -m sortbot``: the same as the ``sortbot`` command."""

import sys

from sortbot.cli.main import main

sys.exit(main())
