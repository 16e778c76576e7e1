# SPDX-License-Identifier: GPL-3.0-or-later
"""Frame ranges, farm chunks and output names for batch renders (pure Python)."""

from __future__ import annotations

import os
import re
import tempfile
from pathlib import Path

from .params import ParameterError

FRAME_MAX = 1_000_000
RESOLUTION_MIN = 4  # Blender renders nothing smaller: it silently makes a 1x1 or 3x2 image 4x4
RESOLUTION_MAX = 16384


def parse_frames(text: str):
    """'7' or '1-250' -> (first, last)."""
    m = re.fullmatch(r"\s*(\d+)\s*(?:-\s*(\d+)\s*)?", text or "")
    if not m:
        raise ParameterError(f"--frames: expected A or A-B with whole numbers, got {text!r}")
    a = int(m.group(1))
    b = int(m.group(2)) if m.group(2) is not None else a
    if b < a or b > FRAME_MAX:
        raise ParameterError(f"--frames: expected A-B with A <= B <= {FRAME_MAX}, got {text!r}")
    return a, b


def parse_chunk(text: str):
    """'i/n' (1-based) -> (i, n)."""
    m = re.fullmatch(r"\s*(\d+)\s*/\s*(\d+)\s*", text or "")
    if not m or not 1 <= int(m.group(1)) <= int(m.group(2)):
        raise ParameterError(f"--chunk: expected i/n with 1 <= i <= n, got {text!r}")
    return int(m.group(1)), int(m.group(2))


def chunk_frames(first: int, last: int, chunk=(1, 1)):
    """The frames of chunk i of n: contiguous, sizes differing by at most one. A chunk with no
    frames is an error: a farm worker that renders nothing has been given a wrong i/n."""
    i, n = chunk
    frames = list(range(first, last + 1))
    if n > len(frames):
        raise ParameterError(
            f"--chunk: {i}/{n} splits {len(frames)} frames ({first}-{last}) into more parts than frames; "
            f"n may be at most {len(frames)}"
        )
    size, extra = divmod(len(frames), n)
    start = (i - 1) * size + min(i - 1, extra)
    return frames[start : start + size + (1 if i <= extra else 0)]


def parse_resolution(text: str):
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text or "")
    lo, hi = RESOLUTION_MIN, RESOLUTION_MAX
    if not m or not (lo <= int(m.group(1)) <= hi and lo <= int(m.group(2)) <= hi):
        raise ParameterError(f"--resolution: expected WxH with {lo}..{hi} pixels each, got {text!r}")
    return int(m.group(1)), int(m.group(2))


def frame_path(out_dir, name, engine, frame, fmt="PNG"):
    return Path(out_dir) / f"{name}_{engine.lower()}_{frame:04d}.{fmt.lower()}"


def check_writable(folder, label):
    """Refuse, naming ``label``, a folder that cannot take a file. A real write, not os.access:
    root passes access checks on read-only mounts and full disks."""
    try:
        with tempfile.NamedTemporaryFile(dir=folder, prefix=".seawater-probe-") as probe:
            probe.write(b"\0" * 4096)
            probe.flush()
            os.fsync(probe.fileno())
    except OSError as e:
        raise ParameterError(f"{label}: cannot write to {folder} ({e.strerror or e})") from None


def partial_path(path: Path) -> Path:
    """Where a frame is written before it is renamed into place."""
    return path.with_name(f".{path.stem}.partial{path.suffix}")


PASSES_MAX = 16  # combined + the light model's terms + Blender's own passes, generously
# Bytes per pixel of a written frame, measured on rendered seas (Cycles, 16 samples, 320x180): PNG
# RGB 8-bit 1.45-1.57 (of 3 uncompressed), EXR RGBA float with ZIP 11.5 (of 16). The estimate
# stays above those and within 2x of them, so a job that fits is not refused.
BYTES_PER_PIXEL = {"PNG": 2.0, "EXR": 12.8}
HEADER_BYTES = 4096


def frames_bytes(width: int, height: int, fmt: str, n_frames: int, passes: bool = False) -> int:
    """The bytes ``n_frames`` frames are expected to take on disk (see BYTES_PER_PIXEL)."""
    per_pixel = BYTES_PER_PIXEL[fmt] * (PASSES_MAX if passes else 1)
    return int(n_frames * (width * height * per_pixel + HEADER_BYTES))


def check_free_space(free: int, need: int, where) -> None:
    if free < need:
        raise ParameterError(
            f"--out: {where} has {free / 2**20:.1f} MiB free; the frames to render need about {need / 2**20:.1f} MiB"
        )
