"""The same seed and settings give bit-identical meshes, maps and Cycles images across processes;
a different seed gives a different sea (so the comparison can fail)."""

import numpy as np
import pytest
from check_scripts import run_check

from seawater_addon.blender.look import images

pytestmark = pytest.mark.slow

SCENE = """
[sea]
extent = "PATCH"  # its detail map starts at the grid's 10 m Nyquist wave, where the seed shows
resolution = 40
waves = 16
choppiness = 1.5
wind_speed = 25.0
seed = {seed}
[shading]
detail_size = 64
[render]
engine = "CYCLES"
resolution = [48, 27]
samples = 4
"""


def run(root, tmp_path, seed, tag):
    scene = tmp_path / f"{tag}.toml"
    scene.write_text(SCENE.format(seed=seed))
    png = tmp_path / f"{tag}.png"
    return run_check("determinism_check.py", scene, png, cwd=tmp_path), images.read_image(png)


def test_same_seed_same_bits_across_processes(root, tmp_path, reliability):
    a, img_a = run(root, tmp_path, 3, "a")
    b, img_b = run(root, tmp_path, 3, "b")
    c, img_c = run(root, tmp_path, 4, "c")
    assert a == b
    assert np.array_equal(img_a, img_b)
    assert c["mesh"] != a["mesh"] and c["foam"] != a["foam"] and c["detail_map"] != a["detail_map"]
    assert c["sphere_map"] == a["sphere_map"]  # the sphere map has no seed
    assert not np.array_equal(img_a, img_c)
    reliability("processes compared for bit-identical meshes, foam, normal maps and Cycles images", 3)
