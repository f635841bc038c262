"""Open a .blend made by kindred_tree.py and dump, per individual (objects
with a kindred_id), its world location, its evaluated vertices relative to
that location (shape keys applied; Blender's Z-up coordinates) and its
materials' base colours. Used by test_tree.py's pack test.

Run in Blender or with the bpy module:  dump_people.py [--] FILE.blend OUT_DIR
(OUT_DIR/people.json, OUT_DIR/<id>.npy)
"""
import json
import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "blender_scripts"))
import kindred_common as kc  # noqa: E402


def main():
    blend, out = kc.script_args(script=__file__)[:2]
    bpy.ops.wm.open_mainfile(filepath=os.path.abspath(blend))
    os.makedirs(out, exist_ok=True)
    deps = bpy.context.evaluated_depsgraph_get()
    people = {}
    for o in bpy.context.scene.objects:
        if o.type != "MESH" or "kindred_id" not in o.keys():
            continue
        ev = o.evaluated_get(deps)
        me = ev.to_mesh()
        co = np.empty(len(me.vertices) * 3, dtype=np.float32)
        me.vertices.foreach_get("co", co)
        ev.to_mesh_clear()
        np.save(os.path.join(out, o["kindred_id"] + ".npy"), co.reshape(-1, 3))
        people[o["kindred_id"]] = {
            "location": list(o.matrix_world.translation),
            "colours": sorted([list(s.material.diffuse_color) for s in o.material_slots if s.material]),
        }
    with open(os.path.join(out, "people.json"), "w") as f:
        json.dump(people, f)


main()
