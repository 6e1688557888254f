# Cycles' physically based rendering of a lucent scene (issue 16, docs/presets.md): the
# reference the cheap translucency is fitted to. Run as
#   blender -b --factory-startup --python scripts/fit/cycles_reference.py -- \
#       SCENE.json OUT.exr --mean-free-path R G B [--ior 1.4] [--anisotropy 0] [--samples 256] [--seed 0] [--subsurface 1]
# SCENE.json is a lucent scene (scene.md) and is read as lucent reads it, for the parts a
# reference needs; anything else is refused, not approximated:
# - model: its uri, relative to the scene file, imported with Blender's glTF importer; the
#   importer turns glTF's +Y up into Blender's +Z up, (x, y, z) -> (x, -z, y), and every
#   position and direction below is turned the same way;
# - camera: explicit position, target, up and yfov (perspective);
# - lights: point (candela) and directional (lux), with colour; no spot; at least one;
# - materials: one override matching "*" with baseColorFactor, metallicFactor, roughnessFactor.
#   Every material of the model becomes one Principled BSDF with that base colour, random-walk
#   subsurface scattering of that albedo (Subsurface Color = base colour, Subsurface 1) and the
#   given mean free path per channel in mm (Subsurface Radius, converted to metres);
# - ambient must be 0 and environment null: the world is black;
# - output: width and height (format exr, antialias read as lucent's fit reads it: none). The
#   image is scene-linear half-float RGBA, alpha 0 off the model.
# Units (lucent's shading.md L1, L2 against Cycles): a point light of I candela gives
# E = I / d^2; a Cycles point light of P watts gives E = P / (4 pi d^2) in the same units, so
# P = 4 pi I, radius 0 (a point, as in lucent). A directional light of E lux is a sun of
# strength E, angle 0. Exposure 0 on both sides.
# Settings for an unbiased reference: no denoising (Debian's Blender has none), no clamping, no
# glossy filter, a 1-pixel box filter (each pixel the mean over its area), all cores.
# Writes OUT.exr and OUT.json: samples, seed, render seconds, Blender version.
import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy

if not hasattr(numpy, "bool"):
    numpy.bool = bool  # Debian 12's numpy dropped the alias Blender 3.4's glTF importer uses

import bpy
from mathutils import Matrix, Vector


def refuse(pointer, why):
    sys.exit(f"cycles_reference: {pointer}: {why}")


def arguments():
    parser = argparse.ArgumentParser(prog="cycles_reference.py")
    parser.add_argument("scene")
    parser.add_argument("out")
    parser.add_argument("--mean-free-path", type=float, nargs=3, required=True, metavar=("R", "G", "B"))
    parser.add_argument("--ior", type=float, default=1.4)
    parser.add_argument("--anisotropy", type=float, default=0.0)
    # 0 renders the same surface opaque (Principled diffuse, no scattering): how far Cycles'
    # BSDF alone is from the glTF BRDF of the same base colour (presets.md, the diffuse scale).
    parser.add_argument("--subsurface", type=float, default=1.0)
    parser.add_argument("--samples", type=int, default=256)
    parser.add_argument("--seed", type=int, default=0)
    return parser.parse_args(sys.argv[sys.argv.index("--") + 1:])


def blender_vector(v):
    return Vector((v[0], -v[2], v[1]))


def only_keys(value, pointer, allowed):
    for key in value:
        if key not in allowed:
            refuse(f"{pointer}/{key}", "not read by the Cycles reference")


def check_scene(scene):
    only_keys(scene, "", {"version", "model", "camera", "lights", "ambient", "environment", "materials", "output"})
    if scene.get("environment", {}) is not None:
        refuse("/environment", "must be null: the reference's world is black")
    if scene.get("ambient", {}).get("intensity", 0.03) != 0:
        refuse("/ambient/intensity", "must be 0: the reference's world is black")
    materials = scene.get("materials", [])
    if len(materials) != 1 or materials[0].get("match") != "*":
        refuse("/materials", "must be one override matching \"*\"")
    only_keys(materials[0], "/materials/0", {"match", "baseColorFactor", "metallicFactor", "roughnessFactor", "translucency"})
    for key in ("baseColorFactor", "metallicFactor", "roughnessFactor"):
        if key not in materials[0]:  # lucent would use the model's own: say it, so both agree
            refuse(f"/materials/0/{key}", "must be given: the reference replaces the model's materials")
    if not scene.get("lights"):
        refuse("/lights", "must be given: without them lucent lights the model with its own lights or its rig")
    output = scene.get("output", {})
    only_keys(output, "/output", {"width", "height", "format", "antialias"})
    if output.get("format", "exr") != "exr":
        refuse("/output/format", "must be exr: the reference is scene-linear")


def import_model(scene, scene_path):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=str(scene_path.parent / scene["model"]["uri"]))
    for o in list(bpy.context.scene.objects):
        if o.type not in {"MESH", "EMPTY"}:  # the model's own cameras and lamps are not the scene's
            bpy.data.objects.remove(o)
    return [o for o in bpy.context.scene.objects if o.type == "MESH"]


