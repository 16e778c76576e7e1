# SPDX-License-Identifier: GPL-3.0-or-later
"""Parameter tables: one place that says each setting's type, range and meaning.

The scene-file loader, the Blender properties (their min/max and descriptions) and the
validation errors all read these tables, so a range is stated once.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, make_dataclass
from typing import Any

from . import spectra

GRID_RESOLUTION_MAX = 2048  # vertices per side: 4.2M vertices, the top of the paper's Figure 9
WAVES_MAX = 256
BYTES_PER_VERTEX = 160  # measured order of a displaced GN grid with UVs and 3 attributes


class ParameterError(ValueError):
    """A setting outside its allowed range; the message names it and the range."""


def check_known(key, known, where="", what="key"):
    """Refuse a key that is not one of ``known``, listing those that are."""
    if key not in known:
        raise ParameterError(f"{where}{key}: unknown {what} (known: {', '.join(known)})")


@dataclass(frozen=True)
class Spec:
    name: str
    kind: type  # float, int, bool, str, tuple
    default: Any  # of the spec's kind
    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False  # lo itself is not allowed (size > 0)
    choices: tuple = ()
    length: int = 0  # for tuples
    doc: str = ""

    def describe(self) -> str:
        if self.choices:
            return "one of " + ", ".join(repr(c) for c in self.choices)
        if self.kind is tuple:
            return f"a list of {self.length} numbers"
        name = {float: "a number", int: "an integer", bool: "true or false", str: "a string"}[self.kind]
        parts = []
        if self.lo is not None:
            parts.append(f"{'>' if self.lo_open else '>='} {self.lo:g}")
        if self.hi is not None:
            parts.append(f"<= {self.hi:g}")
        return name + (" " + " and ".join(parts) if parts else "")

    def check(self, value: Any, where: str = "") -> Any:
        """Return ``value`` converted to this kind, or raise ParameterError naming it."""
        label = f"{where}{self.name}"
        ok_types = {float: (int, float), int: (int,), bool: (bool,), str: (str,), tuple: (list, tuple)}[self.kind]
        if isinstance(value, bool) and self.kind is not bool:
            raise ParameterError(f"{label}: expected {self.describe()}, got {value!r}")
        if not isinstance(value, ok_types):
            raise ParameterError(f"{label}: expected {self.describe()}, got {type(value).__name__} {value!r}")
        if self.kind is tuple:
            items: Any = value  # a list or tuple, checked above
            if len(items) != self.length or not all(
                isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in items
            ):
                raise ParameterError(f"{label}: expected {self.describe()}, got {value!r}")
            return tuple(float(v) for v in items)
        if self.choices:
            if value not in self.choices:
                raise ParameterError(f"{label}: expected {self.describe()}, got {value!r}")
            return value
        if self.kind in (float, int):
            if not math.isfinite(value):
                raise ParameterError(f"{label}: expected {self.describe()}, got {value!r}")
            bad_lo = self.lo is not None and (value <= self.lo if self.lo_open else value < self.lo)
            bad_hi = self.hi is not None and value > self.hi
            if bad_lo or bad_hi:
                raise ParameterError(f"{label}: expected {self.describe()}, got {value!r}")
            return self.kind(value)
        return value


SPECTRA = ("PHILLIPS", "PIERSON_MOSKOWITZ", "JONSWAP")

EXTENTS = ("HORIZON", "PATCH")

SEA_SPECS = (
    Spec(
        "extent",
        str,
        "HORIZON",
        choices=EXTENTS,
        doc="Horizon: a sea around the camera out to the horizon, finer near it; Patch: a square of 'size'",
    ),
    Spec(
        "detail",
        float,
        40.0,
        2.0,
        512.0,
        doc="Horizon sea: target width of its triangles on screen, pixels (smaller: more vertices)",
    ),
    Spec(
        "cull_behind",
        bool,
        True,
        doc="Horizon sea: build no far sea behind the camera (about 40% fewer vertices); off, glossy "
        "objects near the camera reflect the whole sea in Cycles",
    ),
    Spec(
        "cull_sides",
        bool,
        True,
        doc="Horizon sea, with cull_behind: build no far sea beside the camera's view either (about half "
        "the vertices again); off, glossy objects near the camera reflect the sea beside the view in Cycles",
    ),
    Spec(
        "size",
        float,
        200.0,
        0.0,
        1e5,
        lo_open=True,
        doc="Side of the square sea patch in metres (a horizon sea: the tile of its UV map)",
    ),
    Spec("resolution", int, 256, 2, GRID_RESOLUTION_MAX, doc="Patch: grid vertices per side"),
    Spec("spectrum", str, "JONSWAP", choices=SPECTRA, doc="Ocean wave spectrum"),
    Spec("waves", int, 16, 1, WAVES_MAX, doc="Number of wave components K (the detail normal map adds the small ones)"),
    Spec("seed", int, 1, 0, 2**31 - 1, doc="Random seed of directions and phases"),
    Spec(
        "wind_speed",
        float,
        8.0,
        0.0,
        60.0,
        doc="Wind speed 10 m above the sea (U10), metres per second; Pierson-Moskowitz reads it at 19.5 m "
        "and Cox-Munk at 12.5 m through the log profile",
    ),
    Spec("wind_direction", float, 0.0, -360.0, 360.0, doc="Direction the wind blows towards, degrees from +X"),
    Spec("fetch", float, 100_000.0, 0.0, 1e7, lo_open=True, doc="Fetch (JONSWAP) in metres"),
    Spec(
        "depth",
        float,
        200.0,
        0.0,
        1e5,
        lo_open=True,
        doc="Water depth in metres (dispersion, TMA spectrum, breaking height 0.78 d)",
    ),
    Spec("spreading", float, 8.0, 0.0, 100.0, doc="Directional spreading exponent s of cos^2s(theta/2)"),
    Spec("gamma", float, 3.3, 1.0, 10.0, doc="JONSWAP peak enhancement"),
    Spec("sigma", float, 0.0, 0.0, 1.0, doc="JONSWAP peak width; 0 uses 0.07 below / 0.09 above the peak"),
    Spec("min_wavelength", float, 1.0, 0.0, 1e4, lo_open=True, doc="Shortest wave in metres"),
    Spec(
        "max_wavelength",
        float,
        0.0,
        0.0,
        1e5,
        doc="Longest wave in metres; 0: automatic, from the spectrum's peak so the waves hold its energy",
    ),
    Spec(
        "swell_height",
        float,
        0.0,
        0.0,
        30.0,
        doc="Significant height of a swell added to the wind sea, metres; 0: none",
    ),
    Spec("swell_period", float, 10.0, 1.0, 30.0, doc="Peak period of the swell, seconds"),
    Spec("swell_direction", float, 0.0, -360.0, 360.0, doc="Direction the swell travels towards, degrees from +X"),
    Spec("swell_spreading", float, 40.0, 0.0, 100.0, doc="Directional spreading exponent s of the swell"),
    Spec("swell_waves", int, 8, 1, 64, doc="Wave components of the swell (added to Waves)"),
    Spec("choppiness", float, 0.0, 0.0, 4.0, doc="Horizontal (Gerstner) displacement; 0 is the paper's height field"),
    Spec("tile", bool, False, doc="Snap waves to the tile lattice so the sea repeats every 'size' metres"),
    Spec("loop_period", float, 0.0, 0.0, 1e5, doc="Seconds after which the animation repeats; 0 for no loop"),
    Spec("time_scale", float, 1.0, 0.0, 100.0, doc="Simulation seconds per scene second"),
    Spec("time_offset", float, 0.0, -1e6, 1e6, doc="Simulation time at frame 0, seconds"),
    Spec(
        "foam_auto",
        bool,
        True,
        doc="Foam cover from the wind: the whitecap fraction Monahan and O'Muircheartaigh measured "
        "(off: Foam Threshold)",
    ),
    Spec("foam_threshold", float, 0.6, -2.0, 2.0, doc="Foam where the Jacobian falls below this (Foam Auto off)"),
    Spec("foam_softness", float, 0.3, 0.0, 10.0, lo_open=True, doc="Jacobian range over which foam fades in"),
    Spec("foam_fade", float, 0.0, 0.0, 60.0, doc="Seconds foam lingers after a crest breaks (e-folding); 0: no memory"),
    Spec("foam_history", int, 6, 1, 64, doc="Past instants the lingering foam is sampled at (cost: one Jacobian each)"),
)


def spec_table(specs):
    return {s.name: s for s in specs}


SEA = spec_table(SEA_SPECS)


class _SeaChecks:
    """Cross-field checks and loading shared by the generated SeaParams dataclass."""

    # Fields of the generated dataclass that the checks read, declared for the type checker.
    extent: str
    size: float
    resolution: int
    min_wavelength: float
    max_wavelength: float
    tile: bool
    waves: int
    swell_height: float
    swell_waves: int

    @property
    def nyquist_wavelength(self):
        """The shortest wave the patch's grid can hold: two grid spacings (a horizon sea's grid is
        as fine as its shortest wave near the camera, node_groups.lod)."""
        if self.extent == "HORIZON":
            return 0.0
        return 2.0 * self.size / (self.resolution - 1)

    @property
    def shortest_geometry_wavelength(self):
        """Where the geometry's waves stop and the detail normal map takes over."""
        return max(self.min_wavelength, self.nyquist_wavelength)

    @property
    def longest_wavelength(self):
        """The band's longest wave: max_wavelength, or where that is 0 the automatic one
        (spectra.auto_max_wavelength), at least 4x the shortest and, tiled, at most the tile."""
        if self.max_wavelength > 0:
            return self.max_wavelength
        auto = spectra.auto_max_wavelength(self)
        floor = 4.0 * self.shortest_geometry_wavelength
        wavelength = floor if auto is None else max(auto, floor)
        return min(wavelength, self.size) if self.tile else wavelength

    @property
    def wave_count(self):
        """Rows of the wave table: the wind sea's waves and the swell's."""
        return self.waves + (self.swell_waves if self.swell_height > 0 else 0)

    def __post_init__(self):
        for f in fields(self):  # pyright: ignore[reportArgumentType]  self is the generated dataclass
            SEA[f.name].check(getattr(self, f.name))
        longest = self.longest_wavelength
        named = f"max_wavelength ({longest:g} m{', automatic' if self.max_wavelength == 0 else ''})"
        if self.min_wavelength >= longest:
            raise ParameterError(f"min_wavelength: expected a number below {named}, got {self.min_wavelength:g}")
        nyquist = self.nyquist_wavelength
        if nyquist >= longest:
            raise ParameterError(
                f"resolution: {self.resolution} vertices over {self.size:g} m hold no wave shorter than "
                f"{nyquist:g} m, above {named}; raise resolution or max_wavelength"
            )
        if self.tile and self.max_wavelength > self.size:
            raise ParameterError(
                f"max_wavelength: a tiled sea needs waves no longer than size ({self.size:g} m), "
                f"got {self.max_wavelength:g}"
            )
        if self.wave_count > WAVES_MAX:
            raise ParameterError(
                f"swell_waves: waves ({self.waves}) and swell_waves ({self.swell_waves}) together exceed {WAVES_MAX}"
            )

    @classmethod
    def from_mapping(cls, values: dict, where: str = ""):
        checked = {}
        for k, v in values.items():
            check_known(k, SEA, where, "sea setting")
            checked[k] = SEA[k].check(v, where)
        try:
            return cls(**checked)
        except ParameterError as e:  # a rule across fields: say where the fields came from
            raise ParameterError(f"{where}{e}") from None


