"""Fuzzing the scene-file loader: no input crashes it or hangs it; bad input is a ParameterError."""

import contextlib
import math
import time

import numpy as np

from seawater_addon.core.params import SEA_SPECS, SHADING_SPECS, ParameterError
from seawater_addon.core.scene_file import SECTIONS, load_scene, parse_scene

TABLES = {
    **{k: [s.name for s in v] for k, v in SECTIONS.items()},
    "sea": [s.name for s in SEA_SPECS] + ["enabled"],
    "shading": [s.name for s in SHADING_SPECS],
}
WEIRD = [
    0,
    -1,
    1,
    2**63,
    -(2**63),
    0.0,
    -0.0,
    1e308,
    -1e308,
    math.inf,
    -math.inf,
    math.nan,
    True,
    False,
    "",
    "x",
    "EEVEE",
    "JONSWAP",
    [],
    [1],
    [1, 2],
    [1, 2, 3],
    [1, 2, 3, 4],
    ["a", "b", "c"],
    [math.nan, 0, 0],
    {},
    {"a": 1},
    "\x00",
    "é" * 1000,
    1e-320,
]


def random_document(rng):
    doc = {}
    for table, keys in TABLES.items():
        if rng.random() < 0.5:
            continue
        t = {}
        for key in rng.choice(keys, size=rng.integers(0, 4), replace=True):
            t[str(key)] = WEIRD[rng.integers(len(WEIRD))]
        if rng.random() < 0.1:
            t["not_a_key"] = 1
        doc[table] = t if rng.random() > 0.05 else WEIRD[rng.integers(len(WEIRD))]
    if rng.random() < 0.1:
        doc["preset"] = WEIRD[rng.integers(len(WEIRD))]
    if rng.random() < 0.05:
        doc["name"] = WEIRD[rng.integers(len(WEIRD))]
    return doc


def test_random_documents_never_crash_the_loader(reliability):
    rng = np.random.default_rng(20261213)
    outcomes = {"ok": 0, "error": 0}
    t0 = time.perf_counter()
    for _ in range(6000):  # one table more, fewer valid documents: 29 of 3000 with [boat]
        doc = random_document(rng)
        try:
            parse_scene(doc, "fuzz.toml")
            outcomes["ok"] += 1
        except ParameterError as e:
            assert str(e).startswith("fuzz.toml"), str(e)
            outcomes["error"] += 1
    assert time.perf_counter() - t0 < 30
    assert outcomes["ok"] > 50 and outcomes["error"] > 500
    reliability("random scene documents (valid / rejected with a named key)", 3000)
    reliability("of them rejected with a ParameterError", outcomes["error"])


def test_random_bytes_never_crash_the_file_reader(tmp_path, reliability):
    rng = np.random.default_rng(7)
    path = tmp_path / "g.toml"
    seeds = [b"[sea]\nsize = 3.0\n", b'name = "x"\n[render]\nresolution = [64, 36]\n', b"[camera]\nlens = 50\n"]
    for i in range(400):
        base = bytearray(seeds[i % 3])
        for _ in range(rng.integers(1, 6)):
            pos = int(rng.integers(0, len(base) + 1))
            base[pos:pos] = bytes([int(rng.integers(0, 256))])
        path.write_bytes(bytes(base))
        with contextlib.suppress(ParameterError):
            load_scene(path)
    reliability("scene files with random bytes inserted", 400)
