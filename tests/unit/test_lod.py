"""The horizon sea's layout (node_groups.lod through core.lod), against hand-derived values and
the navigators' rules for the geometric horizon."""

import math

import numpy as np
import pytest

from seawater_addon.core import lod
from seawater_addon.node_library import node_groups

L = node_groups.lod


@pytest.mark.parametrize("h", [2.0, 30.0, 300.0, 1000.0])
def test_horizon_distance_follows_the_navigators_rule(h):
    # Geometric horizon (no refraction): d = 3.57 km sqrt(h / 1 m) (Bowditch, American Practical
    # Navigator, table 12, geometric column), and its dip 1.93' sqrt(h / 1 m).
    assert lod.horizon_distance(h) == pytest.approx(3570.0 * math.sqrt(h), rel=5e-3)
    assert math.degrees(lod.horizon_dip(h)) * 60.0 == pytest.approx(1.93 * math.sqrt(h), rel=5e-3)


def test_a_camera_nearer_the_water_than_the_minimum_counts_as_that_high():
    assert lod.horizon_distance(0.1) == lod.horizon_distance(L.MIN_HEIGHT)
    assert lod.horizon_distance(-2.0) == lod.horizon_distance(2.0)  # under water: its depth


def test_pixel_angle_of_a_50_mm_lens():
    fov = 2.0 * math.atan(18.0 / 50.0)  # 36 mm sensor
    assert lod.pixel_angle(fov, 1920, 1080) == pytest.approx(0.72 / 1920.0)
    assert lod.pixel_angle(fov, 1080, 1920) == pytest.approx(0.72 / 1920.0)  # the larger side
    assert lod.pixel_angle(fov, 1920, 1080, 50.0) == pytest.approx(0.72 / 960.0)
    with pytest.raises(ValueError, match="pixel_angle"):
        lod.pixel_angle(fov, 0, 0)


def test_layout_by_hand():
    # detail 80 px at 3.75e-4 rad/px: n = 2 / 0.03 = 66.7 -> 66 (even); 40 px would ask for 134,
    # capped at RING_MAX. From 2 m up the finest spacing is the shortest wave's quarter (0.25 m),
    # not 40 px (0.03 m).
    a = 3.75e-4
    assert lod.layout(2.0, 80.0, a, 1.0).n == 66
    layout = lod.layout(2.0, 40.0, a, 1.0)
    assert layout.n == L.RING_MAX
    assert layout.s0 == pytest.approx(0.25)
    # From 300 m up: 40 px x 3.75e-4 x 300 m = 4.5 m.
    assert lod.layout(300.0, 40.0, a, 1.0).s0 == pytest.approx(4.5)
    # The levels reach 1.1 horizon distances, and one level fewer would not.
    for h in (2.0, 300.0, 1000.0):
        lay = lod.layout(h, 40.0, a, 1.0)
        need = 1.1 * lod.horizon_distance(h)
        assert lay.reach >= need
        assert (lay.n - 1) * lay.spacing(lay.levels - 2) < need


def test_ring_cells_are_even_and_bounded():
    for detail in (2.0, 10.0, 40.0, 77.0, 512.0):
        n = int(L.ring_cells(np.float64(detail), np.float64(3.75e-4)))
        assert n % 2 == 0 and L.RING_MIN <= n <= L.RING_MAX


def test_morph_runs_over_the_outer_quarter_and_ends_on_the_outer_edge():
    n, s = 64.0, 2.0
    assert L.morph(np.float64(0.75 * (n - 1) * s), s, n) == 0.0
    assert L.morph(np.float64((n - 1) * s), s, n) == 1.0
    # A level's hole edge is at most (n/2 + 1/2) s from the camera: unmorphed there.
    assert L.morph(np.float64((n / 2 + 0.5) * s), s, n) == 0.0
    d = np.linspace(0.0, 2 * n * s, 1001)
    assert np.all(np.diff(L.morph(d, s, n)) >= 0)


def test_local_spacing_meets_the_levels():
    n, s0 = 64.0, 0.5
    for level in range(1, 6):
        s = s0 * 2**level
        assert L.local_spacing(np.float64(n / 2 * s), s0, n) == pytest.approx(s)  # inner edge
        assert L.local_spacing(np.float64(n * s), s0, n) == pytest.approx(2 * s)  # outer edge, morphed


