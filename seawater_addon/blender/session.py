# SPDX-License-Identifier: GPL-3.0-or-later
"""Running the add-on outside Blender's UI: the command line and tests (bpy as a module)."""
from __future__ import annotations

import bpy

_registered = False


def start(register=True):
    """Register the add-on once per process so operators and properties exist."""
    global _registered
    if register and not _registered:
        from .. import register as register_addon

        register_addon()
        _registered = True


def make_current(scene):
    """Make ``scene`` the context scene by removing the others (a batch process owns its data).

    Blender renders animation frames at the context scene's frame even when asked to render
    another scene, so a batch render needs its scene to be the current one.
    """
    for other in list(bpy.data.scenes):
        if other != scene:
            bpy.data.scenes.remove(other)
    assert bpy.context.scene == scene


def save_blend(scene, path):
    """Write ``scene`` and everything it uses to a .blend that renders without the add-on."""
    for img in bpy.data.images:
        if img.source == "GENERATED" or img.is_dirty:
            img.pack()
    bpy.data.libraries.write(str(path), {scene}, path_remap="ABSOLUTE", fake_user=True)
