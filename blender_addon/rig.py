"""Kindred add-on: posing a rigged individual (the Pose panel and its
operators; registered from __init__.py beside ops.py).

For the selected individual of a rigged tree (its mesh `<id>` or its
armature `<id>_rig`): a clip dropdown (the individual's clips, the actions
on its NLA tracks), **Play** / **Stop**, **Pose** (the clip at the current
frame, kept as the individual's pose) and **Rest**, and its shape keys (the
face units) as sliders, with **Neutral face**. The work is done by the
shared kindred_rig_bpy.py, as for `kindred_tree.py --pose --expression`.
"""

import bpy
from bpy.props import EnumProperty, PointerProperty, StringProperty

from . import kindred_rig as kr
from . import kindred_rig_bpy as kb

# Blender does not keep the strings of a dynamic enum's items: hold them here.
_ITEMS = []
NONE = "NONE"


def individual(context):
    """The selected rigged individual's mesh (it holds the kindred_* properties), or None."""
    rig = kb.rig_of(context.active_object)
    return rig[1] if rig else None


def _clip_items(self, context):
    mesh = individual(context)
    names = list(kb.clips(mesh)) if mesh is not None else []
    _ITEMS[:] = [(n, n, "Clip %r of %s" % (n, mesh.name)) for n in names] or [(NONE, "(no clips)", "")]
    return _ITEMS


class KindredRigSettings(bpy.types.PropertyGroup):
    clip: EnumProperty(name="Clip", items=_clip_items, description="One of the selected individual's clips")


def _clip(self, context):
    clip = self.clip or context.scene.kindred_rig.clip
    if not clip or clip == NONE:
        raise kr.RigError("%s has no clips" % individual(context).name)
    return clip


class _RigOperator:
    clip: StringProperty(name="Clip", description="The clip (empty: the panel's)")

    @classmethod
    def poll(cls, context):
        return individual(context) is not None

    def fail(self, message):
        self.report({"ERROR"}, message)
        return {"CANCELLED"}


class KINDRED_OT_clip_play(_RigOperator, bpy.types.Operator):
    """Play the clip on the selected individual (its action assigned, the scene's frame range set to it)"""
    bl_idname = "kindred.clip_play"
    bl_label = "Play"

    def execute(self, context):
        mesh = individual(context)
        try:
            clip = _clip(self, context)
            f0, f1 = kb.play(bpy, mesh, clip)
        except kr.RigError as e:
            return self.fail(str(e))
        screen = context.screen
        if not bpy.app.background and screen is not None and not screen.is_animation_playing:
            bpy.ops.screen.animation_play()
        self.report({"INFO"}, "%s: playing %s (frames %g-%g)" % (mesh.name, clip, f0, f1))
        return {"FINISHED"}


class KINDRED_OT_clip_stop(_RigOperator, bpy.types.Operator):
    """Stop playing and take the clip off the selected individual (it keeps the pose of this frame)"""
    bl_idname = "kindred.clip_stop"
    bl_label = "Stop"

    def execute(self, context):
        screen = context.screen
        if not bpy.app.background and screen is not None and screen.is_animation_playing:
            bpy.ops.screen.animation_cancel(restore_frame=False)
        kb.stop(individual(context))
        return {"FINISHED"}


class KINDRED_OT_clip_pose(_RigOperator, bpy.types.Operator):
    """Pose the selected individual with the clip at the current frame, kept as its pose"""
    bl_idname = "kindred.clip_pose"
    bl_label = "Pose"

    def execute(self, context):
        mesh = individual(context)
        try:
            clip = _clip(self, context)
            frame = kb.pose_here(bpy, mesh, clip)
        except kr.RigError as e:
            return self.fail(str(e))
        self.report({"INFO"}, "%s: posed with %s at frame %d" % (mesh.name, clip, frame))
        return {"FINISHED"}


class KINDRED_OT_rest_pose(_RigOperator, bpy.types.Operator):
    """Put the selected individual back in its rest pose"""
    bl_idname = "kindred.rest_pose"
    bl_label = "Rest"

    def execute(self, context):
        kb.rest(individual(context))
        context.view_layer.update()
        return {"FINISHED"}


class KINDRED_OT_neutral_face(_RigOperator, bpy.types.Operator):
    """Set every shape key of the selected individual to 0"""
    bl_idname = "kindred.neutral_face"
    bl_label = "Neutral face"

    def execute(self, context):
        keys = individual(context).data.shape_keys
        if keys is not None:
            kb.set_keys(individual(context), [(k.name, 0.0) for k in keys.key_blocks if k != keys.reference_key])
        return {"FINISHED"}


class KINDRED_PT_rig(bpy.types.Panel):
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "Kindred"
    bl_label = "Pose"
    bl_idname = "KINDRED_PT_rig"

    @classmethod
    def poll(cls, context):
        return individual(context) is not None

    def draw(self, context):
        lay, mesh = self.layout, individual(context)
        arm = mesh.parent
        lay.label(text="%s (%s)" % (mesh.name, arm.name), icon="ARMATURE_DATA")
        lay.prop(context.scene.kindred_rig, "clip")
        row = lay.row(align=True)
        row.operator("kindred.clip_play", icon="PLAY")
        row.operator("kindred.clip_stop", icon="PAUSE")
        row = lay.row(align=True)
        row.operator("kindred.clip_pose", icon="POSE_HLT")
        row.operator("kindred.rest_pose", icon="LOOP_BACK")
        now = kb.playing(mesh)
        if now:
            lay.label(text="Assigned: %s (frames %d-%d)" % (now, context.scene.frame_start, context.scene.frame_end),
                      icon="ACTION")
        keys = mesh.data.shape_keys
        if keys is None:
            return
        lay.label(text="Shape keys (%d)" % (len(keys.key_blocks) - 1), icon="SHAPEKEY_DATA")
        if hasattr(bpy.types, "MESH_UL_shape_keys"):  # Blender's own list: a value slider per key
            lay.template_list("MESH_UL_shape_keys", "kindred_keys", keys, "key_blocks", mesh,
                              "active_shape_key_index", rows=8)
            active = mesh.active_shape_key
            if active is not None and active != keys.reference_key:
                lay.prop(active, "value", text=active.name, slider=True)
        else:
            col = lay.column(align=True)
            for k in keys.key_blocks:
                if k != keys.reference_key:
                    col.prop(k, "value", text=k.name, slider=True)
        lay.operator("kindred.neutral_face", icon="X")


CLASSES = (KindredRigSettings, KINDRED_OT_clip_play, KINDRED_OT_clip_stop, KINDRED_OT_clip_pose,
           KINDRED_OT_rest_pose, KINDRED_OT_neutral_face, KINDRED_PT_rig)


def register():
    for c in CLASSES:
        bpy.utils.register_class(c)
    bpy.types.Scene.kindred_rig = PointerProperty(type=KindredRigSettings)


def unregister():
    del bpy.types.Scene.kindred_rig
    for c in reversed(CLASSES):
        bpy.utils.unregister_class(c)
