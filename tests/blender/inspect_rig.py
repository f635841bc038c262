"""Dump the rigged individuals of a saved tree .blend to JSON (for test_rig.py).

Run in Blender or with the bpy module:  inspect_rig.py [--] FILE.blend OUT.json

Per object with a kindred_id (not labels): its type, parent, the armature
its Armature modifier deforms with, shape-key names and values, the world
location of the object and of its parent; per armature: the bones (armature
space heads, parents), the clips on its and its mesh's shape keys' NLA
tracks (action names, frame ranges), what is assigned now, and the world
position of every posed bone head; the scene's kindred_* properties, frame
and tree camera.
"""
import json
import os
import sys

import bpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "blender_scripts"))
import kindred_common as kc  # noqa: E402


def tracks(idb):
    ad = idb.animation_data if idb is not None else None
    out = {}
    for t in (ad.nla_tracks if ad is not None else []):
        for s in t.strips:
            if s.action is not None:
                out[t.name] = {"action": s.action.name, "range": list(s.action.frame_range), "mute": t.mute,
                               "clip_prop": s.action.get("kindred_clip")}
    return out, (ad.action.name if ad is not None and ad.action is not None else None)


def main():
    args = kc.script_args(script=__file__)
    blend, out = args[0], args[1]
    bpy.ops.wm.open_mainfile(filepath=os.path.abspath(blend))
    scene = bpy.context.scene
    cam = scene.camera
    facts = {"version": bpy.app.version_string, "people": {}, "armatures": {},
             "objects": sorted(o.name for o in bpy.data.objects),
             "actions": sorted(a.name for a in bpy.data.actions),
             "scene": {k: scene[k] for k in scene.keys() if k.startswith("kindred_") and
                       isinstance(scene[k], (str, int, float))},
             "frame": scene.frame_current,
             "camera": {"location": list(cam.location), "rotation": list(cam.rotation_euler),
                        "type": cam.data.type, "ortho_scale": cam.data.ortho_scale,
                        "sensor_fit": cam.data.sensor_fit,
                        "resolution": [scene.render.resolution_x, scene.render.resolution_y]} if cam else None}
    for o in bpy.data.objects:
        if o.get("kindred_id") is None or o.name.startswith("label:"):
            continue
        mods = [m.object.name if m.object else None for m in o.modifiers if m.type == "ARMATURE"]
        keys = o.data.shape_keys if o.type == "MESH" else None
        facts["people"][o.name] = {
            "type": o.type, "parent": o.parent.name if o.parent else None,
            "parent_type": o.parent.type if o.parent else None,
            "armature_modifiers": mods,
            "collections": [c.name for c in o.users_collection],
            "parent_collections": [c.name for c in o.parent.users_collection] if o.parent else [],
            "location": list(o.location), "world": list(o.matrix_world.translation),
            "keys": [k.name for k in keys.key_blocks] if keys else [],
            "values": {k.name: k.value for k in keys.key_blocks if k.value} if keys else {},
            "vertex_groups": len(o.vertex_groups),
            "vertices": len(o.data.vertices) if o.type == "MESH" else 0,
            "props": {k: o[k] for k in o.keys() if isinstance(o[k], (str, int, float))},
            "key_tracks": tracks(keys)[0], "key_action": tracks(keys)[1],
        }
    for a in bpy.data.objects:
        if a.type != "ARMATURE":
            continue
        t, act = tracks(a)
        mw = a.matrix_world
        facts["armatures"][a.name] = {
            "rig_of": a.get("kindred_rig_of"), "location": list(a.location),
            "bones": {b.name: {"head": list(b.head_local), "parent": b.parent.name if b.parent else None}
                      for b in a.data.bones},
            "posed_heads": {pb.name: list(mw @ pb.head) for pb in a.pose.bones},
            "custom_shapes": sorted({pb.custom_shape.name for pb in a.pose.bones if pb.custom_shape}),
            "tracks": t, "action": act,
        }
    with open(out, "w") as f:
        json.dump(facts, f, indent=1)


try:
    main()
except Exception:
    import traceback
    traceback.print_exc()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(1)
