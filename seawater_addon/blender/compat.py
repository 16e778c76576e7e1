# SPDX-License-Identifier: GPL-3.0-or-later
"""Where the supported Blender versions (4.5 LTS, 5.0, 5.2 LTS) differ: the one place that knows.

Everything else in the add-on calls these and never looks at ``bpy.app.version``. Each entry
names the versions it covers; `make test-matrix` runs the suite on all three.
"""

import bpy

VERSION = bpy.app.version

# Geometry Nodes modifier inputs. 4.5 and 5.0 keep them as ID properties of the modifier
# (``mod["Socket_3"]``); 5.2 moved them into RNA (``mod.properties.inputs.Socket_3.value``)
# and refuses ID properties there. Detected by the feature, so a 5.1 goes whichever way it has.
_RNA_INPUTS = "properties" in bpy.types.NodesModifier.bl_rna.properties


def modifier_input(mod, identifier):
    """The value a Geometry Nodes modifier gives the group input ``identifier``."""
    if _RNA_INPUTS:
        return getattr(mod.properties.inputs, identifier).value
    return mod[identifier]


def set_modifier_input(mod, identifier, value):
    """Give the group input ``identifier`` of a Geometry Nodes modifier ``value``."""
    if _RNA_INPUTS:
        getattr(mod.properties.inputs, identifier).value = value
    else:
        mod[identifier] = value


def modifier_input_ui(mod, identifier):
    """(data, property) for ``layout.prop`` to draw the group input ``identifier`` of a modifier."""
    if _RNA_INPUTS:
        return getattr(mod.properties.inputs, identifier), "value"
    return mod, f'["{identifier}"]'


# EEVEE's engine id: 4.2-4.5 ship the rewrite as "BLENDER_EEVEE_NEXT"; 5.0 renamed it back.
EEVEE_ENGINE = "BLENDER_EEVEE_NEXT" if VERSION < (5, 0, 0) else "BLENDER_EEVEE"


# Node trees of new materials and worlds: 4.5 creates them only once ``use_nodes`` is set; 5.0
# made every material and world use nodes (``use_nodes`` is deprecated there and does nothing).
_NODES_ON_REQUEST = VERSION < (5, 0, 0)


def new_material(name):
    """A new material with its node tree (Principled BSDF -> Material Output)."""
    mat = bpy.data.materials.new(name)
    if _NODES_ON_REQUEST:
        mat.use_nodes = True
    return mat


def renders_nodes(world):
    """Whether ``world`` renders its node tree (4.5: only with ``use_nodes``; 5.0: always)."""
    return world.node_tree is not None and (world.use_nodes or not _NODES_ON_REQUEST)


def new_world(name):
    """A new world with its node tree (Background -> World Output)."""
    world = bpy.data.worlds.new(name)
    if _NODES_ON_REQUEST:
        world.use_nodes = True
    return world


# The physical sky. 5.0 added a multiple-scattering model (the closest to a real sky) and
# renamed Nishita's single-scattering one; 4.5 has only Nishita, with "dust" for aerosols.
_MULTIPLE_SCATTERING_SKY = VERSION >= (5, 0, 0)


def set_physical_sky(tex, air_density, aerosol_density):
    """Make a Sky Texture node the best physical sky this Blender has, with these densities."""
    tex.air_density = air_density
    if _MULTIPLE_SCATTERING_SKY:
        tex.sky_type = "MULTIPLE_SCATTERING"
        tex.aerosol_density = aerosol_density
    else:
        tex.sky_type = "NISHITA"
        tex.dust_density = aerosol_density


# Multilayer EXR (every pass in one file). 5.0 made it a media type of the EXR format; 4.5 has
# it as a file format of its own.
_MEDIA_TYPES = "media_type" in bpy.types.ImageFormatSettings.bl_rna.properties


def use_multilayer_exr(image_settings):
    """Write every render pass into one multilayer OpenEXR file."""
    if _MEDIA_TYPES:
        image_settings.media_type = "MULTI_LAYER_IMAGE"
    else:
        image_settings.file_format = "OPEN_EXR_MULTILAYER"
