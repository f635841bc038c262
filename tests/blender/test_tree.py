"""Tests of blender_scripts/kindred_tree.py in both Blenders.

Inputs: a synthetic lineage made by Blender (fast, no Rust needed), a
hand-written manifest over the real founder GLBs of examples/founders/, and the two
example lineages produced by `target/release/kindred run examples/caseN/lineage.toml`.
"""
import json
import shutil
import subprocess

import numpy as np
import pytest

from conftest import (EXAMPLE_LINEAGES, HERE, REPO, SCRIPTS, accessor, glb_vertex_count, read_glb, read_png,
                      rust_lineage)

TREE = SCRIPTS / "kindred_tree.py"
RES = (480, 320)
TOL = 1e-3


@pytest.fixture(scope="session", params=["synthetic", "founders"] + EXAMPLE_LINEAGES)
def lineage(request, tmp_path_factory):
    if request.param in ("synthetic", "founders"):
        return request.getfixturevalue(request.param + "_lineage")
    return rust_lineage(request.param, request, tmp_path_factory)


class TreeRun:
    def __init__(self, out, manifest, facts, proc):
        self.out, self.manifest, self.facts, self.proc = out, manifest, facts, proc
        self.by_id = {i["id"]: i for i in manifest["individuals"]}


@pytest.fixture(scope="session")
def tree(blender, lineage, tmp_path_factory):
    out = tmp_path_factory.mktemp("tree-%s-%s" % (blender.kind, lineage.name))
    blend, png = out / "tree.blend", out / "tree.png"
    proc = blender.run(TREE, lineage / "manifest.json", "--blend", blend, "--render", png,
                       "--resolution", *RES, check=True)
    assert blend.is_file(), "no .blend written"
    assert png.is_file(), "no PNG rendered"
    facts = blender.inspect(blend, out / "facts.json")  # reopens the saved .blend
    manifest = json.loads((lineage / "manifest.json").read_text())
    return TreeRun(out, manifest, facts, proc)


def test_one_object_per_individual_named_by_id(tree):
    objs = tree.facts["objects"]
    for iid, ind in tree.by_id.items():
        assert iid in objs, "no object named %r in the reopened .blend" % iid
        p = objs[iid]["props"]
        assert p["kindred_id"] == iid
        assert p["kindred_sex"] == ind["sex"]
        assert p["kindred_generation"] == ind["generation"]
        assert bool(p["kindred_founder"]) == ind["founder"]
        assert p["kindred_father"] == (ind["father"] or "")
        assert p["kindred_mother"] == (ind["mother"] or "")
        assert json.loads(p["kindred_genotype"]) == ind.get("genotype", {})
        assert json.loads(p["kindred_phenotype"]) == ind.get("phenotype", {})
    people = [n for n, o in objs.items() if "kindred_generation" in o["props"]]
    assert sorted(people) == sorted(tree.by_id), "extra or missing individual objects"


def test_vertex_counts_match_glbs(tree, lineage):
    for iid, ind in tree.by_id.items():
        want = glb_vertex_count(lineage / ind["mesh"])
        got = tree.facts["objects"][iid].get("tree_vertex_count")
        assert got == want, "%s: %s vertices in Blender, %d in its GLB" % (iid, got, want)


def test_positions_follow_layout(tree):
    sp = tree.facts["scene_props"]
    spacing, row = sp["kindred_spacing"], sp["kindred_row_spacing"]
    assert spacing > 0 and row > 0
    objs = tree.facts["objects"]
    for iid, ind in tree.by_id.items():
        x, y = ind["layout"]
        loc = objs[iid]["location"]
        assert abs(loc[0] - x * spacing) < TOL, (iid, loc, ind["layout"])
        assert abs(loc[1]) < TOL, (iid, loc)
        assert abs(loc[2] + y * row) < TOL, (iid, loc, ind["layout"])
    # Independently of the stored spacing: world x differences are proportional
    # to layout x differences, and later rows are lower.
    ids = sorted(tree.by_id, key=lambda i: tree.by_id[i]["layout"][0])
    lo, hi = ids[0], ids[-1]
    dx = tree.by_id[hi]["layout"][0] - tree.by_id[lo]["layout"][0]
    if dx > 0:
        k = (objs[hi]["location"][0] - objs[lo]["location"][0]) / dx
        for iid in ids:
            lx = tree.by_id[iid]["layout"][0] - tree.by_id[lo]["layout"][0]
            assert abs(objs[iid]["location"][0] - objs[lo]["location"][0] - k * lx) < TOL
    for a in tree.by_id:
        for b in tree.by_id:
            if tree.by_id[a]["layout"][1] < tree.by_id[b]["layout"][1]:
                assert objs[a]["location"][2] > objs[b]["location"][2]


