#!/usr/bin/python3
"""The shapes of the translucency fit (issue 16), written to tests/fit/shapes/.

Every shape is centred on the origin and scaled so that the half diagonal of its bounding box
is RADIUS metres: one physical size for all four, because subsurface scattering depends on
the size of an object against the medium's mean free path (a 10 cm marble figure and a 2 m one
look different), and the fitted presets carry lengths in metres.
- sphere.glb: a UV sphere (128 x 64 quads, analytic normals), written here;
- head.glb:   LeePerrySmith's mesh (tests/assets/LeePerrySmith), a closed organic model;
- bunny.glb:  the 5k Stanford bunny (tests/assets/StanfordBunny-5k), thin ears;
- knot.glb:   a tube around a trefoil knot, written here: held out with the bunny (issue 25).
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


def write_mesh(target, name, positions, normals, indices):
    """A one-primitive GLB of one shape: float positions and unit normals, 32-bit indices."""
    position_bytes = b"".join(struct.pack("<3f", *p) for p in positions)
    normal_bytes = b"".join(struct.pack("<3f", *n) for n in normals)
    index_bytes = struct.pack(f"<{len(indices)}I", *indices)
    views = [(position_bytes, 34962), (normal_bytes, 34962), (index_bytes, 34963)]
    offset, buffer_views = 0, []
    for data, view_target in views:
        buffer_views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(data), "target": view_target})
        offset += len(data)
    lo = [min(p[i] for p in positions) for i in range(3)]
    hi = [max(p[i] for p in positions) for i in range(3)]
    document = {
        "asset": {"version": "2.0", "generator": "lucent scripts/fit/make_shapes.py"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"name": name, "mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
        "materials": [{"name": name, "pbrMetallicRoughness": {"metallicFactor": 0}}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5126, "count": len(positions), "type": "VEC3"},
            {"bufferView": 2, "componentType": 5125, "count": len(indices), "type": "SCALAR"},
        ],
        "bufferViews": buffer_views, "buffers": [{"byteLength": offset}],
    }
    write_glb(target, document, position_bytes + normal_bytes + index_bytes)


def sphere(target, across=128, down=64):
    directions, indices = [], []
    for j in range(down + 1):
        theta = math.pi * j / down
        for i in range(across + 1):
            phi = 2 * math.pi * i / across
            directions.append((math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi)))
    for j in range(down):
        for i in range(across):
            a, b = j * (across + 1) + i, (j + 1) * (across + 1) + i
            if j != 0:
                indices += [a, b, a + 1]
            if j != down - 1:
                indices += [a + 1, b, b + 1]
    # The bounding box of a sphere of radius r has a half diagonal of r sqrt(3).
    r = RADIUS / math.sqrt(3)
    write_mesh(target, "sphere", [tuple(r * c for c in d) for d in directions], directions, indices)


def trefoil(t):
    """The trefoil knot's centre line, (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t)."""
    return (math.sin(t) + 2 * math.sin(2 * t), math.cos(t) - 2 * math.cos(2 * t), -math.sin(3 * t))


def knot(target, along=384, around=32, tube=0.55):
    """A tube of radius `tube` (in the centre line's units) around the trefoil: a closed shape the fit
    never trained on, with thin and thick parts and parts that shadow each other. The tube's frame is
    carried along the line by parallel transport, made to close by a twist spread over the loop."""
    line = [trefoil(2 * math.pi * k / along) for k in range(along)]
    tangents = []
    for k in range(along):
        d = [b - a for a, b in zip(line[k - 1], line[(k + 1) % along])]
        n = math.sqrt(sum(c * c for c in d))
        tangents.append([c / n for c in d])

    def cross(a, b):
        return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

    def normalise(v):
        n = math.sqrt(sum(c * c for c in v))
        return [c / n for c in v]

    def transported(u, t):
        return normalise([a - t[i] * sum(x * y for x, y in zip(u, t)) for i, a in enumerate(u)])

    frames = [normalise(cross(tangents[0], [0, 0, 1]))]
    for k in range(1, along + 1):
        frames.append(transported(frames[-1], tangents[k % along]))
    # The frame that came back round differs from the first by a rotation about the tangent.
    closing = math.atan2(sum(x * y for x, y in zip(cross(frames[0], frames[along]), tangents[0])),
                         sum(x * y for x, y in zip(frames[0], frames[along])))
    positions, normals, indices = [], [], []
    for k in range(along):
        t, u = tangents[k], frames[k]
        v = cross(t, u)
        for j in range(around):
            angle = 2 * math.pi * j / around - closing * k / along
            n = [math.cos(angle) * a + math.sin(angle) * b for a, b in zip(u, v)]
            normals.append(tuple(n))
            positions.append(tuple(c + tube * d for c, d in zip(line[k], n)))
    for k in range(along):
        for j in range(around):
            a, b = k * around + j, ((k + 1) % along) * around + j
            a1, b1 = k * around + (j + 1) % around, ((k + 1) % along) * around + (j + 1) % around
            indices += [a, a1, b, a1, b1, b]
    lo = [min(p[i] for p in positions) for i in range(3)]
    hi = [max(p[i] for p in positions) for i in range(3)]
    centre = [(a + b) / 2 for a, b in zip(lo, hi)]
    scale = RADIUS / (0.5 * math.dist(lo, hi))
    positions = [tuple(scale * (c - m) for c, m in zip(p, centre)) for p in positions]
    write_mesh(target, "knot", positions, normals, indices)


OUT.mkdir(parents=True, exist_ok=True)
sphere(OUT / "sphere.glb")
rescaled_model(Path("tests/assets/LeePerrySmith/LeePerrySmith.glb"), OUT / "head.glb")
rescaled_model(Path("tests/assets/StanfordBunny-5k/bunny.glb"), OUT / "bunny.glb")
knot(OUT / "knot.glb")
