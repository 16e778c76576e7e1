# SPDX-License-Identifier: GPL-3.0-or-later
"""Image files through the OpenImageIO that Blender bundles, and bpy.data images.

Files are written to a temporary name beside the target and renamed, so a reader never
sees half an image, and an existing file is only replaced when the caller says so.
"""

from __future__ import annotations

import os
from pathlib import Path

import bpy
import numpy as np

from ...core.frames import check_writable, partial_path
from ...core.params import ParameterError

FORMATS = {  # suffix -> {depth name: OIIO type}
    ".png": {"8": "uint8", "16": "uint16"},
    ".exr": {"half": "half", "float": "float"},
}
DEFAULT_DEPTH = {".png": "16", ".exr": "half"}


def oiio():
    bpy.utils.expose_bundled_modules()
    import OpenImageIO  # pyright: ignore[reportMissingImports]  Blender's bundled copy, exposed just above

    return OpenImageIO


def check_output(path, overwrite=False, label="output", to_overwrite="pass --overwrite"):
    """Fail early, naming ``label``, when ``path`` cannot or may not be written; the message
    says how to overwrite in the caller's words (a flag, a checkbox)."""
    path = Path(path)
    if path.suffix.lower() not in FORMATS:
        raise ParameterError(f"{label}: expected a .png or .exr file, got {str(path)!r}")
    if path.exists() and not overwrite:
        raise ParameterError(f"{label}: {path} exists; {to_overwrite} to replace it")
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir():
        raise ParameterError(f"{label}: folder {parent} does not exist")
    check_writable(parent, label)
    return path


def write_image(path, pixels, depth=None, overwrite=False, label="output"):
    """Write an (H, W, C) float array in [0, 1] (file order) as PNG or EXR, tagged data."""
    path = check_output(path, overwrite, label)
    suffix = path.suffix.lower()
    depth = depth or DEFAULT_DEPTH[suffix]
    if depth not in FORMATS[suffix]:
        raise ParameterError(f"depth: expected one of {', '.join(FORMATS[suffix])} for {suffix}, got {depth!r}")
    OpenImageIO = oiio()
    pixels = np.ascontiguousarray(pixels, np.float32)
    h, w, c = pixels.shape
    spec = OpenImageIO.ImageSpec(w, h, c, FORMATS[suffix][depth])
    spec.attribute("oiio:ColorSpace", "Non-Color")
    if suffix == ".exr":
        spec.attribute("compression", "zip")
    tmp = partial_path(path)
    out = OpenImageIO.ImageOutput.create(str(tmp))
    if out is None or not out.open(str(tmp), spec):
        raise ParameterError(f"{label}: cannot write {path}: {OpenImageIO.geterror()}")
    try:
        ok = out.write_image(pixels)
    finally:
        out.close()
    problem = None if ok else out.geterror() or "OpenImageIO reported a failed write"
    problem = problem or flush_and_check(tmp, w, h, suffix[1:])
    if problem:
        tmp.unlink(missing_ok=True)
        raise ParameterError(f"{label}: writing {path} failed: {problem}")
    os.replace(tmp, path)
    return path


FILE_FORMATS = {"png": "png", "exr": "openexr"}  # our format names -> OpenImageIO's


def _one_line(text, fallback):
    return " ".join(str(text).split()) or fallback


def image_problem(path, width, height, fmt):
    """Why ``path`` is not a complete ``width`` x ``height`` image in ``fmt`` ("png"/"exr"), or None.

    The whole image is decoded: a file cut short by a full disk or a file-size limit keeps a
    valid header, and only its pixels show the cut."""
    path = Path(path)
    if not path.is_file():
        return "not a file"
    OpenImageIO = oiio()
    inp = OpenImageIO.ImageInput.open(str(path))
    if inp is None:
        return f"not an image ({_one_line(OpenImageIO.geterror(), 'unreadable')})"
    try:
        spec = inp.spec()
        if inp.format_name() != FILE_FORMATS[fmt.lower()]:
            return f"a {inp.format_name()} file, not {fmt.upper()}"
        if (spec.width, spec.height) != (width, height):
            return f"{spec.width}x{spec.height}, not {width}x{height}"
        if inp.read_image("float") is None:
            return f"incomplete ({_one_line(inp.geterror(), 'its pixels cannot be read')})"
    finally:
        inp.close()
    return None


def flush_and_check(path, width, height, fmt):
    """Push a just-written file to the disk, then re-open and check it (image_problem)."""
    try:
        fd = os.open(path, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
    except OSError as e:
        return f"cannot flush it ({e.strerror or e})"
    return image_problem(path, width, height, fmt)


def read_image(path):
    """(H, W, C) float32 pixels of an image file, in file order."""
    OpenImageIO = oiio()
    inp = OpenImageIO.ImageInput.open(str(path))
    if inp is None:
        raise ParameterError(f"image: cannot read {path}: {OpenImageIO.geterror()}")
    try:
        return np.asarray(inp.read_image("float"), np.float32)
    finally:
        inp.close()


def load_data_image(path, name=None, pack=False):
    """Load (or reload) an image file into bpy.data as non-colour data."""
    path = Path(path)
    if not path.is_file():
        raise ParameterError(f"image: {path} does not exist")
    img = bpy.data.images.get((name, None)) if name else None
    if img is not None:  # the same image, pointed at the new file: no "name.001"
        img.source, img.filepath = "FILE", str(path)
    else:
        img = bpy.data.images.load(str(path), check_existing=True)
        if name:
            img.name = name
    img.reload()
    mark_non_color(img)
    if pack:
        img.pack()
    return img


def mark_non_color(img):
    """Data, not colour: no view transform on normals, caustics and masks."""
    # The stubs type the name as the default config's enum, which spells "Non-Color" otherwise.
    img.colorspace_settings.name = "Non-Color"  # pyright: ignore[reportAttributeAccessIssue]


def data_image_from_pixels(name, pixels):
    """A packed-in-memory bpy image (non-colour float) from (H, W, 3) pixels in file order."""
    h, w, _ = pixels.shape
    img = bpy.data.images.get((name, None))  # never a library's image
    if img is None:
        img = bpy.data.images.new(name, w, h, alpha=False, float_buffer=True, is_data=True)
    mark_non_color(img)  # before the size and pixels: setting it reloads the packed buffer
    if tuple(img.size[:]) != (w, h):  # pyright: ignore[reportIndexIssue]  the stubs' bpy_prop_array lacks __getitem__
        img.scale(w, h)  # resized in place: the textures using it keep it
    rgba = np.ones((h, w, 4), np.float32)
    rgba[..., :3] = pixels[::-1]  # Blender stores rows bottom-up
    # Any buffer will do, not only a Sequence; the 4.5 and 5.0 stubs type pixels as a float.
    img.pixels.foreach_set(rgba.ravel())  # pyright: ignore[reportArgumentType, reportAttributeAccessIssue]
    img.update()
    img.file_format = "OPEN_EXR"  # packed losslessly as float (PNG would quantise to 8 bits)
    img.pack()
    return img
