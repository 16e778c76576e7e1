"""Sea evaluation per frame: our Geometry Nodes sea, its numpy fast path and its bake,
against Blender's Ocean modifier at equal vertex counts, measured in the same run.

    .venv/bin/python -m benchmarks.sea_eval [--quick] [--out out/bench]
"""

from __future__ import annotations

import argparse

import bpy

from seawater_addon.blender.batch import session
from seawater_addon.blender.look import shading
from seawater_addon.blender.sea import fast_playback, sea_object
from seawater_addon.core.params import SeaParams

from .common import machine, median_ms, write_json

FRAMES = list(range(2, 40, 3))


def _clear():
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)


def frame_cost(scene, repeats=5):
    """Median milliseconds of frame_set to a new frame (depsgraph evaluation of the scene)."""
    it = iter(FRAMES * 10)
    return median_ms(lambda: scene.frame_set(next(it)), repeats=repeats)


def ours(scene, resolution, waves, playback="NODES", choppiness=0.5, foam=False):
    """Frame cost of our sea with its Geometry Nodes or its numpy playback. The nodes always
    compute foam; the numpy preview only for a material that shows it (``foam``)."""
    _clear()
    params = SeaParams(extent="PATCH", resolution=resolution, waves=waves, size=200.0, choppiness=choppiness)
    obj = sea_object.create_sea(scene.collection, params, material=shading.sea_material(params) if foam else None)
    obj.seawater.playback = playback
    ms = frame_cost(scene)
    shown = fast_playback.preview_of(obj) if playback == "NUMPY" else obj
    ev = shown.evaluated_get(bpy.context.evaluated_depsgraph_get())
    n = len(ev.data.vertices)
    normals_ms = (
        median_ms(
            lambda: (
                shown.data.update() if playback == "NUMPY" else obj.update_tag(),
                bpy.context.evaluated_depsgraph_get().update(),
                shown.evaluated_get(bpy.context.evaluated_depsgraph_get()).data.vertex_normals[0],
            ),
            repeats=3,
        )
        if playback == "NUMPY"
        else float("nan")
    )
    return ms, n, normals_ms


BAKED_FRAMES = list(range(2, 13))


def baked(scene, resolution, waves, choppiness=0.5):
    """Frame cost of our sea played from its Geometry Nodes bake (seawater.bake_sea)."""
    _clear()
    obj = sea_object.create_sea(
        scene.collection,
        SeaParams(extent="PATCH", resolution=resolution, waves=waves, size=200.0, choppiness=choppiness),
    )
    bpy.context.view_layer.objects.active = obj
    scene.frame_start, scene.frame_end = 1, BAKED_FRAMES[-1]
    assert bpy.ops.seawater.bake_sea() == {"FINISHED"}
    it = iter(BAKED_FRAMES * 10)
    ms = median_ms(lambda: scene.frame_set(next(it)), repeats=5)
    bpy.ops.seawater.free_bake()
    scene.frame_start, scene.frame_end = 1, 250
    return ms


def ocean(scene, resolution, foam=False):
    """Blender's Ocean modifier, its time animated by keyframes (as an artist would); ``foam``
    adds its foam layer (off by default in Blender)."""
    _clear()
    me = bpy.data.meshes.new("ocean")
    obj = bpy.data.objects.new("ocean", me)
    scene.collection.objects.link(obj)
    mod = obj.modifiers.new("Ocean", "OCEAN")
    mod.resolution = mod.viewport_resolution = resolution  # headless depsgraphs use the viewport one
    mod.geometry_mode = "GENERATE"
    mod.use_foam = foam
    if foam:
        mod.foam_layer_name = "foam"
    mod.time = 1.0
    mod.keyframe_insert("time", frame=1)
    mod.time = 10.0
    mod.keyframe_insert("time", frame=250)
    ms = frame_cost(scene)
    n = len(obj.evaluated_get(bpy.context.evaluated_depsgraph_get()).data.vertices)
    return ms, n


# Ocean modifier grids have (R^2 + 1)^2 vertices; ours are sized to match exactly.
OCEAN_RES = {257: 16, 530: 23, 1025: 32}


