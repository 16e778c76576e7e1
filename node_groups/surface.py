# SPDX-License-Identifier: GPL-3.0-or-later
"""The "SeaWater Surface" shader group: the paper's light model assembled.

    out = foam_mix( refl * F * Glossy(R)  +  (1 - refl * F) * transmitted  +  spec * Eq5 )

* Reflection (Eq. 2): a sharp Glossy BSDF, i.e. real reflection rays in Cycles and ray-traced
  reflections in EEVEE, weighted by the Schlick Fresnel term (Eq. 4) at N . V.
* Refraction (Eq. 3): a Refraction BSDF through the surface, attenuated by Beer-Lambert
  absorption along the refracted ray down to the floor (``Floor Depth``), plus the light the
  water body scatters back where it is not transmitted: a diffuse lobe of albedo ``Water Color``.
* Specular (Eqs. 5-6): the Cook-Torrance lobe with a Beckmann distribution, evaluated for the
  sun's actual direction (``Sun Direction``, driven from the sun object) and added as
  emission; the sun lamp itself is kept out of glossy rays so the highlight is counted once.
* Depth colour in Cycles: ``Shader Through Volume`` leaves the refracted light uncoloured and
  ``Volume`` absorbs it along each ray's real path (Beer-Lambert per RGB channel, the same
  coefficients). Shadow rays and diffuse rays pass unabsorbed: the sea casts no shadow, and the
  light's way down to a floor is the floor material's business (node_groups/floor.py).
  EEVEE's ``Shader`` applies the absorption at the surface for a path to a flat floor.
* The ``Debug`` output shows one term (``Debug`` input, see DEBUG) as emission, for the tests.
  It is a separate output so renders compile none of it unless a material output uses it.
"""

from __future__ import annotations

from . import expr, optics
from .expr import Sock, clamp, dot, equal, greater, maximum, normalize, scale, splat, sqrt, vexp, vmix
from .groups import ensure_tree

NAME = "SeaWater Surface"
VERSION = 18  # 5: Shader Through Volume and Volume outputs (Cycles depth colour)
# 6: a FOAM debug channel (the foam coverage the shader mixes in)
# 7: Slope Variance, the slopes the horizon sea's geometry handed on (Beckmann m^2 += it), and
#    Detail Lost, where its pixels are too wide for the detail map
# 8: Roughness 0 means automatic: Beckmann's m^2 is then Auto Slope Variance (core.sea_state);
#    Detail Slope Variance: the map's slopes, handed to m^2 in the share Detail Lost (on any sea);
#    the shading normal is kept valid for reflection as Cycles does (optics.valid_reflection_normal)
# 9: Floor Depth 0 means automatic: the floor lies at Sea Depth, the sea's own water depth
# 10: Floor Plane, Floor Color: EEVEE shows a known flat floor where the refracted ray meets it
# 11: the view from under the water: Snell's window, total internal reflection, the view ray's absorption
# 12: Far Slope, the slope (dH/dx, dH/dy, 0) of the waves a horizon sea's geometry fades out
#     (node_groups.far_waves), tilts the shading normal
# 13: Shader Sky Below and Sky Weight: EEVEE's view of the sky through Snell's window, looked up
#     along the bent ray by the material (look/sky_below.py) instead of refracted unbent
# 14: EEVEE's known floor takes the sky as it comes through the surface (Snell's window, Fresnel)
# 15: the foam is Lambertian (it was Oren-Nayar at roughness 1, which only Cycles draws)
# 16: Object Path: the view ray's distance under the surface to an object standing in the water
#     (the sea's In Water collection), where it is nearer than the floor: EEVEE's Beer-Lambert
#     stops there
# 17: the mirror direction is kept optics.REFLECTION_LIFT (0.05) above the surface, not 0.01
# 18: Sky Mirror Weight: EEVEE's Shader Sky Below takes optics.eevee_sky_share of its mirror from
#     the world along R, which the material adds (look/sky_below.py), for directions near the level

# Debug channel -> what the emission shows. Vectors are encoded v * 0.5 + 0.5.
DEBUG = {"F": 1, "D": 2, "G": 3, "SPECULAR": 4, "R": 5, "T": 6, "N": 7, "V": 8, "FRESNEL_VIEW": 9, "FOAM": 10}
VECTOR_CHANNELS = ("R", "T", "N", "V")

