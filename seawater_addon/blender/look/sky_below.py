# SPDX-License-Identifier: GPL-3.0-or-later
"""EEVEE's view of the sky from under the water, through Snell's window.

The sea's EEVEE material is a thin interface (look/shading.py), and EEVEE refracts a thin
surface's rays without bending them: from 3 m down it showed the sky 37-49 degrees from the
zenith where the bent rays (and Cycles) see 53-90, and the window came out ~0.08 too dark. Where
the world is one the material can copy (a Background of a constant colour, of a Sky Texture, or
of an Environment Texture, an HDRI, looked up along the view direction or through a Mapping of
it), the material looks the sky up itself along the bent ray T of Eq. 3 and adds it, weighted by
the surface group's Sky Weight ((1 - F) and Beer-Lambert on the view ray's way up), in place of
the refraction closure from below. Cycles keeps tracing real rays. What the window shows of objects
above the water is then the sky alone in EEVEE (docs/light-model.md).

Above the water the same copy takes the share optics.eevee_sky_share of EEVEE's reflection for
mirror directions near the level, where its screen trace meets the sea's farther waves and
returns what the camera saw there. It is looked up along the mirror direction R and, below the
horizon, as a calm sea reflects the sky (optics.calm_sea): what Cycles' ray meets there is more
sea, seen at a grazing angle, whatever the world shows below its horizon (a physical sky's dark,
an HDRI's ground). A horizon sea's world is mirrored the same way (:func:`mirror_below_horizon`).
"""

from __future__ import annotations

import bpy

from ...node_library import node_groups
from .. import compat
from . import shading
from .node_build import new_node

expr, optics = node_groups.expr, node_groups.optics
Sock = expr.Sock

SKY = "SeaWater Sky Below"  # the copy of the world's sky, looked up along T below, R above
ALONG_R_IOR = "SeaWater Sky Along R IOR"  # the index of the calm sea the copy along R shows below the horizon
STALE = "SeaWater Sky Along R Mirrored"  # session 26's switch to the world's own sky below the horizon
COPY_FRAME = "SeaWater Sky Copy Frame"  # holds the nodes of the copy of the sky (_build)
MIRROR = "SeaWater Sky Mirror"  # the world's view direction with z >= 0 (mirror_below_horizon)
CALM_SEA = "SeaWater Sky Calm Sea"  # the sky times F below the horizon (mirror_below_horizon)
CALM_SEA_IOR = "SeaWater Sky Calm Sea IOR"  # the sea's refractive index that F is Schlick's for
CALM_SEA_FRAME = "SeaWater Sky Calm Sea Frame"  # holds every node mirror_below_horizon added
ADD = shading.SKY_BELOW  # Shader Sky Below + the sky's emission: EEVEE's output reads it
RADIANCE, EMISSION = SKY + " Radiance", SKY + " Emission"
MAPPING = SKY + " Mapping"  # an Environment Texture's copy: the world's Mapping of the direction
_NODES = (SKY, ALONG_R_IOR, RADIANCE, EMISSION, ADD)
_KINDS = ("ShaderNodeTexSky", "ShaderNodeTexEnvironment")  # the textures a copy can be of
_MAPPING_INPUTS = ("Location", "Rotation", "Scale")
# What a texture node has beyond every shader node (a Sky Texture's model and sun, an Environment
# Texture's image and projection): copied as they are (_copy_settings).
_NODE_BASE = {p.identifier for p in bpy.types.ShaderNode.bl_rna.properties}


def world_background(world):
    """(colour, Sky Texture or Environment Texture node, strength) of a world the material can
    copy, or None: its World Output's surface is a Background whose strength is a constant and
    whose colour is a constant, a Sky Texture with its default direction (or mirrored below the
    horizon, and there weighted by F: :func:`mirror_below_horizon`), or an Environment Texture
    with its default direction or a Mapping of it (:func:`world_mapping`)."""
    if world is None or not compat.renders_nodes(world):  # 4.5's colour-only world: not copied
        return None
    nt = world.node_tree
    out = next((n for n in nt.nodes if n.bl_idname == "ShaderNodeOutputWorld" and n.is_active_output), None)
    if out is None or not out.inputs["Surface"].links:
        return None
    bg = out.inputs["Surface"].links[0].from_node
    if bg.bl_idname != "ShaderNodeBackground" or bg.inputs["Strength"].links:
        return None
    strength = bg.inputs["Strength"].default_value
    color = bg.inputs["Color"]
    if not color.links:
        return tuple(color.default_value), strength
    tex = color.links[0].from_node
    if tex.name == CALM_SEA and tex.inputs[0].links:  # below the horizon only: T points up
        tex = tex.inputs[0].links[0].from_node
    if tex.bl_idname == "ShaderNodeTexEnvironment":
        return (tex, strength) if world_mapping(tex) is not False else None
    if tex.bl_idname != "ShaderNodeTexSky":
        return None
    # By identifier: 5.2 finds no input by name on a Sky Texture its tree has not yet updated.
    vector = shading.input_socket(tex, "Vector").links
    if vector and vector[0].from_node.name != MIRROR:  # T points up: the mirror changes nothing there
        return None
    return tex, strength


