"""Batch faults: a failing frame keeps the others and leaves no partial file."""

import pytest

from seawater_addon.blender.batch import renderer
from seawater_addon.core.frames import partial_path

pytestmark = pytest.mark.slow


def test_a_failing_frame_does_not_lose_the_others(scene, tmp_path, monkeypatch, reliability):
    def fake_render(sc, path):
        if sc.frame_current == 3:
            partial_path(path).write_bytes(b"half an image")
            raise RuntimeError("out of memory")
        path.write_bytes(b"png")

    monkeypatch.setattr(renderer, "render_still", fake_render)
    res = renderer.render_frames(scene, [1, 2, 3, 4], tmp_path, "s", "EEVEE", log=lambda m: None)
    assert res.written == [1, 2, 4] and list(res.failed) == [3] and "out of memory" in res.failed[3]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s_eevee_0001.png", "s_eevee_0002.png", "s_eevee_0004.png"]
    reliability("frame failures injected mid-batch (others kept, no partial file)", 1)
