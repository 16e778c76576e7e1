# SPDX-License-Identifier: GPL-3.0-or-later
"""Batch rendering: one scene file, a list of frames, checked atomic files, a manifest, a summary.

A frame counts as written only when its file was written under a temporary name, flushed,
re-opened and decoded whole at the requested size and format, renamed into place and entered
in the folder's manifest. Anything else is that frame's failure, and the batch goes on.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field
from pathlib import Path

import bpy

from ...core import manifest
from ...core.frames import frame_path, partial_path
from ..look.images import flush_and_check, image_problem


@dataclass
class BatchResult:
    written: list = field(default_factory=list)
    skipped: list = field(default_factory=list)
    failed: dict = field(default_factory=dict)  # frame -> message

    @property
    def ok(self):
        return not self.failed


def _expected(scene, path: Path):
    r = scene.render
    scale = r.resolution_percentage / 100
    return round(r.resolution_x * scale), round(r.resolution_y * scale), path.suffix[1:]


def render_still(scene, path: Path):
    """Render the scene's current frame and write it to ``path`` atomically, checked."""
    tmp = partial_path(path)
    bpy.ops.render.render(scene=scene.name)
    # save_render writes every pass into a multilayer EXR (one part per pass) and, unlike
    # write_still, prints nothing, so the batch's own line per frame stays the only one.
    # It reports no write errors (a full disk only logs "File too large"): the check does.
    bpy.data.images["Render Result"].save_render(str(tmp), scene=scene)
    problem = flush_and_check(tmp, *_expected(scene, path))
    if problem:
        raise OSError(f"the written file is {problem}")
    os.replace(tmp, path)


def _discard(path: Path):
    """Remove a frame's partial file; what stops that is returned, not raised."""
    tmp = partial_path(path)
    try:
        if tmp.is_dir() and not tmp.is_symlink():
            return f"; {tmp} is a folder, left alone"
        tmp.unlink(missing_ok=True)
    except OSError as e:
        return f"; removing {tmp} failed: {e.strerror or e}"
    return ""


def render_frames(scene, frames, out_dir, name, engine, fmt="PNG", overwrite=False, log=print, job=None, progress=None):
    """Render ``frames``; existing complete frames are kept (resume) unless ``overwrite``.

    ``job`` (engine, samples, resolution, format, scene hash, add-on version) goes into the
    folder's manifest with every frame; None writes no manifest. ``progress`` is called with
    (frames done, frames in all, message) after every frame, for a farm's progress lines.
    """
    if scene != bpy.context.scene:
        raise ValueError(f"scene {scene.name!r} must be the context scene to render frames (see session.make_current)")
    out_dir = Path(out_dir)
    result = BatchResult()
    n = len(frames)
    for i, frame in enumerate(frames, 1):
        path = frame_path(out_dir, name, engine, frame, fmt)
        log(f"frame {i} of {n} (#{frame}): {_one_frame(scene, frame, path, overwrite, result, job)} -> {path}")
        if progress:
            progress(i, n, f"frame {frame}: {'failed' if frame in result.failed else 'done'} ({i} of {n})")
    return result


def _one_frame(scene, frame, path, overwrite, result, job):
    """Render (or keep) one frame into ``result``; returns what happened, for the log."""
    t0 = time.perf_counter()
    note = ""
    if path.exists() and not overwrite:
        problem = image_problem(path, *_expected(scene, path))
        if problem is None:
            try:
                if job is not None and path.name not in manifest.read(path.parent):
                    manifest.record(path.parent, [manifest.entry(path, frame, None, job)])
            except (OSError, ValueError) as e:
                result.failed[frame] = f"kept, but the manifest could not be updated: {e}"
                return "FAILED: " + result.failed[frame]
            result.skipped.append(frame)
            return "exists, skipped"
        note = f"exists but is {problem}, rendered again: "
    try:
        scene.frame_set(frame)
        render_still(scene, path)
        if job is not None:
            manifest.record(path.parent, [manifest.entry(path, frame, time.perf_counter() - t0, job)])
    except Exception as e:  # noqa: BLE001  any failure is this frame's: reported in the summary and exit code
        result.failed[frame] = f"{note}{type(e).__name__}: {e}{_discard(path)}"
        return f"FAILED after {time.perf_counter() - t0:.2f} s: {result.failed[frame]}"
    result.written.append(frame)
    return f"{note}{time.perf_counter() - t0:.2f} s"
