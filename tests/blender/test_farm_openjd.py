"""The farm bundle (seawater_addon/farm/openjd) run by Open Job Description's reference runtime,
``openjd run``, as AWS Deadline Cloud runs the same template: 4 frames, 2 per task."""

import contextlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from check_scripts import ROOT, run_cli

from seawater_addon.blender.look import images
from seawater_addon.core import manifest

pytestmark = [pytest.mark.slow, pytest.mark.orchestration]

BUNDLE = ROOT / "seawater_addon" / "farm" / "openjd"
OPENJD = Path(sys.executable).parent / "openjd"
if not OPENJD.exists():
    pytest.skip(f"openjd-cli is not installed in {sys.prefix} (requirements/test.txt)", allow_module_level=True)

SCENE = '[sea]\nresolution = 32\nwaves = 8\n[render]\nengine = "CYCLES"\nresolution = [64, 36]\nsamples = {}\n'


def openjd(*args):
    return [str(OPENJD), *map(str, args)]


def job(scene, out, *extra):
    import bpy

    blender = "{}.{}".format(*bpy.app.version[:2])  # the workers' venv: this suite's Blender
    params = {"SceneFile": scene, "SeawaterDir": ROOT, "Blender": blender, "Frames": "1-4", "FramesPerTask": 2}
    params["OutputDir"] = out
    return openjd("run", BUNDLE / "template.yaml", *(a for k, v in params.items() for a in ("-p", f"{k}={v}")), *extra)


def run(cmd, cwd, **kw):
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    return subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=600, **kw)


def descendants(pid):
    """The processes below pid, from Linux's /proc."""
    children = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            parent = int(stat.read_text().rsplit(")", 1)[1].split()[1])
        except OSError:  # the process ended while it was read
            continue
        children.setdefault(parent, []).append(int(stat.parent.name))
    found, todo = [], [pid]
    while todo:
        below = children.get(todo.pop(), [])
        found += below
        todo += below
    return found


def finished(out):
    return sorted(p.name for p in out.iterdir() if p.suffix == ".png" and not p.name.startswith("."))


def test_the_template_passes_openjd_check():
    r = run(openjd("check", BUNDLE / "template.yaml"), ROOT)
    assert r.returncode == 0 and "passes validation" in r.stdout, r.stdout + r.stderr


def test_deadline_cloud_reads_the_bundle_as_it_stands():
    from deadline.client.job_bundle.parameters import read_job_bundle_parameters

    # what `deadline bundle submit` reads first: the template's parameters, the bundle's values
    # (it refuses a PATH default that leaves the bundle's folder, as SeawaterDir's "../../.." did)
    params = {p["name"]: p for p in read_job_bundle_parameters(str(BUNDLE))}
    assert {"SceneFile", "SeawaterDir", "Frames", "FramesPerTask", "Engine", "OutputDir"} <= set(params)
    assert params["Frames"]["value"] == "1-24" and params["FramesPerTask"]["value"] == 4
    assert "value" not in params["SceneFile"] and "value" not in params["SeawaterDir"]  # the studio's paths


def test_the_job_renders_what_the_command_line_renders_and_verifies_it(tmp_path, reliability):
    scene = tmp_path / "farm.toml"
    scene.write_text(SCENE.format(4))
    out = tmp_path / "farm"
    r = run(job(scene, out, "--step", "Verify", "--run-dependencies"), tmp_path)
    log = r.stdout + r.stderr
    assert r.returncode == 0 and "Session ended successfully" in log, log[-3000:]
    assert "Chunks run: 3" in log  # two render tasks of 2 frames, then Verify
    assert "frame 2 of 2 (#2)" in log and "frame 2 of 2 (#4)" in log  # each task its own range
    assert "openjd_progress: 100.0" in log
    assert f"{out}: verified" in log
    assert finished(out) == [f"farm_cycles_{f:04d}.png" for f in range(1, 5)]
    plain = tmp_path / "plain"
    assert run_cli("render", scene, "--frames", "1-4", "--out", plain).returncode == 0
    for name in finished(out):  # Cycles on the CPU: the same bits from every process
        a, b = images.read_image(out / name), images.read_image(plain / name)
        assert a.std() > 0.01 and np.array_equal(a, b), name
    assert {e["scene_sha256"] for e in manifest.read(out).values()} == {manifest.file_sha256(scene)}
    reliability("OpenJD jobs run by the reference runtime (frames identical to the CLI's)", 1)


def test_a_task_killed_mid_frame_and_run_again_resumes(tmp_path, reliability):
    scene = tmp_path / "kill.toml"
    scene.write_text(SCENE.format(512))  # slow enough frames that the kill lands mid-frame
    out = tmp_path / "kill"
    cmd = job(scene, out, "--step", "Render", "--task-param", "Frame=1-2")
    proc = subprocess.Popen(
        cmd, cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    deadline = time.monotonic() + 300
    # A frame is done once the manifest lists it (its PNG lands just before): a kill between the
    # two leaves a frame that is rendered again, rightly, but this test counts on one skipped.
    while time.monotonic() < deadline and not (out.is_dir() and manifest.read(out)):
        assert proc.poll() is None, f"the task ended with {proc.returncode} before its first frame"
        time.sleep(0.05)
    # The worker dies: the runtime and Blender, no cleanup. The runtime starts each action in a
    # session of its own, so killing the runtime's group alone left Blender rendering frame 2 to
    # the end (seen under load: the rerun then found both frames done).
    below = descendants(proc.pid)
    os.killpg(proc.pid, signal.SIGKILL)
    for pid in below:
        with contextlib.suppress(ProcessLookupError):  # it may have died with the group
            os.kill(pid, signal.SIGKILL)
    proc.wait(timeout=30)
    assert finished(out) == ["kill_cycles_0001.png"]
    r = run(cmd, tmp_path)
    log = r.stdout + r.stderr
    assert r.returncode == 0, log[-3000:]
    assert "1 written, 1 skipped, 0 failed of 2 frames" in log
    assert finished(out) == ["kill_cycles_0001.png", "kill_cycles_0002.png"]
    assert not [p.name for p in out.iterdir() if ".partial" in p.name]
    reliability("OpenJD tasks killed mid-frame (SIGKILL) and run again", 1)


def test_a_bad_scene_file_fails_its_task_with_the_one_line_error(tmp_path):
    scene = tmp_path / "bad.toml"
    scene.write_text("[sea]\nwind_speed = -3.0\n")
    r = run(job(scene, tmp_path / "bad", "--step", "Render", "--task-param", "Frame=1-2"), tmp_path)
    log = r.stdout + r.stderr
    assert r.returncode != 0 and "exited with code: 2" in log, log[-3000:]
    errors = [line for line in log.splitlines() if "seawater: error:" in line]
    assert len(errors) == 1 and f"{scene}: [sea] wind_speed: expected" in errors[0], errors
    assert "Traceback" not in log
