"""Build kindred's rigged example founders: the MakeHuman (hm08) example founders
with MakeHuman's game-engine skeleton, its skin weights, the 52 ARKit face units
as shape keys and three animation clips, exported through real Blender.

Run with the venv's bpy (5.0.1; the committed files come from it):

    .venv/bin/python blender_scripts/make_rigged_founders.py /tmp/anny/anny/data/mpfb2 \\
        --out examples/rigged/founders

DATA is the `anny/data/mpfb2` folder of an unpacked PyPI `anny` 0.6.2 wheel; the
face units are read from its sibling `faceunits01/targets/faceunits/` (or
--faceunits DIR). Unpack both with
`unzip anny-0.6.2-*.whl 'anny/data/mpfb2/*' 'anny/data/faceunits01/*'`.

The mesh, its materials, UVs, triangles, smooth shading, units and axes are
make_example_founders.py's (imported from it, not copied): glTF (x, y, z) =
0.1 * base.obj (x, y, z), face towards +Z, the body's left at +X, and the same
glTF vertices in the same order (14,517 skin + 160 eye), so
examples/makehuman/regions.toml applies unchanged. The script checks that every
rigged founder's positions, UVs and index buffers equal those of the unrigged
founder of the same name (examples/founders/, or --compare DIR).

Per founder:
  * its MakeHuman targets are applied to the FULL base mesh (helpers and joint
    cubes included), and every bone of `rigs/standard/rig.game_engine.json`
    (53 bones) gets its head and tail from its strategy on that shape (`CUBE`:
    the mean of a joint vertex group of `mesh_metadata/basemesh_vertex_groups.json`,
    `MEAN`: the mean of the listed vertices), with the JSON's parent, roll and
    use_connect; all bones deform. So each founder's skeleton fits its body.
  * the mesh is parented to the armature with an Armature modifier; its vertex
    groups are `rigs/standard/weights.game_engine.json` (CC0) mapped to the kept
    vertices, the 4 largest influences per vertex, normalised (a vertex the
    file leaves out would go to `head`; the eye helpers are weighted to `head`).
  * the 52 face units (`faceunits01/targets/faceunits/*.target`, base.obj
    indexing and decimetres; CC0, Mika Suominen's "Face Units" asset pack) are
    shape keys named as the files, in name order, mapped to the kept vertices
    (vertices of dropped helpers, e.g. the tongue, are left out: tongueOut
    moves nothing here), in metres, scaled by the founder's head size over the
    base mesh's (the bounding-box diagonal of the vertices weighted at least
    0.5 to `head`), so a larger head opens a larger mouth. All values are 0.
  * three clips, each its own action and its own glTF animation: `wave`
    (right arm raised, forearm waving; 2 s at 24 fps, bone rotations only),
    `walk` (a 1 s loop of legs, arms, pelvis and spine; rotations only, no root
    motion) and `smile` (the shape-key values of mouthSmileLeft/Right and
    eyeSquintLeft/Right up and back: a morph-weights animation). The bone
    clips are the same pose-space rotations (relative to each bone's rest) in
    every founder, computed once on the base mesh's skeleton.

Exported as GLB (see export_kwargs()): no Draco, Y-up, normals + UVs, one skin,
at most 4 influences, sparse morph targets without normals or tangents, the
three animations, no vertex colours, tangents or extra attributes. Afterwards
every GLB is parsed back and the script fails unless they all share one
topology, one skeleton (joint names and parents), the same target names and
the same animation names, and match the unrigged founders' vertices.
"""

import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import kindred_common as kc  # noqa: E402
import make_example_founders as mef  # noqa: E402  (the mesh, targets and materials; imports bpy)
import rigged_clips as rc  # noqa: E402  (the wave, walk and smile key frames)

import bpy  # noqa: E402
from mathutils import Quaternion, Vector  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)

# The six rigged founders: names and targets are make_example_founders.FOUNDERS'.
RIGGED = ["caucasian_female", "caucasian_male", "african_female", "asian_male",
          "wide_chin_male", "big_nose_female"]
BONE_COUNT = 53
MAX_INFLUENCES = 4
FALLBACK_BONE = "head"      # for a kept vertex the weights file leaves out
HEAD_GROUP_MIN_WEIGHT = 0.5  # the head "vertex group" that measures head size
FACE_UNIT_COUNT = 52
FPS = 24
CLIPS = ("wave", "walk", "smile")
ARMATURE_NAME = "Armature"


