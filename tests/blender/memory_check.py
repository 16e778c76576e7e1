"""Fresh process: render a 250-frame animation and report resident memory at frames 10 and 250."""

import json
import re
import sys
from pathlib import Path

from seawater_addon.blender.batch import renderer, scene_build, session
from seawater_addon.core.scene_file import parse_scene


def rss_mib():
    status = Path("/proc/self/status").read_text()
    return int(re.search(r"VmRSS:\s+(\d+) kB", status).group(1)) / 1024


out = Path(sys.argv[1])
spec = parse_scene(
    {
        "sea": {"extent": "PATCH", "resolution": 48, "waves": 8, "choppiness": 0.5},
        "floor": {"enabled": True, "depth": 3.0, "caustics": True, "caustics_size": 32},
        "render": {"engine": "CYCLES", "resolution": [24, 16], "samples": 1, "frame_start": 1, "frame_end": 250},
    },
    "memory.toml",
)
session.start()
scene = scene_build.build_scene(spec)
session.make_current(scene)
# Workbench keeps 250 frames within a test's budget (Cycles spends ~2.5 s a frame on scene
# sync here); every frame still evaluates the sea, updates the caustics and writes a file.
scene.render.engine = "BLENDER_WORKBENCH"
frames = int(sys.argv[2]) if len(sys.argv) > 2 else 250
rss = {}


def log(line):
    frame = int(re.search(r"\(#(\d+)\)", line).group(1))
    if frame in (10, frames):
        rss[frame] = rss_mib()


res = renderer.render_frames(scene, list(range(1, frames + 1)), out, "memory", "WORKBENCH", log=log)
print("RESULT " + json.dumps({"rss": rss, "written": len(res.written), "failed": len(res.failed)}))
