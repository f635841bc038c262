"""Drive the Kindred add-on headless, as an artist would, and write what
happened to a JSON file for test_addon.py to check.

Run in Blender or with the bpy module (BLENDER_USER_RESOURCES set to a fresh
folder, so the install lands there):
    addon_driver.py [--] ZIP KINDRED WORK OUT.json
    addon_driver.py [--] ZIP KINDRED WORK OUT.json --rig LINEAGE.toml

With --rig (a rigged lineage, examples/case3.toml): install, Breed it, and
drive the Pose panel on one child instead (rig_main below).

From a clean Blender: install the zip (an extension in 4.2+, a legacy add-on
before), enable it, build a founder scene (one UV sphere, four shape keys),
mark the founders' sexes, export them to WORK/drop, create the lineage
(`kindred init`; with a kindred that has no init yet, the refusal is
recorded and the lineage is copied from WORK/fallback.toml), Breed (the
operator must return before the tree is in), see the tree (a PNG), move an
individual and add an object, follow `kindred watch`'s output with Live, edit
a founder and export again, wait for the re-import, inspect an individual,
highlight a zone, preview children of a couple, keep them, preview again and
discard.
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import bpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "blender_scripts"))
import kindred_common as kc  # noqa: E402

FOUNDERS = [("ann", "female"), ("bob", "male"), ("cat", "female"), ("dan", "male")]
facts = {"version": bpy.app.version_string, "steps": []}


def step(name, **kw):
    facts["steps"].append(name)
    facts[name] = kw
    print("[driver]", name, json.dumps(kw)[:300], flush=True)


def install(zip_path):
    if bpy.app.version >= (4, 2, 0):
        r = bpy.ops.extensions.package_install_files(filepath=zip_path, repo="user_default",
                                                    enable_on_install=True)
    else:
        bpy.ops.preferences.addon_install(filepath=zip_path)
        r = bpy.ops.preferences.addon_enable(module="kindred")
    keys = [k for k in bpy.context.preferences.addons.keys() if k.split(".")[-1] == "kindred"]
    assert keys, "the add-on is not enabled after install (%s)" % r
    return keys[0], sys.modules[keys[0]]


def founder_scene():
    for o in list(bpy.data.objects):  # (read_factory_settings would disable the add-on)
        bpy.data.objects.remove(o)
    bpy.ops.mesh.primitive_uv_sphere_add(segments=24, ring_count=12, radius=0.5, location=(-3.0, 0.0, 0.0))
    ob = bpy.context.active_object
    ob.name = "Founders"
    ob.data.polygons.foreach_set("use_smooth", [True] * len(ob.data.polygons))
    ob.data.update()
    ob.shape_key_add(name="Basis")
    import math
    for n, (name, _sex) in enumerate(FOUNDERS):
        k = ob.shape_key_add(name=name, from_mix=False)
        co = [0.0] * (3 * len(k.data))
        k.data.foreach_get("co", co)
        for i in range(0, len(co), 3):
            x, y, z = co[i:i + 3]
            f = 1.0 + 0.25 * math.sin(n + 3.0 * z) * (1 if n % 2 else -1)
            co[i], co[i + 1], co[i + 2] = x * f, y * (1.0 + 0.1 * n), z * 1.6 + 0.8
        k.data.foreach_set("co", co)
    return ob


def mark(ops_mod, ob):
    s = bpy.context.scene.kindred
    s.founder_mode = "SHAPE_KEYS"
    bpy.context.view_layer.objects.active = ob
    ob.select_set(True)
    for name, sex in FOUNDERS:
        ob.active_shape_key_index = ob.data.shape_keys.key_blocks.find(name)
        assert bpy.ops.kindred.mark_founder(sex=sex) == {"FINISHED"}
    return {k: ob[k] for k in ob.keys() if k.startswith("kindred_sex:")}


def render(path):
    scene = bpy.context.scene
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.render.resolution_x, scene.render.resolution_y = 640, 400
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)
    return os.path.isfile(path)


def glb_hashes(out_dir):
    m = json.load(open(os.path.join(out_dir, "manifest.json")))
    import hashlib
    return {i["id"]: hashlib.sha1(open(os.path.join(out_dir, i["mesh"]), "rb").read()).hexdigest()
            for i in m["individuals"]}


def mesh_co(obj):
    co = [0.0] * (3 * len(obj.data.vertices))
    obj.data.vertices.foreach_get("co", co)
    return co


def main():
    zip_path, kindred, work, out_json = [os.path.abspath(a) for a in kc.script_args(script=__file__)[:4]]
    work = os.path.abspath(work)
    drop = os.path.join(work, "drop")
    key, mod = install(zip_path)
    ops_mod = mod.ops
    step("installed", module=key, operators=sorted(n for n in dir(bpy.ops.kindred) if not n.startswith("_")),
         panels=sorted(n for n in dir(bpy.types) if n.startswith("KINDRED_PT_")))
    prefs = bpy.context.preferences.addons[key].preferences

    # A missing binary is a clear message, not a traceback.
    prefs.kindred_binary = os.path.join(work, "no-such-kindred")
    founder_scene()
    bpy.context.scene.kindred.lineage = os.path.join(work, "nothing.toml")
    open(bpy.context.scene.kindred.lineage, "w").close()
    try:
        bpy.ops.kindred.breed()
        missing = ""
    except RuntimeError as e:
        missing = str(e)
    step("missing_binary", message=missing or ops_mod.STATE["status"])
    prefs.kindred_binary = kindred

    # Founders: a scene, marked, exported.
    ob = founder_scene()
    s = bpy.context.scene.kindred
    sexes = mark(ops_mod, ob)
    s.drop_dir = drop
    assert bpy.ops.kindred.export_founders() == {"FINISHED"}
    step("exported", sexes=sexes, files=sorted(os.listdir(drop)),
         founders=json.load(open(os.path.join(drop, "founders.json")))["founders"])

    # Objects mode: mark and unmark a selected object.
    s.founder_mode = "OBJECTS"
    for o in bpy.context.view_layer.objects:
        o.select_set(False)
    bpy.ops.mesh.primitive_cube_add(size=0.3, location=(-6.0, 0.0, 0.0))
    cube = bpy.context.active_object
    cube.select_set(True)
    assert bpy.ops.kindred.mark_founder(sex="male") == {"FINISHED"}
    marked = (cube.get("kindred_sex"), bool(cube.get("kindred_founder")),
              [o.name for o in ops_mod.marked_founders(bpy.context.scene)])
    assert bpy.ops.kindred.unmark_founder() == {"FINISHED"}
    step("objects_mode", marked=list(marked), after_unmark=sorted(k for k in cube.keys() if k.startswith("kindred")))
    bpy.data.objects.remove(cube)
    s.founder_mode = "SHAPE_KEYS"
    bpy.context.view_layer.objects.active = ob

    # Lineage: created by `kindred init`, or refused clearly by an older kindred.
    s.lineage = ""
    try:
        created = bpy.ops.kindred.create_lineage() == {"FINISHED"}
        create_msg = ops_mod.STATE["status"]
    except RuntimeError as e:
        created, create_msg = False, str(e)
    lineage = os.path.join(drop, "lineage.toml")
    if not created:
        shutil.copy(os.path.join(work, "fallback.toml"), lineage)
        shutil.copy(os.path.join(work, "fallback_regions.toml"), os.path.join(drop, "regions.toml"))
        s.lineage = lineage
    step("lineage", created=created, message=create_msg, path=s.lineage)

    # Cancel: a Breed stopped at once leaves no task and no tree.
    assert bpy.ops.kindred.breed() == {"FINISHED"}
    assert bpy.ops.kindred.cancel() == {"FINISHED"}
    step("cancelled", task=ops_mod.STATE["task"] is not None, status=ops_mod.STATE["status"],
         in_scene=len(mod.scene.people()))

    # Breed: returns at once; the tree comes in over timer ticks.
    t0 = time.time()
    assert bpy.ops.kindred.breed() == {"FINISHED"}
    returned = time.time() - t0
    running = ops_mod.STATE["task"] is not None
    in_scene_at_return = len(mod.scene.people())
    status, error = ops_mod.pump()
    tree = mod.scene.people()
    out_dir = os.path.join(drop, "out", "lineage")
    manifest = json.load(open(os.path.join(out_dir, "manifest.json")))
    png = os.path.join(work, "tree.png")
    step("bred", returned_s=returned, running_after_return=running, in_scene_at_return=in_scene_at_return,
         status=status, error=error, ids=sorted(tree), manifest_ids=sorted(i["id"] for i in manifest["individuals"]),
         connectors=len(bpy.data.collections["Connectors"].objects) if "Connectors" in bpy.data.collections else 0,
         labels=len(bpy.data.collections["Labels"].objects) if "Labels" in bpy.data.collections else 0,
         rendered=render(png), png=png, couples=manifest["couples"],
         dims={iid: list(o.dimensions) for iid, o in tree.items()},
         locs={iid: list(o.location) for iid, o in tree.items()})
    bpy.ops.wm.save_as_mainfile(filepath=os.path.join(work, "tree.blend"))

    # The artist's edits: move an individual, add an object.
    child = sorted(i["id"] for i in manifest["individuals"] if not i["founder"])[0]
    tree[child].location = (tree[child].location.x + 0.37, 0.5, tree[child].location.z - 0.21)
    moved_to = list(tree[child].location)
    bpy.ops.mesh.primitive_cube_add(size=0.2, location=(9.0, 0.0, 0.0))
    bpy.context.active_object.name = "artist_prop"
    before = {iid: mesh_co(o) for iid, o in tree.items()}
    data_before = {iid: o.data.name for iid, o in tree.items()}

    # Live: follow kindred watch's output folder.
    watch_out = os.path.join(work, "watch_out")
    watch = subprocess.Popen([kindred, "watch", drop, "--out", watch_out], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, text=True)
    try:
        live_dir = os.path.join(watch_out, "lineage")
        end = time.time() + 120
        while not os.path.isfile(os.path.join(live_dir, "manifest.json")):
            assert time.time() < end, "kindred watch made no first build"
            assert watch.poll() is None, "kindred watch exited: %s" % watch.stdout.read()
            time.sleep(0.2)
        s.live_dir = live_dir
        assert bpy.ops.kindred.live_start() == {"FINISHED"}
        first = ops_mod.pump_live()
        step("live_first", report=first)

        # Edit a founder: ann's shape, exported again with the add-on.
        ob = bpy.data.objects["Founders"]
        kb = ob.data.shape_keys.key_blocks["ann"]
        co = [0.0] * (3 * len(kb.data))
        kb.data.foreach_get("co", co)
        kb.data.foreach_set("co", [c * 1.15 if i % 3 == 0 else c for i, c in enumerate(co)])
        bpy.context.view_layer.objects.active = ob
        sig0 = mod.scene.manifest_signature(live_dir)
        sha_before = glb_hashes(live_dir)
        assert bpy.ops.kindred.export_founders() == {"FINISHED"}
        report = None
        end = time.time() + 120
        while time.time() < end:
            r = ops_mod.pump_live()
            if r is not None and r["changed"]:
                report = r
                break
            time.sleep(0.25)
        assert report is not None, "no rebuild landed (signature %s)" % (sig0,)
    finally:
        watch.send_signal(signal.SIGINT)
        try:
            watch.wait(timeout=30)
        except subprocess.TimeoutExpired:
            watch.kill()
    tree = mod.scene.people()
    after = {iid: mesh_co(o) for iid, o in tree.items()}
    m2 = json.load(open(os.path.join(live_dir, "manifest.json")))
    sha_after = glb_hashes(live_dir)
    step("live_update", report=report,
         files_changed=sorted(i for i in sha_after if sha_after[i] != sha_before.get(i)), moved_id=child, moved_to=moved_to, location_now=list(tree[child].location),
         artist_prop="artist_prop" in bpy.data.objects,
         descent_end_x=[o.data.splines[0].points[len(o.data.splines[0].points) - 1].co[0]
                        for o in bpy.data.objects if o.name.startswith("descent:") and o.name.endswith("->" + child)],
         mesh_changed=sorted(i for i in after if after[i] != before.get(i)),
         data_renamed=sorted(i for i in tree if tree[i].data.name != data_before.get(i)),
         individuals=[{k: i[k] for k in ("id", "father", "mother", "founder")} for i in m2["individuals"]],
         rendered=render(os.path.join(work, "tree_live.png")))
    bpy.ops.kindred.live_stop()

    # Inspect: origins from kindred inspect, a gene's zone on the mesh.
    for o in bpy.context.view_layer.objects:
        o.select_set(False)
    obj = tree[child]
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    ok = bpy.ops.kindred.inspect() == {"FINISHED"}
    genotype = json.loads(obj["kindred_genotype"])
    view = mod.core.manifest_view({"genotype": genotype, "phenotype": json.loads(obj["kindred_phenotype"])})
    zone = {}
    gene = None  # the first gene with a landmark zone (kindred init places one per gene)
    for g in genotype:
        try:
            mod.core.gene_zone(s.lineage, g)
            gene = g
            break
        except mod.core.AddonError:
            continue
    try:
        res = bpy.ops.kindred.highlight_zone(gene=gene)
        g = obj.vertex_groups.get("kindred zone")
        weights = {}
        if g is not None:
            for v in obj.data.vertices:
                for ge in v.groups:
                    if ge.group == g.index:
                        weights[v.index] = ge.weight
        zone = {"gene": gene, "result": sorted(res), "n": len(weights), "max": max(weights.values()) if weights else 0,
                "message": ops_mod.STATE["status"]}
    except RuntimeError as e:
        zone = {"result": ["CANCELLED"], "message": str(e)}
    step("inspect", ok=ok, text=s.inspect_text, view=[list(r[:4]) + [r[4]] for r in view], zone=zone)

    # Preview children of a couple: keep them, then preview again and discard.
    # Two heterozygous parents: a son and a daughter of different founder
    # couples (children of two homozygous founders would all share one
    # genotype but for sex, so a preview of three could look identical).
    g1 = [i for i in manifest["individuals"] if not i["founder"]]
    son = next(i for i in g1 if i["sex"] == "male")
    daughter = next(i for i in g1 if i["sex"] == "female"
                    and (i["father"], i["mother"]) != (son["father"], son["mother"]))
    c0 = {"father": son["id"], "mother": daughter["id"]}
    def select_couple():
        for o in bpy.context.view_layer.objects:
            o.select_set(o.get("kindred_id") in (c0["father"], c0["mother"]) and not o.name.startswith("label:")
                         and not o.get("kindred_kept"))

    select_couple()
    s.preview_count = 3
    assert bpy.ops.kindred.preview_children() == {"FINISHED"}
    status, error = ops_mod.pump()
    prev = bpy.data.collections.get("Kindred Preview")
    previews = sorted(o.name for o in prev.objects) if prev else []
    parents = sorted({(o["kindred_father"], o["kindred_mother"]) for o in prev.objects}) if prev else []
    prev_geno = [json.loads(o["kindred_genotype"]) for o in prev.objects] if prev else []
    parent_geno = {iid: json.loads(o["kindred_genotype"]) for iid, o in mod.scene.people().items()
                   if iid in (c0["father"], c0["mother"])}
    kept = bpy.ops.kindred.preview_keep() == {"FINISHED"}
    kept_coll = bpy.data.collections.get("Kindred Kept Children")
    select_couple()  # importing selects what it made
    assert bpy.ops.kindred.preview_children() == {"FINISHED"}
    ops_mod.pump()
    second = sorted(o.name for o in bpy.data.collections["Kindred Preview"].objects)
    bpy.ops.kindred.preview_discard()
    step("preview", status=status, error=error, ids=previews, parents=[list(p) for p in parents],
         genotypes=prev_geno, parent_genotypes=parent_geno, kept=kept,
         kept_ids=sorted(o.name for o in kept_coll.objects) if kept_coll else [],
         second=second, after_discard="Kindred Preview" in bpy.data.collections,
         tree_ids_after=sorted(mod.scene.people()), couple=[c0["father"], c0["mother"]],
         lineage_unchanged=open(s.lineage).read().count("preview_") == 0)

    with open(out_json, "w") as f:
        json.dump(facts, f, indent=1)


class StubLayout:
    """A panel layout that records what a draw() asks for and checks that
    each operator, property and list it names exists."""

    def __init__(self, log):
        self.log = log

    def __getattr__(self, name):
        def call(*a, **k):
            if name == "operator":
                group, op = a[0].split(".")
                assert hasattr(getattr(bpy.ops, group), op), "no operator %s" % a[0]
            elif name == "prop":
                assert a[1] in a[0].bl_rna.properties, "no property %r on %r" % (a[1], a[0])
            elif name == "template_list":
                assert hasattr(bpy.types, a[0]), a[0]
                assert a[3] in a[2].bl_rna.properties and a[5] in a[4].bl_rna.properties, a
            self.log.append([name] + [x if isinstance(x, (str, int, float)) else type(x).__name__ for x in a]
                            + ["%s=%s" % kv for kv in sorted(k.items()) if isinstance(kv[1], str)])
            return self
        return call


def bones(arm):
    """World positions of the posed bone heads of an armature."""
    bpy.context.view_layer.update()
    return {pb.name: list(arm.matrix_world @ pb.head) for pb in arm.pose.bones}


def rig_main(zip_path, kindred, work, out_json, lineage):
    """The Pose panel on a rigged tree bred by the add-on."""
    key, mod = install(zip_path)
    prefs = bpy.context.preferences.addons[key].preferences
    prefs.kindred_binary = kindred
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)
    s = bpy.context.scene.kindred
    s.lineage = lineage
    s.out_dir = os.path.join(work, "out")
    assert bpy.ops.kindred.breed() == {"FINISHED"}
    status, error = mod.ops.pump()
    tree = mod.scene.people()
    manifest = json.load(open(os.path.join(s.out_dir, "manifest.json")))
    step("rig_bred", status=status, error=error, ids=sorted(tree),
         manifest_ids=sorted(i["id"] for i in manifest["individuals"]),
         parents={iid: o.parent.name if o.parent else None for iid, o in tree.items()},
         panels=sorted(n for n in dir(bpy.types) if n.startswith("KINDRED_PT_")),
         operators=sorted(n for n in dir(bpy.ops.kindred) if not n.startswith("_")))
    child = sorted(i["id"] for i in manifest["individuals"] if i["generation"] == 2)[0]
    obj = tree[child]
    arm = obj.parent
    arm_name = arm.name
    for o in bpy.context.view_layer.objects:
        o.select_set(False)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    scene = bpy.context.scene
    rig = mod.rig
    poll = rig.KINDRED_PT_rig.poll(bpy.context)
    clips = [i[0] for i in rig._clip_items(None, bpy.context)]
    log = []
    from types import SimpleNamespace
    rig.KINDRED_PT_rig.draw(SimpleNamespace(layout=StubLayout(log)), bpy.context)
    rest = bones(arm)

    scene.kindred_rig.clip = "wave"
    played = sorted(bpy.ops.kindred.clip_play())
    assigned = arm.animation_data.action.name if arm.animation_data.action else None
    frames = [scene.frame_start, scene.frame_end]
    scene.frame_set(24)
    playing_24 = bones(arm)
    log_playing = []
    rig.KINDRED_PT_rig.draw(SimpleNamespace(layout=StubLayout(log_playing)), bpy.context)
    stopped = sorted(bpy.ops.kindred.clip_stop())
    after_stop = arm.animation_data.action
    scene.frame_set(1)
    stopped_1 = bones(arm)  # the pose of frame 24 stays: nothing is assigned

    bpy.ops.kindred.rest_pose()
    at_rest = bones(arm)
    scene.frame_set(12)
    posed = sorted(bpy.ops.kindred.clip_pose(clip="wave"))
    pose_assigned = arm.animation_data.action
    scene.frame_set(40)
    posed_12 = bones(arm)  # kept at frame 12's pose whatever the frame
    try:
        bpy.ops.kindred.clip_pose(clip="nope")
        missing = "no error"
    except RuntimeError as e:
        missing = str(e)

    keys = obj.data.shape_keys
    keys.key_blocks["jawOpen"].value = 0.8
    face = bpy.ops.kindred.clip_play(clip="smile")
    face_assigned = keys.animation_data.action.name if keys.animation_data.action else None
    scene.frame_set(18)
    smile_18 = keys.key_blocks["mouthSmileLeft"].value
    bpy.ops.kindred.clip_stop()
    bpy.ops.kindred.neutral_face()
    neutral = {k.name: k.value for k in keys.key_blocks if k != keys.reference_key and k.value != 0}

    # Live: the individual's GLB replaced by another's (its skeleton, clips and mesh come in).
    other = sorted(i["id"] for i in manifest["individuals"] if i["generation"] == 2)[-1]
    scratch = bpy.data.collections.new("scratch")
    scene.collection.children.link(scratch)
    glb = os.path.join(s.out_dir, "individuals", other + ".glb")
    swapped = mod.scene._swap_mesh(obj, glb, child, scratch)
    bpy.data.collections.remove(scratch)
    obj = bpy.data.objects[child]
    bpy.context.view_layer.objects.active = obj  # (the re-import selected what it made)
    swap = {"ok": swapped, "parent": obj.parent.name, "arm_data": obj.parent.data.name,
            "heads": {b.name: list(b.head_local) for b in obj.parent.data.bones},
            "clips": sorted(rig.kb.clips(obj)),
            "actions": sorted(a.name for e in rig.kb.clips(obj).values() for _, a in e),
            "objects": sorted(o.name for o in bpy.data.objects if o.name.startswith(child))}
    swap_pose = sorted(bpy.ops.kindred.clip_pose(clip="wave"))

    mod.scene.remove_tree()
    step("rig", child=child, other=other, poll=poll, clips=clips, draw=log, draw_playing=log_playing,
         armature=arm_name, played=played, assigned=assigned, frames=frames, rest=rest,
         playing_24=playing_24, stopped=stopped, after_stop=after_stop is not None, stopped_1=stopped_1,
         at_rest=at_rest, posed=posed, pose_assigned=pose_assigned is not None, posed_12=posed_12,
         missing=missing, face=sorted(face), face_assigned=face_assigned, smile_18=smile_18, neutral=neutral,
         swap=swap, swap_pose=swap_pose,
         after_remove=sorted(o.name for o in bpy.data.objects))
    with open(out_json, "w") as f:
        json.dump(facts, f, indent=1)


try:
    args = kc.script_args(script=__file__)
    if "--rig" in args:
        rig_main(*[os.path.abspath(a) for a in args[:4]], os.path.abspath(args[args.index("--rig") + 1]))
    else:
        main()
except Exception:
    import traceback
    traceback.print_exc()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(1)
