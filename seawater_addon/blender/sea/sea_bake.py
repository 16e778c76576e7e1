# SPDX-License-Identifier: GPL-3.0-or-later
"""Baking a sea: the sea group's Bake node stores the finished surface per frame.

Baked playback reads the stored geometry instead of summing waves: 1025^2 vertices with 64
waves play in under a millisecond of depsgraph time (docs/benchmarks.md). The bake is
Blender's own, so a packed bake plays from the saved .blend without the add-on.

A horizon sea bakes along the camera's animation: each frame stores the levels around that
frame's camera. The bake remembers the camera's path, and says it is stale when the camera at
the current frame is no longer where it was baked.
"""

from __future__ import annotations

from ...core import bake_plan
from . import camera_follow, sea_object

KEY = "seawater_bake"  # object custom property: the settings and frames last baked


def bake_of(obj):
    """The modifier's bake entry for the sea group's Bake node."""
    mod = sea_object.sea_modifier(obj)
    return next(b for b in mod.bakes if b.node is not None and b.node.bl_idname == "GeometryNodeBake")


def is_baked(obj) -> bool:
    return KEY in obj


def stale_reason(obj, scene) -> str | None:
    """Why the bake no longer matches the live sea (it still plays what was baked), or None."""
    from ...core.params import ParameterError

    if not is_baked(obj):
        return None
    try:
        if obj[KEY]["key"] != bake_plan.bake_key(sea_object.params_of(obj)):
            return "Settings changed since the bake"
    except ParameterError:
        return "Settings changed since the bake"
    path = obj[KEY].get("camera_path")
    if path is not None and scene is not None:
        camera = camera_follow.followed_camera(obj, scene)
        if camera is None or obj[KEY].get("camera") != camera:
            return "The sea follows another camera than the one it was baked for"
        angle = camera_follow.pixel_angle(scene, camera)
        if bake_plan.camera_moved(list(path), obj[KEY]["first"], scene.frame_current, camera.matrix_world, angle):
            return "The camera is not where it was at this frame when the sea was baked"
    return None


def is_stale(obj, scene=None) -> bool:
    """True when the bake no longer matches the live sea (stale_reason)."""
    return stale_reason(obj, scene) is not None


def camera_path(obj, scene, first: int, last: int):
    """(camera, bake_plan.camera_path_key) of the camera a horizon sea follows over the
    frames, or None for a patch. Steps the scene through the frames (a baked sea plays them in
    well under a millisecond each) and returns to the current one."""
    camera = camera_follow.followed_camera(obj, scene)
    if obj.seawater.extent != "HORIZON" or camera is None:
        return None
    now, frames = scene.frame_current, []
    try:
        for f in range(first, last + 1):
            scene.frame_set(f)
            frames.append((camera.matrix_world.copy(), camera_follow.pixel_angle(scene, camera)))
    finally:
        scene.frame_set(now)
    return camera, bake_plan.camera_path_key(frames)


def configure(obj, first: int, last: int, target: str, directory: str = ""):
    """Point the bake at a frame range and a target; returns the bake entry."""
    bake = bake_of(obj)
    bake.bake_mode = "ANIMATION"
    bake.bake_target = target
    bake.use_custom_simulation_frame_range = True
    bake.frame_start, bake.frame_end = first, last
    bake.use_custom_path = bool(directory)
    if directory:
        bake.directory = directory
    return bake


def remember(obj, first: int, last: int, target: str, camera=None):
    """Note what was baked; ``camera`` is camera_path's (camera, path) for a horizon sea (the
    camera is kept as an ID reference, so a renamed camera still matches)."""
    obj[KEY] = {"key": bake_plan.bake_key(sea_object.params_of(obj)), "first": first, "last": last, "target": target}
    if camera is not None:
        obj[KEY]["camera"], obj[KEY]["camera_path"] = camera


def forget(obj):
    if KEY in obj:
        del obj[KEY]