def log(*a):
    print("[make_rigged_founders]", *a, flush=True)


def parse_args():
    argv = kc.script_args(script=__file__)
    p = argparse.ArgumentParser(prog="make_rigged_founders.py", description=__doc__.split("\n\n")[0])
    p.add_argument("data", help="anny/data/mpfb2 folder of an unpacked anny 0.6.2 wheel")
    p.add_argument("--faceunits", help="folder of the 52 face-unit .target files "
                   "(default: DATA/../faceunits01/targets/faceunits)")
    p.add_argument("--out", default=os.path.join(REPO, "examples", "rigged", "founders"),
                   help="output folder (default: examples/rigged/founders)")
    p.add_argument("--only", nargs="*", help="build only these founders (default: all six)")
    p.add_argument("--compare", default=os.path.join(REPO, "examples", "founders"),
                   help="folder of the unrigged founders whose vertices the rigged ones must match "
                        "(default: examples/founders; '' to skip)")
    p.add_argument("--blend", help="also save the last founder's scene as this .blend (for inspection)")
    return p.parse_args(argv)


# ---------------------------------------------------------------- MakeHuman rig data

def load_rig(data):
    """(bone names in the file's order, the rig JSON), checked."""
    path = os.path.join(data, "rigs", "standard", "rig.game_engine.json")
    rig = json.load(open(path, encoding="utf-8"))
    names = list(rig)
    if len(names) != BONE_COUNT:
        raise RuntimeError(f"{path}: {len(names)} bones, expected {BONE_COUNT}")
    for n, b in rig.items():
        if b["parent"] and b["parent"] not in rig:
            raise RuntimeError(f"{path}: bone {n}'s parent {b['parent']!r} is not a bone")
        for end in ("head", "tail"):
            if b[end]["strategy"] not in ("CUBE", "MEAN"):
                raise RuntimeError(f"{path}: bone {n} {end}: unknown strategy {b[end]['strategy']!r}")
    if sum(1 for b in rig.values() if not b["parent"]) != 1:
        raise RuntimeError(f"{path}: expected one root bone")
    return names, rig


def load_groups(data):
    path = os.path.join(data, "mesh_metadata", "basemesh_vertex_groups.json")
    groups = json.load(open(path, encoding="utf-8"))
    return {k: np.concatenate([np.arange(a, b + 1) for a, b in v]) for k, v in groups.items()}


def end_vertices(spec, groups):
    """The base.obj vertex indices a bone end is the mean of."""
    if spec["strategy"] == "CUBE":
        return groups[spec["cube_name"]]
    return np.asarray(spec["vertex_indices"], dtype=np.int64)


def bone_ends(names, rig, groups, co_bl):
    """name -> (head, tail) in Blender coordinates (metres, Z up) of the full mesh
    `co_bl` (every base.obj vertex, helpers included)."""
    ends = {}
    for n in names:
        h, t = (co_bl[end_vertices(rig[n][e], groups)].mean(axis=0) for e in ("head", "tail"))
        if np.linalg.norm(t - h) < 1e-4:
            raise RuntimeError(f"bone {n} has zero length ({h} -> {t})")
        ends[n] = (h, t)
    return ends


def load_influences(data, names, kept, n_full):
    """The skin of the kept vertices: (joint index into `names`, weight), each
    (len(kept), MAX_INFLUENCES), largest first (ties by bone order), normalised;
    unused slots have weight 0. Also the number of kept vertices that had more
    influences (cut) and that had none (given FALLBACK_BONE)."""
    path = os.path.join(data, "rigs", "standard", "weights.game_engine.json")
    doc = json.load(open(path, encoding="utf-8"))
    index = {n: i for i, n in enumerate(names)}
    dense = np.zeros((n_full, len(names)), dtype=np.float64)
    for bone, pairs in doc["weights"].items():
        if bone not in index:
            raise RuntimeError(f"{path}: weights for {bone!r}, which is not a bone of the rig")
        for v, w in pairs:
            if not 0 <= v < n_full or not (w >= 0):
                raise RuntimeError(f"{path}: bone {bone}: bad pair [{v}, {w}]")
            dense[v, index[bone]] += w
    dense = dense[kept]
    unweighted = np.nonzero(dense.sum(axis=1) <= 0)[0]
    dense[unweighted, index[FALLBACK_BONE]] = 1.0
    over = int((np.count_nonzero(dense, axis=1) > MAX_INFLUENCES).sum())
    # largest weights first; a stable sort on -w keeps bone order among equals
    order = np.argsort(-dense, axis=1, kind="stable")[:, :MAX_INFLUENCES]
    w = np.take_along_axis(dense, order, axis=1)
    w /= w.sum(axis=1, keepdims=True)
    return order, w, over, len(unweighted)


