"""Undo and redo after every operator restore the scene (in a fresh process: undo reloads data)."""

import json
import os
import subprocess
import sys

import pytest

pytestmark = pytest.mark.slow


def test_undo_and_redo_after_every_operator(root, tmp_path, reliability):
    env = {**os.environ, "PYTHONUNBUFFERED": "1", "PYTHONPATH": str(root)}
    r = subprocess.run(
        [sys.executable, str(root / "tests" / "blender" / "undo_check.py")],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
    )
    line = next((ln for ln in r.stdout.splitlines() if ln.startswith("RESULT ")), None)
    assert line, r.stdout[-2000:] + r.stderr[-2000:]
    steps = json.loads(line[len("RESULT ") :])
    assert len(steps) == 8
    for s in steps:
        assert s["changed"], f"{s['step']} changed nothing, so undo proves nothing"
        assert s["undo_diff"] == [], f"undo after {s['step']} left {s['undo_diff']} changed"
        assert s["redo_diff"] == [], f"redo after {s['step']} differs in {s['redo_diff']}"
    reliability("operators and panel edits undone and redone (scene compared each time)", len(steps))
