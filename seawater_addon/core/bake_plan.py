# SPDX-License-Identifier: GPL-3.0-or-later
"""How big a baked sea gets, and whether it may be baked (pure Python).

A Geometry Nodes bake stores the topology once (it is shared between frames) and, per frame,
what moves: positions and the three float attributes the shader reads.
"""

from __future__ import annotations

from dataclasses import asdict

from .params import ParameterError, _bytes

BYTES_PER_VERTEX_FRAME = 12 + 3 * 4  # position + seawater_height, _jacobian, _foam (float32)
BYTES_PER_VERTEX_ONCE = 96  # edges, corners, UVs and faces of a quad grid, generously
PACKED_MAX = 2 * 2**30  # a bake packed into the .blend lives in memory and in the file


def bake_bytes(resolution: int, frames: int) -> int:
    """An upper bound on the bytes a bake of ``frames`` frames takes."""
    n = resolution * resolution
    return n * (BYTES_PER_VERTEX_ONCE + frames * BYTES_PER_VERTEX_FRAME)


def check_bake(resolution: int, first: int, last: int, target: str, free_bytes: int | None = None) -> int:
    """Refuse a bake that cannot be kept: a reversed frame range, a packed bake over
    PACKED_MAX, a disk bake larger than the free space. Returns the estimate in bytes."""
    if last < first:
        raise ParameterError(f"frame range: expected first <= last, got {first}-{last}")
    need = bake_bytes(resolution, last - first + 1)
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