def test_no_overlaps_in_a_row(tree):
    """With the default spacing, meshes in one row do not overlap."""
    objs = tree.facts["objects"]
    rows = {}
    for iid, ind in tree.by_id.items():
        rows.setdefault(ind["layout"][1], []).append(iid)
    for members in rows.values():
        members.sort(key=lambda i: objs[i]["location"][0])
        for a, b in zip(members, members[1:]):
            assert objs[a]["bbox"][1][0] <= objs[b]["bbox"][0][0] + TOL, "%s overlaps %s" % (a, b)


def test_one_collection_per_generation(tree):
    cols = tree.facts["collections"]
    gens = sorted({i["generation"] for i in tree.manifest["individuals"]})
    for g in gens:
        name = "Generation %d" % g
        assert name in cols, "no collection %r (have %s)" % (name, sorted(cols))
        members = {n for n in cols[name] if n in tree.by_id}
        want = {i for i, ind in tree.by_id.items() if ind["generation"] == g}
        assert members == want, name
    for iid in tree.by_id:
        gcols = [c for c in tree.facts["objects"][iid]["collections"] if c.startswith("Generation ")]
        assert gcols == ["Generation %d" % tree.by_id[iid]["generation"]], iid


def test_connectors(tree):
    objs = tree.facts["objects"]
    conn = set(tree.facts["collections"].get("Connectors", []))
    want = set()
    for c in tree.manifest.get("couples", []):
        f, m = c["father"], c["mother"]
        mname = "marriage:%s+%s" % (f, m)
        want.add(mname)
        assert mname in conn, "missing %s" % mname
        mar = objs[mname]
        assert mar["evaluated_vertices"], "%s has no geometry (it would not render)" % mname
        a, b = mar["points"][0], mar["points"][-1]
        xs = sorted([objs[f]["location"][0], objs[m]["location"][0]])
        assert xs[0] - TOL <= min(a[0], b[0]) and max(a[0], b[0]) <= xs[1] + TOL, mname
        mid = [(a[k] + b[k]) / 2 for k in range(3)]
        for ch in c["children"]:
            dname = "descent:%s+%s->%s" % (f, m, ch)
            want.add(dname)
            assert dname in conn, "missing %s" % dname
            pts = objs[dname]["points"]
            assert np.allclose(pts[0], mid, atol=TOL), "%s does not start at the marriage midpoint" % dname
            assert abs(pts[-1][0] - objs[ch]["location"][0]) < TOL, "%s does not end at the child" % dname
            assert pts[-1][2] >= objs[ch]["bbox"][1][2] - TOL, "%s ends inside the child" % dname
    assert conn == want, "unexpected connectors: %s" % sorted(conn ^ want)


def test_labels_camera_light_world(tree):
    objs = tree.facts["objects"]
    labels = {o["props"].get("kindred_id"): o for o in objs.values() if o["type"] == "FONT"}
    for iid, ind in tree.by_id.items():
        assert iid in labels, "no label for %s" % iid
        lab = labels[iid]
        assert iid in lab["body"] and ind["sex"] in lab["body"]
        assert lab["location"][2] < objs[iid]["bbox"][0][2], "label of %s is not beneath it" % iid
        assert abs(lab["location"][0] - objs[iid]["location"][0]) < TOL
    cam = tree.facts["camera"]
    assert cam is not None and cam["type"] == "ORTHO"
    assert "SUN" in tree.facts["light_types"]
    assert tree.facts["world"] is not None
    for iid in tree.by_id:
        for u, v, depth in objs[iid]["camera_view"]:
            assert -1e-3 <= u <= 1 + 1e-3 and -1e-3 <= v <= 1 + 1e-3 and depth > 0, \
                "%s is outside the camera frame" % iid


