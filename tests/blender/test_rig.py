"""Rigged individuals in blender_scripts/kindred_tree.py, in both Blenders.

Input: a real `kindred run examples/case3.toml` output (15 individuals, the
MakeHuman game-engine rig, 52 ARKit face units, the clips wave, walk and
smile). The tree must import each individual as an armature `<id>_rig` with
its skinned mesh `<id>`, its bones where the GLB's bind pose puts its joints;
`--pose` and `--expression` are checked by pixels on one child's renders;
their errors before anything is imported. The bpy-free kindred_rig.py is
tested in plain Python at the end.
"""
import argparse
import json
import shutil
import sys

import numpy as np
import pytest

from conftest import HERE, SCRIPTS, read_glb, read_png, rust_lineage

sys.path.insert(0, str(SCRIPTS))
import kindred_common as kc  # noqa: E402
import kindred_rig as kr  # noqa: E402

TREE = SCRIPTS / "kindred_tree.py"
INSPECT = HERE / "inspect_rig.py"
CLIPS = ["smile", "walk", "wave"]
BONES = 53
TARGETS = 52


@pytest.fixture(scope="session")
def case3(request, tmp_path_factory):
    return rust_lineage("case3", request, tmp_path_factory)


def manifest(out):
    return json.loads((out / "manifest.json").read_text())


def inspect(blender, blend, out_json):
    blender.run(INSPECT, blend, out_json, check=True)
    return json.loads(out_json.read_text())


@pytest.fixture(scope="session")
def rig_tree(blender, case3, tmp_path_factory):
    out = tmp_path_factory.mktemp("rig-tree-%s" % blender.kind)
    blend = out / "tree.blend"
    proc = blender.run(TREE, case3 / "manifest.json", "--blend", blend, check=True)
    return inspect(blender, blend, out / "facts.json"), proc


def test_one_armature_with_its_skinned_mesh_per_individual(rig_tree, case3):
    facts, _ = rig_tree
    m = manifest(case3)
    assert sorted(facts["people"]) == sorted(i["id"] for i in m["individuals"])
    assert sorted(facts["armatures"]) == sorted(i["id"] + "_rig" for i in m["individuals"])
    for ind in m["individuals"]:
        iid = ind["id"]
        p, a = facts["people"][iid], facts["armatures"][iid + "_rig"]
        gen = "Generation %d" % ind["generation"]
        assert p["type"] == "MESH" and p["parent"] == iid + "_rig" and p["parent_type"] == "ARMATURE", (iid, p)
        assert p["armature_modifiers"] == [iid + "_rig"], (iid, p["armature_modifiers"])
        assert p["collections"] == [gen] and p["parent_collections"] == [gen], iid
        assert p["props"]["kindred_id"] == iid and p["props"]["kindred_sex"] == ind["sex"]
        assert a["rig_of"] == iid and len(a["bones"]) == BONES and a["custom_shapes"] == []
        assert p["vertex_groups"] == BONES
        doc, _ = read_glb(case3 / ind["mesh"])
        assert p["vertices"] == kc.glb_vertex_count(doc)
        names = doc["meshes"][0]["extras"]["targetNames"]
        assert len(names) == TARGETS and p["keys"][1:] == names, iid  # Basis, then the face units in order
        assert not {k: v for k, v in p["values"].items() if k != "Basis"}, \
            "%s: shape keys not at the file's weights (0): %s" % (iid, p["values"])
        # the clips: the actions on the NLA tracks, named <id>_<clip>, none playing
        clips = dict(a["tracks"], **p["key_tracks"])
        assert sorted(clips) == CLIPS, (iid, clips)
        for clip, t in clips.items():
            assert t["action"] == "%s_%s" % (iid, clip) and t["clip_prop"] == clip and t["mute"], (iid, t)
        assert a["action"] is None and p["key_action"] is None, iid
    # nothing else came in: no glTF node empties, bone shapes or .001 copies
    kinds = set(facts["objects"]) - set(facts["people"]) - set(facts["armatures"])
    assert all(n.startswith(("marriage:", "descent:", "label:")) or n in ("Tree Camera", "Sun") for n in kinds), kinds


