# SPDX-License-Identifier: GPL-3.0-or-later
"""The normal-map generator as an operator (panel button)."""
from __future__ import annotations

import bpy

from ..core.normalmap import TexGenSphereNormalMap
from ..core.params import ParameterError
from . import images

IMAGE_NAME = "SeaWater Sphere Normal Map"


def generate(resolution, bump_radius, size, path="", overwrite=False, pack=True):
    """Build the sphere-disc map; write it to ``path`` when given; return the bpy image."""
    gen = TexGenSphereNormalMap(resolution, bump_radius)
    if path:
        images.check_output(path, overwrite, "file")
    pixels = gen.image(size, size)
    if path:
        images.write_image(path, pixels, overwrite=overwrite, label="file")
        return images.load_data_image(path, IMAGE_NAME, pack=pack)
    return images.data_image_from_pixels(IMAGE_NAME, pixels)


class SEAWATER_OT_generate_normal_map(bpy.types.Operator):
    """Generate the paper's sphere-disc normal map (TexGenSphereNormalMap)"""

    bl_idname = "seawater.generate_normal_map"
    bl_label = "Generate Normal Map"
    bl_options = {"REGISTER", "UNDO"}

    overwrite: bpy.props.BoolProperty(name="Overwrite", description="Replace an existing file", default=False)

    def execute(self, context):
        s = context.scene.seawater
        path = bpy.path.abspath(s.normal_map_path) if s.normal_map_path else ""
        try:
            img = generate(s.normal_map_resolution, s.normal_map_bump_radius, s.normal_map_size, path, self.overwrite)
        except ParameterError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        self.report({"INFO"}, f"Normal map {img.name} ({img.size[0]}x{img.size[1]})")
        return {"FINISHED"}


classes = (SEAWATER_OT_generate_normal_map,)
