"""Shared fixtures. bpy is imported only by tests that need it (tests/blender)."""
import os
from pathlib import Path

import pytest

pytest_plugins = ["reliability_report"]

ROOT = Path(__file__).resolve().parents[1]
os.environ.setdefault("MESA_SHADER_CACHE_DIR", str(Path.home() / ".cache" / "seawater" / "mesa"))


@pytest.fixture(scope="session")
def root():
    return ROOT
