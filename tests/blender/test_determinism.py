"""The same seed and settings give bit-identical meshes, maps and Cycles images across processes;
a different seed gives a different sea (so the comparison can fail)."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from seawater_addon.blender import images

pytestmark = pytest.mark.slow

SCENE = """
[sea]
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
    env = {**os.environ, "PYTHONUNBUFFERED": "1", "PYTHONPATH": str(root)}
    r = subprocess.run(
        [sys.executable, str(root / "tests" / "blender" / "determinism_check.py"), str(scene), str(png)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
    )
    line = next((ln for ln in r.stdout.splitlines() if ln.startswith("RESULT ")), None)
    assert line, r.stdout[-2000:] + r.stderr[-2000:]
    return json.loads(line[len("RESULT ") :]), images.read_image(png)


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
