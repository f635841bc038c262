"""Tests of the Kindred add-on (blender_addon/, zipped by scripts/build_addon.py).

The whole loop runs headless in both Blenders (addon_driver.py): install the
zip into a fresh user folder (an extension in bpy 5.0.1, a legacy add-on in
Debian's 3.4), export founders from a scene, create the lineage, breed, see
the tree, move an individual and add an object, follow `kindred watch` with
Live, edit a founder, and check that only the individuals descending from it
were re-imported and the artist's edits stayed; then inspect, highlight a
zone and preview children. A second run (addon_driver.py --rig) breeds the
rigged examples/case3.toml and drives the Pose panel on one child.
"""
import importlib.util
import json
import shutil
import subprocess
import sys

import numpy as np
import pytest

from conftest import HERE, REPO, VENV_PY, kc, read_glb, read_png

ADDON_FILES = HERE / "addon"
EXT_TOOL = "lib/python3.11/site-packages/bpy/5.0/scripts/addons_core/bl_pkg/cli/blender_ext.py"


def load_core():
    spec = importlib.util.spec_from_file_location("kindred_addon_core", REPO / "blender_addon" / "core.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


core = load_core()


@pytest.fixture(scope="session")
def addon_zip(tmp_path_factory):
    out = tmp_path_factory.mktemp("zip") / "kindred-addon.zip"
    p = subprocess.run([sys.executable, str(REPO / "scripts" / "build_addon.py"), "--out", str(out)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    return out


def test_zip_is_reproducible_and_holds_the_shared_scripts(addon_zip, tmp_path):
    import zipfile
    again = tmp_path / "again.zip"
    subprocess.run([sys.executable, str(REPO / "scripts" / "build_addon.py"), "--out", str(again)], check=True,
                   capture_output=True)
    assert again.read_bytes() == addon_zip.read_bytes(), "two builds of the same sources differ"
    names = zipfile.ZipFile(addon_zip).namelist()
    shared = ("kindred_common.py", "export_founders.py", "kindred_tree.py", "kindred_rig.py", "kindred_rig_bpy.py")
    for n in ("__init__.py", "blender_manifest.toml", "ops.py", "core.py", "scene.py", "rig.py") + shared:
        assert "kindred/" + n in names, names
    for n in shared:
        assert zipfile.ZipFile(addon_zip).read("kindred/" + n) == (REPO / "blender_scripts" / n).read_bytes()


def test_extension_zip_validates_with_blenders_tool(addon_zip, bpy50):
    tool = REPO / ".venv" / EXT_TOOL
    assert tool.is_file(), "%s missing from the bpy wheel" % tool
    p = subprocess.run([str(VENV_PY), str(tool), "validate", str(addon_zip)], capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 0 and "Success" in p.stdout, p.stdout + p.stderr


@pytest.fixture(scope="session")
def addon_run(blender, kindred_bin, addon_zip, tmp_path_factory):
    work = tmp_path_factory.mktemp("addon-" + blender.kind)
    shutil.copy(ADDON_FILES / "fallback.toml", work / "fallback.toml")
    shutil.copy(ADDON_FILES / "fallback_regions.toml", work / "fallback_regions.toml")
    out = work / "facts.json"
    p = blender.run(HERE / "addon_driver.py", addon_zip, kindred_bin, work, out, timeout=900,
                    env={"BLENDER_USER_RESOURCES": str(work / "user")})
    assert p.returncode == 0 and out.is_file(), "driver failed (exit %d)\n%s\n%s" % (
        p.returncode, p.stdout[-5000:], p.stderr[-3000:])
    return json.loads(out.read_text()), work


def test_addon_installs_with_its_tab(addon_run, blender):
    facts, _ = addon_run
    inst = facts["installed"]
    if blender.kind == "bpy-5.0":
        assert inst["module"] == "bl_ext.user_default.kindred"  # installed as an extension
    else:
        assert inst["module"] == "kindred"  # legacy add-on (bl_info)
    for op in ("mark_founder", "export_founders", "create_lineage", "breed", "live_start", "live_stop",
               "inspect", "highlight_zone", "preview_children", "preview_keep", "preview_discard"):
        assert op in inst["operators"], inst["operators"]
    assert inst["panels"] == ["KINDRED_PT_founders", "KINDRED_PT_inspect", "KINDRED_PT_lineage",
                              "KINDRED_PT_live", "KINDRED_PT_preview", "KINDRED_PT_rig"]


def test_missing_binary_is_a_clear_message(addon_run):
    facts, _ = addon_run
    msg = facts["missing_binary"]["message"]
    assert "no-such-kindred" in msg and "does not exist" in msg and "PATH" in msg, msg


def test_export_founders_from_the_scene(addon_run):
    facts, _ = addon_run
    e = facts["exported"]
    assert e["sexes"] == {"kindred_sex:ann": "female", "kindred_sex:bob": "male",
                          "kindred_sex:cat": "female", "kindred_sex:dan": "male"}
    assert [f["name"] for f in e["founders"]] == ["ann", "bob", "cat", "dan"]
    assert {f["name"]: f["sex"] for f in e["founders"]} == {"ann": "female", "bob": "male", "cat": "female",
                                                           "dan": "male"}
    assert {"ann.glb", "bob.glb", "cat.glb", "dan.glb", "founders.json"} <= set(e["files"])


def test_mark_unmark_objects_and_cancel(addon_run):
    facts, _ = addon_run
    om = facts["objects_mode"]
    assert om["marked"][:2] == ["male", True] and len(om["marked"][2]) == 1, om
    assert om["after_unmark"] == [], om
    c = facts["cancelled"]
    assert not c["task"] and c["status"] == "cancelled" and c["in_scene"] == 0, c


def test_create_lineage(addon_run, kindred_bin):
    """`kindred init` writes the lineage when the binary has it; until then the
    add-on's refusal must say so (the lineage is then the hand-written one)."""
    facts, _ = addon_run
    lin = facts["lineage"]
    has_init = subprocess.run([str(kindred_bin), "init", "--help"], capture_output=True).returncode == 0
    assert lin["created"] == has_init, lin
    if not has_init:
        assert "no `init` command" in lin["message"], lin


def test_breed_does_not_block_and_imports_the_tree(addon_run):
    facts, work = addon_run
    b = facts["bred"]
    assert b["error"] == "", b["status"]
    assert b["running_after_return"] and b["in_scene_at_return"] == 0, \
        "Breed must return before kindred finishes and the tree is imported"
    assert b["ids"] == b["manifest_ids"] and len(b["ids"]) >= 4
    assert b["connectors"] == len(b["couples"]) + sum(len(c["children"]) for c in b["couples"])
    assert b["labels"] == len(b["ids"])
    assert b["rendered"]
    px = read_png(work / "tree.png")
    assert px.shape[:2] == (400, 640) and px.std() > 5, "tree render is blank"


def test_live_reimports_only_what_changed_and_keeps_edits(addon_run):
    """Editing founder ann changes ann's GLB and every bred individual's (the
    sex averages move), not the other founders': exactly the individuals whose
    GLB bytes changed are re-imported."""
    facts, _ = addon_run
    first = facts["live_first"]["report"]
    assert first is not None and first["changed"] == [] and first["added"] == [], \
        "the watch output of the same lineage must match the bred tree byte for byte: %s" % first
    lu = facts["live_update"]
    expected = lu["files_changed"]
    assert "ann" in expected and not {"bob", "cat", "dan"} & set(expected), expected
    assert sorted(lu["report"]["changed"]) == expected, lu["report"]
    everyone = {i["id"] for i in lu["individuals"]}
    assert sorted(lu["report"]["unchanged"]) == sorted(everyone - set(expected))
    assert lu["mesh_changed"] == expected, "only the changed individuals' meshes may change"
    assert lu["location_now"] == pytest.approx(lu["moved_to"]), "the artist's placement was lost"
    assert lu["artist_prop"], "the artist's object was removed"
    assert lu["descent_end_x"] == pytest.approx([lu["moved_to"][0]]), "the connector must reach the moved child"
    assert lu["rendered"]


def test_inspect_and_zone(addon_run):
    facts, _ = addon_run
    ins = facts["inspect"]
    assert ins["ok"] and "paternal allele" in ins["text"] and "carries hidden" in ins["text"]
    parsed = core.parse_inspect(ins["text"])
    assert parsed["genes"] and all(len(g) == 4 for g in parsed["genes"])
    genes = {g[0] for g in parsed["genes"]}
    z = ins["zone"]
    # The driver highlights the first gene with a landmark zone (kindred
    # init writes one per local gene).
    assert z.get("gene") in genes and "sex" in genes, (z, genes)
    # Shape alleles are named by their founder of origin in the manifest view.
    view = {r[0]: r for r in ins["view"]}
    assert view[z["gene"]][1] in ("ann", "bob", "cat", "dan")
    # (Debian's Blender 3.4 runs the system Python 3.11, which has tomllib.)
    assert z["result"] == ["FINISHED"], z
    assert z["n"] > 3 and z["max"] == pytest.approx(1.0), "the landmark vertex itself must weigh 1: %s" % z


def test_preview_children(addon_run):
    facts, _ = addon_run
    p = facts["preview"]
    assert p["error"] == "", p["status"]
    assert len(p["ids"]) == 3 and all(i.startswith("preview_") for i in p["ids"])
    assert p["parents"] == [p["couple"]], "preview children must be the chosen couple's"
    # Mendel: each child's paternal allele is one of the father's, its
    # maternal one of the mother's; fresh meioses do not all agree.
    father, mother = p["couple"]
    pg = p["parent_genotypes"]
    assert any(a != b for gene, (a, b) in pg[father].items() if gene != "sex") and \
        any(a != b for gene, (a, b) in pg[mother].items() if gene != "sex"), "the driver must pick heterozygous parents"
    for g in p["genotypes"]:
        for gene, (pat, mat) in g.items():
            if gene == "sex":
                continue
            assert pat in pg[father][gene] and mat in pg[mother][gene], (gene, pat, mat)
    assert len({json.dumps(g, sort_keys=True) for g in p["genotypes"]}) > 1, "three identical children"
    assert p["kept"] and p["kept_ids"] == p["ids"]
    assert len(p["second"]) == 3 and not set(p["second"]) & set(p["ids"]), "fresh ids for a new preview"
    assert not p["after_discard"]
    assert p["lineage_unchanged"], "the preview wrote into the artist's lineage"


# --------------------------------------------------------------------------
# The Pose panel on a rigged tree (examples/case3.toml bred by the add-on)


@pytest.fixture(scope="session")
def addon_rig_run(blender, kindred_bin, addon_zip, tmp_path_factory):
    work = tmp_path_factory.mktemp("addon-rig-" + blender.kind)
    out = work / "facts.json"
    p = blender.run(HERE / "addon_driver.py", addon_zip, kindred_bin, work, out, "--rig",
                    REPO / "examples" / "case3.toml", timeout=900,
                    env={"BLENDER_USER_RESOURCES": str(work / "user")})
    assert p.returncode == 0 and out.is_file(), "driver failed (exit %d)\n%s\n%s" % (
        p.returncode, p.stdout[-5000:], p.stderr[-3000:])
    facts = json.loads(out.read_text())
    return facts["rig_bred"], facts["rig"], work


def test_breed_imports_a_rigged_tree(addon_rig_run):
    bred, _, _ = addon_rig_run
    assert bred["error"] == "" and bred["ids"] == bred["manifest_ids"] and len(bred["ids"]) == 15, bred["status"]
    assert bred["parents"] == {iid: iid + "_rig" for iid in bred["ids"]}
    assert "KINDRED_PT_rig" in bred["panels"]
    for op in ("clip_play", "clip_stop", "clip_pose", "rest_pose", "neutral_face"):
        assert op in bred["operators"], bred["operators"]


def test_pose_panel_draws_the_clips_and_shape_keys(addon_rig_run):
    _, r, _ = addon_rig_run
    assert r["poll"] and r["clips"] == ["smile", "walk", "wave"]
    ops = [c[1] for c in r["draw"] if c[0] == "operator"]
    assert ops == ["kindred.clip_play", "kindred.clip_stop", "kindred.clip_pose", "kindred.rest_pose",
                   "kindred.neutral_face"], ops
    assert ["prop", "KindredRigSettings", "clip"] in r["draw"]
    # Blender's shape-key list (a value slider per key) where the UI has it, else one slider per key
    lists = [c for c in r["draw"] if c[0] == "template_list"]
    sliders = [c for c in r["draw"] if c[0] == "prop" and c[1] == "ShapeKey"]
    assert lists == [["template_list", "MESH_UL_shape_keys", "kindred_keys", "Key", "key_blocks", "Object",
                      "active_shape_key_index"]] or len(sliders) == 52, r["draw"]
    assert any("Shape keys (52)" in str(c) for c in r["draw"])
    assert any("Assigned: wave (frames 0-48)" in str(c) for c in r["draw_playing"])


def test_play_stop_pose_and_rest(addon_rig_run):
    """Play assigns <id>_wave and sets the frame range; the arm is raised at
    frame 24; Stop takes it off (the pose stays); Rest brings the bones
    back; Pose keeps frame 12's pose whatever the frame after."""
    _, r, _ = addon_rig_run
    child = r["child"]
    assert r["played"] == ["FINISHED"] and r["assigned"] == child + "_wave" and r["frames"] == [0, 48]
    rest, up = np.array(r["rest"]["hand_r"]), np.array(r["playing_24"]["hand_r"])
    assert up[2] - rest[2] > 0.3, "the right hand is not raised at frame 24 (%s -> %s)" % (rest, up)
    assert np.abs(np.array(r["playing_24"]["hand_l"]) - r["rest"]["hand_l"]).max() < 1e-5
    assert r["stopped"] == ["FINISHED"] and not r["after_stop"]
    assert r["stopped_1"]["hand_r"] == pytest.approx(r["playing_24"]["hand_r"], abs=1e-6)
    for b in r["rest"]:
        assert r["at_rest"][b] == pytest.approx(r["rest"][b], abs=1e-5), b  # float32 at ~5 m
    assert r["posed"] == ["FINISHED"] and not r["pose_assigned"]
    posed = np.array(r["posed_12"]["hand_r"])
    assert np.abs(posed - rest).max() > 0.1 and np.abs(posed - up).max() > 0.01, "frame 12's pose not kept"
    assert "no clip 'nope'" in r["missing"], r["missing"]


def test_face_clip_and_neutral_face(addon_rig_run):
    _, r, _ = addon_rig_run
    assert r["face"] == ["FINISHED"] and r["face_assigned"] == r["child"] + "_smile"
    assert r["smile_18"] > 0.5, "smile's mouthSmileLeft at its middle frame"
    assert r["neutral"] == {}, "Neutral face left keys set: %s" % r["neutral"]


def test_live_swaps_the_skeleton_and_clips(addon_rig_run):
    """A Live re-import of a rigged individual brings its new skeleton:
    the child's objects given another child's GLB have that GLB's bind
    joints as bone heads, the clips named by the child, nothing left over."""
    _, r, work = addon_rig_run
    child, other, sw = r["child"], r["other"], r["swap"]
    assert sw["ok"] and sw["parent"] == child + "_rig" and sw["arm_data"] == child + "_rig"
    assert sw["objects"] == [child, child + "_rig"]
    assert sw["clips"] == ["smile", "walk", "wave"]
    assert sw["actions"] == [child + "_smile", child + "_walk", child + "_wave"]
    doc, binchunk = read_glb(work / "out" / "individuals" / (other + ".glb"))
    import kindred_rig as kr
    for name, p in kr.bind_joints(doc, binchunk).items():
        assert sw["heads"][name] == pytest.approx(list(kc.to_blender(np.array([p]))[0]), abs=1e-4), name
    assert r["swap_pose"] == ["FINISHED"]
    assert r["after_remove"] == ["Sun", "Tree Camera"], "remove_tree left %s" % r["after_remove"]


# --------------------------------------------------------------------------
# bpy-free parts


def test_add_children_to_an_existing_couple_and_a_new_one():
    text = ('[lineage]\nname = "x"\n\n[[couple]]\nfather = "a"\nmother = "b"\n'
            'children = [{ id = "c" }]\n\n[[couple]]\nfather = "c"\nmother = "d"\nchildren = [\n  { id = "e" },\n]\n')
    out = core.add_children(text, "c", "d", ["p1", "p2"])
    assert out.count("[[couple]]") == 2
    assert 'children = [{ id = "p1" }, { id = "p2" }, \n  { id = "e" },\n]' in out
    out = core.add_children(text, "a", "d", ["p1"])
    assert out.count("[[couple]]") == 3 and out.endswith('father = "a"\nmother = "d"\nchildren = [{ id = "p1" }]\n')


def test_preview_lineage_breeds_the_same_family(kindred_bin, tmp_path):
    """The preview lineage of case1 is valid, and adding children changes
    nobody else (the invariant Preview relies on)."""
    tmp, toml, ids = core.preview_lineage(str(REPO / "examples" / "case1.toml"), "kofi", "yui", 2, nonce="t")
    try:
        out = tmp_path / "out"
        p = subprocess.run([str(kindred_bin), "run", toml, "--out", str(out), "--allow-outside", "-q"],
                           capture_output=True, text=True, timeout=600)
        assert p.returncode == 0, p.stderr
        m = json.loads((out / "manifest.json").read_text())
        ref = tmp_path / "ref"
        subprocess.run([str(kindred_bin), "run", str(REPO / "examples" / "case1.toml"), "--out", str(ref), "-q"],
                       check=True, capture_output=True, timeout=600)
        r = {i["id"]: i for i in json.loads((ref / "manifest.json").read_text())["individuals"]}
        got = {i["id"]: i for i in m["individuals"]}
        assert set(got) == set(r) | set(ids)
        for iid, ind in r.items():
            assert got[iid]["genotype"] == ind["genotype"], iid
            assert (out / got[iid]["mesh"]).read_bytes() == (ref / ind["mesh"]).read_bytes(), iid
        for iid in ids:
            assert (got[iid]["father"], got[iid]["mother"]) == ("kofi", "yui")
    finally:
        shutil.rmtree(tmp)


def test_find_kindred_messages(tmp_path, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path))
    with pytest.raises(core.AddonError, match="not found.*Preferences.*PATH"):
        core.find_kindred("")
    with pytest.raises(core.AddonError, match="does not exist"):
        core.find_kindred(str(tmp_path / "nope"))
