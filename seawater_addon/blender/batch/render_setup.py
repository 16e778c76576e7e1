# SPDX-License-Identifier: GPL-3.0-or-later
"""Render settings for the sea, in EEVEE (the real-time preview) and Cycles (the check)."""

from __future__ import annotations

from ..compat import EEVEE_ENGINE
from ..sea import camera_follow

ENGINE_IDS = {"EEVEE": EEVEE_ENGINE, "CYCLES": "CYCLES"}


def _eevee_ray_tracing(ee):
    ee.use_raytracing = True  # reflections and refraction through the surface
    ee.ray_tracing_method = "SCREEN"
    rt = ee.ray_tracing_options
    rt.resolution_scale = "1"
    # The precision sets how fast the tracer's steps grow: by 1 - 0.95 x it pixels a step (EEVEE's
    # raytrace sync). At 1.0 EEVEE met the sea's own far waves with reflected rays that in Cycles
    # meet the sky, and drew the middle distance dark; at 0 it meets fewer (measured, the reason
    # not pinned down: fig7a at 320x180 9.8 % of blocks apart from Cycles -> 4.2 %, deck 2.4 -> 1.3 %).
    rt.screen_trace_quality = 0.0
    rt.screen_trace_thickness = 2.0  # metres: refracted rays reach a floor a few metres down
    rt.trace_max_roughness = 0.5
    # Spatial reuse lends a pixel its neighbours' rays, which suits a lobe that changes slowly over
    # the screen; the sea's is a mirror whose normal changes every pixel, and the reuse smeared
    # what it reflects (Blender's startup cube: 3.3 % of blocks apart from Cycles, 1.7 % without).
    rt.denoise_spatial = False
    ee.use_shadows = True


def enable_preview(scene):
    """Turn on what EEVEE (the viewport's material preview too) needs to show the sea, when it
    is off; returns what was turned on, for the artist to read."""
    if scene.eevee.use_raytracing:
        return []
    _eevee_ray_tracing(scene.eevee)
    return ["EEVEE ray tracing (the sea's reflections and refraction)"]


def configure(
    scene, engine, samples=16, resolution=None, sun=None, file_format: str | None = "PNG", deterministic=False
):
    """Set what the sea needs and nothing else: engine, samples, ray tracing, shadows.

    ``resolution`` and ``file_format`` None leave the user's output settings alone.
    ``deterministic`` is the batch renderer's: Cycles on the CPU, seed 0, no adaptive sampling
    or denoising, so every process and farm worker writes the same bits. The panel's Cycles
    Check leaves those choices to the artist.
    """
    scene.render.engine = ENGINE_IDS[engine]
    if resolution is not None:
        scene.render.resolution_x, scene.render.resolution_y = resolution
        scene.render.resolution_percentage = 100
        # Seas size their triangles (horizon) and detail-map footprint in pixels of this render.
        camera_follow.follow(scene, None)
    if engine == "EEVEE":
        scene.eevee.taa_render_samples = samples
        _eevee_ray_tracing(scene.eevee)
    else:
        cy = scene.cycles
        cy.samples = samples
        if deterministic:
            cy.device = "CPU"
            cy.use_adaptive_sampling = False
            cy.use_denoising = False
            cy.seed = 0
        cy.max_bounces = 8
        cy.glossy_bounces = 4
        cy.transmission_bounces = 8
        cy.caustics_reflective = False
        # On: a floor under the water gets the sky through the surface only by a diffuse ray that
        # refracts there, which Cycles counts as a refractive caustic (with them off the floor got
        # no sky light at all: docs/light-model.md). The sun is kept out of such rays (follow_sun):
        # its light reaches the floor by shadow rays and the caustics texture.
        cy.caustics_refractive = True
    if sun is not None:
        # Soft shadows from the sun's angular size: EEVEE jitters the shadow map over the disc,
        # Cycles samples the disc.
        sun.data.use_shadow = True
        sun.data.use_shadow_jitter = sun.data.angle > 0
    if file_format is None:
        return
    img = scene.render.image_settings
    if file_format == "EXR":
        img.file_format = "OPEN_EXR"
        img.color_depth = "32"
        img.exr_codec = "ZIP"  # lossless, about half the size of uncompressed float on a rendered sea
    else:
        img.file_format = "PNG"
        img.color_mode = "RGB"
        img.color_depth = "8"
