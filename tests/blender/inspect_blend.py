"""Open a .blend and dump facts about it as JSON (used by the tests).

Run in Blender or with the bpy module:  inspect_blend.py [--] FILE.blend OUT.json
"""
import json
import os
import sys

import bpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "blender_scripts"))
import kindred_common as kc  # noqa: E402
from mathutils import Vector
from bpy_extras.object_utils import world_to_camera_view


def plain(v):
    if hasattr(v, "to_dict"):
        return v.to_dict()
    if hasattr(v, "to_list"):
        return v.to_list()
    if isinstance(v, (int, float, str, bool)) or v is None:
        return v
    try:
        return [plain(x) for x in v]
    except TypeError:
        return repr(v)


def subtree(o):
    out = [o]
    for c in o.children:
        out.extend(subtree(c))
    return out


def main():
    args = kc.script_args(script=__file__)
    blend, out = args[0], args[1]
    bpy.ops.wm.open_mainfile(filepath=os.path.abspath(blend))
    scene = bpy.context.scene
    dg = bpy.context.evaluated_depsgraph_get()
    cam = scene.camera
    facts = {
        "version": bpy.app.version_string,
        "objects": {},
        "collections": {},
        "scene_collection_children": [c.name for c in scene.collection.children],
        "scene_props": {k: plain(scene[k]) for k in scene.keys() if k.startswith("kindred")},
        "camera": None,
        "lights": [o.name for o in scene.objects if o.type == "LIGHT"],
        "light_types": [o.data.type for o in scene.objects if o.type == "LIGHT"],
        "world": None,
        "resolution": [scene.render.resolution_x, scene.render.resolution_y],
    }
    if scene.world is not None:
        facts["world"] = list(scene.world.color)
    if cam is not None:
        facts["camera"] = {"name": cam.name, "type": cam.data.type,
                           "ortho_scale": cam.data.ortho_scale,
                           "location": list(cam.matrix_world.translation)}
    for c in bpy.data.collections:
        facts["collections"][c.name] = sorted(o.name for o in c.objects)
    for o in scene.objects:
        d = {
            "type": o.type,
            "location": list(o.matrix_world.translation),
            "parent": o.parent.name if o.parent else None,
            "collections": sorted(c.name for c in o.users_collection),
            "props": {k: plain(o[k]) for k in o.keys() if not k.startswith("_")},
        }
        if o.type == "MESH":
            d["vertex_count"] = len(o.data.vertices)
        if o.type == "CURVE":
            pts = []
            for sp in o.data.splines:
                pts.extend([list(o.matrix_world @ Vector(p.co[:3])) for p in sp.points])
            d["points"] = pts
            ev = o.evaluated_get(dg)
            try:
                me = ev.to_mesh()
                d["evaluated_vertices"] = len(me.vertices)
                ev.to_mesh_clear()
            except Exception:
                d["evaluated_vertices"] = None
        if o.type == "FONT":
            d["body"] = o.data.body
        meshes = [x for x in subtree(o) if x.type == "MESH"]
        if meshes:
            d["tree_vertex_count"] = sum(len(x.data.vertices) for x in meshes)
            lo = [1e30] * 3
            hi = [-1e30] * 3
            uv = []
            for x in meshes:
                for corner in x.bound_box:
                    w = x.matrix_world @ Vector(corner)
                    for k in range(3):
                        lo[k] = min(lo[k], w[k])
                        hi[k] = max(hi[k], w[k])
                    if cam is not None:
                        p = world_to_camera_view(scene, cam, w)
                        uv.append([p.x, p.y, p.z])
            d["bbox"] = [lo, hi]
            d["camera_view"] = uv
        facts["objects"][o.name] = d
    with open(out, "w") as f:
        json.dump(facts, f, indent=1)


main()
