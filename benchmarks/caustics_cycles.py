"""Our caustics against Cycles' own (MNEE) on the same sea, floor and sun.

    .venv/bin/python -m benchmarks.caustics_cycles [--quick] [--out out/bench]

Cycles renders the floor seen from under the water (orthographic, straight down) lit by a
small distant light through a clear Glass surface (the sea's own evaluated mesh) with
Manifold Next Event Estimation; a second render without the sea gives the sun's irradiance
on the floor, so the ratio is the floor intensity relative to E L_z: our caustics' unit.
Both images are averaged over blocks before comparing, to tame the path tracer's noise.
"""
from __future__ import annotations

import argparse
import math
import tempfile
from pathlib import Path

import bpy
import numpy as np

from seawater_addon.blender import images, sea_object, session
from seawater_addon.core import caustics as C
from seawater_addon.core import waves as W
from seawater_addon.core.params import SeaParams

from .common import machine, write_json

TILE = 8.0  # metres: the sea patch; the camera sees its middle VIEW x VIEW
VIEW = 4.0
DEPTH = 2.5
SUN = np.array([0.25, 0.1, 1.0])
PARAMS = SeaParams(size=TILE, resolution=321, waves=12, tile=True, max_wavelength=TILE, min_wavelength=0.6,
                   wind_speed=6.0, seed=11)


def _material(name, build):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    nt = m.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    nt.links.new(build(nt).outputs[0], out.inputs["Surface"])
    return m


def _glass(nt):
    g = nt.nodes.new("ShaderNodeBsdfGlass")
    g.inputs["Roughness"].default_value = 0.0
    g.inputs["IOR"].default_value = 1.333
    g.inputs["Color"].default_value = (1, 1, 1, 1)
    return g


def _white(nt):
    d = nt.nodes.new("ShaderNodeBsdfDiffuse")
    d.inputs["Color"].default_value = (1, 1, 1, 1)
    return d


def scene_setup(pixels, samples):
    session.start()
    bpy.ops.wm.read_homefile(use_empty=True)
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    cy = scene.cycles
    cy.device, cy.samples, cy.seed = "CPU", samples, 0
    cy.use_adaptive_sampling = cy.use_denoising = False
    cy.max_bounces, cy.diffuse_bounces, cy.glossy_bounces, cy.transmission_bounces = 0, 0, 0, 0
    cy.caustics_reflective = cy.caustics_refractive = False  # only MNEE carries caustics
    scene.render.resolution_x = scene.render.resolution_y = pixels
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = False
    scene.view_settings.view_transform = "Standard"
    world = bpy.data.worlds.new("black")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.0
    scene.world = world

    sea = sea_object.create_sea(scene.collection, PARAMS, material=_material("glass", _glass))
    sea.is_caustics_caster = True
    sea.visible_shadow = True
    floor_me = bpy.data.meshes.new("floor")
    s = TILE
    floor_me.from_pydata([(-s, -s, 0), (s, -s, 0), (s, s, 0), (-s, s, 0)], [], [(0, 1, 2, 3)])
    floor = bpy.data.objects.new("floor", floor_me)
    floor.location.z = -DEPTH
    floor.data.materials.append(_material("white", _white))
    floor.is_caustics_receiver = True
    scene.collection.objects.link(floor)

    L = SUN / np.linalg.norm(SUN)
    light = bpy.data.lights.new("sun as a far point", "POINT")
    light.shadow_soft_size = 1.0  # 1 m at 2 km: a sun of 0.06 degrees
    light.energy = 4 * math.pi * 2000.0**2  # irradiance ~1 W/m^2 at 2 km
    light.cycles.is_caustics_light = True
    lo = bpy.data.objects.new("light", light)
    lo.location = tuple(2000.0 * L)
    scene.collection.objects.link(lo)

    cam = bpy.data.cameras.new("cam")
    cam.type = "ORTHO"
    cam.ortho_scale = VIEW
    co = bpy.data.objects.new("cam", cam)
    co.location = (0.0, 0.0, -DEPTH + 0.5)  # under the surface: camera rays never cross it
    scene.collection.objects.link(co)
    scene.camera = co
    return scene, sea


def render(scene, path):
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.filepath = str(path)
    bpy.ops.render.render(write_still=True)
    px = images.read_image(path)[..., 0]
    return px[::-1]  # rows along +y, like the caustics image


def ours(pixels):
    """Our floor intensity over the camera's view, resampled to its pixels."""
    ws = W.as_stored(W.make_waves(PARAMS))
    size = 1024
    img = C.caustics(ws, TILE, W.sim_time(PARAMS, 1 / 24), SUN, DEPTH, size=size, chop=PARAMS.choppiness)
    n = int(round(size * VIEW / TILE))
    lo = (size - n) // 2
    crop = img[lo : lo + n, lo : lo + n]
    f = n // pixels
    return crop.reshape(pixels, f, pixels, f).mean(axis=(1, 3))


def blocks(a, b):
    return a.reshape(a.shape[0] // b, b, a.shape[1] // b, b).mean(axis=(1, 3))


def run(quick=False, out="out/bench"):
    pixels, samples = (32, 256) if quick else (64, 1024)
    scene, sea = scene_setup(pixels, samples)
    tmp = Path(tempfile.mkdtemp())
    import time
    t0 = time.perf_counter()
    with_sea = render(scene, tmp / "sea.exr")
    t1 = time.perf_counter()
    sea.hide_render = True
    bare = render(scene, tmp / "bare.exr")
    cycles = with_sea / bare.mean()
    our = ours(pixels)
    res = {}
    for b in (1, 4, 8):
        c, o = blocks(cycles, b), blocks(our, b)
        res[b] = {"mean_cycles": float(c.mean()), "mean_ours": float(o.mean()),
                  "corr": float(np.corrcoef(c.ravel(), o.ravel())[0, 1]),
                  "rms": float(np.sqrt(np.mean((c - o) ** 2))), "std_ours": float(o.std())}
        print(b, res[b])
    print("render s", t1 - t0)
    np.save(tmp / "c.npy", cycles); np.save(tmp / "o.npy", our)
    print(tmp)
    return res


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default="out/bench")
    a = ap.parse_args()
    run(a.quick, a.out)
