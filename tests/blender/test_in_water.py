"""Objects standing in the water (#16 item 1): the sea finds, per vertex, how far its view ray
travels under the surface to an object of its In Water collection, so that EEVEE absorbs what its
refraction shows of a post or a hull over that distance (Cycles traces it); Add Sea gathers the
objects that cross the water, and Blender's startup scene then agrees in both engines."""

import bpy
import numpy as np
import pytest
from check_scripts import run_check
from test_dry_hull import cube
from test_floor_through_water import SCENE as FLOOR_SCENE

from seawater_addon.blender import compat
from seawater_addon.blender.batch import renderer, scene_build, session
from seawater_addon.blender.look import images, shading
from seawater_addon.blender.sea import derive, sea_object
from seawater_addon.core.params import SeaParams
from seawater_addon.core.scene_file import parse_scene
from seawater_addon.node_library import node_groups

CAMERA = np.array([0.0, 0.0, 20.0])
TOP = -1.0  # the submerged box's top face: 4 m square, 1 m down


def sea_over_a_box(scene):
    sea = sea_object.create_sea(
        scene.collection, SeaParams(extent="PATCH", size=10.0, resolution=41, waves=8, wind_speed=4.0, seed=5)
    )
    cam = bpy.data.objects.new("Overhead", bpy.data.cameras.new("Overhead"))
    cam.location = CAMERA
    scene.collection.objects.link(cam)
    sea.seawater.camera = cam
    box = cube(scene, "Submerged Box", (4.0, 4.0, 2.0))
    box.location.z = TOP - 1.0
    return sea, box


def object_path(sea):
    dg = bpy.context.evaluated_depsgraph_get()
    dg.update()
    co = sea_object.evaluated_attribute(sea, "position", dg)
    return co, sea_object.evaluated_attribute(sea, node_groups.sea.ATTR_OBJECT_PATH, dg)


def test_the_view_ray_s_distance_to_an_object_under_the_surface_is_hand_derived(scene):
    sea, box = sea_over_a_box(scene)
    dg = bpy.context.evaluated_depsgraph_get()
    dg.update()
    ev = sea.evaluated_get(dg).data
    assert node_groups.sea.ATTR_OBJECT_PATH not in ev.attributes  # no collection: nothing computed
    collection = bpy.data.collections.new("Test In Water")
    collection.objects.link(box)
    sea.seawater.in_water = collection  # as the panel sets it
    co, path = object_path(sea)
    # EEVEE refracts the thin surface's rays unbent (docs/light-model.md), so the ray goes on from
    # the vertex P along the view direction u = (P - C) / |P - C| and meets the box's top z = TOP
    # after (P.z - TOP) |P - C| / (C.z - P.z).
    dist = np.linalg.norm(co - CAMERA, axis=1)
    expected = (co[:, 2] - TOP) * dist / (CAMERA[2] - co[:, 2])
    over = np.all(np.abs(co[:, :2]) < 1.5, axis=1)  # rays reach the top at under 1.65 m from the axis
    away = np.any(np.abs(co[:, :2]) > 3.5, axis=1)  # and here past 4 m at the box's bottom, z = -3
    assert over.sum() > 100 and away.sum() > 100
    assert np.all(path[over, 1] == 1.0) and np.all(path[away] == 0.0)
    assert np.abs(path[over, 0] - expected[over]).max() < 1e-3
    assert np.ptp(co[over, 2]) > 0.05  # the waves move the vertices: the heights enter the distance
    # The box moves: the distances follow with no Python (a modifier input, not a copy).
    box.location.z -= 0.5
    _co, moved = object_path(sea)
    assert np.abs(moved[over, 0] - path[over, 0] - 0.5 * dist[over] / (CAMERA[2] - co[over, 2])).max() < 1e-3
    bpy.data.collections.remove(collection)


def test_add_sea_gathers_what_crosses_the_water(scene):
    post = cube(scene, "Post", (2.0, 2.0, 4.0))  # from 2 m down to 2 m up
    rock = cube(scene, "Rock", (1.0, 1.0, 1.0))
    rock.location.z = -3.0  # all under: the artist adds it when EEVEE should see it at its depth
    gull = cube(scene, "Gull", (0.3, 0.3, 0.3))
    gull.location.z = 4.0
    hidden = cube(scene, "Proxy", (1.0, 1.0, 2.0))
    hidden.hide_render = True
    assert bpy.ops.seawater.add_sea(extent="PATCH", size=40.0, resolution=64) == {"FINISHED"}
    sea = bpy.context.active_object
    collection = sea.seawater.in_water
    assert collection is not None and post.name in collection.objects
    assert not {rock.name, gull.name, hidden.name, sea.name} & set(collection.objects.keys())
    mod = sea_object.sea_modifier(sea)
    ident = node_groups.groups.socket_identifier(mod.node_group, "In Water")
    assert compat.modifier_input(mod, ident) == collection
    cam = bpy.data.objects.new("Gull's Eye", bpy.data.cameras.new("Gull's Eye"))
    cam.location = CAMERA
    scene.collection.objects.link(cam)
    sea.seawater.camera = cam
    _co, path = object_path(sea)
    assert (path[:, 1] == 1.0).any()  # the post is seen under the water
    # The sea put in its own collection would read its own geometry: refused, named, kept as it was.
    collection.objects.link(sea)
    assert not derive.update_sea(sea, scene)
    assert "in_water" in sea.seawater.error and sea.name in sea.seawater.error
    collection.objects.unlink(sea)
    assert derive.update_sea(sea, scene) and not sea.seawater.error
    bpy.data.collections.remove(collection)


