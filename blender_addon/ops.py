"""Kindred add-on: preferences, scene settings, operators and the sidebar
panels (3D View > Sidebar > Kindred).

Long work never runs on Blender's UI thread: `kindred run` is a subprocess
(core.Job) polled by a bpy.app.timers callback, and the tree is imported one
individual per timer tick. Headless (no event loop runs timers), `pump()`
runs the same callbacks inline until they are done.
"""

import json
import os
import shutil
import time

import bpy
from bpy.props import EnumProperty, IntProperty, PointerProperty, StringProperty

from . import core
from . import export_founders as ef
from . import scene as ks

ADDON = __package__  # "kindred" as a legacy add-on, "bl_ext.<repo>.kindred" as an extension
SEX_ITEMS = [("female", "Female", "A female founder"), ("male", "Male", "A male founder")]

# One long task at a time (breed or preview), and the live follower.
STATE = {"task": None, "live": None, "status": "", "progress": -1.0, "error": ""}


def prefs(context=None):
    context = context or bpy.context
    addon = context.preferences.addons.get(ADDON)
    return addon.preferences if addon else None


def kindred_binary(context=None):
    p = prefs(context)
    return core.find_kindred(p.kindred_binary if p else "")


def settings(context=None):
    return (context or bpy.context).scene.kindred


def set_status(text, progress=-1.0, error=""):
    STATE["status"], STATE["progress"], STATE["error"] = text, progress, error
    for win in getattr(bpy.context.window_manager, "windows", []):
        for area in win.screen.areas:
            if area.type == "VIEW_3D":
                area.tag_redraw()


# --------------------------------------------------------------------------
# Preferences and settings


class KindredPreferences(bpy.types.AddonPreferences):
    bl_idname = ADDON

    kindred_binary: StringProperty(
        name="kindred binary", subtype="FILE_PATH",
        description="The kindred program (empty: `kindred` on PATH)")

    def draw(self, context):
        self.layout.prop(self, "kindred_binary")
        try:
            self.layout.label(text="Using " + core.find_kindred(self.kindred_binary))
        except core.AddonError as e:
            self.layout.label(text=str(e), icon="ERROR")


class KindredSettings(bpy.types.PropertyGroup):
    drop_dir: StringProperty(name="Drop folder", subtype="DIR_PATH",
                             description="Where founder GLBs, founders.json and lineage TOMLs live")
    founder_mode: EnumProperty(name="Founders", items=[
        ("OBJECTS", "Objects", "Each marked mesh object is a founder"),
        ("SHAPE_KEYS", "Shape keys", "Each shape key of the active object is a founder")])
    lineage: StringProperty(name="Lineage", subtype="FILE_PATH", description="The lineage TOML")
    out_dir: StringProperty(name="Output", subtype="DIR_PATH",
                            description="Where Breed writes (empty: out/<lineage name> beside the lineage)")
    live_dir: StringProperty(name="Watch output", subtype="DIR_PATH",
                             description="A lineage's folder in `kindred watch`'s output (OUT/<lineage>)")
    gene: StringProperty(name="Gene", description="The gene whose zone to highlight")
    preview_count: IntProperty(name="Children", default=4, min=1, max=32)
    inspect_text: StringProperty(name="kindred inspect", default="")


# --------------------------------------------------------------------------
# Timers


def _tick_task():
    """Timer callback of the current task; returns the next interval or None."""
    task = STATE["task"]
    if task is None:
        return None
    try:
        again = task.tick()
    except (core.AddonError, ef.ExportError, ks.kt.KindredError) as e:
        again = False
        task.finish_error(str(e))
    except Exception as e:  # never leave a timer raising forever
        again = False
        task.finish_error("unexpected %s: %s" % (type(e).__name__, e))
    if again:
        return 0.1
    STATE["task"] = None
    return None


def _tick_live():
    live = STATE["live"]
    if live is None:
        return None
    try:
        live.tick()
    except (core.AddonError, ks.kt.KindredError) as e:
        set_status("live: %s" % e, error=str(e))
    return 1.0


def start_task(task):
    if STATE["task"] is not None:
        raise core.AddonError("kindred is busy (%s): wait or cancel it" % STATE["task"].what)
    STATE["task"] = task
    if not bpy.app.timers.is_registered(_tick_task):
        bpy.app.timers.register(_tick_task, first_interval=0.05)


