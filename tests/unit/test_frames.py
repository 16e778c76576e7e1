"""Frame ranges and render-farm chunks."""

import pytest

from seawater_addon.core import frames as F
from seawater_addon.core.params import ParameterError


def test_frame_ranges():
    assert F.parse_frames("7") == (7, 7)
    assert F.parse_frames("1-250") == (1, 250)
    for bad in ("", "a-b", "5-2", "-3", "1-2-3"):
        with pytest.raises(ParameterError, match="--frames"):
            F.parse_frames(bad)


def test_chunks_cover_every_frame_once():
    for n in (1, 3, 7, 10):
        parts = [F.chunk_frames(1, 10, (i, n)) for i in range(1, n + 1)]
        flat = [f for p in parts for f in p]
        assert flat == list(range(1, 11))
        assert max(map(len, parts)) - min(map(len, parts)) <= 1
    with pytest.raises(ParameterError, match="--chunk"):
        F.parse_chunk("4/3")
    # more parts than frames leaves some workers nothing: an error, not a silent empty render
    with pytest.raises(ParameterError, match=r"--chunk: 11/13 splits 10 frames \(1-10\) into more parts"):
        F.chunk_frames(1, 10, (11, 13))


def test_resolution_and_names(tmp_path):
    assert F.parse_resolution("640x360") == (640, 360)
    with pytest.raises(ParameterError, match="--resolution"):
        F.parse_resolution("640")
    p = F.frame_path(tmp_path, "default", "EEVEE", 3)
    assert p.name == "default_eevee_0003.png"
    assert F.partial_path(p).name == ".default_eevee_0003.partial.png"


def test_free_space_check_names_the_folder_and_sizes():
    need = F.frames_bytes(1920, 1080, "PNG", 250)
    # measured frames (tests/blender/test_batch_trust.py checks a real one): 1.45-1.57 bytes/px
    assert 1.0 < need / (250 * 1920 * 1080 * 1.57) < 2.0
    assert (
        F.frames_bytes(64, 64, "EXR", 1, passes=True)
        > F.frames_bytes(64, 64, "EXR", 1)
        > F.frames_bytes(64, 64, "PNG", 1)
    )
    F.check_free_space(need, need, "out")
    with pytest.raises(ParameterError, match=r"--out: out has 1\.0 MiB free; the frames to render need about 2\.0 MiB"):
        F.check_free_space(2**20, 2**21, "out")
