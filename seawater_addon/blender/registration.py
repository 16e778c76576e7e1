# SPDX-License-Identifier: GPL-3.0-or-later
"""Register every module's ``classes`` tuple, then the ``seawater`` pointers."""
from __future__ import annotations

import bpy

from . import caustics_floor, fast_playback, ops_normal_map, ops_presets, ops_render, ops_sea, panels, props

MODULES = (props, ops_sea, ops_presets, ops_normal_map, ops_render, panels)
# Per-frame work that only runs with the add-on: fast viewport playback and floor caustics.
FRAME_HANDLERS = (fast_playback.on_frame_change, caustics_floor.on_frame_change)


def all_classes():
    return tuple(cls for m in MODULES for cls in m.classes)


def register():
    for cls in all_classes():
        bpy.utils.register_class(cls)
    props.register_pointers()
    for fn in FRAME_HANDLERS:
        if fn not in bpy.app.handlers.frame_change_post:
            bpy.app.handlers.frame_change_post.append(fn)


def unregister():
    for fn in FRAME_HANDLERS:
        while fn in bpy.app.handlers.frame_change_post:
            bpy.app.handlers.frame_change_post.remove(fn)
    props.unregister_pointers()
    for cls in reversed(all_classes()):
        bpy.utils.unregister_class(cls)
