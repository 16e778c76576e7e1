"""A dry hull (#18 item 3): the sea's surface inside a closed mesh is removed, in the geometry
both engines render, so no water shows inside a boat."""

import bmesh
import bpy
import numpy as np
from motion import evaluated_vertices, rigid_motion

from seawater_addon.blender.batch import renderer
from seawater_addon.blender.look import images
from seawater_addon.blender.sea import floating, sea_object
from seawater_addon.core.params import SeaParams

HALF = np.array([0.9, 1.9, 0.45])  # the hull proxy's half extents (a 1.8 x 3.8 x 0.9 m box)


def cube(scene, name, size, open_top=False):
    me = bpy.data.meshes.new(name)
    bm = bmesh.new()
    bmesh.ops.create_cube(bm, size=1.0)
    bmesh.ops.scale(bm, vec=size, verts=bm.verts)
    if open_top:
        bmesh.ops.delete(bm, geom=[f for f in bm.faces if f.normal.z > 0.5], context="FACES_ONLY")
    bm.to_mesh(me)
    bm.free()
    obj = bpy.data.objects.new(name, me)
    scene.collection.objects.link(obj)
    return obj


def choppy_sea(scene):
    return sea_object.create_sea(
        scene.collection,
        SeaParams(extent="PATCH", size=24.0, resolution=97, waves=8, choppiness=0.8, wind_speed=3.0, seed=2),
    )


def surface(sea):
    dg = bpy.context.evaluated_depsgraph_get()
    dg.update()
    me = sea.evaluated_get(dg).data
    co = np.empty(len(me.vertices) * 3, np.float32)
    me.vertices.foreach_get("co", co)
    corners = np.empty(len(me.loops), np.int32)
    me.loops.foreach_get("vertex_index", corners)
    return co.reshape(-1, 3), corners.reshape(-1, 4)  # a grid: quads


def test_no_face_of_the_sea_lies_inside_the_hull(scene):
    sea = choppy_sea(scene)
    co, quads = surface(sea)
    hull = cube(scene, "Dry Hull", 2.0 * HALF)  # at the origin, across the surface
    sea.seawater.hull = hull  # as the panel sets it
    kept_co, kept = surface(sea)

    def inside(q, points):
        return np.all(np.abs(points[q]) < HALF, axis=-1)  # (faces, 4): which corners are inside

    assert not inside(kept, kept_co).all(axis=1).any(), "a face inside the hull is left"
    whole = inside(quads, co).all(axis=1)
    assert whole.sum() > 40  # the test had faces to remove (~80 cells of 0.25 m fit in 1.8 x 3.8 m)
    assert len(kept) == len(quads) - whole.sum()  # and only those went: no hole outside the hull
    sea.seawater.hull = None
    assert len(surface(sea)[1]) == len(quads)


def test_a_hull_that_floats_on_its_own_sea_stays_dry(scene):
    """The sea reads the hull and the hull floats on the sea: the float reads the sea's Waves
    object, not its surface, so there is no dependency cycle and the cut follows the moved hull."""
    sea = choppy_sea(scene)
    hull = cube(scene, "Dry Hull", 2.0 * HALF)
    floating.add_float(hull, sea, length=4.0, beam=2.0, draft=0.35)
    sea.seawater.hull = hull
    assert sea.seawater.error == ""
    rest = np.array([v.co[:] for v in hull.data.vertices])
    for frame in (5, 40):
        scene.frame_set(frame)
        co, quads = surface(sea)
        moved = evaluated_vertices(hull)
        assert np.abs(moved - rest).max() > 0.05  # it floats
        r, t = rigid_motion(rest, moved)
        local = (co - t) @ r  # the sea's vertices in the hull's rest frame
        inside = np.all(np.abs(local[quads]) < HALF, axis=-1).all(axis=1)
        assert not inside.any(), f"frame {frame}: {inside.sum()} faces inside the floating hull"
        assert len(quads) < 96 * 96 - 40  # the cut removed the faces under the hull (a 96 x 96 grid)


def test_no_water_shows_inside_an_open_box(scene, tmp_path):
    """Top-down, Cycles: an open box floating on a choppy sea (a dry hull floating with it), its
    inside an emitting red, the sea an emitting blue. Without the hull the water inside the box
    hides the red floor."""
    others = [o for o in scene.objects if not o.hide_render]  # the startup cube sits at the origin
    sea = choppy_sea(scene)
    boat = cube(scene, "Boat", (2.0, 4.0, 1.0), open_top=True)
    hull = cube(scene, "Dry Hull", 2.0 * HALF)
    for obj in (boat, hull):  # the floor 0.3 m under the surface, the rim 0.7 m above it
        floating.add_float(obj, sea, length=4.0, beam=2.0, draft=-0.2)

    def emission(name, color):
        mat = bpy.data.materials.new(name)
        mat.use_nodes = True
        nt = mat.node_tree
        nt.nodes.clear()
        em = nt.nodes.new("ShaderNodeEmission")
        em.inputs["Color"].default_value = (*color, 1.0)
        out = nt.nodes.new("ShaderNodeOutputMaterial")
        nt.links.new(em.outputs[0], out.inputs["Surface"])
        return mat

    mod = sea_object.sea_modifier(sea)  # the sea's material is its modifier's input
    ident = sea_object.node_groups.groups.socket_identifier(mod.node_group, "Material")
    sea_object.compat.set_modifier_input(mod, ident, emission("Sea Blue", (0.0, 0.0, 1.0)))
    boat.data.materials.append(emission("Boat Red", (1.0, 0.0, 0.0)))
    hull.hide_render = True
    cam = bpy.data.objects.new("Top", bpy.data.cameras.new("Top"))
    scene.collection.objects.link(cam)
    cam.location = (0.0, 0.0, 12.0)
    r = scene.render
    saved = (scene.camera, r.engine, r.resolution_x, r.resolution_y, r.resolution_percentage, scene.cycles.samples)
    saved_format = r.image_settings.file_format  # a scene another test made current may write EXR
    scene.camera = cam
    r.engine, r.resolution_x, r.resolution_y, r.resolution_percentage = "CYCLES", 32, 32, 100
    r.image_settings.file_format = "PNG"
    scene.cycles.samples = 4
    scene.frame_set(17)
    for o in others:
        o.hide_render = True
    try:
        sea.seawater.hull = hull  # as the panel sets it
        dry = _inside_of_box(scene, tmp_path / "dry.png")
        assert (dry[..., 0] > dry[..., 2] + 0.3).all(), "sea pixels inside the hull"
        sea.seawater.hull = None
        wet = _inside_of_box(scene, tmp_path / "wet.png")
        assert (wet[..., 2] > wet[..., 0] + 0.3).any()  # without the hull the water fills the box
    finally:
        for o in others:
            o.hide_render = False
        scene.camera, r.engine, r.resolution_x, r.resolution_y, r.resolution_percentage, scene.cycles.samples = saved
        r.image_settings.file_format = saved_format


def _inside_of_box(scene, path):
    """The box's 1.8 x 3.8 m inside less a sea cell (0.25 m) along its walls, where the water may
    keep to within a cell of them: 0.27 m a pixel in a 32 x 32 render from 12 m."""
    renderer.render_still(scene, path)
    return images.read_image(path)[11:21, 14:18, :3]
