"""Every benchmark of the project (make bench): JSON, Figure 9 as PNG, docs/benchmarks.md.

.venv/bin/python -m benchmarks.run [--quick] [--out out/bench] [--docs docs/benchmarks.md]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time
from pathlib import Path

from . import caustics_cycles, effects, horizon, normal_maps, sea_eval, shader_cost
from .common import machine, write_json

ROOT = Path(__file__).resolve().parents[1]


def markdown(data):
    m = data["machine"]
    out = [
        "# Benchmarks",
        "",
        f"Produced by `make bench` on {data['date']}: {m['cores']} cores ({m['cpu']}), Blender {m['blender']} "
        f"(bpy module), numpy {m['numpy']}. Medians of several runs; every ratio compares numbers measured in "
        "the same run.",
        "",
        "## Sea evaluation per frame (ms)",
        "",
        "Choppiness 0.5. The Geometry Nodes sea always computes foam; the numpy preview only when its "
        "material shows foam; the Ocean modifier only with its foam layer on (off by default). *Baked* is the "
        "Geometry Nodes bake of the same sea (`seawater.bake_sea`), played back (measured at the largest wave "
        "count).",
        "",
        "| vertices | waves | Geometry Nodes | numpy | numpy with foam | baked | + normals if drawn "
        "| Ocean | Ocean with foam | Ocean / numpy | with foam: Ocean / numpy | Ocean with foam / nodes |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in data["sea_eval"]:
        baked = "" if r["baked_ms"] != r["baked_ms"] else f"{r['baked_ms']:.2f}"
        out.append(
            f"| {r['vertices']} | {r['waves']} | {r['nodes_ms']:.1f} | {r['numpy_ms']:.1f} | "
            f"{r['numpy_foam_ms']:.1f} | {baked} | {r['normals_ms']:.1f} | {r['ocean_ms']:.1f} | "
            f"{r['ocean_foam_ms']:.1f} | {r['numpy_vs_ocean']:.2f}x | {r['numpy_foam_vs_ocean_foam']:.2f}x | "
            f"{r['nodes_vs_ocean']:.2f}x |"
        )
    out += [
        "",
        "The paper's pure height field (choppiness 0: no horizontal offset, no Jacobian):",
        "",
        "| vertices | waves | Geometry Nodes (ms) | numpy playback (ms) |",
        "|---|---|---|---|",
    ]
    out += [
        f"| {r['vertices']} | {r['waves']} | {r['nodes_ms']:.1f} | {r['numpy_ms']:.1f} |"
        for r in data["sea_eval_height_field"]
    ]
    out += [
        "",
        "## Figure 9: frames per second against grid points",
        "",
        "![Figure 9](figure9.png)",
        "",
        "| points | Geometry Nodes FPS | numpy FPS | Ocean modifier FPS |",
        "|---|---|---|---|",
    ]
    for r in data["figure9"]:
        out.append(f"| {r['points']} | {r['nodes_fps']:.1f} | {r['numpy_fps']:.1f} | {r['ocean_fps']:.1f} |")
    nm = data["normal_maps"]
    out += ["", "## Normal maps", "", "| size | vectorised (ms) |", "|---|---|"]
    out += [f"| {r['size']}^2 | {r['numpy_ms']:.1f} |" for r in nm["vectorised"]]
    out += ["", "| size | per-texel get_color loop (ms) | vectorised (ms) | speed-up |", "|---|---|---|---|"]
    out += [f"| {r['size']}^2 | {r['loop_ms']:.0f} | {r['numpy_ms']:.1f} | {r['speedup']:.0f}x |" for r in nm["loop"]]
    w = nm["write"]
    out += [
        "",
        f"{w['size']}^2 generated in {w['generate_ms']:.0f} ms and written as half EXR in "
        f"{w['exr_half_ms']:.0f} ms (total {w['generate_ms'] + w['exr_half_ms']:.0f} ms); as 16-bit PNG "
        f"{w['png16_ms']:.0f} ms.",
        "",
        "## Shader cost (default scene)",
        "",
        "A frame, and one sample (the time the extra samples of a render at 2x (EEVEE) or 4x (Cycles) the",
        "samples add, per sample): the frame is mostly the scene's sync, the sample the shading.",
        "",
        "| engine | samples | resolution | sea material (ms) | Principled water (ms) | ratio |"
        " per sample: sea (ms) | Principled (ms) | ratio |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in data["shader_cost"]:
        per = (
            f" {r['sea_per_sample_ms']:.1f} | {r['principled_per_sample_ms']:.1f} | {r['per_sample_ratio']:.2f}x |"
            if "per_sample_ratio" in r
            else " | | |"
        )
        out.append(
            f"| {r['engine']} | {r['samples']} | {r['resolution'][0]}x{r['resolution'][1]} | "
            f"{r['sea_ms']:.0f} | {r['principled_ms']:.0f} | {r['ratio']:.2f}x |" + per
        )
    if "horizon" in data:
        out += ["", horizon.markdown(data["horizon"]).rstrip("\n")]
    if "effects" in data:
        out += ["", effects.markdown(data["effects"]).rstrip("\n")]
    if "caustics_cycles" in data:
        out += ["", caustics_cycles.markdown(data["caustics_cycles"]).rstrip("\n")]
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="smaller sizes (a smoke run)")
    ap.add_argument("--out", default="out/bench")
    ap.add_argument("--docs", default=None, help="also write the Markdown report here (make bench: docs/benchmarks.md)")
    a = ap.parse_args()
    out = Path(a.out)
    data = {"date": time.strftime("%Y-%m-%d"), "machine": None}
    data.update(sea_eval.run(a.quick))
    data["figure9"] = sea_eval.figure9(a.quick)
    data["horizon"] = horizon.run(a.quick)
    data["normal_maps"] = normal_maps.run(a.quick)
    data["shader_cost"] = shader_cost.run(ROOT, a.quick)
    data["effects"] = effects.run(a.quick)
    data["caustics_cycles"] = caustics_cycles.run(a.quick, a.out)
    data["machine"] = machine()
    js = write_json(out / "results.json", data)
    png = out / "figure9.png"
    subprocess.run([sys.executable, "-m", "benchmarks.plot", str(js), str(png)], check=True, cwd=ROOT)
    md = markdown(data)
    (out / "benchmarks.md").write_text(md)
    if a.docs:
        docs = Path(a.docs)
        docs.write_text(md)
        (docs.parent / "figure9.png").write_bytes(png.read_bytes())
    print(f"{js}\n{png}\n{out / 'benchmarks.md'}")


if __name__ == "__main__":
    main()
