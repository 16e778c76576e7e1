# SPDX-License-Identifier: GPL-3.0-or-later
"""Render every sample scene with both engines and write a contact sheet."""

from __future__ import annotations

import html
from pathlib import Path

from ...core.scene_file import load_scene
from ..look import images
from . import render_setup, renderer, scene_build, session


def render_figures(scene_files, out_dir, engines=("EEVEE", "CYCLES"), resolution=None, samples=None, log=print):
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    rows, failed = [], []
    for path in scene_files:
        spec = load_scene(path)
        scene = scene_build.build_scene(spec)
        session.make_current(scene)
        row = {"name": spec.name, "description": spec.description, "images": {}}
        if spec.sphere["enabled"]:
            from ...core.normalmap import TexGenSphereNormalMap

            tex = out_dir / f"{spec.name}_texture.png"
            gen = TexGenSphereNormalMap(spec.sphere["resolution"], spec.sphere["bump_radius"])
            images.write_image(tex, gen.image(512), depth="8", overwrite=True)
            row["images"]["texture"] = tex.name
        for engine in engines:
            render_setup.configure(
                scene,
                engine,
                samples=samples or spec.render["samples"],
                resolution=resolution or spec.render["resolution"],
                deterministic=True,
            )
            res = renderer.render_frames(
                scene, [spec.render["frame_start"]], out_dir, spec.name, engine, overwrite=True, log=log
            )
            if res.ok:
                row["images"][engine.lower()] = f"{spec.name}_{engine.lower()}_{spec.render['frame_start']:04d}.png"
            else:
                failed.extend(f"{spec.name} {engine}: {m}" for m in res.failed.values())
        rows.append(row)
    write_contact_sheet(out_dir, rows, engines)
    return rows, failed


def write_contact_sheet(out_dir: Path, rows, engines):
    cols = (["texture"] if any("texture" in r["images"] for r in rows) else []) + [e.lower() for e in engines]
    md = [
        "# Sea Water: the paper's figures, regenerated",
        "",
        "| figure | " + " | ".join(cols) + " |",
        "|---" * (len(cols) + 1) + "|",
    ]
    for r in rows:
        cells = [f"![{r['name']} {c}]({r['images'][c]})" if c in r["images"] else "" for c in cols]
        md.append(f"| **{r['name']}**<br>{r['description']} | " + " | ".join(cells) + " |")
    (out_dir / "index.md").write_text("\n".join(md) + "\n")
    body = []
    for r in rows:
        imgs = "".join(
            f'<figure><img src="{html.escape(r["images"][c])}" width="320"><figcaption>{c}</figcaption></figure>'
            for c in cols
            if c in r["images"]
        )
        body.append(
            f"<section><h2>{html.escape(r['name'])}</h2><p>{html.escape(r['description'])}</p>"
            f'<div style="display:flex;gap:8px">{imgs}</div></section>'
        )
    (out_dir / "index.html").write_text(
        "<!doctype html><meta charset=utf-8><title>Sea Water figures</title>"
        "<style>body{font-family:sans-serif}figure{margin:0}</style>"
        "<h1>Sea Water: the paper's figures, regenerated</h1>" + "".join(body) + "\n"
    )
