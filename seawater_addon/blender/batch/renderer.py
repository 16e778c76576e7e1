# SPDX-License-Identifier: GPL-3.0-or-later
"""Batch rendering: one scene file, a list of frames, atomic files, a summary."""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field
from pathlib import Path

import bpy

from ...core.frames import frame_path, partial_path


@dataclass
class BatchResult:
    written: list = field(default_factory=list)
    skipped: list = field(default_factory=list)
    failed: dict = field(default_factory=dict)  # frame -> message

    @property
    def ok(self):
        return not self.failed


def render_still(scene, path: Path):
    """Render the scene's current frame and write it to ``path`` atomically."""
    tmp = partial_path(path)
    bpy.ops.render.render(scene=scene.name)
    # save_render writes every pass into a multilayer EXR (one part per pass) and, unlike
    # write_still, prints nothing, so the batch's own line per frame stays the only one.
    bpy.data.images["Render Result"].save_render(str(tmp), scene=scene)
    if not tmp.is_file():
        raise RuntimeError(f"Blender wrote no image to {tmp}")
    os.replace(tmp, path)


def render_frames(scene, frames, out_dir, name, engine, fmt="PNG", overwrite=False, log=print):
    """Render ``frames``; existing complete frames are kept (resume) unless ``overwrite``.

    A failing frame is reported and the batch goes on, so finished frames are never lost.
    """
    if scene != bpy.context.scene:
        raise ValueError(f"scene {scene.name!r} must be the context scene to render frames (see session.make_current)")
    out_dir = Path(out_dir)
    result = BatchResult()
    n = len(frames)
    for i, frame in enumerate(frames, 1):
        path = frame_path(out_dir, name, engine, frame, fmt)
        if path.exists() and not overwrite:
            result.skipped.append(frame)
            log(f"frame {i} of {n} (#{frame}): exists, skipped -> {path}")
            continue
        t0 = time.perf_counter()
        try:
            scene.frame_set(frame)
            render_still(scene, path)
        except Exception as e:  # noqa: BLE001  any failure is this frame's: reported in the summary and exit code
            partial_path(path).unlink(missing_ok=True)
            result.failed[frame] = f"{type(e).__name__}: {e}"
            log(f"frame {i} of {n} (#{frame}): FAILED after {time.perf_counter() - t0:.2f} s: {e}")
            continue
        result.written.append(frame)
        log(f"frame {i} of {n} (#{frame}): {time.perf_counter() - t0:.2f} s -> {path}")
    return result
