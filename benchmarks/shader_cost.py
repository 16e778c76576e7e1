"""What the sea material costs a frame, in EEVEE and Cycles, against a plain Principled
BSDF water material on the same scene (median of several renders, same process).

A frame at the bench's size is mostly the scene's sync (Cycles: ~1.7 s of ~2.3 s at 160x90), the
same for both materials, so each engine is also rendered at MORE times its samples: the
difference over the extra samples is what one sample costs, the shading itself."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from seawater_addon.blender import compat
from seawater_addon.blender.batch import render_setup, renderer, scene_build, session
from seawater_addon.blender.sea import sea_object
from seawater_addon.core.scene_file import load_scene


def principled_water():
    mat = compat.new_material("Principled water")
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (0.02, 0.1, 0.12, 1.0)
    bsdf.inputs["Roughness"].default_value = 0.05
    bsdf.inputs["IOR"].default_value = 1.333
    bsdf.inputs["Transmission Weight"].default_value = 1.0
    mat.use_raytrace_refraction = True
    return mat


MORE = {"EEVEE": 2, "CYCLES": 4}  # a Cycles sample is ~40 ms here: 48 more stand well above the noise


def _timed(scene, engine, samples, resolution, path):
    """One render's wall time in ms at ``samples``."""
    render_setup.configure(scene, engine, samples=samples, resolution=resolution, deterministic=True)
    t0 = time.perf_counter()
    renderer.render_still(scene, path)
    return (time.perf_counter() - t0) * 1000


def _median(values):
    return sorted(values)[len(values) // 2]


def run(root, quick=False, resolution=(160, 90)):
    spec = load_scene(Path(root) / "sample_scenes" / "default.toml")
    scene = scene_build.build_scene(spec)
    session.make_current(scene)
    sea = next(o for o in scene.objects if sea_object.is_sea(o))
    ours = sea.active_material
    plain = principled_water()
    rows = []
    repeats = 2 if quick else 3
    with tempfile.TemporaryDirectory() as d:
        for engine, samples in (("EEVEE", 4), ("CYCLES", 16)):
            render_setup.configure(scene, engine, samples=samples, resolution=resolution, deterministic=True)
            times, per_sample = {}, {}
            for label, mat in (("sea", ours), ("principled", plain)):
                sea_object.set_material(sea, mat)
                renderer.render_still(scene, Path(d) / "warm.png")  # shader compilation, caches
                frame, more = [], []
                for _ in range(repeats):
                    frame.append(_timed(scene, engine, samples, resolution, Path(d) / "x.png"))
                    more.append(_timed(scene, engine, MORE[engine] * samples, resolution, Path(d) / "x.png"))
                times[label] = _median(frame)
                extra = (MORE[engine] - 1) * samples
                per_sample[label] = _median([(b - a) / extra for a, b in zip(frame, more, strict=True)])
            ratio = times["sea"] / times["principled"]
            rows.append(
                {
                    "engine": engine,
                    "samples": samples,
                    "resolution": list(resolution),
                    "sea_ms": times["sea"],
                    "principled_ms": times["principled"],
                    "ratio": ratio,
                    "sea_per_sample_ms": per_sample["sea"],
                    "principled_per_sample_ms": per_sample["principled"],
                    "per_sample_ratio": per_sample["sea"] / per_sample["principled"],
                }
            )
            print(
                f"{engine}: sea material {times['sea']:.0f} ms, Principled water {times['principled']:.0f} ms,"
                f" ratio {ratio:.2f}x; per sample {per_sample['sea']:.1f} ms against {per_sample['principled']:.1f},"
                f" {per_sample['sea'] / per_sample['principled']:.2f}x"
            )
    sea_object.set_material(sea, ours)
    return rows
