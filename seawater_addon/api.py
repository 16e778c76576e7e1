# SPDX-License-Identifier: GPL-3.0-or-later
"""For riggers and scripts: the sea's surface where it renders.

    from seawater_addon import api
    z = api.height_at(sea, x, y, frame)        # metres, world space
    n = api.normal_at(sea, x, y, frame)        # unit vector, world space

``sea`` is a sea object; (x, y) world coordinates (floats or arrays); ``frame`` a scene frame
(fractions allowed). The waves are the sea's own wave table (the float32 values its Geometry
Nodes read), at the time its Scene Time gives that frame, choppiness included: equal to the
evaluated mesh at its vertices within 1e-4 m (tests/blender/test_api.py).

A horizon sea's geometry also bends down with the earth's curvature and fades the waves far from
the camera; these functions give the sea's own height field, which floating objects follow.
"""

from __future__ import annotations

import numpy as np


def _surface(sea, x, y, frame, scene):
    import bpy

    from .blender.sea import sea_object
    from .core import waves as W
    from .core.params import ParameterError

    if sea is None or not sea_object.is_sea(sea):
        raise ParameterError(f"sea: expected a sea object, got {getattr(sea, 'name', sea)!r}")
    scene = scene or bpy.context.scene
    params = sea_object.params_of(sea)
    t = W.sim_time(params, float(frame) / (scene.render.fps / scene.render.fps_base))
    m = np.array(sea.matrix_world, np.float64)
    x, y = np.broadcast_arrays(np.asarray(x, np.float64), np.asarray(y, np.float64))
    inv = np.linalg.inv(m)
    lx = inv[0, 0] * x + inv[0, 1] * y + inv[0, 3]  # the sea's own (x, y) under world (x, y, 0)
    ly = inv[1, 0] * x + inv[1, 1] * y + inv[1, 3]
    h, n = W.surface_at(W.as_stored(W.make_waves_cached(params)), lx, ly, t, params.choppiness)
    z = m[2, 0] * lx + m[2, 1] * ly + m[2, 2] * h + m[2, 3]
    normal = n @ np.linalg.inv(m[:3, :3])  # normals transform by the inverse transpose
    return z, normal / np.linalg.norm(normal, axis=-1, keepdims=True)


def height_at(sea, x, y, frame, scene=None):
    """World height of the sea's surface above world (x, y) at ``frame``."""
    return _surface(sea, x, y, frame, scene)[0]


def normal_at(sea, x, y, frame, scene=None):
    """World unit normal of the sea's surface above world (x, y) at ``frame``: shape (..., 3)."""
    return _surface(sea, x, y, frame, scene)[1]