def test_wave_fade_and_the_slope_it_hands_on():
    band = L.fade_band(np.float64(1.0))  # a spacing of 1 m
    assert L.wave_fade(np.float64(4.0), band) == 1.0
    assert L.wave_fade(np.float64(5.0), band) == 1.0
    assert L.wave_fade(np.float64(2.0), band) == 0.0
    assert L.wave_fade(np.float64(1.0), band) == 0.0
    assert L.wave_fade(np.float64(3.0), band) == pytest.approx(0.5)
    assert L.wave_fade(np.float64(2.5), band) == pytest.approx(0.15625)  # 3 (1/4)^2 - 2 (1/4)^3
    assert L.wave_fade(np.float64(6.0), L.fade_band(np.float64(2.0))) == pytest.approx(0.5)
    # A wave A cos(k x) has mean-square slope A^2 k^2 / 2; faded to w it keeps w^2 of it.
    amp, k = 0.3, 2.0 * math.pi / 10.0
    for w in (0.0, 0.5, 1.0):
        assert L.kept_slope(0.01, amp, k, 0.0, w) == pytest.approx(0.01 + w * w * amp**2 * k**2 / 2)
    assert L.slope_variance(amp, 0.0, k) == pytest.approx(amp**2 * k**2 / 2)


def test_curvature_drop_by_hand():
    # 10 km from the camera the sea lies 10^8 / (2 x 6.371e6) = 7.85 m below the tangent plane.
    assert L.curvature_drop(1e8) == pytest.approx(7.848, rel=1e-3)


def test_clip_end_needed_is_round_and_past_the_horizon():
    for h in (1.5, 2.0, 30.0, 300.0, 1000.0):
        need = lod.clip_end_needed(h)
        assert need >= lod.horizon_distance(h)
        assert need <= 2.1 * lod.horizon_distance(h)
    assert lod.clip_end_needed(2.0) == 6000.0  # 5.05 km x 1.05 = 5.3 km -> 6 km


@pytest.mark.parametrize("ox", [-1.0, 0.0, 1.0])
@pytest.mark.parametrize("oy", [-1.0, 0.0, 1.0])
def test_a_level_s_strips_tile_its_ring_once(ox, oy):
    """The four strips' cells are the level's square (half-width n) less the previous level's
    (half-width n/2 of this level's cells, about the hole offset), each cell once."""
    n = 8
    cells = []
    for x0, y0, nx, ny in L.strips(float(n), 0.0, ox, oy):
        cells += [(x0 + i, y0 + j) for i in range(int(nx) - 1) for j in range(int(ny) - 1)]
    ring = {
        (x, y)
        for x in range(-n, n)
        for y in range(-n, n)
        if not (ox - n / 2 <= x < ox + n / 2 and oy - n / 2 <= y < oy + n / 2)
    }
    assert len(cells) == len(set(cells))
    assert set(cells) == ring
    first, *rest = L.strips(float(n), 1.0, ox, oy)
    assert first == (-n, -n, 2 * n + 1, 2 * n + 1)  # level 0 is one full grid
    assert all(nx == 0 for _, _, nx, _ in rest)


def _level_vertices(cam, s0, n, level, last):
    """A level's vertices as the sea builds them (strips about the hole, on the world lattice,
    morphed unless it is the last level), in metres."""
    s = s0 * 2.0**level
    first = 1.0 if level == 0 else 0.0
    ox, oy = (float(L.hole_offset(np.float64(c), s)) for c in cam)
    g = np.concatenate(
        [
            np.stack(np.meshgrid(x0 + np.arange(nx), y0 + np.arange(ny)), -1).reshape(-1, 2)
            for x0, y0, nx, ny in L.strips(float(n), first, ox, oy)
            if nx > 0 and ny > 0
        ]
    )
    idx = np.array([L.center_index(np.float64(c), s) for c in cam]) + g
    to_cam = L.chebyshev(idx[:, 0] * s - cam[0], idx[:, 1] * s - cam[1])
    m = 0.0 if last else L.morph(to_cam, s, float(n))
    return (idx - L.odd(idx) * np.asarray(m)[..., None]) * s


def test_a_level_s_spacing_bounds_hold_at_its_every_vertex():
    """level_spacings bounds the local spacing over every vertex of a level, for cameras anywhere
    (the bounds decide which waves a level skips or sums whole, so a loose low bound would fade
    a skipped wave in), and each bound is met to within a cell somewhere."""
    rng = np.random.default_rng(7)
    n, s0 = 16, 0.5
    for _ in range(40):
        cam = rng.uniform(-1e4, 1e4, 2)
        for level in range(5):
            v = _level_vertices(cam, s0, n, level, last=level == 4)
            local = L.local_spacing(L.chebyshev(v[:, 0] - cam[0], v[:, 1] - cam[1]), s0, float(n))
            least, greatest = L.level_spacings(s0, s0 * 2.0**level, float(n))
            assert least <= local.min() + 1e-9 and local.max() <= greatest + 1e-9
            s = s0 * 2.0**level
            assert local.min() - least <= 2.0 * s / n + 1e-9 and greatest - local.max() <= 4.0 * s / n + 1e-9


