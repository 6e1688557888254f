# Blender's Cycles baking what `lucent bake` bakes (docs/baking.md): ambient occlusion with
# inverted normals ("inside"), K rays a texel out to a distance, into a square map over the
# model's first UV set. The peer of bench/bake_vs_cycles.sh; run as
#   blender -b --factory-startup --python inside_ao_bake.py -- MODEL.glb OUT.exr RESOLUTION RAYS
# The model must carry TEXCOORD_0 (Cycles bakes into a UV layout; lucent makes its own or
# bakes per vertex when there is none).
# The distance is lucent's default: half the radius of the bounding sphere about the centre of
# the bounding box. Prints "cycles bake S s" for the bake call alone (import and set-up excluded).
import sys
import time

import numpy

if not hasattr(numpy, "bool"):
    numpy.bool = bool  # Debian 12's numpy dropped the alias Blender 3.4's glTF importer uses

import bpy
from mathutils import Vector

model, out, resolution, rays = sys.argv[sys.argv.index("--") + 1:][:4]
resolution, rays = int(resolution), int(rays)

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=model)
meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]

corners = [o.matrix_world @ v.co for o in meshes for v in o.data.vertices]
lo = Vector(tuple(min(c[i] for c in corners) for i in range(3)))
hi = Vector(tuple(max(c[i] for c in corners) for i in range(3)))
centre = (lo + hi) / 2
distance = 0.5 * max((c - centre).length for c in corners)

scene = bpy.context.scene
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 1  # the AO node casts the rays: `rays` of them for each texel's one sample
scene.cycles.use_denoising = False  # Debian's build has no OpenImageDenoise

image = bpy.data.images.new("thickness", resolution, resolution, float_buffer=True)
for o in meshes:
    if not o.material_slots:
        o.data.materials.append(None)
    for slot in o.material_slots:
        if slot.material is None:  # a primitive without a material: give it one to bake through
            slot.material = bpy.data.materials.new("inside_ao")
        slot.material.use_nodes = True
        tree = slot.material.node_tree
        nodes, links = tree.nodes, tree.links
        ao = nodes.new("ShaderNodeAmbientOcclusion")
        ao.inside = True
        ao.samples = rays
        ao.inputs["Distance"].default_value = distance
        emission = nodes.new("ShaderNodeEmission")
        output = next(n for n in nodes if n.type == "OUTPUT_MATERIAL")
        links.new(ao.outputs["AO"], emission.inputs["Color"])
        links.new(emission.outputs["Emission"], output.inputs["Surface"])
        target = nodes.new("ShaderNodeTexImage")
        target.image = image
        nodes.active = target

bpy.ops.object.select_all(action="DESELECT")
for o in meshes:
    o.select_set(True)
bpy.context.view_layer.objects.active = meshes[0]
start = time.time()
bpy.ops.object.bake(type="EMIT", margin=4)
print("cycles bake %.3f s" % (time.time() - start))
image.filepath_raw = out
image.file_format = "OPEN_EXR"
image.save()
