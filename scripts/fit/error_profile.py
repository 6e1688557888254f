#!/usr/bin/python3
"""Where a preset's error against Cycles sits on the key-lit views (issue 25, docs/presets.md
"Which term is the limit"): for each medium and view, the preset's image with shadows and
without, against the committed 512-sample reference, over lucent fit's pixels (the model's,
each with all eight neighbours covered), and
  - the share of the squared error in cast shadows (pixels that shadows darken by over 40 %),
    and the relative RMSE without them;
  - the relative RMSE once each channel of lucent's image is scaled by its least-squares gain
    against the reference: what is left when the image's energy is right.
Needs a build (build/server/lucent), oiiotool and python3-numpy; Debian's /usr/bin/python3.
  scripts/fit/error_profile.py MEDIUM... [--views bunny-key knot-key head-key sphere-key]
"""
import argparse
import json
import subprocess
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
FIT = ROOT / "tests/fit"
LUCENT = ROOT / "build/server/lucent"


def fits_channel(path):
    """One float channel of a FITS file, as oiiotool writes it."""
    data = path.read_bytes()
    header, offset = {}, 0
    while not data[offset:offset + 3] == b"END":
        card = data[offset:offset + 80].decode()
        if "=" in card:
            key, value = card.split("=", 1)
            header[key.strip()] = value.split("/")[0].strip()
        offset += 80
    offset = (offset + 80 + 2879) // 2880 * 2880
    width, height = int(header["NAXIS1"]), int(header["NAXIS2"])
    assert int(header["BITPIX"]) == -32
    return np.frombuffer(data[offset:offset + 4 * width * height], dtype=">f4").reshape(height, width).astype(np.float64)


def read_exr(path, channels, work):
    out = work / "channel.fits"
    planes = []
    for c in channels:
        subprocess.run(["oiiotool", str(path), "--ch", c, "-d", "float", "-o", str(out)], check=True)
        planes.append(fits_channel(out))
    return np.stack(planes, -1)


def preset_scene(medium, view, shadows):
    """The fit's scene of the view with the medium's preset, as `lucent fit` renders it."""
    presets = json.loads((ROOT / "schemas/scene.schema.json").read_text())["definitions"]["translucency"]["properties"]["preset"]["x-presets"]
    scene = json.loads((FIT / "scenes" / f"{medium}-{view}.json").read_text())
    translucency = json.loads(json.dumps(presets[medium]))
    translucency["thickness"]["bake"]["mode"] = "vertex"  # the fit scenes' bake mode
    scene["materials"][0]["translucency"] = translucency
    scene["model"]["uri"] = str(FIT / "scenes" / scene["model"]["uri"])
    scene["output"].update({"format": "exr", "exposure": 0, "antialias": "none"})
    scene.setdefault("shadows", {})["enabled"] = shadows
    return scene


def render(scene, work, name):
    scene_path, image = work / f"{name}.json", work / f"{name}.exr"
    scene_path.write_text(json.dumps(scene))
    subprocess.run([str(LUCENT), "render", str(scene_path), "-o", str(image), "-q"], check=True, stdout=subprocess.DEVNULL)
    return read_exr(image, ["R", "G", "B", "A"], work)


def interior(alpha):
    covered = alpha > 0.99
    mask = covered.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            mask &= np.roll(np.roll(covered, dy, 0), dx, 1)
    return mask


def profile(medium, view, work):
    lit, flat = (render(preset_scene(medium, view, s), work, f"{medium}-{view}-{s}") for s in (True, False))
    reference = read_exr(FIT / "references" / f"{medium}-{view}.exr", ["R", "G", "B"], work)
    mask = interior(lit[..., 3])
    image = lit[..., :3]
    squares = ((image - reference) ** 2).sum(-1)
    reference_squares = (reference ** 2).sum(-1)
    shadowed = mask & (image.mean(-1) < 0.6 * flat[..., :3].mean(-1))
    unshadowed = mask & ~shadowed
    gain = [(image[..., c][mask] * reference[..., c][mask]).sum() / (image[..., c][mask] ** 2).sum() for c in range(3)]
    scaled = ((image * np.array(gain) - reference) ** 2).sum(-1)
    relative = lambda err, where: 100 * np.sqrt(err[where].sum() / reference_squares[where].sum())
    print(f"{medium:10s} {view:11s} {relative(squares, mask):6.1f} % {100 * shadowed.sum() / mask.sum():9.1f} % "
          f"{100 * squares[shadowed].sum() / squares[mask].sum():10.1f} % {relative(squares, unshadowed):9.1f} %   "
          f"{gain[0]:.3f} {gain[1]:.3f} {gain[2]:.3f} {relative(scaled, mask):6.1f} %")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("media", nargs="+")
    parser.add_argument("--views", nargs="+", default=["bunny-key", "knot-key", "head-key", "sphere-key"])
    args = parser.parse_args()
    print("medium     view          error  shadowed   its error  without  gain r g b          gained")
    with tempfile.TemporaryDirectory() as work:
        for medium in args.media:
            for view in args.views:
                profile(medium, view, Path(work))


if __name__ == "__main__":
    main()
