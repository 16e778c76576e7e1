"""Below the horizon a horizon sea's world is the sky a calm sea reflects (look/sky_below.py).

Measured on the world alone (a camera and the sky), Cycles: the radiance a view ray meets
at an angle below the horizon over the radiance at the same angle above it is Schlick's F at that
angle, hand-derived with F0 = ((1.333 - 1) / (1.333 + 1))^2 = 0.02037:
  10 degrees down: cos = sin(10 deg) = 0.17365, F = F0 + (1 - F0)(1 - 0.17365)^5
    = 0.02037 + 0.97963 x 0.38531 = 0.3978;
  60 degrees down: F = F0 + (1 - F0)(1 - 0.86603)^5 = 0.02041.
"""

import math
from pathlib import Path

import pytest

from seawater_addon.blender import compat
from seawater_addon.blender.batch import render_setup, renderer
from seawater_addon.blender.look import images, sky_below

pytestmark = pytest.mark.render


def _physical_sky(name):
    """A world whose Background's colour is a physical Sky Texture (no sun disc): (world, texture)."""
    world = compat.new_world(name)
    nt = world.node_tree
    tex = nt.nodes.new("ShaderNodeTexSky")
    compat.set_physical_sky(tex, 1.0, 0.25)
    tex.sun_disc = False
    nt.links.new(tex.outputs["Color"], nt.nodes["Background"].inputs["Color"])
    return world, tex


@pytest.fixture(scope="module")
def world_only():
    """A scene of a camera and a physical sky, mirrored as a horizon sea's scene file has it."""
    import bpy

    scene = bpy.data.scenes.new("sky below")
    world, tex = _physical_sky("sky below")
    sky_below.mirror_below_horizon(world.node_tree, tex, 1.333)
    scene.world = world
    cam = bpy.data.objects.new("sky below", bpy.data.cameras.new("sky below"))
    scene.collection.objects.link(cam)
    scene.camera = cam
    cam.data.lens = 2000.0  # a view one degree wide: one direction, as near as F cares
    render_setup.configure(scene, "CYCLES", samples=4, resolution=(2, 2), deterministic=True, file_format="EXR")
    yield scene
    bpy.data.scenes.remove(scene)
    bpy.data.worlds.remove(world)


def _radiance(scene, elevation_degrees, tmp_path):
    # A camera looks down its -Z: pitched about X by 90 degrees plus the elevation.
    scene.camera.rotation_mode = "XYZ"
    scene.camera.rotation_euler = (math.radians(90.0 + elevation_degrees), 0.0, math.radians(-20.0))
    path = Path(tmp_path) / f"sky_{elevation_degrees:+.0f}.exr"
    renderer.render_still(scene, path)
    return images.read_image(path)[..., :3].mean(axis=(0, 1))


@pytest.mark.parametrize(("degrees", "fresnel"), [(10.0, 0.3978), (60.0, 0.02041)])
def test_below_the_horizon_the_world_is_the_sky_times_schlick_s_f(world_only, tmp_path, degrees, fresnel):
    above = _radiance(world_only, degrees, tmp_path)
    below = _radiance(world_only, -degrees, tmp_path)
    assert (above > 1e-4).all()
    assert below / above == pytest.approx([fresnel] * 3, rel=0.01)


def test_the_sky_seen_from_under_the_water_is_still_the_sky_texture(world_only):
    """EEVEE's view from below copies the world's Sky Texture (the bent ray points up, where the
    calm sea's weight is 1), so a horizon sea's world stays one it can copy."""
    found = sky_below.world_background(world_only.world)
    assert found is not None and found[0].bl_idname == "ShaderNodeTexSky"


# The artist's path: the Lighting panel's operator mirrors the artist's own Sky Texture world with
# the active sea's IOR. At n = 1.5, F0 = (0.5 / 2.5)^2 = 0.04:
#   10 degrees down: F = 0.04 + 0.96 (1 - 0.17365)^5 = 0.04 + 0.96 x 0.38531 = 0.4099;
#   60 degrees down: F = 0.04 + 0.96 (1 - 0.86603)^5 = 0.04004.
@pytest.fixture
def artist_sky(scene):
    """The context scene with a sea of IOR 1.5 (made active) and a world of the artist's own: a
    Sky Texture into the Background, as Blender's Sky Texture tutorial has it."""
    import bpy

    from seawater_addon.blender.look import shading

    before = scene.world
    scene.world, _tex = _physical_sky("artist's sky")
    world = scene.world
    assert bpy.ops.seawater.add_sea(resolution=16, waves=4) == {"FINISHED"}
    shading.surface_node(bpy.context.active_object.active_material).inputs["IOR"].default_value = 1.5
    yield world
    scene.world = before
    bpy.data.worlds.remove(world)


def _links(nt):
    return sorted(
        (lk.from_node.name, lk.from_socket.identifier, lk.to_node.name, lk.to_socket.identifier) for lk in nt.links
    )


def _assert_mirrored_at_ior_1_5(world_only, world, tmp_path):
    """``world`` 10 and 60 degrees below the horizon is F at n = 1.5 times itself as far above,
    rendered as the world alone (the sea is in the context scene, not in world_only's)."""
    world_only.world, kept = world, world_only.world
    try:
        for degrees, fresnel in ((10.0, 0.4099), (60.0, 0.04004)):
            ratio = _radiance(world_only, -degrees, tmp_path) / _radiance(world_only, degrees, tmp_path)
            assert ratio == pytest.approx([fresnel] * 3, rel=0.01)
    finally:
        world_only.world = kept