def world_mapping(tex):
    """The Mapping node between a world's view direction and its texture ``tex``; None where the
    texture reads the direction itself (its Vector unlinked, or linked to a Texture Coordinate's
    Generated: a world's view direction, or to the direction mirrored into the upper half,
    :func:`mirror_below_horizon`), False where it reads anything else (not copied)."""
    links = shading.input_socket(tex, "Vector").links
    if not links or _is_view(links[0]):
        return None
    node = links[0].from_node
    if node.bl_idname != "ShaderNodeMapping" or any(shading.input_socket(node, k).links for k in _MAPPING_INPUTS):
        return False
    links = shading.input_socket(node, "Vector").links
    return node if links and _is_view(links[0]) else False


def _is_view(link):
    """Whether a world's link carries its view direction (or :func:`mirror_below_horizon`'s mirror of it)."""
    node, socket = link.from_node, link.from_socket
    return node.name == MIRROR or (node.bl_idname == "ShaderNodeTexCoord" and socket.identifier == "Generated")


def _direction_input(tex):
    """The socket that takes a world texture's view direction: its Mapping's Vector where it has one."""
    mapping = world_mapping(tex) if tex.bl_idname == "ShaderNodeTexEnvironment" else None
    return shading.input_socket(mapping or tex, "Vector")


def mirror_below_horizon(nt, tex, ior):
    """Show the Sky Texture or HDRI (an Environment Texture, :func:`world_mapping`) ``tex`` of the
    world tree ``nt`` below the horizon as a calm sea of refractive index ``ior`` reflects it: the
    sky mirrored in the horizontal plane (before the HDRI's Mapping), times Schlick's F (Eq. 4) at
    the angle the view ray meets the water. For a horizon sea's world: past a patch's edge the
    world below the horizon is in view. Run again on a mirrored world, it sets the index and
    builds nothing (:func:`calm_sea_ior`, :func:`unmirror`).

    Why: a physical sky is dark below the horizon (a sky-only HDRI too; another shows its ground),
    and EEVEE reflects the world probe where a wave's back sends the view ray down (Cycles' ray
    meets the next wave instead); the default scene drew dark lines along the crests, 0.015 darker
    than Cycles in its fifth sixth of rows. The bare mirror fixed that (near the horizon F is ~1)
    but lit the boat's hull from below with the zenith's full sky in EEVEE, whose diffuse light
    comes from the world: 3.0 % of blocks apart at 160x90; with F, 1.7 %. Looking straight down F
    is F0, 0.020 at n = 1.333."""
    if CALM_SEA in nt.nodes:
        if CALM_SEA_IOR in nt.nodes:  # one mirrored before the index was a node keeps 1.333
            nt.nodes[CALM_SEA_IOR].outputs[0].default_value = ior
        return
    before = {n.name for n in nt.nodes}
    b = expr.Builder(nt, x0=tex.location.x - 1000.0)
    view = Sock(b, b.node("ShaderNodeTexCoord").outputs["Generated"], vector=True)  # a world's: the view direction
    n = b.node("ShaderNodeValue")
    n.name, n.label = CALM_SEA_IOR, "Sea IOR"
    n.outputs[0].default_value = ior
    mirror, weight = optics.calm_sea(view, Sock(b, n.outputs[0]))
    mirror.socket.node.name = mirror.socket.node.label = MIRROR
    b.link(mirror.socket, _direction_input(tex))  # before the world's Mapping, where it has one
    seen = expr.scale(Sock(b, tex.outputs["Color"], vector=True), weight)
    seen.socket.node.name = seen.socket.node.label = CALM_SEA
    for link in list(tex.outputs["Color"].links):  # the Background it fed
        if link.to_node != seen.socket.node:
            b.link(seen.socket, link.to_socket)
    frame = nt.nodes.new("NodeFrame")  # what unmirror takes away, and the artist sees as one
    frame.name, frame.label = CALM_SEA_FRAME, "SeaWater: the sky below the horizon as a calm sea reflects it"
    for node in [n for n in nt.nodes if n.name not in before and n != frame]:
        node.parent = frame


def is_mirrored(world):
    """Whether the world's sky is mirrored below the horizon (by :func:`mirror_below_horizon`)."""
    return world is not None and world.node_tree is not None and CALM_SEA in world.node_tree.nodes


