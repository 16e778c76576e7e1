"""Caustics on the floor of a built scene: energy, motion, and the sun's direction."""

import json

import bpy
import numpy as np
import pytest

from seawater_addon.blender.batch import scene_build
from seawater_addon.blender.sea import caustics_floor
from seawater_addon.core.caustics import transmitted_fraction
from seawater_addon.core.scene_file import parse_scene


@pytest.fixture
def built():
    spec = parse_scene(
        {
            "sea": {"resolution": 64, "size": 100.0, "max_wavelength": 50.0, "wind_speed": 5.0},
            "floor": {"enabled": True, "depth": 3.0, "caustics": True, "caustics_tile": 8.0, "caustics_size": 64},
            "sun": {"elevation": 70.0},
        },
        "c.toml",
    )
    scene = scene_build.build_scene(spec)
    floor = next(o for o in scene.objects if caustics_floor.KEY in o)
    yield scene, floor
    bpy.data.scenes.remove(scene)


def pixels(floor):
    img = bpy.data.images[json.loads(floor[caustics_floor.KEY])["image"]]
    px = np.empty(len(img.pixels), np.float32)
    img.pixels.foreach_get(px)
    return px.reshape(img.size[1], img.size[0], 4)[..., :3]


def sun_way_down(sun_z, depth, ior, absorption):
    """exp(-a * path): the sun's refracted ray, hand-derived from Snell's law for a flat surface."""
    cos_t = np.sqrt(1.0 - (1.0 - sun_z**2) / ior**2)
    return np.exp(-np.asarray(absorption) * depth / cos_t)


def test_floor_caustics_conserve_the_transmitted_flux_and_move(built):
    scene, floor = built
    rgb = pixels(floor).copy()
    cfg = json.loads(floor[caustics_floor.KEY])
    sea, ior, absorption = caustics_floor.sea_inputs(floor)  # what its sea has now
    down = sun_way_down(np.sin(np.radians(70.0)), 3.0, ior, absorption)
    assert absorption[0] > 0.3  # the default water: red goes first on the way down
    assert np.allclose(rgb / down, (rgb / down)[..., :1], rtol=1e-4, atol=1e-6)  # one pattern, tinted
    a = rgb[..., 0] / down[0]
    sun = np.array(caustics_floor._world(scene.seawater.sun).col[2][:3])  # the scene's linked sun
    assert sun[2] == pytest.approx(np.sin(np.radians(70.0)), abs=1e-6)
    ws = caustics_floor.caustic_waves(sea, cfg["tile"], cfg["size"])
    assert a.std() > 0.02
    assert a.mean() == pytest.approx(transmitted_fraction(ws, cfg["tile"], 1 / 24, sun, sea.choppiness, n=64), rel=0.01)
    scene.frame_set(20)  # the frame-change handler refreshes the pattern
    assert np.abs(pixels(floor)[..., 0] / down[0] - a).mean() > 0.01  # the pattern moved with the waves


def test_the_floor_follows_its_sea_and_the_suns_link(built):
    scene, floor = built
    sea = floor.seawater.caustics_of
    assert sea.seawater.is_sea
    before = pixels(floor).copy()
    sea.seawater.wind_speed = 9.0  # an edit of the sea reaches its floor on the next frame
    scene.frame_set(scene.frame_current)
    assert np.abs(pixels(floor) - before).mean() > 1e-3
    scene.seawater.sun.name = "Renamed Sun"  # a link, not a name
    scene.frame_set(scene.frame_current + 1)
    assert pixels(floor).max() > 0.1


def test_floor_material_multiplies_albedo_by_the_caustics(built):
    _scene, floor = built
    nt = floor.active_material.node_tree
    tex = nt.nodes["Caustics"]
    assert tex.image is not None and tex.extension == "REPEAT"
    assert any(l.to_node.name == "Principled BSDF" and l.to_socket.name == "Base Color" for l in nt.links)
