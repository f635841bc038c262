"""blender_scripts/kindred_pack.py in both Blenders: a crowd pack of case1
expanded into one object per individual with shape keys, whose evaluated
mesh equals the individual's own GLB (`kindred run` without --pack) within
1e-5 of the bounding-box diagonal."""
import json
import subprocess

import numpy as np

from conftest import REPO, SCRIPTS, accessor, read_glb

KINDRED = REPO / "target" / "release" / "kindred"


def test_a_pack_expands_into_shape_keyed_objects_equal_to_the_glbs(blender, tmp_path):
    assert KINDRED.is_file(), "build it: cargo build --release --bin kindred"
    glbs, packed = tmp_path / "glb", tmp_path / "pack"
    for out, extra in ((glbs, []), (packed, ["--pack"])):
        subprocess.run([KINDRED, "run", "examples/case1.toml", "-q", "--out", out, *extra],
                       cwd=REPO, check=True)
    dump = tmp_path / "dump"
    p = blender.run(SCRIPTS / "kindred_pack.py", packed / "pack" / "part-00000.glb",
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
