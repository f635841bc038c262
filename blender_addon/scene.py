"""Kindred add-on: what it does to the Blender scene, through the shared
kindred_tree.py (importing individuals, the tree geometry) so the add-on and
`kindred tree` make the same tree.

* remove_tree / tree import in steps (TreeBuilder, one GLB per timer tick);
* Live: re-import only the individuals whose GLB changed, swapping the mesh
  data of the existing objects so placement, modifiers and the artist's other
  objects stay;
* zone highlight (vertex group + colour attribute);
* preview children (a collection of their own, kept or discarded).
"""

import json
import os

import bpy

from . import core
from . import kindred_rig_bpy as kb
from . import kindred_tree as kt

PREVIEW = "Kindred Preview"
KEPT = "Kindred Kept Children"
ZONE_GROUP = "kindred zone"
ZONE_ATTR = "kindred_zone"


def people(scene=None):
    """{id: object} of the individuals of the tree in the scene."""
    scene = scene or bpy.context.scene
    return {o["kindred_id"]: o for o in scene.objects
            if o.get("kindred_id") and not o.name.startswith("label:") and not o.get("kindred_preview")
            and not o.get("kindred_kept")}


def remove_tree(scene=None):
    """Remove what a previous import made (individuals, connectors, labels,
    generation collections); the artist's other objects stay."""
    scene = scene or bpy.context.scene
    doomed = [o for o in scene.objects if o.get("kindred_id") is not None and not o.get("kindred_preview")
              and not o.get("kindred_kept")]
    for c in list(bpy.data.collections):
        if c.name.startswith("Generation ") or c.name in ("Connectors", "Labels"):
            doomed.extend(c.all_objects)
    for name in {o.name for o in doomed}:  # by name: a rig's mesh goes with its armature
        o = bpy.data.objects.get(name)
        if o is None:
            continue
        children = [o2 for o2 in bpy.data.objects if o2.parent == o]
        for ch in children:
            bpy.data.objects.remove(ch)
        bpy.data.objects.remove(o)
    for c in list(bpy.data.collections):
        if (c.name.startswith("Generation ") or c.name in ("Connectors", "Labels")) and not c.all_objects:
            bpy.data.collections.remove(c)
    bpy.context.view_layer.update()


def stamp(obj, glb):
    """Remember which GLB bytes an object shows (Live compares them)."""
    obj["kindred_mesh_sha1"] = core.file_sha1(glb)
    obj["kindred_glb"] = glb


def tree_builder(manifest):
    """A kt.TreeBuilder that leaves the artist's objects (clear=False)."""
    remove_tree()
    return kt.TreeBuilder(bpy, manifest, clear=False)


def after_import(tb):
    for iid, (obj, _created) in tb.people.items():
        stamp(obj, tb.glbs[iid])
    bpy.context.scene["kindred_manifest"] = tb.manifest_path


# --------------------------------------------------------------------------
# Live


def _swap_mesh(obj, path, iid, scratch):
    """Import `path` and give `obj` its mesh data (and materials); the object
    itself (transform, modifiers, parenting, collections) is untouched."""
    new, created = kt.import_person(bpy, path, iid + ".__kindred_new__", scratch)
    ok = new.type == "MESH" and obj.type == "MESH"
    if ok:
        old = obj.data
        obj.data = new.data
        obj.data.name = iid
        if old.users == 0:
            bpy.data.meshes.remove(old)
        kb.swap_rig(bpy, obj, new, iid)  # a rigged individual's skeleton and clips too
    for o in created:
        bpy.data.objects.remove(o)
    if new not in created and new.name in bpy.data.objects:
        bpy.data.objects.remove(new)
    return ok


