"""One sea, one state: an edit of a sea setting reaches its material exactly as a sea created
fresh with the final settings has it (detail map, its tiling and scroll, the foam patches)."""

from dataclasses import replace

import bpy
import numpy as np
import pytest

from seawater_addon.blender.look import shading
from seawater_addon.blender.sea import sea_object
from seawater_addon.core.params import SeaParams

BASE = SeaParams(extent="PATCH", resolution=32, waves=8)


def make_sea(scene, params):
    """What Add Sea does: the material from the settings, then the sea."""
    return sea_object.create_sea(scene.collection, params, material=shading.sea_material(params, scene=scene))


def material_state(obj):
    nt = obj.active_material.node_tree
    img = nt.nodes["Detail Texture 0"].image
    pixels = np.empty(len(img.pixels), np.float32)
    img.pixels.foreach_get(pixels)
    layers = []
    for i in range(2):
        mapping = nt.nodes[f"Detail Layer {i}"]
        drivers = [
            fc.driver.expression
            for fc in nt.animation_data.drivers
            if fc.data_path == f'nodes["{mapping.name}"].inputs[1].default_value'
        ]
        layers.append((tuple(round(c, 9) for c in mapping.inputs["Scale"].default_value), sorted(drivers)))
    foam = nt.nodes[shading.FOAM_TEXTURE].inputs["Scale"].default_value
    return {
        "layers": layers,
        "foam": round(foam, 9),
        "image": (tuple(img.size), pixels.tobytes()),
        "surface": surface_state(obj.active_material),
    }


def rounded(value):
    return tuple(round(c, 6) for c in value) if hasattr(value, "__len__") else round(float(value), 6)


def surface_state(material):
    """Every input of the surface group, the map's strength and gain, what feeds each output."""
    nt = material.node_tree
    group = shading.surface_node(material)
    inputs = {i.name: rounded(i.default_value) for i in group.inputs if hasattr(i, "default_value")}
    feeds = {
        (out.name, socket.name): sorted(link.from_socket.name for link in socket.links)
        for out in (nt.nodes[name] for name in shading.OUTPUTS.values())
        for socket in out.inputs
    }
    gain = nt.nodes[shading.DETAIL_GAIN].outputs["Value"].default_value
    strength = nt.nodes["Detail Normal Map"].inputs["Strength"].default_value
    return {"inputs": inputs, "feeds": feeds, "gain": round(gain, 6), "strength": round(strength, 6)}


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("size", 800.0),
        ("wind_direction", 90.0),
        ("wind_speed", 14.0),
        ("time_scale", 0.0),
        ("loop_period", 20.0),
        ("spectrum", "PIERSON_MOSKOWITZ"),
        ("seed", 9),
        ("depth", 2.0),
    ],
)
def test_an_edit_reaches_the_material_like_a_fresh_sea(scene, field, value):
    edited = make_sea(scene, BASE)
    before = material_state(edited)
    setattr(edited.seawater, field, value)  # as the panel does: the property's update
    assert edited.seawater.error == ""
    fresh = make_sea(scene, replace(BASE, **{field: value}))
    after = material_state(edited)
    assert after == material_state(fresh)
    assert after != before  # the edit changed something the material shows
    assert np.array_equal(sea_object.evaluated_positions(edited), sea_object.evaluated_positions(fresh))


@pytest.mark.parametrize(
    ("key", "value"),
    [
        ("ior", 1.5),
        ("roughness", 0.2),
        ("ks", 1.2),
        ("water_color", (0.1, 0.2, 0.3)),
        ("absorption", (0.2, 0.1, 0.05)),
        ("floor_depth", 7.0),
        ("volume", False),
        ("reflection", False),
        ("refraction", False),
        ("specular", False),
        ("normal_map", False),
        ("normal_map_strength", 0.4),
        ("foam", False),
    ],
)
def test_a_shading_edit_equals_a_fresh_material(scene, key, value):
    """A preset's or scene file's shading value set on a made material (apply_shading) gives what
    a material made with it has: every surface input, the map's share of the slopes, the wiring."""
    edited = make_sea(scene, BASE)
    before = surface_state(edited.active_material)
    shading.apply_shading(edited.active_material, {key: value}, only={key})
    fresh = sea_object.create_sea(
        scene.collection, BASE, material=shading.sea_material(BASE, shading={key: value}, scene=scene)
    )
    after = surface_state(edited.active_material)
    assert after == surface_state(fresh.active_material)
    assert after != before


def location_at(obj, frame):
    bpy.context.scene.frame_set(frame)
    return np.array(obj.active_material.node_tree.nodes["Detail Layer 0"].inputs["Location"].default_value[:2])


def test_time_scale_0_freezes_the_detail_map_with_the_waves(scene):
    sea = make_sea(scene, replace(BASE, time_scale=0.0))
    assert np.array_equal(location_at(sea, 1), location_at(sea, 80))


def test_a_looping_sea_loops_its_detail_map_too(scene):
    sea = make_sea(scene, replace(BASE, loop_period=8.0))
    fps = scene.render.fps / scene.render.fps_base
    a, b = location_at(sea, 1), location_at(sea, 1 + round(8.0 * fps))
    assert np.any(a != b)  # it moved ...
    assert np.allclose(b - a, np.round(b - a), atol=1e-4)  # ... by whole tiles: no seam at the loop


def test_an_appended_sea_brings_no_scene_and_follows_a_new_frame_rate(scene, tmp_path):
    sea = make_sea(scene, BASE)
    path = tmp_path / "library.blend"
    bpy.data.libraries.write(str(path), {sea})
    with bpy.data.libraries.load(str(path)) as (src, _dst):
        assert src.scenes == []  # the detail map's drivers target no Scene datablock
    fps = scene.render.fps
    try:
        a = location_at(sea, 1)
        scene.render.fps = fps * 2  # the same frame is half the time: half the scroll
        bpy.context.view_layer.update()
        b = location_at(sea, 1)
        assert np.allclose(b, a / 2, rtol=1e-6) and np.any(a != 0)
    finally:
        scene.render.fps = fps


def test_a_linked_duplicate_is_the_same_sea_in_the_panel_too(scene):
    sea = make_sea(scene, BASE)
    twin = sea.copy()  # Alt+D: a new object, the same wave-table mesh
    scene.collection.objects.link(twin)
    twin.seawater.wind_speed = 15.0
    assert sea.seawater.wind_speed == 15.0  # the original's panel shows what its waves are
    assert np.array_equal(sea_object.evaluated_positions(sea), sea_object.evaluated_positions(twin))
    fresh = make_sea(scene, replace(BASE, wind_speed=15.0))
    assert np.allclose(sea_object.evaluated_positions(sea), sea_object.evaluated_positions(fresh), atol=1e-5)
