# SPDX-License-Identifier: GPL-3.0-or-later
"""Caustics projected onto a sea floor: a tileable intensity image, updated per frame.

The pattern is computed by core.caustics from a tiled wave set of the sea's own spectrum, wind
and seed over ``tile`` metres (the short waves that focus light), refracted towards the sun
object's actual direction, and multiplies the floor's albedo in both engines. A frame-change
handler refreshes it; a file saved for rendering without the add-on carries it as an image
sequence instead (bake_sequence), one float EXR per frame.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import bpy
import numpy as np
from bpy.app.handlers import persistent

from ...core import waves as W
from ...core.caustics import caustics
from ...core.params import SHADING, ParameterError, SeaParams
from ...node_library import node_groups
from ..look import floor as floor_look
from ..look import images, shading
from ..look.node_build import new_node
from . import sea_object, sun_link

KEY = "seawater_caustics"


def caustic_waves(sea: SeaParams, tile: float, size: int) -> W.WaveSet:
    params = replace(
        sea,
        tile=True,
        size=tile,
        max_wavelength=tile,
        min_wavelength=2.0 * tile / size,
        resolution=size + 1,
        waves=max(sea.waves, 32),
        loop_period=0.0,
    )
    return W.make_waves_cached(params)


def _world(obj):
    """The object's world matrix, also before any depsgraph has evaluated a new scene."""
    return obj.matrix_basis if obj.parent is None else obj.matrix_world


def attach(scene, floor, sea, tile=16.0, size=256):
    """Give ``floor`` (a flat plane at its depth) a caustics image driven by the sea object
    ``sea`` (a link: its settings and its material's IOR and absorption as they are now) and
    the scene's linked sun (Scene.seawater.sun; no sun, no caustics).

    The image carries the focusing only; the floor's material (look.floor) multiplies in its
    albedo and the water's absorption on the sun's way down, and the sea's the view's way up.
    """
    mat = floor.active_material
    group = floor_look.floor_node(mat)
    if group is None:
        raise ParameterError(f"caustics: {floor.name!r} has no sea floor material (look.floor.floor_material)")
    img = bpy.data.images.new(floor.name + " Caustics", size, size, float_buffer=True, is_data=True)
    images.mark_non_color(img)
    nt = mat.node_tree
    coords = new_node(nt, "ShaderNodeTexCoord")
    mapping = new_node(nt, "ShaderNodeMapping")
    mapping.inputs["Scale"].default_value = (1.0 / tile, 1.0 / tile, 1.0)
    mapping.inputs["Location"].default_value = (0.5, 0.5, 0.0)  # tile origin at -tile/2
    nt.links.new(coords.outputs["Object"], mapping.inputs["Vector"])
    # Bilinear by hand (no mipmaps), as Cycles reads it: EEVEE's filtered lookup of the floor
    # minified towards the horizon cost llvmpipe 2/3 of tropical_shallows' frame.
    names = (floor_look.FLOOR_TAPS, floor_look.FLOOR_BLEND, floor_look.FLOOR_CAUSTICS)
    seen = shading.bilinear_lookup(nt, mapping.outputs["Vector"], (0, 0), *names, img)
    nt.links.new(seen, group.inputs["Caustics"])
    floor.seawater.caustics_of = sea  # pyright: ignore[reportAttributeAccessIssue]  registered by props
    floor[KEY] = json.dumps({"tile": tile, "size": size, "image": img.name})  # the floor's own settings
    update(floor, scene)
    return img


def sea_inputs(floor):
    """What the floor's caustics follow, read from its sea now: (settings, IOR, absorption)."""
    sea_obj = floor.seawater.caustics_of
    if sea_obj is None or not sea_object.is_sea(sea_obj):
        raise ParameterError("caustics: the floor's sea is gone; attach the caustics to a sea again")
    node = shading.surface_node(sea_obj.active_material)
    if node is None:
        ior, absorption = SHADING["ior"].default, SHADING["absorption"].default
    else:
        ior, absorption = node.inputs["IOR"].default_value, tuple(node.inputs["Absorption"].default_value)
    return sea_object.params_of(sea_obj), float(ior), np.asarray(absorption, np.float64)


