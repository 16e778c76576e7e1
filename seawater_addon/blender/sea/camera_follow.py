# SPDX-License-Identifier: GPL-3.0-or-later
"""A horizon sea's camera: which one it follows, its pixel angle, and whether its clip end shows
the sea to the horizon. The levels themselves follow the camera in Geometry Nodes (no Python
per frame); the pixel angle is a modifier input kept up to date here."""

from __future__ import annotations

from ...core import lod
from ...node_library import node_groups
from .. import compat
from . import sea_object

# A 50 mm lens on a 36 mm sensor at 1920 pixels: the pixel angle when there is no camera.
DEFAULT_PIXEL_ANGLE = 2.0 * 18.0 / 50.0 / 1920.0
# The same lens's frame at 16:9 as tangents (lower left, upper right): the view when there is none.
DEFAULT_VIEW = ((-0.36, -0.2025), (0.36, 0.2025))
# Blender's clip ends: the startup camera's and a new camera's. add_sea moves only these.
BLENDER_CLIP_ENDS = (100.0, 1000.0)


def followed_camera(obj, scene):
    """The camera a horizon sea follows: its own choice, else the scene's."""
    return obj.seawater.camera or scene.camera


def pixel_angle(scene, camera) -> float:
    if camera is None or camera.type != "CAMERA" or camera.data.type != "PERSP":
        return DEFAULT_PIXEL_ANGLE
    r = scene.render
    return lod.pixel_angle(camera.data.angle, r.resolution_x, r.resolution_y, r.resolution_percentage)


def view_tangents(scene, camera):
    """The camera's frame as tangents, ((x, y) of its lower left, (x, y) of its upper right corner)
    over the corners' distance in front of it: the lens, sensor fit, render aspect and shift."""
    if camera is None or camera.type != "CAMERA" or camera.data.type != "PERSP":
        return DEFAULT_VIEW
    corners = camera.data.view_frame(scene=scene)
    xs = [v.x / -v.z for v in corners]
    ys = [v.y / -v.z for v in corners]
    return (min(xs), min(ys)), (max(xs), max(ys))


def _set_if_changed(obj, mod, name, value, same):
    ident = node_groups.groups.socket_identifier(mod.node_group, name)
    old = compat.modifier_input(mod, ident)
    if old is not None and same(old, value):
        return False
    compat.set_modifier_input(mod, ident, value)
    obj.update_tag()
    return True


def update_inputs(obj, scene):
    """Set the camera inputs of the sea's modifier; True when anything changed."""
    s = obj.seawater
    camera = followed_camera(obj, scene)
    angle = pixel_angle(scene, camera)
    mod = sea_object.sea_modifier(obj)
    ident = node_groups.groups.socket_identifier(mod.node_group, "Pixel Angle")
    old = compat.modifier_input(mod, ident)
    changed = old is None or abs(old - angle) > lod.PIXEL_ANGLE_TOLERANCE * angle
    camera_ident = node_groups.groups.socket_identifier(mod.node_group, "Camera")
    changed = changed or compat.modifier_input(mod, camera_ident) != s.camera
    if changed:
        sea_object.set_camera_inputs(obj, s.camera, angle)
    # A panoramic camera sees behind itself: it gets the whole levels, whatever cull_behind says.
    cull = s.cull_behind and not panoramic(camera)
    changed |= _set_if_changed(obj, mod, "Cull Behind", cull, lambda a, b: a == b)
    # The side planes go through the camera: a perspective view's only (an orthographic one's
    # are parallel to its view; it keeps the sea beside it). The frame is an input, not read per
    # frame: a camera whose lens, sensor or shift is animated, or a scene camera that markers
    # switch, keeps the sea beside its view too.
    switched = s.camera is None and any(m.camera is not None for m in scene.timeline_markers)
    sides = cull and s.cull_sides and not (_orthographic(camera) or _view_animated(camera) or switched)
    changed |= _set_if_changed(obj, mod, "Cull Sides", sides, lambda a, b: a == b)
    for name, (x, y) in zip(("View Min", "View Max"), view_tangents(scene, camera), strict=True):
        changed |= _set_if_changed(obj, mod, name, (x, y, 0.0), _same_tangents)
    return changed


def _same_tangents(old, new):
    return all(abs(a - b) <= lod.PIXEL_ANGLE_TOLERANCE * (1.0 + abs(b)) for a, b in zip(old, new, strict=True))


def _view_animated(camera) -> bool:
    anim = camera.data.animation_data if camera is not None and camera.type == "CAMERA" else None
    return anim is not None and (anim.action is not None or len(anim.drivers) > 0)


def _orthographic(camera) -> bool:
    return camera is not None and camera.type == "CAMERA" and camera.data.type == "ORTHO"


def panoramic(camera) -> bool:
    return camera is not None and camera.type == "CAMERA" and camera.data.type == "PANO"


def camera_height(obj, camera) -> float:
    """The camera's height above the sea's plane, in the sea's own space."""
    return (obj.matrix_world.inverted() @ camera.matrix_world.translation).z


def clip_shortfall(obj, scene):
    """(clip end, horizon distance) when the followed camera's clip end cuts the sea before its
    horizon, else None."""
    camera = followed_camera(obj, scene)
    if obj.seawater.extent != "HORIZON" or camera is None or camera.type != "CAMERA":
        return None
    horizon = lod.horizon_distance(camera_height(obj, camera))
    return (camera.data.clip_end, horizon) if camera.data.clip_end < horizon else None


def fit_clip(obj, scene) -> float | None:
    """Move the followed camera's clip end out to the sea's horizon; the new value, or None."""
    if clip_shortfall(obj, scene) is None:
        return None
    camera = followed_camera(obj, scene)
    camera.data.clip_end = lod.clip_end_needed(camera_height(obj, camera))
    return camera.data.clip_end


def fit_default_clip(obj, scene) -> float | None:
    """fit_clip, only for a camera that still has one of Blender's own clip ends."""
    camera = followed_camera(obj, scene)
    if camera is None or camera.type != "CAMERA":
        return None
    if not any(abs(camera.data.clip_end - c) < 1e-6 for c in BLENDER_CLIP_ENDS):
        return None
    return fit_clip(obj, scene)


def follow(scene, depsgraph):
    """After an edit of a camera or of the render size: the seas' pixel angles follow (a horizon
    sea's triangles and every sea's detail-map footprint are sized in pixels)."""
    if depsgraph is not None and not (depsgraph.id_type_updated("CAMERA") or depsgraph.id_type_updated("SCENE")):
        return
    for obj in scene.objects:
        if sea_object.is_sea(obj) and not obj.seawater.error:
            update_inputs(obj, scene)
