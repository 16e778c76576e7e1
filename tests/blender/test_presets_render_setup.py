"""Presets and render setup, as the panel's buttons run them."""

import bpy
import numpy as np
import pytest

from seawater_addon.blender.look import shading
from seawater_addon.blender.sea import sea_object
from seawater_addon.core.params import SeaParams
from seawater_addon.core.presets import PRESETS


@pytest.fixture
def sea(scene):
    obj = sea_object.create_sea(
        scene.collection, SeaParams(extent="PATCH", resolution=16, waves=4), material=shading.sea_material()
    )
    bpy.context.view_layer.objects.active = obj
    return obj


@pytest.mark.parametrize("name", list(PRESETS))
def test_presets_set_the_sea_and_its_colours(sea, name):
    before = sea_object.evaluated_positions(sea).copy()
    assert bpy.ops.seawater.apply_preset(name=name) == {"FINISHED"}
    p = PRESETS[name]
    if p["sea"]:
        assert sea.seawater.wind_speed == pytest.approx(p["sea"]["wind_speed"])
    else:  # a water preset (clear_ocean, coastal) leaves the waves alone
        assert np.allclose(sea_object.evaluated_positions(sea), before, atol=1e-5)
    assert sea.seawater.resolution == 16  # not part of a preset: the artist's grid stays
    node = shading.surface_node(sea.active_material)
    assert tuple(node.inputs["Water Color"].default_value)[:3] == pytest.approx(p["shading"]["water_color"])
    assert tuple(node.inputs["Absorption"].default_value) == pytest.approx(p["shading"]["absorption"])
    assert sea_object.evaluated_positions(sea).shape == before.shape


def test_tropical_shallows_puts_the_floor_at_the_seas_depth(scene):
    """The preset's 3 m sea is 3 m deep in the shader too, and the floor follows later depth edits."""
    assert bpy.ops.seawater.add_sea(extent="PATCH", resolution=8, waves=2) == {"FINISHED"}
    sea = bpy.context.active_object
    node = shading.surface_node(sea.active_material)
    node.inputs["Floor Depth"].default_value = 1000.0  # what materials before the link held
    assert bpy.ops.seawater.apply_preset(name="tropical_shallows") == {"FINISHED"}
    assert node.inputs["Floor Depth"].default_value == 0.0  # automatic
    assert node.inputs["Sea Depth"].default_value == pytest.approx(3.0)
    sea.seawater.depth = 5.0  # the panel's edit
    assert node.inputs["Sea Depth"].default_value == pytest.approx(5.0)


def test_preset_poll_says_why(scene):
    bpy.context.view_layer.objects.active = None
    assert not bpy.ops.seawater.apply_preset.poll()


def test_setup_render_touches_only_what_the_sea_needs(sea, scene):
    scene.render.resolution_x, scene.render.resolution_y = 1234, 567
    scene.render.image_settings.file_format = "JPEG"
    assert bpy.ops.seawater.setup_render(engine="CYCLES", samples=24) == {"FINISHED"}
    assert scene.render.engine == "CYCLES" and scene.cycles.samples == 24
    assert bpy.ops.seawater.setup_render(engine="EEVEE", samples=8) == {"FINISHED"}
    assert scene.render.engine.startswith("BLENDER_EEVEE") and scene.eevee.taa_render_samples == 8
    assert scene.eevee.use_raytracing
    assert (scene.render.resolution_x, scene.render.resolution_y) == (1234, 567)
    assert scene.render.image_settings.file_format == "JPEG"


def test_cycles_check_keeps_the_artists_sampling_choices(sea, scene):
    # Seed, denoising and adaptive sampling are the batch renderer's determinism, not the panel's.
    cy = scene.cycles
    cy.seed, cy.use_denoising, cy.use_adaptive_sampling = 7, True, True
    try:
        assert bpy.ops.seawater.setup_render(engine="CYCLES", samples=24) == {"FINISHED"}
        assert (cy.seed, cy.use_denoising, cy.use_adaptive_sampling) == (7, True, True)
        assert cy.samples == 24 and cy.transmission_bounces == 8  # what the sea needs is set
    finally:
        cy.seed, cy.use_denoising, cy.use_adaptive_sampling = 0, False, False