def test_the_armature_is_placed_by_the_layout(rig_tree, case3):
    facts, _ = rig_tree
    sp, row = facts["scene"]["kindred_spacing"], facts["scene"]["kindred_row_spacing"]
    for ind in manifest(case3)["individuals"]:
        x, y = ind["layout"]
        a = facts["armatures"][ind["id"] + "_rig"]
        assert a["location"] == pytest.approx([x * sp, 0.0, -y * row], abs=1e-4), ind["id"]
        p = facts["people"][ind["id"]]
        assert p["location"] == pytest.approx([0, 0, 0], abs=1e-9), "move the armature, not the mesh"
        assert p["world"] == pytest.approx(a["location"], abs=1e-4)


def test_bone_heads_are_the_glb_bind_joints(rig_tree, case3):
    """Every child's bone heads (armature space) are its GLB's bind-pose joint
    positions, glTF Y up turned Z up: (x, y, z) -> (x, -z, y), within 1e-4 m."""
    facts, _ = rig_tree
    children = [i for i in manifest(case3)["individuals"] if not i["founder"]]
    assert len(children) == 9
    worst = 0.0
    for ind in children:
        doc, binchunk = read_glb(case3 / ind["mesh"])
        joints = kr.bind_joints(doc, binchunk)
        bones = facts["armatures"][ind["id"] + "_rig"]["bones"]
        assert sorted(bones) == sorted(joints)
        for name, p in joints.items():
            want = kc.to_blender(np.array([p]))[0]
            err = float(np.abs(np.array(bones[name]["head"]) - want).max())
            worst = max(worst, err)
            assert err < 1e-4, "%s: bone %s head %s, GLB joint %s" % (ind["id"], name, bones[name]["head"], want)
        # the parents are the glTF hierarchy's
        parent = {doc["nodes"][c]["name"]: n.get("name") for n in doc["nodes"] for c in n.get("children", [])}
        for name, b in bones.items():
            assert b["parent"] == (parent.get(name) if parent.get(name) in bones else None), (ind["id"], name)
    print("worst bone head error %.2e m" % worst)


# --------------------------------------------------------------------------
# Errors: reported before anything is imported, naming what does not fit


def tree_error(blender, out, tmp_path, *args):
    blend = tmp_path / "x.blend"
    p = blender.run(TREE, out / "manifest.json", "--blend", blend, *args)
    assert p.returncode != 0, "exit 0 with %s" % (args,)
    assert not blend.exists(), ".blend written despite the error"
    return p.stderr


def test_unknown_clip_shape_key_and_time(blender, case3, tmp_path):
    err = tree_error(blender, case3, tmp_path, "--pose", "wav")
    assert "kindred_tree: error:" in err and "no clip 'wav'" in err and "did you mean wave" in err \
        and "smile, walk, wave" in err, err
    err = tree_error(blender, case3, tmp_path, "--expression", "jawOpen=1,jawOpn=0.5")
    assert "no shape key 'jawOpn'" in err and "did you mean jawOpen" in err, err
    err = tree_error(blender, case3, tmp_path, "--pose", "wave@3")
    assert "wave runs from 0 to 2 s" in err, err
    err = tree_error(blender, case3, tmp_path, "--expression", "jawOpen")
    assert "argument --expression" in err and "NAME=WEIGHT" in err, err


def test_pose_on_an_unrigged_output_says_so(blender, request, tmp_path_factory, tmp_path):
    case1 = rust_lineage("case1", request, tmp_path_factory)
    err = tree_error(blender, case1, tmp_path, "--pose", "wave")
    assert "--pose: the output is not rigged" in err and "case3" in err, err
    err = tree_error(blender, case1, tmp_path, "--expression", "jawOpen=1")
    assert "--expression: the output is not rigged" in err, err


# --------------------------------------------------------------------------
# One child, rendered at rest, posed and with an expression


@pytest.fixture(scope="session")
def one_child(case3, tmp_path_factory):
    """A manifest of one generation-2 child of case3 alone (parents left out)."""
    m = manifest(case3)
    ind = sorted((i for i in m["individuals"] if i["generation"] == 2), key=lambda i: i["id"])[0]
    out = tmp_path_factory.mktemp("one-child")
    (out / "individuals").mkdir()
    shutil.copy(case3 / ind["mesh"], out / ind["mesh"])
    one = dict(ind, father=None, mother=None, layout=[0.0, 0.0])
    (out / "manifest.json").write_text(json.dumps(dict(m, individuals=[one], couples=[], connectors=[])))
    return out, ind["id"]