def pump(timeout=600.0):
    """Run the task's timer callback inline until it is done (headless runs,
    where Blender's event loop does not run timers). Returns the status."""
    end = time.time() + timeout
    while STATE["task"] is not None:
        if time.time() > end:
            raise core.AddonError("task still running after %.0f s" % timeout)
        if _tick_task() is not None:
            time.sleep(0.05)
    return STATE["status"], STATE["error"]


def pump_live():
    """One live check, inline (headless)."""
    live = STATE["live"]
    if live is None:
        raise core.AddonError("not following a watch output")
    return live.tick()


class BreedTask:
    """kindred run (a subprocess), then the tree imported one individual per
    tick."""

    what = "breeding"

    def __init__(self, kindred, lineage, out_dir):
        self.lineage, self.out_dir = lineage, out_dir
        self.job = core.Job([kindred, "run", lineage, "--out", out_dir], "kindred run")
        self.builder = None
        self.total = 0
        set_status("breeding %s..." % os.path.basename(lineage), 0.0)

    def tick(self):
        if self.builder is None:
            code = self.job.poll()
            if code is None:
                set_status("breeding: %.1f s %s" % (self.job.elapsed(), self.job.last_line()[-60:]), 0.0)
                return True
            if code != 0:
                raise core.AddonError(self.job.failure(code))
            self.builder = ks.tree_builder(os.path.join(self.out_dir, "manifest.json"))
            self.total = self.builder.start()
            set_status("importing 0/%d" % self.total, 0.0)
            return True
        more = self.builder.step()
        done = self.builder.next
        set_status("importing %d/%d" % (done, self.total), done / max(self.total, 1))
        if more:
            return True
        self.builder.finish()
        ks.after_import(self.builder)
        s = settings()
        s.live_dir = s.live_dir or self.out_dir
        set_status("bred %d individuals into %s (%.1f s)" % (self.total, self.out_dir, self.job.elapsed()), 1.0)
        return False

    def finish_error(self, msg):
        self.job.cancel()
        set_status(msg, error=msg)


class PreviewTask:
    """kindred run on a temporary lineage: the lineage plus N new children of
    a pair (fresh ids, so fresh meioses; nobody else changes), then the
    children imported into the preview collection."""

    what = "previewing children"

    def __init__(self, kindred, lineage, father, mother, n):
        self.father, self.mother = father, mother
        self.tmp, toml, self.ids = core.preview_lineage(lineage, father, mother, n)
        self.out = os.path.join(self.tmp, "out")
        self.job = core.Job([kindred, "run", toml, "--out", self.out, "--allow-outside", "--quiet"],
                            "kindred run (preview)")
        set_status("breeding %d children of %s and %s..." % (n, father, mother), 0.0)

    def tick(self):
        code = self.job.poll()
        if code is None:
            set_status("previewing: %.1f s" % self.job.elapsed(), 0.0)
            return True
        try:
            if code != 0:
                raise core.AddonError(self.job.failure(code))
            made = ks.import_preview(self.out, self.ids, self.father, self.mother)
        finally:
            shutil.rmtree(self.tmp, ignore_errors=True)
        set_status("%d preview children of %s and %s: keep or discard them"
                   % (len(made), self.father, self.mother), 1.0)
        return False

    def finish_error(self, msg):
        self.job.cancel()
        shutil.rmtree(self.tmp, ignore_errors=True)
        set_status(msg, error=msg)


class LiveFollower:
    """Follows OUT/<lineage> of `kindred watch`: when the manifest changes (a
    build landed; kindred swaps the folder whole), updates the scene."""

    def __init__(self, out_dir):
        self.out_dir = out_dir
        self.seen = None
        self.last = None

    def tick(self):
        sig = ks.manifest_signature(self.out_dir)
        if sig is None or sig == self.seen:
            return None
        report = ks.live_update(self.out_dir)
        self.seen = sig
        self.last = report
        set_status("live: %d re-imported (%s), %d added, %d removed, %d unchanged"
                   % (len(report["changed"]), ", ".join(report["changed"][:6]), len(report["added"]),
                      len(report["removed"]), len(report["unchanged"])))
        return report


