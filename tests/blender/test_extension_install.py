"""The built zip validates, installs into an isolated user folder, enables, and cleans up."""

import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from check_scripts import run_check

pytestmark = pytest.mark.slow

SHIPPED_TOP = {"__init__.py", "blender_manifest.toml", "LICENSE", "seawater_addon", "node_groups"}


@pytest.fixture(scope="module")
def built_zip(tmp_path_factory, root):
    import bpy

    scripts = Path(bpy.utils.resource_path("LOCAL")) / "scripts"
    cli = scripts / "addons_core" / "bl_pkg" / "cli" / "blender_ext.py"
    tags = scripts / "modules" / "_bpy_internal" / "extensions" / "tags.py"
    out = tmp_path_factory.mktemp("dist")
    for cmd in (["validate", str(root)], ["build", "--source-dir", str(root), "--output-dir", str(out)]):
        r = subprocess.run([sys.executable, str(cli), *cmd, "--valid-tags", str(tags)], capture_output=True, text=True)
        assert r.returncode == 0, r.stdout + r.stderr
    (zip_path,) = out.glob("seawater-*.zip")
    return zip_path


def test_zip_holds_the_addon_and_node_groups_only(built_zip):
    names = zipfile.ZipFile(built_zip).namelist()
    assert {n.split("/")[0] for n in names} == SHIPPED_TOP
    assert "node_groups/optics.py" in names and "seawater_addon/core/waves.py" in names
    assert not any("__pycache__" in n or n.startswith("tests") for n in names)


def test_install_enable_disable_reenable(built_zip, tmp_path, root):
    # The installed zip, not the checkout: no PYTHONPATH to the repository.
    env = {"BLENDER_USER_RESOURCES": str(tmp_path / "user"), "PYTHONPATH": ""}
    res = run_check("install_check.py", built_zip, tmp_path / "render.png", env=env, cwd=tmp_path)
    assert res["enabled"]
    inst = res["installed"]
    assert {"add_sea", "generate_normal_map", "update_sea"} <= set(inst["operators"])
    assert {"SEAWATER_PT_main", "SEAWATER_PT_sea", "SEAWATER_PT_shading", "SEAWATER_OT_add_sea"} <= set(inst["classes"])
    assert (inst["object_prop"], inst["scene_prop"]) == ("SEAWATER_PG_sea", "SEAWATER_PG_scene")
    # the installed copy found its node groups, as a sibling package inside the extension
    assert res["node_groups_module"] == "bl_ext.user_default.seawater.node_groups"
    assert {"SeaWater Sea", "SeaWater Surface", "SeaWater Fresnel", "SeaWater Beckmann"} <= set(res["node_groups"])
    # ... and kept them, built, in the extension's own user folder for the next session
    (kept,) = res["node_groups_kept"]
    assert kept.startswith("node-groups-") and kept.endswith(".blend")
    assert res["sea_vertices"] == 16 * 16
    assert 0.02 < res["render_mean"] < 0.98  # the installed add-on's sea renders (not black, not blank)
    # disabling leaves nothing behind; re-enabling restores everything
    assert res["disabled"] == res["baseline"]
    assert res["reenabled"] == inst
