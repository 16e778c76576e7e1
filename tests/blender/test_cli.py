"""The command line as a technical director runs it: exit codes, messages, files."""

import numpy as np
import pytest
from check_scripts import run_cli

from seawater_addon.blender.look import images

pytestmark = pytest.mark.slow


def run(root, *args, timeout=600):
    return run_cli(*args, timeout=timeout)


def one_line_error(r, fragment):
    err = r.stderr.strip().splitlines()
    assert r.returncode == 2, r.stdout + r.stderr
    assert len(err) == 1 and "Traceback" not in r.stderr, r.stderr
    assert fragment in err[0], err[0]


def test_help_lists_the_commands(root):
    r = run(root, "render", "--help")
    assert r.returncode == 0
    for flag in ("--engine", "--frames", "--out", "--resolution", "--samples", "--chunk"):
        assert flag in r.stdout


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["render", "sample_scenes/default.toml", "--engine", "luxcore"], "--engine: invalid choice"),
        (["render", "sample_scenes/default.toml", "--frames", "9-3"], "--frames: expected A-B with A <= B"),
        (
            ["render", "sample_scenes/default.toml", "--samples", "0"],
            "argument --samples: expected an integer 1..65536, got 0",
        ),
        (["render", "sample_scenes/default.toml", "--resolution", "wide"], "--resolution: expected WxH"),
        (["render", "nowhere.toml"], "nowhere.toml: cannot read the scene file"),
        (["normal-map", "--bump-radius", "-1", "-o", "x.png"], "argument --bump-radius: expected a number > 0"),
        (["normal-map", "--size", "0", "-o", "x.png"], "argument --size: expected an integer >= 1"),
        (["frobnicate"], "invalid choice"),
    ],
)
def test_bad_options_are_one_line_errors(root, args, fragment):
    one_line_error(run(root, *args), fragment)


def test_bad_scene_file_names_the_key(root, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('[sea]\nwind_speed = "strong"\n')
    one_line_error(run(root, "render", bad, "--out", tmp_path), "bad.toml: [sea] wind_speed: expected a number")


def test_render_writes_frames_and_resumes(root, tmp_path):
    scene = tmp_path / "tiny.toml"
    scene.write_text(
        '[sea]\nresolution = 32\nwaves = 8\n[render]\nengine = "CYCLES"\nresolution = [48, 27]\nsamples = 2\n'
    )
    out = tmp_path / "out"
    r = run(root, "render", scene, "--frames", "1-3", "--out", out)
    assert r.returncode == 0, r.stdout + r.stderr
    assert [ln.split(":")[0] for ln in r.stdout.splitlines() if ln.startswith("frame ")] == [
        "frame 1 of 3 (#1)",
        "frame 2 of 3 (#2)",
        "frame 3 of 3 (#3)",
    ]
    files = sorted(p.name for p in out.iterdir() if p.suffix == ".png")
    assert files == ["tiny_cycles_0001.png", "tiny_cycles_0002.png", "tiny_cycles_0003.png"]
    px = images.read_image(out / files[0])
    assert px.shape == (27, 48, 3) and px.std() > 0.01  # not blank
    # frames move: the sea is animated
    assert np.abs(px - images.read_image(out / files[2])).mean() > 1e-3
    (out / files[1]).unlink()
    r = run(root, "render", scene, "--frames", "1-3", "--out", out)
    assert r.returncode == 0
    assert "1 written, 2 skipped, 0 failed of 3 frames" in r.stdout
    r = run(root, "render", scene, "--frames", "1-3", "--chunk", "2/3", "--out", out, "--overwrite")
    assert "1 written, 0 skipped, 0 failed of 1 frames" in r.stdout and "(#2)" in r.stdout


def test_normal_map_command_writes_and_never_overwrites(root, tmp_path):
    target = tmp_path / "fig3.png"
    r = run(root, "normal-map", "--resolution", "10", "--bump-radius", "0.5", "--size", "64", "-o", target)
    assert r.returncode == 0, r.stderr
    px = images.read_image(target)
    from seawater_addon.core.normalmap import TexGenSphereNormalMap

    assert np.max(np.abs(px - TexGenSphereNormalMap(10, 0.5).image(64))) <= 1 / 65535 + 1e-7
    before = target.stat().st_mtime_ns
    one_line_error(run(root, "normal-map", "--size", "64", "-o", target), "exists; pass --overwrite to replace it")
    assert target.stat().st_mtime_ns == before
    assert run(root, "normal-map", "--size", "64", "-o", target, "--overwrite").returncode == 0


def test_multilayer_exr_with_the_light_model_passes(root, tmp_path):
    scene = tmp_path / "p.toml"
    scene.write_text(
        '[sea]\nresolution = 32\nwaves = 8\n[render]\nengine = "CYCLES"\nresolution = [32, 18]\n'
        'samples = 1\nformat = "EXR"\n'
    )
    r = run(root, "render", scene, "--out", tmp_path, "--passes")
    assert r.returncode == 0, r.stdout + r.stderr
    images.oiio()
    import OpenImageIO as oiio

    from seawater_addon.core.frames import frames_bytes

    exr = tmp_path / "p_cycles_0001.exr"
    assert exr.stat().st_size <= frames_bytes(32, 18, "EXR", 1, passes=True)  # the free-space check's bound holds
    inp = oiio.ImageInput.open(str(exr))
    # Passes by channel name ("ViewLayer.seawater_F.X"): Blender 5 writes one EXR part per pass,
    # 4.5 every pass into one part; the channel names are the same.
    channels = {}
    while True:
        pixels = inp.read_image("float")
        for i, name in enumerate(inp.spec().channelnames):
            channels.setdefault(name.rpartition(".")[0], []).append(pixels[..., i])
        if not inp.seek_subimage(inp.current_subimage() + 1, 0):
            break
    inp.close()
    parts = {name: np.stack(c, axis=-1) for name, c in channels.items()}
    for p in ("F", "D", "G", "Specular", "R", "T"):
        assert f"ViewLayer.seawater_{p}" in parts, (p, list(parts))
    F = parts["ViewLayer.seawater_F"][..., 0]
    sea = F > 0  # the lower half of the frame is sea
    assert sea.mean() > 0.3 and np.all((F[sea] >= 0.0203) & (F[sea] <= 1.0))
    one_line_error(run(root, "render", scene, "--out", tmp_path, "--passes", "--format", "png"), "--passes: needs EXR")
