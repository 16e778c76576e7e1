# SPDX-License-Identifier: GPL-3.0-or-later
"""Baking a sea: the sea group's Bake node stores the finished surface per frame.

Baked playback reads the stored geometry instead of summing waves: 1025^2 vertices with 64
waves play in under a millisecond of depsgraph time (docs/benchmarks.md). The bake is
Blender's own, so a packed bake plays from the saved .blend without the add-on.
"""

from __future__ import annotations

from ...core import bake_plan
from . import sea_object

KEY = "seawater_bake"  # object custom property: the settings and frames last baked


def bake_of(obj):
    """The modifier's bake entry for the sea group's Bake node."""
    mod = sea_object.sea_modifier(obj)
    return next(b for b in mod.bakes if b.node is not None and b.node.bl_idname == "GeometryNodeBake")


def is_baked(obj) -> bool:
    return KEY in obj


def is_stale(obj) -> bool:
    """True when the sea's settings changed since it was baked (the bake still plays)."""
    from ...core.params import ParameterError

    if not is_baked(obj):
        return False
    try:
        return obj[KEY]["key"] != bake_plan.bake_key(sea_object.params_of(obj))
    except ParameterError:
        return True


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


def remember(obj, first: int, last: int, target: str):
    obj[KEY] = {"key": bake_plan.bake_key(sea_object.params_of(obj)), "first": first, "last": last, "target": target}


def forget(obj):
    if KEY in obj:
        del obj[KEY]