# --------------------------------------------------------------------------
# Operators


def _fail(op, msg):
    set_status(msg, error=msg)
    op.report({"ERROR"}, msg)
    return {"CANCELLED"}


def _done(op, msg, level="INFO"):
    set_status(msg)
    op.report({level}, msg)
    return {"FINISHED"}


class KINDRED_OT_mark_founder(bpy.types.Operator):
    """Mark the selected objects (or the active shape key) as founders of this sex"""
    bl_idname = "kindred.mark_founder"
    bl_label = "Mark as founder"
    bl_options = {"REGISTER", "UNDO"}

    sex: EnumProperty(name="Sex", items=SEX_ITEMS)

    def execute(self, context):
        s = settings(context)
        if s.founder_mode == "SHAPE_KEYS":
            obj = context.active_object
            keys = obj.data.shape_keys if obj is not None and obj.type == "MESH" else None
            key = obj.active_shape_key if keys else None
            if key is None or key == keys.reference_key:
                return _fail(self, "select an object and one of its shape keys (not the basis)")
            obj["kindred_sex:" + key.name] = self.sex
            self.report({"INFO"}, "shape key %r of %r: %s founder" % (key.name, obj.name, self.sex))
            return {"FINISHED"}
        objs = [o for o in context.selected_objects if o.type == "MESH"]
        if not objs:
            return _fail(self, "select the founder mesh objects")
        for o in objs:
            o["kindred_sex"] = self.sex
            o["kindred_founder"] = True
        self.report({"INFO"}, "%d %s founder(s) marked" % (len(objs), self.sex))
        return {"FINISHED"}


class KINDRED_OT_unmark_founder(bpy.types.Operator):
    """The selected objects are no longer founders"""
    bl_idname = "kindred.unmark_founder"
    bl_label = "Unmark"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        for o in context.selected_objects:
            for k in ("kindred_founder", "kindred_sex"):
                if k in o.keys():
                    del o[k]
        return {"FINISHED"}


def marked_founders(scene):
    return sorted((o for o in scene.objects if o.type == "MESH" and o.get("kindred_founder")),
                  key=lambda o: o.name)


class KINDRED_OT_export_founders(bpy.types.Operator):
    """Export the founders to the drop folder (GLBs + founders.json), as export_founders.py does"""
    bl_idname = "kindred.export_founders"
    bl_label = "Export founders"

    def execute(self, context):
        s = settings(context)
        if not s.drop_dir:
            return _fail(self, "set the drop folder first")
        drop = bpy.path.abspath(s.drop_dir)
        if s.founder_mode == "SHAPE_KEYS":
            obj = context.active_object
            if obj is None or obj.type != "MESH":
                return _fail(self, "make the object holding the founders' shape keys active")
            args = ["--out", drop, "--shape-keys", obj.name]
        else:
            objs = marked_founders(context.scene)
            if not objs:
                return _fail(self, "no founders marked: select mesh objects and press Female or Male")
            args = ["--out", drop, "--objects"] + [o.name for o in objs]
        selected = [o for o in context.view_layer.objects if o.select_get()]
        active = context.view_layer.objects.active
        try:
            code, entries = ef.export(bpy, ef.parse_args(args))
        except ef.ExportError as e:
            return _fail(self, "export: %s" % e)
        except SystemExit as e:
            return _fail(self, "export refused with strict checks (exit %s): %s" % (e.code, "; ".join(ef._warnings)))
        finally:
            for o in context.view_layer.objects:
                o.select_set(o in selected)
            context.view_layer.objects.active = active
        warn = ef._warnings[:]
        msg = "exported %d founder(s) to %s" % (len(entries), drop)
        if warn:
            msg += " with %d warning(s): %s" % (len(warn), warn[0])
        return _done(self, msg, "WARNING" if warn else "INFO")


