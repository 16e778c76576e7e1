# SPDX-License-Identifier: GPL-3.0-or-later
"""Rendering without the UI: the batch renderer, scene building from scene files, figures,
render set-up, the session (the add-on in a plain Python process)."""
