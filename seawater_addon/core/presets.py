# SPDX-License-Identifier: GPL-3.0-or-later
"""Built-in sea presets: physically sensible sets of sea and shading values.

Wind and fetch follow the usual sea states (Beaufort 1, 4 and 8; Hs from the spectra: about
0.02 m, 1.2 m and 5 m). Water colours and absorption: clear ocean water absorbs red
strongly (~0.45 /m at 650 nm, Pope & Fry 1997), coastal water more in blue-green.
A scene file names one with a top-level ``preset = "storm"``; its own keys then override.
"""
from __future__ import annotations

from .params import ParameterError

PRESETS = {
    "calm": {
        "description": "Glassy calm: light air (Beaufort 1), long swell only",
        "sea": {"spectrum": "PIERSON_MOSKOWITZ", "wind_speed": 2.0, "fetch": 20_000.0, "choppiness": 0.0,
                "waves": 12, "max_wavelength": 60.0},
        "shading": {"roughness": 0.06, "water_color": (0.01, 0.04, 0.06), "absorption": (0.45, 0.07, 0.03)},
    },
    "moderate": {
        "description": "Moderate breeze (Beaufort 4, 7 m/s), fetch-limited JONSWAP sea",
        "sea": {"spectrum": "JONSWAP", "wind_speed": 7.0, "fetch": 100_000.0, "choppiness": 0.7, "waves": 24,
                "max_wavelength": 150.0},
        "shading": {"roughness": 0.15, "water_color": (0.01, 0.05, 0.07), "absorption": (0.45, 0.07, 0.03)},
    },
    "storm": {
        "description": "Gale (Beaufort 8, 19 m/s): fully developed sea, steep crests and foam",
        "sea": {"spectrum": "PIERSON_MOSKOWITZ", "wind_speed": 19.0, "fetch": 500_000.0, "choppiness": 1.8,
                "waves": 48, "max_wavelength": 400.0, "foam_threshold": 0.5,
                "foam_fade": 2.0, "foam_history": 4},
        "shading": {"roughness": 0.3, "water_color": (0.015, 0.04, 0.045), "absorption": (0.5, 0.1, 0.06)},
    },
    "sunset": {
        "description": "A gentle sea under a low sun: long glitter path, warm light",
        "sea": {"spectrum": "JONSWAP", "wind_speed": 4.0, "fetch": 50_000.0, "choppiness": 0.4, "waves": 24,
                "max_wavelength": 100.0},
        "shading": {"roughness": 0.12, "water_color": (0.008, 0.025, 0.04), "absorption": (0.45, 0.07, 0.03)},
    },
    "tropical_shallows": {
        "description": "Clear water a few metres over sand: short fetch, finite depth",
        "sea": {"spectrum": "JONSWAP", "wind_speed": 4.0, "fetch": 5_000.0, "depth": 3.0, "choppiness": 0.3,
                "waves": 24, "max_wavelength": 40.0},
        "shading": {"roughness": 0.1, "water_color": (0.02, 0.09, 0.09), "absorption": (0.35, 0.06, 0.03)},
    },
}


def preset(name: str, where: str = "") -> dict:
    if name not in PRESETS:
        raise ParameterError(f"{where}preset: expected one of {', '.join(repr(p) for p in PRESETS)}, got {name!r}")
    return PRESETS[name]
