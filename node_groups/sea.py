# SPDX-License-Identifier: GPL-3.0-or-later
"""The Geometry Nodes sea: a grid displaced by the wave table of its object (Eq. 1).

The object's own mesh is the wave table: one vertex per wave, with float attributes
``amplitude``, ``kx``, ``ky``, ``omega`` and ``phase``. The group builds the grid, sums
:func:`node_groups.waves.wave_factors` over the table in a repeat zone and displaces the
grid by (Dx, Dy, H), animated by the Scene Time node, so the saved file plays and renders
with Blender alone. Needs bpy (only when called).
"""

from __future__ import annotations

import numpy as np

from . import expr, far_waves, lod, waves
from .expr import greater
from .groups import ensure_tree

NAME = "SeaWater Sea"
VERSION = 15  # 2: foam remembers breaking crests (Foam Fade, Foam History)
# 3: a pure-height branch for choppiness 0; a Bake node before the output (seawater.bake_sea)
# 4: Extent (a horizon sea around the camera, node_groups.lod); older seas stay patches
# 5: the horizon levels' seams are no longer welded (analytic normals make them invisible)
# 6: Map Shortest / Map Longest: the detail map's band, whose share below a pixel is "detail lost"
#    on every sea (a patch too), for the shader to hand to the roughness
# 7: each horizon level is made as four strips around its hole, not a full square less the hole
# 8: the wave fade is one Map Range node, the lost slope the whole less what is kept, and a wave
#    faded out of the whole horizon sea is skipped
# 9: Hull: the surface inside a closed mesh is removed (a dry hull)
# 10: each horizon level is displaced on its own, summing only the waves it carries, and the
#     waves it carries whole without their fade
# 11: Cull Behind: levels past the first keep only the bounding boxes of their strips in front of
#     the camera's image plane
# 12: the far waves' pixel inputs for the shader (node_groups.far_waves): the pixel's stretch
#     and footprint and the inverse local spacing
# 13: Cull Sides: levels past the first keep only the bounding boxes of their strips inside the
#     side planes of the camera's view (View Min, View Max) too
# 14: Bottom Depth, Bottom Material: a black quad (an instance, not part of the sea's mesh)
#     closes the water at its depth, so no refracted ray sees the world through it in Cycles
# 15: In Water: where each vertex's view ray goes on under the surface to an object of that
#     collection, its distance (ATTR_OBJECT_PATH), for EEVEE's Beer-Lambert to what it refracts
WAVE_COLUMNS = ("amplitude", "kx", "ky", "omega", "phase")
ACCUMULATED = ("H", "Dx", "Dy", "Gx", "Gy", "Jxx", "Jyy", "Jxy")
TERMS = ("H", "Dx", "Dy", "Gx", "Gy", "Jxx", "Jyy", "Jxy")  # the order of waves.wave_factors

# Attributes the shader reads.
ATTR_HEIGHT = "seawater_height"
ATTR_FOAM = "seawater_foam"
ATTR_JACOBIAN = "seawater_jacobian"
ATTR_LOST_SLOPE = "seawater_slope_lost"  # mean-square slope the horizon sea's fade left to the shader
ATTR_DETAIL_LOST = "seawater_detail_lost"  # share of the detail map's slopes narrower than a pixel
# For the far waves (node_groups.far_waves): (stretch x, stretch y, 1 / footprint^2) of a pixel
# and 1 / the local vertex spacing, as a colour's RGB and alpha.
ATTR_FAR = "seawater_far"
# (distance, 1) along the view ray under the surface to an object of the In Water collection;
# (0, 0): none met.
ATTR_OBJECT_PATH = "seawater_object_path"
UV_MAP = "UVMap"
EXTENTS = ("PATCH", "HORIZON")  # the Extent input's values, in order

INPUTS = (
    ("Wave Table", "GEOMETRY", None),
    ("Size", "FLOAT", 200.0),
    ("Resolution", "INT", 256),
    ("Choppiness", "FLOAT", 0.0),
    ("Time Scale", "FLOAT", 1.0),
    ("Time Offset", "FLOAT", 0.0),
    ("Loop Period", "FLOAT", 0.0),
    ("Foam Threshold", "FLOAT", 0.6),
    ("Foam Softness", "FLOAT", 0.3),
    ("Foam Fade", "FLOAT", 0.0),
    ("Foam History", "INT", 6),
    ("Extent", "INT", 0, 0, 1),  # EXTENTS; 0 (a patch) for seas made before there was a choice
    ("Camera", "OBJECT", None),
    ("Use Scene Camera", "BOOL", True),
    ("Detail", "FLOAT", 40.0),
    ("Pixel Angle", "FLOAT", 3.75e-4),
    ("Min Wavelength", "FLOAT", 1.0),
    ("Material", "MATERIAL", None),
    ("Map Shortest", "FLOAT", 0.078125),  # the detail map's Nyquist wavelength, 2 tile / pixels
    ("Map Longest", "FLOAT", 1.0),  # its longest wave: the shortest the geometry holds
    ("Hull", "OBJECT", None),  # a closed mesh inside which the surface is removed (a dry hull)
    ("Cull Behind", "BOOL", True),  # seas made before it are set to False on load (migrate)
    ("Cull Sides", "BOOL", True),  # with Cull Behind; seas made before it are set to False on load
    # The camera's frame as tangents (x / -z, y / -z) of its corners, kept by camera_follow; here
    # a 50 mm lens on a 36 mm sensor at 16:9.
    ("View Min", "VECTOR", (-0.36, -0.2025, 0.0)),
    ("View Max", "VECTOR", (0.36, 0.2025, 0.0)),
    ("Bottom Depth", "FLOAT", 200.0),  # the sea's depth: where the black bottom closes the water
    ("Bottom Material", "MATERIAL", None),  # sea_object sets it (shading.bottom_material)
    ("In Water", "COLLECTION", None),  # objects standing in the water, which EEVEE sees through it
)
OUTPUTS = (("Geometry", "GEOMETRY"),)


