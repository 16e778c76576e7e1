"""Every operator property and sea setting at invalid values: a named error or a clamped value, never
a crash, a traceback from our code, or a half-built scene."""

import math
import os

import bpy
import numpy as np
import pytest

from seawater_addon.blender.sea import sea_object
from seawater_addon.core.params import SEA

pytestmark = pytest.mark.slow

WEIRD = {
    "FLOAT": [math.nan, math.inf, -math.inf, 1e308, -1e308, 0.0, -1.0, 1e-320, "x", None, [1.0], True],
    "INT": [0, -1, 2**31 - 1, -(2**31), 2**40, 1.5, math.nan, "3", None, True],
    "ENUM": ["", "NOT_AN_ITEM", "jonswap", 3, None],
    "STRING": ["", "x" * 5000, "../../../etc/passwd", "\u00e9\u00e8", 5, None],
    "BOOLEAN": [2, -1, "yes", None, 0.5],
}
SKIP = {"rna_type"}


def _names_it(err, prop):
    """bpy's own refusals name the property, or for an enum list the allowed items (a non-string
    enum value gets bpy's bare "expected a string enum", which we cannot change)."""
    msg = str(err)
    if prop.type == "ENUM":
        return (
            prop.identifier in msg
            or all(i.identifier in msg for i in prop.enum_items)
            or "expected a string enum" in msg
        )
    return prop.identifier in msg


def _names_a_parameter(msg, known):
    """An error of ours: "<parameter>: expected <range>, got <value>", or for a combination
    "<parameter>: <why>; raise <parameter> or <parameter>" (a grid too coarse for its band)."""
    name, sep, rest = msg.partition(": ")
    if not sep or name not in known:
        return False
    return "expected" in rest or ("; raise " in rest and all(w in known for w in _raised(rest)))


def _raised(rest):
    return rest.split("; raise ", 1)[1].replace(" or ", " ").split()


def _counts():
    return {k: len(getattr(bpy.data, k)) for k in ("objects", "meshes", "node_groups", "materials", "images")}


def _props(rna):
    return [p for p in rna.properties if p.identifier not in SKIP and not p.is_readonly]


def _sea_ops():
    return [getattr(bpy.ops.seawater, n) for n in dir(bpy.ops.seawater)]


@pytest.fixture
def sea(scene):
    """A sea under a Sky Texture world: every operator's poll passes (sky_below_horizon's needs one)."""
    from seawater_addon.blender import compat

    before, world = scene.world, compat.new_world("fuzz sky")
    tex = world.node_tree.nodes.new("ShaderNodeTexSky")
    world.node_tree.links.new(tex.outputs["Color"], world.node_tree.nodes["Background"].inputs["Color"])
    scene.world = world
    bpy.ops.seawater.add_sea(extent="PATCH", resolution=8, waves=2)
    yield bpy.context.active_object
    scene.world = before
    bpy.data.worlds.remove(world)


def test_every_operator_property_at_invalid_values(sea, reliability):
    tried = errors = 0
    for op in _sea_ops():
        rna = op.get_rna_type()
        if op.idname() == "SEAWATER_OT_add_sea_preset":
            continue  # writes files: see test_saved_presets_round_trip
        for prop in _props(rna):
            for value in WEIRD[prop.type]:
                bpy.context.view_layer.objects.active = sea
                sea.select_set(True)
                before, names = _counts(), set(bpy.data.objects)
                tried += 1
                try:
                    result = op(**{prop.identifier: value})
                except (TypeError, ValueError, OverflowError) as e:  # bpy refused the value itself
                    assert _names_it(e, prop), str(e)
                    errors += 1
                    assert _counts() == before
                    continue
                except RuntimeError as e:  # our self.report: the message names a parameter
                    msg = str(e)
                    assert msg.startswith("Error: "), msg
                    known = {*SEA, *(p.identifier for p in _props(rna)), "frame range"}
                    assert _names_a_parameter(msg[len("Error: ") :].strip(), known), msg
                    assert "Traceback" not in msg, msg
                    errors += 1
                    assert _counts() == before, (op.idname(), prop.identifier, value)
                    continue
                assert result in ({"FINISHED"}, {"CANCELLED"}), result
                # accepted: Blender clamped the value into the property's range; what was built is valid
                for obj in set(bpy.data.objects) - names:
                    assert obj.seawater.is_sea and obj.seawater.error == ""
                    assert np.isfinite(sea_object.evaluated_positions(obj)).all()
                    bpy.data.objects.remove(obj)
    reliability("operator property values tried (NaN, inf, huge, wrong type, empty, unknown enum)", tried)
    reliability("of them refused with a named error", errors)


