"""Run a check script of tests/blender in a fresh interpreter and read its one RESULT line.

Some checks need a process of their own (a Blender user folder set before bpy is imported, a
file reopened, memory measured from the start); each prints ``RESULT <json>`` when it is done.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PREFIX = "RESULT "


def run_check(script, *args, cwd=ROOT, env=None, timeout=300):
    """The JSON of ``script``'s RESULT line; fails with the script's output when there is none."""
    env = {"PYTHONPATH": str(ROOT), **os.environ, **(env or {})}
    cmd = [sys.executable, str(ROOT / "tests" / "blender" / script), *map(str, args)]
    r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout, env=env)
    line = next((ln for ln in r.stdout.splitlines() if ln.startswith(PREFIX)), None)
    assert line, f"{script} printed no RESULT line (exit {r.returncode}):\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    return json.loads(line[len(PREFIX) :])


def run_cli(*args, timeout=600, file_size_limit=None):
    """``python -m seawater_addon ARGS`` from the checkout, as a technical director runs it;
    ``file_size_limit`` bytes is the shell's ``ulimit -f`` (a quota, a nearly full disk)."""
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    cmd = [sys.executable, "-m", "seawater_addon", *map(str, args)]
    limit = None
    if file_size_limit is not None:
        import resource

        def limit():
            resource.setrlimit(resource.RLIMIT_FSIZE, (file_size_limit, file_size_limit))

    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env=env, timeout=timeout, preexec_fn=limit)
