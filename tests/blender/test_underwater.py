"""The view from under the water (#16 item 4): a camera 3 m below a calm sea, looking straight up
under a uniform white sky, sees Snell's window in both engines: the sky within asin(1/n) of the
zenith, attenuated by Beer-Lambert on the view ray's 3 m up, the light lost on the way replaced by
the water's own (a fog of the water colour), and outside the window total internal reflection of
the deep water, which is that colour. EEVEE and Cycles agree on the picture."""

import math

import numpy as np
import pytest
from world_copy import shown_sky

from seawater_addon.blender.batch import renderer, scene_build, session
from seawater_addon.blender.look import images
from seawater_addon.core import agreement
from seawater_addon.core.scene_file import parse_scene

pytestmark = pytest.mark.render

IOR = 1.333
DEPTH = 3.0
ABSORPTION = np.array([0.45, 0.07, 0.03])  # per metre (the default)
WATER = np.array([0.02, 0.12, 0.16])  # the water colour (the default)
SIZE = 72
SCENE = {
    "camera": {"location": [0.0, 0.0, -DEPTH], "look_at": [0.0, 0.001, 0.0], "lens": 10.0},
    "sun": {"elevation": 60.0, "azimuth": 0.0, "strength": 0.0},
    "sky": {"type": "COLOR", "color": [1.0, 1.0, 1.0], "strength": 1.0},
    "sea": {"extent": "PATCH", "size": 400.0, "resolution": 8, "waves": 1, "wind_speed": 0.0},
    "shading": {
        "specular": False,
        "normal_map": False,
        "absorption": ABSORPTION.tolist(),
        "water_color": WATER.tolist(),
    },
    "render": {"resolution": [SIZE, SIZE], "format": "EXR"},
}


def looking_up(engine, tmp_path):
    samples = 16 if engine == "CYCLES" else 4
    spec = {**SCENE, "render": {**SCENE["render"], "engine": engine, "samples": samples}}
    scene = scene_build.build_scene(parse_scene(spec))
    session.make_current(scene)
    path = tmp_path / f"{engine}.exr"
    renderer.render_still(scene, path)
    img = images.read_image(path)[..., :3]
    # Each pixel centre's angle from the camera's axis, the zenith (a pinhole: tan = r / f).
    f = 0.5 / math.tan(scene.camera.data.angle / 2.0)
    j, i = np.mgrid[0:SIZE, 0:SIZE]
    r = np.hypot((i + 0.5) / SIZE - 0.5, (j + 0.5) / SIZE - 0.5)
    return img, np.degrees(np.arctan(r / f))


def window_edge(lum, angle):
    """Where the sky gives way to the reflected deep water: half-way between the angles of the
    outermost pixel still 10% of the way from outside to inside and the innermost one below."""
    inside, outside = lum[angle < 10.0].mean(), lum[angle > 55.0].mean()
    level = outside + 0.1 * (inside - outside)
    return 0.5 * (angle[lum > level].max() + angle[lum <= level].min())


