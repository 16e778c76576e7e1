# SPDX-License-Identifier: GPL-3.0-or-later
"""How the sea material lays its detail normal map over a sea: pure numbers, no bpy.

Two layers of the tileable map, at two scales, scroll along the wind at the phase speed of
the map's longest wave (the first wave the geometry does not hold), in simulation time: a time
scale of 0 freezes them with the waves. With a loop period each layer moves a whole number of
tiles per loop, so the map loops with the geometry (no seam at the loop).
"""

import math
from dataclasses import dataclass

import numpy as np

from . import spectra
from .params import SeaParams

LAYERS = ((1.0, 1.0), (1.618, 0.786))  # (scale, speed factor): two incommensurate layers


@dataclass(frozen=True)
class DetailLayer:
    tiles: float  # map tiles across the sea's UV square
    uv_per_second: tuple  # (du, dv) the map moves per simulation second, in UV units


def detail_layers(sea: SeaParams, tile: float) -> tuple:
    """The layers of the detail map over ``sea``, one map tile covering ``tile`` metres."""
    speed = float(spectra.phase_speed(2.0 * np.pi / sea.shortest_geometry_wavelength, sea.depth))
    wind = math.radians(sea.wind_direction)
    out = []
    for scale, rate in LAYERS:
        tiles = sea.size / tile * scale
        uv_rate = speed * rate / tile * scale
        du, dv = uv_rate * math.cos(wind), uv_rate * math.sin(wind)
        if sea.loop_period > 0:  # whole tiles per loop
            du, dv = (round(c * sea.loop_period) / sea.loop_period for c in (du, dv))
        out.append(DetailLayer(tiles, (du, dv)))
    return tuple(out)


def map_key(sea: SeaParams, tile: float, pixels: int) -> str:
    """What the detail map's pixels depend on: a changed key means a new map. Floats are keyed at
    the single precision Blender stores settings in, so a sea built from a scene file's 3.3 and
    the same sea read back from its properties (3.2999999523) share a map."""
    fields = ("spectrum", "wind_speed", "wind_direction", "fetch", "gamma", "sigma", "spreading", "seed", "depth")
    values = [getattr(sea, f) for f in fields]
    values += [sea.shortest_geometry_wavelength, tile, pixels]
    return repr(tuple(float(np.float32(v)) if isinstance(v, float) else v for v in values))
