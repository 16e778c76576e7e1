# SPDX-License-Identifier: GPL-3.0-or-later
"""Blender properties, generated from the parameter tables in core.params.

``Object.seawater`` holds one sea's settings; ``Scene.seawater`` the scene-wide ones.
"""

import sys
import traceback

import bpy

from ...core import params as P
from ...core.normalmap import NORMAL_MAP_SPECS

_OPEN_MIN = 1e-3  # Blender properties have closed ranges; "> 0" becomes ">= 0.001"


def blender_property(spec: P.Spec, update=None):
    """A bpy property with the spec's default, range and description."""
    kw = {"name": spec.name.replace("_", " ").title(), "description": spec.doc, "default": spec.default}
    if update is not None:
        kw["update"] = update
    if spec.kind is bool:
        return bpy.props.BoolProperty(**kw)
    if spec.choices:
        items = [(c, c.replace("_", " ").title(), "") for c in spec.choices]
        return bpy.props.EnumProperty(items=items, **kw)
    if spec.kind is tuple:
        return bpy.props.FloatVectorProperty(size=spec.length, **kw)
    if spec.kind is str:
        return bpy.props.StringProperty(**kw)
    lo = spec.lo
    if lo is not None and spec.lo_open:
        lo = lo + (_OPEN_MIN if spec.kind is float else 1)
    limits = {}
    if lo is not None:
        limits["min"] = lo
    if spec.hi is not None:
        limits["max"] = spec.hi
    if spec.kind is int:
        return bpy.props.IntProperty(**kw, **limits)
    return bpy.props.FloatProperty(**kw, **limits)


def _sea_changed(self, context):
    if self.suspend_updates or not self.is_sea:
        return
    from ..sea import derive, sea_object

    obj = self.id_data
    sea_object.record_failure(obj, derive.update_sea, obj, context.scene)


def _playback_changed(self, context):
    from ..sea import fast_playback, sea_object

    if not self.is_sea:
        return
    obj = self.id_data
    if self.playback == "NUMPY":
        sea_object.record_failure(obj, fast_playback.enable, obj)
    else:
        sea_object.record_failure(obj, fast_playback.disable, obj)


def _is_camera(_self, obj):
    return isinstance(obj, bpy.types.Object) and obj.type == "CAMERA"


def _is_hull(_self, obj):
    """A mesh that is not a sea (a sea reads its hull's geometry; a float reads only the waves)."""
    from ..sea import sea_object

    return isinstance(obj, bpy.types.Object) and obj.type == "MESH" and not sea_object.is_sea(obj)


def _annotations(specs, update=None):
    return {s.name: blender_property(s, update) for s in specs}


SEAWATER_PG_sea = type(
    "SEAWATER_PG_sea",
    (bpy.types.PropertyGroup,),
    {
        "__doc__": "Settings of one sea object",
        "__annotations__": {
            "is_sea": bpy.props.BoolProperty(name="Is Sea", default=False, options={"HIDDEN"}),
            "suspend_updates": bpy.props.BoolProperty(default=False, options={"HIDDEN", "SKIP_SAVE"}),
            "error": bpy.props.StringProperty(name="Error", default="", options={"SKIP_SAVE"}),
            # Fast playback: the sea's preview grid, and on that grid the sea it previews.
            "preview": bpy.props.PointerProperty(type=bpy.types.Object, options={"HIDDEN"}),
            "preview_of": bpy.props.PointerProperty(type=bpy.types.Object, options={"HIDDEN"}),
            # A caustics floor: the sea whose waves focus the light on it.
            "caustics_of": bpy.props.PointerProperty(type=bpy.types.Object, options={"HIDDEN"}),
            # The sea's Waves object (sea_object.waves_object): its wave table, read by floats.
            "waves_object": bpy.props.PointerProperty(type=bpy.types.Object, options={"HIDDEN"}),
            # A horizon sea's camera; empty: the scene's active camera (markers may switch it).
            "camera": bpy.props.PointerProperty(
                name="Camera",
                description="The camera a horizon sea follows (empty: the scene's active camera)",
                type=bpy.types.Object,
                poll=_is_camera,
                update=_sea_changed,
            ),
            "hull": bpy.props.PointerProperty(
                name="Dry Hull",
                description="A closed mesh (a boat's inner volume) inside which the sea's surface is removed",
                type=bpy.types.Object,
                poll=_is_hull,
                update=_sea_changed,
            ),
            "in_water": bpy.props.PointerProperty(
                name="In the Water",
                description=(
                    "Objects standing in the water (posts, rocks, hulls; not the floor): EEVEE absorbs"
                    " the light it sees of them under the surface over their real distance, as Cycles does"
                ),
                type=bpy.types.Collection,
                update=_sea_changed,
            ),
            "playback": bpy.props.EnumProperty(
                name="Playback",
                description="How the viewport plays the sea (renders always use Geometry Nodes)",
                items=[
                    ("NODES", "Geometry Nodes", "Evaluate the waves in nodes: portable, no Python per frame"),
                    ("NUMPY", "Fast (numpy)", "Write a preview grid from numpy each frame: ~20x faster playback"),
                ],
                default="NODES",
                update=_playback_changed,
            ),
            **_annotations(P.SEA_SPECS, _sea_changed),
        },
    },
)


def _is_sun(_self, obj):
    return isinstance(obj.data, bpy.types.SunLight)


def _sun_changed(self, context):
    from ..sea import sun_link

    # An update callback must not raise: a failure is reported on stderr.
    try:
        sun_link.wire(self.id_data)
    except Exception:  # noqa: BLE001  reported, not hidden
        print("seawater: could not link the sea's highlight to the sun:", file=sys.stderr)
        traceback.print_exc()


SEAWATER_PG_scene = type(
    "SEAWATER_PG_scene",
    (bpy.types.PropertyGroup,),
    {
        "__doc__": "Scene-wide settings: the sun the seas follow, the normal-map generator",
        "__annotations__": {
            "sun": bpy.props.PointerProperty(
                name="Sun",
                description="The sun light whose direction, strength and colour drive the sea's highlight",
                type=bpy.types.Object,
                poll=_is_sun,
                update=_sun_changed,
            ),
            **{f"normal_map_{s.name}": blender_property(s) for s in NORMAL_MAP_SPECS},
            "normal_map_overwrite": bpy.props.BoolProperty(
                name="Overwrite", description="Replace the file when it exists", default=False
            ),
            "normal_map_path": bpy.props.StringProperty(
                name="File",
                description="Where to write the normal map (.png or .exr; empty: keep it in the .blend)",
                default="",
                subtype="FILE_PATH",
                options={"PATH_SUPPORTS_BLEND_RELATIVE"},  # "//map.png": beside the .blend
            ),
        },
    },
)


classes = (SEAWATER_PG_sea, SEAWATER_PG_scene)


# The add-on's own properties on Blender's types: the API stubs cannot know them.
def register_pointers():
    bpy.types.Object.seawater = bpy.props.PointerProperty(type=SEAWATER_PG_sea)  # pyright: ignore[reportAttributeAccessIssue]
    bpy.types.Scene.seawater = bpy.props.PointerProperty(type=SEAWATER_PG_scene)  # pyright: ignore[reportAttributeAccessIssue]


def unregister_pointers():
    del bpy.types.Scene.seawater  # pyright: ignore[reportAttributeAccessIssue]
    del bpy.types.Object.seawater  # pyright: ignore[reportAttributeAccessIssue]