def test_every_sea_setting_at_invalid_values_keeps_the_last_good_sea(sea, reliability):
    good = sea_object.evaluated_positions(sea).copy()
    tried = 0
    for prop in _props(sea.seawater.bl_rna):
        if prop.identifier not in SEA:  # bookkeeping (name, is_sea, error) and the playback switch
            continue
        spec = SEA[prop.identifier]
        for value in WEIRD[prop.type]:
            tried += 1
            old = getattr(sea.seawater, prop.identifier)
            try:
                setattr(sea.seawater, prop.identifier, value)
            except (TypeError, ValueError, OverflowError) as e:
                assert _names_it(e, prop), str(e)
                assert getattr(sea.seawater, prop.identifier) == old
                continue
            now = getattr(sea.seawater, prop.identifier)
            pos = sea_object.evaluated_positions(sea)
            assert np.isfinite(pos).all(), (prop.identifier, value)
            if sea.seawater.error:  # refused: the message names a parameter and its range
                assert _names_a_parameter(sea.seawater.error, SEA), sea.seawater.error
                assert pos.shape == good.shape
            else:
                spec.check(now)  # accepted values are clamped into the documented range
            setattr(sea.seawater, prop.identifier, old)
            assert sea.seawater.error == "", (prop.identifier, value, sea.seawater.error)
    assert np.allclose(sea_object.evaluated_positions(sea), good)
    reliability("sea settings set to invalid values in the panel's properties", tried)


def test_saved_presets_round_trip(sea, reliability):
    """An artist saves a preset, changes the sea, picks the preset again; odd names are refused or sanitised."""
    from seawater_addon.blender.look import shading
    from seawater_addon.blender.ui import ops_presets

    surface = shading.surface_node(sea.active_material).inputs  # the Shading panel's fields
    sea.seawater.wind_speed, sea.seawater.seed = 13.5, 77
    surface["Water Color"].default_value = (0.3, 0.2, 0.1, 1.0)
    surface["Roughness"].default_value, surface["Reflection"].default_value = 0.25, 0.0
    assert bpy.ops.seawater.add_sea_preset(name="My Windy Sea") == {"FINISHED"}
    # tests/conftest.py points BLENDER_USER_RESOURCES at a temporary folder
    folder = bpy.utils.user_resource("SCRIPTS", path="presets/" + ops_presets.SUBDIR)
    files = [f for f in os.listdir(folder) if f.endswith(".py")]
    assert files == ["My_Windy_Sea.py"]
    sea.seawater.wind_speed, sea.seawater.seed = 4.0, 1
    surface["Water Color"].default_value = (0.0, 0.0, 0.0, 1.0)
    surface["Roughness"].default_value, surface["Reflection"].default_value = 0.0, 1.0
    bpy.ops.script.execute_preset(filepath=f"{folder}/{files[0]}", menu_idname="SEAWATER_MT_sea_presets")
    assert sea.seawater.wind_speed == pytest.approx(13.5) and sea.seawater.seed == 77
    # the shading comes back too, as the built-in presets bring their colours
    assert tuple(surface["Water Color"].default_value) == pytest.approx((0.3, 0.2, 0.1, 1.0))
    assert (surface["Roughness"].default_value, surface["Reflection"].default_value) == pytest.approx((0.25, 0.0))
    # the panel's "-": removes the preset picked last (the menu's label names it)
    assert bpy.ops.seawater.add_sea_preset(remove_active=True) == {"FINISHED"}
    assert [f for f in os.listdir(folder) if f.endswith(".py")] == []
    tried = 0
    for name in WEIRD["STRING"]:
        tried += 1
        try:
            bpy.ops.seawater.add_sea_preset(name=name)
        except (TypeError, RuntimeError) as e:
            assert "name" in str(e) or "Error" in str(e), str(e)
    for f in os.listdir(folder):
        assert f.endswith(".py") and "/" not in f and ".." not in f
    reliability("preset names tried when saving presets", tried)