def test_a_wave_a_level_skips_or_sums_whole_is_exactly_faded_out_or_in():
    spacings = np.linspace(0.3, 3.0, 2001)
    for wavelength in (0.5, 1.0, 2.0, 4.0, 7.9, 8.0, 12.0):
        w = L.wave_fade(np.float64(wavelength), L.fade_band(spacings))
        for least, greatest in ((0.3, 3.0), (1.0, 2.0), (0.5, 1.0)):
            inside = (spacings >= least) & (spacings <= greatest)
            if L.carried(np.float64(wavelength), least) == 0.0:
                assert np.all(w[inside] == 0.0)
            if L.whole(np.float64(wavelength), greatest) == 1.0:
                assert np.all(w[inside] == 1.0)
    assert L.whole(np.float64(8.0), 2.0) == 1.0 and L.whole(np.float64(7.99), 2.0) == 0.0  # 4 spacings
    assert L.carried(np.float64(4.01), 2.0) == 1.0 and L.carried(np.float64(4.0), 2.0) == 0.0  # 2 spacings


def _strip_points(strips):
    return {
        (x0 + i, y0 + j) for x0, y0, nx, ny in strips for i in range(int(nx)) for j in range(int(ny)) if nx > 0 < ny
    }


def _clip(strip, fx, fy, limit, on=1.0):
    """lod.clip_strip with one half-plane, as (x0, y0, columns, rows)."""
    lo, count = L.clip_strip(strip, [L.half_plane(fx, fy, np.float64(limit), on)])
    return (lo[0], lo[1], count[0], count[1])


def test_a_level_looking_along_y_keeps_its_front_half():
    """Hand-derived: a level camera at a level's centre looking along +y, no margin, keeps the
    rows j >= 0 of the left and right strips, the whole top strip and none of the bottom one."""
    n = 8.0
    strips = L.strips(n, 0.0, 0.0, 0.0)
    clipped = [_clip(st, 0.0, 1.0, 0.0) for st in strips]
    bottom, top, left, right = clipped
    assert bottom[3] == 0 or bottom[2] == 0
    assert top == strips[1]
    assert left == (-8.0, 0.0, 5.0, 5.0) and right == (4.0, 0.0, 5.0, 5.0)
    assert [_clip(st, 0.0, 1.0, 0.0, 0.0) for st in strips] == list(strips)  # cull off


def test_a_clipped_level_keeps_every_point_in_front_of_the_image_plane():
    """For random view directions (any pitch and roll: a camera looking down keeps everything) the
    clipped strips hold exactly the strips' points of each row and column that reaches the
    half-plane, so every point in front of it stays; a level camera drops 35-55% of a level."""
    rng = np.random.default_rng(11)
    n = 16.0
    dropped = []
    for _ in range(300):
        f = rng.normal(size=3)
        f /= np.linalg.norm(f)
        if rng.uniform() < 0.3:
            f[2] = 0.0  # a level camera, and some along an axis
            f /= np.linalg.norm(f)
            if rng.uniform() < 0.3:
                f = np.round(f)
                f /= np.linalg.norm(f)
        ox, oy = rng.integers(-1, 2, 2).astype(float)
        limit = float(rng.uniform(-20.0, 20.0))
        strips = L.strips(n, 0.0, ox, oy)
        kept = _strip_points([_clip(st, f[0], f[1], limit) for st in strips])
        whole = _strip_points(strips)
        front = {(i, j) for i, j in whole if f[0] * i + f[1] * j >= limit}
        assert front <= kept <= whole
        for x0, y0, nx, ny in (_clip(st, f[0], f[1], limit) for st in strips):
            if nx > 0 and ny > 0:  # tight: each kept row and column reaches the half-plane
                box = [(x0 + i, y0 + j) for i in range(int(nx)) for j in range(int(ny))]
                assert {i for i, _ in box if (i, _) in front} == {x0 + i for i in range(int(nx))}
                assert {j for _, j in box if (_, j) in front} == {y0 + j for j in range(int(ny))}
    whole = _strip_points(L.strips(n, 0.0, 0.0, 0.0))
    for yaw in np.linspace(0.0, 2.0 * math.pi, 37):  # a level camera at the level's centre, any yaw
        fx, fy = math.cos(yaw), math.sin(yaw)
        kept = _strip_points([_clip(st, fx, fy, 0.0) for st in L.strips(n, 0.0, 0.0, 0.0)])
        dropped.append(1.0 - len(kept) / len(whole))
    assert 0.35 < min(dropped) and max(dropped) < 0.55