def run(quick=False):
    session.start()
    scene = bpy.context.scene
    sizes = [257, 530] if quick else [257, 530, 1025]
    ks = [8, 32] if quick else [8, 32, 64]
    rows = []
    for n in sizes:
        o_ms, o_n = ocean(scene, OCEAN_RES[n])
        of_ms, _ = ocean(scene, OCEAN_RES[n], foam=True)
        for k in ks:
            g_ms, g_n, _ = ours(scene, n, k, "NODES")
            f_ms, f_n, normals_ms = ours(scene, n, k, "NUMPY")
            ff_ms, _, _ = ours(scene, n, k, "NUMPY", foam=True)
            assert g_n == f_n == o_n, (g_n, f_n, o_n)
            b_ms = baked(scene, n, k) if k == ks[-1] else float("nan")
            row = {
                "grid": n,
                "vertices": g_n,
                "waves": k,
                "nodes_ms": g_ms,
                "numpy_ms": f_ms,
                "numpy_foam_ms": ff_ms,
                "normals_ms": normals_ms,
                "ocean_ms": o_ms,
                "ocean_foam_ms": of_ms,
                "baked_ms": b_ms,
                "nodes_vs_ocean": of_ms / g_ms,
                "numpy_vs_ocean": o_ms / f_ms,
                "numpy_foam_vs_ocean_foam": of_ms / ff_ms,
            }
            rows.append(row)
            print(
                f"{g_n:8d} vertices K={k:3d}: nodes {g_ms:7.1f} ms | numpy {f_ms:6.1f} ms, with foam "
                f"{ff_ms:6.1f} ms | baked {b_ms:6.2f} ms (+{normals_ms:5.1f} ms if normals are drawn) | "
                f"Ocean {o_ms:7.1f} ms, with foam {of_ms:7.1f} ms | Ocean/numpy {o_ms / f_ms:6.2f}x, "
                f"with foam {of_ms / ff_ms:6.2f}x"
            )
    # The paper's pure height field (choppiness 0) needs one field instead of six.
    pure = []
    for n in sizes:
        for k in ks:
            g_ms, g_n, _ = ours(scene, n, k, "NODES", choppiness=0.0)
            f_ms, _, _ = ours(scene, n, k, "NUMPY", choppiness=0.0)
            pure.append({"vertices": g_n, "waves": k, "nodes_ms": g_ms, "numpy_ms": f_ms})
            print(f"{g_n:8d} vertices K={k:3d}, choppiness 0: nodes {g_ms:7.1f} ms | numpy playback {f_ms:6.1f} ms")
    _clear()
    return {"machine": machine(), "sea_eval": rows, "sea_eval_height_field": pure}


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default="out/bench")
    a = ap.parse_args()
    print(write_json(f"{a.out}/sea_eval.json", run(a.quick)))


# Figure 9 of the paper: frames per second against grid points, 800 up to 4M.
FIG9_OCEAN_RES = (5, 8, 11, 16, 23, 32, 45)  # (R^2 + 1)^2 = 676 ... 4.1M vertices


def figure9(quick=False, waves=16):
    session.start()
    scene = bpy.context.scene
    rows = []
    for R in FIG9_OCEAN_RES[:5] if quick else FIG9_OCEAN_RES:
        n = R * R + 1
        o_ms, o_n = ocean(scene, R)
        g_ms, g_n, _ = ours(scene, n, waves, "NODES")
        f_ms, _, _ = ours(scene, n, waves, "NUMPY")
        rows.append(
            {
                "points": g_n,
                "ocean_points": o_n,
                "nodes_fps": 1000 / g_ms,
                "numpy_fps": 1000 / f_ms,
                "ocean_fps": 1000 / o_ms,
                "waves": waves,
            }
        )
        print(
            f"Figure 9: {g_n:8d} points: nodes {1000 / g_ms:7.1f} FPS, numpy {1000 / f_ms:7.1f} FPS, "
            f"Ocean {1000 / o_ms:7.1f} FPS"
        )
    _clear()
    return rows
