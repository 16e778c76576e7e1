"""Caustics on the floor of a built scene: energy, motion, and the sun's direction."""

import json

import bpy
import numpy as np
import pytest
from mathutils import Vector

from seawater_addon.blender.batch import scene_build, session
from seawater_addon.blender.look import floor as floor_look
from seawater_addon.blender.look import shading
from seawater_addon.blender.sea import caustics_floor
from seawater_addon.core.scene_file import parse_scene

SPEC = {
    "sea": {"resolution": 64, "size": 100.0, "max_wavelength": 50.0, "wind_speed": 5.0},
    "floor": {"enabled": True, "depth": 3.0, "caustics": True, "caustics_tile": 8.0, "caustics_size": 64},
    "sun": {"elevation": 70.0},
}


@pytest.fixture
def built():
    spec = parse_scene(SPEC, "c.toml")
    scene = scene_build.build_scene(spec)
    floor = next(o for o in scene.objects if caustics_floor.KEY in o)
    yield scene, floor
    bpy.data.scenes.remove(scene)


def pixels(floor):
    img = bpy.data.images[json.loads(floor[caustics_floor.KEY])["image"]]
    px = np.empty(len(img.pixels), np.float32)
    img.pixels.foreach_get(px)
    return px.reshape(img.size[1], img.size[0], 4)[..., :3]


def test_floor_caustics_conserve_the_transmitted_flux_and_move(built):
    scene, floor = built
    rgb = pixels(floor).copy()
    _sea, ior, _absorption = caustics_floor.sea_inputs(floor)  # what its sea has now
    # the focusing only, the same in every channel: the floor's material adds the water's colour
    assert np.array_equal(rgb, np.repeat(rgb[..., :1], 3, axis=-1))
    a = rgb[..., 0]
    sun = np.array(caustics_floor._world(scene.seawater.sun).col[2][:3])  # the scene's linked sun
    assert sun[2] == pytest.approx(np.sin(np.radians(70.0)), abs=1e-6)
    assert a.std() > 0.02
    # Hand-derived: the floor gets the flux through the mean plane less Schlick's reflected share at
    # cos_i = sin(70 degrees) (a periodic surface passes its mean plane's flux; see test_caustics.py)
    f0 = ((ior - 1.0) / (ior + 1.0)) ** 2
    assert a.mean() == pytest.approx(1.0 - (f0 + (1.0 - f0) * (1.0 - sun[2]) ** 5), rel=0.01)
    scene.frame_set(20)  # the frame-change handler refreshes the pattern
    assert np.abs(pixels(floor)[..., 0] - a).mean() > 0.01  # the pattern moved with the waves


def test_the_floor_follows_its_sea_and_the_suns_link(built):
    scene, floor = built
    sea = floor.seawater.caustics_of
    assert sea.seawater.is_sea
    before = pixels(floor).copy()
    sea.seawater.wind_speed = 9.0  # an edit of the sea reaches its floor on the next frame
    scene.frame_set(scene.frame_current)
    assert np.abs(pixels(floor) - before).mean() > 1e-3
    scene.seawater.sun.name = "Renamed Sun"  # a link, not a name
    scene.frame_set(scene.frame_current + 1)
    assert pixels(floor).max() > 0.1


def test_floor_material_multiplies_albedo_by_the_caustics(built):
    _scene, floor = built
    nt = floor.active_material.node_tree
    tex = nt.nodes["Caustics"]
    assert tex.image is not None and tex.extension == "REPEAT" and tex.interpolation == "Closest"
    links = {(l.from_node.name, l.to_node.name, l.to_socket.name) for l in nt.links}
    # focusing (read bilinearly by hand, node_groups.texel_taps) x albedo x the way down
    assert ("Caustics Bilinear", "SeaWater Floor", "Caustics") in links
    assert ("SeaWater Floor", "Principled BSDF", "Base Color") in links


def test_the_floor_takes_its_water_and_sun_from_the_links():
    """The floor's sun's way down follows edits of the sea's water, the sea's height and the
    linked sun, and a newly linked sun, through drivers (no Python per frame)."""
    scene = scene_build.build_scene(parse_scene(SPEC, "c.toml"))
    session.make_current(scene)  # drivers write back to the data of the window's scene
    floor = next(o for o in scene.objects if caustics_floor.KEY in o)
    sea = floor.seawater.caustics_of
    water = shading.surface_node(sea.active_material).inputs
    node = floor_look.floor_node(floor.active_material)
    water["IOR"].default_value = 1.5
    water["Absorption"].default_value = (0.2, 0.1, 0.05)
    sea.location.z = 0.5
    sun = scene.seawater.sun
    sun.rotation_euler = (0.3, 0.2, 1.0)
    bpy.context.view_layer.update()
    assert node.inputs["IOR"].default_value == pytest.approx(1.5)
    assert tuple(node.inputs["Absorption"].default_value) == pytest.approx((0.2, 0.1, 0.05))
    assert node.inputs["Water Level"].default_value == pytest.approx(0.5)
    assert Vector(node.inputs["Sun Direction"].default_value).angle(sun.matrix_world.col[2].xyz) < 1e-4
    other = bpy.data.objects.new("Other Sun", bpy.data.lights.new("Other Sun", "SUN"))
    other.rotation_euler = (-0.4, 0.1, 0.0)
    scene.collection.objects.link(other)
    scene.seawater.sun = other  # the Lighting panel's pick
    bpy.context.view_layer.update()
    assert Vector(node.inputs["Sun Direction"].default_value).angle(other.matrix_world.col[2].xyz) < 1e-4


