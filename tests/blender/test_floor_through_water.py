"""EEVEE shows a known flat floor through the water where the refracted view ray meets it, not
where screen-space refraction gives up: rays from the bottom rows leave the frame and came back
black (the issue's dark bottom rows). Cycles traces the real rays; the two agree there."""

import numpy as np
import pytest

from seawater_addon.blender.batch import renderer, scene_build, session
from seawater_addon.blender.look import images, shading
from seawater_addon.core.scene_file import parse_scene
from seawater_addon.node_library import node_groups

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


def render(tmp_path, engine, samples, floor_plane=None, spec=SCENE, geometric_hit=False):
    scene = scene_build.build_scene(parse_scene({**spec, "render": {**spec["render"], "engine": engine}}))
    session.make_current(scene)
    scene.cycles.samples = scene.eevee.taa_render_samples = samples
    sea = next(o for o in scene.objects if o.seawater.is_sea)
    node = shading.surface_node(sea.active_material)
    assert node.inputs["Floor Plane"].default_value == 1.0  # the scene's floor is known
    if floor_plane is not None:
        node.inputs["Floor Plane"].default_value = floor_plane
    if geometric_hit:  # what EEVEE did before: the floor looked up along the geometry's refraction
        hit = sea.active_material.node_tree.nodes[node_groups.floor.HIT_NAME]
        for link in list(hit.inputs["Use Normal Map"].links):
            sea.active_material.node_tree.links.remove(link)
        hit.inputs["Use Normal Map"].default_value = 0.0
    path = tmp_path / f"{engine}_{floor_plane}_{geometric_hit}.exr"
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


CAUSTICS = {  # a caustics floor seen close and steep, through the detail map at full strength
    **SCENE,
    "camera": {"location": [0.0, -2.0, 2.0], "look_at": [0.0, 1.0, -2.5], "lens": 30.0},
    "shading": {"normal_map": True, "normal_map_strength": 1.0},
    "floor": {"enabled": True, "depth": 2.5, "caustics": True, "caustics_tile": 4.0, "caustics_size": 128},
    "render": {"resolution": [128, 72], "format": "EXR"},
}


def test_eevee_sees_the_floor_through_the_detail_map_as_cycles_does(tmp_path):
    """Cycles' refracted rays leave by the shading normal, the detail map's included, which breaks
    the floor's caustics up; EEVEE looks the floor up along the same ray (node_groups/floor.py)."""
    cycles = render(tmp_path, "CYCLES", 32, spec=CAUSTICS)
    eevee = render(tmp_path, "EEVEE", 4, spec=CAUSTICS)
    before = render(tmp_path, "EEVEE", 4, spec=CAUSTICS, geometric_hit=True)

    def correlation(a):
        return np.corrcoef(a.mean(axis=-1).ravel(), cycles.mean(axis=-1).ravel())[0, 1]

    assert cycles.std() > 0.05  # a pattern to compare
    # measured (5.2): correlation 0.992 and mean 0.020; with the floor looked up along the geometry's
    # refraction (before) 0.786 and 0.089. At 640x360, with the taps in both materials, it took
    # tropical_shallows from 0.0687 / 32 % to 0.0162 / 0.6 % (docs/light-model.md).
    assert correlation(eevee) > 0.95, correlation(eevee)
    assert np.abs(eevee - cycles).mean() < 0.04, np.abs(eevee - cycles).mean()
    assert correlation(before) < 0.9, correlation(before)  # the test tells the two apart