def live_update(out_dir):
    """Bring the scene in line with the build in `out_dir`: re-import the
    individuals whose GLB changed, import new ones, remove gone ones, redraw
    the connectors from where the individuals stand now. Returns a dict of id lists
    (changed, added, removed, unchanged)."""
    manifest_path = os.path.join(out_dir, "manifest.json")
    m = kt.load_manifest(manifest_path)
    base = os.path.dirname(manifest_path)
    have = people()
    if not have:
        tb = tree_builder(manifest_path)
        tb.start()
        while tb.step():
            pass
        tb.finish()
        after_import(tb)
        ids = [i["id"] for i in m["individuals"]]
        return {"changed": [], "added": ids, "removed": [], "unchanged": []}
    report = {"changed": [], "added": [], "removed": [], "unchanged": []}
    scratch = bpy.data.collections.new("kindred live import")
    bpy.context.scene.collection.children.link(scratch)
    kc = kt.kc
    kc.fix_numpy_for_old_gltf()
    scene = bpy.context.scene
    spacing = scene.get("kindred_spacing", 1.0)
    row_spacing = scene.get("kindred_row_spacing", 1.0)
    try:
        wanted = set()
        for ind in m["individuals"]:
            iid = ind["id"]
            wanted.add(iid)
            glb = os.path.normpath(os.path.join(base, ind["mesh"]))
            kt.check_glb(glb, iid, manifest_path)
            sha = core.file_sha1(glb)
            obj = have.get(iid)
            if obj is None:
                gen = "Generation %d" % ind["generation"]
                coll = bpy.data.collections.get(gen)
                if coll is None:
                    coll = bpy.data.collections.new(gen)
                    scene.collection.children.link(coll)
                obj, _ = kt.import_person(bpy, glb, iid, coll)
                x, y = ind["layout"]
                kb.mover(obj).location = (x * spacing, 0.0, -y * row_spacing)
                report["added"].append(iid)
            elif obj.get("kindred_mesh_sha1") != sha:
                _swap_mesh(obj, glb, iid, scratch)
                report["changed"].append(iid)
            else:
                report["unchanged"].append(iid)
            kt.set_person_props(obj, ind)
            obj["kindred_mesh_sha1"] = sha
            obj["kindred_glb"] = glb
        for iid, obj in have.items():
            if iid not in wanted:
                kb.remove_person(bpy, obj)
                report["removed"].append(iid)
    finally:
        bpy.data.collections.remove(scratch)
    old_couples = scene.get("kindred_couples", "")
    couples = json.dumps(m.get("couples", []), sort_keys=True)
    if report["changed"] or report["added"] or report["removed"] or old_couples != couples:
        redraw_connectors(m)  # from where everyone stands now, around the new meshes
    scene["kindred_couples"] = couples
    scene["kindred_manifest"] = manifest_path
    bpy.context.view_layer.update()
    return report


def redraw_connectors(m):
    """Connectors and labels again, from where the individuals stand now (the
    artist may have moved them)."""
    scene = bpy.context.scene
    objs = people()
    for name in ("Connectors", "Labels"):
        c = bpy.data.collections.get(name)
        if c is not None:
            for o in list(c.objects):
                bpy.data.objects.remove(o)
        else:
            c = bpy.data.collections.new(name)
            scene.collection.children.link(c)
    bpy.context.view_layer.update()
    boxes, pos = {}, {}
    for iid, obj in objs.items():
        parts = [obj] + [o for o in bpy.data.objects if o.parent == obj]
        lo, hi = kt.world_bbox(parts)
        loc = obj.matrix_world.translation
        boxes[iid] = ([lo[k] - loc[k] for k in range(3)], [hi[k] - loc[k] for k in range(3)])
        pos[iid] = (loc[0], loc[2])
    inds = [i for i in m["individuals"] if i["id"] in objs]
    geo = kt.tree_geometry(inds, m.get("couples", []), boxes, scene.get("kindred_spacing", 1.0),
                           scene.get("kindred_row_spacing", 1.0), pos=pos,
                           connectors=m.get("connectors"))
    line = bpy.data.materials.get("kindred connector") or kt.flat_material(
        bpy, "kindred connector", (0.08, 0.08, 0.1, 1.0))
    text = bpy.data.materials.get("kindred label") or kt.flat_material(
        bpy, "kindred label", (0.05, 0.05, 0.05, 1.0))
    kt.make_connectors(bpy, geo, bpy.data.collections["Connectors"], line)
    kt.make_labels(bpy, geo, bpy.data.collections["Labels"], text)


def manifest_signature(out_dir):
    """What changes when a build lands (kindred swaps the folder whole)."""
    try:
        st = os.stat(os.path.join(out_dir, "manifest.json"))
    except OSError:
        return None
    return (st.st_ino, st.st_mtime_ns, st.st_size)


# --------------------------------------------------------------------------
# Zones