def ensure():
    """The sea node group, built on first use or rebuilt in place when older."""
    return ensure_tree(NAME, "GeometryNodeTree", VERSION, INPUTS, OUTPUTS, _build)


def _build(tree):
    b = expr.Builder(tree)
    S = expr.Sock
    gin = b.node("NodeGroupInput", depth=0)

    def inp(name):
        return S(b, gin.outputs[name])

    horizon = greater(inp("Extent"), 0.5)
    cam = _camera(b, gin, inp("Choppiness"))
    clock = b.node("GeometryNodeInputSceneTime", depth=1)
    seconds = S(b, clock.outputs["Seconds"])
    t = waves.wrap_time(seconds * inp("Time Scale") + inp("Time Offset"), inp("Loop Period"))

    # A repeat zone over the pieces of the sea: a patch is one piece, a horizon sea one per level
    # (node_groups.lod). Each piece is displaced on its own, so a level sums only the waves it
    # carries and knows which it carries whole (single values per level), and one realise joins
    # them all (joining meshes piece after piece cost ~4x the vertices).
    zin = b.node("GeometryNodeRepeatInput", depth=10)
    zout = b.node("GeometryNodeRepeatOutput", depth=170)
    zin.pair_with_output(zout)
    zout.repeat_items.clear()
    zout.repeat_items.new("GEOMETRY", "Pieces")
    b.link((1.0 + horizon * (cam["levels"] - 1.0)).socket, zin.inputs["Iterations"])
    level = S(b, zin.outputs["Iteration"])
    grid = b.node("GeometryNodeMeshGrid", depth=11)
    for axis in ("X", "Y"):
        b.link(gin.outputs["Size"], grid.inputs[f"Size {axis}"])
        b.link(gin.outputs["Resolution"], grid.inputs[f"Vertices {axis}"])
    spacing = lod.level_spacing(cam["s0"], level)
    flat = _pick(b, "GEOMETRY", horizon, grid.outputs["Mesh"], _level_mesh(b, cam, level, spacing), depth=60)
    piece = _displaced(b, gin, inp, cam, horizon, t, flat, spacing)
    instance = b.node("GeometryNodeGeometryToInstance", depth=160)
    b.link(piece, instance.inputs["Geometry"])
    join = b.node("GeometryNodeJoinGeometry", depth=165)
    b.link(instance.outputs["Instances"], join.inputs["Geometry"])
    b.link(zin.outputs["Pieces"], join.inputs["Geometry"])
    b.link(join.outputs["Geometry"], zout.inputs["Pieces"])
    real = b.node("GeometryNodeRealizeInstances", depth=171)
    b.link(zout.outputs["Pieces"], real.inputs["Geometry"])

    smooth = b.node("GeometryNodeSetShadeSmooth", depth=181)
    b.link(_in_water(b, gin, cam, _dry_hull(b, gin, real.outputs["Geometry"])), smooth.inputs["Geometry"])
    material = b.node("GeometryNodeSetMaterial", depth=182)
    b.link(smooth.outputs["Geometry"], material.inputs["Geometry"])
    b.link(gin.outputs["Material"], material.inputs["Material"])
    closed = b.node("GeometryNodeJoinGeometry", depth=183)
    b.link(_bottom(b, gin, cam, horizon), closed.inputs["Geometry"])
    b.link(material.outputs["Geometry"], closed.inputs["Geometry"])
    # A bake stores the finished sea per frame (seawater.bake_sea); unbaked it passes through.
    bake = b.node("GeometryNodeBake", depth=183)
    bake.bake_items.new("GEOMETRY", "Geometry")
    b.link(closed.outputs["Geometry"], bake.inputs["Geometry"])
    gout = b.node("NodeGroupOutput", depth=184)
    b.link(bake.outputs["Geometry"], gout.inputs["Geometry"])
    return tree


