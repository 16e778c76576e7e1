"""EEVEE takes a share of a low mirror from the world along R (optics.eevee_sky_share, the copy of
the world in look/sky_below.py): the copy must be the world itself, as EEVEE's own reflection of
it is.

With ray tracing off, EEVEE's reflections come from the world's probe, so the material taking a
share of them from its copy of the world, mirrored below the horizon as the world is, must change
nothing. The default scene's waves send many mirror directions near the level and below it: the
share taken and nothing added in its place shows there, as does (in 5.x, whose sky is dark below
the horizon) a copy that forgot the mirror (the sky looked up along R itself). A world that is not
mirrored (an HDRI's ground) differs from the copy below the horizon, as it differs from the sea
Cycles' rays meet there: test_hdri_world.py measures that against Cycles.
"""

from pathlib import Path

import numpy as np
import pytest

from seawater_addon.blender.batch import render_setup, renderer, scene_build
from seawater_addon.blender.look import images, shading, sky_below
from seawater_addon.core.scene_file import load_scene

pytestmark = pytest.mark.render


def test_eevee_s_share_of_the_mirror_from_the_world_is_the_world_s_own_reflection(root, tmp_path):
    import bpy

    scene = scene_build.build_scene(load_scene(root / "sample_scenes" / "default.toml"))
    try:
        render_setup.configure(scene, "EEVEE", samples=4, resolution=(160, 90), deterministic=True)
        scene.eevee.use_raytracing = False  # every reflection from the world's probe
        sea = next(o for o in scene.objects if shading.surface_node(o.active_material) is not None)
        nt = sea.active_material.node_tree
        out = nt.nodes[shading.OUTPUTS["EEVEE"]].inputs["Surface"]
        assert out.links[0].from_node.name == sky_below.ADD  # the share and the copy are drawn

        def render(tag):
            path = Path(tmp_path) / f"{tag}.png"
            renderer.render_still(scene, path)
            return images.read_image(path)[..., :3]

        shared = render("shared")
        nt.links.new(shading.surface_node(sea.active_material).outputs["Shader"], out)  # no share
        probe_only = render("probe_only")
        nt.links.new(nt.nodes[sky_below.ADD].outputs["Shader"], out)
        group = shading.surface_node(sea.active_material)
        nt.links.new(group.outputs["R"], shading.input_socket(nt.nodes[sky_below.SKY], "Vector"))
        unmirrored = render("unmirrored")
        for link in list(group.outputs["Sky Mirror Weight"].links):
            to = link.to_socket  # the share taken from the trace, nothing in its place
            nt.links.remove(link)
            to.default_value = 0.0
        no_copy = render("no_copy")
    finally:
        bpy.data.scenes.remove(scene)
    sea_rows = slice(45, 90)  # the camera looks at the horizon: the lower half is sea
    same, broken, missing = (np.abs(x - probe_only)[sea_rows].mean() for x in (shared, unmirrored, no_copy))
    print(f"with the share against the probe alone: {same:.5f}; unmirrored: {broken:.5f}; no copy: {missing:.5f}")
    # Measured: 4e-5 on 5.2, 5.0 and 4.5; no copy 0.005; unmirrored 0.0010 on 5.2 and 5.0, 0.00017
    # on 4.5, whose sky is not dark below the horizon. The share is at most a quarter, of the
    # mirror directions under 0.08 alone.
    assert same < 3e-4
    assert missing > 10.0 * same
    assert bpy.app.version < (5, 0, 0) or broken > 10.0 * same


@pytest.mark.parametrize("made", ["group 17", "session 26"])
def test_a_material_made_before_the_copy_along_r_gets_it_whole_and_once(scene, made):
    """A sea material of surface group 17 held the copy of the world along T alone, one of session
    26 a switch (sky_below.STALE) to the world's own sky below the horizon: the re-derive a file
    load runs on its seas (derive.on_load: update_sea) builds the whole copy, and a second look at
    the world changes nothing."""
    import bpy

    from seawater_addon.blender import compat
    from seawater_addon.blender.sea import derive

    world = compat.new_world("sky for a made-before material")
    tex = world.node_tree.nodes.new("ShaderNodeTexSky")
    world.node_tree.links.new(tex.outputs["Color"], world.node_tree.nodes["Background"].inputs["Color"])
    sky_below.mirror_below_horizon(world.node_tree, tex, 1.333)
    scene.world = world
    assert bpy.ops.seawater.add_sea(extent="PATCH", resolution=16, waves=4) == {"FINISHED"}
    material = bpy.context.active_object.active_material
    nt = material.node_tree
    assert sky_below.show_sky(material, world)
    fresh = sorted(n.bl_idname for n in nt.nodes)
    frame = nt.nodes[sky_below.COPY_FRAME]
    if made == "group 17":
        for node in [n for n in nt.nodes if n.parent == frame]:
            nt.nodes.remove(node)
        nt.nodes.remove(frame)
    else:
        switch = nt.nodes.new("ShaderNodeValue")
        switch.name, switch.parent = sky_below.STALE, frame
    assert derive.update_sea(bpy.context.active_object, scene)
    assert sky_below.STALE not in nt.nodes
    assert sorted(n.bl_idname for n in nt.nodes) == fresh
    sky = nt.nodes[sky_below.SKY]
    assert sky.bl_idname == "ShaderNodeTexSky" and shading.input_socket(sky, "Vector").links
    assert nt.nodes[sky_below.ALONG_R_IOR].outputs[0].default_value == pytest.approx(1.333)
    assert nt.nodes[shading.OUTPUTS["EEVEE"]].inputs["Surface"].links[0].from_node.name == sky_below.ADD
    links = len(nt.links)
    assert sky_below.show_sky(material, world)
    assert len(nt.links) == links and sorted(n.bl_idname for n in nt.nodes) == fresh
