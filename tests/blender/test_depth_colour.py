"""Depth colour: Cycles absorbs in a volume along the real ray path, EEVEE at the surface; on a
flat sea over a white floor both follow Beer-Lambert and agree with each other."""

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
    for colours in (cycles, eevee):
        # depth to depth, each channel dims by exp(-a * extra depth) (straight down and back up
        # through the flat surface: only the view path is in the water's volume)
        for i in (1, 2):
            want = np.exp(-PURE_WATER * (DEPTHS[i] - DEPTHS[0]))
            assert np.allclose(colours[i] / colours[0], want, rtol=0.05, atol=0.002), (colours[i] / colours[0], want)
    assert cycles[2, 0] < 0.1 * cycles[0, 0] and cycles[2, 2] > 0.8 * cycles[0, 2]  # 10 m: red is gone
    # the EEVEE approximation against the Cycles volume: within 3% at every depth and channel
    # (or 0.002 where the floor is nearly black)
    assert np.allclose(eevee, cycles, rtol=0.03, atol=0.002), (eevee, cycles)
    reliability("depths compared, EEVEE surface approximation vs Cycles volume (3 channels)", len(DEPTHS))