def _bottom(b, gin, cam, horizon):
    """A black quad closing the water at Bottom Depth under the whole sea, as an instance (the
    sea's mesh stays the surface alone). The sea is an open surface, and Cycles lets a refracted
    ray that leaves its volume without meeting anything see the world unabsorbed: through 200 m
    of water a grey world showed as grey sea (docs/light-model.md). EEVEE's shader already
    absorbs to the sea's depth. Under a patch the quad is the patch's square; under a horizon
    sea it is centred on the camera (lod.bottom_half_width). It lies 1% deeper than the depth,
    so a floor object at the sea's depth is the one seen (no z-fighting)."""
    S = expr.Sock
    depth = S(b, gin.outputs["Bottom Depth"])
    half = expr.mix(S(b, gin.outputs["Size"]) * 0.5, lod.bottom_half_width(lod.camera_height(cam["z"]), depth), horizon)
    quad = b.node("GeometryNodeMeshGrid", depth=180)
    quad.inputs["Vertices X"].default_value = quad.inputs["Vertices Y"].default_value = 2
    for axis in ("X", "Y"):
        b.link((half * 2.0).socket, quad.inputs[f"Size {axis}"])
    move = b.node("GeometryNodeTransform", depth=181)
    b.link(quad.outputs["Mesh"], move.inputs["Geometry"])
    b.link(expr.combine(cam["x"] * horizon, cam["y"] * horizon, depth * -1.01).socket, move.inputs["Translation"])
    black = b.node("GeometryNodeSetMaterial", depth=182)
    b.link(move.outputs["Geometry"], black.inputs["Geometry"])
    b.link(gin.outputs["Bottom Material"], black.inputs["Material"])
    instance = b.node("GeometryNodeGeometryToInstance", depth=182)
    b.link(black.outputs["Geometry"], instance.inputs["Geometry"])
    return instance.outputs["Instances"]


def _displaced(b, gin, inp, cam, horizon, t, flat, spacing):
    """One piece of the sea (a patch, or a horizon level of this spacing) with its UVs and detail
    share, displaced by the waves. Returns the geometry socket."""
    S = expr.Sock
    pos = b.node("GeometryNodeInputPosition", depth=61)
    sep = b.node("ShaderNodeSeparateXYZ", depth=62)
    b.link(pos.outputs["Position"], sep.inputs["Vector"])
    x, y = S(b, sep.outputs["X"]), S(b, sep.outputs["Y"])
    dx, dy = x - cam["x"], y - cam["y"]

    # UV = rest position / size + 1/2, the grid's own UVs: read from the point positions it
    # costs a gather per corner, a third of evaluating the grid's "UV Map" field there. A horizon
    # sea's rest positions are world lattice points, so its UVs stay put when the camera moves.
    inv = 1.0 / inp("Size")
    scale = b.node("ShaderNodeCombineXYZ", depth=63)
    b.link(inv.socket, scale.inputs["X"])
    b.link(inv.socket, scale.inputs["Y"])
    uv_vec = b.node("ShaderNodeVectorMath", depth=64, operation="MULTIPLY_ADD")
    b.link(pos.outputs["Position"], expr.input_socket(uv_vec, "Vector"))
    b.link(scale.outputs["Vector"], expr.input_socket(uv_vec, "Vector_001"))
    expr.input_socket(uv_vec, "Vector_002").default_value = (0.5, 0.5, 0.0)
    uv = b.node("GeometryNodeStoreNamedAttribute", depth=65, data_type="FLOAT2", domain="CORNER")
    uv.inputs["Name"].default_value = UV_MAP
    b.link(flat, uv.inputs["Geometry"])
    b.link(uv_vec.outputs["Vector"], uv.inputs["Value"])
    # The share of the detail map's slopes in waves under 4 pixels wide (lod.map_lost), on any sea.
    footprint = expr.sqrt(dx * dx + dy * dy + cam["z"] * cam["z"]) * inp("Pixel Angle")
    lost_map = lod.map_lost(footprint, inp("Map Shortest"), inp("Map Longest")).socket
    detail = b.node("GeometryNodeStoreNamedAttribute", depth=67, data_type="FLOAT", domain="POINT")
    detail.inputs["Name"].default_value = ATTR_DETAIL_LOST
    b.link(uv.outputs["Geometry"], detail.inputs["Geometry"])
    b.link(lost_map, detail.inputs["Value"])
    rest = detail.outputs["Geometry"]

    count = b.node("GeometryNodeAttributeDomainSize", depth=61, component="MESH")
    b.link(gin.outputs["Wave Table"], count.inputs["Geometry"])
    waves_count = count.outputs["Point Count"]
    chop = inp("Choppiness")
    threshold, softness = inp("Foam Threshold"), inp("Foam Softness")
    # Where the horizon sea's geometry is coarse, short waves fade out (lod.wave_fade); a patch
    # carries every wave everywhere. The earth's curve drops the far sea below the horizon.
    local = lod.local_spacing(lod.chebyshev(dx, dy), cam["s0"], cam["n"])
    drop = lod.curvature_drop(dx * dx + dy * dy)
    # The fade band is a per-vertex field made here, outside the wave sums, so that it is
    # evaluated once and not once per wave.
    drop = _pick(b, "FLOAT", horizon, 0.0, drop, depth=70)
    least, greatest = lod.level_spacings(cam["s0"], spacing, cam["n"])
    lod_in = {"horizon": horizon, "band": lod.fade_band(local), "least": least, "greatest": greatest, "drop": drop}
    # What the shader needs to draw the waves the geometry fades out (node_groups.far_waves), in
    # one store: each store is a pass over every vertex.
    inverse = _pick(b, "FLOAT", horizon, far_waves.PATCH_INVERSE_SPACING, (1.0 / local).socket, depth=70)
    qx, qy, inverse_f2 = far_waves.pixel(dx, dy, footprint, lod.camera_height(cam["z"]))
    pixel = b.node("FunctionNodeCombineColor", depth=71)
    for name, value in (("Red", qx), ("Green", qy), ("Blue", inverse_f2)):
        b.link(value.socket, pixel.inputs[name])
    b.link(inverse, pixel.inputs["Alpha"])
    far = b.node("GeometryNodeStoreNamedAttribute", depth=72, data_type="FLOAT_COLOR", domain="POINT")
    far.inputs["Name"].default_value = ATTR_FAR
    b.link(rest, far.inputs["Geometry"])
    b.link(pixel.outputs["Color"], far.inputs["Value"])
    rest = far.outputs["Geometry"]

    # The choppy sea sums six terms per wave; the paper's pure height field (choppiness 0)
    # needs only H, and its Jacobian is 1 everywhere. A Switch on a single value evaluates
    # only the branch it picks, so the default sea pays for one term per wave, not six.
    acc = _wave_sum(b, gin, waves_count, x, y, t, chop, ACCUMULATED, lod_in, depth=74)
    J = waves.jacobian(acc["Jxx"], acc["Jyy"], acc["Jxy"])
    choppy = _displace(
        b,
        rest,
        (acc["Dx"], acc["Dy"], acc["H"]),
        J,
        _remembered_foam(b, gin, inp, waves_count, x, y, t, chop, J, lod_in),
        acc["Lost"],
        lod_in,
        waves.surface_normal(acc["Gx"], acc["Gy"], acc["Jxx"], acc["Jyy"], acc["Jxy"]),
        depth=110,
    )
    pure_sum = _wave_sum(b, gin, waves_count, x, y, t, chop, ("H", "Gx", "Gy"), lod_in, depth=130)
    one = S(b, b.node("ShaderNodeValue", depth=130).outputs["Value"])
    one.socket.node.outputs["Value"].default_value = 1.0
    foam = waves.foam_amount(one, threshold, softness)
    flat_normal = waves.surface_normal(pure_sum["Gx"], pure_sum["Gy"], 0.0, 0.0, 0.0)
    pure = _displace(b, rest, (None, None, pure_sum["H"]), one, foam, pure_sum["Lost"], lod_in, flat_normal, depth=140)
    return _pick(b, "GEOMETRY", greater(chop, 0.0), pure, choppy, depth=150)