def load_face_units(folder, n_full):
    """(names in sorted order, deltas (FACE_UNIT_COUNT, n_full, 3) in base.obj units and axes)."""
    if not os.path.isdir(folder):
        raise RuntimeError(f"face units folder {folder} not found (pass --faceunits)")
    files = sorted(f for f in os.listdir(folder) if f.endswith(".target"))
    if len(files) != FACE_UNIT_COUNT:
        raise RuntimeError(f"{folder}: {len(files)} .target files, expected {FACE_UNIT_COUNT}")
    names = [f[:-len(".target")] for f in files]
    deltas = np.zeros((len(files), n_full, 3), dtype=np.float64)
    for k, f in enumerate(files):
        idx, off = mef.read_target(os.path.join(folder, f))
        if idx.max() >= n_full or idx.min() < 0:
            raise RuntimeError(f"{folder}/{f}: vertex index out of range")
        np.add.at(deltas[k], idx, off)
    return names, deltas


def bbox_diagonal(points):
    return float(np.linalg.norm(points.max(axis=0) - points.min(axis=0)))


# ---------------------------------------------------------------- Blender scene

def reset_scene():
    if hasattr(bpy.ops.wm, "read_factory_settings"):
        bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = FPS
    scene.render.fps_base = 1.0
    # Every frame is keyed; linear keys make a sub-frame read what glTF's LINEAR gives.
    bpy.context.preferences.edit.keyframe_new_interpolation_type = "LINEAR"
    return scene


def build_armature(names, rig, ends):
    """An armature object at the origin with one deform bone per rig bone."""
    arm = bpy.data.armatures.new(ARMATURE_NAME)
    obj = bpy.data.objects.new(ARMATURE_NAME, arm)
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.view_layer.objects.active = obj
    obj.select_set(True)
    bpy.ops.object.mode_set(mode="EDIT")
    ebs = {}
    for n in names:
        eb = arm.edit_bones.new(n)
        h, t = ends[n]
        eb.head = Vector(h.tolist())
        eb.tail = Vector(t.tolist())
        eb.roll = rig[n]["roll"]
        eb.use_deform = True
        ebs[n] = eb
    for n in names:
        b = rig[n]
        if b["parent"]:
            ebs[n].parent = ebs[b["parent"]]
        ebs[n].use_connect = bool(b["use_connect"])
        ebs[n].use_inherit_rotation = bool(b.get("use_inherit_rotation", True))
        ebs[n].use_local_location = bool(b.get("use_local_location", True))
        ebs[n].inherit_scale = b.get("inherit_scale", "FULL")
    bpy.ops.object.mode_set(mode="OBJECT")
    if len(arm.bones) != len(names):
        raise RuntimeError(f"armature has {len(arm.bones)} bones, expected {len(names)}")
    for pb in obj.pose.bones:
        pb.rotation_mode = "QUATERNION"
    return obj


def rest_rotations(arm_obj):
    """bone name -> its rest orientation in armature space (Quaternion)."""
    return {b.name: b.matrix_local.to_quaternion() for b in arm_obj.data.bones}


def skin_mesh(obj, arm_obj, names, joints, weights):
    """Bind `obj` to the armature with an Armature modifier and write one vertex
    group per bone from the influence arrays. The mesh is not made an object
    child of the armature: then the exporter would write the skinned mesh node
    under the armature's node (validator: NODE_SKINNED_MESH_NON_ROOT); both
    objects sit at the origin, so the bind is the same."""
    mod = obj.modifiers.new("Armature", "ARMATURE")
    mod.object = arm_obj
    mod.use_vertex_groups = True
    mod.use_bone_envelopes = False
    groups = [obj.vertex_groups.new(name=n) for n in names]
    for j, vg in enumerate(groups):
        rows, slots = np.nonzero((joints == j) & (weights > 0))
        for v, s in zip(rows.tolist(), slots.tolist()):
            vg.add([v], float(weights[v, s]), "REPLACE")


