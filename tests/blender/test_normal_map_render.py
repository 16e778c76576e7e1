"""The sphere-disc normal map read back from Cycles (an object-space normal bake)."""

import bpy
import numpy as np
import pytest

from seawater_addon.blender.look import images, sphere
from seawater_addon.core import normalmap as NM

pytestmark = pytest.mark.render
SIZE = 256


def bake_object_normals(scene, obj, size):
    """Cycles' NORMAL bake in object space: the shading normal after the Normal Map node."""
    target = bpy.data.images.new("bake target", size, size, float_buffer=True, is_data=True)
    nt = obj.active_material.node_tree
    node = nt.nodes.new("ShaderNodeTexImage")
    node.image = target
    nt.nodes.active = node
    scene.render.engine = "CYCLES"
    scene.cycles.samples = 1
    scene.cycles.device = "CPU"
    scene.render.bake.margin = 0
    for o in scene.objects:
        o.select_set(False)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    bpy.ops.object.bake(type="NORMAL", normal_space="OBJECT", margin=0, use_clear=True)
    px = np.empty(size * size * 4, np.float32)
    target.pixels.foreach_get(px)
    nt.nodes.remove(node)
    bpy.data.images.remove(target)
    n = px.reshape(size, size, 4)[::-1, :, :3] * 2.0 - 1.0  # to file order (row 0 = v = 1)
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


@pytest.mark.parametrize("resolution, bump_radius", [(10, 0.5), (4, 0.25)])
def test_baked_normals_are_flat_discs_on_a_smooth_sphere(scene, resolution, bump_radius):
    gen = NM.TexGenSphereNormalMap(resolution, bump_radius)
    obj = sphere.add_sphere(
        scene.collection,
        {
            "resolution": resolution,
            "bump_radius": bump_radius,
            "size": SIZE,
            "radius": 1.0,
            "location": (0, 0, 0),
            "color": (0.8, 0.8, 0.8),
        },
        "fig sphere",
    )
    got = bake_object_normals(scene, obj, SIZE)
    u, v = NM.texel_centres(SIZE, SIZE)
    cu, cv, inside = gen.disc(u, v)
    expected = np.where(inside[..., None], NM.sphere_frame(cu, cv)[0], NM.sphere_frame(u, v)[0])
    # away from disc edges (texel filtering) and the poles (degenerate tangents)
    d = np.hypot((u - cu) * resolution, (v - cv) * resolution)
    edge = np.abs(d - bump_radius) < 2.0 * resolution / SIZE
    keep = ~edge & (v > 0.08) & (v < 0.92)
    err = np.degrees(np.arccos(np.clip(np.sum(got * expected, -1), -1, 1)))
    assert keep[inside].sum() > 1000 and keep[~inside].sum() > 1000
    assert np.percentile(err[keep & inside], 99.5) < 1.0
    assert np.percentile(err[keep & ~inside], 99.5) < 1.0
    # and the discs really are flat: the normal is constant across each disc
    smooth = NM.sphere_frame(u, v)[0]
    tilt = np.degrees(np.arccos(np.clip(np.sum(got * smooth, -1), -1, 1)))
    assert tilt[keep & inside].max() > 3.0


def test_normal_map_files_through_openimageio(tmp_path):
    gen = NM.TexGenSphereNormalMap(10, 0.5)
    px = gen.image(64)
    for name, depth, tol in (
        ("m8.png", "8", 1 / 255),
        ("m16.png", "16", 1 / 65535),
        ("mh.exr", "half", 1e-3),
        ("mf.exr", "float", 1e-7),
    ):
        path = images.write_image(tmp_path / name, px, depth=depth)
        back = images.read_image(path)
        assert np.max(np.abs(back - px)) <= tol + 1e-7, name
        img = images.load_data_image(path, pack=True)
        assert img.colorspace_settings.name == "Non-Color" and img.packed_file is not None
    from seawater_addon.core.params import ParameterError

    with pytest.raises(ParameterError, match=r"exists"):
        images.write_image(tmp_path / "m8.png", px)
    with pytest.raises(ParameterError, match=r"does not exist"):
        images.write_image(tmp_path / "no" / "x.png", px)
    with pytest.raises(ParameterError, match=r"expected a .png or .exr"):
        images.write_image(tmp_path / "x.jpg", px)


def test_generator_parametrisation_matches_blenders_uv_sphere():
    me = sphere.uv_sphere_mesh("param check", 1.0)
    uv = np.empty(len(me.loops) * 2, np.float32)
    me.uv_layers["UVMap"].data.foreach_get("uv", uv)
    vi = np.empty(len(me.loops), np.int32)
    me.loops.foreach_get("vertex_index", vi)
    co = np.empty(len(me.vertices) * 3, np.float32)
    me.vertices.foreach_get("co", co)
    uv, co = uv.reshape(-1, 2), co.reshape(-1, 3)[vi]
    keep = (uv[:, 1] > 1e-4) & (uv[:, 1] < 1 - 1e-4)  # the poles have no single u
    N, _, _ = NM.sphere_frame(uv[keep, 0], uv[keep, 1])
    assert np.max(np.abs(N - co[keep])) < 1e-5
    bpy.data.meshes.remove(me)
