# SPDX-License-Identifier: GPL-3.0-or-later
"""How big a baked sea gets, and whether it may be baked (pure Python).

A Geometry Nodes bake stores the topology once (it is shared between frames) and, per frame,
what moves: positions and the three float attributes the shader reads. A horizon sea's bake
stores, per frame, the levels around that frame's camera: the camera's path is part of what
was baked (``camera_path_key``).
"""

from __future__ import annotations

from dataclasses import asdict

import numpy as np

from . import lod
from .params import ParameterError, _bytes

BYTES_PER_VERTEX_FRAME = 12 + 3 * 4  # position + seawater_height, _jacobian, _foam (float32)
BYTES_PER_VERTEX_ONCE = 96  # edges, corners, UVs and faces of a quad grid, generously
# A horizon sea's mesh is new every frame (its levels move with the camera): each frame stores
# its topology too, and its custom normals (12), two more floats (8) and its corners' UVs (32).
# Measured: ~113 bytes per vertex and frame.
BYTES_PER_HORIZON_VERTEX_FRAME = BYTES_PER_VERTEX_ONCE + BYTES_PER_VERTEX_FRAME + 12 + 8 + 32
PACKED_MAX = 2 * 2**30  # a bake packed into the .blend lives in memory and in the file


# Camera heights a horizon sea's levels are counted over (the lowest it reckons with to 10 km):
# the count rises and falls with height, so the bound is the most over all of them.
_HEIGHTS = np.geomspace(lod.L.MIN_HEIGHT, 1e4, 161)
# A baked frame's camera still matches within this (metres and matrix entries); its pixel angle
# within lod.PIXEL_ANGLE_TOLERANCE.
CAMERA_TOLERANCE = 1e-4


def sea_vertices(params, pixel_angle: float) -> int:
    """An upper bound on the sea's vertices in any frame: a patch's grid, or a horizon sea's
    levels for whichever camera height gives the most."""
    if params.extent == "PATCH":
        return params.resolution * params.resolution
    return max(lod.layout(float(h), params.detail, pixel_angle, params.min_wavelength).vertices for h in _HEIGHTS)


def bake_bytes(vertices: int, frames: int, horizon: bool = False) -> int:
    """An upper bound on the bytes a bake of ``frames`` frames of ``vertices`` vertices takes."""
    if horizon:
        return vertices * frames * BYTES_PER_HORIZON_VERTEX_FRAME
    return vertices * (BYTES_PER_VERTEX_ONCE + frames * BYTES_PER_VERTEX_FRAME)


def check_bake(
    vertices: int, first: int, last: int, target: str, free_bytes: int | None = None, horizon: bool = False
) -> int:
    """Refuse a bake that cannot be kept: a reversed frame range, a packed bake over
    PACKED_MAX, a disk bake larger than the free space. Returns the estimate in bytes."""
    if last < first:
        raise ParameterError(f"frame range: expected first <= last, got {first}-{last}")
    need = bake_bytes(vertices, last - first + 1, horizon)
    if target == "PACKED" and need > PACKED_MAX:
        raise ParameterError(
            f"target: expected a packed bake under {_bytes(PACKED_MAX)} (it lives in memory and in the "
            f".blend), frames {first}-{last} need about {_bytes(need)}; bake to disk or bake fewer frames"
        )
    if target == "DISK" and free_bytes is not None and need > free_bytes:
        raise ParameterError(f"directory: expected {_bytes(need)} free for the bake, the disk has {_bytes(free_bytes)}")
    return need


def bake_key(params) -> str:
    """The settings a bake was made with, to tell when it no longer matches the sea."""
    return repr(sorted(asdict(params).items()))


def camera_path_key(frames) -> list[float]:
    """What a horizon sea's bake depends on besides its settings, flat for a custom property:
    per frame, the followed camera's world matrix (16 numbers) and pixel angle."""
    out = []
    for matrix, angle in frames:
        out.extend(float(v) for row in matrix for v in row)
        out.append(float(angle))
    return out


def camera_moved(baked: list[float], first: int, frame: int, matrix, angle: float) -> bool:
    """True when the camera at ``frame`` is not where the bake had it (frames outside the baked
    range are not judged: the bake does not play there)."""
    i = (frame - first) * 17
    if i < 0 or i + 17 > len(baked):
        return False
    moved = np.max(np.abs(np.subtract(baked[i : i + 16], [float(v) for row in matrix for v in row])))
    return bool(moved > CAMERA_TOLERANCE or abs(baked[i + 16] - angle) > lod.PIXEL_ANGLE_TOLERANCE * angle)
