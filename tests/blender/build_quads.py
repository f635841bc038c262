"""Build a .blend whose founders share one quad topology but have shapes for
which Blender's glTF exporter splits the quads along different diagonals.

Run in Blender or with the bpy module:  build_quads.py [--] OUT.blend
Objects:
  quads       - a 6 x 6 quad grid (smooth shaded) with shape keys "qa" (a gentle
                bump) and "qb" (every quad made concave at its second corner,
                so the first-third diagonal would fold it and Blender splits
                along the other one), both kindred_sex female
  qa, qb      - the same two shapes as separate objects (same mesh topology)
  tri_keys    - Suzanne subdivided once and triangulated (1,968 vertices), with
                shape keys "t1" and "t2": the mesh on which exporting shape
                keys segfaulted under bpy 5.0.1 (exit 139, most runs) before
                the exporter updated the view layer after removing its
                temporary object
"""
import os
import sys

import bpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "blender_scripts"))
import kindred_common as kc  # noqa: E402


def shape(me, kind):
    co = [0.0] * (3 * len(me.vertices))
    me.vertices.foreach_get("co", co)
    out = list(co)
    step = 2.0 / 6
    for i in range(0, len(co), 3):
        x, y, z = co[i:i + 3]
        if kind == "qa":
            out[i + 2] = z + 0.1 * (1 - x * x) * (1 - y * y)
        else:  # push every other interior vertex 0.8 of a cell into a
            # neighbouring quad, along +x+y or +x-y by row: those quads turn
            # concave at different corners, and Blender's exporter splits
            # each along the diagonal that does not fold it
            gx, gy = round((x + 1) / step), round((y + 1) / step)
            if 0 < gx < 6 and 0 < gy < 6 and gx % 2 == 0 and gy % 2 == 0:
                out[i] = x + 0.8 * step
                out[i + 1] = y + (0.8 if gy % 4 == 0 else -0.8) * step
    return out


def main():
    out = os.path.abspath(kc.script_args(script=__file__)[0])
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=7, y_subdivisions=7, size=2.0)
    base = bpy.context.active_object
    base.name = "quads"
    me = base.data
    me.polygons.foreach_set("use_smooth", [True] * len(me.polygons))
    me.update()
    for kind in ("qa", "qb"):
        ob = bpy.data.objects.new(kind, me.copy())
        ob.data.vertices.foreach_set("co", shape(me, kind))
        ob.data.update()
        ob["kindred_sex"] = "female"
        bpy.context.scene.collection.objects.link(ob)
    base.shape_key_add(name="Basis")
    for kind in ("qa", "qb"):
        k = base.shape_key_add(name=kind)
        k.data.foreach_set("co", shape(me, kind))
    base["kindred_sex"] = "female"

    bpy.ops.mesh.primitive_monkey_add(location=(4.0, 0.0, 0.0))
    tri = bpy.context.active_object
    tri.name = "tri_keys"
    for kind, opts in (("SUBSURF", {"levels": 1}), ("TRIANGULATE", {"quad_method": "FIXED"})):
        m = tri.modifiers.new(kind.lower(), kind)
        for k, v in opts.items():
            setattr(m, k, v)
        bpy.ops.object.modifier_apply(modifier=m.name)
    tri.data.polygons.foreach_set("use_smooth", [True] * len(tri.data.polygons))
    tri.shape_key_add(name="Basis")
    for n, name in enumerate(("t1", "t2")):
        k = tri.shape_key_add(name=name)
        for j, p in enumerate(k.data):
            p.co.z += 0.01 * ((n + j) % 5)
    tri["kindred_sex"] = "male"
    bpy.ops.wm.save_as_mainfile(filepath=out)


main()