def _dry_hull(b, gin, geometry):
    """The surface less its faces inside the Hull object (a closed mesh with outward normals):
    a point is inside when a ray straight up from it first meets the hull from within, on a face
    whose normal points up too. A face goes when all its corners are inside, so the water keeps
    to the hull's walls to within one cell (a hull proxy a cell inside the boat's walls hides it).
    No hull: a Switch on the hull's face count leaves the surface as it is, at no cost."""
    S = expr.Sock
    info = b.node("GeometryNodeObjectInfo", depth=144, transform_space="RELATIVE")
    b.link(gin.outputs["Hull"], info.inputs["Object"])
    faces = b.node("GeometryNodeAttributeDomainSize", depth=145, component="MESH")
    b.link(info.outputs["Geometry"], faces.inputs["Geometry"])
    ray = b.node("GeometryNodeRaycast", depth=145)
    b.link(info.outputs["Geometry"], ray.inputs["Target Geometry"])
    ray.inputs["Ray Direction"].default_value = (0.0, 0.0, 1.0)
    ray.inputs["Ray Length"].default_value = 1e5
    up = b.node("ShaderNodeSeparateXYZ", depth=146)
    b.link(ray.outputs["Hit Normal"], up.inputs["Vector"])
    inside = S(b, ray.outputs["Is Hit"]) * greater(S(b, up.outputs["Z"]), 0.0)
    # Tested at the vertices (a field read on faces would ray from their centres): a face's
    # selection from its corners is true only when all of them are.
    cap = b.node("GeometryNodeCaptureAttribute", depth=147, domain="POINT")
    cap.capture_items.new("BOOLEAN", "Inside")
    b.link(geometry, cap.inputs["Geometry"])
    b.link(greater(inside, 0.5).socket, cap.inputs["Inside"])
    cut = b.node("GeometryNodeDeleteGeometry", depth=148, domain="FACE", mode="ALL")
    b.link(cap.outputs["Geometry"], cut.inputs["Geometry"])
    b.link(cap.outputs["Inside"], cut.inputs["Selection"])
    has_hull = greater(S(b, faces.outputs["Face Count"]), 0.5)
    return _pick(b, "GEOMETRY", has_hull, geometry, cut.outputs["Geometry"], depth=149)