def test_render_not_blank(tree):
    px = read_png(tree.out / "tree.png")[..., :3].astype(int)
    h, w = px.shape[:2]
    assert (w, h) == RES
    bg = px[0, 0]
    for corner in (px[0, -1], px[-1, 0], px[-1, -1]):
        assert np.abs(corner - bg).max() <= 2, "background is not plain"
    fg = np.abs(px - bg).max(axis=2) > 12
    assert fg.mean() > 0.005, "rendered PNG is (nearly) blank"
    # Each individual shows up where the camera sees it.
    for iid in tree.by_id:
        uv = np.array(tree.facts["objects"][iid]["camera_view"])
        u0, u1 = uv[:, 0].min(), uv[:, 0].max()
        v0, v1 = uv[:, 1].min(), uv[:, 1].max()
        x0, x1 = int(w * (u0 + 0.25 * (u1 - u0))), int(np.ceil(w * (u1 - 0.25 * (u1 - u0))))
        y0, y1 = int(h * (1 - v1 + 0.25 * (v1 - v0))), int(np.ceil(h * (1 - v0 - 0.25 * (v1 - v0))))
        win = fg[max(y0, 0):max(y1, y0 + 1), max(x0, 0):max(x1, x0 + 1)]
        assert win.size and win.mean() > 0.2, "%s is not visible in the render" % iid


# --------------------------------------------------------------------------
# Bad input


@pytest.fixture
def broken(synthetic_lineage, tmp_path):
    d = tmp_path / "lineage"
    shutil.copytree(synthetic_lineage, d)
    return d


def _expect_failure(blender, broken, name_in_message, *extra):
    blend = broken / "out.blend"
    p = blender.run(TREE, broken / "manifest.json", "--blend", blend, *extra)
    assert p.returncode != 0, "exit 0 on bad input; stderr:\n" + p.stderr[-2000:]
    assert str(name_in_message) in p.stderr, "message does not name %s:\n%s" % (name_in_message, p.stderr[-2000:])
    assert "kindred_tree: error:" in p.stderr
    assert not blend.exists(), ".blend written despite the error"
    return p


def test_invalid_json(blender, broken):
    m = broken / "manifest.json"
    m.write_text(m.read_text()[:-40])
    p = _expect_failure(blender, broken, m)
    assert "invalid JSON" in p.stderr


def test_wrong_format(blender, broken):
    m = broken / "manifest.json"
    data = json.loads(m.read_text())
    data["format"] = "something.else"
    m.write_text(json.dumps(data))
    p = _expect_failure(blender, broken, m)
    assert "format" in p.stderr


def test_missing_field(blender, broken):
    m = broken / "manifest.json"
    data = json.loads(m.read_text())
    del data["individuals"][1]["layout"]
    m.write_text(json.dumps(data))
    p = _expect_failure(blender, broken, m)
    assert "layout" in p.stderr


def test_missing_glb(blender, broken):
    glb = broken / "individuals" / "esi.glb"
    glb.unlink()
    p = _expect_failure(blender, broken, glb)
    assert "not found" in p.stderr


def test_truncated_glb(blender, broken):
    glb = broken / "individuals" / "kofi.glb"
    glb.write_bytes(glb.read_bytes()[:300])
    _expect_failure(blender, broken, glb)


def test_not_a_glb_fails_on_import(blender, broken):
    """A file with a valid GLB header but garbage inside fails in the importer."""
    glb = broken / "individuals" / "ama.glb"
    body = b'{"asset":'  # broken JSON chunk
    body += b" " * ((4 - len(body) % 4) % 4)
    import struct
    data = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(body)) + struct.pack("<II", len(body), 0x4E4F534A) + body
    glb.write_bytes(data)
    _expect_failure(blender, broken, glb)