RES = 600
TILE = 256


@pytest.fixture(scope="session")
def child_renders(blender, one_child, tmp_path_factory):
    src, iid = one_child
    out = tmp_path_factory.mktemp("one-child-%s" % blender.kind)
    runs = {"rest": [], "wave": ["--pose", "wave"], "jaw": ["--expression", "jawOpen=1"]}
    facts = {}
    for name, extra in runs.items():
        blend = out / (name + ".blend")
        p = blender.run(TREE, src / "manifest.json", "--blend", blend, "--render", out / (name + ".png"),
                        "--resolution", RES, RES, "--portraits", out / (name + "_portraits.png"),
                        "--tile", TILE, *extra, check=True)
        facts[name] = inspect(blender, blend, out / (name + ".json"))
        facts[name]["stdout"] = p.stdout
    return out, iid, facts


def world_cells(png, facts, cell, floor_z):
    """The render's foreground pixels as a set of world (x, z) cells of
    `cell` metres (the tree camera is orthographic, looking along +Y), above
    floor_z (the labels are below the feet)."""
    px = read_png(png)[..., :3].astype(int)
    cam = facts["camera"]
    assert cam["type"] == "ORTHO" and cam["sensor_fit"] == "HORIZONTAL"
    W, H = cam["resolution"]
    assert px.shape[:2] == (H, W)
    bg = px[0, 0]
    fg = np.abs(px - bg).max(axis=2) > 30
    v, u = np.nonzero(fg)
    s = cam["ortho_scale"]
    x = cam["location"][0] + ((u + 0.5) / W - 0.5) * s
    z = cam["location"][2] - ((v + 0.5) / H - 0.5) * s * H / W
    keep = z > floor_z
    return {(int(a), int(b)) for a, b in zip(np.floor(x[keep] / cell), np.floor(z[keep] / cell))}


def test_a_posed_child_raises_its_right_arm(child_renders):
    """--pose wave, by pixels: seen from the front, the posed render has
    foreground above the right shoulder (the character's right is -X, the
    image's left) where the rest render has none, none above the left
    shoulder, and the rest of the body overlaps the rest render's."""
    out, iid, facts = child_renders
    assert "posed 1 individuals: wave at 1 s" in facts["wave"]["stdout"]
    rig = iid + "_rig"
    heads = facts["rest"]["armatures"][rig]["posed_heads"]
    shoulder_r, shoulder_l = heads["upperarm_r"], heads["upperarm_l"]
    assert shoulder_r[0] < shoulder_l[0], "the character's right should be at -X"
    floor = heads["Root"][2] - 0.02
    cam = [facts[k]["camera"] for k in ("rest", "wave")]
    cell = max(c["ortho_scale"] / c["resolution"][0] for c in cam) * 1.5
    rest = world_cells(out / "rest.png", facts["rest"], cell, floor)
    wave = world_cells(out / "wave.png", facts["wave"], cell, floor)
    assert len(rest) > 2000 and len(wave) > 2000

    def region(cells, xlo, xhi, zlo):
        return {c for c in cells if xlo <= (c[0] + 0.5) * cell <= xhi and (c[1] + 0.5) * cell >= zlo}

    above = shoulder_r[2] + 0.15
    raised = region(wave, -1e9, shoulder_r[0], above)
    assert len(raised) * cell * cell > 0.006, "no raised right arm above the shoulder (%d cells)" % len(raised)
    assert not region(rest, -1e9, shoulder_r[0], above), "the rest render has an arm above the shoulder"
    assert not region(wave, shoulder_l[0], 1e9, above), "the left arm is raised too"
    body_rest = region(rest, shoulder_r[0] + 0.03, 1e9, -1e9)
    body_wave = region(wave, shoulder_r[0] + 0.03, 1e9, -1e9)
    iou = len(body_rest & body_wave) / len(body_rest | body_wave)
    assert iou > 0.9, "the body beside the raised arm moved: IoU %.3f" % iou
    # The camera was framed again around the raised hand.
    assert facts["wave"]["camera"]["ortho_scale"] >= facts["rest"]["camera"]["ortho_scale"] - 1e-6
    # The .blend keeps the pose: upperarm_r turned, the left arm at rest; no clip left assigned.
    posed = facts["wave"]["armatures"][rig]
    assert posed["action"] is None
    assert np.abs(np.array(posed["posed_heads"]["hand_r"]) - heads["hand_r"]).max() > 0.2
    assert np.abs(np.array(posed["posed_heads"]["hand_l"]) - heads["hand_l"]).max() < 1e-4