def test_the_panel_mirrors_the_artist_s_sky_with_the_sea_s_ior(artist_sky, world_only, tmp_path):
    import bpy

    nt = artist_sky.node_tree
    plain = (_links(nt), len(nt.nodes))
    assert bpy.ops.seawater.sky_below_horizon() == {"FINISHED"}
    assert sky_below.calm_sea_ior(artist_sky) == pytest.approx(1.5)
    _assert_mirrored_at_ior_1_5(world_only, artist_sky, tmp_path)
    # Again, after an IOR edit: the index is set, nothing is built twice.
    mirrored = (_links(nt), len(nt.nodes))
    assert bpy.ops.seawater.sky_below_horizon() == {"FINISHED"}
    assert (_links(nt), len(nt.nodes)) == mirrored
    # And back: the world's own sky, wired as the artist had it.
    assert bpy.ops.seawater.sky_below_horizon(reflect=False) == {"FINISHED"}
    assert (_links(nt), len(nt.nodes)) == plain
    assert sky_below.calm_sea_ior(artist_sky) is None


def test_add_sea_points_an_artist_to_the_mirror(capfd):
    """Add Sea under a Sky Texture world says where the mirror is; it never edits the world itself."""
    import bpy

    scene = bpy.context.scene
    before, (world, _tex) = scene.world, _physical_sky("hinted sky")
    scene.world, objects = world, set(scene.objects)
    try:
        links = len(world.node_tree.links)
        assert bpy.ops.seawater.add_sea(resolution=16, waves=4) == {"FINISHED"}
        assert "Lighting > Reflect the Sky Below the Horizon" in capfd.readouterr().out
        assert len(world.node_tree.links) == links and not sky_below.is_mirrored(world)
        assert bpy.ops.seawater.sky_below_horizon() == {"FINISHED"}
        assert bpy.ops.seawater.add_sea(resolution=16, waves=4) == {"FINISHED"}
        assert "Reflect the Sky" not in capfd.readouterr().out  # mirrored already
    finally:
        for obj in set(scene.objects) - objects:
            bpy.data.objects.remove(obj)
        scene.world = before
        bpy.data.worlds.remove(world)


def test_a_plain_colour_world_is_not_mirrored(artist_sky):
    """Blender's startup world is a constant colour, the same above and below: nothing to mirror."""
    import bpy

    nt = artist_sky.node_tree
    nt.nodes.remove(next(n for n in nt.nodes if n.bl_idname == "ShaderNodeTexSky"))
    assert not bpy.ops.seawater.sky_below_horizon.poll()
    with pytest.raises(RuntimeError, match="not a Sky Texture"):
        bpy.ops.seawater.sky_below_horizon()


def test_a_mirror_from_before_its_frame_is_left_alone(artist_sky):
    """A world mirrored before the mirror kept its IOR node and frame (session 19's scene files)
    can be neither set nor undone node by node: the operator says so and changes nothing."""
    import bpy

    nt = artist_sky.node_tree
    sky_below.mirror_below_horizon(nt, next(n for n in nt.nodes if n.bl_idname == "ShaderNodeTexSky"), 1.333)
    nt.nodes.remove(nt.nodes[sky_below.CALM_SEA_IOR])
    nt.nodes.remove(nt.nodes[sky_below.CALM_SEA_FRAME])
    before = (_links(nt), len(nt.nodes))
    for reflect in (True, False):
        with pytest.raises(RuntimeError, match="older Sea Water"):
            bpy.ops.seawater.sky_below_horizon(reflect=reflect)
    assert (_links(nt), len(nt.nodes)) == before


def test_the_panel_mirrors_an_hdri_before_its_mapping_and_gives_it_back(scene, world_only, tmp_path):
    """An HDRI world set up as artists do (tests/world_copy.py: a Mapping of Texture Coordinate >
    Generated, rotated) is mirrored as a Sky Texture is: the calm sea's mirror goes in before the
    Mapping, so the HDRI 10 and 60 degrees below the horizon is F(1.5) times itself as far above it
    (the hand values above), the sea's material still copies the world, and The World's Own Sky
    wires it as the artist had it."""
    import bpy
    from world_copy import hdri_world, write_hdri

    from seawater_addon.blender.look import shading

    before, (world, env, mapping) = scene.world, hdri_world(write_hdri(Path(tmp_path) / "hdri.exr"))
    scene.world = world
    try:
        assert bpy.ops.seawater.add_sea(resolution=16, waves=4) == {"FINISHED"}
        shading.surface_node(bpy.context.active_object.active_material).inputs["IOR"].default_value = 1.5
        nt = world.node_tree
        plain = (_links(nt), len(nt.nodes))
        assert bpy.ops.seawater.sky_below_horizon() == {"FINISHED"}
        assert mapping.inputs["Vector"].links[0].from_node.name == sky_below.MIRROR
        assert sky_below.world_background(world)[0] == env
        _assert_mirrored_at_ior_1_5(world_only, world, tmp_path)
        assert bpy.ops.seawater.sky_below_horizon(reflect=False) == {"FINISHED"}
        assert (_links(nt), len(nt.nodes)) == plain
    finally:
        scene.world = before
        bpy.data.worlds.remove(world)