class KINDRED_OT_create_lineage(bpy.types.Operator):
    """Write a starter lineage for the founders in the drop folder (`kindred init`)"""
    bl_idname = "kindred.create_lineage"
    bl_label = "Create lineage"

    def execute(self, context):
        s = settings(context)
        if not s.drop_dir:
            return _fail(self, "set the drop folder first")
        drop = bpy.path.abspath(s.drop_dir)
        lineage = bpy.path.abspath(s.lineage) if s.lineage else os.path.join(drop, "lineage.toml")
        if os.path.exists(lineage):
            return _fail(self, "%s exists: pick it, or clear the Lineage field for a new one" % lineage)
        try:
            core.init_lineage(kindred_binary(context), drop, lineage)
        except core.AddonError as e:
            return _fail(self, str(e))
        s.lineage = lineage
        return _done(self, "wrote %s" % lineage)


class KINDRED_OT_breed(bpy.types.Operator):
    """Run `kindred run` on the lineage (in the background) and import the family tree"""
    bl_idname = "kindred.breed"
    bl_label = "Breed"

    def execute(self, context):
        s = settings(context)
        if not s.lineage:
            return _fail(self, "pick or create a lineage TOML first")
        lineage = bpy.path.abspath(s.lineage)
        if not os.path.isfile(lineage):
            return _fail(self, "%s does not exist" % lineage)
        out = bpy.path.abspath(s.out_dir) if s.out_dir else core.default_out_dir(lineage)
        try:
            start_task(BreedTask(kindred_binary(context), lineage, out))
        except core.AddonError as e:
            return _fail(self, str(e))
        return {"FINISHED"}


class KINDRED_OT_cancel(bpy.types.Operator):
    """Stop the running kindred task"""
    bl_idname = "kindred.cancel"
    bl_label = "Cancel"

    def execute(self, context):
        task = STATE["task"]
        if task is not None:
            task.finish_error("cancelled")
            STATE["task"] = None
        return {"FINISHED"}


class KINDRED_OT_live_start(bpy.types.Operator):
    """Follow a `kindred watch` output folder: re-import the individuals whose files change"""
    bl_idname = "kindred.live_start"
    bl_label = "Follow"

    def execute(self, context):
        s = settings(context)
        if not s.live_dir:
            return _fail(self, "set the watch output folder (OUT/<lineage>)")
        d = bpy.path.abspath(s.live_dir).rstrip(os.sep)
        live = LiveFollower(d)
        present = ks.people()
        if present and ks.manifest_signature(d) is not None:
            # The tree in the scene came from this folder: start from it.
            live.seen = ks.manifest_signature(d) if context.scene.get("kindred_manifest") == \
                os.path.join(d, "manifest.json") else None
        STATE["live"] = live
        if not bpy.app.timers.is_registered(_tick_live):
            bpy.app.timers.register(_tick_live, first_interval=0.1, persistent=True)
        set_status("following %s" % d)
        return {"FINISHED"}


class KINDRED_OT_live_stop(bpy.types.Operator):
    """Stop following the watch output"""
    bl_idname = "kindred.live_stop"
    bl_label = "Stop"

    def execute(self, context):
        STATE["live"] = None
        if bpy.app.timers.is_registered(_tick_live):
            bpy.app.timers.unregister(_tick_live)
        set_status("stopped following")
        return {"FINISHED"}


class KINDRED_OT_inspect(bpy.types.Operator):
    """Ask `kindred inspect` where each allele of the active individual came from"""
    bl_idname = "kindred.inspect"
    bl_label = "Origins (kindred inspect)"

    def execute(self, context):
        s = settings(context)
        obj = context.active_object
        if obj is None or not obj.get("kindred_id"):
            return _fail(self, "select an individual of the tree")
        if not s.lineage:
            return _fail(self, "pick the lineage TOML (origins need it)")
        try:
            p = core.run_quick([kindred_binary(context), "inspect", bpy.path.abspath(s.lineage),
                                obj["kindred_id"]], "kindred inspect")
        except core.AddonError as e:
            return _fail(self, str(e))
        if p.returncode != 0:
            return _fail(self, "kindred inspect failed (exit %d): %s" % (p.returncode, p.stderr.strip()[-300:]))
        s.inspect_text = p.stdout
        return {"FINISHED"}