def _in_water(b, gin, cam, geometry):
    """The surface with ATTR_OBJECT_PATH: how far each vertex's view ray travels under the surface
    to an object of the In Water collection, (distance, 1), or (0, 0) where it meets none. EEVEE's
    refraction shows what is under its thin surface along the view ray unbent, but knows no
    distance to it, so its Beer-Lambert took the sea's whole depth and a post or a hull vanished
    under the waterline; Cycles traces the real path. The camera, the objects and the waves move
    it, with no Python. An empty collection (or none): a Switch leaves the surface as it is."""
    S = expr.Sock
    info = b.node("GeometryNodeCollectionInfo", depth=150, transform_space="RELATIVE")
    b.link(gin.outputs["In Water"], info.inputs["Collection"])
    target = b.node("GeometryNodeRealizeInstances", depth=151)
    b.link(info.outputs[0], target.inputs["Geometry"])
    faces = b.node("GeometryNodeAttributeDomainSize", depth=152, component="MESH")
    b.link(target.outputs["Geometry"], faces.inputs["Geometry"])
    pos = S(b, b.node("GeometryNodeInputPosition", depth=150).outputs["Position"], vector=True)
    view = expr.normalize(pos - expr.combine(cam["x"], cam["y"], cam["z"]))
    ray = b.node("GeometryNodeRaycast", depth=153)
    b.link(target.outputs["Geometry"], ray.inputs["Target Geometry"])
    b.link(view.socket, ray.inputs["Ray Direction"])
    ray.inputs["Ray Length"].default_value = 1e5
    # (hit x distance, hit, 0): the shader divides the two as interpolated over a triangle and
    # takes the object where over half its corners' rays met it, an edge through the triangle.
    hit = S(b, ray.outputs["Is Hit"])
    path = expr.combine(hit * S(b, ray.outputs["Hit Distance"]), hit, 0.0)
    store = b.node("GeometryNodeStoreNamedAttribute", depth=154, data_type="FLOAT_VECTOR", domain="POINT")
    store.inputs["Name"].default_value = ATTR_OBJECT_PATH
    b.link(geometry, store.inputs["Geometry"])
    b.link(path.socket, store.inputs["Value"])
    has_objects = greater(S(b, faces.outputs["Face Count"]), 0.5)
    return _pick(b, "GEOMETRY", has_objects, geometry, store.outputs["Geometry"], depth=155)


def _pick(b, kind, condition, if_false, if_true, depth):
    """A Switch on a single value: only the picked input is evaluated."""
    switch = b.node("GeometryNodeSwitch", depth=depth, input_type=kind)
    b.link(condition.socket, switch.inputs["Switch"])
    for name, value in (("False", if_false), ("True", if_true)):
        if isinstance(value, expr.Sock):
            b.link(value.socket, switch.inputs[name])
        elif isinstance(value, (int, float, tuple)):
            switch.inputs[name].default_value = value
        else:
            b.link(value, switch.inputs[name])
    return switch.outputs["Output"]


def _camera(b, gin, chop):
    """The followed camera in the sea's own space, its view direction, the level layout it sets
    (lod) and how far the waves can move a point (the sum of their amplitudes, choppy)."""
    S = expr.Sock
    active = b.node("GeometryNodeInputActiveCamera", depth=1)
    which = b.node("GeometryNodeSwitch", depth=2, input_type="OBJECT")
    b.link(gin.outputs["Use Scene Camera"], which.inputs["Switch"])
    b.link(gin.outputs["Camera"], which.inputs["False"])
    b.link(active.outputs["Active Camera"], which.inputs["True"])
    info = b.node("GeometryNodeObjectInfo", depth=3, transform_space="RELATIVE")
    b.link(which.outputs["Output"], info.inputs["Object"])
    loc = b.node("ShaderNodeSeparateXYZ", depth=4)
    b.link(info.outputs["Location"], loc.inputs["Vector"])
    cx, cy, cz = (S(b, loc.outputs[a]) for a in "XYZ")
    detail, angle = S(b, gin.outputs["Detail"]), S(b, gin.outputs["Pixel Angle"])
    height = lod.camera_height(cz)
    n = lod.ring_cells(detail, angle)
    s0 = lod.finest_spacing(height, detail, angle, S(b, gin.outputs["Min Wavelength"]))
    look = b.node("FunctionNodeTransformDirection", depth=4)
    b.link(info.outputs["Transform"], look.inputs["Transform"])
    look.inputs["Direction"].default_value = (0.0, 0.0, -1.0)  # a camera looks down its -Z
    unit = b.node("ShaderNodeVectorMath", depth=5, operation="NORMALIZE")
    b.link(look.outputs["Direction"], unit.inputs[0])
    fwd = b.node("ShaderNodeSeparateXYZ", depth=6)
    b.link(unit.outputs["Vector"], fwd.inputs["Vector"])
    frame = []
    for name in ("View Min", "View Max"):
        sep = b.node("ShaderNodeSeparateXYZ", depth=2)
        b.link(gin.outputs[name], sep.inputs["Vector"])
        frame += [S(b, sep.outputs["X"]), S(b, sep.outputs["Y"])]
    sides = []
    for normal in lod.side_normals(*frame):
        turn = b.node("FunctionNodeTransformDirection", depth=4)
        b.link(info.outputs["Transform"], turn.inputs["Transform"])
        b.link(expr.combine(*normal).socket, turn.inputs["Direction"])
        side = b.node("ShaderNodeSeparateXYZ", depth=6)
        b.link(expr.normalize(S(b, turn.outputs["Direction"], vector=True)).socket, side.inputs["Vector"])
        sides.append(tuple(S(b, side.outputs[a]) for a in "XYZ"))
    amp = b.node("GeometryNodeInputNamedAttribute", depth=4, data_type="FLOAT")
    amp.inputs["Name"].default_value = "amplitude"
    total = b.node("GeometryNodeAttributeStatistic", depth=5, data_type="FLOAT", domain="POINT")
    b.link(gin.outputs["Wave Table"], total.inputs["Geometry"])
    b.link(amp.outputs["Attribute"], total.inputs["Attribute"])
    return {
        "x": cx,
        "y": cy,
        "z": cz,
        "n": n,
        "s0": s0,
        "levels": lod.level_count(height, s0, n),
        "forward": tuple(S(b, fwd.outputs[a]) for a in "XYZ"),
        "reach": S(b, total.outputs["Sum"]) * (1.0 + chop),
        "cull": S(b, gin.outputs["Cull Behind"]),
        "sides": sides,
        "cull_sides": S(b, gin.outputs["Cull Sides"]),
    }


