"""EEVEE shows a known flat floor through the water where the refracted view ray meets it, not
where screen-space refraction gives up: rays from the bottom rows leave the frame and came back
black (the issue's dark bottom rows). Cycles traces the real rays; the two agree there."""

import numpy as np
import pytest

from seawater_addon.blender.batch import renderer, scene_build, session
from seawater_addon.blender.look import images, shading
from seawater_addon.core.scene_file import parse_scene

pytestmark = pytest.mark.slow

SCENE = {  # tropical_shallows' view, small: a shallow floor seen at a slant to the bottom row
    "camera": {"location": [0.0, -6.0, 3.0], "look_at": [0.0, 6.0, -1.5], "lens": 24.0},
    "sun": {"elevation": 60.0, "azimuth": 100.0, "strength": 4.0},
    "sky": {"strength": 0.05, "aerosol_density": 0.3},
    "sea": {
        "extent": "PATCH",
        "size": 80.0,
        "resolution": 96,
        "waves": 8,
        "wind_speed": 3.0,
        "depth": 2.5,
        "max_wavelength": 20.0,
        "seed": 4,
    },
    "shading": {"normal_map": False},
    "floor": {"enabled": True, "depth": 2.5},
    "render": {"resolution": [96, 54], "format": "EXR"},
}


def render(tmp_path, engine, samples, floor_plane=None):
    scene = scene_build.build_scene(parse_scene({**SCENE, "render": {**SCENE["render"], "engine": engine}}))
    session.make_current(scene)
    scene.cycles.samples = scene.eevee.taa_render_samples = samples
    sea = next(o for o in scene.objects if o.seawater.is_sea)
    node = shading.surface_node(sea.active_material)
    assert node.inputs["Floor Plane"].default_value == 1.0  # the scene's floor is known
    if floor_plane is not None:
        node.inputs["Floor Plane"].default_value = floor_plane
    path = tmp_path / f"{engine}_{floor_plane}.exr"
    renderer.render_still(scene, path)
    return np.clip(images.read_image(path)[..., :3], 0.0, 1.0) ** (1.0 / 2.2)  # display values


def test_eevee_shows_the_floor_to_the_bottom_row_as_cycles_does(tmp_path):
    cycles = render(tmp_path, "CYCLES", 64)
    eevee = render(tmp_path, "EEVEE", 2)
    screen_space = render(tmp_path, "EEVEE", 2, floor_plane=0.0)  # what EEVEE did before
    rows = cycles.shape[0] // 10  # the bottom 10% of rows
    bottom = np.abs(eevee[-rows:] - cycles[-rows:]).mean()
    before = np.abs(screen_space[-rows:] - cycles[-rows:]).mean()
    # measured: 0.0126, within the bound of 0.015 (0.048 before the floor took the sky through
    # the surface in both engines, EEVEE 4-11% brighter in green and blue), before the floor plane
    # 0.307-0.325 (grey-black rows)
    assert bottom < 0.015, bottom
    assert before > 3.0 * bottom, (before, bottom)
    assert np.abs(eevee - cycles).mean() < 0.02  # the whole frame: measured 0.013 (0.038, and 0.084 before)
