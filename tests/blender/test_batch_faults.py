"""Batch faults a farm meets: a render killed and restarted, an unwritable or full output folder."""

import os
import signal
import subprocess
import sys
import time
from collections import namedtuple

import pytest

from seawater_addon import cli
from seawater_addon.blender.look import images

pytestmark = [pytest.mark.slow, pytest.mark.orchestration]

TINY = '[sea]\nresolution = 32\nwaves = 8\n[render]\nengine = "CYCLES"\nresolution = [96, 54]\nsamples = {samples}\n'


def finished_frames(out):
    return sorted(p for p in out.iterdir() if p.suffix == ".png" and not p.name.startswith("."))


def test_a_killed_render_resumes_and_leaves_no_half_frame(root, tmp_path, reliability):
    scene = tmp_path / "k.toml"
    scene.write_text(TINY.format(samples=256))  # slow enough frames that the kill lands mid-frame
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "seawater_addon", "render", str(scene), "--frames", "1-4", "--out", str(out)]
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    proc = subprocess.Popen(cmd, cwd=root, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and not (out.is_dir() and finished_frames(out)):
        assert proc.poll() is None, f"the render exited with {proc.returncode} before its first frame"
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)  # what a farm's "kill task" does: no cleanup runs
    proc.wait(timeout=30)
    done = finished_frames(out)
    assert 1 <= len(done) < 4, [p.name for p in done]
    for p in done:  # whatever carries a final name is a whole image
        assert images.read_image(p).shape == (54, 96, 3)

    r = subprocess.run(cmd, cwd=root, env=env, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    assert f"{4 - len(done)} written, {len(done)} skipped, 0 failed of 4 frames" in r.stdout
    assert not [p.name for p in out.iterdir() if ".partial" in p.name]  # no half frame left
    for p in done:  # the frames finished before the kill were kept, not re-rendered
        assert f"exists, skipped -> {p}" in r.stdout
    assert len(finished_frames(out)) == 4
    reliability("renders killed mid-frame (SIGKILL) and restarted", 1)


@pytest.mark.parametrize("out", ["/proc", "/proc/self/frames", "/dev/null/frames"])
def test_an_unwritable_output_folder_is_refused_before_rendering(root, tmp_path, out, capsys, reliability):
    # root ignores permission bits, so read-only filesystems stand in for a locked folder
    scene = tmp_path / "s.toml"
    scene.write_text(TINY.format(samples=1))
    assert cli.main(["render", str(scene), "--out", out]) == cli.EXIT_USAGE
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"seawater: error: --out: cannot write to {out}")
    reliability("unwritable output folders refused before rendering", 1)


def test_a_full_disk_is_refused_before_rendering(root, tmp_path, monkeypatch, capsys, reliability):
    scene = tmp_path / "s.toml"
    scene.write_text(TINY.format(samples=1))
    usage = namedtuple("usage", "total used free")
    monkeypatch.setattr(cli.shutil, "disk_usage", lambda p: usage(10**9, 10**9 - 100_000, 100_000))
    started = []
    monkeypatch.setattr("seawater_addon.blender.batch.session.start", lambda **kw: started.append(1))
    assert cli.main(["render", str(scene), "--frames", "1-10", "--out", str(tmp_path / "o")]) == cli.EXIT_USAGE
    err = capsys.readouterr().err
    assert "--out:" in err and "0.1 MiB free" in err and "need about" in err and not started
    # frames already on disk are not counted: a resumed job with one frame left fits
    monkeypatch.setattr(cli.shutil, "disk_usage", lambda p: usage(10**9, 0, 120_000))
    assert cli.main(["render", str(scene), "--frames", "1-10", "--out", str(tmp_path / "o")]) == cli.EXIT_USAGE
    for f in range(1, 10):
        (tmp_path / "o" / f"s_cycles_{f:04d}.png").write_bytes(b"done")
    monkeypatch.setattr("seawater_addon.blender.batch.session.start", lambda **kw: (_ for _ in ()).throw(SystemExit(7)))
    with pytest.raises(SystemExit, match="7"):  # got past every check to the point where Blender starts
        cli.main(["render", str(scene), "--frames", "1-10", "--out", str(tmp_path / "o")])
    reliability("full output disks refused before rendering (free space stubbed)", 2)
