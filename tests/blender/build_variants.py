"""Build a .blend of founder variants for the export tests.

Run in Blender or with the bpy module:  build_variants.py [--] OUT.blend OUT.json
Objects (all UV spheres 24x12 with UVs, materials skin + eye, smooth shaded):
  v_a, v_b, v_c  - three displaced variants (v_b moved and scaled, v_c rotated)
  keyed          - basis plus shape keys "kofi" and "ama"
  flat           - same topology as v_a, flat shaded
  odd            - a 16x8 sphere: a different topology
OUT.json: for each founder name, the expected glTF positions (object rotation
and scale baked, translation dropped, Y-up) as a list of [x, y, z].
"""
import json
import math
import os
import sys

import bpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "blender_scripts"))
import kindred_common as kc  # noqa: E402


def args():
    return kc.script_args(script=__file__)


_proto = {}


def sphere(name, seg=24, rings=12, smooth=True):
    """A copy of one prototype sphere per (seg, rings): same topology, as an
    artist's duplicated object (two primitive_uv_sphere_add calls need not
    give the same face order)."""
    if (seg, rings) not in _proto:
        bpy.ops.mesh.primitive_uv_sphere_add(segments=seg, ring_count=rings, radius=0.5)
        proto = bpy.context.active_object
        me = proto.data
        for mname in ("skin", "eye"):
            mat = bpy.data.materials.get(mname) or bpy.data.materials.new(mname)
            me.materials.append(mat)
        mi = [0] * len(me.polygons)
        for i in range(seg):
            mi[i] = 1
        me.polygons.foreach_set("material_index", mi)
        _proto[(seg, rings)] = me
        bpy.data.objects.remove(proto)
    me = _proto[(seg, rings)].copy()
    me.name = name
    me.polygons.foreach_set("use_smooth", [smooth] * len(me.polygons))
    me.update()
    ob = bpy.data.objects.new(name, me)
    bpy.context.scene.collection.objects.link(ob)
    return ob


def displace(co, k):
    out = list(co)
    for i in range(0, len(co), 3):
        x, y, z = co[i:i + 3]
        f = 1.0 + 0.15 * math.sin(k * 2.0 + 3.0 * z) * math.cos(2.0 * x + k)
        out[i], out[i + 1], out[i + 2] = x * f, y * (1.0 + 0.05 * k), z * 1.7 + 0.85
    return out


def get_co(me):
    co = [0.0] * (3 * len(me.vertices))
    me.vertices.foreach_get("co", co)
    return co


def gltf_positions(ob, co):
    m = ob.matrix_world.to_3x3()
    from mathutils import Vector
    pts = []
    for i in range(0, len(co), 3):
        v = m @ Vector(co[i:i + 3])
        pts.append([v.x, v.z, -v.y])  # Blender Z-up -> glTF Y-up
    return pts


def main():
    out_blend, out_json = [os.path.abspath(a) for a in args()[:2]]
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)
    expected = {}
    sexes = {"v_a": "female", "v_b": "male", "v_c": "female", "flat": "male", "odd": "male"}
    for k, name in enumerate(["v_a", "v_b", "v_c"]):
        ob = sphere(name)
        co = displace(get_co(ob.data), k + 1)
        ob.data.vertices.foreach_set("co", co)
        ob.data.update()
        ob.location = (2.0 * k, 0.0, 0.0)
        if name == "v_b":
            ob.scale = (1.1, 1.1, 1.1)
        if name == "v_c":
            ob.rotation_euler = (0.0, 0.0, math.radians(30))
        ob["kindred_sex"] = sexes[name]
        bpy.context.view_layer.update()
        expected[name] = gltf_positions(ob, co)
    ob = sphere("flat", smooth=False)
    ob.data.vertices.foreach_set("co", displace(get_co(ob.data), 4))
    ob.location = (6.0, 0.0, 0.0)
    ob["kindred_sex"] = "male"
    ob = sphere("odd", seg=16, rings=8)
    ob.location = (8.0, 0.0, 0.0)
    ob["kindred_sex"] = "male"

    ob = sphere("keyed")
    ob.location = (10.0, 0.0, 0.0)
    basis = ob.shape_key_add(name="Basis", from_mix=False)
    base = get_co(ob.data)
    for k, (key, sex) in enumerate([("kofi", "male"), ("ama", "female")]):
        kb = ob.shape_key_add(name=key, from_mix=False)
        co = displace(base, 5 + k)
        kb.data.foreach_set("co", co)
        ob["kindred_sex:" + key] = sex
        bpy.context.view_layer.update()
        expected[key] = gltf_positions(ob, co)
    del basis
    for me in _proto.values():
        bpy.data.meshes.remove(me)
    for o in bpy.data.objects:
        o.select_set(False)
    bpy.ops.wm.save_as_mainfile(filepath=out_blend)
    with open(out_json, "w") as f:
        json.dump(expected, f)
    print("variants written to", out_blend)


main()
