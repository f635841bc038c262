"""scripts/ray_run.py on a local Ray cluster (2 CPUs): 4 shards, one task's
worker killed mid-way and retried by Ray, merged, byte-identical to the
unsharded `kindred run`. Needs `ray` in .venv (requirements-dev.txt) and
target/release/kindred (scripts/test.sh builds it); a missing one is a
failure, not a skip.
"""
import json
import os
import signal
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
KINDRED = REPO / "target" / "release" / "kindred"


def files(root):
    out = {}
    for dirpath, _, names in os.walk(root):
        for name in names:
            path = Path(dirpath) / name
            out[str(path.relative_to(root))] = path.read_bytes()
    return out


def sharded_on_ray(tmp_path, extra):
    assert KINDRED.is_file(), "build it: cargo build --release --bin kindred"
    full = tmp_path / "full"
    subprocess.run([KINDRED, "run", "examples/case2.toml", "-q", "--out", full, *extra],
                   cwd=REPO, check=True)
    ray_out = tmp_path / "ray"
    done = subprocess.run(
        [sys.executable, "scripts/ray_run.py", "examples/case2.toml", "--out", ray_out,
         "--shards", "4", "--kill-shard", "1", "--num-cpus", "2", "--kindred", KINDRED, *extra],
        cwd=REPO, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout.strip().splitlines()[-1])
    # The killed shard ran twice (its first worker died), the others once.
    assert summary["attempts"] == {"0": 1, "1": 2, "2": 1, "3": 1}, summary
    assert summary["killed_by_signal"] == signal.SIGXFSZ, "the first attempt must die mid-write: %s" % summary
    a, b = files(full), files(ray_out)
    assert sorted(a) == sorted(b)
    for name in a:
        assert a[name] == b[name], f"{name} differs"
    return a


def test_ray_shards_with_a_killed_task_merge_to_the_unsharded_run(tmp_path):
    assert len(sharded_on_ray(tmp_path, [])) > 20


def test_ray_shards_of_a_pack_merge_to_the_unsharded_pack(tmp_path):
    # Parts of at most 6 individuals: every one of the 4 shards writes parts.
    output = sharded_on_ray(tmp_path, ["--part-size", "6"])
    parts = [name for name in output if name.startswith("pack/part-")]
    assert len(parts) >= 4, parts