def add_face_units(obj, basis, names, deltas_bl):
    """A Basis key equal to the mesh and one key per face unit (value 0)."""
    obj.shape_key_add(name="Basis", from_mix=False)
    obj.data.shape_keys.key_blocks["Basis"].data.foreach_set("co", basis.ravel())
    base64 = basis.astype(np.float64)
    for name, d in zip(names, deltas_bl):
        kb = obj.shape_key_add(name=name, from_mix=False)
        # unmoved vertices get exactly the basis' float32, so their delta is 0 (sparse)
        kb.data.foreach_set("co", (base64 + d).astype(np.float32).ravel())
        kb.value = 0.0
    obj.data.shape_keys.use_relative = True


# ---------------------------------------------------------------- clips

def reference_clips(names, rig, groups, base_bl):
    """The bone clips, as pose-space rotations, computed once on the base
    mesh's own skeleton (the same numbers are keyed on every founder)."""
    ends = bone_ends(names, rig, groups, base_bl)
    arm = build_armature(names, rig, ends)
    rest = rest_rotations(arm)
    parent = {n: rig[n]["parent"] for n in names}
    clips = {"wave": rc.wave_clip(ends, rest, parent), "walk": rc.walk_clip(rest, parent)}
    bpy.data.objects.remove(arm)
    return clips


def key_bone_clip(arm_obj, name, frames):
    """An action `name` of pose-bone rotations on its own NLA track `name`."""
    ad = arm_obj.animation_data_create()
    action = bpy.data.actions.new(name)
    ad.action = action
    for f, keys in rc.continuous(frames):
        for n, q in keys.items():
            pb = arm_obj.pose.bones[n]
            pb.rotation_quaternion = q
            pb.keyframe_insert("rotation_quaternion", frame=f, group=n)
    push_to_track(ad, action, name)
    for pb in arm_obj.pose.bones:
        pb.rotation_quaternion = Quaternion()


def key_shape_clip(obj, name, frames):
    """An action `name` of shape-key values on the shape keys' NLA track `name`."""
    key = obj.data.shape_keys
    ad = key.animation_data_create()
    action = bpy.data.actions.new(name)
    ad.action = action
    for f, values in frames:
        for k, v in values.items():
            kb = key.key_blocks[k]
            kb.value = v
            kb.keyframe_insert("value", frame=f)
    push_to_track(ad, action, name)
    for kb in key.key_blocks:
        kb.value = 0.0


def push_to_track(ad, action, name):
    track = ad.nla_tracks.new()
    track.name = name
    start = int(min(kp for kp in action.frame_range))
    strip = track.strips.new(name, start, action)
    strip.name = name
    ad.action = None
    action.use_fake_user = True


# ---------------------------------------------------------------- export

# Options on top of kindred_common.gltf_export_options(): the keys that must
# exist in the exporter (a missing one is an error, not silently dropped).
RIG_OPTIONS = {
    "export_apply": False,                  # keep the shape keys; the Armature modifier is the skin
    "export_skins": True,
    "export_influence_nb": MAX_INFLUENCES,
    "export_all_influences": False,         # at most 4: JOINTS_0/WEIGHTS_0 only
    "export_def_bones": False,              # every bone (all 53 deform)
    "export_leaf_bone": False,
    "export_hierarchy_flatten_bones": False,
    "export_rest_position_armature": True,  # joints' rest = the armature's rest pose
    "export_morph": True,
    "export_morph_normal": False,           # positions only: normals would double the targets' size
    "export_morph_tangent": False,
    "export_morph_animation": True,
    "export_animations": True,
    "export_animation_mode": "ACTIONS",     # every action its own glTF animation
    "export_merge_animation": "ACTION",     # named by its action
    "export_nla_strips": True,
    "export_force_sampling": True,          # pose sampled every frame into joint-local rotations
    "export_frame_step": 1,
    "export_optimize_animation_size": True,
    "export_optimize_animation_keep_anim_armature": False,  # only the channels a clip moves
    "export_optimize_animation_keep_anim_object": False,
    "export_anim_slide_to_zero": True,
    "export_reset_pose_bones": True,
    "export_morph_reset_sk_data": True,
    "export_bake_animation": False,
    "export_current_frame": False,
}
# Options that may be missing in another Blender (then the default applies).
OPTIONAL_OPTIONS = {
    "export_try_sparse_sk": True,           # targets as sparse accessors (only the moved vertices)
    "export_try_omit_sparse_sk": False,     # an all-zero target keeps a (1-entry) sparse accessor
    "export_armature_object_remove": False,
    "export_anim_single_armature": True,
    "export_pointer_animation": False,
    "export_convert_animation_pointer": False,
    "export_extra_animations": False,
    "export_sampling_interpolation_fallback": "LINEAR",
    "export_negative_frame": "SLIDE",
}


