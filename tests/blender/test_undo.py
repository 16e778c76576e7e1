"""Undo and redo after every operator restore the scene (in a fresh process: undo reloads data)."""

import pytest
from check_scripts import run_check

pytestmark = pytest.mark.slow


def test_undo_and_redo_after_every_operator(root, tmp_path, reliability):
    steps = run_check("undo_check.py", cwd=tmp_path)
    assert len(steps) == 9
    for s in steps:
        assert s["changed"], f"{s['step']} changed nothing, so undo proves nothing"
        assert s["undo_diff"] == [], f"undo after {s['step']} left {s['undo_diff']} changed"
        assert s["redo_diff"] == [], f"redo after {s['step']} differs in {s['redo_diff']}"
    reliability("operators and panel edits undone and redone (scene compared each time)", len(steps))
