"""An HDRI world (an Environment Texture, as artists light with) is a sky the sea's material copies
(look/sky_below.py), as a constant colour and a Sky Texture are: EEVEE shows it bent through
Snell's window from under the water, through the world's own Mapping of the view direction (the
test HDRI: tests/world_copy.py), and from above takes its share of a low mirror from it.
"""

import math

import numpy as np
import pytest
from world_copy import HDRI_ROTATION, hdri_world, shown_sky, write_hdri

from seawater_addon.blender.batch import render_setup, renderer, scene_build, session
from seawater_addon.blender.look import images, shading, sky_below
from seawater_addon.core import agreement
from seawater_addon.core.scene_file import load_scene, parse_scene

SIZE = 72
UNDER_WATER = {  # test_underwater's: 3 m under a calm sea, looking straight up, no sun
    "camera": {"location": [0.0, 0.0, -3.0], "look_at": [0.0, 0.001, 0.0], "lens": 10.0},
    "sun": {"elevation": 60.0, "azimuth": 0.0, "strength": 0.0},
    "sky": {"type": "COLOR", "color": [1.0, 1.0, 1.0], "strength": 1.0},  # replaced by the HDRI
    "sea": {"extent": "PATCH", "size": 400.0, "resolution": 8, "waves": 1, "wind_speed": 0.0},
    "shading": {"specular": False, "normal_map": False},
    "render": {"resolution": [SIZE, SIZE], "format": "EXR"},
}


@pytest.fixture(scope="module")
def hdri(tmp_path_factory):
    return write_hdri(tmp_path_factory.mktemp("hdri") / "sky.exr")


def test_the_sea_copies_an_hdri_world_with_its_mapping_and_follows_its_edits(scene, hdri):
    """Add Sea under an HDRI world: the material's copy is an Environment Texture of the same image
    through a Mapping of the same rotation, follows an edit of the rotation, and goes (EEVEE's own
    refraction and trace) when the texture reads anything but the view direction."""
    import bpy

    world, env, mapping = hdri_world(hdri)
    scene.world = world
    assert bpy.ops.seawater.add_sea(extent="PATCH", resolution=16, waves=4) == {"FINISHED"}
    material = bpy.context.active_object.active_material
    nt = material.node_tree

    try:
        sky = shown_sky(material)
        assert sky.bl_idname == "ShaderNodeTexEnvironment" and sky.image == env.image
        copy = nt.nodes[sky_below.MAPPING]
        assert shading.input_socket(sky, "Vector").links[0].from_node == copy
        assert tuple(copy.inputs["Rotation"].default_value) == pytest.approx((0.0, 0.0, math.radians(HDRI_ROTATION)))
        assert nt.nodes[sky_below.EMISSION].inputs["Strength"].default_value == 2.0
        mapping.inputs["Rotation"].default_value = (0.0, 0.0, 0.5)
        env.projection = "MIRROR_BALL"
        assert shown_sky(material).projection == "MIRROR_BALL"
        # An image sequence plays the same frames in the copy (the Image Texture panel's settings).
        env.image_user.frame_duration, env.image_user.frame_offset = 48, 3
        env.image_user.use_cyclic = env.image_user.use_auto_refresh = True
        played = shown_sky(material).image_user
        assert (played.frame_duration, played.frame_offset, played.use_cyclic, played.use_auto_refresh) == (
            48,
            3,
            True,
            True,
        )
        assert tuple(copy.inputs["Rotation"].default_value) == pytest.approx((0.0, 0.0, 0.5))
        # The texture on the view direction itself: a Mapping of none, a point unmoved.
        world.node_tree.links.remove(env.inputs["Vector"].links[0])
        assert shown_sky(material).bl_idname == "ShaderNodeTexEnvironment"
        assert tuple(copy.inputs["Rotation"].default_value) == (0.0, 0.0, 0.0)
        assert tuple(copy.inputs["Scale"].default_value) == (1.0, 1.0, 1.0)
        # The Mapping fed by the object's coordinates: not a direction the material can copy.
        coords = next(n for n in world.node_tree.nodes if n.bl_idname == "ShaderNodeTexCoord")
        world.node_tree.links.new(mapping.outputs["Vector"], env.inputs["Vector"])
        world.node_tree.links.new(coords.outputs["Object"], mapping.inputs["Vector"])
        assert shown_sky(material) is None
        world.node_tree.links.new(coords.outputs["Generated"], mapping.inputs["Vector"])
        assert shown_sky(material) is not None
        # A rotation driven by a node: not copied either.
        value = world.node_tree.nodes.new("ShaderNodeCombineXYZ")
        world.node_tree.links.new(value.outputs[0], mapping.inputs["Rotation"])
        assert shown_sky(material) is None
    finally:
        bpy.data.worlds.remove(world)


