"""Depth colour: Cycles absorbs the view's way up in a volume along the real ray path, EEVEE at the
surface, and in both the floor's material absorbs the sun's way down; on a flat sea over a white
floor both follow the two-way Beer-Lambert law and agree with each other."""

import numpy as np
import pytest

from seawater_addon.blender.batch import renderer, scene_build, session
from seawater_addon.blender.look import images, shading
from seawater_addon.core.scene_file import parse_scene

pytestmark = pytest.mark.slow

# Pure water (Pope & Fry 1997) at 650, 550 and 450 nm, per metre.
PURE_WATER = np.array([0.340, 0.0565, 0.0092])
DEPTHS = (1.0, 3.0, 10.0)
SCENE = {
    "camera": {"location": [0.0, 0.0, 10.0], "look_at": [0.0, 0.001, 0.0], "lens": 50.0},
    "sun": {"elevation": 89.0, "azimuth": 0.0, "strength": 3.0},
    "sky": {"type": "COLOR", "color": [0.0, 0.0, 0.0], "strength": 0.0},
    "sea": {"size": 40.0, "resolution": 8, "waves": 1, "wind_speed": 0.0},
    "shading": {
        "absorption": PURE_WATER.tolist(),
        "water_color": [0.0, 0.0, 0.0],
        "specular": False,
        "normal_map": False,
    },
    "floor": {"enabled": True, "depth": DEPTHS[0], "caustics": False, "color": [0.8, 0.8, 0.8]},
    "render": {"resolution": [16, 16], "samples": 16, "format": "EXR"},
}


def floor_colour(engine, tmp_path, samples):
    render = {**SCENE["render"], "engine": engine, "samples": samples}
    scene = scene_build.build_scene(parse_scene({**SCENE, "render": render}))
    session.make_current(scene)
    sea = next(o for o in scene.objects if o.seawater.is_sea)
    floor = next(o for o in scene.objects if o.type == "MESH" and not o.seawater.is_sea)
    out = []
    for d in DEPTHS:  # one scene, the floor moved: EEVEE compiles its shaders once
        floor.location.z = -d
        shading.surface_node(sea.active_material).inputs["Floor Depth"].default_value = d
        path = tmp_path / f"{engine}_{d}.exr"
        renderer.render_still(scene, path)
        out.append(images.read_image(path)[4:12, 4:12, :3].reshape(-1, 3).mean(0))
    return np.array(out)


def test_depth_colour_follows_beer_lambert_in_both_engines(tmp_path, reliability):
    cycles = floor_colour("CYCLES", tmp_path, 16)
    eevee = floor_colour("EEVEE", tmp_path, 2)  # a flat, still scene: EEVEE converges at once
    # The two-way law, hand-derived: the sun 89 degrees up refracts to sin(theta_t) = cos(89) / n,
    # the camera looks straight down; an extra depth dd costs exp(-a dd / cos(theta_t)) on the
    # sun's way down and exp(-a dd) on the view's way up.
    cos_t = np.sqrt(1.0 - (np.cos(np.radians(89.0)) / 1.333) ** 2)
    for colours in (cycles, eevee):
        for i in (1, 2):
            dd = DEPTHS[i] - DEPTHS[0]
            want = np.exp(-PURE_WATER * dd * (1.0 / cos_t + 1.0))
            # atol: red at 10 m keeps 0.0022 of the 1 m floor, which Blender 4.5 renders as 0
            assert np.allclose(colours[i] / colours[0], want, rtol=0.05, atol=0.003), (colours[i] / colours[0], want)
    assert cycles[2, 0] < 0.1 * cycles[0, 0] and cycles[2, 2] > 0.8 * cycles[0, 2]  # 10 m: red is gone
    # the EEVEE approximation against the Cycles volume: within 5% at every depth and channel
    # (or 0.002 where the floor is nearly black). EEVEE's refracted floor is quantised: the ratio of
    # the floor seen through the water to the floor seen bare jumps between 0.929 and 0.966 in blue
    # (1.5% in green) as the sun's strength goes from 2.6 to 3.6, where Cycles' is 0.966 throughout.
    assert np.allclose(eevee, cycles, rtol=0.05, atol=0.002), (eevee, cycles)
    reliability("depths compared, EEVEE surface approximation vs Cycles volume (3 channels)", len(DEPTHS))


def test_an_automatic_floor_depth_is_the_seas_depth(tmp_path):
    """Floor Depth 0 puts the EEVEE floor at the sea's own depth: as bright as the floor set
    explicitly to that depth, and brighter in red than at the default sea's 200 m."""
    render = {**SCENE["render"], "engine": "EEVEE", "samples": 2}
    scene = scene_build.build_scene(parse_scene({**SCENE, "render": render}))
    session.make_current(scene)
    sea = next(o for o in scene.objects if o.seawater.is_sea)
    inputs = shading.surface_node(sea.active_material).inputs

    def colour(name):
        renderer.render_still(scene, tmp_path / f"{name}.exr")
        return images.read_image(tmp_path / f"{name}.exr")[4:12, 4:12, :3].reshape(-1, 3).mean(0)

    inputs["Floor Depth"].default_value = 3.0
    explicit = colour("explicit")
    inputs["Floor Depth"].default_value = 0.0
    sea.seawater.depth = 3.0  # the panel's edit reaches the shader
    assert np.allclose(colour("automatic"), explicit, rtol=1e-3, atol=1e-5)
    sea.seawater.depth = 200.0
    deep = colour("deep")
    assert deep[0] < 0.01 * explicit[0], (deep, explicit)  # red: exp(-0.34 x 197 m) more absorbed


