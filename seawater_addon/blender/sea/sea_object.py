# SPDX-License-Identifier: GPL-3.0-or-later
"""Sea objects: a wave-table mesh with the "SeaWater Sea" Geometry Nodes modifier.

Settings live on ``object.seawater``; :func:`derive.update_sea` rewrites the wave table and the
modifier inputs in place, so editing a setting never creates a new object or node group.
"""

from __future__ import annotations

from typing import cast

import bpy
import numpy as np

from ...core import sea_state
from ...core import waves as W
from ...core.params import SEA_SPECS, ParameterError, SeaParams, check_grid_fits
from ...node_library import node_groups
from .. import compat
from ..look import shading
from . import migrate

sea_group = node_groups.sea
floating_group = node_groups.floating
MODIFIER = "SeaWater"

# Modifier inputs fed from object settings: socket name -> SeaParams field.
_INPUTS = {
    "Size": "size",
    "Resolution": "resolution",
    "Choppiness": "choppiness",
    "Time Scale": "time_scale",
    "Time Offset": "time_offset",
    "Loop Period": "loop_period",
    "Foam Softness": "foam_softness",
    "Foam Fade": "foam_fade",
    "Foam History": "foam_history",
    "Detail": "detail",
    "Cull Behind": "cull_behind",
    "Cull Sides": "cull_sides",
    "Min Wavelength": "min_wavelength",
    "Bottom Depth": "depth",
}


def params_of(obj) -> SeaParams:
    """The validated settings of a sea object (raises ParameterError naming the bad one)."""
    s = obj.seawater
    return SeaParams(**{spec.name: getattr(s, spec.name) for spec in SEA_SPECS})


def is_sea(obj) -> bool:
    return obj is not None and obj.type == "MESH" and obj.seawater.is_sea and sea_modifier(obj) is not None


def sea_modifier(obj):
    """The sea's Geometry Nodes modifier, found by its node group (the artist may rename the
    modifier); an appended sea's "SeaWater Sea.001" counts until it is merged (migrate)."""
    return next((m for m in obj.modifiers if m.type == "NODES" and _is_sea_group(m.node_group)), None)


def _is_sea_group(tree):
    if tree is None:
        return False
    base, dot, n = tree.name.rpartition(".")
    return tree.name == node_groups.sea.NAME or (dot and base == node_groups.sea.NAME and n.isdigit())


class ActiveSeaPoll:
    """Operator mixin: runs only on an active sea, and says so when greyed out."""

    poll_message = "The active object is not a sea"

    @classmethod
    def poll(cls, context):
        if not is_sea(context.active_object):
            cls.poll_message_set(cls.poll_message)  # pyright: ignore[reportAttributeAccessIssue]  a mixin of Operators
            return False
        return True


def write_wave_table(mesh, waves: W.WaveSet, params: SeaParams):
    """One vertex per wave carrying the wave's columns as float point attributes, and on every
    row the sea's own settings a float needs to evaluate the same surface (its choppiness and
    clock: node_groups.floating.SEA_COLUMNS), so floats follow every edit of the sea."""
    mesh.clear_geometry()
    mesh.vertices.add(len(waves))
    columns = {**waves.table(), **{c: np.full(len(waves), getattr(params, c)) for c in floating_group.SEA_COLUMNS}}
    for name, column in columns.items():
        attr = mesh.attributes.new(name, "FLOAT", "POINT")
        attr.data.foreach_set("value", np.ascontiguousarray(column, np.float32))
    mesh.update()


def apply_params(obj, params: SeaParams):
    """Push validated settings into the object's wave table and modifier."""
    check_grid_fits(params.resolution, params.resolution)
    write_wave_table(obj.data, W.make_waves_cached(params), params)
    set_modifier_inputs(obj, params)


def waves_object(sea):
    """The sea's *Waves* object, made when first needed: a mesh object sharing the sea's wave
    table, parented to the sea with no modifier, so floats read the waves (and the sea's
    transform) without reading the sea's surface, which may be cut by their own dry hull."""
    s = sea.seawater
    obj = s.waves_object
    if obj is not None and obj.data == sea.data and obj.parent == sea and not obj.modifiers:
        return obj
    obj = bpy.data.objects.new(sea.name + " Waves", sea.data)
    obj.parent = sea
    obj.hide_render = True  # one vertex per wave, no faces: nothing to draw in any case
    obj.hide_select = True
    for collection in sea.users_collection:
        collection.objects.link(obj)
    s.waves_object = obj
    return obj


def foam_threshold(params: SeaParams) -> float:
    """The Jacobian threshold of the sea's foam (automatic or the artist's), for nodes and preview alike."""
    return sea_state.foam_threshold(params, W.make_waves_cached(params))


