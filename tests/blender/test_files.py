"""Saved files render the same sea without the add-on, bit for bit in Cycles."""

import numpy as np
import pytest
from check_scripts import run_check, run_cli

from seawater_addon.blender import compat
from seawater_addon.blender.look import images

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


def test_saved_blend_renders_identically_without_the_addon(root, tmp_path, reliability):
    scene = tmp_path / "saved.toml"
    scene.write_text(SCENE)
    blend = tmp_path / "saved.blend"
    r = run_cli("render", scene, "--out", tmp_path / "a", "--save-blend", blend)
    assert r.returncode == 0, r.stdout + r.stderr
    first = tmp_path / "a" / "saved_cycles_0012.png"
    second = tmp_path / "b.png"
    run_check("reload_render.py", blend, second, cwd=tmp_path)  # a fresh Blender without the add-on
    a, b = images.read_image(first), images.read_image(second)
    assert a.std() > 0.02
    assert np.array_equal(a, b)
    reliability("files saved and re-rendered without the add-on (bit-identical Cycles)", 1)


def test_a_saved_blend_renders_every_frame_s_caustics_without_the_addon(root, tmp_path, reliability):
    scene = tmp_path / "c.toml"
    text = SCENE.replace("frame_start = 12\nframe_end = 12", "frame_start = 1\nframe_end = 3")
    scene.write_text(
        text + "[floor]\nenabled = true\ndepth = 2.0\ncaustics = true\ncaustics_size = 64\n"
        "[camera]\nlocation = [0.0, -4.0, 3.0]\nlook_at = [0.0, 0.0, -2.0]\n"
    )
    blend = tmp_path / "c.blend"
    r = run_cli("render", scene, "--out", tmp_path / "a", "--save-blend", blend)
    assert r.returncode == 0, r.stdout + r.stderr
    assert sorted(p.name for p in (tmp_path / "c_caustics").iterdir())[-1].endswith("_0003.exr")
    cli_frames = [images.read_image(tmp_path / "a" / f"c_cycles_{f:04d}.png") for f in (1, 3)]
    assert np.abs(cli_frames[0] - cli_frames[1]).mean() > 0.002  # the caustics (and waves) move
    run_check("reload_render.py", blend, tmp_path / "b.png", 3, cwd=tmp_path)  # frame 3, no add-on
    assert np.array_equal(images.read_image(tmp_path / "b.png"), cli_frames[1])
    reliability("saved files re-rendered at a later frame with caustics (bit-identical Cycles)", 1)


def test_save_blend_never_overwrites(root, tmp_path):
    scene = tmp_path / "s.toml"
    scene.write_text(SCENE)
    blend = tmp_path / "s.blend"
    blend.write_bytes(b"the artist's work")
    r = run_cli("render", scene, "--out", tmp_path, "--save-blend", blend)
    assert r.returncode == 0 and f"kept {blend} (exists; --overwrite-blend replaces it)" in r.stdout, r.stderr
    assert blend.read_bytes() == b"the artist's work"


def test_a_file_from_an_older_version_is_migrated_on_load(root, tmp_path, reliability):

    from seawater_addon.node_library import node_groups

    res = run_check("old_file_check.py", tmp_path / "old.blend")
    assert res["versions"] == [node_groups.sea.VERSION, node_groups.surface.VERSION]
    assert not any(name.endswith(".001") for name in res["groups"])
    assert res["max_error"] < 1e-6
    assert res["material_uses_group"] == node_groups.surface.NAME
    assert res["cull_behind"] is False  # a sea from before cull_behind keeps its whole levels
    assert res["cull_sides"] is False  # and one from before cull_sides the sea beside its view
    reliability("files from an older version reopened and migrated", 1)


SAVED_IN_5_0 = "saved_in_5.0"  # tests/data: a scene file and the .blend Blender 5.0.1 saved from it


@pytest.mark.skipif(compat.VERSION < (5, 0, 0), reason="a file saved by Blender 5.0 is from the future for 4.5")
def test_a_file_saved_in_5_0_opens_migrated_and_renders_like_a_scene_made_here(root, tmp_path, reliability):
    from seawater_addon.node_library import node_groups

    data = root / "tests" / "data"
    opened = run_check("open_saved_file.py", data / f"{SAVED_IN_5_0}.blend", tmp_path / "opened.png")
    assert opened["saved_by"][:2] == [5, 0]
    assert opened["versions"] == {
        node_groups.sea.NAME: node_groups.sea.VERSION,
        node_groups.surface.NAME: node_groups.surface.VERSION,
    }
    r = run_cli("render", data / f"{SAVED_IN_5_0}.toml", "--out", tmp_path / "made")
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    (made,) = (tmp_path / "made").glob("*.png")
    a, b = images.read_image(tmp_path / "opened.png"), images.read_image(made)
    assert a.shape == b.shape and a.std() > 0.02  # a real picture: sky, sea, highlight
    # Blender's own render tests: no more than 1% of pixels differ by more than 0.016.
    differing = float(np.mean(np.abs(a - b).max(axis=-1) > 0.016))
    assert differing <= 0.01, f"{differing:.1%} of pixels differ by more than 0.016"
    reliability("files saved in Blender 5.0 reopened and rendered in this Blender", 1)


def test_a_250_frame_render_keeps_memory_flat(root, tmp_path, reliability):

    res = run_check("memory_check.py", tmp_path, timeout=600)
    assert res["written"] == 250 and res["failed"] == 0
    grow = res["rss"]["250"] - res["rss"]["10"]
    print(f"RSS at frame 10: {res['rss']['10']:.0f} MiB, at 250: {res['rss']['250']:.0f} MiB")
    reliability("frames rendered in one process", 250)
    reliability("resident memory growth from frame 10 to 250, MiB", round(grow, 1))
    assert grow < 40.0, f"memory grew by {grow:.0f} MiB over 240 frames"