def pixels(floor, scene):
    """The floor's caustics at the scene's current frame: (size, size, 4) float32 RGBA, rows
    along +y (Blender's bottom-up order)."""
    cfg = json.loads(floor[KEY])
    sea, ior, absorption = sea_inputs(floor)
    sun = sun_link.linked_sun(scene)
    L = np.array(_world(sun).col[2][:3]) if sun is not None else np.zeros(3)
    rgba = np.ones((cfg["size"], cfg["size"], 4), np.float32)
    if L[2] <= 0.01:
        rgba[..., :3] = 0.0  # the sun is down (or none is linked): no caustics
        return rgba
    t = W.sim_time(sea, sea_object.scene_seconds(scene))
    depth = max(-_world(floor).translation.z, 1e-3)
    intensity = caustics(
        caustic_waves(sea, cfg["tile"], cfg["size"]),
        cfg["tile"],
        t,
        L,
        depth,
        cfg["size"],
        chop=sea.choppiness,
        ior=ior,
    )
    rgba[..., :3] = intensity[..., None]
    if floor_look.floor_node(floor.active_material) is None:  # a floor from before its material took it
        rgba[..., :3] *= node_groups.optics.sun_transmittance(L, depth, ior, absorption)
    return rgba


def update(floor, scene):
    img = bpy.data.images.get(json.loads(floor[KEY])["image"])
    if img is None or img.source == "SEQUENCE":  # a baked sequence holds every frame already
        return
    img.pixels.foreach_set(pixels(floor, scene).ravel())
    img.update()


def bake_sequence(scene, folder) -> list:
    """Write every caustics floor's image for each of the scene's frames into ``folder`` (float
    EXR, numbered by frame) and switch its texture to that image sequence, so a saved file
    renders the same caustics on every frame without the add-on's frame handler. Returns the
    files written."""
    folder = Path(folder)
    floors = [o for o in scene.objects if KEY in o]
    if not floors:
        return []
    folder.mkdir(parents=True, exist_ok=True)
    written, current = [], scene.frame_current
    first, last = scene.frame_start, scene.frame_end
    try:
        for frame in range(first, last + 1):
            scene.frame_set(frame)
            for floor in floors:
                path = folder / f"{bpy.path.clean_name(floor.name)}_{frame:04d}.exr"
                rgb = pixels(floor, scene)[::-1, :, :3]  # the file's rows run top-down
                written.append(images.write_image(path, rgb, depth="float", overwrite=True, label="caustics"))
    finally:
        scene.frame_set(current)
    for floor in floors:
        cfg = json.loads(floor[KEY])
        img = bpy.data.images[cfg["image"]]
        first_file = folder / f"{bpy.path.clean_name(floor.name)}_{first:04d}.exr"
        if img.packed_file:
            img.unpack(method="REMOVE")
        img.source = "SEQUENCE"
        img.filepath = str(first_file)
        images.mark_non_color(img)
        # The floor's texture and those of the seas that show it in EEVEE (look/floor.show_floor).
        for tex in _textures_reading(img):
            iu = tex.image_user
            # Frame F shows file number F - frame_start + 1 + frame_offset: the files carry the frame's own number.
            iu.frame_start, iu.frame_offset, iu.frame_duration = 1, 0, last
            iu.use_auto_refresh, iu.use_cyclic = True, False
        img.reload()
    return written


def _textures_reading(img) -> list[bpy.types.ShaderNodeTexImage]:
    return [
        node
        for mat in bpy.data.materials
        if mat.node_tree is not None
        for node in mat.node_tree.nodes
        if isinstance(node, bpy.types.ShaderNodeTexImage) and node.image == img
    ]


@persistent
def on_frame_change(scene, depsgraph=None):
    for obj in scene.objects:
        if KEY in obj:
            sea_object.record_failure(obj, update, obj, scene)
