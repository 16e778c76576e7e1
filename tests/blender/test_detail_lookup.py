"""The sea material reads its detail map through four Closest lookups blended by hand
(node_groups.texel_taps) so that EEVEE, like Cycles, reads no mip level. Cycles must draw what
its own Linear lookup drew, and a material made before (one Linear lookup per layer) is brought
to the new form by the next derive."""

import numpy as np
import pytest

from seawater_addon.blender.batch import renderer, scene_build, session
from seawater_addon.blender.look import images, shading
from seawater_addon.blender.sea import derive
from seawater_addon.core.scene_file import parse_scene

pytestmark = pytest.mark.slow

SCENE = {  # 3 m up over a calm patch: the map magnified near the camera and minified far off
    "camera": {"location": [0.0, 0.0, 3.0], "look_at": [0.0, 20.0, 0.0], "lens": 35.0},
    "sun": {"elevation": 20.0, "azimuth": 0.0},
    "sea": {"extent": "PATCH", "size": 200.0, "resolution": 32, "waves": 4, "wind_speed": 5.0, "seed": 2},
    "shading": {"normal_map_strength": 1.0},
    "render": {"engine": "CYCLES", "resolution": [64, 36], "samples": 4, "format": "EXR"},
}


def _render(scene, tmp_path, tag):
    path = tmp_path / f"{tag}.exr"
    renderer.render_still(scene, path)
    return images.read_image(path)[..., :3]


def _to_linear_lookups(nt):
    """The form materials had before: each layer's Mapping into one Linear Image Texture."""
    for i in (0, 1):
        taps, blend = nt.nodes[shading.DETAIL_TAPS.format(i)], nt.nodes[shading.DETAIL_BLEND.format(i)]
        source = taps.inputs["Vector"].links[0].from_socket
        targets = [link.to_socket for link in blend.outputs["Color"].links]
        image = nt.nodes[f"Detail Texture {i}"].image
        for node in [n for n in shading.detail_textures(nt) if n.name.startswith(f"Detail Texture {i}")]:
            nt.nodes.remove(node)
        nt.nodes.remove(taps)
        nt.nodes.remove(blend)
        tex = nt.nodes.new("ShaderNodeTexImage")
        tex.name, tex.image, tex.interpolation = f"Detail Texture {i}", image, "Linear"
        nt.links.new(source, tex.inputs["Vector"])
        for target in targets:
            nt.links.new(tex.outputs["Color"], target)


def test_cycles_draws_its_own_linear_lookup_and_old_materials_are_upgraded(tmp_path):
    scene = scene_build.build_scene(parse_scene(SCENE))
    session.make_current(scene)
    sea = next(o for o in scene.objects if o.seawater.is_sea)
    nt = sea.active_material.node_tree
    texs = shading.detail_textures(nt)
    assert len(texs) == 8 and {t.interpolation for t in texs} == {"Closest"}
    image = texs[0].image
    assert nt.nodes[shading.DETAIL_TAPS.format(0)].inputs["Size"].default_value == image.size[0] == 512
    taps = _render(scene, tmp_path, "taps")
    _to_linear_lookups(nt)
    linear = _render(scene, tmp_path, "linear")
    assert taps.std() > 0.05  # a real picture
    # Blender's own bilinear filter and the one built from nodes: the same picture, up to float
    # rounding (measured: mean 1.4e-6, and 0.0028 at most, in one pixel).
    assert np.abs(taps - linear).mean() < 1e-4
    assert np.abs(taps - linear).max() < 5e-3

    assert derive.update_sea(sea, scene)  # what a file load or any edit runs
    upgraded = shading.detail_textures(nt)
    assert len(upgraded) == 8 and {t.interpolation for t in upgraded} == {"Closest"}
    assert {t.image for t in upgraded} == {image}
    np.testing.assert_array_equal(_render(scene, tmp_path, "upgraded"), taps)
