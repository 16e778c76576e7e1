# SPDX-License-Identifier: GPL-3.0-or-later
"""Register every module's ``classes`` tuple, then the ``seawater`` pointers."""

from __future__ import annotations

import bpy

from ..sea import caustics_floor, derive, fast_playback
from . import ops_bake, ops_normal_map, ops_presets, ops_render, ops_sea, ops_sky, panels, props

MODULES = (props, ops_sea, ops_bake, ops_presets, ops_normal_map, ops_render, ops_sky, panels)
# Work that only runs with the add-on: fast viewport playback and floor caustics per frame,
# rebuilding older node groups when a file loads, and a sea that an undo broke saying so.
HANDLERS = (
    (bpy.app.handlers.frame_change_post, fast_playback.on_frame_change),
    (bpy.app.handlers.frame_change_post, caustics_floor.on_frame_change),
    (bpy.app.handlers.load_post, derive.on_load),
    (bpy.app.handlers.depsgraph_update_post, derive.on_depsgraph_update),
    (bpy.app.handlers.undo_post, derive.on_undo),
    (bpy.app.handlers.redo_post, derive.on_undo),
)


def all_classes():
    return tuple(cls for m in MODULES for cls in m.classes)


def register():
    for cls in all_classes():
        bpy.utils.register_class(cls)
    props.register_pointers()
    for handlers, fn in HANDLERS:
        if fn not in handlers:
            handlers.append(fn)


def unregister():
    for handlers, fn in HANDLERS:
        while fn in handlers:
            handlers.remove(fn)
    props.unregister_pointers()
    for cls in reversed(all_classes()):
        bpy.utils.unregister_class(cls)