def medium_material(override, args):
    material = bpy.data.materials.new("medium")
    material.use_nodes = True
    bsdf = material.node_tree.nodes["Principled BSDF"]
    colour = list(override["baseColorFactor"])[:3] + [1]
    bsdf.inputs["Base Color"].default_value = colour
    bsdf.inputs["Subsurface"].default_value = args.subsurface  # Blender 3.x: the radius is multiplied by it
    bsdf.inputs["Subsurface Color"].default_value = colour
    bsdf.inputs["Subsurface Radius"].default_value = [mm / 1000 for mm in args.mean_free_path]
    bsdf.inputs["Subsurface IOR"].default_value = args.ior
    bsdf.inputs["Subsurface Anisotropy"].default_value = args.anisotropy
    bsdf.inputs["Metallic"].default_value = override["metallicFactor"]
    bsdf.inputs["Roughness"].default_value = override["roughnessFactor"]
    bsdf.inputs["Specular"].default_value = 0.5  # f0 = 0.04, glTF's dielectric
    bsdf.subsurface_method = "RANDOM_WALK"
    return material


def place_camera(camera):
    only_keys(camera, "/camera", {"position", "target", "up", "yfov"})
    if "position" not in camera or "target" not in camera:
        refuse("/camera", "must be explicit: position and target")
    position, target = blender_vector(camera["position"]), blender_vector(camera["target"])
    up = blender_vector(camera.get("up", [0, 1, 0]))
    forward = (target - position).normalized()
    right = forward.cross(up).normalized()
    true_up = right.cross(forward)
    rotation = Matrix((right, true_up, -forward)).transposed().to_4x4()
    data = bpy.data.cameras.new("camera")
    data.sensor_fit = "VERTICAL"
    data.angle_y = math.radians(camera.get("yfov", 40))
    data.clip_start, data.clip_end = 1e-3, 1e3
    obj = bpy.data.objects.new("camera", data)
    obj.matrix_world = Matrix.Translation(position) @ rotation
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.scene.camera = obj


def add_light(light, pointer):
    kind = light.get("type")
    only_keys(light, pointer, {"type", "position", "direction", "color", "intensity"})
    if kind == "point":
        data = bpy.data.lights.new("light", "POINT")
        data.energy = 4 * math.pi * light.get("intensity", 10)
        data.shadow_soft_size = 0
    elif kind == "directional":
        data = bpy.data.lights.new("light", "SUN")
        data.energy = light.get("intensity", 3)
        data.angle = 0
    else:
        refuse(f"{pointer}/type", f"{kind} is not read by the Cycles reference")
    data.color = light.get("color", [1, 1, 1])
    obj = bpy.data.objects.new("light", data)
    if kind == "point":
        obj.location = blender_vector(light["position"])
    else:  # a sun shines along its local -Z
        travel = blender_vector(light["direction"]).normalized()
        obj.rotation_euler = travel.to_track_quat("-Z", "Y").to_euler()
    bpy.context.scene.collection.objects.link(obj)


def configure_render(scene, args):
    render = bpy.context.scene.render
    cycles = bpy.context.scene.cycles
    render.engine = "CYCLES"
    cycles.device = "CPU"
    cycles.samples = args.samples
    cycles.seed = args.seed
    cycles.use_denoising = False
    cycles.use_adaptive_sampling = False
    cycles.sample_clamp_direct = cycles.sample_clamp_indirect = 0
    cycles.blur_glossy = 0
    cycles.pixel_filter_type = "BOX"
    cycles.filter_width = 1.0
    render.film_transparent = True
    output = scene.get("output", {})
    render.resolution_x, render.resolution_y = output.get("width", 512), output.get("height", 512)
    render.resolution_percentage = 100
    bpy.context.scene.view_settings.view_transform = "Standard"
    bpy.context.scene.view_settings.exposure = 0
    settings = render.image_settings
    settings.file_format, settings.color_mode, settings.color_depth, settings.exr_codec = "OPEN_EXR", "RGBA", "16", "ZIP"
    world = bpy.data.worlds.new("black")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0
    bpy.context.scene.world = world


def main():
    args = arguments()
    scene_path = Path(args.scene)
    scene = json.loads(scene_path.read_text())
    check_scene(scene)
    meshes = import_model(scene, scene_path)
    material = medium_material(scene["materials"][0], args)
    for o in meshes:
        o.data.materials.clear()
        o.data.materials.append(material)
    place_camera(scene.get("camera", {}))
    for i, light in enumerate(scene.get("lights", [])):
        add_light(light, f"/lights/{i}")
    configure_render(scene, args)
    bpy.context.scene.render.filepath = args.out
    start = time.monotonic()
    bpy.ops.render.render(write_still=True)
    seconds = time.monotonic() - start
    Path(args.out).with_suffix(".json").write_text(json.dumps(
        {"samples": args.samples, "seed": args.seed, "seconds": round(seconds, 2), "blender": bpy.app.version_string}) + "\n")
    print(f"cycles render {seconds:.2f} s")


main()
