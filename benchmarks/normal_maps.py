"""Normal-map generation: vectorised numpy against the per-texel get_color loop, and
OpenImageIO writing times (PNG 16-bit, half EXR)."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from seawater_addon.blender.look import images
from seawater_addon.core.normalmap import TexGenSphereNormalMap

from .common import median_ms


def loop_image(gen, n):
    return [[gen.get_color((c + 0.5) / n, (n - r - 0.5) / n) for c in range(n)] for r in range(n)]


def run(quick=False):
    gen = TexGenSphereNormalMap(10, 0.5)
    rows = []
    for n in [512, 1024] if quick else [512, 1024, 2048, 4096]:
        rows.append({"size": n, "numpy_ms": median_ms(lambda n=n: gen.image(n), repeats=3)})
    loops = []
    for n in [128] if quick else [256, 512]:
        t0 = time.perf_counter()
        loop_image(gen, n)
        loop_ms = (time.perf_counter() - t0) * 1000
        np_ms = median_ms(lambda n=n: gen.image(n), repeats=3)
        loops.append({"size": n, "loop_ms": loop_ms, "numpy_ms": np_ms, "speedup": loop_ms / np_ms})
        print(f"{n}^2: per-texel get_color loop {loop_ms:8.0f} ms, vectorised {np_ms:6.1f} ms: {loop_ms / np_ms:6.0f}x")
    big = 2048 if quick else 4096
    with tempfile.TemporaryDirectory() as d:
        px = gen.image(big)
        gen_ms = median_ms(lambda: gen.image(big), repeats=3)
        exr_ms = median_ms(lambda: images.write_image(Path(d) / "m.exr", px, depth="half", overwrite=True), repeats=3)
        png_ms = median_ms(lambda: images.write_image(Path(d) / "m.png", px, depth="16", overwrite=True), repeats=1)
    for r in rows:
        print(f"{r['size']}^2 vectorised: {r['numpy_ms']:7.1f} ms")
    print(
        f"{big}^2: generate {gen_ms:.0f} ms + half EXR {exr_ms:.0f} ms = {gen_ms + exr_ms:.0f} ms "
        f"(16-bit PNG {png_ms:.0f} ms)"
    )
    return {
        "vectorised": rows,
        "loop": loops,
        "write": {"size": big, "generate_ms": gen_ms, "exr_half_ms": exr_ms, "png16_ms": png_ms},
    }
