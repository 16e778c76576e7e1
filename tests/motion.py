"""How a floating object moved: its evaluated vertices against its rest mesh (the float tests')."""

import math

import numpy as np


def evaluated_vertices(obj, depsgraph=None):
    """The object's evaluated vertex positions in object space, float64 (N, 3)."""
    import bpy

    depsgraph = depsgraph or bpy.context.evaluated_depsgraph_get()
    me = obj.evaluated_get(depsgraph).data
    co = np.empty(len(me.vertices) * 3, np.float32)
    me.vertices.foreach_get("co", co)
    return co.reshape(-1, 3).astype(np.float64)


def rigid_motion(before, after):
    """Rotation R and translation t with after = R before + t (Kabsch, least squares)."""
    c0, c1 = before.mean(0), after.mean(0)
    u, _, vt = np.linalg.svd((before - c0).T @ (after - c1))
    r = (u @ vt).T
    return r, c1 - r @ c0


def pitch_roll(r):
    """(pitch about X, roll about Y) of R = Ry(roll) Rx(pitch), Euler XYZ without yaw: R's row 1
    is (0, cos pitch, -sin pitch) and its column 0 (cos roll, 0, -sin roll)."""
    return math.atan2(-r[1, 2], r[1, 1]), math.atan2(-r[2, 0], r[0, 0])
