# SPDX-License-Identifier: GPL-3.0-or-later
"""The normal-map generator as an operator (panel button)."""

import bpy
import numpy as np

from ...core.normalmap import TexGenSphereNormalMap
from ...core.params import ParameterError
from ..look import images, sphere
from . import ops_sea

IMAGE_NAME = "SeaWater Sphere Normal Map"


PANEL_OVERWRITE = "tick Overwrite"


def generate(resolution, bump_radius, size, path="", overwrite=False, pack=True, pixels=None):
    """Build the sphere-disc map; write it to ``path`` when given; return the bpy image."""
    gen = TexGenSphereNormalMap(resolution, bump_radius)
    if path:
        images.check_output(path, overwrite, "file", PANEL_OVERWRITE)
    pixels = gen.image(size, size) if pixels is None else pixels
    if path:
        images.write_image(path, pixels, overwrite=overwrite, label="file")
        return images.load_data_image(path, IMAGE_NAME, pack=pack)
    return images.data_image_from_pixels(IMAGE_NAME, pixels)


class SEAWATER_OT_generate_normal_map(bpy.types.Operator):
    """Generate the paper's sphere-disc normal map (TexGenSphereNormalMap)"""

    bl_idname = "seawater.generate_normal_map"
    bl_label = "Generate Normal Map"
    bl_options = {"REGISTER", "UNDO"}

    overwrite: bpy.props.BoolProperty(
        name="Overwrite", description="Replace an existing file (the panel's Overwrite sets it)", default=False
    )

    BAND = 256  # rows per modal step: progress moves and Esc is heard while a big map builds

    def _settings(self, context):
        s = context.scene.seawater
        if s.normal_map_path.startswith("//") and not bpy.data.filepath:
            # abspath would resolve it against the working directory of the process
            raise ParameterError("file: a path relative to the .blend (//) needs the .blend saved first")
        path = bpy.path.abspath(s.normal_map_path) if s.normal_map_path else ""
        self.overwrite = self.overwrite or s.normal_map_overwrite
        return s.normal_map_resolution, s.normal_map_bump_radius, s.normal_map_size, path

    def _finish(self, context, pixels=None):
        try:
            res, radius, size, path = self._settings(context)
            img = generate(res, radius, size, path, self.overwrite, pixels=pixels)
        except ParameterError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        w, h = img.size[:]  # pyright: ignore[reportIndexIssue]  the stubs' bpy_prop_array lacks __getitem__
        self.report({"INFO"}, f"Normal map {img.name} ({w}x{h})")
        return {"FINISHED"}

    def execute(self, context):  # scripts and background mode: all at once
        return self._finish(context)

    def invoke(self, context, event):
        try:
            res, radius, size, path = self._settings(context)
            self._gen = TexGenSphereNormalMap(res, radius)
            if path:
                images.check_output(path, self.overwrite, "file", PANEL_OVERWRITE)
        except ParameterError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        if size <= self.BAND:
            return self._finish(context)
        self._size, self._row = size, 0
        self._pixels = np.empty((size, size, 3), np.float32)
        wm = context.window_manager
        wm.progress_begin(0, size)
        self._timer = wm.event_timer_add(0.01, window=context.window)
        wm.modal_handler_add(self)
        return {"RUNNING_MODAL"}

    def modal(self, context, event):
        wm = context.window_manager
        if event.type == "ESC":
            self._end(wm)
            self.report({"WARNING"}, "Normal map cancelled; nothing was written")
            return {"CANCELLED"}
        if event.type != "TIMER":
            return {"PASS_THROUGH"}
        r1 = min(self._row + self.BAND, self._size)
        self._pixels[self._row : r1] = self._gen.rows(self._size, self._size, self._row, r1)
        self._row = r1
        wm.progress_update(r1)
        if r1 < self._size:
            return {"RUNNING_MODAL"}
        self._end(wm)
        return self._finish(context, self._pixels)

    def _end(self, wm):
        wm.event_timer_remove(self._timer)
        wm.progress_end()


class SEAWATER_OT_add_normal_map_sphere(bpy.types.Operator):
    """Add a sphere at the 3D cursor shaded with the panel's last generated normal map, made now if \
there is none (the paper's Figures 3-4); generating the map again updates the sphere"""

    bl_idname = "seawater.add_normal_map_sphere"
    bl_label = "Add Normal Map Sphere"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return ops_sea.can_add(cls, context, "a sphere")

    def execute(self, context):
        image = bpy.data.images.get((IMAGE_NAME, None))
        if image is None:  # no map yet: make one from the panel's settings, kept in the .blend
            s = context.scene.seawater  # pyright: ignore[reportAttributeAccessIssue]  registered by props
            try:
                image = generate(s.normal_map_resolution, s.normal_map_bump_radius, s.normal_map_size)
            except ParameterError as e:
                self.report({"ERROR"}, str(e))
                return {"CANCELLED"}
        settings = {"radius": 1.0, "location": context.scene.cursor.location.copy(), "color": (0.8, 0.8, 0.8)}
        obj = sphere.add_sphere(context.collection, settings, "SeaWater Normal Map Sphere", image=image)
        for o in context.selected_objects:
            o.select_set(False)
        obj.select_set(True)
        context.view_layer.objects.active = obj
        self.report({"INFO"}, f"Added {obj.name}, shaded with {image.name}")
        return {"FINISHED"}


classes = (SEAWATER_OT_generate_normal_map, SEAWATER_OT_add_normal_map_sphere)