def test_the_margin_behind_the_camera_by_hand():
    # A level camera: two cells' diagonal and the waves' reach; looking down, plus the earth's
    # curve at the level's far corner, (n + 1)^2 s^2 / R: 97^2 x 100^2 / 6371 km = 14.8 m.
    s, n = 100.0, 96.0
    assert L.behind_margin(s, n, 3.0, 0.0) == pytest.approx(2 * math.sqrt(2) * s + 3.0)
    assert L.behind_margin(s, n, 3.0, -1.0) == pytest.approx(2 * math.sqrt(2) * s + 3.0 + 97.0**2 * 1e4 / 6.371e6)
    # The limit in lattice steps: a camera 10 m up looking straight down at a level centred under
    # it keeps every point with 0 i + 0 j >= (-1 x 10 - margin) / s, all of them.
    assert L.behind_limit((0.0, 0.0, -1.0), (0.0, 0.0, 10.0), s, 5.0) == pytest.approx(-0.15)


def test_the_side_planes_pass_through_the_frame_s_edges():
    """Hand-derived: each side normal is square to the two corner rays of its edge and points in
    (positive on the other two corners); a shifted frame (left 0.1, right 0.5) too."""
    for lo, hi in (((-0.36, -0.2025), (0.36, 0.2025)), ((0.1, -0.3), (0.5, 0.05))):
        (l, b), (r, t) = lo, hi
        corners = {"lb": (l, b, -1.0), "rb": (r, b, -1.0), "lt": (l, t, -1.0), "rt": (r, t, -1.0)}
        edges = (("lb", "lt"), ("rb", "rt"), ("lb", "rb"), ("lt", "rt"))  # left, right, bottom, top
        for normal, edge in zip(L.side_normals(l, b, r, t), edges, strict=True):
            for name, ray in corners.items():
                d = float(np.dot(normal, ray))
                assert d == pytest.approx(0.0, abs=1e-12) if name in edge else d > 0.0


def _rotation(pitch, roll, yaw):
    """A camera's rotation (Blender's XYZ Euler: about x, then y, then z), camera to world."""
    cx, sx, cy, sy, cz, sz = (f(a) for a in (pitch, roll, yaw) for f in (math.cos, math.sin))
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rz @ ry @ rx


def test_a_level_cut_to_the_view_keeps_every_point_the_camera_sees():
    """Random cameras (height, pitch, roll, yaw, lens, shift) over a level: the strips cut by the
    image plane and the four side planes (with the sea's margins) keep every lattice point whose
    ray falls inside the frame, found by projecting each point into the camera. A 50 mm lens
    at 16:9 looking at the horizon keeps under a third of a far level."""
    rng = np.random.default_rng(5)
    n, s = 16.0, 10.0
    kept_share = []
    for trial in range(200):
        level_view = trial < 40
        pitch = math.radians(90.0 if level_view else rng.uniform(0.0, 180.0))
        rot = _rotation(pitch, 0.0 if level_view else rng.uniform(-1.0, 1.0), rng.uniform(0.0, 2.0 * math.pi))
        cam = np.array([*rng.uniform(-50.0, 50.0, 2), rng.uniform(2.0, 300.0)])
        half = 0.36 if level_view else rng.uniform(0.05, 1.2)  # 200 mm to 10 mm on 36 mm
        shift = np.zeros(2) if level_view else rng.uniform(-0.3, 0.3, 2)
        lo, hi = (-half + shift[0], -half * 0.5625 + shift[1]), (half + shift[0], half * 0.5625 + shift[1])
        forward = rot @ np.array([0.0, 0.0, -1.0])
        normals = [forward] + [rot @ np.array(v) / np.linalg.norm(v) for v in L.side_normals(*lo, *hi)]
        planes = [
            L.half_plane(f[0], f[1], L.behind_limit(f, cam, s, L.behind_margin(s, n, 0.0, f[2])), 1.0) for f in normals
        ]
        ox, oy = (float(L.hole_offset(np.float64(c), s)) for c in cam[:2])
        strips = L.strips(n, 0.0, ox, oy)
        kept = set()
        for strip in strips:
            first, count = L.clip_strip(strip, planes)
            kept |= _strip_points([(first[0], first[1], count[0], count[1])])
        whole = np.array(sorted(_strip_points(strips)), float)
        centre = np.array([L.center_index(np.float64(c), s) * s for c in cam[:2]])
        world = np.column_stack([centre + whole * s, np.zeros(len(whole))])
        q = (world - cam) @ rot  # camera space: rot's transpose applied to each point
        depth = -q[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            u, v = q[:, 0] / depth, q[:, 1] / depth
        seen = (depth > 0) & (u >= lo[0]) & (u <= hi[0]) & (v >= lo[1]) & (v <= hi[1])
        assert {tuple(p) for p in whole[seen]} <= kept
        if level_view:
            kept_share.append(len(kept) / len(whole))
    assert max(kept_share) < 0.34
