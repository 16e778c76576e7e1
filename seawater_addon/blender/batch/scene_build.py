# SPDX-License-Identifier: GPL-3.0-or-later
"""Build a Blender scene from a validated scene file (core.scene_file.SceneSpec)."""

from __future__ import annotations

import math
import sys
from typing import cast

import bpy
from mathutils import Vector

from ...core import hull_shape, lod
from ...core.scene_file import SceneSpec
from .. import compat
from ..look import floor, shading, sky_below, sphere
from ..look.node_build import new_node
from ..sea import camera_follow, caustics_floor, floating, sea_object, sun_link
from . import render_setup


def sun_vector(elevation_deg, azimuth_deg):
    """Unit vector from the ground towards the sun."""
    el, az = math.radians(elevation_deg), math.radians(azimuth_deg)
    return Vector((math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)))


def _aim(obj, target, axis):
    direction = Vector(target) - obj.location
    obj.rotation_euler = direction.to_track_quat(axis, "Y").to_euler()


def build_scene(spec: SceneSpec):
    """A new bpy scene named after the spec, holding camera, sun, sky, sea (and sphere)."""
    scene = bpy.data.scenes.new(spec.name)
    try:
        _fill(scene, spec)
    except Exception:
        bpy.data.scenes.remove(scene)  # never leave a half-built scene behind
        raise
    return scene


def _fill(scene, spec: SceneSpec):
    r = spec.render
    scene.render.fps = r["fps"]
    scene.frame_start, scene.frame_end = r["frame_start"], r["frame_end"]
    scene.frame_current = r["frame_start"]

    cam_data = bpy.data.cameras.new(spec.name + " Camera")
    cam_data.lens = spec.camera["lens"]
    cam_data.clip_end = spec.camera["clip_end"]
    cam = bpy.data.objects.new(spec.name + " Camera", cam_data)
    cam.location = spec.camera["location"]
    _aim(cam, spec.camera["look_at"], "-Z")
    scene.collection.objects.link(cam)
    scene.camera = cam

    sun_data = cast(bpy.types.SunLight, bpy.data.lights.new(spec.name + " Sun", "SUN"))
    sun_data.energy = spec.sun["strength"]
    sun_data.color = spec.sun["color"]
    sun_data.angle = math.radians(spec.sun["angle"])
    sun = bpy.data.objects.new(spec.name + " Sun", sun_data)
    L = sun_vector(spec.sun["elevation"], spec.sun["azimuth"])
    sun.rotation_euler = L.to_track_quat("Z", "Y").to_euler()
    scene.collection.objects.link(sun)

    scene.world = _world(spec)

    sea = None
    for warning in spec.warnings():
        print(f"seawater: warning: {warning}", file=sys.stderr)
    if spec.sea_enabled:
        mat = shading.sea_material(spec.sea, spec.shading, name=spec.name + " Sea", scene=scene)
        sea = sea_object.create_sea(scene.collection, spec.sea, name=spec.name + " Sea", material=mat)
        short = camera_follow.clip_shortfall(sea, scene)
        if short is not None:
            print(
                f"seawater: {spec.name}: camera clip_end {short[0]:g} m cuts the horizon sea, "
                f"whose horizon is {short[1]:.0f} m away",
                file=sys.stderr,
            )
    scene.seawater.sun = sun  # the artist's link: it wires the sea's highlight (sun_link)
    if spec.floor["enabled"]:
        floor_obj = _floor(scene, spec, sea)
        if spec.floor["caustics"] and sea is not None:  # the floor's light is focused by the sea
            caustics_floor.attach(scene, floor_obj, sea, spec.floor["caustics_tile"], spec.floor["caustics_size"])
        if sea is not None:  # EEVEE shows this floor through the water without leaving the frame
            floor.show_floor(sea, floor_obj)
    if sea is not None:  # EEVEE's view of this sky from under the water (then kept by derive)
        sky_below.show_sky(sea.active_material, scene.world)
    if spec.sphere["enabled"]:
        sphere.add_sphere(scene.collection, spec.sphere, spec.name + " Sphere")
    if spec.boat["enabled"] and sea is not None:
        _boat(scene, spec, sea)
    if sea is not None:  # a boat, a sphere half under: EEVEE's absorption stops at them
        sea_object.gather_in_water(sea, scene, scene.collection)
    render_setup.configure(
        scene,
        r["engine"],
        samples=r["samples"],
        resolution=r["resolution"],
        sun=sun,
        file_format=r["format"],
        deterministic=True,
    )
    return scene


WALL = 0.05  # the boat's shell, metres


