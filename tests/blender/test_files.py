"""Saved files render the same sea without the add-on, bit for bit in Cycles."""
import os
import subprocess
import sys

import numpy as np
import pytest

from seawater_addon.blender import images

pytestmark = pytest.mark.slow

SCENE = """
[sea]
resolution = 48
waves = 12
choppiness = 0.8
[render]
engine = "CYCLES"
resolution = [64, 36]
samples = 4
frame_start = 12
frame_end = 12
"""


def test_saved_blend_renders_identically_without_the_addon(root, tmp_path):
    scene = tmp_path / "saved.toml"
    scene.write_text(SCENE)
    blend = tmp_path / "saved.blend"
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    r = subprocess.run([sys.executable, "-m", "seawater_addon", "render", str(scene), "--out", str(tmp_path / "a"),
                        "--save-blend", str(blend)], cwd=root, capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    first = tmp_path / "a" / "saved_cycles_0012.png"
    second = tmp_path / "b.png"
    r = subprocess.run([sys.executable, str(root / "tests" / "blender" / "reload_render.py"), str(blend), str(second)],
                       cwd=tmp_path, capture_output=True, text=True, env=env, timeout=300)
    assert "RENDERED" in r.stdout, r.stdout[-2000:] + r.stderr[-2000:]
    a, b = images.read_image(first), images.read_image(second)
    assert a.std() > 0.02
    assert np.array_equal(a, b)


def test_save_blend_never_overwrites(root, tmp_path):
    scene = tmp_path / "s.toml"
    scene.write_text(SCENE)
    blend = tmp_path / "s.blend"
    blend.write_bytes(b"the artist's work")
    r = subprocess.run([sys.executable, "-m", "seawater_addon", "render", str(scene), "--out", str(tmp_path),
                        "--save-blend", str(blend)], cwd=root, capture_output=True, text=True, timeout=300)
    assert r.returncode == 2 and "--save-blend" in r.stderr and "exists" in r.stderr
    assert blend.read_bytes() == b"the artist's work"