def test_generate_normal_map_operator_defaults_edges_and_files(scene, tmp_path):
    s = scene.seawater
    s.normal_map_size, s.normal_map_path = 64, ""
    assert bpy.ops.seawater.generate_normal_map() == {"FINISHED"}
    img = bpy.data.images["SeaWater Sphere Normal Map"]
    assert tuple(img.size) == (64, 64) and img.colorspace_settings.name == "Non-Color"
    s.normal_map_resolution, s.normal_map_bump_radius, s.normal_map_size = 1, 4.0, 1  # the edges
    assert bpy.ops.seawater.generate_normal_map() == {"FINISHED"}
    target = tmp_path / "map.exr"
    s.normal_map_size, s.normal_map_path = 32, str(target)
    assert bpy.ops.seawater.generate_normal_map() == {"FINISHED"} and target.is_file()
    with pytest.raises(RuntimeError, match=r"file: .*map.exr exists; tick Overwrite to replace it"):
        bpy.ops.seawater.generate_normal_map()  # the panel's words, not the command line's
    assert bpy.ops.seawater.generate_normal_map(overwrite=True) == {"FINISHED"}
    s.normal_map_overwrite = True  # the panel's checkbox
    assert bpy.ops.seawater.generate_normal_map() == {"FINISHED"}
    s.normal_map_overwrite = False
    assert [i.name for i in bpy.data.images if i.name.startswith("SeaWater Sphere Normal Map")] == [
        "SeaWater Sphere Normal Map"
    ]  # one image, made again: no ".001"
    s.normal_map_path = str(tmp_path / "missing" / "map.png")
    with pytest.raises(RuntimeError, match=r"file: folder .* does not exist"):
        bpy.ops.seawater.generate_normal_map()
    s.normal_map_path = "//map.png"  # relative to an unsaved .blend: nowhere yet
    assert not bpy.data.filepath
    with pytest.raises(RuntimeError, match=r"needs the .blend saved first"):
        bpy.ops.seawater.generate_normal_map()
    s.normal_map_path = ""


def test_the_normal_map_panel_shades_a_sphere_that_follows_each_new_map(scene):
    """Add Sphere shows the panel's map on a sphere at the 3D cursor; generating the map again
    (other settings, another size) changes what that sphere shows, with no second image."""
    from seawater_addon.core.normalmap import TexGenSphereNormalMap

    s = scene.seawater
    s.normal_map_resolution, s.normal_map_bump_radius, s.normal_map_size, s.normal_map_path = 4, 0.3, 32, ""
    old = bpy.data.images.get("SeaWater Sphere Normal Map")
    if old is not None:  # an earlier test's map: here the sphere makes the first one
        bpy.data.images.remove(old)
    scene.cursor.location = (2.0, -1.0, 0.5)
    assert bpy.ops.seawater.add_normal_map_sphere() == {"FINISHED"}
    obj = bpy.context.active_object
    assert tuple(obj.location) == pytest.approx((2.0, -1.0, 0.5))
    tex = obj.active_material.node_tree.nodes["Normal Map Image"]
    assert tex.image.name == "SeaWater Sphere Normal Map"

    def shown():
        w, h = tex.image.size
        rgba = np.empty(w * h * 4, np.float32)
        tex.image.pixels.foreach_get(rgba)
        return rgba.reshape(h, w, 4)[::-1, :, :3]  # file order, top row first

    assert np.allclose(shown(), TexGenSphereNormalMap(4, 0.3).image(32, 32), atol=1e-6)
    s.normal_map_resolution, s.normal_map_size = 8, 64
    assert bpy.ops.seawater.generate_normal_map() == {"FINISHED"}
    assert tuple(tex.image.size) == (64, 64)
    assert np.allclose(shown(), TexGenSphereNormalMap(8, 0.3).image(64, 64), atol=1e-6)
    assert [i.name for i in bpy.data.images if i.name.startswith("SeaWater Sphere")] == ["SeaWater Sphere Normal Map"]
