"""The horizon sea per frame: vertices and Geometry Nodes milliseconds for a 1920x1080 camera
at 2 m and at 300 m, next to a patch with the same spacing near the camera over the same
visible distance, and Blender's Ocean modifier, measured in the same run.

    .venv/bin/python -m benchmarks.horizon [--quick]
"""

from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
from pathlib import Path

import bpy

from seawater_addon.blender.batch import session
from seawater_addon.blender.sea import camera_follow, sea_object
from seawater_addon.core import lod
from seawater_addon.core.params import SeaParams

from .common import machine, median_ms, write_json
from .sea_eval import ocean

HEIGHTS = (2.0, 300.0)
PATCH_PROBE = 1025  # a patch this size is timed; the matching patch's time scales from it per vertex


def _clear():
    for o in list(bpy.data.objects):
        if o.type != "CAMERA":
            bpy.data.objects.remove(o)


def _camera(scene, z):
    data = bpy.data.cameras.new("Bench Camera")
    cam = bpy.data.objects.new("Bench Camera", data)
    scene.collection.objects.link(cam)
    scene.camera = cam
    cam.location = (1234.5, -321.0, z)
    cam.rotation_euler = (math.radians(80.0 if z < 10 else 70.0), 0.0, 0.3)
    data.clip_end = lod.clip_end_needed(z)
    scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = 1920, 1080, 100
    return cam


def _eval_ms(obj, repeats=5):
    dg = bpy.context.evaluated_depsgraph_get()

    def once():
        obj.update_tag()
        dg.update()

    once()
    return median_ms(once, repeats=repeats)


def _vertices(obj):
    return len(obj.evaluated_get(bpy.context.evaluated_depsgraph_get()).data.vertices)


def _resident_mb():
    """This process's resident memory (Linux; None elsewhere)."""
    try:
        pages = int(Path("/proc/self/statm").read_text().split()[1])
    except OSError:
        return None
    return pages * os.sysconf("SC_PAGE_SIZE") / 2**20


def _memory_mb(z):
    """What a default horizon sea, evaluated, adds to a fresh process's resident memory over the
    empty scene with the same camera: its own process, so nothing another sea freed is reused."""
    out = subprocess.run(
        [sys.executable, "-m", "benchmarks.horizon", "--memory", str(z)], capture_output=True, text=True, check=True
    )
    value = out.stdout.strip().splitlines()[-1]
    return None if value == "None" else float(value)


def _memory_probe(z):
    session.start()
    scene = bpy.context.scene
    _clear()
    _camera(scene, z)
    bpy.context.evaluated_depsgraph_get().update()
    empty = _resident_mb()
    _horizon_ms(scene, 16, 1)
    print(None if empty is None else _resident_mb() - empty)


def _horizon_ms(scene, waves, repeats, **settings):
    sea = sea_object.create_sea(scene.collection, SeaParams(waves=waves, **settings))
    camera_follow.update_inputs(sea, scene)
    return sea, _eval_ms(sea, repeats=repeats)


def run(quick=False):
    session.start()
    scene = bpy.context.scene
    _clear()
    rows = []
    probe = sea_object.create_sea(scene.collection, SeaParams(extent="PATCH", resolution=PATCH_PROBE, waves=16))
    probe_ms = _eval_ms(probe)
    probe_n = _vertices(probe)
    ocean_ms, ocean_n = ocean(scene, 32)  # (32^2 + 1)^2 = 1.05M vertices
    for z in HEIGHTS:
        _clear()
        cam = _camera(scene, z)
        repeats = 3 if quick else 9  # a 2-core machine's frames spread by +-15%
        # What the levels cost with one wave, and each wave more: where the time goes.
        one, one_ms = _horizon_ms(scene, 1, repeats)
        bpy.data.objects.remove(one)
        # The whole levels, the sea behind the camera too (cull_behind off).
        whole, whole_ms = _horizon_ms(scene, 16, repeats, cull_behind=False)
        whole_n = _vertices(whole)
        bpy.data.objects.remove(whole)
        # The sea beside the view too (cull_sides off): the image plane's cut alone.
        behind, behind_ms = _horizon_ms(scene, 16, repeats, cull_sides=False)
        behind_n = _vertices(behind)
        bpy.data.objects.remove(behind)
        sea, ms = _horizon_ms(scene, 16, repeats)
        n = _vertices(sea)
        added_mb = _memory_mb(z)
        layout = lod.layout(z, sea.seawater.detail, camera_follow.pixel_angle(scene, cam), sea.seawater.min_wavelength)
        # A patch with level 0's spacing out to the horizon in every direction.
        side = 2.0 * lod.horizon_distance(z)
        patch_n = (side / layout.s0 + 1.0) ** 2
        patch_ms = probe_ms * patch_n / probe_n
        row = {
            "height": z,
            "vertices": n,
            "ms": ms,
            "ms_one_wave": one_ms,
            "ms_per_wave": (ms - one_ms) / 15.0,
            "vertices_whole": whole_n,
            "ms_whole": whole_ms,
            "vertices_behind_only": behind_n,
            "ms_behind_only": behind_ms,
            "memory_mb": added_mb,
            "levels": layout.levels,
            "ring": layout.n,
            "s0": layout.s0,
            "patch_vertices": patch_n,
            "patch_ms_estimated": patch_ms,
            "vertex_ratio": patch_n / n,
            "time_ratio": patch_ms / ms,
            "ocean_ms_per_mvertex": ocean_ms / ocean_n * 1e6,
            "ms_per_mvertex": ms / n * 1e6,
            "patch_ms_per_mvertex": probe_ms / probe_n * 1e6,
        }
        rows.append(row)
        print(
            f"camera at {z:5.0f} m: {n:7d} vertices in {layout.levels} levels of n={layout.n}, {ms:6.1f} ms "
            f"({one_ms:.1f} with one wave, {row['ms_per_wave']:.2f} a wave more; whole levels {whole_n} "
            f"vertices in {whole_ms:.1f} ms; the sea beside the view too {behind_n} in {behind_ms:.1f} ms), "
            f"+{added_mb or 0:.0f} MB | "
            f"a patch of spacing {layout.s0:.2f} m to the horizon: {patch_n:.3g} vertices, ~{patch_ms:.3g} ms "
            f"({patch_n / n:.0f}x the vertices) | per million vertices: horizon {row['ms_per_mvertex']:.0f} ms, "
            f"patch {row['patch_ms_per_mvertex']:.0f} ms, Ocean modifier {row['ocean_ms_per_mvertex']:.0f} ms"
        )
    _clear()
    return rows