def front_tile(png):
    """The front tile of a one-person portrait sheet (docs/blender.md geometry)."""
    px = read_png(png)[..., :3].astype(int)
    M = TH = TILE // 4
    return px, (M + TH, M)


def test_an_expression_moves_the_mouth_only(child_renders):
    """--expression jawOpen=1, by pixels on the portrait sheet: the front
    tile changes in the lower middle (the mouth and chin), nowhere in its
    top half (eyes, brows, crown) and nowhere outside the head's tiles."""
    out, iid, facts = child_renders
    assert facts["jaw"]["people"][iid]["values"].get("jawOpen") == pytest.approx(1.0)
    a, (top, left) = front_tile(out / "rest_portraits.png")
    b, _ = front_tile(out / "jaw_portraits.png")
    assert a.shape == b.shape
    diff = np.abs(a - b).max(axis=2) > 12
    T, G = TILE, TILE // 16
    tiles = np.zeros_like(diff)
    tiles[top:top + T, left:left + 2 * T + G] = True
    assert not (diff & ~tiles).any(), "pixels changed outside the head tiles"
    front = diff[top:top + T, left:left + T]
    assert front.mean() > 0.01, "jawOpen changed only %.2f%% of the front tile" % (100 * front.mean())
    rows, cols = np.nonzero(front)
    assert rows.min() > 0.5 * T, "pixels above the mouth changed (row %d of %d)" % (rows.min(), T)
    assert 0.25 * T < cols.mean() < 0.75 * T and cols.min() > 0.15 * T and cols.max() < 0.85 * T, \
        "the change is not in the middle of the face (columns %d-%d)" % (cols.min(), cols.max())


# --------------------------------------------------------------------------
# kindred_rig.py, bpy-free


def test_pose_and_expression_arguments():
    assert kr.pose_arg("wave") == ("wave", None)
    assert kr.pose_arg("wave@0.5") == ("wave", 0.5)
    assert kr.expression_arg("jawOpen=1, eyeBlinkLeft=0.25") == [("jawOpen", 1.0), ("eyeBlinkLeft", 0.25)]
    for bad in ("@1", "wave@-1", "wave@x", "wave@nan"):
        with pytest.raises(argparse.ArgumentTypeError):
            kr.pose_arg(bad)
    for bad in ("jawOpen", "jawOpen=x", "=1", "jawOpen=1,jawOpen=0", "jawOpen=inf"):
        with pytest.raises(argparse.ArgumentTypeError):
            kr.expression_arg(bad)


def test_glb_rig_reads_joints_clips_and_targets(case3):
    ind = manifest(case3)["individuals"][-1]
    r = kr.glb_rig(str(case3 / ind["mesh"]))
    assert r.rigged and len(r.joints) == BONES and r.joints[0] == "Root"
    assert sorted(r.clips) == CLIPS
    assert r.clips["wave"] == pytest.approx((0.0, 2.0)) and r.clips["walk"] == pytest.approx((0.0, 1.0))
    assert r.clips["smile"] == pytest.approx((0.0, 1.5))
    assert len(r.targets) == TARGETS and "jawOpen" in r.targets and set(r.weights.values()) == {0.0}
    doc, binchunk = read_glb(case3 / ind["mesh"])
    assert r.joints == kr.GlbRig(doc).joints
    assert kr.frame_at(1.0, (0.0, 2.0), (0.0, 48.0)) == 48 / 2


def test_plan_defaults_to_the_middle_of_the_clip(case3):
    m = manifest(case3)
    ns = argparse.Namespace(pose=("walk", None), expression=[("jawOpen", 0.6)])
    plan = kr.plan(ns, m, str(case3 / "manifest.json"))
    assert sorted(plan.ids) == sorted(i["id"] for i in m["individuals"])
    assert set(plan.seconds.values()) == {0.5} and plan.expression == [("jawOpen", 0.6)]
    assert kr.plan(argparse.Namespace(pose=None, expression=None), m, "x") is None
