# SPDX-License-Identifier: GPL-3.0-or-later
"""Running the add-on outside Blender's UI: the command line and tests (bpy as a module)."""

from __future__ import annotations

import atexit
from pathlib import Path

import bpy

from ..sea import caustics_floor

_registered = False


def start():
    """Register the add-on once per process so operators and properties exist; it is
    unregistered again when the process exits."""
    global _registered
    if not _registered:
        from ... import register as register_addon

        register_addon()
        _registered = True
        atexit.register(stop)


def stop():
    """Unregister the add-on (at exit). Its handlers would otherwise keep bpy alive through the
    interpreter's teardown, and bpy 4.5 then hangs in exit(): its sound thread's condition
    variable is destroyed while the thread still waits on it (measured: every multi-frame
    render on 4.5 hung after its last frame)."""
    global _registered
    if _registered:
        from ... import unregister as unregister_addon

        unregister_addon()
        _registered = False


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
    """Write ``scene`` and everything it uses to a .blend that renders without the add-on.

    What the add-on's frame handler would compute per frame (a caustics floor's image) is baked
    first, as an image sequence in the folder ``<name>_caustics`` beside the file."""
    path = Path(path)
    caustics_floor.bake_sequence(scene, path.with_name(path.stem + "_caustics"))
    for img in bpy.data.images:
        if img.source == "GENERATED" or img.is_dirty:
            img.pack()
    bpy.data.libraries.write(str(path), {scene}, path_remap="ABSOLUTE", fake_user=True)
