"""The sun as a link (Scene.seawater.sun): the artist's Add Sea follows the scene's sun, its
direction, strength and colour; no sun means no highlight; the lamp's own specular is never
counted twice."""

import math

import bpy
import pytest
from mathutils import Vector

from seawater_addon.blender.look import shading
from seawater_addon.blender.sea import sun_link


@pytest.fixture
def linked(scene):
    scene.seawater.sun = None
    yield scene
    scene.seawater.sun = None


def new_sun(scene, name="Key Sun", energy=5.0, rotation=(0.6, 0.3, 2.1)):
    data = bpy.data.lights.new(name, "SUN")
    data.energy = energy
    sun = bpy.data.objects.new(name, data)
    sun.rotation_euler = rotation
    scene.collection.objects.link(sun)
    return sun


def highlight(obj):
    """What the sea material's highlight uses after the drivers ran: direction and irradiance."""
    bpy.context.view_layer.update()
    node = shading.surface_node(obj.active_material)
    return Vector(node.inputs["Sun Direction"].default_value), node.inputs["Sun Irradiance"].default_value


def angle_deg(a, b):
    return math.degrees(a.normalized().angle(b.normalized()))


def add_sea():
    assert bpy.ops.seawater.add_sea(extent="PATCH", resolution=16, waves=4) == {"FINISHED"}
    return bpy.context.active_object


def test_add_sea_follows_a_rotated_sun_of_strength_5_also_when_it_moves(linked):
    sun = new_sun(linked)
    bpy.context.view_layer.objects.active = sun  # the artist's pick among the scene's suns
    sea = add_sea()
    assert linked.seawater.sun == sun
    direction, irradiance = highlight(sea)
    assert angle_deg(direction, sun.matrix_world.col[2].xyz) < 1.0  # the sun's +Z points at the sun
    assert irradiance == pytest.approx(5.0)
    sun.rotation_euler = (0.2, -0.5, 0.4)
    sun.data.energy = 2.5
    direction, irradiance = highlight(sea)
    assert angle_deg(direction, sun.matrix_world.col[2].xyz) < 1.0
    assert irradiance == pytest.approx(2.5)
    assert not sun.visible_glossy and sun.data.specular_factor == 0.0  # counted once, by the sea
    assert not sun.visible_transmission  # under the water: by shadow rays, not again through refraction


def test_add_sea_without_a_sun_adds_one_and_links_it(linked):
    for o in [o for o in linked.objects if sun_link.is_sun(o)]:
        linked.collection.objects.unlink(o)
    sea = add_sea()
    sun = linked.seawater.sun
    assert sun_link.is_sun(sun) and sun.name in linked.objects
    _direction, irradiance = highlight(sea)
    assert irradiance == pytest.approx(sun.data.energy) and irradiance > 0


def test_the_link_survives_a_rename_and_deleting_the_sun_turns_the_highlight_off(linked):
    sun = new_sun(linked)
    bpy.context.view_layer.objects.active = sun
    sea = add_sea()
    sun.name = "Renamed Sun"
    assert highlight(sea)[1] == pytest.approx(5.0)
    bpy.data.objects.remove(sun)
    _direction, irradiance = highlight(sea)  # the depsgraph handler notices the sun is gone
    assert irradiance == 0.0 and linked.seawater.sun is None
    node = shading.surface_node(sea.active_material)
    assert not any(fc.data_path.startswith(f'nodes["{node.name}"].inputs') for fc in _drivers(sea.active_material))


def test_linking_another_sun_gives_the_first_its_specular_back(linked):
    first = new_sun(linked, "First")
    bpy.context.view_layer.objects.active = first
    sea = add_sea()
    second = new_sun(linked, "Second", energy=3.0)
    linked.seawater.sun = second
    assert highlight(sea)[1] == pytest.approx(3.0)
    assert first.visible_glossy and first.data.specular_factor == 1.0 and first.visible_transmission
    assert not second.visible_glossy and not second.visible_transmission


def test_a_material_made_without_a_sun_has_no_highlight():
    mat = shading.sea_material()
    try:
        assert shading.surface_node(mat).inputs["Sun Irradiance"].default_value == 0.0  # no phantom zenith sun
    finally:
        bpy.data.materials.remove(mat)


def _drivers(material):
    ad = material.node_tree.animation_data
    return list(ad.drivers) if ad else []