class KINDRED_OT_highlight_zone(bpy.types.Operator):
    """Show the gene's zone on the active individual (vertex group and colour attribute "kindred zone")"""
    bl_idname = "kindred.highlight_zone"
    bl_label = "Highlight zone"

    gene: StringProperty(name="Gene")

    def execute(self, context):
        s = settings(context)
        gene = self.gene or s.gene
        if not gene:
            return _fail(self, "choose a gene")
        if not s.lineage:
            return _fail(self, "pick the lineage TOML (its regions file holds the zones)")
        try:
            n = ks.highlight_zone(context.active_object, bpy.path.abspath(s.lineage), gene)
        except core.AddonError as e:
            return _fail(self, str(e))
        set_status("%s: %d vertices in the zone of %s" % (context.active_object.name, n, gene))
        return {"FINISHED"}


def selected_pair(context):
    objs = [o for o in context.selected_objects if o.get("kindred_id") and not o.name.startswith("label:")]
    if len(objs) != 2:
        raise core.AddonError("select exactly two individuals (one female, one male)")
    sexes = {o.get("kindred_sex"): o for o in objs}
    if set(sexes) != {"female", "male"}:
        raise core.AddonError("select one female and one male individual")
    return sexes["male"]["kindred_id"], sexes["female"]["kindred_id"]


class KINDRED_OT_preview_children(bpy.types.Operator):
    """Breed N children of the two selected individuals from fresh meioses into a preview collection"""
    bl_idname = "kindred.preview_children"
    bl_label = "Preview children"

    def execute(self, context):
        s = settings(context)
        if not s.lineage:
            return _fail(self, "pick the lineage TOML the two individuals belong to")
        try:
            father, mother = selected_pair(context)
            start_task(PreviewTask(kindred_binary(context), bpy.path.abspath(s.lineage), father, mother,
                                   s.preview_count))
        except (core.AddonError, OSError) as e:
            return _fail(self, str(e))
        return {"FINISHED"}


class KINDRED_OT_preview_keep(bpy.types.Operator):
    """Keep the preview children in the scene"""
    bl_idname = "kindred.preview_keep"
    bl_label = "Keep"

    def execute(self, context):
        try:
            names = ks.keep_preview()
        except core.AddonError as e:
            return _fail(self, str(e))
        set_status("kept %s (collection %r)" % (", ".join(names), ks.KEPT))
        return {"FINISHED"}


class KINDRED_OT_preview_discard(bpy.types.Operator):
    """Remove the preview children"""
    bl_idname = "kindred.preview_discard"
    bl_label = "Discard"

    def execute(self, context):
        n = ks.discard_preview()
        set_status("discarded %d preview children" % n)
        return {"FINISHED"}


# --------------------------------------------------------------------------
# Panels


class _Panel:
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "Kindred"


def _status(layout):
    if STATE["status"]:
        row = layout.row()
        row.label(text=STATE["status"][:120], icon="ERROR" if STATE["error"] else "INFO")
    if STATE["task"] is not None:
        row = layout.row()
        if STATE["progress"] >= 0 and hasattr(row, "progress"):  # 4.0+
            row.progress(factor=STATE["progress"], text=STATE["status"][:40])
        row.operator("kindred.cancel", icon="CANCEL")


class KINDRED_PT_founders(_Panel, bpy.types.Panel):
    bl_label = "Founders"
    bl_idname = "KINDRED_PT_founders"

    def draw(self, context):
        s, lay = settings(context), self.layout
        lay.prop(s, "drop_dir")
        lay.prop(s, "founder_mode", expand=True)
        row = lay.row(align=True)
        row.operator("kindred.mark_founder", text="Female").sex = "female"
        row.operator("kindred.mark_founder", text="Male").sex = "male"
        row.operator("kindred.unmark_founder", text="", icon="X")
        if s.founder_mode == "OBJECTS":
            for o in marked_founders(context.scene):
                lay.label(text="%s: %s" % (o.name, o.get("kindred_sex", "?")), icon="OUTLINER_OB_MESH")
        else:
            obj = context.active_object
            keys = obj.data.shape_keys if obj is not None and obj.type == "MESH" else None
            if keys:
                for k in keys.key_blocks:
                    if k != keys.reference_key:
                        lay.label(text="%s: %s" % (k.name, obj.get("kindred_sex:" + k.name, "?")),
                                  icon="SHAPEKEY_DATA")
        lay.operator("kindred.export_founders", icon="EXPORT")


