"""A process appends the node groups the last build kept, in place of building them again
(node_groups/prebuilt.py): measured here, a small sea's first build took ~14 s of node and link
additions, and one from the kept groups ~0.3 s."""

import pytest
from check_scripts import run_check

from seawater_addon.node_library import node_groups

pytestmark = pytest.mark.slow

SCENE = '[sea]\nresolution = 32\nwaves = 8\n[render]\nengine = "CYCLES"\nresolution = [48, 27]\nsamples = 2\n'


def test_the_next_process_appends_the_groups_the_first_built_and_draws_the_same_sea(tmp_path, monkeypatch):
    scene = tmp_path / "tiny.toml"
    scene.write_text(SCENE)
    cache = tmp_path / "node-groups"
    monkeypatch.setenv(node_groups.prebuilt.ENV, str(cache))
    # A file another process left half written: read as no file, built from code and written anew.
    kept = node_groups.prebuilt.path()
    kept.parent.mkdir()
    kept.write_bytes(b"BLENDER-v5 not a whole file")
    env = {node_groups.prebuilt.ENV: str(cache)}
    first = run_check("prebuilt_check.py", scene, env=env)
    second = run_check("prebuilt_check.py", scene, env=env)
    assert first["had"] and second["had"] and second["file"]
    assert second["mesh"] == first["mesh"]  # the same sea, to the bit
    assert second["groups"] == first["groups"] and "SeaWater Sea" in first["groups"]
    assert not first["copies"] and not second["copies"]
    assert second["took"] < first["took"] / 5, (first["took"], second["took"])
    assert [p.name for p in cache.iterdir()] == [kept.name]  # no temporary file left behind


def test_a_file_that_has_the_groups_appends_none():
    """Appending beside groups already here would make .001 copies of them."""
    import bpy

    node_groups.surface.ensure()
    before = sorted(g.name for g in bpy.data.node_groups)
    assert not node_groups.prebuilt.load()
    assert sorted(g.name for g in bpy.data.node_groups) == before


def test_an_empty_setting_keeps_no_file(monkeypatch):
    monkeypatch.setenv(node_groups.prebuilt.ENV, "")
    assert node_groups.prebuilt.path() is None


def test_only_groups_this_source_built_are_kept(tmp_path, monkeypatch):
    """A library-named group this code did not build (one from an older add-on's file, or edited
    by hand) never reaches the file another process appends."""
    import bpy

    monkeypatch.setenv(node_groups.prebuilt.ENV, str(tmp_path))
    node_groups.surface.ensure()
    name = node_groups.prebuilt.PREFIX + "Hand Made"
    stranger = bpy.data.node_groups.new(name, "ShaderNodeTree")
    try:
        node_groups.prebuilt.store()
        with bpy.data.libraries.load(str(node_groups.prebuilt.path())) as (src, _dst):
            kept = list(src.node_groups)
    finally:
        bpy.data.node_groups.remove(stranger)
    assert node_groups.surface.NAME in kept
    assert name not in kept
    assert [p.name for p in tmp_path.iterdir()] == [node_groups.prebuilt.path().name]