def set_modifier_inputs(obj, params: SeaParams):
    mod = sea_modifier(obj)
    tree = mod.node_group
    for socket, field in _INPUTS.items():
        compat.set_modifier_input(mod, node_groups.groups.socket_identifier(tree, socket), getattr(params, field))
    threshold = foam_threshold(params)
    compat.set_modifier_input(mod, node_groups.groups.socket_identifier(tree, "Foam Threshold"), threshold)
    longest = params.shortest_geometry_wavelength  # the detail map starts where the geometry stops
    compat.set_modifier_input(mod, node_groups.groups.socket_identifier(tree, "Map Longest"), longest)
    extent = node_groups.sea.EXTENTS.index(params.extent)
    compat.set_modifier_input(mod, node_groups.groups.socket_identifier(tree, "Extent"), extent)
    bottom = node_groups.groups.socket_identifier(tree, "Bottom Material")
    compat.set_modifier_input(mod, bottom, shading.bottom_material())
    obj.update_tag()


def set_camera_inputs(obj, camera, pixel_angle):
    """The camera a horizon sea follows (None: the scene's active camera) and its pixel angle."""
    mod = sea_modifier(obj)
    ident = node_groups.groups.socket_identifier
    compat.set_modifier_input(mod, ident(mod.node_group, "Camera"), camera)
    compat.set_modifier_input(mod, ident(mod.node_group, "Use Scene Camera"), camera is None)
    compat.set_modifier_input(mod, ident(mod.node_group, "Pixel Angle"), float(pixel_angle))
    obj.update_tag()


def objects_in_water(sea, scene):
    """The scene's meshes standing in the sea's water: rendered, not a sea or a sea's preview,
    and crossing its level (their world bounds reach both above and below it)."""
    # A sea just made has no world matrix yet: its parent's and its own location give the level.
    level = (sea.parent.matrix_world @ sea.location).z if sea.parent is not None else sea.location.z
    found = []
    for obj in scene.objects:
        if obj.type != "MESH" or obj.hide_render or is_sea(obj) or obj.seawater.preview_of is not None:
            continue
        corners = np.array(obj.bound_box, np.float64) @ np.array(obj.matrix_world, np.float64)[:3, :3].T
        z = corners[:, 2] + obj.matrix_world.translation.z
        if z.min() < level < z.max():
            found.append(obj)
    return found


def gather_in_water(sea, scene, parent):
    """Put the objects standing in the sea's water (objects_in_water) in a new collection, a child
    of ``parent``, that the sea sees through the surface (seawater.in_water). None if there are none."""
    found = objects_in_water(sea, scene)
    if not found:
        return None
    collection = bpy.data.collections.new(sea.name + " In Water")
    for obj in found:
        collection.objects.link(obj)
    parent.children.link(collection)
    sea.seawater.in_water = collection
    return collection


def set_in_water_input(obj, collection):
    """The objects standing in the water (a collection; None: none), whose distance under the
    surface EEVEE's absorption then takes (node_groups.sea: In Water). A collection holding the
    sea itself is refused: the sea would read its own geometry (a dependency cycle)."""
    if collection is not None and obj in list(collection.all_objects):
        raise ParameterError(
            f"in_water: the collection {collection.name!r} holds the sea {obj.name!r} itself; "
            "take the sea out of it (it should hold the objects standing in the water)"
        )
    mod = sea_modifier(obj)
    ident = node_groups.groups.socket_identifier(mod.node_group, "In Water")
    if compat.modifier_input(mod, ident) != collection:
        compat.set_modifier_input(mod, ident, collection)
        obj.update_tag()


def set_hull_input(obj, hull):
    """The dry hull (a closed mesh; None: none) inside which the sea's surface is removed. It may
    float on this sea: a float reads the sea's Waves object, not its surface."""
    mod = sea_modifier(obj)
    ident = node_groups.groups.socket_identifier(mod.node_group, "Hull")
    if compat.modifier_input(mod, ident) != hull:
        compat.set_modifier_input(mod, ident, hull)
        obj.update_tag()


def linked_seas(obj):
    """The other seas sharing ``obj``'s wave table (Alt+D, a linked duplicate): one sea, shown twice."""
    if obj.data.users < 2:
        return []
    return [o for o in bpy.data.objects if o.data == obj.data and o != obj and is_sea(o)]


def set_params(obj, params: SeaParams):
    """Store settings on the object (without triggering one update per property)."""
    s = obj.seawater
    s.suspend_updates = True
    try:
        for spec in SEA_SPECS:
            setattr(s, spec.name, getattr(params, spec.name))
    finally:
        s.suspend_updates = False


def _set_quietly(obj, **values):
    """Change settings without an update (a migration re-derives afterwards)."""
    s = obj.seawater
    s.suspend_updates = True
    try:
        for name, value in values.items():
            setattr(s, name, value)
    finally:
        s.suspend_updates = False


def set_extent(obj, extent):
    _set_quietly(obj, extent=extent)