def calm_sea_ior(world):
    """The refractive index the world's sky is mirrored with below the horizon, or None where
    it is not (:func:`mirror_below_horizon`)."""
    if world is None or world.node_tree is None or CALM_SEA_IOR not in world.node_tree.nodes:
        return None
    return world.node_tree.nodes[CALM_SEA_IOR].outputs[0].default_value


def mirrorable_sky(world):
    """The world's Sky Texture or HDRI where :func:`mirror_below_horizon` can mirror it (or has), else None."""
    found = world_background(world)
    return found[0] if found is not None and getattr(found[0], "bl_idname", None) in _KINDS else None


def unmirror(nt):
    """Undo :func:`mirror_below_horizon`: the texture feeds what the calm sea fed, looked up along
    the view direction again (an HDRI's Mapping gets a Texture Coordinate's Generated back), and
    the nodes it added are gone. False where there were none."""
    seen, frame = nt.nodes.get(CALM_SEA), nt.nodes.get(CALM_SEA_FRAME)
    if seen is None or frame is None:
        return False
    tex = seen.inputs[0].links[0].from_node if seen.inputs[0].links else None
    targets = [link.to_socket for link in seen.outputs[0].links]
    mirror = nt.nodes.get(MIRROR)
    into = [lk.to_socket for lk in mirror.outputs[0].links] if mirror is not None else []
    mapped = [socket for socket in into if socket.node.bl_idname == "ShaderNodeMapping"]
    for node in [n for n in nt.nodes if n.parent == frame]:
        nt.nodes.remove(node)
    nt.nodes.remove(frame)
    if tex is not None:
        for socket in targets:
            nt.links.new(tex.outputs["Color"], socket)
    if mapped:
        coords = next((n for n in nt.nodes if n.bl_idname == "ShaderNodeTexCoord"), None)
        coords = coords or nt.nodes.new("ShaderNodeTexCoord")
        for socket in mapped:
            nt.links.new(coords.outputs["Generated"], socket)
    return True


def show_sky(material, world) -> bool:
    """Let ``material`` (a sea material) show ``world``'s sky from under the water in EEVEE, looked
    up along the bent ray, and from above take its share of a low mirror from it
    (optics.eevee_sky_share); True where it does. Where the world is not one
    :func:`world_background` can copy, the copy goes and EEVEE keeps its own refraction and trace.
    Run again after the world changed (:func:`follow`): it changes only what differs, so an
    unchanged world recompiles nothing."""
    group = shading.surface_node(material)
    if group is None or "Sky Mirror Weight" not in group.outputs:  # not a sea material, or one not yet migrated
        return False
    nt = material.node_tree
    found = world_background(world)
    sky = nt.nodes.get(SKY)
    kind = None if found is None else "ShaderNodeRGB" if isinstance(found[0], tuple) else found[0].bl_idname
    # A material made with surface group 17 or older has no copy along R, one of session 26 its STALE
    # switch: the whole copy is built again.
    names = (*_NODES, MAPPING) if kind == "ShaderNodeTexEnvironment" else _NODES
    incomplete = kind is not None and (any(name not in nt.nodes for name in names) or STALE in nt.nodes)
    if (sky.bl_idname if sky is not None else None) != kind or incomplete:
        frame = nt.nodes.get(COPY_FRAME)
        gone = (*names, STALE)
        for node in [n for n in nt.nodes if n.name in gone or (frame is not None and n.parent == frame)]:
            nt.nodes.remove(node)
        if frame is not None:
            nt.nodes.remove(frame)
        if kind is not None:
            _build(nt, group, kind)
        shading.wire_outputs(material)
    if found is None:
        return False
    source, strength = found
    sky = nt.nodes[SKY]
    if isinstance(source, tuple):
        _set(sky.outputs["Color"], "default_value", source)
    else:
        _copy_settings(source, sky)
    if kind == "ShaderNodeTexEnvironment":
        _copy_mapping(world_mapping(source), nt.nodes[MAPPING])
    # Below the horizon the sea's own index; a mirrored world's (1.333 where the world predates its
    # index node: mirror_below_horizon), so that the copy is that world there.
    ior = (calm_sea_ior(world) or 1.333) if is_mirrored(world) else group.inputs["IOR"].default_value
    _set(nt.nodes[ALONG_R_IOR].outputs[0], "default_value", ior)
    _set(nt.nodes[EMISSION].inputs["Strength"], "default_value", strength)
    return True


def follow(scene, objects, world_changed):
    """After an edit: the seas in ``objects`` (all of the scene's when its world changed or was
    swapped) show its world from under the water."""
    for obj in scene.objects if world_changed else objects:
        material = getattr(obj, "active_material", None)
        if material is not None and shading.surface_node(material) is not None:
            show_sky(material, scene.world)


