# SPDX-License-Identifier: GPL-3.0-or-later
"""The sea material: the "SeaWater Surface" group fed by the geometry, a detail normal map
and the sun (through drivers, so moving the sun moves the highlight without Python)."""

from __future__ import annotations

import hashlib
import math

import bpy
import numpy as np

from ...core import detail_layers, normalmap, sea_state, spectra
from ...core import waves as W
from ...core.params import SHADING_SPECS, SeaParams, defaults
from ...node_library import node_groups
from .. import compat
from . import far_shading, images
from .node_build import new_node

surface = node_groups.surface
input_socket, output_socket = node_groups.expr.input_socket, node_groups.expr.output_socket
MATERIAL = "SeaWater"
GROUP_NODE = "SeaWater Surface"
DETAIL_IMAGE = "SeaWater Detail Normals"
# One output per engine: EEVEE absorbs at the surface, Cycles in a volume along the real path.
OUTPUTS = {"EEVEE": "SeaWater Output EEVEE", "CYCLES": "SeaWater Output Cycles"}
SKY_BELOW = "SeaWater Sky Below Add"  # EEVEE's sky from under the water (look/sky_below.py)

# shading setting -> surface group input
_SOCKETS = {
    "ior": "IOR",
    "roughness": "Roughness",
    "ks": "Ks",
    "water_color": "Water Color",
    "absorption": "Absorption",
    "floor_depth": "Floor Depth",
    "reflection": "Reflection",
    "refraction": "Refraction",
    "specular": "Specular",
    "normal_map": "Use Normal Map",
    "foam": "Foam",
}


def surface_node(material):
    return material.node_tree.nodes.get(GROUP_NODE) if material and material.node_tree else None


def surface_lost(material) -> bool:
    """A sea material whose surface node has lost its group, and with it its sockets, their values
    and links. Blender 5.2's undo does this now and then (derive.on_undo); nothing else should."""
    node = surface_node(material)
    return node is not None and node.bl_idname == "ShaderNodeGroup" and node.node_tree is None


PASS_PREFIX = "seawater_"


def add_passes(material, view_layer):
    """Write the light model's terms (F, D, G, specular, R, T) as AOV passes of ``view_layer``."""
    nt = material.node_tree
    group = surface_node(material)
    for i, (name, kind) in enumerate(surface.PASSES):
        aov_name = PASS_PREFIX + name
        if aov_name not in view_layer.aovs:
            aov = view_layer.aovs.add()
            aov.name = aov_name
            aov.type = "VALUE" if kind == "FLOAT" else "COLOR"
        node = new_node(nt, "ShaderNodeOutputAOV")
        node.aov_name = aov_name
        node.location = (700, -400 - 120 * i)
        nt.links.new(group.outputs[name], node.inputs["Value" if kind == "FLOAT" else "Color"])


def set_debug(material, channel=None):
    """Show one term of the light model (a key of node_groups.surface.DEBUG) or the shader."""
    surface_node(material).inputs["Debug"].default_value = surface.DEBUG[channel] if channel else 0
    material["seawater_debug"] = channel or ""
    wire_outputs(material)


def wire_outputs(material):
    """Feed each engine's output: the debug emission, or the shader (and in Cycles the volume).
    EEVEE's is the sky from below's sum where the material has one (look/sky_below.py)."""
    nt = material.node_tree
    group = surface_node(material)
    debug = bool(material.get("seawater_debug"))
    volume = bool(material.get("seawater_volume", True))
    sky_below = nt.nodes.get(SKY_BELOW)
    for engine, name in OUTPUTS.items():
        out = nt.nodes[name]
        through_volume = engine == "CYCLES" and volume and not debug
        shader = "Debug" if debug else "Shader Through Volume" if through_volume else "Shader"
        if engine == "EEVEE" and sky_below is not None and not debug:
            _link(nt, sky_below.outputs["Shader"], out.inputs["Surface"])
        else:
            _link(nt, group.outputs[shader], out.inputs["Surface"])
        for link in list(out.inputs["Volume"].links):
            nt.links.remove(link)
        if through_volume:
            _link(nt, group.outputs["Volume"], out.inputs["Volume"])