# The dataclass is generated from the table so that names and defaults are stated once.
SeaParams = make_dataclass(
    "SeaParams",
    [(s.name, s.kind, field(default=s.default)) for s in SEA_SPECS],
    bases=(_SeaChecks,),
    frozen=True,
)
SeaParams.__doc__ = "Validated settings of one sea (see SEA_SPECS for units and ranges)."


def check_grid_fits(resolution_x: int, resolution_y: int, available_bytes: int | None = None):
    """Refuse a grid before anything is allocated when it cannot fit in memory."""
    for n in (resolution_x, resolution_y):
        SEA["resolution"].check(n)
    need = resolution_x * resolution_y * BYTES_PER_VERTEX
    if available_bytes is None:
        available_bytes = available_memory()
    if available_bytes is not None and need > available_bytes:
        raise ParameterError(
            f"resolution: a {resolution_x}x{resolution_y} grid needs about {_bytes(need)}, "
            f"more than the {_bytes(available_bytes)} available"
        )
    return need


def _bytes(n):
    return f"{n / 2**30:.1f} GiB" if n >= 2**30 else f"{n / 2**20:.0f} MiB"


def available_memory():
    import os

    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None


def defaults(specs):
    return {s.name: s.default for s in specs}


SHADING_SPECS = (
    Spec("ior", float, 1.333, 1.0, 4.0, doc="Refractive index of the water (air is 1.0)"),
    Spec(
        "roughness",
        float,
        0.0,
        0.0,
        1.0,
        doc="Beckmann RMS slope m of the sun highlight; 0: automatic, the slopes of Cox and Munk's "
        "sea that neither the geometry nor the detail map carries",
    ),
    Spec("ks", float, math.pi / 4.0, 0.0, 10.0, doc="Specular reflectance k_s of Eq. 5 (pi/4: normalised lobe)"),
    Spec("water_color", tuple, (0.02, 0.12, 0.16), length=3, doc="Colour the water body scatters back (linear RGB)"),
    Spec("absorption", tuple, (0.45, 0.07, 0.03), length=3, doc="Absorption per metre, RGB (Beer-Lambert)"),
    Spec(
        "floor_depth",
        float,
        0.0,
        0.0,
        1e6,
        doc="Depth of a flat sea floor under the surface, metres; 0: automatic, the sea's depth",
    ),
    Spec("volume", bool, True, doc="Cycles: absorb along each ray's real path in a volume (EEVEE: at the surface)"),
    Spec("reflection", bool, True, doc="Reflect sky and scene (Eq. 2)"),
    Spec("refraction", bool, True, doc="Refract into the water (Eq. 3)"),
    Spec("specular", bool, True, doc="The sun's Cook-Torrance highlight (Eqs. 5-6)"),
    Spec("normal_map", bool, True, doc="Detail normal map on top of the geometry normal"),
    Spec(
        "normal_map_strength",
        float,
        1.0,
        0.0,
        10.0,
        doc="Strength of the detail normal map; 1: the slopes of the waves it holds",
    ),
    Spec("detail_tile", float, 20.0, 0.0, 1e4, lo_open=True, doc="Size of one tile of the detail map, metres"),
    Spec("detail_size", int, 512, 16, 8192, doc="Pixels per side of the detail normal map"),
    Spec("foam", bool, True, doc="Foam where the surface folds"),
    Spec(
        "far_waves",
        bool,
        True,
        doc="Horizon sea: draw the waves its far geometry is too coarse for as shading normals, "
        "down to 4 pixels a wave (Cycles: 1.3-1.4x a frame with 32 waves); off: they go to the roughness",
    ),
)
SHADING = spec_table(SHADING_SPECS)


def check_color(name, value, where=""):
    """Colours must be finite and non-negative (a negative colour renders NaN or black)."""
    value = SHADING[name].check(value, where)
    if any(c < 0 for c in value):
        raise ParameterError(f"{where}{name}: expected non-negative colour components, got {list(value)}")
    return value


def check_shading(values: dict, where=""):
    out = defaults(SHADING_SPECS)
    for k, v in values.items():
        check_known(k, SHADING, where, "shading setting")
        out[k] = check_color(k, v, where) if SHADING[k].kind is tuple else SHADING[k].check(v, where)
    return out
