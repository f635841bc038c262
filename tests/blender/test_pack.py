"""blender_scripts/kindred_pack.py in both Blenders: a crowd pack of case1
expanded into one object per individual with shape keys, whose evaluated
mesh equals the individual's own GLB (`kindred run` without --pack) within
1e-5 of the bounding-box diagonal: one part named as a file, and a pack of
several parts (`--part-size 4`) named by its output folder."""
import json
import subprocess

import numpy as np
import pytest

from conftest import REPO, SCRIPTS, accessor, read_glb

KINDRED = REPO / "target" / "release" / "kindred"


@pytest.mark.parametrize("pack", [["--pack"], ["--part-size", "4"]], ids=["one-part", "parts-of-4"])
def test_a_pack_expands_into_shape_keyed_objects_equal_to_the_glbs(blender, tmp_path, pack):
    assert KINDRED.is_file(), "build it: cargo build --release --bin kindred"
    glbs, packed = tmp_path / "glb", tmp_path / "pack"
    for out, extra in ((glbs, []), (packed, pack)):
        subprocess.run([KINDRED, "run", "examples/case1.toml", "-q", "--out", out, *extra],
                       cwd=REPO, check=True)
    parts = sorted((packed / "pack").glob("part-*.glb"))
    if pack == ["--pack"]:
        assert len(parts) == 1
        named = parts[0]
    else:
        assert len(parts) >= 5, parts
        named = packed
    dump = tmp_path / "dump"
    p = blender.run(SCRIPTS / "kindred_pack.py", named,
                    "--dump", dump, "--blend", tmp_path / "crowd.blend", check=True)
    summary = json.loads([l for l in p.stdout.splitlines() if l.startswith("{")][-1])
    manifest = json.loads((packed / "manifest.json").read_text())
    ids = [i["id"] for i in manifest["individuals"]]
    assert summary["objects"] == len(ids) == 19
    assert summary["shape_keys"] > 2 * len(ids), summary  # Basis and the used targets
    worst = 0.0
    for id_ in ids:
        doc, binc = read_glb(glbs / "individuals" / f"{id_}.glb")
        own = np.concatenate([accessor(doc, binc, pr["attributes"]["POSITION"])
                              for pr in doc["meshes"][0]["primitives"]]).astype(np.float64)
        own = np.stack([own[:, 0], -own[:, 2], own[:, 1]], axis=1)  # Blender's Z-up
        got = np.load(dump / f"{id_}.npy").astype(np.float64)
        assert got.shape == own.shape, id_
        diagonal = np.linalg.norm(own.max(axis=0) - own.min(axis=0))
        worst = max(worst, np.linalg.norm(got - own, axis=1).max() / diagonal)
    assert worst <= 1e-5, worst
    assert (tmp_path / "crowd.blend").is_file()


def test_a_folder_without_a_pack_is_refused_by_name(blender, tmp_path):
    p = blender.run(SCRIPTS / "kindred_pack.py", tmp_path)
    assert p.returncode != 0
    assert "holds no pack/part-NNNNN.glb" in p.stdout + p.stderr, p.stderr[-2000:]
