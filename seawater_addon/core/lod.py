# SPDX-License-Identifier: GPL-3.0-or-later
"""The horizon sea's layout in numpy: what the Geometry Nodes levels (node_groups.lod) come to
for a camera, from the same formulas. The panel's clip check, ``add_sea`` and tests use it."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..node_library import node_groups

L = node_groups.lod
# A pixel angle that moves by less than this share leaves the levels as they are (the modifier
# input is not rewritten, and a horizon bake made at the old angle still matches).
PIXEL_ANGLE_TOLERANCE = 1e-3


def pixel_angle(fov: float, width: int, height: int, percentage: float = 100.0) -> float:
    """Radians per pixel of a perspective camera whose field of view ``fov`` spans the image's
    larger side (Blender's sensor fit AUTO)."""
    pixels = max(width, height) * percentage / 100.0
    if pixels <= 0 or not 0.0 < fov < math.pi:
        raise ValueError(f"pixel_angle: needs 0 < fov < pi and a positive resolution, got {fov}, {width}x{height}")
    return 2.0 * math.tan(fov / 2.0) / pixels


@dataclass(frozen=True)
class Layout:
    """The levels around a camera: half-width ``n`` cells, level 0's spacing ``s0`` metres."""

    height: float
    n: int
    s0: float
    levels: int

    def spacing(self, level):
        return float(L.level_spacing(self.s0, np.float64(level)))

    @property
    def reach(self) -> float:
        """How far the last level reaches in every direction (Chebyshev), metres."""
        return (self.n - 1) * self.spacing(self.levels - 1)

    @property
    def vertices(self) -> int:
        """The levels' vertices: level 0's full square, then each level's four strips (their
        count does not depend on where the hole sits)."""
        count = 0
        for level in range(self.levels):
            first = 1.0 if level == 0 else 0.0
            count += sum(int(nx * ny) for _, _, nx, ny in L.strips(float(self.n), first, 0.0, 0.0))
        return count


def layout(camera_z: float, detail: float, pixel_angle_: float, min_wavelength: float) -> Layout:
    h = float(L.camera_height(np.float64(camera_z)))
    n = int(L.ring_cells(np.float64(detail), np.float64(pixel_angle_)))
    s0 = float(L.finest_spacing(np.float64(h), detail, pixel_angle_, min_wavelength))
    levels = int(L.level_count(np.float64(h), np.float64(s0), np.float64(n)))
    return Layout(h, n, s0, levels)


def horizon_distance(camera_z: float) -> float:
    """The straight-line distance from a camera at ``camera_z`` above the sea to its horizon."""
    return float(L.horizon_distance(L.camera_height(np.float64(camera_z))))


def horizon_dip(camera_z: float) -> float:
    """Radians the horizon lies below the camera's eye level (a spherical earth)."""
    h = float(L.camera_height(np.float64(camera_z)))
    return math.acos(L.EARTH_RADIUS / (L.EARTH_RADIUS + h))


def clip_end_needed(camera_z: float) -> float:
    """A clip end that shows the sea to its horizon, rounded up to a round number of metres."""
    need = horizon_distance(camera_z) * 1.05
    step = 10.0 ** math.floor(math.log10(need))
    return math.ceil(need / step) * step


def bottom_half_width(camera_z: float, depth: float) -> float:
    """Half-width of the black quad that closes a horizon sea's water at ``depth`` around a camera
    at ``camera_z`` (the node tree's own formula): a flat floor this wide reaches the horizon."""
    return float(L.bottom_half_width(L.camera_height(np.float64(camera_z)), np.float64(depth)))