INPUTS = (
    ("Normal", "VECTOR", (0.0, 0.0, 0.0)),
    ("Use Normal Map", "FLOAT", 1.0, 0.0, 1.0),
    ("IOR", "FLOAT", 1.333, 1.0, 4.0),
    ("Roughness", "FLOAT", 0.0, 0.0, 1.0),
    ("Ks", "FLOAT", optics.PI / 4.0, 0.0, 10.0),
    ("Water Color", "COLOR", (0.02, 0.12, 0.16, 1.0)),
    ("Absorption", "VECTOR", (0.45, 0.07, 0.03)),
    ("Floor Depth", "FLOAT", 0.0, 0.0, 1e6),
    ("Sun Direction", "VECTOR", (0.0, 0.0, 1.0)),
    ("Sun Irradiance", "FLOAT", 3.0, 0.0, 1e5),
    ("Sun Color", "COLOR", (1.0, 1.0, 1.0, 1.0)),
    ("Reflection", "FLOAT", 1.0, 0.0, 1.0),
    ("Refraction", "FLOAT", 1.0, 0.0, 1.0),
    ("Specular", "FLOAT", 1.0, 0.0, 1.0),
    ("Foam", "FLOAT", 1.0, 0.0, 1.0),
    ("Foam Amount", "FLOAT", 0.0, 0.0, 1.0),
    ("Foam Color", "COLOR", (0.9, 0.92, 0.92, 1.0)),
    ("Debug", "INT", 0, 0, 10),
    # Added last: drivers address the inputs by index (the sun's highlight), so new ones go at the end.
    ("Slope Variance", "FLOAT", 0.0, 0.0, 10.0),
    ("Detail Lost", "FLOAT", 0.0, 0.0, 1.0),
    ("Auto Slope Variance", "FLOAT", 0.04, 0.0, 10.0),
    ("Detail Slope Variance", "FLOAT", 0.0, 0.0, 10.0),
    ("Sea Depth", "FLOAT", 200.0, 0.0, 1e5),
    # EEVEE only: 1 shows the known flat floor (Floor Color: its albedo x caustics where the
    # refracted view ray meets it) instead of screen-space refraction, whose rays leave the frame.
    ("Floor Plane", "FLOAT", 0.0, 0.0, 1.0),
    ("Floor Color", "COLOR", (0.0, 0.0, 0.0, 1.0)),
    ("Far Slope", "VECTOR", (0.0, 0.0, 0.0)),  # world space; the normal n becomes n - Far Slope
    # (distance, 1) along the view ray under the surface to an object in the water (node_groups.sea:
    # In Water), as interpolated over a triangle; (0, 0): none.
    ("Object Path", "VECTOR", (0.0, 0.0, 0.0)),
)
# Terms also available as plain values, for AOV passes (compiled only where something uses them).
PASSES = (("F", "FLOAT"), ("D", "FLOAT"), ("G", "FLOAT"), ("Specular", "FLOAT"), ("R", "VECTOR"), ("T", "VECTOR"))
OUTPUTS = (
    ("Shader", "SHADER"),
    ("Shader Through Volume", "SHADER"),
    ("Volume", "SHADER"),
    ("Debug", "SHADER"),
    *PASSES,
    # EEVEE from under the water: Shader without the refraction closure there, and the weight of
    # the sky radiance the material adds in its place, looked up along T (look/sky_below.py).
    ("Shader Sky Below", "SHADER"),
    ("Sky Weight", "VECTOR"),
    # EEVEE above the water: the weight of the world's radiance along R that the material adds to
    # Shader Sky Below, whose traced mirror is that much weaker (optics.eevee_sky_share).
    ("Sky Mirror Weight", "FLOAT"),
)


def ensure():
    return ensure_tree(NAME, "ShaderNodeTree", VERSION, INPUTS, OUTPUTS, _build)


# The inputs shading_normal reads: a group that takes them draws the surface's own normal.
NORMAL_INPUTS = ("Normal", "Use Normal Map", "Detail Lost", "Far Slope")