class KINDRED_PT_lineage(_Panel, bpy.types.Panel):
    bl_label = "Lineage"
    bl_idname = "KINDRED_PT_lineage"

    def draw(self, context):
        s, lay = settings(context), self.layout
        lay.prop(s, "lineage")
        lay.operator("kindred.create_lineage", icon="FILE_NEW")
        lay.prop(s, "out_dir")
        lay.operator("kindred.breed", icon="COMMUNITY")
        _status(lay)


class KINDRED_PT_live(_Panel, bpy.types.Panel):
    bl_label = "Live"
    bl_idname = "KINDRED_PT_live"

    def draw(self, context):
        s, lay = settings(context), self.layout
        lay.prop(s, "live_dir")
        row = lay.row()
        if STATE["live"] is None:
            row.operator("kindred.live_start", icon="PLAY")
        else:
            row.label(text="following", icon="REC")
            row.operator("kindred.live_stop", icon="PAUSE")


class KINDRED_PT_inspect(_Panel, bpy.types.Panel):
    bl_label = "Inspect"
    bl_idname = "KINDRED_PT_inspect"

    def draw(self, context):
        s, lay = settings(context), self.layout
        obj = context.active_object
        if obj is None or not obj.get("kindred_id"):
            lay.label(text="Select an individual of the tree")
            return
        lay.label(text="%s (%s, generation %s)" % (obj["kindred_id"], obj.get("kindred_sex"),
                                                   obj.get("kindred_generation")))
        try:
            ind = {"genotype": json.loads(obj.get("kindred_genotype", "{}")),
                   "phenotype": json.loads(obj.get("kindred_phenotype", "{}"))}
        except ValueError:
            ind = {}
        col = lay.column(align=True)
        for gene, pat, mat, expressed, hidden in core.manifest_view(ind):
            text = "%s: %s | %s" % (gene, pat, mat)
            if expressed:
                text += " -> %s" % expressed
            if hidden:
                text += "  (hides %s)" % ", ".join(hidden)
            col.label(text=text)
        lay.operator("kindred.inspect", icon="VIEWZOOM")
        if s.inspect_text:
            box = lay.box()
            for line in s.inspect_text.splitlines()[:60]:
                box.label(text=line)
        row = lay.row(align=True)
        row.prop(s, "gene")
        row.operator("kindred.highlight_zone", text="", icon="HIDE_OFF")


class KINDRED_PT_preview(_Panel, bpy.types.Panel):
    bl_label = "Preview children"
    bl_idname = "KINDRED_PT_preview"

    def draw(self, context):
        s, lay = settings(context), self.layout
        lay.label(text="Select two individuals (female and male)")
        lay.prop(s, "preview_count")
        lay.operator("kindred.preview_children", icon="OUTLINER_COLLECTION")
        row = lay.row(align=True)
        row.operator("kindred.preview_keep", icon="CHECKMARK")
        row.operator("kindred.preview_discard", icon="TRASH")


CLASSES = (
    KindredPreferences, KindredSettings,
    KINDRED_OT_mark_founder, KINDRED_OT_unmark_founder, KINDRED_OT_export_founders,
    KINDRED_OT_create_lineage, KINDRED_OT_breed, KINDRED_OT_cancel,
    KINDRED_OT_live_start, KINDRED_OT_live_stop,
    KINDRED_OT_inspect, KINDRED_OT_highlight_zone,
    KINDRED_OT_preview_children, KINDRED_OT_preview_keep, KINDRED_OT_preview_discard,
    KINDRED_PT_founders, KINDRED_PT_lineage, KINDRED_PT_live, KINDRED_PT_inspect, KINDRED_PT_preview,
)


def register():
    for c in CLASSES:
        bpy.utils.register_class(c)
    bpy.types.Scene.kindred = PointerProperty(type=KindredSettings)


def unregister():
    for fn in (_tick_task, _tick_live):
        if bpy.app.timers.is_registered(fn):
            bpy.app.timers.unregister(fn)
    if STATE["task"] is not None:
        STATE["task"].job.cancel()
    STATE.update(task=None, live=None)
    del bpy.types.Scene.kindred
    for c in reversed(CLASSES):
        bpy.utils.unregister_class(c)