def _boat(scene, spec: SceneSpec, sea):
    """An open boat floating on the sea, and its dry hull floating with it (the same float
    settings move both alike), so no water shows in the cockpit."""
    b = spec.boat
    size = (b["length"], b["beam"], b["depth"], b["draft"])

    def mesh_object(name, shape, material=None):
        verts, faces = shape
        me = bpy.data.meshes.new(name)
        me.from_pydata([tuple(v) for v in verts], [], faces)
        me.validate()
        if material is not None:
            me.materials.append(material)
        obj = bpy.data.objects.new(name, me)
        obj.location = (*b["location"], 0.0)
        obj.rotation_euler.z = math.radians(b["heading"])
        scene.collection.objects.link(obj)
        return obj

    mat = compat.new_material(spec.name + " Hull")
    bsdf = mat.node_tree.nodes.get("Principled BSDF") if mat.node_tree is not None else None
    if bsdf is not None:
        bsdf.inputs["Base Color"].default_value = (*b["color"], 1.0)
        bsdf.inputs["Roughness"].default_value = 0.45
    boat = mesh_object(spec.name + " Boat", hull_shape.open_hull(*size), mat)
    shell = cast(bpy.types.SolidifyModifier, boat.modifiers.new("Shell", "SOLIDIFY"))
    shell.thickness, shell.offset = WALL, -1.0  # inwards: the outside is the modelled hull
    floating.add_float(boat, sea, length=b["length"], beam=b["beam"], draft=0.0, damping=b["damping"])
    if b["dry_hull"]:
        hull = mesh_object(spec.name + " Dry Hull", hull_shape.dry_hull(*size, WALL))
        hull.hide_render, hull.display_type = True, "WIRE"
        floating.add_float(hull, sea, length=b["length"], beam=b["beam"], draft=0.0, damping=b["damping"])
        sea.seawater.hull = hull
    return boat


def floor_square(spec: SceneSpec):
    """Where the floor lies: (centre x, centre y, half-width). Under a patch it is the patch's
    square; under a horizon sea the square of the black quad that closes its water around the
    camera (lod.bottom_half_width), so the floor reaches the horizon and the black never shows.
    The floor object stays at the origin, so its caustics' Object coordinates keep their tile."""
    if spec.sea.extent != "HORIZON":
        return 0.0, 0.0, spec.sea.size / 2.0
    x, y, z = spec.camera["location"]
    return float(x), float(y), lod.bottom_half_width(z, spec.sea.depth)


def _floor(scene, spec: SceneSpec, sea):
    """A flat sandy floor under the sea (what refraction and caustics land on), lit through the
    sea's water by the scene's sun."""
    cx, cy, half = floor_square(spec)
    me = bpy.data.meshes.new(spec.name + " Floor")
    corners = [(cx + sx * half, cy + sy * half, 0.0) for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    me.from_pydata(corners, [], [(0, 1, 2, 3)])
    mat = floor.floor_material(spec.name + " Floor", spec.floor["color"], sea)
    floor.follow_sun(mat, sun_link.linked_sun(scene))
    me.materials.append(mat)
    obj = bpy.data.objects.new(spec.name + " Floor", me)
    obj.location.z = -spec.floor["depth"]
    # Under the water, with the light from above, a flat floor shades nothing. As a shadow caster
    # reaching the horizon it cost EEVEE's sun shadow map half its time (tropical_shallows at
    # 160x90: 31 s against 15 s), for an image the same within 1e-4.
    obj.visible_shadow = False
    scene.collection.objects.link(obj)
    return obj


def _world(spec: SceneSpec):
    sky = spec.sky
    world = compat.new_world(spec.name + " Sky")
    nt = world.node_tree
    nt.nodes.clear()
    bg = new_node(nt, "ShaderNodeBackground")
    out = new_node(nt, "ShaderNodeOutputWorld")
    nt.links.new(bg.outputs["Background"], out.inputs["Surface"])
    bg.inputs["Strength"].default_value = sky["strength"]
    if sky["type"] == "COLOR":
        bg.inputs["Color"].default_value = (*sky["color"], 1.0)
        return world
    tex = new_node(nt, "ShaderNodeTexSky")
    compat.set_physical_sky(tex, sky["air_density"], sky["aerosol_density"])
    tex.sun_disc = False  # the sun lamp and the material's Eq. 5 highlight stand for it
    tex.sun_elevation = math.radians(max(spec.sun["elevation"], 0.0))
    tex.sun_rotation = math.radians(spec.sun["azimuth"] + 90.0)
    nt.links.new(tex.outputs["Color"], bg.inputs["Color"])
    if spec.sea_enabled and spec.sea.extent == "HORIZON":  # a patch leaves the world below in view
        sky_below.mirror_below_horizon(nt, tex, spec.shading["ior"])
    return world
