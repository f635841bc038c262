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
import sys

import numpy as np

if not hasattr(np, "bool"):  # Debian Blender 3.4's glTF code uses np.bool
    np.bool = bool

import bpy

try:  # inside the kindred add-on package
    from . import kindred_common as kc
except ImportError:  # run as a script: kindred_common.py sits beside this file
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import kindred_common as kc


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
    """One object per node of the part at `path` (the first `limit` only)."""
    part = kc.PackPart(path)
    names = list(part.nodes)[:limit] if limit is not None else list(part.nodes)
    return [kc.pack_object(bpy, part, name, bpy.context.scene.collection) for name in names]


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
