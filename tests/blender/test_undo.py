"""Undo and redo after every operator restore the scene (in a fresh process: undo reloads data)."""

import bpy
import pytest
from check_scripts import run_check

from node_groups import surface
from seawater_addon.blender.look import shading
from seawater_addon.blender.sea import derive, sea_object
from seawater_addon.core.params import SeaParams


@pytest.mark.slow
def test_undo_and_redo_after_every_operator(root, tmp_path, reliability):
    steps = run_check("undo_check.py", cwd=tmp_path)
    assert len(steps) == 9
    for s in steps:
        # Blender's rare glitch (derive.on_undo) is told in the panel, and redo and undo mend it.
        assert all(error == derive.LOST_SURFACE for _, error in s["lost"]), s["lost"]
        assert s["lost_after_retry"] == [], f"redo and undo after {s['step']} left {s['lost_after_retry']} broken"
        assert s["changed"], f"{s['step']} changed nothing, so undo proves nothing"
        assert s["undo_diff"] == [], f"undo after {s['step']} left {s['undo_diff']} changed"
        assert s["redo_diff"] == [], f"redo after {s['step']} differs in {s['redo_diff']}"
    reliability("operators and panel edits undone and redone (scene compared each time)", len(steps))
    glitches = sum(bool(s["lost"]) for s in steps)
    reliability("undos where Blender lost the sea's surface group and redo and undo mended it", glitches)


def test_a_sea_whose_material_lost_its_surface_group_says_how_to_get_it_back(scene):
    """The state Blender's undo leaves now and then (derive.on_undo), made by hand: the handler
    after an undo and an edit of the sea name it and the way back instead of failing on a
    missing socket."""
    sea = sea_object.create_sea(scene.collection, SeaParams(), material=shading.sea_material(scene=scene))
    material = sea.active_material
    shading.surface_node(material).node_tree = None
    assert shading.surface_lost(material)
    derive.on_undo(scene)
    assert sea.seawater.error == derive.LOST_SURFACE
    sea.seawater.error = ""
    sea.seawater.wind_speed = 14.0  # the panel's edit: its update re-derives the sea
    assert sea.seawater.error == derive.LOST_SURFACE
    shading.surface_node(material).node_tree = bpy.data.node_groups[surface.NAME]  # what redo brings back
    derive.on_undo(scene)
    assert not shading.surface_lost(material) and sea.seawater.error == ""