def _level_mesh(b, cam, level, s):
    """One flat level of the horizon sea (node_groups.lod), of spacing s: its strips (lod.strips)
    as grids of unit cells moved to their lattice offsets and joined, then placed on the world
    lattice and morphed towards the next level. Returns the geometry socket.

    The grids' vertices sit on whole lattice offsets (a grid of size n - 1 with n vertices has
    unit cells, its translation is whole), so every position is an exact lattice index times the
    spacing: levels and collapsed vertices that meet compute the very same float.

    With Cull Behind, a level past the first keeps only the box of each strip in front of the
    camera's image plane (lod.clip_strip): no view ray meets what it drops, and the first level
    stays whole for what glossy things near the camera reflect. With Cull Sides too, each box is
    then cut by the four side planes of the camera's view in turn (lod.side_normals): each cut
    keeps every point of the box before it inside its plane, so the last box keeps every point
    in view (conservative: not the tightest box of the frustum's footprint)."""
    S = expr.Sock
    n, levels = cam["n"], cam["levels"]
    first = greater(0.5, level)
    ox, oy = lod.hole_offset(cam["x"], s), lod.hole_offset(cam["y"], s)
    fx, fy, fz = cam["forward"]
    camera = (cam["x"], cam["y"], cam["z"])
    limit = lod.behind_limit(cam["forward"], camera, s, lod.behind_margin(s, n, cam["reach"], fz))
    cull = cam["cull"] * (1.0 - first)
    planes = [lod.half_plane(fx, fy, limit, cull)]
    for sx, sy, sz in cam["sides"]:
        side_limit = lod.behind_limit((sx, sy, sz), camera, s, lod.behind_margin(s, n, cam["reach"], sz))
        planes.append(lod.half_plane(sx, sy, side_limit, cull * cam["cull_sides"]))
    pieces = b.node("GeometryNodeJoinGeometry", depth=31)
    for strip in lod.strips(n, first, ox, oy):
        lo, count = lod.clip_strip(strip, planes)
        size = count - np.array((1.0, 1.0, 0.0))
        counts = b.node("ShaderNodeSeparateXYZ", depth=27)
        b.link(count.socket, counts.inputs["Vector"])
        grid = b.node("GeometryNodeMeshGrid", depth=28)
        sizes = b.node("ShaderNodeSeparateXYZ", depth=27)
        b.link(size.socket, sizes.inputs["Vector"])
        for axis in ("X", "Y"):
            b.link(counts.outputs[axis], grid.inputs[f"Vertices {axis}"])
            b.link(sizes.outputs[axis], grid.inputs[f"Size {axis}"])
        move = b.node("GeometryNodeTransform", depth=30)
        b.link(grid.outputs["Mesh"], move.inputs["Geometry"])
        b.link(expr.vmuladd(size, np.full(3, 0.5), lo).socket, move.inputs["Translation"])
        b.link(move.outputs["Geometry"], pieces.inputs["Geometry"])

    pos = b.node("GeometryNodeInputPosition", depth=35)
    sep = b.node("ShaderNodeSeparateXYZ", depth=36)
    b.link(pos.outputs["Position"], sep.inputs["Vector"])
    ix = lod.center_index(cam["x"], s) + S(b, sep.outputs["X"])
    iy = lod.center_index(cam["y"], s) + S(b, sep.outputs["Y"])
    to_cam = lod.chebyshev(ix * s - cam["x"], iy * s - cam["y"])
    m = lod.morph(to_cam, s, n) * greater(levels - 1.0, level)  # the last level has none to morph into
    moved = b.node("ShaderNodeCombineXYZ", depth=40)
    b.link(((ix - lod.odd(ix) * m) * s).socket, moved.inputs["X"])
    b.link(((iy - lod.odd(iy) * m) * s).socket, moved.inputs["Y"])
    setpos = b.node("GeometryNodeSetPosition", depth=43)
    b.link(pieces.outputs["Geometry"], setpos.inputs["Geometry"])
    b.link(moved.outputs["Vector"], setpos.inputs["Position"])
    # Not welded: a morphed outer edge lies exactly on the next level's hole edge (the same floats),
    # strips of a level share their edge rows the same way, and every vertex gets the surface's
    # own normal (_displace), so the seams are watertight and invisible; a weld of the seams cost
    # ~36 ms a frame at 250k vertices (measured).
    return setpos.outputs["Geometry"]


