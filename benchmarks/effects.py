"""What each effect costs: caustics per frame (numpy), lingering foam in the sea's evaluation
and its bake, and in renders (EEVEE, Cycles) the volume depth colour and the caustics floor, each against the
same scene without it, measured in the same run.

    .venv/bin/python -m benchmarks.effects [--quick]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import bpy

from seawater_addon.blender.batch import render_setup, renderer, scene_build, session
from seawater_addon.blender.look import shading
from seawater_addon.blender.sea import caustics_floor, sea_object
from seawater_addon.core import caustics as C
from seawater_addon.core import waves as W
from seawater_addon.core.params import SeaParams
from seawater_addon.core.scene_file import load_scene

from .common import median_ms, write_json
from .sea_eval import _clear, frame_cost

ROOT = Path(__file__).resolve().parents[1]


def caustics_cost(quick):
    p = SeaParams(
        extent="PATCH",
        size=12.0,
        resolution=128,
        waves=24,
        tile=True,
        wind_speed=4.0,
        choppiness=0.3,
        max_wavelength=12.0,
    )
    ws = W.as_stored(W.make_waves(p))
    rows = []
    for size in (256,) if quick else (256, 512):
        it = iter(range(1000))
        ms = median_ms(
            lambda it=it, size=size: C.caustics(ws, 12.0, next(it) * 0.04, (0.3, 0.2, 0.93), 2.5, size, 0.3), repeats=7
        )
        rows.append({"size": size, "waves": len(ws), "ms": ms})
        print(f"caustics {size}^2, {len(ws)} waves: {ms:.0f} ms per frame")
    return rows


def bake_cost(scene, obj, frames=6):
    """Milliseconds per frame of seawater.bake_sea over ``frames`` frames."""
    bpy.context.view_layer.objects.active = obj
    scene.frame_start, scene.frame_end = 1, frames
    t0 = time.perf_counter()
    assert bpy.ops.seawater.bake_sea() == {"FINISHED"}
    ms = (time.perf_counter() - t0) * 1000 / frames
    bpy.ops.seawater.free_bake()
    scene.frame_start, scene.frame_end = 1, 250
    return ms


def foam_cost(scene, quick):
    rows = []
    for res in (128,) if quick else (128, 256):
        times = {}
        for fade, history in ((0.0, 1), (2.0, 4), (2.0, 8)):
            _clear()
            obj = sea_object.create_sea(
                scene.collection,
                SeaParams(
                    extent="PATCH", resolution=res, waves=16, choppiness=1.5, foam_fade=fade, foam_history=history
                ),
            )
            times[(fade, history)] = (frame_cost(scene), bake_cost(scene, obj))
        base = times[(0.0, 1)][0]
        for (fade, history), (ms, bake_ms) in times.items():
            rows.append(
                {
                    "vertices": res * res,
                    "foam_fade": fade,
                    "foam_history": history,
                    "ms": ms,
                    "ratio": ms / base,
                    "bake_ms_per_frame": bake_ms,
                }
            )
            print(
                f"foam {res}^2 fade {fade} history {history}: {ms:.1f} ms ({ms / base:.2f}x), "
                f"bake {bake_ms:.1f} ms per frame"
            )
    _clear()
    return rows


def render_cost(quick, resolution=(96, 54)):
    spec = load_scene(ROOT / "sample_scenes" / "tropical_shallows.toml")
    scene = scene_build.build_scene(spec)
    session.make_current(scene)
    sea = next(o for o in scene.objects if sea_object.is_sea(o))
    floor = next(o for o in scene.objects if o.type == "MESH" and not sea_object.is_sea(o))
    mat = sea.active_material
    rows = []
    repeats = 1 if quick else 3
    with tempfile.TemporaryDirectory() as d:

        def render_ms():
            renderer.render_still(scene, Path(d) / "warm.png")
            samples = []
            for _ in range(repeats):
                t0 = time.perf_counter()
                renderer.render_still(scene, Path(d) / "x.png")
                samples.append((time.perf_counter() - t0) * 1000)
            return sorted(samples)[len(samples) // 2]

        for engine, samples in (("EEVEE", 2), ("CYCLES", 16)):
            render_setup.configure(scene, engine, samples=samples, resolution=resolution, deterministic=True)
            full = render_ms()
            shading.apply_shading(mat, {"volume": False}, only={"volume"})
            no_volume = render_ms()
            shading.apply_shading(mat, {"volume": True}, only={"volume"})
            floor.hide_render = True
            no_floor = render_ms()
            floor.hide_render = False
            rows.append(
                {
                    "engine": engine,
                    "samples": samples,
                    "resolution": list(resolution),
                    "all_ms": full,
                    "without_volume_ms": no_volume,
                    "without_floor_ms": no_floor,
                }
            )
            print(
                f"{engine}: all effects {full:.0f} ms, without the volume {no_volume:.0f} ms, "
                f"without the caustics floor {no_floor:.0f} ms"
            )
    t0 = time.perf_counter()
    caustics_floor.update(floor, scene)
    rows.append({"engine": "bake", "caustics_floor_update_ms": (time.perf_counter() - t0) * 1000})
    return rows


def run(quick=False):
    session.start()
    scene = bpy.context.scene
    return {"caustics": caustics_cost(quick), "foam": foam_cost(scene, quick), "renders": render_cost(quick)}


def markdown(data):
    out = ["## Effects", "", "| caustics tile | waves | ms per frame |", "|---|---|---|"]
    out += [f"| {r['size']}^2 | {r['waves']} | {r['ms']:.0f} |" for r in data["caustics"]]
    out += [
        "",
        "Lingering foam in the sea's evaluation (choppiness 1.5, 16 waves):",
        "",
        "| vertices | foam_fade (s) | foam_history | ms per frame | ratio | bake (ms per frame) |",
        "|---|---|---|---|---|---|",
    ]
    out += [
        f"| {r['vertices']} | {r['foam_fade']:g} | {r['foam_history']} | {r['ms']:.1f} | {r['ratio']:.2f}x | "
        f"{r['bake_ms_per_frame']:.1f} |"
        for r in data["foam"]
    ]
    out += [
        "",
        "Tropical shallows renders (ms), each effect left out in turn:",
        "",
        "| engine | samples | all effects | without the Cycles volume | without the caustics floor |",
        "|---|---|---|---|---|",
    ]
    for r in data["renders"]:
        if r["engine"] == "bake":
            continue
        out.append(
            f"| {r['engine']} | {r['samples']} | {r['all_ms']:.0f} | {r['without_volume_ms']:.0f} | "
            f"{r['without_floor_ms']:.0f} |"
        )
    bake = next(r for r in data["renders"] if r["engine"] == "bake")
    out += [
        "",
        f"Updating the caustics floor for a frame (the per-frame bake): {bake['caustics_floor_update_ms']:.0f} ms.",
    ]
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default="out/bench")
    a = ap.parse_args()
    data = run(a.quick)
    write_json(Path(a.out) / "effects.json", data)
    print(markdown(data))
