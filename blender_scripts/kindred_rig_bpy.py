"""kindred_rig_bpy.py - the Blender side of rigged individuals, shared by
kindred_tree.py and the add-on (kindred_rig.py is the bpy-free side).

A kindred GLB with a skin imports (Blender's glTF importer, 3.4 and 5.0) as
an armature, the skinned mesh parented to it with an Armature modifier, an
empty for the glTF mesh node (holding its extras) and, in 5.0, an
`Icosphere` bone shape; each clip is an action on an NLA track named by the
clip (bone clips on the armature, morph-weight clips such as `smile` on the
mesh's shape keys), and the importer leaves one face clip assigned.
tidy_rig() makes that one individual: the armature `<id>_rig`, the mesh (the
object named `<id>`, parented to it), the empty's properties moved onto the
mesh, no bone shape, every clip's action named `<id>_<clip>` on its muted
track and none assigned, so nothing moves until asked.

Posing is static: a clip's actions are assigned, the scene is evaluated at
the clip's frame, and the actions are taken off again, leaving the pose
bones and shape keys at those values. So a pose renders the same in any
scene and at any frame (the portrait tiles are rendered in a scene of their
own). bpy is passed in or imported inside functions: this module loads
without it.
"""

import math
import re

try:  # inside the kindred add-on package
    from . import kindred_rig as kr
except ImportError:  # a script beside kindred_rig.py (its folder is on sys.path)
    import kindred_rig as kr

RIG_SUFFIX = "_rig"


# --------------------------------------------------------------------------
# Import


def _copy_props(src, dst):
    for k in src.keys():
        if k not in dst.keys():
            v = src[k]
            dst[k] = v.to_dict() if hasattr(v, "to_dict") else v


def _base(name):
    """A Blender name without its ".001" suffix."""
    return re.sub(r"\.\d{3,}$", "", name)


def _rename(bpy, idb, collection, name):
    """Name a datablock exactly `name` (a leftover of that name is moved aside)."""
    idb.name = name
    if idb.name != name:
        other = collection.get(name)
        if other is not None and other != idb:
            other.name = name + ".clash"
        idb.name = name


def tidy_rig(bpy, created, iid, path=None):
    """When the objects `created` by importing one GLB (`path`) hold an
    armature driving a mesh, make them individual `iid`'s rig (see the
    module's docstring), drop what it no longer needs from `created` and
    return the skinned mesh; else None (nothing is changed). The shape keys
    get the file's default weights back (the face clip the importer left
    assigned has already been evaluated on them)."""
    arm = next((o for o in created if o.type == "ARMATURE"), None)
    if arm is None:
        return None
    mesh = next((o for o in created if o.type == "MESH"
                 and any(m.type == "ARMATURE" and m.object == arm for m in o.modifiers)), None)
    if mesh is None:
        return None
    shapes = {pb.custom_shape for pb in arm.pose.bones if pb.custom_shape is not None}
    for pb in arm.pose.bones:
        pb.custom_shape = None
    empties = [o for o in created if o.type == "EMPTY" and o.parent == arm and not o.children
               and _base(o.name) == _base(mesh.name)]
    for e in empties:  # the glTF mesh node (NAME beside the mesh NAME.001): its extras go onto the mesh
        _copy_props(e, mesh)
    doomed = [o for o in created if o in shapes or o in empties]
    created[:] = [o for o in created if o not in doomed]
    for o in doomed:
        data = o.data
        bpy.data.objects.remove(o)
        if data is not None and data.users == 0:
            bpy.data.meshes.remove(data)
    _rename(bpy, arm, bpy.data.objects, iid + RIG_SUFFIX)
    _rename(bpy, arm.data, bpy.data.armatures, iid + RIG_SUFFIX)
    arm["kindred_rig_of"] = iid
    for idb in (arm, mesh.data.shape_keys):
        ad = idb.animation_data if idb is not None else None
        if ad is None:
            continue
        ad.action = None
        for track in ad.nla_tracks:
            track.mute = True
            for strip in track.strips:
                act = strip.action
                if act is not None and act.get("kindred_clip") is None:
                    _rename(bpy, act, bpy.data.actions, "%s_%s" % (iid, track.name))
                    act["kindred_clip"] = track.name
                    act["kindred_id"] = iid
    keys = mesh.data.shape_keys
    if keys is not None:
        weights = kr.glb_rig(path).weights if path else {}
        for kb in keys.key_blocks:
            if kb != keys.reference_key:
                kb.value = weights.get(kb.name, 0.0)
    return mesh


