"""Write a small synthetic kindred output folder (manifest.json + individuals/*.glb).

Run in Blender or with the bpy module:  make_synthetic.py [--] OUT_DIR
Meshes are displaced UV spheres shaped like a 1.7 m person (feet at 0), with two
materials (skin, eye), smooth shaded; each individual gets a different vertex
count so that mix-ups between GLBs are caught.
"""
import json
import math
import os
import sys

import bpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "blender_scripts"))
import kindred_common as kc  # noqa: E402

# 3 generations, one outsider, two couples.
PEOPLE = [
    # id, sex, gen, founder, father, mother, layout
    ("kwame", "male", 0, True, None, None, [0.0, 0.0]),
    ("amara", "female", 0, True, None, None, [1.0, 0.0]),
    ("kofi", "male", 1, False, "kwame", "amara", [0.0, 1.0]),
    ("esi", "female", 1, True, None, None, [1.0, 1.0]),
    ("ama", "female", 1, False, "kwame", "amara", [2.0, 1.0]),
    ("yaw", "male", 2, False, "kofi", "esi", [0.5, 2.0]),
]
COUPLES = [
    {"father": "kwame", "mother": "amara", "children": ["kofi", "ama"]},
    {"father": "kofi", "mother": "esi", "children": ["yaw"]},
]


def main():
    args = kc.script_args(script=__file__)
    out = os.path.abspath(args[0])
    os.makedirs(os.path.join(out, "individuals"), exist_ok=True)
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)
    skin = bpy.data.materials.new("skin")
    eye = bpy.data.materials.new("eye")
    individuals = []
    for n, (iid, sex, gen, founder, father, mother, layout) in enumerate(PEOPLE):
        seg = 12 + 2 * n
        bpy.ops.mesh.primitive_uv_sphere_add(segments=seg, ring_count=8, radius=1.0)
        ob = bpy.context.active_object
        ob.name = iid
        me = ob.data
        me.name = iid
        me.materials.append(skin)
        me.materials.append(eye)
        nv = len(me.vertices)
        co = [0.0] * (3 * nv)
        me.vertices.foreach_get("co", co)
        w = 0.22 + 0.02 * n
        for i in range(nv):
            x, y, z = co[3 * i:3 * i + 3]
            co[3 * i] = x * w * (1.0 + 0.1 * math.sin(3 * z + n))
            co[3 * i + 1] = y * 0.15
            co[3 * i + 2] = (z + 1.0) * 0.85  # feet at 0, head at 1.7 m
        me.vertices.foreach_set("co", co)
        mi = [0] * len(me.polygons)
        for i in range(min(seg, len(mi))):
            mi[i] = 1  # top cap faces are "eye"
        me.polygons.foreach_set("material_index", mi)
        me.polygons.foreach_set("use_smooth", [True] * len(me.polygons))
        me.update()
        ob["kindred"] = {"id": iid, "sex": sex, "generation": gen,
                         "father": father or "", "mother": mother or ""}
        bpy.ops.object.select_all(action="DESELECT")
        ob.select_set(True)
        bpy.context.view_layer.objects.active = ob
        path = os.path.join(out, "individuals", iid + ".glb")
        op = bpy.ops.export_scene.gltf
        op(**kc.filter_op_kwargs(op, kc.gltf_export_options(path, normals=True)))
        individuals.append({
            "id": iid, "sex": sex, "generation": gen, "founder": founder,
            "father": father, "mother": mother,
            "mesh": "individuals/%s.glb" % iid, "layout": layout,
            "genotype": {"nose_width": [father or iid, mother or iid], "sex": ["X", "Y" if sex == "male" else "X"]},
            "phenotype": {"nose_width": {father or iid: 1.0},
                          "skin": {"dominant_alleles": n % 3, "color": "#8d5524"}},
        })
    manifest = {"format": "kindred.manifest", "version": 1, "lineage": "synthetic", "seed": 7,
                "individuals": individuals, "couples": COUPLES}
    with open(os.path.join(out, "manifest.json"), "w") as f:
        json.dump(manifest, f, indent=2)
    print("synthetic lineage written to", out)


main()
