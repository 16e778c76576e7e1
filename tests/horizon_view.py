"""Which pixels of a camera look below the horizon, and which of them a render leaves empty
(the horizon sea's tests and the sample scenes')."""

import numpy as np


def below_horizon(camera, scene, w, h, margin_pixels=2.0):
    """(h, w) bool, rows from the bottom: the pixel centre's view ray dips below the spherical
    earth's horizon by more than ``margin_pixels`` pixels."""
    from mathutils import Vector

    from seawater_addon.core import lod

    depsgraph = scene.view_layers[0].depsgraph  # the camera's matrix, also in a scene just built
    depsgraph.update()
    world = np.array(camera.evaluated_get(depsgraph).matrix_world.to_3x3())
    tr, br, bl, tl = (np.array(Vector(v)) for v in camera.data.view_frame(scene=scene))
    u = ((np.arange(w) + 0.5) / w)[None, :, None]
    v = ((np.arange(h) + 0.5) / h)[:, None, None]
    local = (bl * (1 - u) + br * u) * (1 - v) + (tl * (1 - u) + tr * u) * v
    d = local @ world.T
    depression = -np.arcsin(d[..., 2] / np.linalg.norm(d, axis=-1))
    margin = margin_pixels * lod.pixel_angle(camera.data.angle, w, h)
    return depression > lod.horizon_dip(camera.location.z) + margin


def render_alpha(scene, w, h):
    """The scene's alpha at w x h from one Cycles sample with a transparent film, rows from the
    bottom; the scene's render settings are put back."""
    import bpy

    r = scene.render
    old = (r.engine, r.resolution_x, r.resolution_y, r.resolution_percentage, r.film_transparent, r.filepath)
    samples = scene.cycles.samples
    r.engine, r.resolution_x, r.resolution_y, r.resolution_percentage = "CYCLES", w, h, 100
    r.film_transparent = True
    scene.cycles.samples = 1
    fmt, mode = r.image_settings.file_format, r.image_settings.color_mode
    try:
        bpy.ops.render.render(scene=scene.name)
        path = bpy.app.tempdir + "horizon.exr"
        r.image_settings.file_format = "OPEN_EXR"
        r.image_settings.color_mode = "RGBA"
        bpy.data.images["Render Result"].save_render(path, scene=scene)
        saved = bpy.data.images.load(path)
        px = np.array(saved.pixels[:], np.float32).reshape(h, w, 4)
        bpy.data.images.remove(saved)
    finally:
        r.engine, r.resolution_x, r.resolution_y, r.resolution_percentage, r.film_transparent, r.filepath = old
        r.image_settings.file_format, r.image_settings.color_mode = fmt, mode
        scene.cycles.samples = samples
    return px[..., 3]


def missing_sea(scene, w=48, h=27, margin_pixels=2.0):
    """(pixels below the horizon, of them those the render leaves transparent)."""
    alpha = render_alpha(scene, w, h)
    below = below_horizon(scene.camera, scene, w, h, margin_pixels)
    return int(below.sum()), int((below & (alpha < 0.99)).sum())