def highlight_zone(obj, lineage, gene):
    """A vertex group and a colour attribute holding `gene`'s zone weights on
    `obj` (landmark vertices are glTF vertex indices; the importer keeps
    glTF vertices in order). Returns the number of vertices in the zone."""
    if obj is None or obj.type != "MESH":
        raise core.AddonError("select an individual's mesh")
    landmarks, radius = core.gene_zone(lineage, gene)
    me = obj.data
    co = [0.0] * (3 * len(me.vertices))
    me.vertices.foreach_get("co", co)
    w = core.zone_weights(co, landmarks, radius)
    g = obj.vertex_groups.get(ZONE_GROUP) or obj.vertex_groups.new(name=ZONE_GROUP)
    g.remove(list(range(len(me.vertices))))
    inside = [i for i, x in enumerate(w) if x > 0]
    for i in inside:
        g.add([i], w[i], "REPLACE")
    obj.vertex_groups.active_index = g.index
    obj["kindred_zone_gene"] = gene
    attrs = getattr(me, "color_attributes", None)
    if attrs is not None:  # 3.2+: a red-to-grey colour attribute for solid view
        a = attrs.get(ZONE_ATTR) or attrs.new(ZONE_ATTR, "FLOAT_COLOR", "POINT")
        flat = []
        for x in w:
            flat.extend((0.6 + 0.4 * x, 0.6 * (1 - x), 0.6 * (1 - x), 1.0))
        a.data.foreach_set("color", flat)
        try:
            attrs.active_color = a
        except Exception:
            pass
    for area in getattr(bpy.context.screen, "areas", []) if bpy.context.screen else []:
        if area.type == "VIEW_3D":
            for space in area.spaces:
                if space.type == "VIEW_3D":
                    space.shading.color_type = "VERTEX"
    return len(inside)


# --------------------------------------------------------------------------
# Preview children


def import_preview(out_dir, ids, father, mother):
    """Import the preview children of a preview run into PREVIEW, in a row
    under the couple (or beside the tree)."""
    manifest_path = os.path.join(out_dir, "manifest.json")
    m = kt.load_manifest(manifest_path)
    base = os.path.dirname(manifest_path)
    by_id = {i["id"]: i for i in m["individuals"]}
    missing = [i for i in ids if i not in by_id]
    if missing:
        raise core.AddonError("the preview run has no %s" % ", ".join(missing))
    discard_preview()
    coll = bpy.data.collections.new(PREVIEW)
    bpy.context.scene.collection.children.link(coll)
    kt.kc.fix_numpy_for_old_gltf()
    objs = people()
    f, mo = objs.get(father), objs.get(mother)
    scene = bpy.context.scene
    spacing = scene.get("kindred_spacing", 1.0)
    if f is not None and mo is not None:
        f, mo = kb.mover(f), kb.mover(mo)  # a rigged individual is placed by its armature
        x0 = (f.location.x + mo.location.x) / 2
        z0 = min(f.location.z, mo.location.z) - scene.get("kindred_row_spacing", 2.0)
    else:
        x0, z0 = 0.0, -2.0
    made = []
    for k, iid in enumerate(ids):
        ind = by_id[iid]
        glb = os.path.normpath(os.path.join(base, ind["mesh"]))
        obj, _ = kt.import_person(bpy, glb, iid, coll)
        kt.set_person_props(obj, ind)
        obj["kindred_preview"] = True
        kb.mover(obj).location = (x0 + (k - (len(ids) - 1) / 2) * spacing, -0.5 * spacing, z0)
        made.append(obj)
    return made


def discard_preview():
    c = bpy.data.collections.get(PREVIEW)
    if c is None:
        return 0
    n = 0
    for o in list(c.all_objects):
        bpy.data.objects.remove(o)
        n += 1
    bpy.data.collections.remove(c)
    return n


def keep_preview():
    """Move the preview children into KEPT (they stay in the scene; they are
    not in the lineage TOML until added there)."""
    c = bpy.data.collections.get(PREVIEW)
    if c is None or not c.objects:
        raise core.AddonError("no preview children to keep")
    kept = bpy.data.collections.get(KEPT)
    if kept is None:
        kept = bpy.data.collections.new(KEPT)
        bpy.context.scene.collection.children.link(kept)
    objs = list(c.objects)
    for o in objs:
        c.objects.unlink(o)
        kept.objects.link(o)
        o.pop("kindred_preview", None)  # (a rigged child's armature has none)
        o["kindred_kept"] = True
    bpy.data.collections.remove(c)
    return [o.name for o in objs]