def apply_shading(material, shading: dict, only=None):
    """Set the surface group's inputs from shading values (all, or the keys in ``only``)."""
    node = surface_node(material)
    for key, socket in _SOCKETS.items():
        if only is not None and key not in only:
            continue
        v = shading[key]
        if socket in ("Water Color",):
            v = (*v, 1.0)
        setting_socket(node, socket).default_value = v if isinstance(v, tuple) else float(v)
    if only is None or "volume" in only:
        material["seawater_volume"] = bool(shading["volume"])
        wire_outputs(material)
    lost = material.node_tree.nodes.get(LOST_SLOPE)  # a material made before it draws none
    if (only is None or "far_waves" in only) and not shading["far_waves"] and lost is not None:
        far_shading.remove(material, node, lost.outputs["Fac"])
    nmap = material.node_tree.nodes.get("Detail Normal Map")
    if nmap is not None and (only is None or "normal_map_strength" in only):
        nmap.inputs["Strength"].default_value = shading["normal_map_strength"]
        if SLOPES in material:
            _apply_slopes(material)
    link_floor_hit(material)


MAP_SWITCH = "SeaWater Use Normal Map"  # a Value node: the surface's and the floor hit's Use Normal Map


def setting_socket(group, name):
    """Where the surface group ``group``'s setting ``name`` is edited (panel, presets): its input,
    or the Value node feeding it (MAP_SWITCH, which a floor hit reads too)."""
    socket = group.inputs[name]
    if socket.is_linked and socket.links[0].from_node.bl_idname == "ShaderNodeValue":
        return socket.links[0].from_node.outputs["Value"]
    return socket


def link_floor_hit(material):
    """Feed the material's floor hit (look/floor.show_floor) what the surface group's normal is
    made of (node_groups.surface.NORMAL_INPUTS): EEVEE's floor is then refracted by the normal
    Cycles' rays leave by. Use Normal Map moves to a Value node both read (a driver from one
    node of the tree to another is a dependency cycle). Called wherever those inputs change."""
    nt = material.node_tree
    hit, group = nt.nodes.get(node_groups.floor.HIT_NAME), surface_node(material)
    if hit is None or group is None or "Use Normal Map" not in hit.inputs:
        return
    use_map = group.inputs["Use Normal Map"]
    if not use_map.is_linked:
        switch = new_node(nt, "ShaderNodeValue")
        switch.name = switch.label = MAP_SWITCH
        switch.outputs["Value"].default_value = use_map.default_value
        switch.location = (hit.location.x - 250, hit.location.y + 150)
        _link(nt, switch.outputs["Value"], use_map)
    for name in node_groups.surface.NORMAL_INPUTS:
        source, target = group.inputs[name], hit.inputs[name]
        want = source.links[0].from_socket if source.is_linked else None
        have = target.links[0].from_socket if target.is_linked else None
        if have != want:  # relinking on every derive would recompile the material each edit
            for link in list(target.links):
                nt.links.remove(link)
            if want is not None:
                _link(nt, want, target)
        if want is None:
            target.default_value = source.default_value


def detail_image(sea: SeaParams, shading: dict, name=DETAIL_IMAGE):
    """The sea-detail normal map: the spectrum's waves shorter than the geometry's."""
    k_min = 2.0 * np.pi / sea.shortest_geometry_wavelength  # the map starts where the grid stops
    pixels = normalmap.detail_normal_map(
        shading["detail_size"],
        shading["detail_tile"],
        lambda w: spectra.spectrum(sea, w),
        k_min,
        math.radians(sea.wind_direction),
        sea.spreading,
        sea.seed,
        sea.depth,
    )
    img = images.data_image_from_pixels(name, pixels)
    img[MAP_KEY] = detail_layers.map_key(sea, shading["detail_tile"], shading["detail_size"])
    return img