def set_whole_levels(obj):
    """A sea saved before cull_behind keeps its sea behind the camera."""
    _set_quietly(obj, cull_behind=False)


def set_sides_kept(obj):
    """A sea saved before cull_sides keeps its sea beside the camera's view."""
    _set_quietly(obj, cull_sides=False)


def set_manual_foam(obj):
    """A sea saved with a hand-set foam threshold keeps it."""
    _set_quietly(obj, foam_auto=False)


def set_material(obj, material):
    """The sea's material, carried by the modifier (the generated grid has no slots)."""
    mod = sea_modifier(obj)
    compat.set_modifier_input(mod, node_groups.groups.socket_identifier(mod.node_group, "Material"), material)
    set_map_band(obj, material)
    if not obj.data.materials:
        obj.data.materials.append(material)  # so the material panel and active_material show it
    else:
        obj.data.materials[0] = material
    obj.update_tag()


def set_map_band(obj, material):
    """The shortest wave of the material's detail map (its pixel Nyquist), for the sea's "detail
    lost" (node_groups.lod.map_lost); materials that are not sea materials leave it as it is."""
    if material is None or shading.DETAIL_TILE not in material:
        return
    mod = sea_modifier(obj)
    shortest = 2.0 * material[shading.DETAIL_TILE] / material[shading.DETAIL_SIZE]
    compat.set_modifier_input(mod, node_groups.groups.socket_identifier(mod.node_group, "Map Shortest"), shortest)


def modifier_material(obj):
    mod = sea_modifier(obj)
    return compat.modifier_input(mod, node_groups.groups.socket_identifier(mod.node_group, "Material"))


def follow_material_slot(obj):
    """The artist's material slot wins: a material assigned to the sea's first slot (the
    Material panel) becomes the one the modifier puts on the grid."""
    slot = obj.material_slots[0].material if obj.material_slots else None
    if slot is not None and modifier_material(obj) != slot:
        set_material(obj, slot)


def record_failure(obj, fn, *args):
    """Run ``fn(*args)`` for the sea ``obj`` from a handler or an update callback, where an
    exception must not escape: a failure is kept in ``obj.seawater.error`` (the panel shows it)
    and returns None."""
    try:
        return fn(*args)
    except ParameterError as e:
        obj.seawater.error = str(e)  # pyright: ignore[reportAttributeAccessIssue]  registered by props
    except Exception as e:  # noqa: BLE001  not hidden: shown in the panel with its type
        obj.seawater.error = f"{type(e).__name__}: {e}"  # pyright: ignore[reportAttributeAccessIssue]
    return None


def create_sea(collection, params: SeaParams, name: str = "Sea", material=None):
    """A new sea object linked into ``collection``; nothing is created if params are bad."""
    check_grid_fits(params.resolution, params.resolution)
    migrate.merge_duplicates()  # seas appended from other files bring their own group copies
    tree = sea_group.ensure()
    mesh = bpy.data.meshes.new(name + " Waves")
    obj = bpy.data.objects.new(name, mesh)
    try:
        mod = cast(bpy.types.NodesModifier, obj.modifiers.new(MODIFIER, "NODES"))
        mod.node_group = tree
        obj.seawater.is_sea = True  # pyright: ignore[reportAttributeAccessIssue]  registered by props.register_pointers
        # Light reaches the floor through the surface as transmitted light (and the caustics
        # texture), not as a shadow: a refractive surface would block every shadow ray.
        obj.visible_shadow = False
        set_params(obj, params)
        # From the settings as stored (float32): a fresh sea is bit for bit an edited one.
        apply_params(obj, params_of(obj))
        if material is not None:
            set_material(obj, material)
    except Exception:
        # Leave no half-built object behind, then let the caller see the error.
        bpy.data.objects.remove(obj)
        bpy.data.meshes.remove(mesh)
        raise
    collection.objects.link(obj)
    return obj


def scene_seconds(scene):
    """The scene's current time in seconds, as the Scene Time node gives it."""
    return scene.frame_current / (scene.render.fps / scene.render.fps_base)


def evaluated_attribute(obj, name, depsgraph=None):
    """A point attribute of the evaluated sea as float32, (N,) or (N, 3) for vectors."""
    depsgraph = depsgraph or bpy.context.evaluated_depsgraph_get()
    ev = obj.evaluated_get(depsgraph)
    mesh = ev.to_mesh()
    try:
        a = mesh.attributes[name]
        vector = a.data_type == "FLOAT_VECTOR"
        out = np.empty(len(a.data) * (3 if vector else 1), np.float32)
        a.data.foreach_get("vector" if vector else "value", out)
        return out.reshape(-1, 3) if vector else out
    finally:
        ev.to_mesh_clear()


def evaluated_positions(obj, depsgraph=None):
    """Vertex positions of the evaluated sea, (N, 3) float32, in Blender's grid order."""
    return evaluated_attribute(obj, "position", depsgraph)
