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
from mathutils import Vector

from seawater_addon.blender import compat
from seawater_addon.blender.batch import session
from seawater_addon.blender.look import images
from seawater_addon.blender.sea import sea_object
from seawater_addon.core import caustics as C
from seawater_addon.core import waves as W
from seawater_addon.core.params import SeaParams

from .common import machine, write_json

TILE = 8.0  # metres: the sea patch; the camera sees its middle VIEW x VIEW
VIEW = 4.0
DEPTH = 2.5
SUN = np.array([0.25, 0.1, 1.0])
IOR = 1.333
PARAMS = SeaParams(
    extent="PATCH",
    size=TILE,
    resolution=321,
    waves=12,
    tile=True,
    max_wavelength=TILE,
    min_wavelength=0.6,
    wind_speed=6.0,
    seed=11,
)


def _material(name, build):
    m = compat.new_material(name)
    nt = m.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    nt.links.new(build(nt).outputs[0], out.inputs["Surface"])
    return m


def _glass(nt):
    g = nt.nodes.new("ShaderNodeBsdfGlass")  # Fresnel-weighted, like ours (MNEE takes its refraction)
    g.inputs["Roughness"].default_value = 0.0
    g.inputs["IOR"].default_value = IOR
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
    # MNEE needs room for its path (a diffuse bounce beyond the floor, the refraction) and
    # refractive caustics left unfiltered, else the caster's refraction closure is dropped.
    cy.max_bounces, cy.diffuse_bounces, cy.glossy_bounces, cy.transmission_bounces = 4, 2, 0, 2
    cy.caustics_reflective, cy.caustics_refractive = False, True
    scene.render.resolution_x = scene.render.resolution_y = pixels
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = False
    scene.view_settings.view_transform = "Standard"
    world = compat.new_world("black")
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.0
    scene.world = world

    sea = sea_object.create_sea(scene.collection, PARAMS, material=_material("glass", _glass))
    sea.cycles.is_caustics_caster = True
    sea.visible_shadow = True
    floor_me = bpy.data.meshes.new("floor")
    s = TILE
    floor_me.from_pydata([(-s, -s, 0), (s, -s, 0), (s, s, 0), (-s, s, 0)], [], [(0, 1, 2, 3)])
    floor = bpy.data.objects.new("floor", floor_me)
    floor.location.z = -DEPTH
    floor.data.materials.append(_material("white", _white))
    floor.cycles.is_caustics_receiver = True
    scene.collection.objects.link(floor)

    L = SUN / np.linalg.norm(SUN)
    light = bpy.data.lights.new("sun", "SUN")
    light.angle = math.radians(0.53)
    light.energy = 1.0
    light.cycles.is_caustics_light = True
    lo = bpy.data.objects.new("light", light)
    lo.rotation_euler = Vector(L).to_track_quat("Z", "Y").to_euler()  # the lamp shines along -Z
    lo.visible_transmission = False  # no path-traced caustics: the floor's light is MNEE's alone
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
    img = C.caustics(ws, TILE, W.sim_time(PARAMS, 1 / 24), SUN, DEPTH, size=size, chop=PARAMS.choppiness, ior=IOR)
    n = round(size * VIEW / TILE)
    lo = (size - n) // 2
    crop = img[lo : lo + n, lo : lo + n]
    f = n // pixels
    return crop.reshape(pixels, f, pixels, f).mean(axis=(1, 3))


def blocks(a, b):
    return a.reshape(a.shape[0] // b, b, a.shape[1] // b, b).mean(axis=(1, 3))


def compare(pixels=32, samples=256):
    """Cycles' MNEE floor and ours over the same view; returns the measured differences.

    Cycles does not scale radiance by n^2 when it refracts into the water (a renderer's usual
    convention: with the camera in air the 1/n^2 on the way out cancels it), so under water its
    floor reads 1/n^2 of the physical irradiance; ``cycles`` below is rescaled by n^2.
    """
    scene, sea = scene_setup(pixels, samples)
    tmp = Path(tempfile.mkdtemp())
    with_sea = render(scene, tmp / "sea.exr")
    sea.hide_render = True
    bare = render(scene, tmp / "bare.exr")
    bpy.ops.wm.read_homefile(use_empty=True)
    cycles = with_sea / bare.mean() * IOR**2
    our = ours(pixels)
    out = {
        "pixels": pixels,
        "samples": samples,
        "depth_m": DEPTH,
        "view_m": VIEW,
        "mean_cycles": float(cycles.mean()),
        "mean_ours": float(our.mean()),
        "contrast_ours": float(our.std() / our.mean()),
        "contrast_cycles": float(cycles.std() / cycles.mean()),
    }
    for b in (1, 4):
        c, o = blocks(cycles, b), blocks(our, b)
        out[f"corr_{b}"] = float(np.corrcoef(c.ravel(), o.ravel())[0, 1])
        out[f"rms_{b}"] = float(np.sqrt(np.mean((c - o) ** 2)))
    out["mean_ratio"] = out["mean_cycles"] / out["mean_ours"]
    return out, cycles, our


def markdown(r):
    return "\n".join(
        [
            "## Caustics against Cycles (MNEE)",
            "",
            f"A {VIEW:g} m square of floor {r['depth_m']:g} m under a tiled 12-wave sea, sun at "
            f"{math.degrees(math.acos(SUN[2] / np.linalg.norm(SUN))):.0f} degrees from the zenith (0.53 degrees wide), "
            "seen from under the water: Cycles' Manifold Next Event Estimation through the sea's own mesh (Glass, "
            f"IOR 1.333) at {r['pixels']}^2 pixels and {r['samples']} samples, against our caustics image resampled to "
            "the same pixels. "
            "Intensities are relative to the sun's irradiance on a horizontal plane; Cycles' is multiplied by n^2 "
            "(it does not raise radiance by n^2 on entering the water, which cancels for a camera in air).",
            "",
            "| mean (Cycles) | mean (ours) | ratio | correlation per pixel | per 4x4 block | RMS difference per pixel "
            "| contrast (std/mean) Cycles / ours |",
            "|---|---|---|---|---|---|---|",
            f"| {r['mean_cycles']:.3f} | {r['mean_ours']:.3f} | {r['mean_ratio']:.3f} | {r['corr_1']:.3f} | "
            f"{r['corr_4']:.3f} | {r['rms_1']:.3f} | {r['contrast_cycles']:.3f} / {r['contrast_ours']:.3f} |",
            "",
        ]
    )


def run(quick=False, out="out/bench"):
    r, _, _ = compare(*((32, 256) if quick else (64, 1024)))
    print(markdown(r))
    r["machine"] = machine()
    write_json(f"{out}/caustics_cycles.json", r)
    return r


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default="out/bench")
    a = ap.parse_args()
    run(a.quick, a.out)