def _displace(b, geometry, offset, J, foam, lost, lod_in, normal, depth):
    """Capture (Dx, Dy, H), the Jacobian, the foam and the slope the fade lost once at the rest
    positions (one evaluation of the wave sum, shared cos/sin terms), store what the shader reads
    and move the grid, lowered by the earth's curve. A None offset component is 0.

    A horizon sea gets the surface's own normal (waves.surface_normal) as its custom normal:
    where a level morphs into the next, collapsing vertices leave sliver triangles whose
    angle-weighted mesh normals would be noise, and the analytic normal is the same on both sides
    of a seam. Returns the geometry socket."""
    S = expr.Sock
    drop = lod_in["drop"]
    vec = b.node("ShaderNodeCombineXYZ", depth=depth - 1)
    dx, dy, h = offset
    for axis, term in (("X", dx), ("Y", dy)):
        if term is not None:
            b.link(term.socket, vec.inputs[axis])
    cap = b.node("GeometryNodeCaptureAttribute", depth=depth, domain="POINT")
    for kind, name in (("VECTOR", "Offset"), ("FLOAT", "Height"), ("FLOAT", "Jacobian"), ("FLOAT", "Foam")):
        cap.capture_items.new(kind, name)
    cap.capture_items.new("FLOAT", "Lost")
    cap.capture_items.new("VECTOR", "Normal")
    nvec = b.node("ShaderNodeCombineXYZ", depth=depth - 1)
    for axis, term in zip("XYZ", normal, strict=True):
        if isinstance(term, expr.Sock):
            b.link(term.socket, nvec.inputs[axis])
        else:
            nvec.inputs[axis].default_value = float(term)
    # A patch keeps Blender's own normals: its normal is not captured, so not computed.
    b.link(
        _pick(b, "VECTOR", lod_in["horizon"], (0.0, 0.0, 1.0), S(b, nvec.outputs["Vector"]), depth=depth - 1),
        cap.inputs["Normal"],
    )
    b.link((h - expr.Sock(b, drop)).socket, vec.inputs["Z"])
    b.link(geometry, cap.inputs["Geometry"])
    b.link(vec.outputs["Vector"], cap.inputs["Offset"])
    b.link(h.socket, cap.inputs["Height"])
    b.link(J.socket, cap.inputs["Jacobian"])
    b.link(foam.socket, cap.inputs["Foam"])
    b.link(lost.socket, cap.inputs["Lost"])
    geo = cap.outputs["Geometry"]
    values = (
        (ATTR_HEIGHT, cap.outputs["Height"]),
        (ATTR_JACOBIAN, cap.outputs["Jacobian"]),
        (ATTR_FOAM, cap.outputs["Foam"]),
        (ATTR_LOST_SLOPE, cap.outputs["Lost"]),
    )
    for i, (name, value) in enumerate(values):
        store = b.node("GeometryNodeStoreNamedAttribute", depth=depth + 2 + i, data_type="FLOAT", domain="POINT")
        store.inputs["Name"].default_value = name
        b.link(geo, store.inputs["Geometry"])
        b.link(value, store.inputs["Value"])
        geo = store.outputs["Geometry"]
    setpos = b.node("GeometryNodeSetPosition", depth=depth + 7)
    b.link(geo, setpos.inputs["Geometry"])
    b.link(cap.outputs["Offset"], setpos.inputs["Offset"])
    custom = b.node("GeometryNodeSetMeshNormal", depth=depth + 8, mode="FREE", domain="POINT")
    b.link(setpos.outputs["Geometry"], custom.inputs["Mesh"])
    b.link(cap.outputs["Normal"], custom.inputs["Custom Normal"])
    return _pick(b, "GEOMETRY", lod_in["horizon"], setpos.outputs["Geometry"], custom.outputs["Mesh"], depth=depth + 9)


