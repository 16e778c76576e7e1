"""Draw Figure 9 (FPS against grid points, log-log) as a PNG with OpenImageIO.

Runs without bpy: PyPI's OpenImageIO (a test dependency) renders text with its own font.
    python -m benchmarks.plot results.json figure9.png
"""

from __future__ import annotations

import itertools
import json
import math
import sys

import OpenImageIO as oiio

W, H, L, R, T, B = 900, 560, 90, 30, 50, 70
SERIES = (
    ("nodes_fps", "Sea Water, Geometry Nodes", (0.1, 0.45, 0.85)),
    ("numpy_fps", "Sea Water, numpy playback", (0.0, 0.65, 0.35)),
    ("ocean_fps", "Blender Ocean modifier", (0.85, 0.35, 0.1)),
)


def plot(rows, path, machine=""):
    img = oiio.ImageBuf(oiio.ImageSpec(W, H, 3, "float"))
    oiio.ImageBufAlgo.fill(img, (1.0, 1.0, 1.0))
    x0, x1 = math.log10(500), math.log10(5e6)
    fps = [r[k] for r in rows for k, _, _ in SERIES] + [72.0]
    y0, y1 = math.floor(math.log10(min(fps))), math.ceil(math.log10(max(fps)))

    def px(points, f):
        return (
            L + (math.log10(points) - x0) / (x1 - x0) * (W - L - R),
            H - B - (math.log10(f) - y0) / (y1 - y0) * (H - T - B),
        )

    grey = (0.85, 0.85, 0.85)
    for e in range(3, 7):
        x, _ = px(10**e, 10**y0)
        oiio.ImageBufAlgo.render_line(img, int(x), T, int(x), H - B, grey)
        oiio.ImageBufAlgo.render_text(img, int(x) - 14, H - B + 22, f"1e{e}", 16, "", (0, 0, 0))
    for e in range(y0, y1 + 1):
        _, y = px(10**x0, 10**e)
        oiio.ImageBufAlgo.render_line(img, L, int(y), W - R, int(y), grey)
        oiio.ImageBufAlgo.render_text(img, 20, int(y) + 5, f"{10**e:g}", 16, "", (0, 0, 0))
    _, y60 = px(10**x0, 60)
    oiio.ImageBufAlgo.render_line(img, L, int(y60), W - R, int(y60), (0.6, 0.6, 0.6))
    oiio.ImageBufAlgo.render_text(img, W - R - 70, int(y60) - 6, "60 FPS", 14, "", (0.4, 0.4, 0.4))
    oiio.ImageBufAlgo.render_box(img, L, T, W - R, H - B, (0, 0, 0))
    for i, (key, label, color) in enumerate(SERIES):
        pts = [px(r["points"], r[key]) for r in rows]
        for (xa, ya), (xb, yb) in itertools.pairwise(pts):
            for d in (-1, 0, 1):
                oiio.ImageBufAlgo.render_line(img, int(xa), int(ya) + d, int(xb), int(yb) + d, color)
        for x, y in pts:
            oiio.ImageBufAlgo.render_box(img, int(x) - 3, int(y) - 3, int(x) + 3, int(y) + 3, color, fill=True)
        oiio.ImageBufAlgo.render_box(img, W - R - 300, T + 14 + 22 * i, W - R - 288, T + 26 + 22 * i, color, fill=True)
        oiio.ImageBufAlgo.render_text(img, W - R - 280, T + 26 + 22 * i, label, 16, "", (0, 0, 0))
    ax, ay = px(800, 72)
    oiio.ImageBufAlgo.render_box(img, int(ax) - 5, int(ay) - 5, int(ax) + 5, int(ay) + 5, (0.5, 0, 0.5))
    oiio.ImageBufAlgo.render_text(
        img, int(ax) + 8, int(ay) - 8, "paper: 72 FPS at 800 points (GT430)", 14, "", (0.5, 0, 0.5)
    )
    oiio.ImageBufAlgo.render_text(
        img, L, 32, "Figure 9 again: frames per second against grid points", 20, "", (0, 0, 0)
    )
    oiio.ImageBufAlgo.render_text(img, L + 250, H - 20, "grid points (vertices)", 16, "", (0, 0, 0))
    if machine:
        oiio.ImageBufAlgo.render_text(img, L, H - 4, machine, 12, "", (0.4, 0.4, 0.4))
    if not img.write(path):
        raise SystemExit(f"cannot write {path}: {img.geterror()}")


if __name__ == "__main__":
    with open(sys.argv[1]) as f:
        data = json.load(f)
    m = data.get("machine", {})
    plot(data["figure9"], sys.argv[2], f"{m.get('cores')} cores, Blender {m.get('blender')}, {m.get('cpu')}")