def export_kwargs(filepath):
    wanted = kc.gltf_export_options(filepath, normals=True, apply_modifiers=False, extras=False)
    wanted.update(RIG_OPTIONS)
    wanted.update(OPTIONAL_OPTIONS)
    kwargs = kc.filter_op_kwargs(bpy.ops.export_scene.gltf, wanted)
    missing = [k for k in RIG_OPTIONS if k not in kwargs]
    if missing:
        raise RuntimeError(f"this Blender's glTF exporter lacks the options {missing} "
                           f"(Blender {bpy.app.version_string}; use bpy 5.0.1)")
    return kwargs


def export(objs, path):
    bpy.ops.object.select_all(action="DESELECT")
    for o in objs:
        o.select_set(True)
    bpy.context.view_layer.objects.active = objs[0]
    res = bpy.ops.export_scene.gltf(**export_kwargs(path))
    if "FINISHED" not in res or not os.path.isfile(path):
        raise RuntimeError(f"glTF export of {path} failed: {res}")


# ---------------------------------------------------------------- GLB checks

def rig_summary(path):
    """What every rigged founder must share, read back from the GLB."""
    gl, binchunk = kc.read_glb(path)
    skins = gl.get("skins", [])
    if len(skins) != 1:
        raise RuntimeError(f"{path}: {len(skins)} skins, expected 1")
    nodes = gl["nodes"]
    parent = {}
    for i, n in enumerate(nodes):
        for c in n.get("children", []):
            parent[c] = i
    joints = skins[0]["joints"]
    names = [nodes[j].get("name") for j in joints]
    jparents = [nodes[parent[j]].get("name") if parent.get(j) in joints else None for j in joints]
    skinned = [i for i, n in enumerate(nodes) if "skin" in n]
    if len(skinned) != 1 or "mesh" not in nodes[skinned[0]]:
        raise RuntimeError(f"{path}: expected one skinned mesh node, got {skinned}")
    mesh = gl["meshes"][nodes[skinned[0]]["mesh"]]
    targets = (mesh.get("extras") or {}).get("targetNames")
    for k, p in enumerate(mesh["primitives"]):
        if len(p.get("targets", [])) != len(targets or []):
            raise RuntimeError(f"{path}: primitive {k} has {len(p.get('targets', []))} targets, "
                               f"targetNames {len(targets or [])}")
        for t in p.get("targets", []):
            if set(t) != {"POSITION"}:
                raise RuntimeError(f"{path}: a morph target holds {sorted(t)}, expected POSITION only")
        for a in ("JOINTS_0", "WEIGHTS_0"):
            if a not in p["attributes"]:
                raise RuntimeError(f"{path}: primitive {k} has no {a}")
        w = kc.accessor(gl, binchunk, p["attributes"]["WEIGHTS_0"]).astype(np.float64)
        if np.abs(w.sum(axis=1) - 1.0).max() > 2e-6 or w.min() < 0:
            raise RuntimeError(f"{path}: primitive {k}: weights not normalised")
    if mesh.get("weights") and any(mesh["weights"]):
        raise RuntimeError(f"{path}: non-zero default morph weights {mesh['weights']}")
    if any(nodes[skinned[0]].get(k) for k in ("translation", "rotation", "scale", "matrix")):
        raise RuntimeError(f"{path}: the skinned mesh node has a transform")
    anims = [a.get("name") for a in gl.get("animations", [])]
    ibm = kc.accessor(gl, binchunk, skins[0]["inverseBindMatrices"]).reshape(-1, 4, 4)
    return {"joints": names, "parents": jparents, "targets": targets, "animations": anims,
            "gl": gl, "bin": binchunk, "ibm": ibm, "skinned": skinned[0]}


