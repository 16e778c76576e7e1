# SPDX-License-Identifier: GPL-3.0-or-later
"""Register every module's ``classes`` tuple, then the ``seawater`` pointers."""
from __future__ import annotations

import bpy

from . import caustics_floor, fast_playback, ops_normal_map, ops_presets, ops_render, ops_sea, panels, props

MODULES = (props, ops_sea, ops_presets, ops_normal_map, ops_render, panels)


def all_classes():
    return tuple(cls for m in MODULES for cls in m.classes)


def register():
    for cls in all_classes():
        bpy.utils.register_class(cls)
    props.register_pointers()
    fast_playback.register_handlers()
    caustics_floor.register_handlers()


def unregister():
    caustics_floor.unregister_handlers()
    fast_playback.unregister_handlers()
    props.unregister_pointers()
    for cls in reversed(all_classes()):
        bpy.utils.unregister_class(cls)
