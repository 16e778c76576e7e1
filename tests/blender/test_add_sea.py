"""Add Sea as an artist presses it: at the 3D cursor, with the preview EEVEE needs turned on."""

import bpy
import pytest


@pytest.fixture
def artist_scene(scene):
    before = (tuple(scene.cursor.location), scene.eevee.use_raytracing)
    yield scene
    scene.cursor.location, scene.eevee.use_raytracing = before
    scene.seawater.sun = None


def test_add_sea_lands_at_the_3d_cursor(artist_scene):
    artist_scene.cursor.location = (12.0, -3.0, 1.5)
    assert bpy.ops.seawater.add_sea(extent="PATCH", resolution=16, waves=4) == {"FINISHED"}
    assert tuple(bpy.context.active_object.location) == (12.0, -3.0, 1.5)


def test_add_sea_turns_on_what_the_eevee_preview_needs(artist_scene):
    # Without ray tracing EEVEE shows no reflections or refraction on the sea (Cycles does).
    artist_scene.eevee.use_raytracing = False
    assert bpy.ops.seawater.add_sea(extent="PATCH", resolution=16, waves=4) == {"FINISHED"}
    assert artist_scene.eevee.use_raytracing
    assert artist_scene.eevee.ray_tracing_options.screen_trace_thickness == pytest.approx(2.0)
    assert artist_scene.eevee.ray_tracing_options.screen_trace_quality == 0.0  # the far sea's reflection


def test_add_sea_says_what_it_turned_on_and_which_sun_it_follows(artist_scene, capfd):
    for o in [o for o in artist_scene.objects if o.type == "LIGHT" and o.data.type == "SUN"]:
        artist_scene.collection.objects.unlink(o)
    artist_scene.eevee.use_raytracing = False
    assert bpy.ops.seawater.add_sea(extent="PATCH", resolution=16, waves=4) == {"FINISHED"}
    out = capfd.readouterr()
    said = out.out + out.err
    assert "added the sun" in said and "turned on EEVEE ray tracing" in said, said


def test_a_renamed_modifier_still_makes_a_sea(artist_scene):
    assert bpy.ops.seawater.add_sea(extent="PATCH", resolution=16, waves=4) == {"FINISHED"}
    sea = bpy.context.active_object
    sea.modifiers[0].name = "My Ocean"
    sea.seawater.wind_speed = 12.0  # the edit still reaches the sea
    assert sea.seawater.error == ""
    assert bpy.ops.seawater.update_sea.poll()


def test_a_material_assigned_to_the_seas_slot_is_the_one_it_renders_with(artist_scene):
    from seawater_addon.blender.sea import sea_object

    assert bpy.ops.seawater.add_sea(extent="PATCH", resolution=16, waves=4) == {"FINISHED"}
    sea = bpy.context.active_object
    other = bpy.data.materials.new("Artist's Water")
    sea.material_slots[0].material = other  # the Material panel's slot
    bpy.context.view_layer.update()
    assert sea_object.modifier_material(sea) == other
    mesh = sea.evaluated_get(bpy.context.evaluated_depsgraph_get()).data
    assert mesh.materials[mesh.polygons[0].material_index].name == other.name  # the grid's faces carry it
