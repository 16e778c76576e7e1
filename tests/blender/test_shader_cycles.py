"""The sea shader's terms rendered by Cycles into float EXR, pixel by pixel against numpy."""

import math

import bpy
import numpy as np
import pytest
import shader_harness as H

from seawater_addon.node_library import node_groups

pytestmark = pytest.mark.render
O = node_groups.optics


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    folder = tmp_path_factory.mktemp("shader")
    scene, mat, L = H.debug_scene(sun_dir=(0.3, -0.4, 0.866), roughness=0.3, ior=1.333, irradiance=2.0)
    channels = {name: H.render_channel(scene, mat, name, folder) for name in H.DEBUG}
    N, V = channels["N"], channels["V"]
    mask = (np.abs(np.linalg.norm(N, axis=-1) - 1) < 1e-3) & (np.abs(np.linalg.norm(V, axis=-1) - 1) < 1e-3)
    yield {"ch": channels, "mask": mask, "L": L, "scene": scene, "mat": mat, "folder": folder}
    bpy.data.scenes.remove(scene)


def reference(r):
    ch, m = r["ch"], r["mask"]
    N, V = ch["N"][m], ch["V"][m]
    L = np.broadcast_to(r["L"], N.shape)
    spec, F, D, G = O.cook_torrance(N, V, L, 0.3, 1.0, 1.333, math.pi / 4, 2.0)
    T, _ = O.refract(-V, N, 1.0, 1.333)
    Fv, _ = O.fresnel(np.sum(N * V, -1), 1.0, 1.333)
    return {"F": F, "D": D, "G": G, "SPECULAR": spec, "R": O.reflect(-V, N), "T": T, "FRESNEL_VIEW": Fv}


def test_the_sphere_covers_a_wide_range_of_angles(rendered):
    ch, m = rendered["ch"], rendered["mask"]
    assert m.sum() > 500
    nv = np.sum(ch["N"][m] * ch["V"][m], -1)
    assert nv.min() < 0.2 and nv.max() > 0.95
    assert (ch["SPECULAR"][m] > 1e-3).sum() > 20  # the highlight is in the picture


@pytest.mark.parametrize("name", ["F", "G", "SPECULAR", "R", "T", "FRESNEL_VIEW"])
def test_term_matches_numpy_within_1e_3(rendered, name):
    want = reference(rendered)[name]
    got = rendered["ch"][name][rendered["mask"]]
    assert np.max(np.abs(got - want)) < 1e-3


def test_beckmann_matches_numpy_within_relative_1e_3(rendered):
    want = reference(rendered)["D"]
    got = rendered["ch"]["D"][rendered["mask"]]
    big = want > 1e-3
    assert np.max(np.abs(got[big] - want[big]) / want[big]) < 1e-3
    assert np.max(np.abs(got[~big] - want[~big])) < 1e-6


def test_view_vector_points_at_the_camera(rendered):
    # V rendered by Cycles equals the direction to the camera computed from geometry
    ch, m = rendered["ch"], rendered["mask"]
    cam = np.array(rendered["scene"].camera.location)
    N = ch["N"][m]
    # points on the unit-radius-1.6 sphere whose smooth normal is N
    P = 1.6 * N
    V = (cam - P) / np.linalg.norm(cam - P, axis=-1, keepdims=True)
    assert np.max(np.degrees(np.arccos(np.clip(np.sum(V * ch["V"][m], -1), -1, 1)))) < 1.5


def test_moving_the_sun_moves_the_highlight(rendered):
    scene, mat, folder = rendered["scene"], rendered["mat"], rendered["folder"]
    sun = next(o for o in scene.objects if o.type == "LIGHT")
    old = sun.rotation_euler.copy()
    sun.rotation_euler = (0.0, 0.0, 0.0)  # straight overhead: L = +Z
    try:
        spec = H.render_channel(scene, mat, "SPECULAR", folder)
    finally:
        sun.rotation_euler = old
    m = rendered["mask"]
    N, V = rendered["ch"]["N"][m], rendered["ch"]["V"][m]
    want, *_ = O.cook_torrance(N, V, np.broadcast_to([0.0, 0.0, 1.0], N.shape), 0.3, 1.0, 1.333, math.pi / 4, 2.0)
    assert np.max(np.abs(spec[m] - want)) < 1e-3
    assert np.max(np.abs(spec[m] - rendered["ch"]["SPECULAR"][m])) > 1e-2
