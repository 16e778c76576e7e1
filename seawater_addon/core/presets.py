# SPDX-License-Identifier: GPL-3.0-or-later
"""Built-in sea presets: physically sensible sets of sea and shading values.

Each sea-state preset says what it is in ``state``: its significant height Hs (m), peak period
Tp (s) and WMO sea state (code 3700), measured by tests/blender/test_sea_states_mesh.py on the
evaluated surface; docs/sea-states.md tabulates them (``make sea-states``):

    preset             wind      Beaufort  Hs (m)  Tp (s)  WMO sea state
    calm               1 m/s     1         0.08    12.0    1 calm (rippled); a 0.08 m swell
    tropical_shallows  4 m/s     3         0.17    1.7     2 smooth; 3 m deep (TMA)
    sunset             4 m/s     3         0.49    3.1     2 smooth
    moderate           7 m/s     4         1.5     5.4     4 moderate
    storm              19 m/s    8         8.6     14.6    7 high

Their band, roughness and foam threshold are automatic (core.spectra, core.sea_state).
Absorption per RGB channel comes from :func:`water_absorption`:
pure water (Pope & Fry 1997) plus dissolved organic matter (Bricaud, Morel & Prieur 1981);
only the storm's is a hand-set guess for stirred-up water.
The water presets (clear_ocean, coastal, tropical_shallows) differ in that organic matter.
A scene file names one with a top-level ``preset = "storm"``; its own keys then override.
"""

from __future__ import annotations

import math

from .params import SEA_SPECS, ParameterError, SeaParams, defaults

RGB_NM = (650.0, 550.0, 450.0)  # the wavelength each channel stands for
# Pure water absorption, 1/m, Pope & Fry (1997), Appl. Opt. 36(33), at RGB_NM.
PURE_WATER = (0.340, 0.0565, 0.00922)
CDOM_SLOPE = 0.014  # 1/nm: a_g(l) = a_g(440) exp(-S (l - 440)), Bricaud et al. (1981)
# a_g(440) in 1/m, typical of each water (open ocean ~0.01, reef lagoons ~0.03, coasts ~0.3).
CDOM_440 = {"clear_ocean": 0.01, "tropical_shallows": 0.03, "coastal": 0.3}


def water_absorption(cdom_440: float):
    """Absorption coefficients (R, G, B) per metre of water with ``cdom_440`` 1/m of dissolved
    organic matter at 440 nm."""
    return tuple(
        round(a_w + cdom_440 * math.exp(-CDOM_SLOPE * (nm - 440.0)), 4)
        for a_w, nm in zip(PURE_WATER, RGB_NM, strict=True)
    )


OCEAN = water_absorption(CDOM_440["clear_ocean"])

PRESETS = {
    "calm": {
        "description": "Calm: light air (Beaufort 1, 1 m/s) ripples on a long, low swell",
        "state": {"hs": 0.08, "tp": 12.0, "wmo": 1},
        "sea": {
            "spectrum": "PIERSON_MOSKOWITZ",
            "wind_speed": 1.0,
            "fetch": 20_000.0,
            "choppiness": 0.0,
            "waves": 12,
            "swell_height": 0.08,
            "swell_period": 12.0,
            "swell_waves": 6,
        },
        "shading": {"roughness": 0.0, "water_color": (0.01, 0.04, 0.06), "absorption": OCEAN},
    },
    "moderate": {
        "description": "Moderate breeze (Beaufort 4, 7 m/s), fetch-limited JONSWAP sea",
        "state": {"hs": 1.5, "tp": 5.4, "wmo": 4},
        "sea": {
            "spectrum": "JONSWAP",
            "wind_speed": 7.0,
            "fetch": 100_000.0,
            "choppiness": 0.7,
            "waves": 24,
        },
        "shading": {"roughness": 0.0, "water_color": (0.01, 0.05, 0.07), "absorption": OCEAN},
    },
    "storm": {
        "description": "Gale (Beaufort 8, 19 m/s): fully developed sea, steep crests and foam",
        "state": {"hs": 8.6, "tp": 14.6, "wmo": 7},
        "sea": {
            "spectrum": "PIERSON_MOSKOWITZ",
            "wind_speed": 19.0,
            "fetch": 500_000.0,
            "choppiness": 1.8,
            "waves": 48,
            "foam_fade": 2.0,
            "foam_history": 4,
        },
        "shading": {"roughness": 0.0, "water_color": (0.015, 0.04, 0.045), "absorption": (0.5, 0.1, 0.06)},
    },
    "sunset": {
        "description": "A gentle breeze (Beaufort 3, 4 m/s) under a low sun: long glitter path, warm light",
        "state": {"hs": 0.49, "tp": 3.1, "wmo": 2},
        "sea": {
            "spectrum": "JONSWAP",
            "wind_speed": 4.0,
            "fetch": 50_000.0,
            "choppiness": 0.4,
            "waves": 24,
        },
        "shading": {"roughness": 0.0, "water_color": (0.008, 0.025, 0.04), "absorption": OCEAN},
    },
    "clear_ocean": {
        "description": "Water only: clear open-ocean water (blue, red gone within a few metres)",
        "sea": {},
        "shading": {"water_color": (0.005, 0.03, 0.07), "absorption": OCEAN},
    },
    "coastal": {
        "description": "Water only: coastal water rich in dissolved organic matter (green, murky)",
        "sea": {},
        "shading": {"water_color": (0.02, 0.05, 0.03), "absorption": water_absorption(CDOM_440["coastal"])},
    },
    "tropical_shallows": {
        "description": "Clear water 3 m over sand: gentle breeze (Beaufort 3, 4 m/s), short fetch, TMA spectrum",
        "state": {"hs": 0.17, "tp": 1.7, "wmo": 2},
        "sea": {
            "spectrum": "JONSWAP",
            "wind_speed": 4.0,
            "fetch": 5_000.0,
            "depth": 3.0,
            "choppiness": 0.3,
            "waves": 24,
        },
        "shading": {
            "roughness": 0.0,
            "floor_depth": 0.0,  # automatic: the floor at the sea's 3 m
            "water_color": (0.02, 0.09, 0.09),
            "absorption": water_absorption(CDOM_440["tropical_shallows"]),
        },
    },
}


def preset(name: str, where: str = "") -> dict:
    if name not in PRESETS:
        raise ParameterError(f"{where}preset: expected one of {', '.join(repr(p) for p in PRESETS)}, got {name!r}")
    return PRESETS[name]


# What a sea preset leaves to the artist: where the sea is, how it is laid out and animated.
LAYOUT = (
    "extent",
    "detail",
    "cull_behind",
    "cull_sides",
    "size",
    "resolution",
    "seed",
    "wind_direction",
    "tile",
    "loop_period",
    "time_scale",
    "time_offset",
)


def preset_sea(name: str, current: dict) -> SeaParams:
    """The sea that preset ``name`` makes of a sea whose settings are ``current`` (valid or not).

    A water-only preset leaves the sea as it is. A sea-state preset sets every sea-state
    setting, its own value or the default, so the result does not depend on the presets
    applied before (Tropical Shallows' 3 m depth does not survive Storm); the layout stays.
    """
    sea = PRESETS[name]["sea"]
    if not sea:
        return SeaParams(**current)
    return SeaParams(**{**defaults(SEA_SPECS), **sea, **{k: current[k] for k in LAYOUT}})