MAP_KEY = "seawater_map_key"  # on a detail map: what its pixels were made from
DETAIL_TILE, DETAIL_SIZE = "seawater_detail_tile", "seawater_detail_size"  # on a sea material
FRAME_RATE = "seawater_frame_rate"  # on a sea material: the rate its detail scroll was derived for
SLOPES = "seawater_slopes"  # on a sea material: (Cox-Munk total, geometry, map band) mean-square slopes
LOST_SLOPE = "SeaWater Lost Slope"  # the Attribute node of the geometry's lost slope
OBJECT_PATH = "SeaWater Object Path"  # the Attribute node of the path to an object in the water
DETAIL_GAIN = "SeaWater Detail Gain"  # the Value node scaling the detail map's slopes
FLAT_NORMAL = (0.5, 0.5, 1.0)  # the up normal (0, 0, 1) encoded as a colour


def derive_material(material, sea: SeaParams, scene):
    """Everything of a sea material that follows from the sea's settings: the detail map (made
    again only when its inputs changed), its layers' tiling and scroll, the foam patches' scale.
    Called when the material is made and on every edit of the sea (derive.update_sea)."""
    nt = material.node_tree
    tile, size = material[DETAIL_TILE], material[DETAIL_SIZE]
    texs = detail_textures(nt)
    key = detail_layers.map_key(sea, tile, size)
    if texs[0].image is None or texs[0].image.get(MAP_KEY) != key:
        # Seas with the same spectrum share one map; another spectrum gets its own.
        name = f"{DETAIL_IMAGE} {hashlib.sha1(key.encode()).hexdigest()[:8]}"
        img = bpy.data.images.get((name, None))
        if img is None or img.get(MAP_KEY) != key:
            img = detail_image(sea, {"detail_tile": tile, "detail_size": size}, name=name)
        for tex in texs:
            tex.image = img
    _set_tap_sizes(nt, texs[0].image)
    for i, layer in enumerate(detail_layers.detail_layers(sea, tile)):
        mapping = nt.nodes[f"Detail Layer {i}"]
        mapping.inputs["Scale"].default_value = (layer.tiles, layer.tiles, 1.0)
        loc = mapping.inputs["Location"]
        loc.driver_remove("default_value")
        for axis, rate in enumerate(layer.uv_per_second):
            _time_driver(loc, axis, -rate, sea, scene)
    if material.get(far_shading.FAR):
        far_shading.derive(
            material,
            sea,
            nt.nodes[GROUP_NODE],
            nt.nodes[LOST_SLOPE].outputs["Fac"],
            lambda socket, index, rate: _time_driver(socket, index, rate, sea, scene),
        )
    nt.nodes[FOAM_TEXTURE].inputs["Scale"].default_value = sea.size / FOAM_TEXTURE_SIZE
    group = nt.nodes[GROUP_NODE]
    if "Sea Depth" in group.inputs:  # a Floor Depth of 0 puts the floor at the sea's depth
        group.inputs["Sea Depth"].default_value = sea.depth
    s = sea_state.slopes(sea, W.make_waves_cached(sea), tile, size)
    material[SLOPES] = (s.total, s.geometry, s.map_band)
    _apply_slopes(material)
    material[FRAME_RATE] = frame_rate(scene)
    link_floor_hit(material)  # the far waves' block may be new


DETAIL_TAPS = "Detail Taps {}"  # the group node giving layer i's four texel centres
DETAIL_BLEND = "Detail Bilinear {}"


def detail_textures(nt):
    """The Image Texture nodes that read the detail map (four per layer; one in older materials)."""
    return [n for n in nt.nodes if n.bl_idname == "ShaderNodeTexImage" and n.name.startswith("Detail Texture ")]