def test_tree_geometry_is_pure_python():
    """The layout geometry needs no bpy (the add-on and the script share it)."""
    import importlib
    kt = importlib.import_module("kindred_tree")
    assert "bpy" not in kt.__dict__
    inds = [{"id": "f", "sex": "male", "layout": [0, 0]}, {"id": "m", "sex": "female", "layout": [1, 0]},
            {"id": "c", "sex": "female", "layout": [0.5, 1]}]
    boxes = {i["id"]: ([-0.2, -0.1, 0.0], [0.2, 0.1, 1.7]) for i in inds}
    geo = kt.tree_geometry(inds, [{"father": "f", "mother": "m", "children": ["c"]}], boxes, 1.0, 2.0)
    assert geo["pos"] == {"f": (0.0, 0.0), "m": (1.0, 0.0), "c": (0.5, -2.0)}
    (_, _, (a, b)), = geo["marriages"]
    assert a[0] == pytest.approx(0.2 + 0.02 * 0.4) and b[0] == pytest.approx(0.8 - 0.02 * 0.4)
    (_, _, child, pts), = geo["descents"]
    assert child == "c" and pts[-1][0] == pytest.approx(0.5) and pts[-1][2] > -2.0 + 1.7
    moved = kt.tree_geometry(inds, [{"father": "f", "mother": "m", "children": ["c"]}], boxes, 1.0, 2.0,
                             pos={"c": (3.0, -2.0)})
    assert moved["descents"][0][3][-1][0] == pytest.approx(3.0)


def test_a_pack_output_makes_the_same_tree_as_its_glbs(blender, kindred_bin, tmp_path):
    """`kindred run --part-size 8` (3 parts) arranged as a tree: one object per
    individual with shape keys (not a whole part per individual), each where
    the GLB run's tree puts it, evaluating to its own GLB within 1e-5 of the
    diagonal, coloured as the GLB's materials."""
    outs = {}
    for kind, extra in (("glb", []), ("pack", ["--part-size", "8"])):
        out = tmp_path / kind
        subprocess.run([str(kindred_bin), "run", "examples/case1.toml", "-q", "--out", str(out), *extra],
                       cwd=str(REPO), check=True)
        blender.run(TREE, out / "manifest.json", "--blend", tmp_path / f"{kind}.blend", check=True)
        blender.run(HERE / "dump_people.py", tmp_path / f"{kind}.blend", tmp_path / f"{kind}-dump", check=True)
        outs[kind] = json.loads((tmp_path / f"{kind}-dump" / "people.json").read_text())
    assert len(list((tmp_path / "pack" / "pack").glob("part-*.glb"))) >= 3
    glbs, packed = outs["glb"], outs["pack"]
    assert sorted(packed) == sorted(glbs) and len(packed) == 19, sorted(packed)
    worst = 0.0
    for iid, person in packed.items():
        assert np.allclose(person["location"], glbs[iid]["location"], atol=TOL), iid
        assert np.allclose(person["colours"], glbs[iid]["colours"], atol=1e-6), (iid, person["colours"])
        doc, binc = read_glb(tmp_path / "glb" / "individuals" / f"{iid}.glb")
        own = np.concatenate([accessor(doc, binc, p["attributes"]["POSITION"])
                              for p in doc["meshes"][0]["primitives"]]).astype(np.float64)
        own = np.stack([own[:, 0], -own[:, 2], own[:, 1]], axis=1)
        got = np.load(tmp_path / "pack-dump" / f"{iid}.npy").astype(np.float64)
        assert got.shape == own.shape, iid
        diagonal = np.linalg.norm(own.max(axis=0) - own.min(axis=0))
        worst = max(worst, np.linalg.norm(got - own, axis=1).max() / diagonal)
    assert worst <= 1e-5, worst
