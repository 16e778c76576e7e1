# SPDX-License-Identifier: GPL-3.0-or-later
"""The manifest of a batch render's output folder: which frames were written, from which scene
file and settings, and a check that the folder holds exactly them (pure Python).

One JSON file per folder, ``seawater-manifest.json``, updated by every render that writes there
(farm tasks too, one at a time under a lock file) and replaced atomically, so a reader never sees
half of it.
"""

from __future__ import annotations

import contextlib
import fcntl
import hashlib
import json
import os
from pathlib import Path

NAME = "seawater-manifest.json"
LOCK = ".seawater-manifest.lock"
FORMAT = 1


def addon_version() -> str:
    """The add-on's version, from the extension's blender_manifest.toml (the repository root)."""
    import tomllib

    with open(Path(__file__).resolve().parents[2] / "blender_manifest.toml", "rb") as f:
        return tomllib.load(f)["version"]


def file_sha256(path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def read(out_dir) -> dict:
    """The manifest's frames, by file name; empty when there is none yet."""
    path = Path(out_dir) / NAME
    if not path.exists():
        return {}
    try:
        data = json.loads(path.read_text("utf-8"))
    except (OSError, ValueError) as e:
        raise ValueError(f"{path}: unreadable manifest ({e})") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT or not isinstance(data.get("frames"), dict):
        raise ValueError(f"{path}: not a seawater manifest of format {FORMAT}")
    return data["frames"]


@contextlib.contextmanager
def _locked(out_dir):
    with open(Path(out_dir) / LOCK, "a") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # farm tasks sharing the folder take turns
        try:
            yield
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


def record(out_dir, entries: list) -> None:
    """Add or replace the frames ``entries`` (dicts with at least "file"); raises OSError."""
    out_dir = Path(out_dir)
    with _locked(out_dir):
        frames = read(out_dir)
        frames.update({e["file"]: e for e in entries})
        tmp = out_dir / f".{NAME}.partial"
        text = json.dumps({"format": FORMAT, "frames": dict(sorted(frames.items()))}, indent=1)
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text + "\n")
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, out_dir / NAME)


def entry(path, frame, seconds, job: dict) -> dict:
    """What the manifest says of one written frame: ``job`` holds engine, samples, resolution,
    format, scene_sha256 and addon_version."""
    path = Path(path)
    return {
        "file": path.name,
        "frame": frame,
        **job,
        "seconds": None if seconds is None else round(seconds, 3),
        "bytes": path.stat().st_size,
        "sha256": file_sha256(path),
    }


def verify(out_dir, files: dict, scene_sha256: str | None) -> list:
    """Problems with the frames ``files`` ({frame: file name}) in ``out_dir``: one line each,
    empty when every frame is there, unchanged since it was written, and (unless
    ``scene_sha256`` is None) rendered from the scene file with that hash."""
    out_dir = Path(out_dir)
    try:
        frames = read(out_dir)
    except ValueError as e:
        return [str(e)]
    if not frames and files:
        return [f"{out_dir / NAME}: no manifest (nothing rendered here yet?)"]
    problems = []
    for frame, name in sorted(files.items()):
        e, path = frames.get(name), out_dir / name
        if e is None:
            problems.append(f"frame {frame}: {name} is not in the manifest")
        elif not path.is_file():
            problems.append(f"frame {frame}: {name} is missing")
        elif path.stat().st_size != e["bytes"] or file_sha256(path) != e["sha256"]:
            problems.append(f"frame {frame}: {name} changed since it was written")
        elif scene_sha256 is not None and e["scene_sha256"] != scene_sha256:
            problems.append(f"frame {frame}: {name} was rendered from another version of the scene file")
    return problems


def verify_folder(out_dir) -> list:
    """``verify`` for every frame the folder's manifest lists, all from one scene file."""
    try:
        frames = read(out_dir)
    except ValueError as e:
        return [str(e)]
    if not frames:
        return [f"{Path(out_dir) / NAME}: no manifest (nothing rendered here yet?)"]
    scenes = {e["scene_sha256"] for e in frames.values()}
    mixed = [f"{len(scenes)} versions of the scene file rendered into one folder"] if len(scenes) > 1 else []
    return mixed + verify(out_dir, {e["frame"]: name for name, e in frames.items()}, None)
