"""``python -m flightmech_cli``."""

import sys

from .app import main

sys.exit(main())
