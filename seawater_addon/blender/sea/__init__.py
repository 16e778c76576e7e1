# SPDX-License-Identifier: GPL-3.0-or-later
"""The sea object and what is derived from it: waves and modifier, derive (the one
derivation path), bake, fast playback, migration, the sun's link, the caustics floor."""