# --------------------------------------------------------------------------
# Finding an individual's rig and clips


def rig_of(obj):
    """(armature, mesh) of a rigged individual from its mesh or its
    armature, else None."""
    if obj is None:
        return None
    if obj.type == "ARMATURE" and obj.get("kindred_rig_of") is not None:
        for child in obj.children:
            if child.type == "MESH" and any(m.type == "ARMATURE" and m.object == obj for m in child.modifiers):
                return obj, child
        return None
    parent = obj.parent
    if obj.type == "MESH" and parent is not None and parent.type == "ARMATURE" and \
            parent.get("kindred_rig_of") is not None:
        return parent, obj
    return None


def mover(obj):
    """The object that places an individual: its armature when rigged."""
    rig = rig_of(obj)
    return rig[0] if rig else obj


def clips(obj):
    """{clip: [(datablock, action)]} of a rigged individual, sorted by name:
    the actions on the NLA tracks of its armature and its shape keys."""
    rig = rig_of(obj)
    out = {}
    if rig is None:
        return out
    arm, mesh = rig
    for idb in (arm, mesh.data.shape_keys):
        ad = idb.animation_data if idb is not None else None
        for track in (ad.nla_tracks if ad is not None else []):
            for strip in track.strips:
                if strip.action is not None:
                    out.setdefault(track.name, []).append((idb, strip.action))
    return dict(sorted(out.items()))


def frame_range(entries):
    """(first, last) frame of a clip's actions."""
    ranges = [tuple(act.frame_range) for _, act in entries]
    return min(r[0] for r in ranges), max(r[1] for r in ranges)


def assign(idb, action):
    """Give a datablock an action (None: take it off); in 4.4+ also the
    action's slot for that kind of datablock."""
    ad = idb.animation_data_create()
    ad.action = action
    if action is not None and hasattr(ad, "action_slot"):
        kind = getattr(idb, "id_type", "OBJECT")
        slot = next((s for s in action.slots if s.target_id_type in (kind, "UNSPECIFIED")), None)
        if slot is not None and ad.action_slot != slot:
            ad.action_slot = slot


def _frame_set(scene, frame):
    whole = math.floor(frame)
    scene.frame_set(int(whole), subframe=float(frame - whole))


# --------------------------------------------------------------------------
# Posing


def pose_at(bpy, groups):
    """Static poses: `groups` [(frame, [(datablock, action)])]: each group's
    actions are assigned, the scene evaluated at its frame, and taken off
    again (the values stay). The scene's frame is left as it was."""
    scene = bpy.context.scene
    start = scene.frame_current
    try:
        for frame, entries in groups:
            for idb, act in entries:
                assign(idb, act)
            _frame_set(scene, frame)
            for idb, _ in entries:
                assign(idb, None)
    finally:
        scene.frame_set(start)
    bpy.context.view_layer.update()


def pose_here(bpy, obj, clip):
    """Pose one individual with `clip` at the scene's current frame, kept
    as its pose (the clip does not stay assigned). Returns the frame."""
    entries = clips(obj).get(clip)
    if not entries:
        raise kr.RigError("%s has no clip %r" % (obj.name, clip))
    frame = bpy.context.scene.frame_current
    pose_at(bpy, [(frame, entries)])
    return frame


