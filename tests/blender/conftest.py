import bpy
import pytest

from seawater_addon.blender.batch import session


@pytest.fixture(scope="session", autouse=True)
def addon():
    """The add-on registered once for the bpy tests (as the command line does)."""
    session.start()
    yield


@pytest.fixture
def scene():
    """The context scene, emptied of what a test added when it ends."""
    sc = bpy.context.scene
    before = set(sc.objects)
    yield sc
    for obj in set(sc.objects) - before:
        bpy.data.objects.remove(obj)
    sc.frame_set(1)
