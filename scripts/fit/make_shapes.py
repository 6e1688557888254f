#!/usr/bin/python3
"""The shapes of the translucency fit (issue 16), written to tests/fit/shapes/.

Every shape is centred on the origin and scaled so that the half diagonal of its bounding box
is RADIUS metres: one physical size for all three, because subsurface scattering depends on
the size of an object against the medium's mean free path (a 10 cm marble figure and a 2 m one
look different), and the fitted presets carry lengths in metres.
- sphere.glb: a UV sphere (128 x 64 quads, analytic normals), written here;
- head.glb:   LeePerrySmith's mesh (tests/assets/LeePerrySmith), a closed organic model;
- bunny.glb:  the 5k Stanford bunny (tests/assets/StanfordBunny-5k), thin ears.
The two models keep their bytes: a new root node carries the scale and the translation, and
the scene holds only that node (the head's camera and lamp nodes are left out).
Run from the repository root: scripts/fit/make_shapes.py
"""
import json
import math
import struct
from pathlib import Path

RADIUS = 0.05
OUT = Path("tests/fit/shapes")


def read_glb(path):
    data = path.read_bytes()
    json_length = struct.unpack_from("<I", data, 12)[0]
    document = json.loads(data[20:20 + json_length])
    bin_start = 20 + json_length
    bin_length = struct.unpack_from("<I", data, bin_start)[0]
    return document, data[bin_start + 8:bin_start + 8 + bin_length]


def write_glb(path, document, binary):
    text = json.dumps(document, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    total = 12 + 8 + len(text) + 8 + len(binary)
    path.write_bytes(struct.pack("<III", 0x46546C67, 2, total) + struct.pack("<II", len(text), 0x4E4F534A) + text +
                     struct.pack("<II", len(binary), 0x004E4942) + binary)


def mesh_bounds(document, node_index, lo, hi):
    """Bounds of the POSITION accessors under a node; the models' nodes carry no transform
    beyond a unit scale, which this asserts."""
    node = document["nodes"][node_index]
    assert "matrix" not in node and "translation" not in node and "rotation" not in node
    assert all(abs(s - 1) < 1e-6 for s in node.get("scale", [1, 1, 1]))
    if "mesh" in node:
        for primitive in document["meshes"][node["mesh"]]["primitives"]:
            accessor = document["accessors"][primitive["attributes"]["POSITION"]]
            for i in range(3):
                lo[i] = min(lo[i], accessor["min"][i])
                hi[i] = max(hi[i], accessor["max"][i])
    for child in node.get("children", []):
        mesh_bounds(document, child, lo, hi)


def rescaled_model(source, target):
    document, binary = read_glb(source)
    scene = document["scenes"][document.get("scene", 0)]
    roots = [n for n in scene["nodes"] if "mesh" in document["nodes"][n] or "children" in document["nodes"][n]]
    lo, hi = [math.inf] * 3, [-math.inf] * 3
    for root in roots:
        mesh_bounds(document, root, lo, hi)
    centre = [(a + b) / 2 for a, b in zip(lo, hi)]
    scale = RADIUS / (0.5 * math.dist(lo, hi))
    document["nodes"].append({"name": "fit_shape", "children": roots, "scale": [scale] * 3,
                              "translation": [-scale * c for c in centre]})
    document["scenes"] = [{"name": "fit_shape", "nodes": [len(document["nodes"]) - 1]}]
    document["scene"] = 0
    write_glb(target, document, binary)


def sphere(target, across=128, down=64):
    positions, indices = [], []
    for j in range(down + 1):
        theta = math.pi * j / down
        for i in range(across + 1):
            phi = 2 * math.pi * i / across
            positions.append((math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi)))
    for j in range(down):
        for i in range(across):
            a, b = j * (across + 1) + i, (j + 1) * (across + 1) + i
            if j != 0:
                indices += [a, b, a + 1]
            if j != down - 1:
                indices += [a + 1, b, b + 1]
    # The bounding box of a sphere of radius r has a half diagonal of r sqrt(3).
    r = RADIUS / math.sqrt(3)
    position_bytes = b"".join(struct.pack("<3f", *(r * c for c in p)) for p in positions)
    normal_bytes = b"".join(struct.pack("<3f", *p) for p in positions)
    index_bytes = struct.pack(f"<{len(indices)}I", *indices)
    views = [(position_bytes, 34962), (normal_bytes, 34962), (index_bytes, 34963)]
    offset, buffer_views = 0, []
    for data, view_target in views:
        buffer_views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(data), "target": view_target})
        offset += len(data)
    count = len(positions)
    document = {
        "asset": {"version": "2.0", "generator": "lucent scripts/fit/make_shapes.py"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"name": "sphere", "mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
        "materials": [{"name": "sphere", "pbrMetallicRoughness": {"metallicFactor": 0}}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": count, "type": "VEC3", "min": [-r] * 3, "max": [r] * 3},
            {"bufferView": 1, "componentType": 5126, "count": count, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5125, "count": len(indices), "type": "SCALAR"},
        ],
        "bufferViews": buffer_views, "buffers": [{"byteLength": offset}],
    }
    write_glb(target, document, position_bytes + normal_bytes + index_bytes)


OUT.mkdir(parents=True, exist_ok=True)
sphere(OUT / "sphere.glb")
rescaled_model(Path("tests/assets/LeePerrySmith/LeePerrySmith.glb"), OUT / "head.glb")
rescaled_model(Path("tests/assets/StanfordBunny-5k/bunny.glb"), OUT / "bunny.glb")