def _detail_lookup(nt, i, vector, location):
    """Layer ``i``'s detail map read at ``vector`` by :func:`bilinear_lookup`, so EEVEE keeps the
    slope variance of a minified map as Cycles does. Returns the colour socket; the taps' Size
    and the textures' image are set by derive_material."""
    return bilinear_lookup(nt, vector, location, DETAIL_TAPS.format(i), DETAIL_BLEND.format(i), f"Detail Texture {i}")


def bilinear_lookup(nt, vector, location, taps_name, blend_name, texture_name, image=None):
    """An image read at ``vector`` by four Closest lookups blended bilinearly
    (node_groups.texel_taps): Cycles' Linear lookup, and no mip level in EEVEE, whose samples,
    jittered over the pixel, then average what Cycles' samples average. The textures are
    ``texture_name`` and ``texture_name`` + " " + the tap's name. Returns the colour socket."""
    x, y = location
    taps = new_node(nt, "ShaderNodeGroup")
    taps.node_tree = node_groups.texel_taps.texel_taps.ensure()
    taps.name = taps.label = taps_name
    taps.location = (x, y)
    if image is not None:
        taps.inputs["Size"].default_value = float(image.size[0])
    blend = new_node(nt, "ShaderNodeGroup")
    blend.node_tree = node_groups.texel_taps.bilinear.ensure()
    blend.name = blend.label = blend_name
    blend.location = (x + 400, y)
    _link(nt, vector, taps.inputs["Vector"])
    for k, tap in enumerate(node_groups.texel_taps.TAPS):
        tex = new_node(nt, "ShaderNodeTexImage")
        tex.name = texture_name if k == 0 else f"{texture_name} {tap}"
        tex.interpolation = "Closest"
        tex.extension = "REPEAT"
        tex.image = image
        tex.location = (x + 200, y - 60 * k)
        tex.hide = True
        _link(nt, taps.outputs[tap], tex.inputs["Vector"])
        _link(nt, tex.outputs["Color"], blend.inputs[tap])
    _link(nt, taps.outputs["Weights"], blend.inputs["Weights"])
    return blend.outputs["Color"]


def upgrade_detail_taps(nt):
    """Materials made before read each layer with one Linear lookup, which EEVEE mipmaps: they get
    the four Closest taps new ones have (same links, same image)."""
    for i in range(len(detail_layers.LAYERS)):
        old = nt.nodes.get(f"Detail Texture {i}")
        if old is None or nt.nodes.get(DETAIL_TAPS.format(i)) is not None or not old.inputs["Vector"].is_linked:
            continue
        source = old.inputs["Vector"].links[0].from_socket
        targets = [link.to_socket for link in old.outputs["Color"].links]
        image, location = old.image, tuple(old.location)
        nt.nodes.remove(old)
        color = _detail_lookup(nt, i, source, location)
        for tex in detail_textures(nt):
            tex.image = image
        for target in targets:
            _link(nt, color, target)
    texs = detail_textures(nt)
    if texs:  # an artist may have taken the map out
        _set_tap_sizes(nt, texs[0].image)


def _set_tap_sizes(nt, image):
    """The texel taps' Size: the detail map's texels a side."""
    for i in range(len(detail_layers.LAYERS)):
        taps = nt.nodes.get(DETAIL_TAPS.format(i))
        if taps is not None and image is not None:  # no taps: made before them (upgrade_detail_taps)
            taps.inputs["Size"].default_value = float(image.size[0])


def link_object_path(nt):
    """The surface reads the sea's ATTR_OBJECT_PATH (node_groups.sea: In Water). Idempotent: a
    material made before it gets the node on the next derive; without it the input stays 0."""
    group = nt.nodes[GROUP_NODE]
    if "Object Path" not in group.inputs or group.inputs["Object Path"].is_linked:
        return
    node = nt.nodes.get(OBJECT_PATH) or new_node(nt, "ShaderNodeAttribute")
    node.name = node.label = OBJECT_PATH
    node.attribute_name = node_groups.sea.ATTR_OBJECT_PATH
    node.location = (-200, -600)
    _link(nt, node.outputs["Vector"], group.inputs["Object Path"])