def test_a_baked_sequence_moves_the_floor_the_sea_shows_in_eevee_too(built, tmp_path):
    """EEVEE sees the floor through the water by the sea material's own lookup of the caustics
    (look/floor.show_floor): a baked sequence must drive it frame by frame as it drives the
    floor's, or a farm's EEVEE frames show the first frame's caustics throughout."""
    scene, floor = built
    scene.frame_start, scene.frame_end = 1, 3
    caustics_floor.bake_sequence(scene, tmp_path)
    img = bpy.data.images[json.loads(floor[caustics_floor.KEY])["image"]]
    sea = next(o for o in scene.objects if o.seawater.is_sea)
    readers = {
        mat.name: [n for n in mat.node_tree.nodes if n.bl_idname == "ShaderNodeTexImage" and n.image == img]
        for mat in (floor.active_material, sea.active_material)
    }
    assert all(readers.values()), readers  # both materials read the caustics
    for nodes in readers.values():
        for node in nodes:
            iu = node.image_user
            assert (iu.frame_start, iu.frame_offset, iu.frame_duration) == (1, 0, 3), node.name
            assert iu.use_auto_refresh and not iu.use_cyclic, node.name


def _source(socket):
    return socket.links[0].from_socket if socket.is_linked else None


def _hit_reads_the_surface_s_normal(material):
    from seawater_addon.node_library import node_groups

    group, hit = shading.surface_node(material), material.node_tree.nodes[node_groups.floor.HIT_NAME]
    for name in node_groups.surface.NORMAL_INPUTS:
        assert _source(hit.inputs[name]) == _source(group.inputs[name]), name
        if not group.inputs[name].is_linked:
            assert tuple(np.atleast_1d(hit.inputs[name].default_value)) == pytest.approx(
                tuple(np.atleast_1d(group.inputs[name].default_value))
            ), name
    return group, hit


def test_the_floor_eevee_shows_is_refracted_by_the_surface_s_own_normal(built):
    """The sea material's floor hit (look/floor.show_floor) is fed what the surface group's normal
    is made of; Use Normal Map, which the panel and presets edit, is one Value node both read."""
    from seawater_addon.blender.ui import ops_presets

    scene, _floor = built
    sea = next(o for o in scene.objects if o.seawater.is_sea)
    material = sea.active_material
    group, hit = _hit_reads_the_surface_s_normal(material)
    assert _source(group.inputs["Normal"]).node.name == "Detail Normal Map"
    switch = shading.setting_socket(group, "Use Normal Map")
    assert switch.node.name == shading.MAP_SWITCH and switch.default_value == 1.0
    shading.apply_shading(material, {"normal_map": False}, only=("normal_map",))
    assert switch.default_value == 0.0 and _source(hit.inputs["Use Normal Map"]) == switch
    lines = ops_presets.preset_lines(sea)
    assert "setting('Use Normal Map').default_value = 0.0" in lines
    switch.default_value = 1.0
    with bpy.context.temp_override(active_object=sea):
        exec(lines, {"bpy": bpy})  # what a saved preset runs
    assert switch.default_value == 0.0


def test_a_sea_material_from_before_gets_the_new_floor_lookup(built):
    """Made before: one Linear lookup of the caustics (mipmapped by EEVEE) and a floor hit along
    the geometry's normal. The next derive gives it what new ones have."""
    from seawater_addon.blender.sea import derive

    scene, _floor = built
    sea = next(o for o in scene.objects if o.seawater.is_sea)
    nt = sea.active_material.node_tree
    target = nt.nodes[floor_look.CAUSTICS_BLEND].outputs["Color"].links[0].to_socket
    source = nt.nodes[floor_look.CAUSTICS_TAPS].inputs["Vector"].links[0].from_socket
    image = nt.nodes[floor_look.CAUSTICS].image
    for node in [n for n in nt.nodes if n.name.startswith(floor_look.CAUSTICS)]:
        nt.nodes.remove(node)
    old = nt.nodes.new("ShaderNodeTexImage")
    old.name, old.image = floor_look.CAUSTICS, image
    nt.links.new(source, old.inputs["Vector"])
    nt.links.new(old.outputs["Color"], target)
    hit = nt.nodes["SeaWater Floor Hit"]
    for socket in hit.inputs:
        for link in list(socket.links):
            if socket.name != "Floor Level":
                nt.links.remove(link)
    assert derive.update_sea(sea, scene)
    assert nt.nodes[floor_look.CAUSTICS].interpolation == "Closest"
    assert nt.nodes[floor_look.CAUSTICS_BLEND].outputs["Color"].links[0].to_socket == target
    taps = [n for n in nt.nodes if n.bl_idname == "ShaderNodeTexImage" and n.name.startswith(floor_look.CAUSTICS)]
    assert len(taps) == 4 and all(n.image == image and n.interpolation == "Closest" for n in taps)
    _hit_reads_the_surface_s_normal(sea.active_material)