def play(bpy, obj, clip):
    """Assign `clip`'s actions to the individual (its armature, or its shape
    keys for a face clip) and set the scene's frame range to the clip's:
    the timeline then plays it. Returns (first, last) frame."""
    entries = clips(obj).get(clip)
    if not entries:
        raise kr.RigError("%s has no clip %r" % (obj.name, clip))
    stop(obj)
    for idb, act in entries:
        assign(idb, act)
    f0, f1 = frame_range(entries)
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = int(math.floor(f0)), int(math.ceil(f1))
    if not scene.frame_start <= scene.frame_current <= scene.frame_end:
        scene.frame_set(scene.frame_start)
    return f0, f1


def stop(obj):
    """Take every clip off the individual (it keeps the pose of the frame
    it was last evaluated at)."""
    rig = rig_of(obj)
    if rig is None:
        return
    for idb in (rig[0], rig[1].data.shape_keys):
        if idb is not None and idb.animation_data is not None and idb.animation_data.action is not None:
            assign(idb, None)


def playing(obj):
    """The clip assigned to the individual now, or ""."""
    rig = rig_of(obj)
    for idb in ((rig[0], rig[1].data.shape_keys) if rig else ()):
        ad = idb.animation_data if idb is not None else None
        if ad is not None and ad.action is not None:
            return ad.action.get("kindred_clip", ad.action.name)
    return ""


def rest(obj):
    """Back to the rest pose (every pose bone's transform cleared)."""
    rig = rig_of(obj)
    if rig is None:
        return
    stop(obj)
    for pb in rig[0].pose.bones:
        pb.location = (0.0, 0.0, 0.0)
        pb.rotation_quaternion = (1.0, 0.0, 0.0, 0.0)
        pb.rotation_euler = (0.0, 0.0, 0.0)
        pb.scale = (1.0, 1.0, 1.0)


def set_keys(obj, weights):
    """Set shape keys [(name, weight)] on a mesh (sliders widened to hold
    weights outside 0..1). Unknown names raise RigError."""
    keys = obj.data.shape_keys if obj.type == "MESH" else None
    for name, w in weights:
        kb = keys.key_blocks.get(name) if keys is not None else None
        if kb is None:
            raise kr.RigError("%s has no shape key %r" % (obj.name, name))
        kb.slider_min, kb.slider_max = min(kb.slider_min, w), max(kb.slider_max, w)
        kb.value = w


def apply_pose(bpy, people, plan, reframe=None):
    """Apply a kindred_rig.Plan to the tree's people {id: (obj, created)}:
    every planned individual posed with the clip at its time (one scene
    evaluation per distinct frame), then the expression's shape keys set.
    `reframe` (the tree camera) is called after a pose. Prints one line."""
    if plan is None:
        return
    if plan.clip:
        groups = {}
        for iid in plan.ids:
            obj = people[iid][0]
            entries = clips(obj).get(plan.clip)
            if not entries:
                raise kr.RigError("%s: individual %r was imported without clip %r (Blender %s)"
                                  % (obj.get("kindred_mesh", iid), iid, plan.clip, bpy.app.version_string))
            frame = kr.frame_at(plan.seconds[iid], plan.clips[iid], frame_range(entries))
            groups.setdefault(round(frame, 6), []).extend(entries)
        pose_at(bpy, sorted(groups.items()))
    for iid in plan.ids:
        set_keys(people[iid][0], plan.expression)
    bpy.context.view_layer.update()
    if plan.clip and reframe is not None:
        reframe()
    print("kindred_tree: posed %s" % plan.describe())


# --------------------------------------------------------------------------
# Portraits