def upgrade_detail_lost(nt):
    """Materials made before every sea had a "detail lost": materials from before the horizon sea
    get the attribute (so their map fades with distance as new ones do); those that scaled the
    map's UVs by 1 - lost hold them only where all of the map is lost, as new ones do."""
    group = nt.nodes[GROUP_NODE]
    if not group.inputs["Detail Lost"].is_linked:
        lost = new_node(nt, "ShaderNodeAttribute")
        lost.attribute_name = node_groups.sea.ATTR_DETAIL_LOST
        lost.location = (-1100, 0)
        _link(nt, lost.outputs["Fac"], group.inputs["Detail Lost"])
    for link in list(nt.links):
        source, node = link.from_node, link.to_node
        if (
            source.bl_idname == "ShaderNodeAttribute"
            and source.attribute_name == node_groups.sea.ATTR_DETAIL_LOST
            and node.bl_idname == "ShaderNodeMath"
            and node.operation == "SUBTRACT"
        ):
            nt.links.remove(link)
            node.operation = "LESS_THAN"
            nt.links.new(source.outputs["Fac"], node.inputs[0])
            node.inputs[1].default_value = 0.999


def _apply_slopes(material):
    """Share the sea's slopes (material[SLOPES]) among the detail map, at the artist's strength,
    and the automatic roughness (core.sea_state.split_slopes)."""
    nt = material.node_tree
    gain, group = nt.nodes.get(DETAIL_GAIN), nt.nodes[GROUP_NODE]
    strength = nt.nodes["Detail Normal Map"].inputs["Strength"].default_value
    if gain is None:  # a material made before the gain: its averaged layers draw half the variance
        strength /= math.sqrt(len(detail_layers.LAYERS))
    total, geometry, band = material[SLOPES]
    s = sea_state.split_slopes(total, geometry, band, strength)
    if gain is not None:
        gain.outputs["Value"].default_value = s.map_gain
    group.inputs["Auto Slope Variance"].default_value = s.beckmann
    group.inputs["Detail Slope Variance"].default_value = s.map


def _link(nt, a, b):
    nt.links.new(a, b)


FOAM_TEXTURE = "SeaWater Foam Texture"
FOAM_TEXTURE_SIZE = 1.5  # metres: the bubble patches' size
FOAM_TEXTURE_CONTRAST = 0.7  # 0: flat foam; 1: the thinnest patches vanish


def _foam_texture(nt, amount):
    """The foam coverage broken into patches: amount x (1 - contrast (1 - noise)), the noise in
    UV space (it rides on the displaced surface, like the foam) at FOAM_TEXTURE_SIZE metres."""
    uv = new_node(nt, "ShaderNodeUVMap")
    uv.uv_map = node_groups.sea.UV_MAP
    uv.location = (-700, -450)
    noise = new_node(nt, "ShaderNodeTexNoise")
    noise.name = noise.label = FOAM_TEXTURE
    noise.location = (-500, -450)
    # its Scale (patches of FOAM_TEXTURE_SIZE metres over the sea) is set by derive_material
    noise.inputs["Detail"].default_value = 6.0
    noise.inputs["Roughness"].default_value = 0.6
    _link(nt, uv.outputs["UV"], noise.inputs["Vector"])
    patches = new_node(nt, "ShaderNodeMapRange")  # noise 0.3..0.7 -> 1 - contrast .. 1
    patches.location = (-300, -450)
    patches.clamp = True
    patches.inputs["From Min"].default_value = 0.3
    patches.inputs["From Max"].default_value = 0.7
    patches.inputs["To Min"].default_value = 1.0 - FOAM_TEXTURE_CONTRAST
    patches.inputs["To Max"].default_value = 1.0
    _link(nt, noise.outputs["Fac"], patches.inputs["Value"])
    textured = new_node(nt, "ShaderNodeMath")
    textured.operation = "MULTIPLY"
    textured.location = (-100, -350)
    _link(nt, amount, input_socket(textured, "Value"))
    _link(nt, patches.outputs["Result"], input_socket(textured, "Value_001"))
    return textured.outputs["Value"]


