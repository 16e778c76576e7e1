# SPDX-License-Identifier: GPL-3.0-or-later
"""``python -m seawater_addon``: the batch command line (see seawater_addon.cli)."""

import sys

from .cli import main

sys.exit(main())
