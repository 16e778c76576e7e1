"""Registration lifecycle and the panels' draw() against the registered properties."""

import bpy
import pytest

import seawater_addon
from seawater_addon.blender.sea import sea_object
from seawater_addon.blender.ui import panels
from seawater_addon.core.params import SeaParams


def registered_names():
    return sorted(c for c in dir(bpy.types) if c.startswith("SEAWATER_"))


def our_handlers():
    return [
        h
        for hs in (
            bpy.app.handlers.frame_change_post,
            bpy.app.handlers.load_post,
            bpy.app.handlers.depsgraph_update_post,
        )
        for h in hs
        if h.__module__.startswith("seawater_addon")
    ]


def test_register_unregister_cycles_leave_nothing_behind(reliability):
    classes = registered_names()
    assert "SEAWATER_PT_main" in classes
    groups = len(bpy.data.node_groups)
    ours = our_handlers()
    assert len(ours) == 4  # fast playback, floor caustics, migration on load, the sun's link
    for _ in range(100):
        seawater_addon.unregister()
        try:
            assert registered_names() == []
            assert "seawater" not in bpy.types.Object.bl_rna.properties
            assert "seawater" not in bpy.types.Scene.bl_rna.properties
            assert our_handlers() == []
        finally:
            seawater_addon.register()
    assert our_handlers() == ours
    reliability("unregister/register cycles without leaked classes, properties or handlers", 100)
    assert registered_names() == classes
    assert len(bpy.data.node_groups) == groups  # registering builds no data


def test_seas_survive_disable_and_enable(scene):
    obj = sea_object.create_sea(scene.collection, SeaParams(extent="PATCH", resolution=16, waves=4, wind_speed=12.0))
    z = sea_object.evaluated_positions(obj)[:, 2].copy()
    seawater_addon.unregister()
    seawater_addon.register()
    assert obj.seawater.is_sea and obj.seawater.wind_speed == 12.0
    assert (sea_object.evaluated_positions(obj)[:, 2] == z).all()


class Recorder:
    """A stand-in for bpy's UILayout that checks every property it is asked to draw."""

    def __init__(self, log):
        self.log = log
        self.use_property_split = False

    def prop(self, data, name, **kw):
        if name.startswith('["'):  # an ID property, such as a Geometry Nodes modifier's input
            assert name[2:-2] in data, f"{type(data).__name__} has no ID property {name!r}"
        else:
            assert name in data.bl_rna.properties, f"{type(data).__name__} has no property {name!r}"
        self.log.append(("prop", name))

    def operator(self, idname, **kw):
        mod, op = idname.split(".")
        assert hasattr(getattr(bpy.ops, mod), op), idname
        self.log.append(("operator", idname))
        return OperatorProps(idname)

    def menu(self, idname, **kw):
        assert hasattr(bpy.types, idname), idname
        self.log.append(("menu", idname))

    def label(self, **kw):
        self.log.append(("label", kw.get("text")))

    def __getattr__(self, name):  # row(), column(), box() ... return nested recorders
        return lambda *a, **k: Recorder(self.log)


class OperatorProps:
    """What layout.operator() returns: setting a property must name a real one."""

    def __init__(self, idname):
        mod, op = idname.split(".")
        object.__setattr__(self, "_props", getattr(getattr(bpy.ops, mod), op).get_rna_type().properties)

    def __setattr__(self, name, value):
        assert name in self._props, f"operator has no property {name!r}"


class Ctx:
    def __init__(self, obj, scene):
        self.active_object = obj
        self.scene = scene


@pytest.mark.parametrize("panel", panels.classes, ids=lambda c: c.__name__)
def test_every_panel_draws_registered_properties(scene, panel):
    from seawater_addon.blender.look import shading

    mat = shading.sea_material()
    obj = sea_object.create_sea(scene.collection, SeaParams(extent="PATCH", resolution=8, waves=2), material=mat)
    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
    scene.collection.objects.link(sun)
    if panel is panels.SEAWATER_PT_float:  # drawn for an object that floats on the sea
        from seawater_addon.blender.sea import floating

        boat = bpy.data.objects.new("boat", bpy.data.meshes.new("boat"))
        scene.collection.objects.link(boat)
        floating.add_float(boat, obj, length=4.0, beam=1.5, draft=0.2)
        obj = boat
    ctx = Ctx(obj, scene)
    if hasattr(panel, "poll"):
        assert panel.poll(ctx)
    log = []
    fake = type("P", (), {"layout": Recorder(log)})()
    panel.draw(fake, ctx)
    assert log, "the panel drew nothing"