def shading_normal(b, geo, inp):
    """The normal the surface shades with, from a Geometry node and the group's NORMAL_INPUTS
    (``inp(name, vector)`` gives them): (N, the interpolated normal, the view vector). The floor
    EEVEE looks up through the surface (node_groups/floor.py) is refracted by this same normal,
    the detail map's included, as Cycles' rays are."""
    N_geo = Sock(b, geo.outputs["Normal"], vector=True)
    V = Sock(b, geo.outputs["Incoming"], vector=True)
    # Where pixels are wider than the detail map's shorter waves (the share Detail Lost of its slope
    # variance), the map's slopes shrink by sqrt(1 - lost) and the lost variance joins m^2.
    use_map = inp("Use Normal Map")
    lost = clamp(inp("Detail Lost"), 0.0, 1.0)
    # The geometric normal, turned to the viewer, keeps every mirror direction above the surface;
    # the shading normals are turned to its side too (from under the water the viewer is on the
    # back side, and the engines differ in which normals they flip there).
    Ng = normalize(Sock(b, geo.outputs["True Normal"], vector=True))
    Ng = scale(Ng, 2.0 * greater(dot(Ng, V), 0.0) - 1.0)

    def facing(v):
        return scale(v, 2.0 * greater(dot(v, Ng), 0.0) - 1.0)

    # The far waves' slope tilts both normals (a height field's normal is (-dH/dx, -dH/dy, 1)).
    far = inp("Far Slope", True)
    N_shading = normalize(vmix(facing(N_geo - far), facing(inp("Normal", True) - far), use_map * sqrt(1.0 - lost)))
    return optics.valid_reflection_normal(Ng, V, N_shading), N_geo, V


def _pair(b, node, first, second):
    """Link two shaders into a Mix/Add Shader's two shader inputs (same name, two ids)."""
    b.link(first, expr.input_socket(node, "Shader"))
    b.link(second, expr.input_socket(node, "Shader_001"))


def _shader(b, idname, depth, **inputs):
    n = b.node(idname, depth=depth)
    for name, v in inputs.items():
        sock = n.inputs[name]
        if isinstance(v, Sock):
            b.link(v.socket, sock)
        else:
            sock.default_value = v
    return n


