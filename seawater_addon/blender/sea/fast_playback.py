# SPDX-License-Identifier: GPL-3.0-or-later
"""Fast viewport playback: numpy matrix products write a preview grid every frame.

The Geometry Nodes sea is the portable path: it renders, and plays in Blender without the
add-on. Summing K waves per vertex in nodes costs ~5 ns per vertex per wave, while the
separable numpy form (core.waves.evaluate_grid) costs ~0.25, so with ``playback = 'NUMPY'``
the sea's modifier is hidden in the viewport and a child "preview" mesh, hidden from
renders, receives the same surface from a frame-change handler through the attribute API
(``attributes['position'].data.foreach_set``). Renders always use the nodes.
"""

from __future__ import annotations

from typing import cast

import bpy
import numpy as np
from bpy.app.handlers import persistent

from ...core import waves as W
from ...node_library import node_groups
from ..look import shading
from . import sea_object

PREVIEW_SUFFIX = " Preview"


def preview_of(obj):
    """The sea's own preview grid, or None (a duplicate's copied pointer is the original's)."""
    prev = obj.seawater.preview
    return prev if prev is not None and prev.seawater.preview_of == obj else None


def _grid_mesh(name, params):
    """A grid with Blender's vertex order (index = ix * n + iy) and UVs, like the GN grid."""
    n = params.resolution
    xs = W.grid_coordinates(params.size, n)
    X, Y = np.meshgrid(xs, xs, indexing="ij")
    me = bpy.data.meshes.new(name)
    me.vertices.add(n * n)
    cast(bpy.types.FloatVectorAttribute, me.attributes["position"]).data.foreach_set(
        "vector", np.stack([X, Y, 0 * X], -1).astype(np.float32).ravel()
    )
    ix, iy = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
    a = (ix * n + iy).ravel()
    quads = np.stack([a, a + n, a + n + 1, a + 1], -1)
    me.loops.add(quads.size)
    me.polygons.add(len(quads))
    me.loops.foreach_set("vertex_index", quads.ravel().astype(np.int32))
    me.polygons.foreach_set("loop_start", np.arange(0, quads.size, 4, dtype=np.int32))
    me.polygons.foreach_set("use_smooth", np.ones(len(quads), bool))
    uv = me.uv_layers.new(name=node_groups.sea.UV_MAP)
    corner = quads.ravel()
    u = (corner // n) / (n - 1)
    v = (corner % n) / (n - 1)
    uv.data.foreach_set("uv", np.stack([u, v], -1).astype(np.float32).ravel())
    me.attributes.new(node_groups.sea.ATTR_FOAM, "FLOAT", "POINT")
    me.attributes.new(node_groups.sea.ATTR_HEIGHT, "FLOAT", "POINT")
    me.update()
    return me


def enable(obj):
    """Switch a sea to numpy playback (creates its preview child)."""
    params = sea_object.params_of(obj)
    _remove(preview_of(obj))
    me = _grid_mesh(obj.name + PREVIEW_SUFFIX, params)
    if obj.active_material is not None:
        me.materials.append(obj.active_material)
    prev = bpy.data.objects.new(obj.name + PREVIEW_SUFFIX, me)
    prev.seawater.preview_of = obj  # pyright: ignore[reportAttributeAccessIssue]  registered by props
    obj.seawater.preview = prev
    prev.parent = obj
    prev.hide_render = True
    prev.hide_select = True
    for coll in obj.users_collection:
        coll.objects.link(prev)
    sea_object.sea_modifier(obj).show_viewport = False
    update(obj, bpy.context.scene)
    return prev


def _remove(prev):
    """Delete a preview grid and its mesh (each resolution change makes a new one)."""
    if prev is not None:
        me = prev.data
        bpy.data.objects.remove(prev)
        if me.users == 0:
            bpy.data.meshes.remove(me)


def disable(obj):
    _remove(preview_of(obj))
    obj.seawater.preview = None
    mod = sea_object.sea_modifier(obj)
    if mod is not None:
        mod.show_viewport = True


def sync(scene, objects):
    """Keep previews matched to their seas after the artist's edits: a duplicated Fast sea gets
    its own preview, a deleted one's preview goes, a preview whose sea is back on nodes goes."""
    for obj in list(objects):
        s = obj.seawater
        if s.preview_of is not None or obj.get("seawater_preview_of"):
            owner = s.preview_of
            if (
                owner is None
                or scene.objects.get(owner.name) is not owner
                or preview_of(owner) is not obj
                or (owner.seawater.playback != "NUMPY")
            ):
                _remove(obj)
        elif s.is_sea and s.playback == "NUMPY" and not s.error and preview_of(obj) is None:
            sea_object.record_failure(obj, enable, obj)


_REST: dict = {}


def _rest(size, n):
    """Rest positions of the grid, (n, n, 3) float32, cached per (size, n)."""
    key = (size, n)
    if key not in _REST:
        _REST.clear()
        xs = W.grid_coordinates(size, n)
        X, Y = np.meshgrid(xs, xs, indexing="ij")
        _REST[key] = np.stack([X, Y, np.zeros_like(X)], -1).astype(np.float32)
    return _REST[key]


def shows_foam(obj) -> bool:
    """Whether the sea's material mixes foam in: without it the preview skips the foam, which
    costs more than the positions (three Jacobian fields and the foam formula)."""
    node = shading.surface_node(obj.active_material)
    return node is not None and node.inputs["Foam"].default_value > 0.0


def update(obj, scene):
    """Write the sea at the scene's current time into the preview mesh."""
    prev = preview_of(obj)
    if prev is None:
        return
    params = sea_object.params_of(obj)
    n = params.resolution
    if len(prev.data.vertices) != n * n:
        enable(obj)
        return
    waves = W.as_stored(W.make_waves_cached(params))
    threshold = sea_object.foam_threshold(params)
    xs = W.grid_coordinates(params.size, n)
    t = W.sim_time(params, sea_object.scene_seconds(scene))
    me = prev.data
    if params.choppiness > 0:
        # (dx, dy, H) interleaved is the displacement vector, added to the rest grid. The foam
        # comes from a second, planar product: element-wise work on interleaved fields is slower
        # than the product itself at 1M vertices.
        pos = W.evaluate_grid_interleaved(waves, xs, xs, t, params.choppiness, ("dx", "dy", "height"), np.float32)
        np.add(pos, _rest(params.size, n), out=pos)
        if shows_foam(obj):
            foam = W.foam_grid(waves, xs, xs, t, params, threshold, np.float32)
            me.attributes[node_groups.sea.ATTR_FOAM].data.foreach_set("value", foam.astype(np.float32).ravel())
    else:  # the paper's pure height field: one field, a sixth of the work
        pos = _rest(params.size, n).copy()
        pos[:, :, 2] = W.evaluate_grid_interleaved(waves, xs, xs, t, 0.0, ("height",), np.float32)[:, :, 0]
        if shows_foam(obj):  # no fold without choppiness: J = 1 everywhere, as the nodes have it
            flat = node_groups.waves.foam_amount(1.0, threshold, params.foam_softness)
            me.attributes[node_groups.sea.ATTR_FOAM].data.foreach_set("value", np.full(n * n, flat, np.float32))
    me.attributes["position"].data.foreach_set("vector", pos.ravel())
    me.attributes[node_groups.sea.ATTR_HEIGHT].data.foreach_set("value", np.ascontiguousarray(pos[:, :, 2]).ravel())
    me.update()


@persistent
def on_frame_change(scene, depsgraph=None):
    for obj in scene.objects:
        s = obj.seawater
        # A sea in an error state is skipped until an edit makes it valid (update_sea clears it).
        if obj.type == "MESH" and s.is_sea and s.playback == "NUMPY" and not s.error:
            sea_object.record_failure(obj, update, obj, scene)