BOTTOM_MATERIAL = "SeaWater Sea Bottom"


def bottom_material():
    """The black material of the quad closing the water under every sea (node_groups.sea._bottom):
    an emission of nothing, so a ray that reaches the bottom ends there in both engines."""
    mat = bpy.data.materials.get(BOTTOM_MATERIAL)
    if mat is None:
        mat = compat.new_material(BOTTOM_MATERIAL)
        nt = mat.node_tree
        nt.nodes.clear()
        black = new_node(nt, "ShaderNodeEmission")
        black.inputs["Color"].default_value = (0.0, 0.0, 0.0, 1.0)
        out = new_node(nt, "ShaderNodeOutputMaterial")
        _link(nt, black.outputs["Emission"], out.inputs["Surface"])
    return mat


def sea_material(sea: SeaParams | None = None, shading: dict | None = None, sun=None, name=MATERIAL, scene=None):
    """A new sea material; ``sun`` (a sun light object) drives the highlight when given."""
    sea = sea or SeaParams()
    shading = {**defaults(SHADING_SPECS), **(shading or {})}
    mat = compat.new_material(name)
    nt = mat.node_tree
    nt.nodes.clear()
    group = new_node(nt, "ShaderNodeGroup")
    group.node_tree = surface.ensure()
    group.name = group.label = GROUP_NODE
    group.location = (400, 0)
    for i, (engine, out_name) in enumerate(OUTPUTS.items()):
        out = new_node(nt, "ShaderNodeOutputMaterial")
        out.name = out.label = out_name
        out.target = engine
        out.location = (700, -200 * i)
        out.is_active_output = True
    # EEVEE: the sea is one interface, not a closed object; its automatic thickness models a
    # second (exit) interface and applied the water's transmittance twice (measured: the floor
    # at 1 m came out exp(-2 a) instead of Cycles' exp(-a)). A thickness of 0 makes it thin.
    thin = new_node(nt, "ShaderNodeValue")
    thin.name = thin.label = "SeaWater Thin Interface"
    thin.outputs[0].default_value = 0.0
    thin.location = (500, -350)
    _link(nt, thin.outputs[0], nt.nodes[OUTPUTS["EEVEE"]].inputs["Thickness"])

    foam = new_node(nt, "ShaderNodeAttribute")
    foam.attribute_name = node_groups.sea.ATTR_FOAM
    foam.location = (-200, -300)
    _link(nt, _foam_texture(nt, foam.outputs["Fac"]), group.inputs["Foam Amount"])
    # A horizon sea's far geometry leaves its short waves' slopes to the highlight's roughness.
    lost = new_node(nt, "ShaderNodeAttribute")
    lost.name = lost.label = LOST_SLOPE
    lost.attribute_name = node_groups.sea.ATTR_LOST_SLOPE
    lost.location = (-200, -450)
    _link(nt, lost.outputs["Fac"], group.inputs["Slope Variance"])
    link_object_path(nt)

    # Detail normals: layers of the tileable map (core.detail_layers), averaged before decoding;
    # their tiling and scroll follow the sea's settings (derive_material).
    uv = new_node(nt, "ShaderNodeUVMap")
    uv.uv_map = node_groups.sea.UV_MAP
    uv.location = (-1100, 200)
    # Where a horizon sea's pixels are wider than the map's waves the map is faded out, and its UVs
    # held still: filtering a map minified that far cost llvmpipe ~100x per pixel (measured: a
    # 640x360 EEVEE frame > 10 min instead of 8 s), to draw what the roughness already carries.
    detail_lost = new_node(nt, "ShaderNodeAttribute")
    detail_lost.attribute_name = node_groups.sea.ATTR_DETAIL_LOST
    detail_lost.location = (-1100, 0)
    _link(nt, detail_lost.outputs["Fac"], group.inputs["Detail Lost"])
    keep = new_node(nt, "ShaderNodeMath")  # 1 while any of the map is drawn, then 0
    keep.operation = "LESS_THAN"
    keep.inputs[1].default_value = 0.999
    keep.location = (-950, 0)
    _link(nt, detail_lost.outputs["Fac"], keep.inputs[0])
    held = new_node(nt, "ShaderNodeVectorMath")
    held.operation = "SCALE"
    held.location = (-900, 100)
    _link(nt, uv.outputs["UV"], held.inputs[0])
    _link(nt, keep.outputs["Value"], input_socket(held, "Scale"))
    mat[DETAIL_TILE], mat[DETAIL_SIZE] = float(shading["detail_tile"]), int(shading["detail_size"])
    mix = new_node(nt, "ShaderNodeMix")
    mix.data_type = "RGBA"
    input_socket(mix, "Factor_Float").default_value = 0.5
    mix.location = (-200, 200)
    for i in range(len(detail_layers.LAYERS)):
        mapping = new_node(nt, "ShaderNodeMapping")
        mapping.name = f"Detail Layer {i}"
        mapping.location = (-700, 300 - 300 * i)
        _link(nt, held.outputs["Vector"], mapping.inputs["Vector"])
        color = _detail_lookup(nt, i, mapping.outputs["Vector"], (-450, 300 - 300 * i))
        _link(nt, color, input_socket(mix, "A_Color" if i == 0 else "B_Color"))
    # The averaged layers' slopes scaled by the sea state's gain (core.sea_state.Slopes.map_gain):
    # colour = flat + (colour - flat) * gain, flat = (0.5, 0.5, 1) the encoded up normal.
    offset = new_node(nt, "ShaderNodeVectorMath")
    offset.operation = "SUBTRACT"
    offset.location = (-100, 250)
    _link(nt, output_socket(mix, "Result_Color"), offset.inputs[0])
    offset.inputs[1].default_value = FLAT_NORMAL
    gain = new_node(nt, "ShaderNodeValue")
    gain.name = gain.label = DETAIL_GAIN
    gain.location = (-100, 100)
    scaled = new_node(nt, "ShaderNodeVectorMath")
    scaled.operation = "MULTIPLY_ADD"
    scaled.location = (-50, 200)
    _link(nt, offset.outputs["Vector"], scaled.inputs[0])
    _link(nt, gain.outputs["Value"], scaled.inputs[1])
    scaled.inputs[2].default_value = FLAT_NORMAL
    nmap = new_node(nt, "ShaderNodeNormalMap")
    nmap.name = "Detail Normal Map"
    nmap.space = "TANGENT"
    nmap.uv_map = node_groups.sea.UV_MAP
    nmap.location = (50, 200)
    _link(nt, scaled.outputs["Vector"], nmap.inputs["Color"])
    _link(nt, nmap.outputs["Normal"], group.inputs["Normal"])

    if shading["far_waves"]:
        far_shading.mark(mat)
    derive_material(mat, sea, scene or bpy.context.scene)
    apply_shading(mat, shading)
    # Cycles: the highlight is emission, but the sea must not become a mesh light of a million
    # triangles (that doubled the render time); it shows the emission without sampling it.
    mat.cycles.emission_sampling = "NONE"  # pyright: ignore[reportAttributeAccessIssue]  Cycles registers .cycles at run time
    # EEVEE: ray-traced refraction through the surface, like Cycles' refraction rays.
    mat.surface_render_method = "DITHERED"
    mat.use_raytrace_refraction = True
    if sun is not None:
        follow_sun(mat, sun)
    else:
        group.inputs["Sun Irradiance"].default_value = 0.0  # no sun, no highlight (no phantom zenith sun)
    return mat