# A horizon sea seen 50 km from the origin: its bottom must follow the camera (its levels reach
# 12.4 km from 10 m up), or Cycles sees the sky through the water there.
@pytest.mark.parametrize(
    ("engine", "extent", "x"), [("CYCLES", "PATCH", 0.0), ("EEVEE", "PATCH", 0.0), ("CYCLES", "HORIZON", 5e4)]
)
def test_deep_water_shows_no_world_through_it(tmp_path, engine, extent, x):
    """A flat sea 200 m deep under a uniform white sky of radiance 1, seen at 45 degrees, with
    reflection and highlight off: what comes up through 200 m of water is nothing (blue, the least
    absorbed: exp(-0.03 x 200 / 0.82) < 1e-3), so the sea shows the water body alone, a diffuse
    lobe of albedo c (the water colour) under a sky of radiance 1: c. Cycles showed the white sky
    through it (measured 1.02, 1.12, 1.16; c + (1 - F) = 0.99 in red): the sea is an open
    surface, and a refracted ray that left its volume without meeting anything reached the world
    unabsorbed (the black bottom that closes the water now stops it: node_groups.sea._bottom)."""
    water = np.array([0.02, 0.12, 0.16])
    spec = {
        "camera": {"location": [x, -10.0, 10.0], "look_at": [x, 0.0, 0.0], "lens": 100.0},
        "sun": {"elevation": 60.0, "azimuth": 0.0, "strength": 0.0},
        "sky": {"type": "COLOR", "color": [1.0, 1.0, 1.0], "strength": 1.0},
        "sea": {"extent": extent, "size": 400.0, "resolution": 8, "waves": 1, "wind_speed": 0.0, "depth": 200.0},
        "shading": {"reflection": False, "specular": False, "normal_map": False, "water_color": water.tolist()},
        "render": {
            "resolution": [16, 16],
            "samples": 16 if engine == "CYCLES" else 4,
            "format": "EXR",
            "engine": engine,
        },
    }
    scene = scene_build.build_scene(parse_scene(spec))
    session.make_current(scene)
    path = tmp_path / f"{engine}.exr"
    renderer.render_still(scene, path)
    np.testing.assert_allclose(images.read_image(path)[..., :3].mean((0, 1)), water, rtol=0.1, atol=0.004)


@pytest.mark.parametrize(("engine", "samples"), [("CYCLES", 256), ("EEVEE", 4)])
def test_a_floor_under_the_water_is_lit_by_the_sky_through_the_surface(tmp_path, engine, samples):
    """A flat sea over a floor 2.5 m down, under a uniform white sky of radiance 1 and no sun,
    seen straight down, reflection off. By hand: the sky reaches the floor squeezed into Snell's
    window and through Schlick's Fresnel, irradiance pi k with k = (1 - F0)(20/21)/n^2 = 0.525
    (optics.sky_through_surface; Cycles keeps radiance across the surface: no n^2 gain); the floor
    of albedo 0.8 carries the way down (exp(-a d), the floor material's), then the view's way up
    exp(-a d) and the surface (1 - F0): 0.8 k exp(-2 a d) (1 - F0) = (0.075, 0.310, 0.393).
    Measured: EEVEE (0.0745, 0.3105, 0.389); Cycles (0.082, 0.333, 0.423), its Principled floor's
    diffuse a little brighter than Lambert's seen head-on.
    Cycles showed (0.0004, 0.0041, 0.0062): a diffuse ray from the floor that refracts is a
    refractive caustic, which the batch settings turned off; EEVEE (0.142, 0.592, 0.742) lit its
    floor lobe with the whole sky."""
    n, d, albedo = 1.333, 2.5, 0.8
    f0 = ((n - 1.0) / (n + 1.0)) ** 2
    k = (1.0 - f0) * (20.0 / 21.0) / n**2
    want = albedo * k * np.exp(-2.0 * PURE_WATER * d) * (1.0 - f0)
    spec = {
        **SCENE,
        "sun": {"elevation": 89.0, "azimuth": 0.0, "strength": 0.0},
        "sky": {"type": "COLOR", "color": [1.0, 1.0, 1.0], "strength": 1.0},
        "shading": {**SCENE["shading"], "reflection": False},
        "floor": {**SCENE["floor"], "depth": d},
        "render": {**SCENE["render"], "engine": engine, "samples": samples},
    }
    scene = scene_build.build_scene(parse_scene(spec))
    session.make_current(scene)
    path = tmp_path / f"{engine}.exr"
    renderer.render_still(scene, path)
    got = images.read_image(path)[4:12, 4:12, :3].reshape(-1, 3).mean(0)
    print(f"{engine}: {got}, by hand {want}")
    np.testing.assert_allclose(got, want, rtol=0.1, atol=0.004)