def test_a_material_from_before_reads_the_path_on_the_next_derive(scene):
    sea, _box = sea_over_a_box(scene)
    material = shading.sea_material(sea_object.params_of(sea), scene=scene)
    sea_object.set_material(sea, material)
    nt = material.node_tree
    group = nt.nodes[shading.GROUP_NODE]
    assert group.inputs["Object Path"].is_linked
    nt.nodes.remove(nt.nodes[shading.OBJECT_PATH])  # as a material made before it
    assert not group.inputs["Object Path"].is_linked
    assert derive.update_sea(sea, scene)
    source = group.inputs["Object Path"].links[0].from_node
    assert source.attribute_name == node_groups.sea.ATTR_OBJECT_PATH


def _post_over_a_floor(tmp_path, engine, samples, linked=True):
    """A black post standing in 2.5 m of water over the sand floor of test_floor_through_water's
    view (192x108): display values, and the rows and columns just under its waterline."""
    from bpy_extras.object_utils import world_to_camera_view
    from mathutils import Vector

    w, h = 192, 108
    spec = {**FLOOR_SCENE, "render": {**FLOOR_SCENE["render"], "engine": engine, "resolution": [w, h]}}
    scene = scene_build.build_scene(parse_scene(spec))
    session.make_current(scene)
    scene.cycles.samples = scene.eevee.taa_render_samples = samples
    post = cube(scene, "Post", (1.0, 1.0, 4.0))  # from 2 m under the surface to 2 m above it
    post.location = (0.0, 2.0, 0.0)
    black = bpy.data.materials.new("Black Post")
    black.diffuse_color = (0.01, 0.01, 0.01, 1.0)
    if black.node_tree is not None:  # 4.5 makes the tree only with use_nodes
        black.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.01, 0.01, 0.01, 1.0)
    post.data.materials.append(black)
    sea = next(o for o in scene.objects if o.seawater.is_sea)
    sea_object.gather_in_water(sea, scene, scene.collection)  # as Add Sea does
    if not linked:  # a material that reads no Object Path: EEVEE shows the known floor there
        nt = sea.active_material.node_tree
        nt.nodes.remove(nt.nodes[shading.OBJECT_PATH])
    path = tmp_path / f"post_{engine}_{linked}.exr"
    renderer.render_still(scene, path)
    px = np.clip(images.read_image(path)[..., :3], 0.0, 1.0) ** (1.0 / 2.2)
    edge = world_to_camera_view(scene, scene.camera, Vector((0.0, 1.5, 0.0)))  # its front face's waterline
    row, col = round((1.0 - edge.y) * h), round(edge.x * w)
    return px[row + 2 : row + 9, col - 6 : col + 6]


@pytest.mark.slow
def test_eevee_shows_a_post_under_the_water_over_a_known_floor_as_cycles_does(tmp_path):
    """Where the view ray meets an object before the known floor, EEVEE shows the object, not the
    floor's lookup. Measured just under a black post's waterline (display values): Cycles 0.14-0.19,
    EEVEE 0.15-0.20; with the floor looked up there (no Object Path) 0.37-0.50, the sand behind.
    Blender 5.0's EEVEE at the screen trace's precision 0 (render_setup) draws the post's face 0.030
    darker in the mean (0.122 against Cycles' 0.152; within 0.03 at precision 1): the bound is 0.04,
    still well short of the floor's lookup."""
    cycles = _post_over_a_floor(tmp_path, "CYCLES", 32)
    eevee = _post_over_a_floor(tmp_path, "EEVEE", 4)
    floor_lookup = _post_over_a_floor(tmp_path, "EEVEE", 4, linked=False)
    assert abs(eevee.mean() - cycles.mean()) < 0.04, (eevee.mean(), cycles.mean())
    assert floor_lookup.mean() - cycles.mean() > 0.15, (floor_lookup.mean(), cycles.mean())


@pytest.mark.render
def test_blender_s_startup_scene_s_eevee_matches_cycles(tmp_path):
    """Issue #16: the bound holds after a default Add Sea in Blender's own startup scene. Measured
    at 320x180 (EEVEE 8 / Cycles 32): 0.0070 / 0.7 %. At 160x90 (EEVEE 4) it was 0.0075 / 1.6 %
    with the screen trace's precision at 1 and is 0.0080 / 3.0 % at 0 (startup_agreement_check);
    0.0135 / 7.6 % before the sea knew the cube (EEVEE absorbed its submerged half over the sea's
    200 m) and EEVEE's spatial reuse smeared the cube's reflection; each alone left 3.5 % and
    5.0 % of blocks apart."""
    result = run_check("startup_agreement_check.py", tmp_path, timeout=600)
    print(f"startup scene, EEVEE vs Cycles: {result['text']}")
    assert result["in_water"] == ["Cube"]
    assert min(result["std"]) > 0.05  # real pictures: the cube, the sea, its reflection
    assert result["within"], result["text"]
