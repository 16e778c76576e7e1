# SPDX-License-Identifier: GPL-3.0-or-later
"""Render settings for the sea, in EEVEE (the real-time preview) and Cycles (the check)."""

from __future__ import annotations

from .compat import EEVEE_ENGINE

ENGINE_IDS = {"EEVEE": EEVEE_ENGINE, "CYCLES": "CYCLES"}


def configure(scene, engine, samples=16, resolution=None, sun=None, file_format: str | None = "PNG"):
    """Set what the sea needs and nothing else: engine, samples, ray tracing, shadows.

    ``resolution`` and ``file_format`` None leave the user's output settings alone.
    """
    scene.render.engine = ENGINE_IDS[engine]
    if resolution is not None:
        scene.render.resolution_x, scene.render.resolution_y = resolution
        scene.render.resolution_percentage = 100
    if engine == "EEVEE":
        ee = scene.eevee
        ee.taa_render_samples = samples
        ee.use_raytracing = True  # reflections and refraction through the surface
        ee.ray_tracing_method = "SCREEN"
        rt = ee.ray_tracing_options
        rt.resolution_scale = "1"
        rt.screen_trace_quality = 1.0
        rt.screen_trace_thickness = 2.0  # metres: refracted rays reach a floor a few metres down
        rt.trace_max_roughness = 0.5
        ee.use_shadows = True
    else:
        cy = scene.cycles
        cy.device = "CPU"
        cy.samples = samples
        cy.use_adaptive_sampling = False
        cy.use_denoising = False
        cy.max_bounces = 8
        cy.glossy_bounces = 4
        cy.transmission_bounces = 8
        cy.caustics_reflective = False
        cy.caustics_refractive = False
        cy.seed = 0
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
    else:
        img.file_format = "PNG"
        img.color_mode = "RGB"
        img.color_depth = "8"
