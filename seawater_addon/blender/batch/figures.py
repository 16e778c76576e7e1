# SPDX-License-Identifier: GPL-3.0-or-later
"""Render every sample scene with both engines and write a contact sheet."""

from __future__ import annotations

import html
from pathlib import Path

from ...core import agreement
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
        row["agreement"] = pair_agreement(out_dir, row)
        if row["agreement"] is not None:
            log(f"{spec.name}: EEVEE vs Cycles {row['agreement']}")
        rows.append(row)
    write_contact_sheet(out_dir, rows, engines)
    return rows, failed


def pair_agreement(out_dir: Path, row):
    """EEVEE against Cycles for a row with both images (core.agreement), else None."""
    if not {"eevee", "cycles"} <= row["images"].keys():
        return None
    eevee, cycles = (images.read_image(out_dir / row["images"][e]) for e in ("eevee", "cycles"))
    return agreement.agreement(eevee, cycles)


def write_contact_sheet(out_dir: Path, rows, engines):
    cols = (["texture"] if any("texture" in r["images"] for r in rows) else []) + [e.lower() for e in engines]
    md = [
        "# Sea Water: the paper's figures, regenerated",
        "",
        "EEVEE vs Cycles: the mean absolute difference of display values and the share of 5x5 blocks "
        "differing by more than 0.05 (core.agreement).",
        "",
        "| figure | " + " | ".join(cols) + " | EEVEE vs Cycles |",
        "|---" * (len(cols) + 2) + "|",
    ]
    for r in rows:
        cells = [f"![{r['name']} {c}]({r['images'][c]})" if c in r["images"] else "" for c in cols]
        measure = str(r["agreement"]) if r.get("agreement") is not None else ""
        md.append(f"| **{r['name']}**<br>{r['description']} | " + " | ".join(cells) + f" | {measure} |")
    (out_dir / "index.md").write_text("\n".join(md) + "\n")
    body = []
    for r in rows:
        imgs = "".join(
            f'<figure><img src="{html.escape(r["images"][c])}" width="320"><figcaption>{c}</figcaption></figure>'
            for c in cols
            if c in r["images"]
        )
        measure = f"<p>EEVEE vs Cycles: {html.escape(str(r['agreement']))}</p>" if r.get("agreement") else ""
        body.append(
            f"<section><h2>{html.escape(r['name'])}</h2><p>{html.escape(r['description'])}</p>"
            f'<div style="display:flex;gap:8px">{imgs}</div>{measure}</section>'
        )
    (out_dir / "index.html").write_text(
        "<!doctype html><meta charset=utf-8><title>Sea Water figures</title>"
        "<style>body{font-family:sans-serif}figure{margin:0}</style>"
        "<h1>Sea Water: the paper's figures, regenerated</h1>" + "".join(body) + "\n"
    )
