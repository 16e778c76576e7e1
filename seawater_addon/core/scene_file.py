# SPDX-License-Identifier: GPL-3.0-or-later
"""Scene files: TOML (read with tomllib) describing camera, sun, sky, sea, shading, render.

Every key is checked against a table; an unknown key or a wrong type is an error that
names the file, the key and what was expected. Pure Python: no bpy.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path

from .frames import RESOLUTION_MAX, RESOLUTION_MIN
from .normalmap import NORMAL_MAP_SPECS
from .params import ParameterError, SeaParams, Spec, check_known, check_shading, defaults, spec_table
from .presets import preset
from .waves import band_warning

ENGINES = ("EEVEE", "CYCLES")
FORMATS = ("PNG", "EXR")

SECTIONS = {
    "camera": (
        Spec("location", tuple, (0.0, -40.0, 6.0), length=3, doc="Camera position, metres"),
        Spec("look_at", tuple, (0.0, 0.0, 0.0), length=3, doc="Point the camera aims at"),
        Spec("lens", float, 30.0, 1.0, 5000.0, doc="Focal length in millimetres (36 mm sensor)"),
        Spec("clip_end", float, 5000.0, 0.0, 1e7, lo_open=True, doc="Far clipping distance, metres"),
    ),
    "sun": (
        Spec("elevation", float, 35.0, -90.0, 90.0, doc="Sun height above the horizon, degrees"),
        Spec("azimuth", float, 110.0, -360.0, 360.0, doc="Direction to the sun, degrees from +X"),
        Spec("angle", float, 0.53, 0.0, 180.0, doc="Angular diameter of the sun (soft shadows), degrees"),
        Spec("strength", float, 4.0, 0.0, 1e5, doc="Sun irradiance, W/m^2 (Blender units)"),
        Spec("color", tuple, (1.0, 0.96, 0.9), length=3, doc="Sun colour, linear RGB"),
    ),
    "sky": (
        Spec("type", str, "PHYSICAL", choices=("PHYSICAL", "COLOR"), doc="Physical sky or a flat colour"),
        Spec(
            "strength", float, 0.05, 0.0, 1e4, doc="Sky brightness (0.05 balances a physical sky against a 4 W/m^2 sun)"
        ),
        Spec("color", tuple, (0.4, 0.55, 0.8), length=3, doc="Sky colour when type = COLOR"),
        Spec("air_density", float, 1.0, 0.0, 10.0, doc="Physical sky: air density"),
        Spec("aerosol_density", float, 1.0, 0.0, 10.0, doc="Physical sky: aerosols (haze)"),
    ),
    "render": (
        Spec("engine", str, "EEVEE", choices=ENGINES, doc="Render engine"),
        Spec("resolution", tuple, (640.0, 360.0), length=2, doc="Image width and height in pixels"),
        Spec("samples", int, 16, 1, 65536, doc="Samples per pixel"),
        Spec("frame_start", int, 1, 0, 1_000_000, doc="First frame"),
        Spec("frame_end", int, 1, 0, 1_000_000, doc="Last frame"),
        Spec("fps", int, 24, 1, 240, doc="Frames per second"),
        Spec("format", str, "PNG", choices=FORMATS, doc="Output image format"),
    ),
    "floor": (
        Spec("enabled", bool, False, doc="Add a flat sea floor (shallow water, caustics)"),
        Spec("depth", float, 4.0, 0.0, 1e4, lo_open=True, doc="Depth of the floor below the mean surface, metres"),
        Spec("color", tuple, (0.62, 0.55, 0.42), length=3, doc="Floor albedo (sand), linear RGB"),
        Spec("caustics", bool, False, doc="Project the sea's caustics onto the floor"),
        Spec("caustics_tile", float, 16.0, 0.5, 1000.0, doc="Period of the caustic pattern, metres"),
        Spec("caustics_size", int, 256, 8, 4096, doc="Pixels per side of the caustics image"),
    ),
    "sphere": (
        Spec("enabled", bool, False, doc="Add a UV sphere shaded with the sphere-disc normal map"),
        Spec("radius", float, 1.0, 0.0, 1e4, lo_open=True, doc="Sphere radius, metres"),
        Spec("location", tuple, (0.0, 0.0, 1.0), length=3, doc="Sphere centre"),
        Spec("color", tuple, (0.8, 0.8, 0.8), length=3, doc="Sphere base colour"),
        *NORMAL_MAP_SPECS,
    ),
    "boat": (
        Spec("enabled", bool, False, doc="Float an open boat on the sea (the scene builder's hull shape)"),
        Spec("length", float, 5.0, 0.5, 200.0, doc="Length overall, metres (the bow points along the heading)"),
        Spec("beam", float, 2.0, 0.2, 50.0, doc="Width, metres"),
        Spec("depth", float, 1.0, 0.1, 20.0, doc="Keel to rim, metres"),
        Spec("draft", float, 0.4, 0.0, 20.0, doc="Keel below the waterline, metres"),
        Spec("damping", float, 0.5, 0.0, 60.0, doc="Time constant of the float's low-pass, seconds (0: none)"),
        Spec("location", tuple, (0.0, 0.0), length=2, doc="Where it floats (x, y), metres"),
        Spec("heading", float, 0.0, -360.0, 360.0, doc="Direction of the bow, degrees anticlockwise from +Y"),
        Spec("color", tuple, (0.75, 0.22, 0.12), length=3, doc="Hull colour, linear RGB"),
        Spec("dry_hull", bool, True, doc="Remove the sea's surface inside the hull (no water in the cockpit)"),
    ),
}
SEA_EXTRA = (Spec("enabled", bool, True, doc="Add the sea"),)


@dataclass(frozen=True)
class SceneSpec:
    path: str
    name: str
    description: str
    camera: dict
    sun: dict
    sky: dict
    render: dict
    sphere: dict
    floor: dict
    sea: SeaParams
    sea_enabled: bool
    shading: dict
    boat: dict

    def warnings(self) -> list:
        """What the file asks for that works but is probably not meant, one line each."""
        band = band_warning(self.sea) if self.sea_enabled else None
        return [] if band is None else [f"{self.path}: [sea] {band}"]


def _section(values, specs, where):
    table = spec_table(specs)
    if not isinstance(values, dict):
        raise ParameterError(f"{where}: expected a table, got {type(values).__name__}")
    out = defaults(specs)
    for key, value in values.items():
        check_known(key, table, f"{where} ")
        out[key] = table[key].check(value, f"{where} ")
    return out


def parse_scene(data: dict, path: str = "<scene>") -> SceneSpec:
    """Validate a decoded TOML document."""
    known = {"name", "description", "preset", "sea", "shading", *SECTIONS}
    for key in data:
        check_known(key, sorted(known), f"{path}: ")
    name = data.get("name", Path(path).stem)
    if not isinstance(name, str) or not name or "/" in name or not name.isprintable():
        raise ParameterError(f"{path}: name: expected a non-empty printable string without '/', got {name!r}")
    desc = data.get("description", "")
    if not isinstance(desc, str):
        raise ParameterError(f"{path}: description: expected a string, got {type(desc).__name__}")
    render_raw = data.get("render", {})
    if isinstance(render_raw, dict):  # the command line takes "cycles" or "CYCLES": so does the file
        data = {
            **data,
            "render": {
                k: v.upper() if k in ("engine", "format") and isinstance(v, str) else v for k, v in render_raw.items()
            },
        }
    sec = {s: _section(data.get(s, {}), specs, f"{path}: [{s}]") for s, specs in SECTIONS.items()}
    w, h = sec["render"]["resolution"]
    for label, v in (("width", w), ("height", h)):
        if v != int(v) or not RESOLUTION_MIN <= v <= RESOLUTION_MAX:
            raise ParameterError(
                f"{path}: [render] resolution: {label} must be an integer {RESOLUTION_MIN}..{RESOLUTION_MAX}, got {v:g}"
            )
    sec["render"]["resolution"] = (int(w), int(h))
    if sec["render"]["frame_end"] < sec["render"]["frame_start"]:
        raise ParameterError(f"{path}: [render] frame_end: expected >= frame_start, got {sec['render']['frame_end']}")
    base = {"sea": {}, "shading": {}}
    if "preset" in data:
        if not isinstance(data["preset"], str):
            raise ParameterError(f"{path}: preset: expected a string, got {type(data['preset']).__name__}")
        base = preset(data["preset"], f"{path}: ")
    sea_raw = data.get("sea", {})
    if not isinstance(sea_raw, dict):
        raise ParameterError(f"{path}: [sea]: expected a table, got {type(sea_raw).__name__}")
    sea_raw = {**base["sea"], **sea_raw}
    extra = _section({k: sea_raw.pop(k) for k in list(sea_raw) if k == "enabled"}, SEA_EXTRA, f"{path}: [sea]")
    sea = SeaParams.from_mapping(sea_raw, f"{path}: [sea] ")
    shading_raw = data.get("shading", {})
    if not isinstance(shading_raw, dict):
        raise ParameterError(f"{path}: [shading]: expected a table, got {type(shading_raw).__name__}")
    shading = check_shading({**base["shading"], **shading_raw}, f"{path}: [shading] ")
    if sec["boat"]["enabled"] and not extra["enabled"]:
        raise ParameterError(f"{path}: [boat] enabled: a boat needs the sea ([sea] enabled = true)")
    if sec["boat"]["draft"] >= sec["boat"]["depth"]:
        raise ParameterError(
            f"{path}: [boat] draft: expected less than depth ({sec['boat']['depth']:g} m), got {sec['boat']['draft']:g}"
        )
    if sec["floor"]["enabled"]:
        if "floor_depth" in shading_raw:
            raise ParameterError(f"{path}: [shading] floor_depth: set by [floor] depth when the floor is enabled")
        shading["floor_depth"] = sec["floor"]["depth"]
    return SceneSpec(
        path,
        name,
        desc,
        sec["camera"],
        sec["sun"],
        sec["sky"],
        sec["render"],
        sec["sphere"],
        sec["floor"],
        sea,
        extra["enabled"],
        shading,
        sec["boat"],
    )


def load_scene(path) -> SceneSpec:
    """Read and validate a scene file; every problem is a ParameterError naming the file."""
    p = Path(path)
    try:
        raw = p.read_bytes()
    except OSError as e:
        raise ParameterError(f"{path}: cannot read the scene file ({e.strerror})") from None
    try:
        data = tomllib.loads(raw.decode("utf-8-sig"))  # editors on Windows may start the file with a BOM
    except UnicodeDecodeError:
        raise ParameterError(f"{path}: not a UTF-8 text file") from None
    except tomllib.TOMLDecodeError as e:
        raise ParameterError(f"{path}: not valid TOML: {e}") from None
    return parse_scene(data, str(path))


def reference_markdown() -> str:
    """docs/scene-files.md: every table and key with its type, range and default."""
    from .params import SEA_SPECS, SHADING_SPECS
    from .presets import PRESETS

    tables = [
        ("camera", SECTIONS["camera"]),
        ("sun", SECTIONS["sun"]),
        ("sky", SECTIONS["sky"]),
        ("sea", SEA_EXTRA + SEA_SPECS),
        ("shading", SHADING_SPECS),
        ("floor", SECTIONS["floor"]),
        ("sphere", SECTIONS["sphere"]),
        ("boat", SECTIONS["boat"]),
        ("render", SECTIONS["render"]),
    ]
    out = [
        "# Scene files",
        "",
        "Scene files are TOML. Top-level keys: `name` (the output prefix; default: the file's stem), "
        "`description`, `preset` (one of " + ", ".join(f"`{p}`" for p in PRESETS) + ": sea and shading "
        "values that the file's own keys override), and the tables below. Every key is optional; an unknown key or "
        "a value of the wrong type or range is an error naming the file, the table, the key and what was expected.",
        "",
        "This page is generated from the parameter tables (`seawater_addon/core/params.py`, "
        "`seawater_addon/core/scene_file.py`); a test keeps it current.",
        "",
    ]
    for name, specs in tables:
        out += [f"## [{name}]", "", "| key | type and range | default | meaning |", "|---|---|---|---|"]
        for s in specs:
            default = list(s.default) if isinstance(s.default, tuple) else s.default
            out.append(f"| `{s.name}` | {s.describe()} | `{json_value(default)}` | {s.doc} |")
        out.append("")
    return "\n".join(out)


def json_value(v):
    import json

    return json.dumps(v)