def markdown(rows):
    out = [
        "## The horizon sea (1920x1080, 16 waves, default detail)",
        "",
        "Geometry Nodes evaluation per frame. *Patch* is a square with level 0's spacing out to the horizon "
        "in every direction, the patch that would show the same; its time is the measured time per vertex of a "
        f"{PATCH_PROBE}^2 patch times its vertices (it would not fit in memory).",
        "",
        "| camera height | vertices | levels x ring | ms | ms with 1 wave / a wave more | whole levels: vertices, ms "
        "| beside the view too: vertices, ms "
        "| memory added | patch vertices | patch ms (estimated) | vertices / time saved "
        "| ms per M vertices: horizon / patch / Ocean |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        mb = "n/a" if r["memory_mb"] is None else f"{r['memory_mb']:.0f} MB"
        out.append(
            f"| {r['height']:g} m | {r['vertices']} | {r['levels']} x {r['ring']} | {r['ms']:.1f} | "
            f"{r['ms_one_wave']:.1f} / {r['ms_per_wave']:.2f} | {r['vertices_whole']}, {r['ms_whole']:.1f} | "
            f"{r['vertices_behind_only']}, {r['ms_behind_only']:.1f} | {mb} | "
            f"{r['patch_vertices']:.3g} | {r['patch_ms_estimated']:.3g} | "
            f"{r['vertex_ratio']:.0f}x / {r['time_ratio']:.0f}x | "
            f"{r['ms_per_mvertex']:.0f} / {r['patch_ms_per_mvertex']:.0f} / {r['ocean_ms_per_mvertex']:.0f} |"
        )
    verdict = "; ".join(f"{r['height']:g} m: {'met' if r['ms'] <= 33.0 else 'not met'}" for r in rows)
    vertices = "met" if all(r["vertices"] <= 400_000 for r in rows) else "not met"
    out += [
        "",
        f"Targets (#14): at most 400k vertices ({vertices}) and 33 ms a frame on 2 cores ({verdict}). The levels "
        "themselves (grids, lattice and morph positions, UVs, the detail share, the stores, the realise) are the "
        "one-wave time. Each level sums only the waves it carries: it skips those it fades out everywhere, sums "
        "those it carries whole without their fade, and fades the rest per vertex (from 2 m, 44, 32 and 68 of the "
        "144 wave-level pairs), so a wave more costs a cosine, a sine and a few multiply-adds over part of the "
        "vertices. Levels past the first build no sea behind the camera's image plane (cull_behind, on by "
        "default) nor beside its view (cull_sides, on by default); *whole levels* is the same sea with both off, "
        "*beside the view too* with cull_sides off. See docs/architecture.md.",
    ]
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default="out/bench")
    ap.add_argument("--memory", type=float, default=None, help=argparse.SUPPRESS)  # _memory_mb's probe
    a = ap.parse_args()
    if a.memory is not None:
        _memory_probe(a.memory)
        return
    rows = run(a.quick)
    write_json(Path(a.out) / "horizon.json", {"machine": machine(), "rows": rows})


if __name__ == "__main__":
    main()
