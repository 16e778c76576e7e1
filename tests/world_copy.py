"""Worlds for the tests of the sea material's copy of the world (look/sky_below.py): a test HDRI
set up as artists do, and what the material shows of a world after the depsgraph handler ran."""

import math

import numpy as np

HDRI_ROTATION = 90.0  # degrees about Z: the HDRI's red side turns from +X to +Y


def write_hdri(path, width=128, height=64):
    """An equirectangular EXR whose radiance (behind a Background of strength 2) rises from 0.3 at
    the zenith to 1.2 at the horizon, red towards +X and blue towards -X (so that a copy without the
    world's rotation shows the sides swapped), a dark ground below the horizon. File order: the top
    row is the zenith; Blender's lookup is u = 0.5 - atan2(y, x) / 2 pi, v = 0.5 + elevation / pi."""
    from seawater_addon.blender.look import images

    rows, cols = np.mgrid[0:height, 0:width]
    elevation = (0.5 - (rows + 0.5) / height) * math.pi
    azimuth = (0.5 - (cols + 0.5) / width) * 2.0 * math.pi
    grey = np.where(elevation >= 0.0, 0.3 + 0.9 * (1.0 - np.sin(elevation)), 0.05)
    toward_x = np.cos(azimuth)
    red, blue = (grey * (1.0 + 0.6 * np.clip(side * toward_x, 0.0, 1.0)) for side in (1.0, -1.0))
    images.write_image(path, np.stack([red, grey, blue], -1) / 2.0, depth="float")  # [0, 1] in the file
    return path


def hdri_world(path, rotation=HDRI_ROTATION):
    """A world as an artist sets an HDRI up: Texture Coordinate (Generated) -> Mapping (rotated
    about Z) -> Environment Texture -> Background (strength 2). Returns (world, environment, mapping)."""
    import bpy

    from seawater_addon.blender import compat

    world = compat.new_world("HDRI " + path.stem)
    nt = world.node_tree
    coords = nt.nodes.new("ShaderNodeTexCoord")
    mapping = nt.nodes.new("ShaderNodeMapping")
    env = nt.nodes.new("ShaderNodeTexEnvironment")
    env.image = bpy.data.images.load(str(path), check_existing=True)
    nt.links.new(coords.outputs["Generated"], mapping.inputs["Vector"])
    nt.links.new(mapping.outputs["Vector"], env.inputs["Vector"])
    nt.links.new(env.outputs["Color"], nt.nodes["Background"].inputs["Color"])
    mapping.inputs["Rotation"].default_value = (0.0, 0.0, math.radians(rotation))
    nt.nodes["Background"].inputs["Strength"].default_value = 2.0
    return world, env, mapping


def shown_sky(material):
    """The material's copy of the world's sky once the depsgraph handler has run, or None; EEVEE's
    output draws it exactly when there is one."""
    import bpy

    from seawater_addon.blender.look import shading, sky_below

    bpy.context.view_layer.update()  # the depsgraph handler runs
    nt = material.node_tree
    sky = nt.nodes.get(sky_below.SKY)
    eevee = nt.nodes[shading.OUTPUTS["EEVEE"]].inputs["Surface"].links[0].from_node.name
    assert (eevee == sky_below.ADD) == (sky is not None)
    return sky
