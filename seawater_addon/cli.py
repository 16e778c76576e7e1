# SPDX-License-Identifier: GPL-3.0-or-later
"""Command line: ``python -m seawater_addon render|normal-map ...`` (see --help).

Errors in options, scene files or paths are one line on stderr and exit code 2; a render
whose frames did not all get written exits 1; success exits 0.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import time
from pathlib import Path

from .core import frames as F
from .core.normalmap import NORMAL_MAP
from .core.params import ParameterError
from .core.scene_file import load_scene

EXIT_FAILED_FRAMES = 1
EXIT_USAGE = 2


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, no usage dump, no traceback
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message}\n")


def _positive_int(lo, hi):
    # argparse prefixes the message with "argument --flag: "
    def parse(text):
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer {lo}..{hi}, got {text!r}") from None
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"expected an integer {lo}..{hi}, got {v}")
        return v

    return parse


def _spec_arg(spec):
    def parse(text):
        try:
            return spec.check(spec.kind(text))
        except (ValueError, ParameterError):
            raise argparse.ArgumentTypeError(f"expected {spec.describe()}, got {text!r}") from None

    return parse


def build_parser():
    p = _Parser(prog="seawater", description="Sea water for Blender: batch renders and texture generation.")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    r = sub.add_parser(
        "render", help="render a scene file", description="Render a scene file (TOML) in the background."
    )
    r.add_argument("scene", nargs="?", help="scene file, e.g. sample_scenes/default.toml")
    r.add_argument("--engine", type=str.upper, choices=["EEVEE", "CYCLES"], help="override [render] engine")
    r.add_argument("--frames", help="A or A-B (default: the scene's frame_start-frame_end)")
    r.add_argument("--chunk", help="i/n: render only the i-th of n equal parts of the frames (render farms)")
    r.add_argument("--out", default="out", help="output folder (default: out)")
    r.add_argument("--resolution", help="WxH, e.g. 640x360")
    r.add_argument("--samples", type=_positive_int(1, 65536), help="samples per pixel")
    r.add_argument("--format", type=str.upper, choices=["PNG", "EXR"], help="override [render] format")
    r.add_argument(
        "--passes",
        action="store_true",
        help="with --format exr: a multilayer EXR with the light model's terms (F, D, G, specular, R, T)",
    )
    r.add_argument("--overwrite", action="store_true", help="re-render frames that already exist")
    r.add_argument(
        "--save-blend",
        metavar="FILE",
        help="also save the built scene as a .blend (renders without the add-on); an existing one is kept",
    )
    r.add_argument("--overwrite-blend", action="store_true", help="with --save-blend: replace an existing .blend")
    r.add_argument(
        "--progress",
        choices=["human", "openjd"],
        default="human",
        help="openjd: also print openjd_progress/openjd_status lines for an Open Job Description scheduler",
    )
    r.add_argument(
        "--verify",
        metavar="DIR",
        help="render nothing: check that DIR holds every frame of the scene (or, with no scene, every frame "
        "of its manifest), unchanged and rendered from this scene file",
    )

    f = sub.add_parser(
        "figures",
        help="render every sample scene with both engines and a contact sheet",
        description="Render sample_scenes/*.toml with EEVEE and Cycles into a folder with index.md/.html.",
    )
    f.add_argument("scenes", nargs="*", help="scene files (default: sample_scenes/*.toml)")
    f.add_argument("--out", default="out/figures", help="output folder (default: out/figures)")
    f.add_argument("--engines", default="eevee,cycles", help="comma-separated engines (default: eevee,cycles)")
    f.add_argument("--resolution", help="WxH for every figure")
    f.add_argument("--samples", type=_positive_int(1, 65536), help="samples per pixel")

    n = sub.add_parser(
        "normal-map",
        help="write the sphere-disc normal map",
        description="Write the paper's TexGenSphereNormalMap texture (PNG or EXR).",
    )
    n.add_argument(
        "--resolution", type=_spec_arg(NORMAL_MAP["resolution"]), default=10, help="discs per row and column"
    )
    n.add_argument(
        "--bump-radius", type=_spec_arg(NORMAL_MAP["bump_radius"]), default=0.5, help="disc radius in cell units"
    )
    n.add_argument("--size", type=_spec_arg(NORMAL_MAP["size"]), default=1024, help="image side in pixels")
    n.add_argument("--depth", help="PNG: 8 or 16 (default 16); EXR: half or float (default half)")
    n.add_argument("-o", "--output", required=True, help="output file, .png or .exr")
    n.add_argument("--overwrite", action="store_true", help="replace an existing file")
    return p


def _fail(message):
    print(f"seawater: error: {message}", file=sys.stderr)
    return EXIT_USAGE


def cmd_render(args):
    from dataclasses import replace

    if args.scene is None and args.verify is None:
        return _fail("render: a scene file is needed (or --verify DIR alone)")
    if args.verify is not None:
        return _verify(args)
    try:
        spec = load_scene(args.scene)
        render = dict(spec.render)
        if args.engine:
            render["engine"] = args.engine
        if args.format:
            render["format"] = args.format
        if args.resolution:
            render["resolution"] = F.parse_resolution(args.resolution)
        if args.samples:
            render["samples"] = args.samples
        if args.passes and render["format"] != "EXR":
            raise ParameterError('--passes: needs EXR output (--format exr or [render] format = "EXR")')
        spec = replace(spec, render=render)
        frames = _frames(args, render)
        render["frame_start"], render["frame_end"] = frames[0], frames[-1]
        out = Path(args.out)
        _check_out_dir(out)
        todo = [
            f
            for f in frames
            if args.overwrite or not F.frame_path(out, spec.name, render["engine"], f, render["format"]).exists()
        ]
        width, height = render["resolution"]
        need = F.frames_bytes(width, height, render["format"], len(todo), args.passes)
        F.check_free_space(shutil.disk_usage(out).free, need, out)
        save_blend = args.save_blend and _blend_to_save(Path(args.save_blend), args.overwrite_blend)
        job = _job(args.scene, render)
    except ParameterError as e:
        return _fail(str(e))

    from .blender import compat
    from .blender.batch import renderer, scene_build, session

    session.start()
    try:
        scene = scene_build.build_scene(spec)
    except ParameterError as e:
        return _fail(str(e))
    session.make_current(scene)
    if args.passes:
        from .blender.look import shading

        for mat in {o.active_material for o in scene.objects if shading.surface_node(o.active_material)}:
            shading.add_passes(mat, scene.view_layers[0])
        compat.use_multilayer_exr(scene.render.image_settings)
    if save_blend:
        session.save_blend(scene, args.save_blend)
        print(f"saved {args.save_blend}")
    elif args.save_blend:
        print(f"kept {args.save_blend} (exists; --overwrite-blend replaces it)")
    t0 = time.perf_counter()
    result = renderer.render_frames(
        scene,
        frames,
        out,
        spec.name,
        render["engine"],
        render["format"],
        args.overwrite,
        job=job,
        progress=_openjd_progress if args.progress == "openjd" else None,
    )
    total = time.perf_counter() - t0
    print(
        f"{len(result.written)} written, {len(result.skipped)} skipped, {len(result.failed)} failed "
        f"of {len(frames)} frames in {total:.1f} s"
    )
    for frame, msg in sorted(result.failed.items()):
        print(f"failed frame {frame}: {msg}", file=sys.stderr)
    return 0 if result.ok else EXIT_FAILED_FRAMES


def _frames(args, render):
    """The frames this run renders: --frames (or the scene's range), then its --chunk."""
    if args.frames is not None:  # an empty value (an unset farm variable) is an error, not "all"
        first, last = F.parse_frames(args.frames)
    else:
        first, last = render["frame_start"], render["frame_end"]
    return F.chunk_frames(first, last, F.parse_chunk(args.chunk) if args.chunk is not None else (1, 1))


def _job(scene_path, render):
    """What every frame's manifest entry says of the run that made it."""
    from .core import manifest

    try:
        scene_hash = manifest.file_sha256(scene_path)
    except OSError as e:
        raise ParameterError(f"{scene_path}: cannot read the scene file ({e.strerror})") from None
    return {
        "engine": render["engine"],
        "samples": render["samples"],
        "resolution": list(render["resolution"]),
        "format": render["format"],
        "scene": str(scene_path),
        "scene_sha256": scene_hash,
        "addon_version": manifest.addon_version(),
    }


def _openjd_progress(done, total, message):
    # Open Job Description reads these lines from a task's stdout (its progress bar and status).
    print(f"openjd_progress: {100.0 * done / total:.1f}")
    print(f"openjd_status: {message}")


def _verify(args):
    from .core import manifest

    out = Path(args.verify)
    try:
        if not out.is_dir():
            raise ParameterError(f"--verify: {out} is not a folder")
        if args.scene is None:
            problems = manifest.verify_folder(out)
        else:
            spec = load_scene(args.scene)
            render = dict(spec.render)
            for key in ("engine", "format"):
                if getattr(args, key):
                    render[key] = getattr(args, key)
            files = {
                f: F.frame_path(out, spec.name, render["engine"], f, render["format"]).name
                for f in _frames(args, render)
            }
            problems = manifest.verify(out, files, _job(args.scene, render)["scene_sha256"])
    except ParameterError as e:
        return _fail(str(e))
    except OSError as e:  # a frame that cannot be read back
        return _fail(f"--verify: {e.filename or out}: {e.strerror or e}")
    for p in problems:
        print(f"seawater: verify: {p}", file=sys.stderr)
    print(f"{out}: {'verified' if not problems else f'{len(problems)} problems'}")
    return 0 if not problems else EXIT_FAILED_FRAMES


def _check_out_dir(out: Path):
    if out.exists() and not out.is_dir():
        raise ParameterError(f"--out: {out} exists and is not a folder")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ParameterError(f"--out: cannot write to {out} ({e.strerror or e})") from None
    F.check_writable(out, "--out")


def _blend_to_save(path: Path, overwrite):
    """Whether --save-blend writes ``path``: once, so that resumed runs and other chunks keep it."""
    if path.suffix != ".blend":
        raise ParameterError(f"--save-blend: expected a .blend file, got {str(path)!r}")
    if not path.parent.is_dir():
        raise ParameterError(f"--save-blend: folder {path.parent} does not exist")
    if path.exists() and not path.is_file():
        raise ParameterError(f"--save-blend: {path} exists and is not a file")
    return overwrite or not path.exists()


def cmd_normal_map(args):
    from .blender.look import images
    from .core.normalmap import TexGenSphereNormalMap

    try:
        gen = TexGenSphereNormalMap(args.resolution, args.bump_radius)
        images.check_output(args.output, args.overwrite, "--output")
        t0 = time.perf_counter()
        pixels = gen.image(args.size, args.size)
        path = images.write_image(args.output, pixels, depth=args.depth, overwrite=args.overwrite, label="--output")
    except ParameterError as e:
        return _fail(str(e))
    print(f"{path} ({args.size}x{args.size}, {time.perf_counter() - t0:.2f} s)")
    return 0


def cmd_figures(args):
    from .core.scene_file import ENGINES

    try:
        scenes = [Path(p) for p in args.scenes] or sorted(Path("sample_scenes").glob("*.toml"))
        if not scenes:
            raise ParameterError("scenes: no scene files given and none in sample_scenes/")
        engines = tuple(e.strip().upper() for e in args.engines.split(","))
        for e in engines:
            if e not in ENGINES:
                raise ParameterError(f"--engines: expected eevee and/or cycles, got {e.lower()!r}")
        resolution = F.parse_resolution(args.resolution) if args.resolution else None
        for s in scenes:
            load_scene(s)  # every file is checked before the first render
        _check_out_dir(Path(args.out))
    except ParameterError as e:
        return _fail(str(e))
    from .blender.batch import figures, session

    session.start()
    rows, failed = figures.render_figures(scenes, args.out, engines, resolution, args.samples)
    print(f"{Path(args.out) / 'index.html'}: {len(rows)} scenes, {len(failed)} failed renders")
    for msg in failed:
        print(f"failed: {msg}", file=sys.stderr)
    return 0 if not failed else EXIT_FAILED_FRAMES


def main(argv=None):
    args = build_parser().parse_args(argv)
    return {"render": cmd_render, "normal-map": cmd_normal_map, "figures": cmd_figures}[args.command](args)
