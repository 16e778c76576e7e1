"""What a render farm trusts: exit codes, resume and the files it finds (#17's reproduced cases).

Tried as a technical director would, Cycles at 64x36: every case here passed silently before.
"""

import pytest
from check_scripts import run_cli

from seawater_addon import cli
from seawater_addon.blender.look import images
from seawater_addon.core import manifest
from seawater_addon.core.frames import frames_bytes

pytestmark = [pytest.mark.slow, pytest.mark.orchestration]

TINY = '[sea]\nresolution = 32\nwaves = 8\n[render]\nengine = "cycles"\nresolution = [64, 36]\nsamples = 4\n'


@pytest.fixture
def tiny(tmp_path):
    scene = tmp_path / "t.toml"
    scene.write_text(TINY)
    return scene


def names(folder):
    return sorted(p.name for p in folder.iterdir() if p.name not in (manifest.NAME, manifest.LOCK))


@pytest.mark.parametrize("fmt", ["png", "exr"])
def test_frames_cut_short_by_a_file_size_limit_are_failures_and_not_kept(tiny, tmp_path, fmt):
    out = tmp_path / "out"
    args = ("render", tiny, "--frames", "1-2", "--out", out, "--format", fmt, "--resolution", "320x180")
    r = run_cli(*args, file_size_limit=5120)  # ulimit -f 5: Blender logs "File too large", saves the rest
    assert r.returncode == cli.EXIT_FAILED_FRAMES, r.stdout + r.stderr
    assert "0 written, 0 skipped, 2 failed of 2 frames" in r.stdout
    assert names(out) == []  # nothing under a frame's name, no partial file left
    r = run_cli(*args)  # the rerun renders them: nothing was taken for done
    assert r.returncode == 0 and "2 written, 0 skipped, 0 failed" in r.stdout, r.stdout + r.stderr
    if fmt == "exr":  # compressed, as the docs say
        inp = images.oiio().ImageInput.open(str(out / "t_cycles_0001.exr"))
        assert inp.spec().get_string_attribute("compression") == "zip"
        inp.close()


def test_a_normal_map_cut_short_is_an_error(tmp_path):
    target = tmp_path / "n.png"
    r = run_cli("normal-map", "--size", "256", "-o", target, file_size_limit=5120)
    assert r.returncode == cli.EXIT_USAGE and "writing" in r.stderr and "failed" in r.stderr, r.stderr
    assert not target.exists() and list(tmp_path.iterdir()) == []


def test_what_sits_under_a_frames_name_is_checked_and_cleanup_errors_do_not_stop_the_batch(tiny, tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / ".t_cycles_0001.partial.png").mkdir()  # the error handler's cleanup meets a folder
    (out / "t_cycles_0002.png").mkdir()  # a folder under a final name
    (out / "t_cycles_0003.png").write_bytes(b"")  # an empty file
    r = run_cli("render", tiny, "--frames", "1-4", "--out", out)
    whole = images.read_image(out / "t_cycles_0004.png")
    (out / "t_cycles_0005.png").write_bytes((out / "t_cycles_0004.png").read_bytes()[:-200])  # truncated
    assert r.returncode == cli.EXIT_FAILED_FRAMES and "Traceback" not in r.stderr, r.stderr
    assert "2 written, 0 skipped, 2 failed of 4 frames" in r.stdout, r.stdout
    assert "is a folder, left alone" in r.stderr and "failed frame 2:" in r.stderr
    assert images.read_image(out / "t_cycles_0003.png").shape == whole.shape  # the empty file was rendered
    r = run_cli("render", tiny, "--frames", "4-5", "--out", out)
    assert "1 written, 1 skipped, 0 failed" in r.stdout, r.stdout + r.stderr
    assert "exists but is incomplete" in r.stdout
    assert images.read_image(out / "t_cycles_0005.png").shape == whole.shape  # whole again


