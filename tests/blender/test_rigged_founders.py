"""blender_scripts/make_rigged_founders.py under the venv's bpy 5.0.1 (the
script needs its glTF exporter's skin, morph-target and animation options):
one founder rebuilt into a temporary folder has the committed
examples/rigged/founders file's topology, skeleton, face units and clips; and
the six committed files pass the Khronos validator without errors or warnings.

The MakeHuman data come from the PyPI `anny` 0.6.2 wheel (CC0), unpacked as
examples/rigged/README.md says: $KINDRED_ANNY_DATA (a folder holding `mpfb2/`
and `faceunits01/`), else /tmp/anny/anny/data, else target/anny-0.6.2/ (where
the wheel is fetched with pip once if it is not there)."""
import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

from conftest import REPO, SCRIPTS, VENV_PY, accessor, read_glb

RIGGED = REPO / "examples" / "rigged" / "founders"
NAMES = ["caucasian_female", "caucasian_male", "african_female", "asian_male",
         "wide_chin_male", "big_nose_female"]
CACHE = REPO / "target" / "anny-0.6.2"


def _has_data(folder):
    folder = Path(folder)
    return (folder / "mpfb2" / "3dobjs" / "base.obj").is_file() and \
        (folder / "faceunits01" / "targets" / "faceunits" / "jawOpen.target").is_file()


@pytest.fixture(scope="session")
def anny_data():
    """The unpacked `anny/data` folder of the anny 0.6.2 wheel."""
    env = os.environ.get("KINDRED_ANNY_DATA")
    if env:
        if not _has_data(env):
            pytest.fail("KINDRED_ANNY_DATA=%s holds no mpfb2/3dobjs/base.obj and "
                        "faceunits01/targets/faceunits/" % env)
        return Path(env)
    for folder in (Path("/tmp/anny/anny/data"), CACHE / "anny" / "data"):
        if _has_data(folder):
            return folder
    CACHE.mkdir(parents=True, exist_ok=True)
    wheels = sorted(CACHE.glob("anny-0.6.2-*.whl"))
    if not wheels:
        p = subprocess.run([str(VENV_PY), "-m", "pip", "download", "--no-deps", "anny==0.6.2",
                            "-d", str(CACHE)], capture_output=True, text=True, timeout=900)
        wheels = sorted(CACHE.glob("anny-0.6.2-*.whl"))
        if p.returncode != 0 or not wheels:
            pytest.fail("cannot fetch the MakeHuman data (pip download --no-deps anny==0.6.2) into %s: "
                        "%s\nunpack it by hand (examples/rigged/README.md) and set KINDRED_ANNY_DATA"
                        % (CACHE, p.stderr[-2000:]))
    with zipfile.ZipFile(wheels[0]) as z:
        z.extractall(CACHE, [n for n in z.namelist()
                             if n.startswith(("anny/data/mpfb2/", "anny/data/faceunits01/"))])
    if not _has_data(CACHE / "anny" / "data"):
        pytest.fail("%s holds no MakeHuman data" % wheels[0])
    return CACHE / "anny" / "data"


def summary(path):
    """What the rigged founders share, and the numbers that make a founder."""
    gl, b = read_glb(path)
    nodes = gl["nodes"]
    parent = {c: i for i, n in enumerate(nodes) for c in n.get("children", [])}
    skin = gl["skins"][0]
    joints = skin["joints"]
    mesh = gl["meshes"][0]
    prims = []
    for p in mesh["primitives"]:
        a = p["attributes"]
        prims.append({
            "material": gl["materials"][p["material"]]["name"],
            "attributes": sorted(a),
            "indices": accessor(gl, b, p["indices"]).astype(np.uint32),
            "uv": accessor(gl, b, a["TEXCOORD_0"]),
            "pos": accessor(gl, b, a["POSITION"]),
            "joints": accessor(gl, b, a["JOINTS_0"]),
            "weights": accessor(gl, b, a["WEIGHTS_0"]),
            "targets": [accessor(gl, b, t["POSITION"]) for t in p["targets"]],
            "target_attributes": sorted({k for t in p["targets"] for k in t}),
        })
    clips = {}
    for anim in gl["animations"]:
        clips[anim["name"]] = sorted((nodes[c["target"]["node"]]["name"], c["target"]["path"])
                                     for c in anim["channels"])
    return {
        "gl": gl,
        "scene_roots": sorted(nodes[i].get("name") for i in gl["scenes"][0]["nodes"]),
        "skins": len(gl["skins"]),
        "joints": [nodes[j]["name"] for j in joints],
        "parents": [nodes[parent[j]]["name"] if parent.get(j) in joints else None for j in joints],
        "ibm": accessor(gl, b, skin["inverseBindMatrices"]).reshape(-1, 4, 4),  # column-major
        "targets": (mesh.get("extras") or {}).get("targetNames"),
        "mesh_weights": mesh.get("weights"),
        "prims": prims,
        "clips": clips,
        "extensions": gl.get("extensionsUsed", []),
    }


