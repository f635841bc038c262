"""Expands a kindred crowd pack (pack/part-NNNNN.glb) into Blender objects
with shape keys: one object per individual (node), its mesh the pack's base,
one shape key per morph target it uses (named from mesh.extras.targetNames),
key values = the node's weights. Blender keeps shape-key values on the mesh
data, so every object gets a mesh of its own.

  blender --background --factory-startup --python-exit-code 1 \\
      --python kindred_pack.py -- PACK... [--blend OUT.blend] [--dump DIR] [--limit N]

PACK is a part (pack/part-NNNNN.glb) or a pack's output folder (every part
of it, in order); several may be given. --limit N expands the first N
individuals only.

--dump writes each object's evaluated vertex positions (Blender's Z-up
coordinates, all primitives concatenated) to DIR/<id>.npy. Runs under
Debian's Blender 3.4 and PyPI bpy 5.0.1 (as `python kindred_pack.py ARGS`).
"""
import argparse
import json
import os
import struct
import sys

import numpy as np

if not hasattr(np, "bool"):  # Debian Blender 3.4's glTF code uses np.bool
    np.bool = bool

import bpy

COMPONENTS = {5126: np.float32, 5125: np.uint32, 5123: np.uint16, 5121: np.uint8}
WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3}


def read_glb(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"glTF":
        raise ValueError(f"{path} is not a GLB")
    json_len = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + json_len])
    bin_start = 20 + json_len + 8
    return doc, data[bin_start:]


def view_array(doc, binc, view, count, dtype, width, offset=0):
    v = doc["bufferViews"][view]
    start = v.get("byteOffset", 0) + offset
    return np.frombuffer(binc, dtype=dtype, count=count * width, offset=start).reshape(count, width)


def accessor(doc, binc, index):
    """An accessor's values, sparse accessors included."""
    a = doc["accessors"][index]
    dtype, width, count = COMPONENTS[a["componentType"]], WIDTH[a["type"]], a["count"]
    if "bufferView" in a:
        out = view_array(doc, binc, a["bufferView"], count, dtype, width, a.get("byteOffset", 0)).copy()
    else:
        out = np.zeros((count, width), dtype=dtype)
    sparse = a.get("sparse")
    if sparse:
        n = sparse["count"]
        idx = view_array(doc, binc, sparse["indices"]["bufferView"], n,
                         COMPONENTS[sparse["indices"]["componentType"]], 1,
                         sparse["indices"].get("byteOffset", 0))[:, 0]
        out[idx] = view_array(doc, binc, sparse["values"]["bufferView"], n, dtype, width,
                              sparse["values"].get("byteOffset", 0))
    return out


def to_blender(p):
    """glTF Y-up to Blender Z-up, as Blender's glTF importer: (x, -z, y)."""
    return np.stack([p[:, 0], -p[:, 2], p[:, 1]], axis=1)


def parts_of(paths):
    """The part files named: GLBs as given, an output folder's parts in order."""
    out = []
    for path in paths:
        if os.path.isdir(path):
            folder = os.path.join(path, "pack")
            found = sorted(f for f in os.listdir(folder) if f.startswith("part-") and f.endswith(".glb")) \
                if os.path.isdir(folder) else []
            if not found:
                raise ValueError(f"{path} holds no pack/part-NNNNN.glb: is it the output of kindred run --pack?")
            out.extend(os.path.join(folder, f) for f in found)
        else:
            out.append(path)
    return out


def expand(path, limit=None):
    doc, binc = read_glb(path)
    mesh0 = doc["meshes"][0]
    names = (mesh0.get("extras") or {}).get("targetNames", [])
    prims = mesh0["primitives"]
    base = np.concatenate([accessor(doc, binc, p["attributes"]["POSITION"]) for p in prims])
    faces, start = [], 0
    for p in prims:
        n = doc["accessors"][p["attributes"]["POSITION"]]["count"]
        faces.append(accessor(doc, binc, p["indices"]).reshape(-1, 3).astype(np.int64) + start)
        start += n
    faces = np.concatenate(faces)
    # Target deltas, decoded on first use (a node uses a few of many).
    cache = {}

    def delta(t):
        if t not in cache:
            cache[t] = np.concatenate([accessor(doc, binc, p["targets"][t]["POSITION"]) for p in prims])
        return cache[t]

    objects = []
    nodes = doc["nodes"][:limit] if limit else doc["nodes"]
    for node in nodes:
        name = node.get("name", "individual")
        me = bpy.data.meshes.new(name)
        me.from_pydata(to_blender(base).tolist(), [], faces.tolist())
        obj = bpy.data.objects.new(name, me)
        bpy.context.scene.collection.objects.link(obj)
        obj.shape_key_add(name="Basis", from_mix=False)
        for t, w in enumerate(node.get("weights", [])):
            if w == 0:
                continue
            key = obj.shape_key_add(name=names[t] if t < len(names) else f"target {t}", from_mix=False)
            key.data.foreach_set("co", to_blender(base + delta(t)).astype(np.float32).ravel())
            key.value = w
            # Weights may be outside [0, 1] in principle; widen the slider.
            key.slider_min, key.slider_max = min(0.0, w), max(1.0, w)
        for k, v in (node.get("extras", {}).get("kindred", {}) or {}).items():
            if v is not None:
                obj["kindred_" + k] = v
        objects.append(obj)
    return objects


def evaluated_positions(obj):
    deps = bpy.context.evaluated_depsgraph_get()
    ev = obj.evaluated_get(deps)
    m = ev.to_mesh()
    co = np.empty(len(m.vertices) * 3, dtype=np.float32)
    m.vertices.foreach_get("co", co)
    ev.to_mesh_clear()
    return co.reshape(-1, 3)


def main(argv):
    parser = argparse.ArgumentParser(description="Expand a kindred pack into objects with shape keys.")
    parser.add_argument("pack", nargs="+", help="pack part GLBs, or output folders of kindred run --pack")
    parser.add_argument("--blend")
    parser.add_argument("--dump")
    parser.add_argument("--limit", type=int)
    args = parser.parse_args(argv)
    bpy.ops.wm.read_factory_settings(use_empty=True)
    objects = []
    for part in parts_of(args.pack):
        left = None if args.limit is None else args.limit - len(objects)
        if left is not None and left <= 0:
            break
        objects.extend(expand(part, left))
    if args.dump:
        os.makedirs(args.dump, exist_ok=True)
        for obj in objects:
            np.save(os.path.join(args.dump, obj.name + ".npy"), evaluated_positions(obj))
    if args.blend:
        bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(args.blend))
    print(json.dumps({"objects": len(objects), "shape_keys": sum(len(o.data.shape_keys.key_blocks) for o in objects)}))


if __name__ == "__main__":
    main(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:])
