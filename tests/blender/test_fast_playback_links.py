"""Fast playback in Blender's own flow: the preview is a link, so renaming, duplicating and
deleting a Fast sea, changing its resolution or applying a preset keep one current preview."""

import bpy
import numpy as np
import pytest

from seawater_addon.blender.look import shading
from seawater_addon.blender.sea import fast_playback, sea_object
from seawater_addon.core.params import SeaParams
from seawater_addon.node_library import node_groups


@pytest.fixture
def fast_sea(scene):
    params = SeaParams(extent="PATCH", resolution=24, waves=6, seed=2, choppiness=0.5)
    obj = sea_object.create_sea(scene.collection, params, material=shading.sea_material(params, scene=scene))
    obj.seawater.playback = "NUMPY"
    bpy.context.view_layer.objects.active = obj
    yield obj
    for o in list(scene.objects):
        if o.seawater.preview_of is not None:
            bpy.data.objects.remove(o)


def previews(scene):
    return [o for o in scene.objects if o.seawater.preview_of is not None]


def settle():
    bpy.context.view_layer.update()  # the depsgraph handler syncs the previews


def test_renaming_a_fast_sea_keeps_its_preview(scene, fast_sea):
    prev = fast_playback.preview_of(fast_sea)
    fast_sea.name = "Renamed Sea"
    settle()
    assert fast_playback.preview_of(fast_sea) is prev and previews(scene) == [prev]
    fast_sea.seawater.playback = "NODES"
    fast_sea.seawater.playback = "NUMPY"
    settle()
    assert len(previews(scene)) == 1  # switching back makes one preview, not a second


def test_a_duplicated_fast_sea_gets_its_own_preview(scene, fast_sea):
    copy = fast_sea.copy()
    copy.data = fast_sea.data.copy()  # Shift+D
    scene.collection.objects.link(copy)
    settle()
    mine, theirs = fast_playback.preview_of(fast_sea), fast_playback.preview_of(copy)
    assert mine is not None and theirs is not None and mine is not theirs
    assert len(previews(scene)) == 2


def test_deleting_a_fast_sea_deletes_its_preview(scene, fast_sea):
    name = fast_playback.preview_of(fast_sea).name
    scene.collection.objects.unlink(fast_sea)  # what Delete does in the viewport
    settle()
    assert name not in bpy.data.objects and previews(scene) == []


def test_a_resolution_change_leaves_no_orphan_preview_mesh(scene, fast_sea):
    meshes = len(bpy.data.meshes)
    fast_sea.seawater.resolution = 32
    fast_sea.seawater.resolution = 40
    assert len(bpy.data.meshes) == meshes
    assert len(fast_playback.preview_of(fast_sea).data.vertices) == 40 * 40


def test_a_preset_refreshes_the_preview_at_once(scene, fast_sea):
    scene.frame_set(5)
    assert bpy.ops.seawater.apply_preset(name="storm") == {"FINISHED"}
    prev = fast_playback.preview_of(fast_sea)
    fast_sea.modifiers[0].show_viewport = True  # read the nodes' surface for the comparison
    nodes_z = sea_object.evaluated_positions(fast_sea)[:, 2]
    fast_sea.modifiers[0].show_viewport = False
    assert np.max(np.abs(sea_object.evaluated_positions(prev)[:, 2] - nodes_z)) < 1e-3


def test_the_preview_shows_the_nodes_foam_without_choppiness(scene, fast_sea):
    fast_sea.seawater.choppiness = 0.0
    fast_sea.seawater.foam_auto = False
    fast_sea.seawater.foam_threshold = 1.5  # above J = 1: foam everywhere, in the nodes too
    scene.frame_set(3)
    fast_sea.modifiers[0].show_viewport = True
    nodes = sea_object.evaluated_attribute(fast_sea, node_groups.sea.ATTR_FOAM)
    fast_sea.modifiers[0].show_viewport = False
    preview = sea_object.evaluated_attribute(fast_playback.preview_of(fast_sea), node_groups.sea.ATTR_FOAM)
    assert nodes.min() == pytest.approx(1.0) and np.allclose(preview, nodes)


def test_an_invalid_fast_sea_sets_its_error_once_and_the_frame_handler_skips_it(scene, fast_sea):
    fast_sea.seawater.max_wavelength = 200.0  # a band of the artist's (an automatic one always fits)
    fast_sea.seawater.min_wavelength = 500.0  # above max_wavelength: the properties allow the pair
    error = fast_sea.seawater.error
    assert error.startswith("min_wavelength: expected")
    for frame in (2, 3, 4):
        scene.frame_set(frame)  # the handler must not raise, nor rewrite the message each frame
    assert fast_sea.seawater.error == error
    fast_sea.seawater.min_wavelength = 1.0  # the edit that fixes it clears the error
    assert fast_sea.seawater.error == ""