def test_float_panel_names_the_sea_and_lists_the_float_settings(scene):
    from seawater_addon.blender.sea import floating

    sea = sea_object.create_sea(scene.collection, SeaParams(extent="PATCH", resolution=8, waves=2))
    boat = bpy.data.objects.new("boat", bpy.data.meshes.new("boat"))
    scene.collection.objects.link(boat)
    assert not panels.SEAWATER_PT_float.poll(Ctx(boat, scene))
    floating.add_float(boat, sea, length=4.0, beam=1.5, draft=0.2, damping=0.5)
    log = []
    panels.SEAWATER_PT_float.draw(type("P", (), {"layout": Recorder(log)})(), Ctx(boat, scene))
    assert ("label", f"Floats on {sea.name}") in log
    assert sum(kind == "prop" for kind, _ in log) == len(floating.SETTINGS)


def test_sea_panel_lists_every_setting(scene):
    obj = sea_object.create_sea(scene.collection, SeaParams(extent="PATCH", resolution=8, waves=2))
    log = []
    panels.SEAWATER_PT_sea.draw(type("P", (), {"layout": Recorder(log)})(), Ctx(obj, scene))
    drawn = {n for kind, n in log if kind == "prop"}
    assert {
        "size",
        "resolution",
        "spectrum",
        "wind_speed",
        "wind_direction",
        "choppiness",
        "seed",
        "tile",
        "loop_period",
    } <= drawn


def test_buttons_say_why_they_are_greyed_out(scene):
    scene.collection.objects.link(bpy.data.objects.new("plain", bpy.data.meshes.new("plain")))
    bpy.context.view_layer.objects.active = scene.objects["plain"]
    assert not bpy.ops.seawater.update_sea.poll()
    # Blender shows the poll message on the greyed-out button and puts it in the refusal.
    with pytest.raises(RuntimeError, match="The active object is not a sea"):
        bpy.ops.seawater.update_sea()
    with pytest.raises(RuntimeError, match="The active object is not a sea"):
        bpy.ops.seawater.bake_sea()


def test_lighting_panel_offers_the_sky_below_the_horizon(scene):
    """Under a Sky Texture world: the mirror's button; once mirrored, what it shows and, after an
    IOR edit, the button that matches it (look/sky_below.py, ui/ops_sky.py)."""
    from seawater_addon.blender import compat
    from seawater_addon.blender.look import shading, sky_below

    mat = shading.sea_material()
    obj = sea_object.create_sea(scene.collection, SeaParams(extent="PATCH", resolution=8, waves=2), material=mat)
    before, world = scene.world, compat.new_world("panel sky")
    tex = world.node_tree.nodes.new("ShaderNodeTexSky")
    world.node_tree.links.new(tex.outputs["Color"], world.node_tree.nodes["Background"].inputs["Color"])
    scene.world = world

    def drawn():
        log = []
        panels.SEAWATER_PT_lighting.draw(type("P", (), {"layout": Recorder(log)})(), Ctx(obj, scene))
        return [entry for entry in log if entry[0] == "operator" and entry[1] == "seawater.sky_below_horizon"], [
            text for kind, text in log if kind == "label" and text and "horizon" in text
        ]

    try:
        assert drawn() == ([("operator", "seawater.sky_below_horizon")], [])
        sky_below.mirror_below_horizon(world.node_tree, tex, 1.333)
        ops, labels = drawn()
        assert len(ops) == 1 and labels == ["Below the horizon: a calm sea's reflection (IOR 1.333)"]
        shading.surface_node(mat).inputs["IOR"].default_value = 1.5
        assert len(drawn()[0]) == 2  # Match the Sea's IOR, and The World's Own Sky
    finally:
        scene.world = before
        bpy.data.worlds.remove(world)


def test_lighting_panel_says_when_eevee_cannot_copy_the_sky(scene):
    """A world the sea's material cannot copy (look/sky_below.world_background: here a Noise
    Texture) gets a line saying so, as EEVEE then shows it unbent from under the water; a
    constant colour does not."""
    from seawater_addon.blender import compat
    from seawater_addon.blender.look import shading

    mat = shading.sea_material()
    obj = sea_object.create_sea(scene.collection, SeaParams(extent="PATCH", resolution=8, waves=2), material=mat)
    before, world = scene.world, compat.new_world("panel noise")
    scene.world = world

    def labels():
        log = []
        panels.SEAWATER_PT_lighting.draw(type("P", (), {"layout": Recorder(log)})(), Ctx(obj, scene))
        return [text for kind, text in log if kind == "label" and text and "not copied" in text]

    try:
        assert labels() == []
        noise = world.node_tree.nodes.new("ShaderNodeTexNoise")
        world.node_tree.links.new(noise.outputs["Color"], world.node_tree.nodes["Background"].inputs["Color"])
        assert labels() == ["EEVEE under water: this sky is not copied"]
    finally:
        scene.world = before
        bpy.data.worlds.remove(world)