def _copy_settings(source, node):
    """A texture node's own settings (a Sky Texture's model and sun, an Environment Texture's image,
    projection and interpolation, and which frames of an image sequence or movie it plays),
    copied as they are."""
    for prop in source.bl_rna.properties:
        if prop.identifier not in _NODE_BASE and not prop.is_readonly:
            _set(node, prop.identifier, getattr(source, prop.identifier))
    if hasattr(source, "image_user"):  # frame_current is the frame shown now, set by auto refresh
        for prop in source.image_user.bl_rna.properties:
            if not prop.is_readonly and prop.identifier != "frame_current":
                _set(node.image_user, prop.identifier, getattr(source.image_user, prop.identifier))


def _copy_mapping(source, mapping):
    """The world's Mapping of its view direction onto the copy's, or none (a point unmoved)."""
    _set(mapping, "vector_type", "POINT" if source is None else source.vector_type)
    for name in _MAPPING_INPUTS:
        socket = shading.input_socket(mapping, name)
        if source is not None:
            _set(socket, "default_value", tuple(shading.input_socket(source, name).default_value))
        else:
            _set(socket, "default_value", (1.0, 1.0, 1.0) if name == "Scale" else (0.0, 0.0, 0.0))


def _set(owner, attr, value):
    """Set only a value that differs: every write tags the material, and EEVEE recompiles it."""
    old = getattr(owner, attr)
    same = tuple(old) == tuple(value) if hasattr(value, "__len__") and not isinstance(value, str) else old == value
    if not same:
        setattr(owner, attr, value)


def _build(nt, group, kind):
    """sky x (Sky Weight + Sky Mirror Weight) as emission, added to Shader Sky Below. The sky is
    looked up along T from under the water (Backfacing), where only Sky Weight is not 0, and
    above it along R, below the horizon as a calm sea of the ALONG_R_IOR value reflects it
    (optics.calm_sea), where only Sky Mirror Weight is not 0: one copy serves both (a second Sky
    Texture for R cost the sea's EEVEE frame 0.3 s of 3.55 at 160x90, docs/light-model.md, session
    26)."""
    before = {n.name for n in nt.nodes}
    b = expr.Builder(nt, x0=-400.0)
    n = b.node("ShaderNodeValue", depth=0)
    n.name, n.label = ALONG_R_IOR, "Sea IOR"
    ior = Sock(b, n.outputs[0])
    R = Sock(b, group.outputs["R"], vector=True)
    calm, calm_weight = optics.calm_sea(R, ior)
    below = Sock(b, b.node("ShaderNodeNewGeometry", depth=0).outputs["Backfacing"])
    along, depth = None, b.depth(calm, below) + 1  # a colour is the same every way
    if kind in _KINDS:
        along = expr.vmix(calm, Sock(b, group.outputs["T"], vector=True), below)
        depth = b.depth(along)
        if kind == "ShaderNodeTexEnvironment":  # through the world's Mapping (_copy_mapping)
            mapping = b.node("ShaderNodeMapping", depth=depth)
            mapping.name = mapping.label = MAPPING
            nt.links.new(along.socket, shading.input_socket(mapping, "Vector"))
            along, depth = Sock(b, mapping.outputs["Vector"], vector=True), depth + 1
    sky = b.node(kind, depth=depth)
    sky.name = sky.label = SKY
    if along is not None:
        nt.links.new(along.socket, shading.input_socket(sky, "Vector"))
    mirror_weight = calm_weight * Sock(b, group.outputs["Sky Mirror Weight"])
    weight = Sock(b, group.outputs["Sky Weight"], vector=True) + expr.splat(mirror_weight)
    radiance = Sock(b, sky.outputs["Color"], vector=True) * weight
    radiance.socket.node.name = radiance.socket.node.label = RADIANCE
    frame = nt.nodes.new("NodeFrame")  # what a rebuild takes away, and the artist sees as one
    frame.name, frame.label = COPY_FRAME, "SeaWater: the world's sky along T from below, along R from above"
    for node in [n for n in nt.nodes if n.name not in before and n != frame]:
        node.parent = frame
        node.location.y -= 900.0
    emission = new_node(nt, "ShaderNodeEmission")  # radiance = colour x strength, as a Background's
    emission.name = emission.label = EMISSION
    emission.location = (1050, -900)
    nt.links.new(radiance.socket, emission.inputs["Color"])
    add = new_node(nt, "ShaderNodeAddShader")
    add.name = add.label = ADD
    add.location = (1200, -800)
    nt.links.new(group.outputs["Shader Sky Below"], add.inputs[0])
    nt.links.new(emission.outputs["Emission"], add.inputs[1])