def head_vertices(objs, fraction, world_vertices):
    """World vertices of an individual's head: the top `fraction` of its
    meshes' height (Blender Z up; `world_vertices(objs)` gives them as
    evaluated). A rigged individual's are chosen at rest (a raised hand is
    not its head) and moved rigidly with the bone that weighs most on them,
    so the framing follows the pose but not the face's expression."""
    import numpy as np
    rig = next((rig_of(o) for o in objs if o.type == "MESH" and rig_of(o)), None)
    if rig is None:
        v = world_vertices(objs)
        if v is None:
            return None
        z0, z1 = v[:, 2].min(), v[:, 2].max()
        return v[v[:, 2] >= z1 - fraction * (z1 - z0)]
    arm, mesh = rig
    n = len(mesh.data.vertices)
    if n == 0:
        return None
    co = np.empty(n * 3, dtype=np.float32)
    mesh.data.vertices.foreach_get("co", co)
    mw = np.array([list(row) for row in mesh.matrix_world], dtype=np.float64)
    v = co.reshape(n, 3).astype(np.float64) @ mw[:3, :3].T + mw[:3, 3]
    z0, z1 = v[:, 2].min(), v[:, 2].max()
    keep = np.nonzero(v[:, 2] >= z1 - fraction * (z1 - z0))[0]
    weight = {}
    verts = mesh.data.vertices
    for i in keep.tolist():
        for g in verts[i].groups:
            weight[g.group] = weight.get(g.group, 0.0) + g.weight
    names = [g.name for g in mesh.vertex_groups]
    best = max(weight, key=weight.get) if weight else None
    pb = arm.pose.bones.get(names[best]) if best is not None and best < len(names) else None
    if pb is None:
        return v[keep]
    am = arm.matrix_world
    m = am @ pb.matrix @ pb.bone.matrix_local.inverted() @ am.inverted()
    m = np.array([list(row) for row in m], dtype=np.float64)
    return v[keep] @ m[:3, :3].T + m[:3, 3]


# --------------------------------------------------------------------------
# The add-on's Live re-import and removal


def remove_person(bpy, obj):
    """Remove an individual's object, and its armature when rigged."""
    rig = rig_of(obj)
    bpy.data.objects.remove(obj)
    if rig is not None and rig[0] != obj:
        bpy.data.objects.remove(rig[0])


def swap_rig(bpy, old, new, iid):
    """Live: `old` (an individual's mesh, already given `new`'s mesh data
    and so its shape keys and their face clips) also gets the skeleton and
    the bone clips of `new`, a fresh import of its GLB: its armature object
    stays (place, name, collections), its armature data and NLA tracks are
    replaced, and the clips' actions take the names `<iid>_<clip>`. False
    when either is not rigged."""
    a, b = rig_of(old), rig_of(new)
    if a is None or b is None:
        return False
    arm, fresh = a[0], b[0]
    stop(old)
    data = arm.data
    arm.data = fresh.data
    if data.users == 0:
        bpy.data.armatures.remove(data)
    _rename(bpy, arm.data, bpy.data.armatures, iid + RIG_SUFFIX)
    ad = arm.animation_data_create()
    gone = [s.action for t in ad.nla_tracks for s in t.strips if s.action is not None]
    for t in list(ad.nla_tracks):
        ad.nla_tracks.remove(t)
    src = fresh.animation_data
    for t in (src.nla_tracks if src is not None else []):
        track = ad.nla_tracks.new()
        track.name, track.mute = t.name, True
        for s in t.strips:
            track.strips.new(s.name, int(s.frame_start), s.action)
    for idb in (arm, old.data.shape_keys):
        ad = idb.animation_data if idb is not None else None
        for t in (ad.nla_tracks if ad is not None else []):
            for s in t.strips:
                if s.action is not None and s.action.get("kindred_id") != iid:
                    s.action["kindred_id"] = iid
                    gone_name = "%s_%s" % (iid, t.name)
                    old_act = bpy.data.actions.get(gone_name)
                    if old_act is not None and old_act != s.action:
                        old_act.name = gone_name + ".old"
                    s.action.name = gone_name
    for act in gone:
        if act.users == 0:
            bpy.data.actions.remove(act)
    return True