def _wave_sum(b, gin, count, x, y, t, chop, names, lod_in, depth):
    """Sums of the named wave terms (of waves.wave_factors) over the wave table, and the slope the
    horizon sea's fade left out ("Lost"): a repeat zone. On a horizon level a wave is summed in
    one of three ways, picked by single values: skipped where the level fades it out everywhere,
    without its fade where the level carries it whole everywhere (lod.whole: the fade is exactly
    1 there), else faded per vertex. A patch carries every wave whole."""
    S = expr.Sock
    zin = b.node("GeometryNodeRepeatInput", depth=depth)
    zout = b.node("GeometryNodeRepeatOutput", depth=depth + 12)
    zin.pair_with_output(zout)
    zout.repeat_items.clear()
    # The mean-square slope the geometry keeps, of the faded waves (a field) and of the whole ones
    # (a single value), and of all the waves.
    items = (*names, "Kept", "Carried", "Whole")
    for name in items:
        zout.repeat_items.new("FLOAT", name)
    b.link(count, zin.inputs["Iterations"])
    for name in items:
        zin.inputs[name].default_value = 0.0
    column = {}
    for name in WAVE_COLUMNS:
        attr = b.node("GeometryNodeInputNamedAttribute", depth=depth + 1, data_type="FLOAT")
        attr.inputs["Name"].default_value = name
        sample = b.node("GeometryNodeSampleIndex", depth=depth + 2, data_type="FLOAT", domain="POINT")
        b.link(gin.outputs["Wave Table"], sample.inputs["Geometry"])
        b.link(attr.outputs["Attribute"], sample.inputs["Value"])
        b.link(zin.outputs["Iteration"], sample.inputs["Index"])
        column[name] = S(b, sample.outputs["Value"])
    amp, kx, ky, omega, phase = (column[c] for c in WAVE_COLUMNS)
    wavelength = waves.wavelength(kx, ky)
    horizon = lod_in["horizon"]
    whole = 1.0 - horizon * (1.0 - lod.whole(wavelength, lod_in["greatest"]))
    skip = horizon * (1.0 - lod.carried(wavelength, lod_in["least"]))
    w = lod.wave_fade(wavelength, lod_in["band"])
    faded = dict(zip(TERMS, waves.wave_factors(x, y, t, amp, kx, ky, omega, phase, chop, w), strict=True))
    plain = dict(zip(TERMS, waves.wave_factors(x, y, t, amp, kx, ky, omega, phase, chop), strict=True))
    prev = {name: S(b, zin.outputs[name]) for name in items}

    def pick(condition, if_false, if_true):
        return S(b, _pick(b, "FLOAT", condition, if_false, if_true, depth=depth + 8))

    for name in names:
        summed = pick(whole, waves.accumulate(prev[name], faded[name]), waves.accumulate(prev[name], plain[name]))
        b.link(_pick(b, "FLOAT", skip, summed, prev[name], depth=depth + 9), zout.inputs[name])
    kept = pick(whole, lod.kept_slope(prev["Kept"], amp, kx, ky, w), prev["Kept"])
    b.link(_pick(b, "FLOAT", skip, kept, prev["Kept"], depth=depth + 9), zout.inputs["Kept"])
    variance = lod.slope_variance(amp, kx, ky)
    b.link(pick(whole, prev["Carried"], prev["Carried"] + variance).socket, zout.inputs["Carried"])
    b.link((prev["Whole"] + variance).socket, zout.inputs["Whole"])
    out = {name: S(b, zout.outputs[name]) for name in names}
    # A patch's sums of slope are single values, the same sums in the same order: Lost is 0.
    out["Lost"] = S(b, zout.outputs["Whole"]) - S(b, zout.outputs["Carried"]) - S(b, zout.outputs["Kept"])
    return out


def _remembered_foam(b, gin, inp, count, x, y, t, chop, J, lod_in):
    """Foam now, or the most a past instant left, faded (waves.foam_remembered): an outer repeat
    zone over the history instants around an inner one over the waves."""
    S = expr.Sock
    threshold, softness = inp("Foam Threshold"), inp("Foam Softness")
    history, fade = inp("Foam History"), inp("Foam Fade")
    zin = b.node("GeometryNodeRepeatInput", depth=90)
    zout = b.node("GeometryNodeRepeatOutput", depth=108)
    zin.pair_with_output(zout)
    zout.repeat_items.clear()
    zout.repeat_items.new("FLOAT", "Foam")
    b.link(waves.foam_history_samples(history, fade).socket, zin.inputs["Iterations"])
    b.link(waves.foam_amount(J, threshold, softness).socket, zin.inputs["Foam"])
    k = S(b, zin.outputs["Iteration"]) + 1.0
    tk = waves.foam_history_time(t, k, history, fade)
    past = _wave_sum(b, gin, count, x, y, tk, chop, ("Jxx", "Jyy", "Jxy"), lod_in, depth=92)
    amount_k = waves.foam_amount(waves.jacobian(past["Jxx"], past["Jyy"], past["Jxy"]), threshold, softness)
    b.link(waves.foam_remembered(S(b, zin.outputs["Foam"]), amount_k, k, history).socket, zout.inputs["Foam"])
    return S(b, zout.outputs["Foam"])
