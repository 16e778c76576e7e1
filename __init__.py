# SPDX-License-Identifier: GPL-3.0-or-later
"""Extension entry point: the repository root is the extension root (see README, "Layout")."""

from .seawater_addon import register, unregister  # noqa: F401