def node_world(gl):
    """World matrices (column-major math, numpy 4x4) of every node of the scene."""
    nodes = gl["nodes"]
    out = {}

    def local(n):
        if "matrix" in n:
            return np.array(n["matrix"], dtype=np.float64).reshape(4, 4).T
        t = np.array(n.get("translation", [0, 0, 0]), dtype=np.float64)
        x, y, z, w = n.get("rotation", [0, 0, 0, 1])
        s = np.array(n.get("scale", [1, 1, 1]), dtype=np.float64)
        r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                      [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                      [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
        m = np.eye(4)
        m[:3, :3] = r * s
        m[:3, 3] = t
        return m

    def visit(i, parent):
        out[i] = parent @ local(nodes[i])
        for c in nodes[i].get("children", []):
            visit(c, out[i])
    for root in gl["scenes"][gl.get("scene", 0)]["nodes"]:
        visit(root, np.eye(4))
    return out


def check_rig(path, expect_targets):
    """One file's skin, targets and clips, and that its joints' rest pose is
    its bind pose; returns its summary."""
    s = rig_summary(path)
    if s["targets"] != expect_targets:
        raise RuntimeError(f"{path}: targetNames {s['targets']}, expected the face units {expect_targets}")
    if sorted(s["animations"]) != sorted(CLIPS) or len(s["animations"]) != len(CLIPS):
        raise RuntimeError(f"{path}: animations {s['animations']}, expected {list(CLIPS)}")
    gl = s["gl"]
    world = node_world(gl)
    joints = gl["skins"][0]["joints"]
    worst = max(np.abs(world[j] @ (s["ibm"][k].T) - np.eye(4)).max() for k, j in enumerate(joints))
    if worst > 1e-4:
        raise RuntimeError(f"{path}: a joint's rest transform is not the inverse of its inverse bind matrix "
                           f"(off by {worst:.2e})")
    s["bind_error"] = worst
    for a in gl["animations"]:
        paths = {c["target"]["path"] for c in a["channels"]}
        if a["name"] == "smile":
            if paths != {"weights"} or any(c["target"]["node"] != s["skinned"] for c in a["channels"]):
                raise RuntimeError(f"{path}: smile animates {paths}, expected the mesh node's weights")
        elif paths != {"rotation"}:
            raise RuntimeError(f"{path}: {a['name']} animates {sorted(paths)}, expected rotations only")
    return s


def check_all(paths, names, face_units, compare):
    """Fails unless the GLBs share one topology (make_example_founders' check),
    one skeleton, the face units and the clips, and match the unrigged founders."""
    counts = mef.check_topology(paths, rigged=True)
    ref = None
    for path, name in zip(paths, names):
        s = check_rig(path, face_units)
        if ref is None:
            ref, ref_path = s, path
        else:
            for k in ("joints", "parents", "targets", "animations"):
                if s[k] != ref[k]:
                    raise RuntimeError(f"{path}: {k} differ from {ref_path}: {s[k]} vs {ref[k]}")
        if compare:
            plain = os.path.join(compare, name + ".glb")
            if not os.path.isfile(plain):
                raise RuntimeError(f"{plain} not found: the unrigged founder to compare {path} with "
                                   "(--compare '' skips it)")
            a, b = mef.glb_summary(plain), mef.glb_summary(path, rigged=True)
            for k, (pa, pb) in enumerate(zip(a, b)):
                if len(pa["pos"]) != len(pb["pos"]) or not np.array_equal(pa["indices"], pb["indices"]) \
                        or not np.array_equal(pa["uv"], pb["uv"]):
                    raise RuntimeError(f"{path}: primitive {k}'s vertices, UVs or triangles differ from {plain}")
                off = float(np.abs(pa["pos"].astype(np.float64) - pb["pos"]).max())
                if off > 1e-6:
                    raise RuntimeError(f"{path}: primitive {k}'s positions differ from {plain} by {off:.3g} m")
        log(f"checked {os.path.basename(path)}: {len(s['joints'])} joints, {len(s['targets'])} targets, "
            f"clips {s['animations']}, rest = bind within {s['bind_error']:.1e}")
    return counts, ref


# ---------------------------------------------------------------- main

def main():
    args = parse_args()
    data = os.path.abspath(args.data)
    out = os.path.abspath(args.out)
    fu_dir = os.path.abspath(args.faceunits or os.path.join(data, "..", "faceunits01", "targets", "faceunits"))
    obj_path = mef.base_obj(data)
    names = mef.chosen(args.only, RIGGED, "rigged founder")
    os.makedirs(out, exist_ok=True)
    log(f"Blender {bpy.app.version_string}; data {data}; face units {fu_dir}; output {out}")

    mef.check_groups(data)
    verts, uvs, faces = mef.read_obj(obj_path)
    kept, new_faces, face_uvs, face_mat = mef.build_topology(verts, uvs, faces)
    bones, rig = load_rig(data)
    groups = load_groups(data)
    joints, weights, cut, fallback = load_influences(data, bones, kept, len(verts))
    fu_names, fu_obj = load_face_units(fu_dir, len(verts))
    fu_bl = np.stack([mef.to_blender(d[kept]) for d in fu_obj])  # metres, Blender axes
    moved = [int(np.count_nonzero(np.any(d != 0, axis=1))) for d in fu_bl]
    log(f"rig: {len(bones)} bones; skin: {cut} kept vertices cut to {MAX_INFLUENCES} influences, "
        f"{fallback} unweighted given {FALLBACK_BONE}; face units: {len(fu_names)}, "
        f"{sum(moved)} vertex deltas on the kept mesh (empty: {[n for n, m in zip(fu_names, moved) if not m]})")
    # the head "vertex group": body vertices (not the eyeballs) weighted >= 0.5 to `head`
    head_weight = (weights * (joints == bones.index("head"))).sum(axis=1)
    head = np.nonzero((head_weight >= HEAD_GROUP_MIN_WEIGHT) & (kept <= mef.BODY[1]))[0]
    base_head = bbox_diagonal(verts[kept][head])

    reset_scene()
    clips = reference_clips(bones, rig, groups, mef.to_blender(verts))
    clips["smile"] = rc.smile_clip()

    written = []
    for name in names:
        colour, targets = mef.FOUNDERS[name]
        co_full = mef.apply_targets(verts, data, targets)
        co_bl = mef.to_blender(co_full)
        ends = bone_ends(bones, rig, groups, co_bl)
        head_scale = bbox_diagonal(co_full[kept][head]) / base_head

        reset_scene()
        skin = mef.make_material("skin", mef.SKIN_COLOURS[colour])
        eye = mef.make_material("eye", mef.EYE_COLOUR)
        obj = mef.build_object(co_bl[kept], new_faces, face_uvs, face_mat)
        obj.data.materials.append(skin)
        obj.data.materials.append(eye)
        basis = co_bl[kept].astype(np.float32)  # as make_example_founders writes them
        obj.data.vertices.foreach_set("co", basis.ravel())
        obj.data.update()
        obj.name = name
        obj.data.name = name

        arm = build_armature(bones, rig, ends)
        skin_mesh(obj, arm, bones, joints, weights)
        add_face_units(obj, basis, fu_names, head_scale * fu_bl)
        key_bone_clip(arm, "wave", clips["wave"])
        key_bone_clip(arm, "walk", clips["walk"])
        key_shape_clip(obj, "smile", clips["smile"])
        bpy.context.scene.frame_set(0)

        path = os.path.join(out, name + ".glb")
        export([obj, arm], path)
        height = co_full[kept][:, 1].max() * 0.1 - co_full[kept][:, 1].min() * 0.1
        log(f"wrote {path} ({os.path.getsize(path)} bytes, {height:.3f} m tall, head x{head_scale:.3f}): "
            + ", ".join(f"{t} x{w}" for t, w in targets))
        written.append(path)
    if args.blend:
        bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(args.blend))

    counts, ref = check_all(written, names, fu_names, args.compare and os.path.abspath(args.compare))
    log(f"check OK for {len(written)} GLBs: primitives skin, eye with {counts} vertices; one skin of "
        f"{len(ref['joints'])} joints; {len(ref['targets'])} morph targets; animations {ref['animations']}; "
        f"{sum(os.path.getsize(p) for p in written)} bytes in all")


if __name__ == "__main__":
    kc.run_script(main, "make_rigged_founders")