def frame_rate(scene):
    return scene.render.fps / scene.render.fps_base


def _time_driver(socket, index, per_second, sea: SeaParams, scene):
    """socket.default_value[index] = the sea's simulation seconds * per_second (a Python-free
    driver; unwrapped: a looping layer moves whole tiles per loop, see core.detail_layers).

    The driver reads only ``frame``: a variable targeting the scene would make every append of
    the sea bring the whole scene along. The frame rate is written in, and the material is
    derived again when the scene's rate changes (derive.on_depsgraph_update)."""
    fc = socket.driver_add("default_value", index)
    drv = fc.driver
    drv.type = "SCRIPTED"
    seconds = f"frame / {frame_rate(scene):.9g}"  # scene seconds, as core.waves.sim_time takes them
    drv.expression = f"({seconds} * {sea.time_scale:.9g} + {sea.time_offset:.9g}) * {per_second:.9g}"
    return fc


# The sun's +Z axis (towards the sun) from its world-space XYZ Euler angles. Drivers read
# transforms through TRANSFORMS variables (a matrix_world path is not refreshed for render
# depsgraphs); these are Blender's simple expressions, so no Python runs per frame.
_SUN_AXIS = (
    "cos(c)*sin(b)*cos(a) + sin(c)*sin(a)",
    "sin(c)*sin(b)*cos(a) - cos(c)*sin(a)",
    "cos(b)*cos(a)",
)


