"""Tests of blender_scripts/export_founders.py in both Blenders (round trip:
build a .blend of variants, export, read the GLBs back in Python)."""
import json

import numpy as np
import pytest

from conftest import HERE, SCRIPTS, accessor, read_glb

EXPORT = SCRIPTS / "export_founders.py"


@pytest.fixture(scope="session")
def variants(blender, tmp_path_factory):
    """A .blend built by the Blender under test (3.4 cannot read 5.0 files)."""
    d = tmp_path_factory.mktemp("variants-" + blender.kind)
    blend, expected = d / "variants.blend", d / "expected.json"
    blender.run(HERE / "build_variants.py", blend, expected, check=True)
    assert blend.is_file()
    return blend, json.loads(expected.read_text())


def export(blender, blend, out, *args, check=True):
    p = blender.run_on_blend(blend, EXPORT, "--out", out, *args)
    if check:
        assert p.returncode == 0, "exit %d\n%s" % (p.returncode, p.stderr[-3000:])
    return p


def glb_facts(path):
    doc, binc = read_glb(path)
    assert len(doc["nodes"]) == 1, "one node expected"
    assert len(doc["meshes"]) == 1
    prims = doc["meshes"][0]["primitives"]
    pos = np.concatenate([accessor(doc, binc, p["attributes"]["POSITION"]) for p in prims])
    idx = [accessor(doc, binc, p["indices"]).tolist() for p in prims]
    return doc, prims, pos, idx


def assert_clean(doc, prims, normals):
    assert "animations" not in doc, "animations exported"
    used = doc.get("extensionsUsed", []) + doc.get("extensionsRequired", [])
    assert not any("draco" in e.lower() or "quantization" in e.lower() for e in used), used
    for p in prims:
        assert "targets" not in p, "morph targets exported"
        assert not any(a.startswith("COLOR_") for a in p["attributes"]), "vertex colours exported"
        assert "TEXCOORD_0" in p["attributes"], "UVs missing"
        assert ("NORMAL" in p["attributes"]) == normals, p["attributes"].keys()
    node = doc["nodes"][0]
    assert "translation" not in node and "rotation" not in node and "scale" not in node, node


def same_points(got, want, tol=1e-4):
    """Every exported position is a source vertex and every source vertex is exported."""
    want = np.asarray(want)
    d = np.linalg.norm(got[:, None, :] - want[None, :, :], axis=2)
    return d.min(axis=1).max() < tol and d.min(axis=0).max() < tol


def test_export_variants_round_trip(blender, variants, tmp_path):
    blend, expected = variants
    out = tmp_path / "drop"
    p = export(blender, blend, out, "--objects", "v_a", "v_b", "v_c")
    assert "warning" not in p.stderr, p.stderr[-3000:]
    facts = {n: glb_facts(out / (n + ".glb")) for n in ("v_a", "v_b", "v_c")}
    doc0, prims0, pos0, idx0 = facts["v_a"]
    assert [m["name"] for m in doc0["materials"]] == ["skin", "eye"]
    for n, (doc, prims, pos, idx) in facts.items():
        assert doc["nodes"][0]["name"] == n
        assert_clean(doc, prims, normals=True)
        assert len(pos) == len(pos0), "%s: %d glTF vertices vs %d" % (n, len(pos), len(pos0))
        assert [doc["accessors"][p["attributes"]["POSITION"]]["count"] for p in prims] == \
            [doc0["accessors"][p["attributes"]["POSITION"]]["count"] for p in prims0]
        assert idx == idx0, "%s: index buffers differ: vertex correspondence lost" % n
        assert same_points(pos, expected[n]), "%s: exported positions are not the object's vertices" % n
    assert not np.allclose(facts["v_a"][2], facts["v_b"][2]), "variants exported identically"
    founders = json.loads((out / "founders.json").read_text())["founders"]
    assert founders == [{"name": "v_a", "mesh": "v_a.glb", "sex": "female"},
                        {"name": "v_b", "mesh": "v_b.glb", "sex": "male"},
                        {"name": "v_c", "mesh": "v_c.glb", "sex": "female"}]
    assert p.stdout.count("[[founder]]") == 3
    assert 'id = "v_b"\nsex = "male"\nmesh = "v_b.glb"' in p.stdout
    assert not [x for x in out.iterdir() if x.name.startswith(".")], "temporary files left behind"


def test_export_shape_keys(blender, variants, tmp_path):
    blend, expected = variants
    out = tmp_path / "drop"
    export(blender, blend, out, "--objects", "v_a")
    export(blender, blend, out, "--shape-keys", "keyed")
    names = sorted(x.name for x in out.glob("*.glb"))
    assert names == ["ama.glb", "kofi.glb", "v_a.glb"], names  # no Basis.glb
    _, _, pos_a, idx_a = glb_facts(out / "v_a.glb")
    for key in ("kofi", "ama"):
        doc, prims, pos, idx = glb_facts(out / (key + ".glb"))
        assert doc["nodes"][0]["name"] == key
        assert_clean(doc, prims, normals=True)
        assert len(pos) == len(pos_a) and idx == idx_a
        assert same_points(pos, expected[key]), "%s: the key is not applied" % key
    founders = {f["name"]: f for f in json.loads((out / "founders.json").read_text())["founders"]}
    assert set(founders) == {"v_a", "kofi", "ama"}, "founders.json entries not merged"
    assert founders["kofi"]["sex"] == "male" and founders["ama"]["sex"] == "female"


