"""Render a rigged founder GLB (examples/rigged/founders/) posed: one of its
clips at a frame, shape keys set, imported through Blender's own glTF importer
(so the picture shows what the file holds). Writes one PNG: the upper body
seen from the front-right beside a close-up of the face.

    .venv/bin/python blender_scripts/render_rigged_founder.py \\
        examples/rigged/founders/caucasian_male.glb --out docs/images/rigged_founder.png \\
        --clip wave --frame 24 --key jawOpen=1 --key eyeBlinkLeft=1

Options: --clip NAME (an animation of the file, default wave), --frame N
(default 24, the middle of wave), --key NAME=VALUE (repeatable; default
jawOpen=1 and eyeBlinkLeft=1), --head DEG (turn the head bone DEG degrees to
the body's left and 15 up, to see the eyes follow it), --size PX (each half,
default 700), --engine WORKBENCH|EEVEE. Workbench by default (studio light,
material colours).
"""

import argparse
import math
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import kindred_common as kc  # noqa: E402

kc.fix_numpy_for_old_gltf()

import bpy  # noqa: E402
from mathutils import Matrix, Vector  # noqa: E402


def log(*a):
    print("[render_rigged_founder]", *a, flush=True)


def parse_args():
    p = argparse.ArgumentParser(prog="render_rigged_founder.py", description=__doc__.split("\n\n")[0])
    p.add_argument("glb")
    p.add_argument("--out", required=True, help="PNG to write")
    p.add_argument("--clip", default="wave")
    p.add_argument("--frame", type=int, default=24)
    p.add_argument("--key", action="append", metavar="NAME=VALUE",
                   help="a shape-key value (repeatable; default jawOpen=1 eyeBlinkLeft=1)")
    p.add_argument("--head", type=float, default=0.0, help="turn the head bone by DEG degrees")
    p.add_argument("--size", type=int, default=700)
    p.add_argument("--engine", choices=["WORKBENCH", "EEVEE"], default="WORKBENCH")
    return p.parse_args(kc.script_args(script=__file__))


def pose(args):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    kc.check_glb_file(args.glb)
    res = bpy.ops.import_scene.gltf(**kc.filter_op_kwargs(bpy.ops.import_scene.gltf, dict(
        filepath=os.path.abspath(args.glb), **kc.gltf_import_options())))
    if "FINISHED" not in res:
        raise RuntimeError(f"importing {args.glb} failed: {res}")
    arm = next((o for o in bpy.data.objects if o.type == "ARMATURE"), None)
    # the skinned mesh (Blender's importer names it NAME.001, parented to the
    # armature, and leaves an empty NAME for the glTF node; 5.0 adds an
    # Icosphere bone shape)
    mesh = next((o for o in bpy.data.objects if o.type == "MESH" and o.data.shape_keys is not None
                 and any(m.type == "ARMATURE" for m in o.modifiers)), None)
    if arm is None or mesh is None or mesh.data.shape_keys is None:
        raise RuntimeError(f"{args.glb}: no armature, mesh or shape keys imported")
    action = bpy.data.actions.get(args.clip)
    if action is None:
        raise RuntimeError(f"{args.glb}: no clip {args.clip!r}; clips: {[a.name for a in bpy.data.actions]}")
    # only the chosen action plays: the importer puts every clip on the NLA
    for ad in (arm.animation_data, mesh.data.shape_keys.animation_data):
        if ad is not None:
            for t in ad.nla_tracks:
                t.mute = True
            ad.action = None
    target = mesh.data.shape_keys if any(s.target_id_type == "KEY" for s in getattr(action, "slots", [])) else arm
    ad = target.animation_data_create()
    ad.action = action
    if hasattr(ad, "action_slot") and action.slots:
        ad.action_slot = action.slots[0]
    keys = args.key or ["jawOpen=1", "eyeBlinkLeft=1"]
    for kv in keys:
        name, value = kv.split("=", 1)
        if name not in mesh.data.shape_keys.key_blocks:
            raise RuntimeError(f"{args.glb}: no shape key {name!r}")
        mesh.data.shape_keys.key_blocks[name].value = float(value)
    scene = bpy.context.scene
    scene.frame_set(args.frame)
    if args.head:
        bpy.context.view_layer.update()
        pb = arm.pose.bones["head"]
        h = pb.head.copy()
        pb.matrix = (Matrix.Translation(h) @ Matrix.Rotation(math.radians(args.head), 4, "Z")
                     @ Matrix.Rotation(math.radians(-15.0), 4, "X") @ Matrix.Translation(-h) @ pb.matrix)
        bpy.context.view_layer.update()
    log(f"{os.path.basename(args.glb)}: clip {args.clip} at frame {args.frame}, keys {keys}"
        + (f", head turned {args.head} deg" if args.head else ""))
    return arm, mesh


def render(scene, path, centre, scale, direction, size):
    cam_data = bpy.data.cameras.new("camera")
    cam_data.type = "ORTHO"
    cam_data.ortho_scale = scale
    cam = bpy.data.objects.new("camera", cam_data)
    scene.collection.objects.link(cam)
    d = Vector(direction).normalized()
    cam.location = Vector(centre) - 3.0 * d
    cam.rotation_euler = d.to_track_quat("-Z", "Y").to_euler()
    scene.camera = cam
    scene.render.resolution_x = scene.render.resolution_y = size
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)


def side_by_side(paths, out):
    imgs = [bpy.data.images.load(p) for p in paths]
    w, h = imgs[0].size
    px = [np.array(i.pixels[:], dtype=np.float32).reshape(h, w, 4) for i in imgs]
    both = np.concatenate(px, axis=1)
    img = bpy.data.images.new("sheet", width=2 * w, height=h, alpha=True)
    img.pixels.foreach_set(both.ravel())
    img.filepath_raw = out
    img.file_format = "PNG"
    img.save()


def main():
    args = parse_args()
    arm, _mesh = pose(args)
    scene = bpy.context.scene
    scene.render.engine = "BLENDER_WORKBENCH" if args.engine == "WORKBENCH" else \
        ("BLENDER_EEVEE_NEXT" if "BLENDER_EEVEE_NEXT" in
         [e.identifier for e in bpy.types.RenderSettings.bl_rna.properties["engine"].enum_items]
         else "BLENDER_EEVEE")
    if args.engine == "WORKBENCH":
        scene.display.shading.light = "STUDIO"
        scene.display.shading.color_type = "MATERIAL"
    scene.world = bpy.data.worlds.new("world")
    head = arm.pose.bones["head"]
    neck = arm.matrix_world @ arm.pose.bones["neck_01"].head
    face = arm.matrix_world @ ((head.head + head.tail) / 2)
    tmp = tempfile.mkdtemp(prefix="kindred-render-")
    body, close = os.path.join(tmp, "body.png"), os.path.join(tmp, "face.png")
    # head and upper body (the raised right hand included), from the front-right
    render(scene, body, (neck.x - 0.15, neck.y, neck.z + 0.05), 1.1, (0.35, 1.0, -0.05), args.size)
    render(scene, close, (face.x, face.y, face.z - 0.035), 0.32, (0.25, 1.0, 0.0), args.size)
    out = os.path.abspath(args.out)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    side_by_side([body, close], out)
    log(f"wrote {out}")


if __name__ == "__main__":
    kc.run_script(main, "render_rigged_founder")