def drive_sun_direction(socket, sun):
    """Drive a vector socket with ``sun``'s +Z axis (the direction towards the sun)."""
    for i in range(3):
        fc = socket.driver_add("default_value", i)
        drv = fc.driver
        drv.type = "SCRIPTED"
        for name, channel in (("a", "ROT_X"), ("b", "ROT_Y"), ("c", "ROT_Z")):
            var = drv.variables.new()
            var.name = name
            var.type = "TRANSFORMS"
            t = var.targets[0]
            t.id = sun
            t.transform_type = channel
            t.transform_space = "WORLD_SPACE"
            t.rotation_mode = "XYZ"
        drv.expression = _SUN_AXIS[i]


def follow_sun(material, sun):
    """Drive the surface's sun inputs from ``sun``: direction (its +Z axis), strength, colour."""
    node = surface_node(material)
    drive_sun_direction(node.inputs["Sun Direction"], sun)
    for i in range(3):
        prop_driver(node.inputs["Sun Color"], i, sun, f"data.color[{i}]")
    prop_driver(node.inputs["Sun Irradiance"], None, sun, "data.energy")
    # The highlight is the material's Eq. 5; keep the lamp out of glossy rays (Cycles)
    # and out of specular lighting (EEVEE) so it is not counted twice (release_sun undoes it).
    # Out of transmission rays too: under the water its light comes by shadow rays (the sea casts
    # none) and the caustics texture; a diffuse ray refracted onto its disc counted it again, in
    # fireflies (measured: a floor under a refracting plane 1.12 against 0.87).
    if TAKEN not in sun:
        sun[TAKEN] = [float(sun.visible_glossy), float(sun.data.specular_factor), float(sun.visible_transmission)]
    sun.visible_glossy = False
    sun.visible_transmission = False
    sun.data.specular_factor = 0.0


TAKEN = "seawater_highlight"  # on a sun whose own specular the sea's highlight replaces


def release_sun(sun):
    """Give a sun that no sea follows any more its own specular back."""
    glossy, specular, *transmission = sun[TAKEN]  # suns taken before kept no transmission
    sun.visible_glossy = bool(glossy)
    sun.data.specular_factor = specular
    sun.visible_transmission = bool(transmission[0]) if transmission else True
    del sun[TAKEN]


def prop_driver(socket, index, owner, path, id_type="OBJECT"):
    """Drive ``socket.default_value[index]`` (or the whole value) with ``owner``'s ``path``."""
    fc = socket.driver_add("default_value", index) if index is not None else socket.driver_add("default_value")
    drv = fc.driver
    drv.type = "AVERAGE"
    var = drv.variables.new()
    var.type = "SINGLE_PROP"
    var.targets[0].id_type = id_type
    var.targets[0].id = owner
    var.targets[0].data_path = path
    return fc


PANEL_INPUTS = tuple(_SOCKETS.values())