def test_topology_mismatch_warns(blender, variants, tmp_path):
    blend, _ = variants
    out = tmp_path / "drop"
    p = export(blender, blend, out, "--objects", "v_a", "odd")
    assert "warning" in p.stderr and "'odd'" in p.stderr and "topology" in p.stderr, p.stderr[-3000:]
    assert (out / "odd.glb").is_file() and (out / "v_a.glb").is_file()
    strict = tmp_path / "strict"
    p = export(blender, blend, strict, "--objects", "v_a", "odd", "--strict", check=False)
    assert p.returncode == 2, "--strict with a topology warning must fail (exit %d)" % p.returncode
    assert not list(strict.glob("*.glb")) if strict.exists() else True


def test_flat_shading_warns_and_drops_normals(blender, variants, tmp_path):
    blend, _ = variants
    out = tmp_path / "drop"
    p = export(blender, blend, out, "--objects", "v_a", "flat")
    assert "flat-shaded" in p.stderr and "'flat'" in p.stderr, p.stderr[-3000:]
    a, f = glb_facts(out / "v_a.glb"), glb_facts(out / "flat.glb")
    assert_clean(a[0], a[1], normals=False)
    assert_clean(f[0], f[1], normals=False)
    assert len(a[2]) == len(f[2]) and a[3] == f[3], "flat variant lost correspondence"


def test_no_normals_option(blender, variants, tmp_path):
    blend, _ = variants
    out = tmp_path / "drop"
    export(blender, blend, out, "--objects", "v_a", "v_b", "--no-normals")
    for n in ("v_a", "v_b"):
        doc, prims, _, _ = glb_facts(out / (n + ".glb"))
        assert_clean(doc, prims, normals=False)


def test_headless_default_exports_all_meshes(blender, variants, tmp_path):
    blend, _ = variants
    out = tmp_path / "drop"
    p = export(blender, blend, out)
    names = sorted(x.stem for x in out.glob("*.glb"))
    assert names == ["flat", "keyed", "odd", "v_a", "v_b", "v_c"], names
    assert "'odd'" in p.stderr  # different topology is still reported


def test_unknown_object_fails(blender, variants, tmp_path):
    blend, _ = variants
    p = export(blender, blend, tmp_path / "drop", "--objects", "v_a", "nobody", check=False)
    assert p.returncode == 1
    assert "nobody" in p.stderr and "export_founders: error:" in p.stderr


# --------------------------------------------------------------------------
# Quad founders and the shape-key crash (issue 11, item 3)


@pytest.fixture(scope="session")
def quads(blender, tmp_path_factory):
    """build_quads.py's .blend, built by the Blender under test."""
    d = tmp_path_factory.mktemp("quads-" + blender.kind)
    blend = d / "quads.blend"
    blender.run(HERE / "build_quads.py", blend, check=True)
    return blend


@pytest.mark.parametrize("how", ["objects", "shape-keys"])
def test_quad_founders_get_the_same_triangles(blender, quads, tmp_path, how):
    """Blender's exporter splits a quad along the diagonal that suits its
    shape: before the fix qb.glb got other index buffers than qa.glb (and the
    exporter blamed "vertex order", wrote them and exited 0)."""
    out = tmp_path / "drop"
    args = ["--objects", "qa", "qb"] if how == "objects" else ["--shape-keys", "quads"]
    p = export(blender, quads, out, *args)
    assert "warning" not in p.stderr, p.stderr[-3000:]
    assert "triangulated" in p.stdout, p.stdout[-2000:]
    _, prims_a, pos_a, idx_a = glb_facts(out / "qa.glb")
    _, prims_b, pos_b, idx_b = glb_facts(out / "qb.glb")
    assert len(pos_a) == len(pos_b)
    assert idx_a == idx_b, "quad founders exported with different triangles"
    assert not np.allclose(pos_a, pos_b), "the two shapes exported identically"
    # Every triangle of qb stays unfolded in the plane when split as qa was
    # (the exporter must not have flipped any face of the concave shape).
    tri = pos_b[np.asarray(idx_b[0]).reshape(-1, 3)]
    e1, e2 = tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    assert (np.cross(e1, e2)[:, 1] != 0).all()  # glTF Y up: no degenerate triangles


def test_shape_key_export_does_not_crash(bpy50, tmp_path):
    """20 runs of --shape-keys on a triangulated Suzanne: bpy 5.0.1 segfaulted
    (exit 139, no message) in most runs before the exporter updated the view
    layer after removing each temporary object."""
    d = tmp_path / "blend"
    d.mkdir()
    blend = d / "quads.blend"
    bpy50.run(HERE / "build_quads.py", blend, check=True)
    codes = []
    for i in range(20):
        out = tmp_path / ("drop%d" % i)
        p = bpy50.run_on_blend(blend, EXPORT, "--out", out, "--shape-keys", "tri_keys")
        codes.append(p.returncode)
        if p.returncode == 0:
            assert sorted(x.name for x in out.glob("*.glb")) == ["t1.glb", "t2.glb"]
    assert codes == [0] * 20, "exit codes of 20 runs: %s" % codes

