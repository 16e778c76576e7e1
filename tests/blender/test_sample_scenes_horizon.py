"""Every sample scene's sea reaches its horizon (#14 item 7): no dark band where a patch ended."""

from pathlib import Path

import pytest
from horizon_view import missing_sea

from seawater_addon.blender.batch import scene_build
from seawater_addon.blender.look import floor as floor_look
from seawater_addon.blender.look import sky_below
from seawater_addon.core import lod
from seawater_addon.core.scene_file import load_scene

ROOT = Path(__file__).parents[2]
# Under the water every view ray meets the surface within 25 m: that scene keeps a patch.
UNDER_WATER = {"underwater"}
SEAS = [
    p.stem
    for p in sorted((ROOT / "sample_scenes").glob("*.toml"))
    if load_scene(p).sea_enabled and p.stem not in UNDER_WATER
]


@pytest.fixture
def built(request):
    import bpy

    spec = load_scene(ROOT / "sample_scenes" / f"{request.param}.toml")
    scene = scene_build.build_scene(spec)
    yield spec, scene
    bpy.data.scenes.remove(scene)


@pytest.mark.parametrize("built", SEAS, indirect=True)
def test_a_sample_scene_s_sea_fills_every_pixel_below_its_horizon(built):
    """Film transparent, Cycles, one sample at the scene's own size: each pixel whose view ray
    dips more than 1.5 pixels below the horizon is opaque. As a patch, the default scene left a
    band of world 0.35 degrees high (3 rows at 640x360) between the patch's edge and the horizon."""
    spec, scene = built
    assert spec.sea.extent == "HORIZON"
    assert scene.camera.data.clip_end >= lod.horizon_distance(scene.camera.location.z)
    # Below the horizon its physical sky is what a calm sea reflects (test_sky_below_horizon).
    assert spec.sky["type"] != "PHYSICAL" or sky_below.CALM_SEA in scene.world.node_tree.nodes
    below, missing = missing_sea(scene, *spec.render["resolution"], margin_pixels=1.5)
    assert below > 0
    assert missing == 0, f"{missing} of {below} pixels below the horizon show no sea"


def test_a_floor_under_a_horizon_sea_covers_the_black_that_closes_its_water():
    """The floor reaches as far as the quad closing the water (node_groups.sea._bottom) in every
    direction, so no black shows beyond the floor: measured on the evaluated quad."""
    import bpy
    import numpy as np

    spec = load_scene(ROOT / "sample_scenes" / "tropical_shallows.toml")
    scene = scene_build.build_scene(spec)
    try:
        floor = next(o for o in scene.objects if o.type == "MESH" and floor_look.floor_node(o.active_material))
        dg = scene.view_layers[0].depsgraph
        dg.update()
        quads = [
            np.array([inst.matrix_world @ v.co for v in inst.object.data.vertices])
            for inst in dg.object_instances
            if inst.is_instance and inst.object.type == "MESH" and len(inst.object.data.vertices) == 4
        ]
        assert len(quads) == 1
        quad = quads[0]
        corners = np.array([floor.matrix_world @ v.co for v in floor.data.vertices])
        assert (corners[:, :2].min(axis=0) <= quad[:, :2].min(axis=0) + 1e-3).all()
        assert (corners[:, :2].max(axis=0) >= quad[:, :2].max(axis=0) - 1e-3).all()
        assert quad[:, 2].max() < corners[:, 2].min()  # and the floor lies above it
        # It shades nothing under the water; as a caster to the horizon it cost EEVEE's sun
        # shadow map half its time (31 s against 15 s at 160x90), for the same image.
        assert not floor.visible_shadow
    finally:
        bpy.data.scenes.remove(scene)