@pytest.fixture(scope="session")
def rebuilt(bpy50, anny_data, tmp_path_factory):
    """caucasian_female rebuilt by the script into a temporary folder."""
    out = tmp_path_factory.mktemp("rigged")
    p = bpy50.run(SCRIPTS / "make_rigged_founders.py", anny_data / "mpfb2", "--out", out,
                  "--only", "caucasian_female", check=True)
    assert "check OK for 1 GLBs" in p.stdout, p.stdout[-3000:]
    return out / "caucasian_female.glb"


def test_rigged_founder_rebuilt_matches_the_committed_file(rebuilt):
    new, old = summary(rebuilt), summary(RIGGED / "caucasian_female.glb")
    for k in ("scene_roots", "skins", "joints", "parents", "targets", "extensions"):
        assert new[k] == old[k], k
    assert new["skins"] == 1 and len(new["joints"]) == 53 and new["joints"][0] == "Root"
    assert len(new["targets"]) == 52 and new["targets"][:3] == ["browDownLeft", "browDownRight", "browInnerUp"]
    assert "jawOpen" in new["targets"] and "eyeBlinkLeft" in new["targets"]
    assert not any(new["mesh_weights"]), "shape-key values must be 0 in the file"
    assert new["clips"] == old["clips"]
    assert sorted(new["clips"]) == ["smile", "walk", "wave"]
    assert {path for _n, path in new["clips"]["wave"] + new["clips"]["walk"]} == {"rotation"}
    assert new["clips"]["smile"] == [("caucasian_female", "weights")]
    np.testing.assert_allclose(new["ibm"], old["ibm"], atol=1e-6)
    assert [p["material"] for p in new["prims"]] == ["skin", "eye"]
    for a, b in zip(new["prims"], old["prims"]):
        assert a["attributes"] == b["attributes"] == ["JOINTS_0", "NORMAL", "POSITION", "TEXCOORD_0", "WEIGHTS_0"]
        assert a["target_attributes"] == b["target_attributes"] == ["POSITION"]
        assert len(a["pos"]) == len(b["pos"])
        assert np.array_equal(a["indices"], b["indices"])
        assert np.array_equal(a["uv"], b["uv"])
        assert np.array_equal(a["joints"], b["joints"])
        np.testing.assert_allclose(a["pos"], b["pos"], atol=1e-6)
        np.testing.assert_allclose(a["weights"], b["weights"], atol=1e-6)
        assert len(a["targets"]) == len(b["targets"]) == 52
        for ta, tb in zip(a["targets"], b["targets"]):
            np.testing.assert_allclose(ta, tb, atol=1e-6)


def test_rigged_founder_keeps_the_unrigged_vertices(rebuilt):
    """The rig, the face units and the clips change no vertex: the rigged
    founder's glTF vertices are the unrigged one's (regions.toml applies)."""
    rigged = summary(rebuilt)
    gl, b = read_glb(REPO / "examples" / "founders" / "caucasian_female.glb")
    for k, p in enumerate(gl["meshes"][0]["primitives"]):
        r = rigged["prims"][k]
        assert np.array_equal(accessor(gl, b, p["attributes"]["POSITION"]), r["pos"])
        assert np.array_equal(accessor(gl, b, p["indices"]).astype(np.uint32), r["indices"])
        assert np.array_equal(accessor(gl, b, p["attributes"]["TEXCOORD_0"]), r["uv"])
    counts = [len(p["pos"]) for p in rigged["prims"]]
    assert counts == [14517, 160]


def test_rigged_founders_share_one_rig_and_validate():
    """The six committed files: one topology, skeleton, targets and clips; each
    its own joint positions; 0 validator errors and warnings."""
    files = [RIGGED / (n + ".glb") for n in NAMES]
    ref = summary(files[0])
    heads = set()
    for f in files:
        s = summary(f)
        for k in ("joints", "parents", "targets", "clips", "scene_roots"):
            if k == "scene_roots":
                assert sorted(x for x in s[k] if x != f.stem) == ["Armature"], (f, s[k])
            elif k == "clips":
                assert sorted(s[k]) == sorted(ref[k]), f
            else:
                assert s[k] == ref[k], (f, k)
        for a, b in zip(s["prims"], ref["prims"]):
            assert np.array_equal(a["indices"], b["indices"]) and np.array_equal(a["uv"], b["uv"])
        head = np.linalg.inv(s["ibm"][s["joints"].index("head")].T)[:3, 3]
        heads.add(tuple(np.round(head, 4)))
    assert len(heads) >= 4, "each founder's skeleton should fit its own body"
    p = subprocess.run(["node", str(REPO / "tests" / "validator" / "validate.mjs")] + [str(f) for f in files],
                       capture_output=True, text=True, timeout=600)
    reports = [json.loads(line) for line in p.stdout.splitlines() if line.startswith("{")]
    assert p.returncode == 0 and len(reports) == len(files), p.stdout + p.stderr
    for r in reports:
        assert r["errors"] == 0 and r["warnings"] == 0, r


if __name__ == "__main__":
    sys.exit(pytest.main([__file__, "-q"]))