def test_a_frame_of_another_size_is_rendered_again_on_resume(tiny, tmp_path):
    out = tmp_path / "out"
    assert run_cli("render", tiny, "--frames", "1", "--out", out).returncode == 0
    r = run_cli("render", tiny, "--frames", "1", "--out", out, "--resolution", "96x54")
    assert "exists but is 64x36, not 96x54, rendered again" in r.stdout and r.returncode == 0, r.stdout
    assert images.read_image(out / "t_cycles_0001.png").shape == (54, 96, 3)


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["--frames", ""], "--frames: expected A or A-B"),  # an unset farm variable
        (["--chunk", ""], "--chunk: expected i/n"),
        (["--chunk", "20/1000000000000"], "into more parts than frames"),
        (["--resolution", "1x1"], "--resolution: expected WxH with 4..16384"),
        (["--resolution", "3x2"], "--resolution: expected WxH with 4..16384"),
    ],
)
def test_empty_selections_and_tiny_sizes_are_errors_before_blender_starts(
    tiny, tmp_path, monkeypatch, capsys, args, fragment
):
    monkeypatch.setattr("seawater_addon.blender.batch.session.start", lambda **kw: pytest.fail("Blender started"))
    assert cli.main(["render", str(tiny), "--out", str(tmp_path / "o"), *args]) == cli.EXIT_USAGE
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and fragment in err[0], err


def test_save_blend_is_written_once_and_resume_and_chunks_go_on(tiny, tmp_path):
    blend, out = tmp_path / "t.blend", tmp_path / "out"
    common = ("render", tiny, "--frames", "1-2", "--out", out, "--save-blend", blend)
    r = run_cli(*common, "--chunk", "1/2")
    assert r.returncode == 0 and f"saved {blend}" in r.stdout, r.stdout + r.stderr
    saved = blend.stat().st_mtime_ns
    r = run_cli(*common, "--chunk", "2/2")  # the second chunk keeps the .blend and renders its frame
    assert r.returncode == 0 and "kept" in r.stdout and "1 written, 0 skipped" in r.stdout, r.stdout + r.stderr
    r = run_cli(*common)  # a resumed run renders nothing again
    assert r.returncode == 0 and "0 written, 2 skipped" in r.stdout, r.stdout + r.stderr
    assert blend.stat().st_mtime_ns == saved
    r = run_cli(*common, "--chunk", "1/2", "--overwrite-blend")  # replaces the .blend, keeps the frames
    assert r.returncode == 0 and f"saved {blend}" in r.stdout and "0 written, 1 skipped" in r.stdout, r.stdout


def test_the_manifest_lists_every_frame_and_verify_finds_what_changed(tiny, tmp_path):
    out = tmp_path / "out"
    r = run_cli("render", tiny, "--frames", "1-3", "--out", out, "--progress", "openjd")
    assert r.returncode == 0, r.stdout + r.stderr
    assert [line for line in r.stdout.splitlines() if line.startswith("openjd_progress:")] == [
        "openjd_progress: 33.3",
        "openjd_progress: 66.7",
        "openjd_progress: 100.0",
    ]
    assert "openjd_status: frame 3: done (3 of 3)" in r.stdout
    entries = manifest.read(out)
    assert sorted(e["frame"] for e in entries.values()) == [1, 2, 3]
    e = entries["t_cycles_0002.png"]
    assert (e["engine"], e["samples"], e["resolution"], e["format"]) == ("CYCLES", 4, [64, 36], "PNG")
    assert e["scene_sha256"] == manifest.file_sha256(tiny) and e["seconds"] > 0
    # the free-space check's estimate is an upper bound, and within 2x of what was written
    assert 1.0 < frames_bytes(64, 36, "PNG", 1) / e["bytes"] < 2.0, e["bytes"]
    assert run_cli("render", tiny, "--frames", "1-3", "--verify", out).returncode == 0
    assert run_cli("render", "--verify", out).returncode == 0
    r = run_cli("render", tiny, "--frames", "1-4", "--verify", out)  # frame 4 was never rendered
    assert r.returncode == cli.EXIT_FAILED_FRAMES and "frame 4: t_cycles_0004.png is not in the manifest" in r.stderr
    (out / "t_cycles_0002.png").write_bytes(b"x")
    tiny.write_text(TINY.replace("waves = 8", "waves = 9"))
    r = run_cli("render", tiny, "--frames", "1-3", "--verify", out)
    assert "frame 2: t_cycles_0002.png changed since it was written" in r.stderr
    assert "frame 1: t_cycles_0001.png was rendered from another version of the scene file" in r.stderr
