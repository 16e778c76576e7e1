# SPDX-License-Identifier: GPL-3.0-or-later
"""One sea, one state: everything of a sea derived from its settings, on every path.

The properties' update callbacks, presets, *Update Sea* and file loads all call
:func:`update_sea`; a new sea is made by the same functions (sea_object.create_sea with
shading.sea_material), so an edited sea equals a fresh one with the final settings.
"""

import sys
import traceback

import bpy
from bpy.app.handlers import persistent

from ...core.params import ParameterError
from ..look import floor as floor_look
from ..look import shading, sky_below
from . import camera_follow, fast_playback, floating, migrate, sea_object, sun_link


def _scene_of(obj):
    return obj.users_scene[0] if obj.users_scene else bpy.context.scene


def update_sea(obj, scene=None) -> bool:
    """Re-derive the sea from its settings: the wave table and modifier inputs, the material's
    detail map, its tiling and scroll and the foam patches, and the Fast playback preview. A
    bad combination is kept as ``seawater.error`` (shown in the panel) and returns False."""
    if scene is None or scene not in obj.users_scene:  # a script's context scene may be another one
        scene = _scene_of(obj)
    s = obj.seawater
    try:
        params = sea_object.params_of(obj)
        sea_object.apply_params(obj, params)
        camera_follow.update_inputs(obj, scene)
        # A linked duplicate shares the wave table, so it is the same sea: it gets the settings too.
        for linked in sea_object.linked_seas(obj):
            sea_object.set_params(linked, params)
            sea_object.set_modifier_inputs(linked, params)
        material = obj.active_material
        if shading.surface_lost(material):
            s.error = LOST_SURFACE
            return False
        if shading.surface_node(material) is not None:
            shading.upgrade_detail_lost(material.node_tree)
            shading.link_object_path(material.node_tree)
            shading.upgrade_detail_taps(material.node_tree)
            floor_look.upgrade_caustics_taps(material)
            sky_below.show_sky(material, scene.world)  # a file load's re-derive: older copies of the sky
        if shading.surface_node(material) is not None and shading.DETAIL_TILE in material:
            shading.derive_material(material, params, scene)
            sea_object.set_map_band(obj, material)
        sea_object.set_hull_input(obj, s.hull)
        sea_object.set_in_water_input(obj, s.in_water)
        s.error = ""
        if s.playback == "NUMPY":
            fast_playback.update(obj, scene)
    except ParameterError as e:
        s.error = str(e)
        return False
    return True


# Measured with tests/blender/undo_check.py on 5.2.3: 4 runs of about 2900 here, after an undo
# that reads the material back and keeps the group; the loss is there before any handler runs (its
# sockets already gone), and the redo step still has the material whole.
LOST_SURFACE = "Undo lost this sea material's surface group (a Blender bug, rare): Redo, then Undo again brings it back"


def _say_lost(objects):
    """The seas among ``objects`` whose material lost its surface group say so in their panel
    (and on stderr); those whose material has it again stop saying so."""
    for obj in objects:
        if not sea_object.is_sea(obj):
            continue
        s = obj.seawater
        lost = shading.surface_lost(obj.active_material)
        if lost and s.error != LOST_SURFACE:
            s.error = LOST_SURFACE
            print(f"seawater: {obj.name}: {LOST_SURFACE}", file=sys.stderr)
        elif not lost and s.error == LOST_SURFACE:
            s.error = ""


@persistent
def on_undo(*_args):
    """After an undo or redo: a sea whose material came back without its surface group says so,
    with the way back. The sockets' values went with the group, so nothing is rebuilt from
    defaults behind the artist's back."""
    # A handler must not raise: a failure is reported on stderr.
    try:
        _say_lost(bpy.data.objects)
    except Exception:  # noqa: BLE001  reported, not hidden
        print("seawater: could not check the seas after an undo:", file=sys.stderr)
        traceback.print_exc()


@persistent
def on_load(_filepath=None):
    """After a file loads: rebuild older node groups in place, re-derive the seas using them,
    fold appended group copies into the current ones."""
    # A load handler must not raise (Blender would print a traceback and go on half-done):
    # the failure is reported on stderr, the file stays as it was saved.
    try:
        patches, manual_foam = migrate.seas_before_extent(), migrate.seas_before_foam_auto()
        whole, sides = migrate.seas_before_cull(), migrate.seas_before_side_cull()
        old_floats = floating.floats_before_waves()
        if migrate.migrate():
            for obj in patches:
                sea_object.set_extent(obj, "PATCH")
            for obj in manual_foam:
                sea_object.set_manual_foam(obj)
            for obj in whole:
                sea_object.set_whole_levels(obj)
            for obj in sides:
                sea_object.set_sides_kept(obj)
            for obj in bpy.data.objects:
                if sea_object.is_sea(obj):
                    update_sea(obj)
            floating.relink(old_floats)  # after update_sea: the wave tables carry the sea columns
        migrate.merge_duplicates()
    except Exception:  # noqa: BLE001  reported, not hidden
        print("seawater: could not bring this file's sea node groups up to date:", file=sys.stderr)
        traceback.print_exc()


def _follow_frame_rate(scene, objects):
    """A sea whose material scrolls its detail map for another frame rate is derived again."""
    rate = shading.frame_rate(scene)
    for obj in objects:
        material = obj.active_material
        derived_for = material.get(shading.FRAME_RATE) if material is not None else None
        stale = derived_for is not None and abs(derived_for - rate) > 1e-9
        # A sea in an error state waits for the edit that fixes it.
        if stale and sea_object.is_sea(obj) and not obj.seawater.error:
            update_sea(obj, scene)


def _follow_material_slots(scene, objects):
    for obj in objects:
        if sea_object.is_sea(obj):
            sea_object.follow_material_slot(obj)


_COUNTS: dict = {}  # scene -> how many objects it had when the handler last looked at all of them


def _objects_to_check(scene, depsgraph):
    """The objects an edit may have touched: those the depsgraph updated (a move, a rename, a
    new material), or all of them when objects came or went or a scene setting changed (a
    duplicate, a delete, the frame rate). A drag in a scene of 5000 objects then costs a look at
    one object per update, not at 5000 (measured: 31 ms a depsgraph update when it looked at all)."""
    n = len(scene.objects)
    key = scene.as_pointer()
    if depsgraph is None or _COUNTS.get(key) != n or depsgraph.id_type_updated("SCENE"):
        _COUNTS[key] = n
        return list(scene.objects)
    return [u.id.original for u in depsgraph.updates if isinstance(u.id, bpy.types.Object)]


@persistent
def on_depsgraph_update(scene, depsgraph=None):
    """After any edit (rename, duplicate, delete, a new sun, the world): the sun's link, the Fast
    playback previews and EEVEE's sky from under the water follow what the artist did."""
    # A handler must not raise: a failure is reported on stderr.
    try:
        sun_link.check(scene)
        camera_follow.follow(scene, depsgraph)
        objects = _objects_to_check(scene, depsgraph)
        for check in (fast_playback.sync, _follow_frame_rate, _follow_material_slots):
            check(scene, objects)
        world_changed = depsgraph is None or depsgraph.id_type_updated("WORLD") or depsgraph.id_type_updated("SCENE")
        sky_below.follow(scene, objects, world_changed)
    except Exception:  # noqa: BLE001  reported, not hidden
        print("seawater: could not bring the scene's seas up to date after an edit:", file=sys.stderr)
        traceback.print_exc()