def _build(tree):
    b = expr.Builder(tree)
    gin = b.node("NodeGroupInput", depth=0)

    def inp(name, vector=False):
        return Sock(b, gin.outputs[name], vector=vector)

    geo = b.node("ShaderNodeNewGeometry", depth=0)
    N, N_geo, V = shading_normal(b, geo, inp)
    use_map = inp("Use Normal Map")
    lost = clamp(inp("Detail Lost"), 0.0, 1.0)
    I = scale(V, -1.0)
    L = normalize(inp("Sun Direction", True))
    ior = inp("IOR")
    below = Sock(b, geo.outputs["Backfacing"])  # the viewer is under the water: it looks from n = ior
    n_view, n_far = expr.mix(1.0, ior, below), expr.mix(ior, 1.0, below)

    R = optics.reflect(I, N)
    T, _tir = optics.refract(I, N, n_view, n_far)
    F_view = optics.fresnel_either_side(dot(N, V), n_view, n_far)
    # Beckmann's m^2 is the mean-square slope: the artist's m, or with Roughness 0 the slopes of the
    # sea the geometry and map do not carry; the waves a horizon sea's geometry hands on add theirs
    # (Bruneton, Neyret and Holzschuch 2010).
    r = inp("Roughness")
    m2 = r * r + (1.0 - greater(r, 0.0)) * maximum(inp("Auto Slope Variance"), 0.0)
    # Slopes narrower than a pixel (the detail map's lost share, the geometry's faded waves) and, with
    # the map off, all of the map's: they widen the highlight. (They would blur the sky's reflection
    # too, but EEVEE's rough reflections come out ~0.02 darker than Cycles': docs/light-model.md.)
    map_slopes = maximum(inp("Detail Slope Variance"), 0.0)
    unresolved = (1.0 - use_map + use_map * lost) * map_slopes + maximum(inp("Slope Variance"), 0.0)
    m = sqrt(m2 + unresolved)
    spec, F, D, G = optics.cook_torrance(N, V, L, m, 1.0, ior, inp("Ks"), inp("Sun Irradiance"))

    # Beer-Lambert down the refracted ray to a flat floor: path = depth / |T.z|; the floor at the
    # artist's depth, or with Floor Depth 0 at the sea's (the depth its waves feel).
    floor = inp("Floor Depth")
    down = maximum(-dot(T, (0.0, 0.0, 1.0)), 1e-3)
    floor_depth = floor + (1.0 - greater(floor, 0.0)) * inp("Sea Depth")
    path = floor_depth / down
    transmittance = vexp(scale(inp("Absorption", True), -path))
    # An object standing in the water (a post, a hull) that the view ray meets before the floor
    # ends EEVEE's refracted light's path there, and its refraction shows that object, not the
    # known floor (node_groups.sea: In Water). The object is taken where over half of a triangle's
    # corners met it (the attribute is interpolated); the margin keeps a floor that is also in
    # the collection a floor. The water body's lobe, which both engines draw, keeps the floor's
    # path: Cycles' check is unchanged.
    obj = b.node("ShaderNodeSeparateXYZ", depth=1)
    b.link(gin.outputs["Object Path"], obj.inputs["Vector"])
    obj_hit = Sock(b, obj.outputs["Y"])
    obj_path = Sock(b, obj.outputs["X"]) / maximum(obj_hit, 1e-6)
    nearer = greater(obj_hit, 0.5) * greater(path * 0.98, obj_path)
    to_object = vexp(scale(inp("Absorption", True), -(path + nearer * (obj_path - path))))
    sun_down = optics.sun_transmittance(L, floor_depth, ior, inp("Absorption", True))  # node_groups/floor.py
    refr_on = inp("Refraction")
    # From under the water (Backfacing) the same closures show another light: Snell's window
    # through the refraction, weighted 1 - F (F = 1 past the critical angle) and Beer-Lambert along
    # the view ray's way up to the surface; the water body's light (the body lobe's colour, lit
    # from above through the surface) fills the rest: the deep water that total internal
    # reflection shows, and the share the view ray lost, in-scattered. Neither engine absorbs a
    # camera ray under an open surface in its volume, so both get this here. No glossy
    # reflection, highlight or foam from below. In Cycles only camera rays take it: a ray that
    # meets the surface from below after a bounce (off the floor) travels in the volume, which
    # absorbs it, and takes the surface's own Fresnel mix of reflection and refraction.
    view_path = Sock(b, b.node("ShaderNodeCameraData", depth=10).outputs["View Distance"])
    seen = scale(vexp(scale(inp("Absorption", True), -view_path * refr_on)), (1.0 - F_view) * refr_on)
    deep_above = scale(splat(1.0) - transmittance, refr_on) + splat(1.0 - refr_on)
    water = _color(b, inp("Water Color", True))
    light_path = b.node("ShaderNodeLightPath", depth=10)
    camera_ray = Sock(b, light_path.outputs["Is Camera Ray"])
    foam_fac = inp("Foam") * inp("Foam Amount")

    d = 20
    glossy = _shader(b, "ShaderNodeBsdfGlossy", d, Color=(1.0, 1.0, 1.0, 1.0), Roughness=0.0, Normal=N)
    glossy.distribution = "SHARP" if "SHARP" in _enum(glossy, "distribution") else "GGX"
    # Lambertian, as ocean optics treats whitecaps (Koepke 1984; Gordon and Wang 1994). A rough
    # Diffuse BSDF is Oren-Nayar in Cycles and Lambert in EEVEE: at roughness 1 Cycles drew the
    # light of the default scene's foam near the camera, seen towards the sun, at 0.34-0.55 of
    # EEVEE's (red to blue).
    foam_bsdf = _shader(b, "ShaderNodeBsdfDiffuse", d + 4, Roughness=0.0, Normal=N_geo)
    b.link(gin.outputs["Foam Color"], foam_bsdf.inputs["Color"])

    # EEVEE's material takes a share of the mirror near the level from the world along R (the
    # material adds it: Sky Mirror Weight); its traced mirror keeps the rest.
    sky_share = optics.eevee_sky_share(dot(R, (0.0, 0.0, 1.0)), dot(V, (0.0, 0.0, 1.0)))
    glossy_traced = _shader(b, "ShaderNodeBsdfGlossy", d, Roughness=0.0, Normal=N)
    glossy_traced.distribution = glossy.distribution
    b.link(splat(1.0 - sky_share).socket, glossy_traced.inputs["Color"])

    def surface_shader(refraction_color, under, floor_plane=False, sky_below=False):
        """foam_mix(refl F Glossy + (1 - refl F)(refraction + body) + highlight), seen from below
        where ``under`` is 1; with ``floor_plane`` the refraction is, where Floor Plane is 1, the
        known floor: a diffuse lobe facing up (lit by the sun and sky at the surface, as the floor
        is through the water) of Floor Color times the water's transmittance. With ``sky_below``
        there is no refraction from below: the material adds the sky there (Sky Weight), and the
        mirror is the traced share of it (Sky Mirror Weight)."""
        above = 1.0 - under
        deep = vmix(deep_above, splat(1.0) - seen, under)
        # Light scattered back by the water body: a Lambertian lobe whose albedo is the water
        # colour, lit by sun and sky like everything else (so it scales with the light). A
        # reflection lobe is lit from the viewer's side only: from below the body is a Translucent
        # lobe, lit through the surface.
        body = _shader(b, "ShaderNodeBsdfDiffuse", d, Roughness=0.0, Normal=N_geo)
        b.link((water * deep).socket, body.inputs["Color"])
        translucent = _shader(b, "ShaderNodeBsdfTranslucent", d, Normal=N)
        b.link((water * deep).socket, translucent.inputs["Color"])
        water_body = _shader(b, "ShaderNodeMixShader", d + 1, Fac=under)
        _pair(b, water_body, body.outputs["BSDF"], translucent.outputs["BSDF"])
        highlight = _shader(b, "ShaderNodeEmission", d + 3, Strength=1.0)
        sun_light = splat(spec * inp("Specular") * above)
        b.link((_color(b, inp("Sun Color", True)) * sun_light).socket, highlight.inputs["Color"])

        refraction = _shader(b, "ShaderNodeBsdfRefraction", d, Roughness=0.0, IOR=ior, Normal=N)
        refraction.distribution = "SHARP" if "SHARP" in _enum(refraction, "distribution") else "GGX"
        color = scale(refraction_color, above) if sky_below else vmix(refraction_color, seen, under)
        b.link(color.socket, refraction.inputs["Color"])
        through = refraction.outputs["BSDF"]
        if floor_plane:
            up = b.node("ShaderNodeCombineXYZ", depth=d - 1)  # a linked normal: an unlinked one is ignored
            up.inputs["Z"].default_value = 1.0
            floor = _shader(b, "ShaderNodeBsdfDiffuse", d, Roughness=0.0, Normal=Sock(b, up.outputs["Vector"], True))
            seen_floor = _color(b, inp("Floor Color", True)) * sun_down * transmittance  # as the floor has it
            # The lobe is lit at the surface by the whole sky, where the floor under it gets what the
            # surface lets through (optics.sky_through_surface, ~0.53: Cycles traces that); the sun
            # reaches the floor whole (its shadow rays pass the sea), so the rest of its light is
            # added as emission: C E_sun cos / pi, the diffuse lobe's own law.
            k = optics.sky_through_surface(ior)
            b.link(scale(seen_floor, k).socket, floor.inputs["Color"])
            sun_cos = maximum(dot(L, (0.0, 0.0, 1.0)), 0.0)
            sun_rest = _shader(b, "ShaderNodeEmission", d, Strength=1.0)
            sun_rgb = _color(b, inp("Sun Color", True)) * seen_floor
            sun_share = inp("Sun Irradiance") * sun_cos * (1.0 - k) / optics.PI
            b.link(scale(sun_rgb, sun_share).socket, sun_rest.inputs["Color"])
            floor_lit = _shader(b, "ShaderNodeAddShader", d + 1)
            _pair(b, floor_lit, floor.outputs["BSDF"], sun_rest.outputs["Emission"])
            shows_floor = clamp(inp("Floor Plane"), 0.0, 1.0) * above * (1.0 - nearer)
            pick = _shader(b, "ShaderNodeMixShader", d + 2, Fac=shows_floor)
            _pair(b, pick, refraction.outputs["BSDF"], floor_lit.outputs["Shader"])
            through = pick.outputs["Shader"]
        refr_mix = _shader(b, "ShaderNodeMixShader", d + 1, Fac=refr_on)
        add_body = _shader(b, "ShaderNodeAddShader", d + 2)
        _pair(b, add_body, through, water_body.outputs["Shader"])
        _pair(b, refr_mix, water_body.outputs["Shader"], add_body.outputs["Shader"])
        fres = _shader(b, "ShaderNodeMixShader", d + 3, Fac=inp("Reflection") * F_view * above)
        _pair(b, fres, refr_mix.outputs["Shader"], (glossy_traced if sky_below else glossy).outputs["BSDF"])
        lit = _shader(b, "ShaderNodeAddShader", d + 4)
        _pair(b, lit, fres.outputs["Shader"], highlight.outputs["Emission"])
        foam_mix = _shader(b, "ShaderNodeMixShader", d + 5, Fac=foam_fac * above)
        _pair(b, foam_mix, lit.outputs["Shader"], foam_bsdf.outputs["BSDF"])
        return foam_mix.outputs["Shader"]

    at_surface = surface_shader(to_object, below, floor_plane=True)
    through_volume = surface_shader(splat(1.0), below * camera_ray)
    # EEVEE refracts a thin surface's rays unbent: from below it would show the sky 37-49 degrees
    # from the zenith where the bent rays see 53-90 (docs/light-model.md).
    sky_below = surface_shader(to_object, below, floor_plane=True, sky_below=True)

    # The volume: absorption coefficient sigma_a = Density * (1 - Color) per channel.
    absorb = inp("Absorption", True)
    a_max = maximum(
        maximum(maximum(dot(absorb, (1.0, 0.0, 0.0)), dot(absorb, (0.0, 1.0, 0.0))), dot(absorb, (0.0, 0.0, 1.0))), 1e-6
    )
    # Neither shadow rays nor diffuse rays are absorbed: what lights a floor comes through the water
    # once, and the floor's own material carries that (node_groups/floor.py: the sun's way down).
    # A diffuse ray leaving the floor for the sky would take it a second time.
    absorbed = 1.0 - Sock(b, light_path.outputs["Is Shadow Ray"]) - Sock(b, light_path.outputs["Is Diffuse Ray"])
    volume = _shader(b, "ShaderNodeVolumeAbsorption", d + 2)
    b.link((splat(1.0) - scale(absorb, 1.0 / a_max)).socket, volume.inputs["Color"])
    b.link((a_max * absorbed * refr_on).socket, volume.inputs["Density"])

    # Debug channels as emission.
    dbg = inp("Debug")
    half = (0.5, 0.5, 0.5)
    channels = {
        "F": F,
        "D": D,
        "G": G,
        "SPECULAR": spec,
        "FRESNEL_VIEW": F_view,
        "R": R,
        "T": T,
        "N": N,
        "V": V,
        "FOAM": foam_fac,
    }
    value = splat(0.0)
    for name, term in channels.items():
        v = scale(term, 0.5) + half if name in VECTOR_CHANNELS else splat(term)
        value = value + scale(v, equal(dbg, DEBUG[name]))
    debug = _shader(b, "ShaderNodeEmission", d + 5, Strength=1.0)
    b.link(value.socket, debug.inputs["Color"])
    gout = b.node("NodeGroupOutput", depth=d + 7)
    b.link(at_surface, gout.inputs["Shader"])
    b.link(through_volume, gout.inputs["Shader Through Volume"])
    b.link(volume.outputs["Volume"], gout.inputs["Volume"])
    b.link(debug.outputs["Emission"], gout.inputs["Debug"])
    for (name, _kind), term in zip(PASSES, (F, D, G, spec, R, T), strict=True):
        b.link(term.socket, gout.inputs[name])
    b.link(sky_below, gout.inputs["Shader Sky Below"])
    b.link(scale(seen, below).socket, gout.inputs["Sky Weight"])
    above = 1.0 - below  # the mirror's weight in surface_shader, times the share the world takes
    mirror_weight = (1.0 - foam_fac * above) * inp("Reflection") * F_view * above * sky_share
    b.link(mirror_weight.socket, gout.inputs["Sky Mirror Weight"])
    return tree


def _enum(node, prop):
    return {e.identifier for e in node.bl_rna.properties[prop].enum_items}


def _color(b, sock):
    """Colour sockets enter vector math as vectors (Blender converts implicitly)."""
    return Sock(b, sock.socket, vector=True)
