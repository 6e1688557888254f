#!/usr/bin/python3
"""Publishes the fitted presets (issue 16, docs/presets.md) from tests/fit/results/MEDIUM.json
(written by `lucent fit`, scripts/fit/fit_presets.sh):
- each result's translucency object becomes the schema's preset of that name
  (schemas/scene.schema.json, /definitions/translucency/properties/preset/x-presets);
- docs/presets.md gets the results table between its "results" markers: per medium, the
  relative RMSE against the converged reference of lucent with its default translucency, with
  the fitted preset, and of Cycles at 16 samples, on the training and the held-out views (the
  mean over the views); the time lucent takes for a view, baked afresh and with the bake kept,
  against the reference's render time (medians over the views);
- the schema's enum of preset names is the media's;
- docs/presets/MEDIUM.png: per held-out and training view, reference | default | fitted, as
  the sRGB display of the linear images (no tone map), the back-lit views at +2 EV (they are
  dark); needs oiiotool and the images `lucent fit --images` wrote to build/fit-images.
Run from the repository root."""
import json
import statistics
import subprocess
from pathlib import Path

FIT = Path("tests/fit")
SCHEMA = Path("schemas/scene.schema.json")
DOC = Path("docs/presets.md")
IMAGES = Path("build/fit-images")
PICTURES = Path("docs/presets")


def rounded(value):
    if isinstance(value, float):
        return float(f"{value:.4g}")
    if isinstance(value, list):
        return [rounded(v) for v in value]
    if isinstance(value, dict):
        return {k: rounded(v) for k, v in value.items()}
    return value


def percent(values):
    return f"{100 * statistics.mean(values):.1f} %"


def table(results):
    rows = ["| medium | views | default | fitted | Cycles 16 spp | lucent ms, baked / bake kept | Cycles 512 spp s | Cycles / lucent, baked / bake kept |",
            "|---|---|---|---|---|---|---|---|"]
    for medium, result in results.items():
        for split in ("train", "test"):
            views = [v for v in result["views"] if v["split"] == split]
            seconds = [json.loads((FIT / "references" / f"{medium}-{v['name']}.json").read_text())["seconds"] for v in views]
            baked = [v["lucentMs"] for v in views]
            kept = [v["lucentKeptBakeMs"] for v in views]
            ratio = [statistics.median(1000 * s / ms for s, ms in zip(seconds, times)) for times in (baked, kept)]
            rows.append(f"| {medium} | {'training' if split == 'train' else 'held out'} ({len(views)}) | "
                        f"{percent([v['default']['relative'] for v in views])} | {percent([v['fitted']['relative'] for v in views])} | "
                        f"{percent([v['compare']['Cycles 16 spp']['relative'] for v in views])} | "
                        f"{statistics.median(baked):.0f} / {statistics.median(kept):.0f} | {statistics.median(seconds):.1f} | "
                        f"{ratio[0]:.0f}x / {ratio[1]:.0f}x |")
    return "\n".join(rows)


def view_table(results):
    """Every view; the last column, where the reference was rendered again with another seed, is
    the relative RMSE between the two: sqrt 2 times the reference's own noise."""
    rows = ["| medium | view | split | default | fitted | Cycles 16 spp | Cycles 512 spp, seed 2 |", "|---|---|---|---|---|---|---|"]
    for medium, result in results.items():
        for v in result["views"]:
            other = v.get("compare", {}).get("Cycles, another seed")
            seed2 = f"{100 * other['relative']:.1f} %" if other else "-"
            rows.append(f"| {medium} | {v['name']} | {v['split']} | {100 * v['default']['relative']:.1f} % | "
                        f"{100 * v['fitted']['relative']:.1f} % | {100 * v['compare']['Cycles 16 spp']['relative']:.1f} % | "
                        f"{seed2} |")
    return "\n".join(rows)


def presets_table(results):
    rows = ["| preset | power | distortion | ambient | scale | tint | wrap | diffuse scale | bake (lengths in m) |", "|---|---|---|---|---|---|---|---|---|"]
    for medium, result in results.items():
        t = rounded(result["translucency"])
        bake = t["thickness"]["bake"]
        if bake.get("law") == "transmittance":
            law = f"transmittance, meanFreePath {bake['meanFreePath']}"
        else:
            law = f"occlusion, maxDistance {bake['maxDistance']}, falloff {bake['falloff']}"
        rows.append(f"| `{medium}` | {t['power']} | {t['distortion']} | {t['ambient']} | {t['scale']} | {t['tint']} | {t['wrap']} | {t['diffuseScale']} | {law} |")
    return "\n".join(rows)


def picture(medium, result):
    tiles = []
    views = sorted(result["views"], key=lambda v: (v["split"] != "test", v["name"]))
    for v in views:
        gain = 4 if v["name"].endswith("back") else 1
        for image in (FIT / "references" / f"{medium}-{v['name']}.exr", IMAGES / medium / f"{v['name']}-default.exr",
                      IMAGES / medium / f"{v['name']}-fitted.exr"):
            tiles += [str(image), "--ch", "R,G,B", "--mulc", str(gain)]
    PICTURES.mkdir(exist_ok=True)
    subprocess.run(["oiiotool", *tiles, "--mosaic:pad=4", f"6x{len(views) // 2}", "--colorconvert", "linear", "sRGB", "-d", "uint8",
                    "-o", str(PICTURES / f"{medium}.png")], check=True)


def main():
    media = [m["name"] for m in json.loads((FIT / "media.json").read_text())["media"]]
    results = {m: json.loads((FIT / "results" / f"{m}.json").read_text()) for m in media}
    schema = json.loads(SCHEMA.read_text())
    preset = schema["definitions"]["translucency"]["properties"]["preset"]
    preset["enum"] = media
    preset["x-presets"] = {m: r["translucency"] for m, r in results.items()}
    SCHEMA.write_text(json.dumps(schema, indent=2, ensure_ascii=False) + "\n")
    doc = DOC.read_text()
    begin, end = "<!-- results: scripts/fit/publish_presets.py -->", "<!-- /results -->"
    body = "\n\n".join([table(results), presets_table(results), view_table(results)])
    DOC.write_text(doc[:doc.index(begin) + len(begin)] + "\n" + body + "\n" + doc[doc.index(end):])
    for medium, result in results.items():
        picture(medium, result)


main()
