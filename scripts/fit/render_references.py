#!/usr/bin/python3
"""The translucency fit's data (issue 16, docs/presets.md), under tests/fit/:
- scenes/MEDIUM-VIEW.json: a lucent scene for every medium of media.json and view of
  views.json: the view's model, camera and lights; a black world; one material override
  with the medium's albedo as base colour, the surface's roughness, and lucent's default
  translucency (a vertex bake: the fit rebakes at every maxDistance it tries);
- MEDIUM.fit.json: the manifest `lucent fit` reads: each view's scene, its reference, its
  split (train or test), and what else to compare with the reference (Cycles at 16 samples);
- references/MEDIUM-VIEW.exr: Cycles' render of the scene (scripts/fit/cycles_reference.py),
  --samples a pixel (seed 0), and MEDIUM-VIEW-16spp.exr (seed 1); with --noise, instead,
  MEDIUM-VIEW-seed2.exr at --samples (seed 2), to measure the reference's own noise (the
  manifests compare it with the reference where it exists);
- with --series N... --series-dir DIR, instead, DIR/MEDIUM-VIEW-Nspp.exr of every held-out view at
  each sample count N (seed 3): the Cycles points of bench/physics_error_vs_time.sh.
Blender runs Debian's python3, so the script is run as itself (its shebang), not by another
interpreter whose modules Blender would then look for; it needs python3-numpy.
Run from the repository root:  scripts/fit/render_references.py [--samples 512] [--scenes-only] [--noise]
  [--series N... --series-dir DIR] [--only NAME...]
"""
import argparse
import json
import math
import subprocess
from pathlib import Path

ROOT = Path("tests/fit")
RESOLUTION = 256
QUICK_SAMPLES = 16


def diffusion_length(medium):
    """1 / sigma_tr in metres a channel, sigma_tr = sqrt(3 sigmaA (sigmaA + sigmaS')) (Jensen et al. 2001,
    the dipole's effective extinction): how far diffuse light travels in the medium before it falls to 1/e,
    where the transmittance law (docs/baking.md) starts its fit."""
    return [round(1e-3 / math.sqrt(3 * a * (a + s)), 7) for s, a in zip(medium["sigmaS"], medium["sigmaA"])]


def scene_for(medium, surface, view):
    scene = dict(view["scene"])
    scene["model"] = {"uri": "../" + view["scene"]["model"]["uri"]}
    bake = {"mode": "vertex", "meanFreePath": diffusion_length(medium)}  # the occlusion law does not read it
    return {
        "version": 1, **scene,
        "ambient": {"intensity": 0}, "environment": None,
        "materials": [{"match": "*", "baseColorFactor": medium["albedo"] + [1], "metallicFactor": 0,
                       "roughnessFactor": surface["roughness"],
                       "translucency": {"thickness": {"bake": bake}}}],
        "output": {"width": RESOLUTION, "height": RESOLUTION, "format": "exr", "antialias": "none"},
    }


def write_data():
    media = json.loads((ROOT / "media.json").read_text())
    views = json.loads((ROOT / "views.json").read_text())["views"]
    (ROOT / "scenes").mkdir(exist_ok=True)
    jobs = []
    for medium in media["media"]:
        entries = []
        for view in views:
            name = f"{medium['name']}-{view['name']}"
            (ROOT / "scenes" / f"{name}.json").write_text(json.dumps(scene_for(medium, media["surface"], view), indent=2) + "\n")
            compare = {"Cycles 16 spp": f"references/{name}-16spp.exr"}
            if (ROOT / "references" / f"{name}-seed2.exr").exists():
                compare["Cycles, another seed"] = f"references/{name}-seed2.exr"
            entries.append({"name": view["name"], "split": view["split"], "scene": f"scenes/{name}.json",
                            "reference": f"references/{name}.exr", "compare": compare})
            jobs.append((name, medium, media["surface"], view["split"]))
        (ROOT / f"{medium['name']}.fit.json").write_text(json.dumps({"medium": medium["name"], "views": entries}, indent=2) + "\n")
    return jobs


def cycles(name, medium, surface, out, samples, seed):
    with out.with_suffix(".log").open("w") as log:
        subprocess.run(["blender", "-b", "--factory-startup", "--python-exit-code", "1", "--python", "scripts/fit/cycles_reference.py", "--",
                        str(ROOT / "scenes" / f"{name}.json"), str(out), "--mean-free-path", *map(str, medium["meanFreePath"]),
                        "--ior", str(surface["ior"]), "--anisotropy", str(surface["anisotropy"]),
                        "--samples", str(samples), "--seed", str(seed)], check=True, stdout=log, stderr=subprocess.STDOUT)
    out.with_suffix(".log").unlink()
    print(f"{out}: {json.loads(out.with_suffix('.json').read_text())['seconds']} s", flush=True)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--samples", type=int, default=512)
    parser.add_argument("--scenes-only", action="store_true")
    parser.add_argument("--noise", action="store_true")
    parser.add_argument("--only", nargs="*")
    parser.add_argument("--series", type=int, nargs="*")
    parser.add_argument("--series-dir", type=Path)
    args = parser.parse_args()
    jobs = write_data()
    if args.scenes_only:
        return
    references = ROOT / "references"
    references.mkdir(exist_ok=True)
    if args.series:
        args.series_dir.mkdir(parents=True, exist_ok=True)
    for name, medium, surface, split in jobs:
        if args.only and name not in args.only:
            continue
        if args.series:
            for samples in args.series if split == "test" else []:
                out = args.series_dir / f"{name}-{samples}spp.exr"
                if not out.exists():
                    cycles(name, medium, surface, out, samples, 3)
            continue
        if args.noise:
            cycles(name, medium, surface, references / f"{name}-seed2.exr", args.samples, 2)
            continue
        cycles(name, medium, surface, references / f"{name}.exr", args.samples, 0)
        cycles(name, medium, surface, references / f"{name}-16spp.exr", QUICK_SAMPLES, 1)
    write_data()  # the manifests name the seed-2 renders that now exist


main()
