"""Shared fixtures. bpy is imported only by tests that need it (tests/blender)."""

import os
import tempfile
from pathlib import Path

import pytest

pytest_plugins = ["reliability_report"]

ROOT = Path(__file__).resolve().parents[1]
os.environ.setdefault("MESA_SHADER_CACHE_DIR", str(Path.home() / ".cache" / "seawater" / "mesa"))
# Blender reads this when bpy is imported: saved presets and preferences go to a throw-away
# folder, never into the developer's own Blender configuration.
_USER = tempfile.TemporaryDirectory(prefix="seawater-user-")
os.environ["BLENDER_USER_RESOURCES"] = _USER.name
# The built node groups (node_groups/prebuilt.py): the suite's own, shared by the processes it
# starts, so the first build is this run's and none comes from the developer's cache.
_NODES = tempfile.TemporaryDirectory(prefix="seawater-node-groups-")
os.environ["SEAWATER_NODE_CACHE"] = _NODES.name


@pytest.fixture(scope="session")
def root():
    return ROOT