def _under_water(engine, world, tmp_path):
    """The view from under the water lit by ``world`` alone; each pixel's angle from the zenith
    and which way round it looks."""
    samples = 16 if engine == "CYCLES" else 4
    spec = {**UNDER_WATER, "render": {**UNDER_WATER["render"], "engine": engine, "samples": samples}}
    scene = scene_build.build_scene(parse_scene(spec))
    session.make_current(scene)
    scene.world = world
    sea = next(o for o in scene.objects if shading.surface_node(o.active_material) is not None)
    assert sky_below.show_sky(sea.active_material, world)
    path = tmp_path / f"{engine}.exr"
    renderer.render_still(scene, path)
    img = images.read_image(path)[..., :3]
    f = 0.5 / math.tan(scene.camera.data.angle / 2.0)
    j, i = np.mgrid[0:SIZE, 0:SIZE]
    x, y = (i + 0.5) / SIZE - 0.5, (j + 0.5) / SIZE - 0.5
    return img, np.degrees(np.arctan(np.hypot(x, y) / f)), np.degrees(np.arctan2(y, x))


@pytest.mark.render
def test_eevee_shows_an_hdri_bent_through_the_window_with_its_rotation_as_cycles_does(tmp_path, hdri):
    """Per 8-degree ring of Snell's window and per quarter of the sky around it, EEVEE's mean colour
    is Cycles' within 0.03 (measured within 0.006 on 5.2). Measured the ways it can go wrong: unbent
    (EEVEE's own refraction of a thin surface, as before the copy of an HDRI) the outer ring was
    0.26 where Cycles' bent rays see the bright horizon, 0.49; with the copy unrotated, the red
    side's red-to-blue ratio and the blue side's trade places (0.245 and 0.133)."""
    import bpy

    world, _env, _mapping = hdri_world(hdri)
    try:
        cells = {}
        for engine in ("CYCLES", "EEVEE"):
            img, angle, around = _under_water(engine, world, tmp_path)
            quarter = np.floor((around + 180.0) / 90.0) % 4
            cells[engine] = np.array(
                [
                    [img[(angle >= a) & (angle < a + 8.0) & (quarter == q)].mean(0) for q in range(4)]
                    for a in range(0, 48, 8)
                ]
            )
    finally:
        bpy.data.worlds.remove(world)
    c, e = cells["CYCLES"], cells["EEVEE"]
    print("Cycles", c.round(3).tolist(), "EEVEE", e.round(3).tolist(), "apart", np.abs(e - c).max())
    assert c[-1].mean() > 1.5 * c[0].mean()  # Cycles bends: the window's edge is the bright horizon
    red_over_blue = c[..., 0] / c[..., 2]  # the water takes most of the red: the halves' ratio shows
    assert (red_over_blue.max(1) / red_over_blue.min(1)).min() > 1.3  # per ring, one side to the other
    np.testing.assert_allclose(e, c, atol=0.03)


@pytest.mark.render
@pytest.mark.slow
def test_eevee_s_share_of_a_low_mirror_from_an_hdri_brings_it_to_cycles(root, tmp_path, hdri, monkeypatch):
    """The default scene under the rotated HDRI at 320x180 (EEVEE 16 / Cycles 16, as
    test_engines_agree's middle distance): EEVEE's share of a low mirror from its copy of the
    world, below the horizon as a calm sea reflects the sky (Cycles' rays meet more sea there, not
    the HDRI's ground), puts it inside the bound and nearer Cycles than its trace alone. Measured:
    0.0090 / 0.5 % of blocks on 5.2, 5.0 and 4.5; the trace alone 0.0095 / 1.5 % (1.7 % on 5.0 and
    4.5); the copy as the world shows it below the horizon (its dark ground, as session 26 copied an
    unmirrored world) 3.1 % with Cycles at 32 samples."""
    import bpy

    scene = scene_build.build_scene(load_scene(root / "sample_scenes" / "default.toml"))
    world, _env, _mapping = hdri_world(hdri)
    px = {}
    try:
        scene.world = world
        sea = next(o for o in scene.objects if shading.surface_node(o.active_material) is not None)
        assert sky_below.show_sky(sea.active_material, world)
        for tag, engine in (("CYCLES", "CYCLES"), ("EEVEE", "EEVEE"), ("trace alone", "EEVEE")):
            if tag == "trace alone":
                sky_below.show_sky(sea.active_material, None)
                monkeypatch.setattr(sky_below, "show_sky", lambda *_: True)  # the handler would copy it back
            render_setup.configure(scene, engine, samples=16, resolution=(320, 180), deterministic=True)
            path = tmp_path / f"{tag}.png"
            renderer.render_still(scene, path)
            px[tag] = images.read_image(path)
    finally:
        bpy.data.scenes.remove(scene)
        bpy.data.worlds.remove(world)
    shared, alone = (agreement.agreement(px[tag], px["CYCLES"]) for tag in ("EEVEE", "trace alone"))
    print(f"EEVEE vs Cycles under an HDRI at 320x180: {shared}; the trace alone: {alone}")
    assert shared.within, shared
    assert shared.block_share < 0.5 * alone.block_share