@pytest.fixture(scope="module")
def renders(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("underwater")
    return {e: looking_up(e, tmp) for e in ("CYCLES", "EEVEE")}


@pytest.mark.parametrize("engine", ["CYCLES", "EEVEE"])
def test_snell_s_window_has_the_critical_angle(renders, engine):
    img, angle = renders[engine]
    critical = math.degrees(math.asin(1.0 / IOR))  # 48.6 degrees
    edge = window_edge(img.mean(-1), angle)
    assert abs(edge - critical) < 1.0, f"{engine}: the window's edge at {edge:.2f} deg, want {critical:.2f}"


@pytest.mark.parametrize("engine", ["CYCLES", "EEVEE"])
def test_the_window_s_sky_is_absorbed_on_the_way_down(renders, engine):
    """At the zenith the white sky (radiance 1) crosses the surface at normal incidence, 1 - F0 of
    it (F0 = ((n - 1) / (n + 1))^2 = 0.0204), and 3 m of water: t = (1 - F0) exp(-a 3 m) per
    channel; the water's light fills what was lost, c (1 - t) for water colour c under a sky of
    radiance 1. Outside the window (F = 1) nothing of the sky comes through: c alone."""
    img, angle = renders[engine]
    f0 = ((IOR - 1.0) / (IOR + 1.0)) ** 2
    t = (1.0 - f0) * np.exp(-ABSORPTION * DEPTH)  # red 0.254, green 0.795, blue 0.895
    np.testing.assert_allclose(img[angle < 5.0].mean(0), t + WATER * (1.0 - t), rtol=0.04)
    np.testing.assert_allclose(img[angle > 55.0].mean(0), WATER, rtol=0.05)


def test_eevee_and_cycles_agree_under_water(renders):
    display = {e: np.clip(renders[e][0], 0.0, 1.0) ** (1.0 / 2.2) for e in renders}
    measured = agreement.agreement(display["EEVEE"], display["CYCLES"])
    assert measured.within, measured


def test_eevee_shows_a_physical_sky_bent_through_the_window_as_cycles_does(tmp_path):
    """Snell's window maps the whole sky, 0-90 degrees from the zenith in the air, into 0-48.6
    under the water. EEVEE refracts a thin surface's rays unbent, so it showed the sky 0-48.6
    degrees from the zenith there: measured here, its ring at the window's edge was 0.52 where
    Cycles' bent rays see the bright sky low over the horizon, 1.18. Per 8-degree ring of the
    window (a flat sea, a physical sky without the sun's disc), the two agree within 0.015
    (measured within 0.005) now that the material looks the sky up along the bent ray.
    The window's edge is brighter than its centre in Cycles: the bent rays are real."""
    spec = {
        **SCENE,
        "sun": {"elevation": 30.0, "azimuth": 0.0, "strength": 0.0},
        "sky": {"type": "PHYSICAL", "strength": 0.3, "aerosol_density": 1.0},
    }
    rings = {}
    for engine, samples in (("CYCLES", 16), ("EEVEE", 4)):
        scene = scene_build.build_scene(
            parse_scene({**spec, "render": {**SCENE["render"], "engine": engine, "samples": samples}})
        )
        session.make_current(scene)
        path = tmp_path / f"{engine}.exr"
        renderer.render_still(scene, path)
        f = 0.5 / math.tan(scene.camera.data.angle / 2.0)
        lum = images.read_image(path)[..., :3].mean(-1)
        j, i = np.mgrid[0:SIZE, 0:SIZE]
        angle = np.degrees(np.arctan(np.hypot((i + 0.5) / SIZE - 0.5, (j + 0.5) / SIZE - 0.5) / f))
        rings[engine] = np.array([lum[(angle >= a) & (angle < a + 8.0)].mean() for a in range(0, 48, 8)])
    print("Cycles", rings["CYCLES"].round(4), "EEVEE", rings["EEVEE"].round(4))
    assert rings["CYCLES"][-1] > 1.3 * rings["CYCLES"][0]
    np.testing.assert_allclose(rings["EEVEE"], rings["CYCLES"], atol=0.015)


def test_an_added_sea_shows_the_scene_s_world_from_below_and_follows_its_edits(scene):
    """Add Sea in a scene whose world is Blender's default (a grey Background): EEVEE's sky from
    under the water is that grey, follows an edit of it, becomes a sky texture's copy when the
    artist uses one, and goes (EEVEE's own refraction) for a world the material cannot copy."""
    import bpy

    from seawater_addon.blender import compat
    from seawater_addon.blender.look import shading, sky_below

    world = compat.new_world("Artist's world")
    scene.world = world
    bg = world.node_tree.nodes["Background"]
    bg.inputs["Color"].default_value = (0.05, 0.05, 0.05, 1.0)
    assert bpy.ops.seawater.add_sea(extent="PATCH", resolution=16, waves=4) == {"FINISHED"}
    material = bpy.context.active_object.active_material
    nt = material.node_tree

    assert tuple(shown_sky(material).outputs["Color"].default_value) == pytest.approx((0.05, 0.05, 0.05, 1.0))
    bg.inputs["Color"].default_value = (0.2, 0.3, 0.4, 1.0)
    bg.inputs["Strength"].default_value = 2.0
    assert tuple(shown_sky(material).outputs["Color"].default_value) == pytest.approx((0.2, 0.3, 0.4, 1.0))
    assert nt.nodes[sky_below.EMISSION].inputs["Strength"].default_value == 2.0
    tex = world.node_tree.nodes.new("ShaderNodeTexSky")
    tex.sun_elevation = 0.3
    world.node_tree.links.new(tex.outputs["Color"], bg.inputs["Color"])
    sky = shown_sky(material)
    assert sky.bl_idname == "ShaderNodeTexSky" and sky.sky_type == tex.sky_type
    assert sky.sun_elevation == pytest.approx(0.3) and shading.input_socket(sky, "Vector").links  # along T
    noise = world.node_tree.nodes.new("ShaderNodeTexNoise")  # not a sky the material copies
    world.node_tree.links.new(noise.outputs["Color"], bg.inputs["Color"])
    assert shown_sky(material) is None
    # Later edits that leave the sky as it is change nothing (each change recompiles EEVEE's shader).
    link = nt.nodes[shading.OUTPUTS["EEVEE"]].inputs["Surface"].links[0].as_pointer()
    noise.inputs["Scale"].default_value = 3.0
    assert shown_sky(material) is None
    assert nt.nodes[shading.OUTPUTS["EEVEE"]].inputs["Surface"].links[0].as_pointer() == link
    bpy.data.worlds.remove(world)
