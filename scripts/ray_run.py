#!/usr/bin/env python3
"""Runs a kindred lineage on a Ray cluster: one task per shard, then a merge.

Usage:
  scripts/ray_run.py LINEAGE --out DIR --shards N [--pack] [--part-size S] [--kindred PATH]
                     [--address ADDR] [--num-cpus C] [--kill-shard K]

Each task runs `kindred run LINEAGE --shard K/N --out DIR.shards/shard-K`
(the shard folders sit beside DIR, on a file system every node shares); when
every task has succeeded the driver runs `kindred merge` of the N folders
into DIR, which is then byte-identical to `kindred run LINEAGE --out DIR`.
A task whose worker dies is retried by Ray (`max_retries`); a shard is
written whole or not at all, so a retry simply writes it again.

--address joins a running cluster (default: start a local one with
--num-cpus CPUs). --kill-shard K is for testing: the first attempt of shard
K starts kindred under a file-size limit smaller than one output file, so
the kernel kills it (SIGXFSZ) in the middle of its first write, then kills
its own worker process, so that Ray retries the task. The driver prints one
JSON line: the attempts per shard, how the killed attempt's kindred ended
(`killed_by_signal`), and the merge's output.
"""

import argparse
import json
import os
import resource
import subprocess
import sys

import ray

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


@ray.remote(max_retries=3)
def shard_task(kindred, lineage, k, n, out, run_args, kill_marker):
    """Writes shard k of n into `out` (`run_args`: the output format flags);
    returns (k, attempt number)."""
    attempts_file = out + ".attempts"
    attempt = 1
    if os.path.exists(attempts_file):
        with open(attempts_file) as f:
            attempt = int(f.read().strip() or "0") + 1
    with open(attempts_file, "w") as f:
        f.write(str(attempt))
    cmd = [kindred, "run", lineage, "--quiet", "--shard", f"{k}/{n}", "--out", out]
    cmd.extend(run_args)
    if kill_marker and not os.path.exists(kill_marker):
        # First attempt of the shard under test: kindred dies mid-write (a
        # timed kill would often come after a small shard had finished),
        # then this worker dies, as a lost node would.
        def limit_file_size():
            resource.setrlimit(resource.RLIMIT_FSIZE, (128 * 1024, resource.RLIM_INFINITY))

        child = subprocess.run(cmd, preexec_fn=limit_file_size, capture_output=True)
        with open(kill_marker, "w") as f:
            f.write(str(-child.returncode if child.returncode < 0 else 0))
        os._exit(1)
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"shard {k}/{n} failed ({done.returncode}): {done.stderr}")
    return k, attempt


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("lineage")
    parser.add_argument("--out", required=True)
    parser.add_argument("--shards", type=int, required=True)
    parser.add_argument("--pack", action="store_true")
    parser.add_argument("--part-size", type=int, default=None,
                        help="at most S individuals per pack part (implies --pack); "
                             "a shard writes whole parts, so give at least as many parts as shards")
    parser.add_argument("--kindred", default=os.path.join(ROOT, "target/release/kindred"))
    parser.add_argument("--address", default=None)
    parser.add_argument("--num-cpus", type=int, default=2)
    parser.add_argument("--kill-shard", type=int, default=None)
    args = parser.parse_args(argv)
    if args.shards < 1:
        parser.error("--shards must be at least 1")
    if args.kill_shard is not None and not 0 <= args.kill_shard < args.shards:
        parser.error("--kill-shard must be a shard index, 0 <= K < N")

    out = os.path.abspath(args.out)
    shard_root = out + ".shards"
    os.makedirs(shard_root, exist_ok=True)
    lineage = os.path.abspath(args.lineage)
    kindred = os.path.abspath(args.kindred)
    if args.address:
        ray.init(address=args.address)
    else:
        ray.init(num_cpus=args.num_cpus, include_dashboard=False)
    dirs = [os.path.join(shard_root, f"shard-{k}") for k in range(args.shards)]
    for d in dirs:
        if os.path.exists(d + ".attempts"):
            os.remove(d + ".attempts")
    kill_marker = None
    if args.kill_shard is not None:
        kill_marker = dirs[args.kill_shard] + ".killed"
        if os.path.exists(kill_marker):
            os.remove(kill_marker)
    run_args = ["--pack"] if args.pack else []
    if args.part_size is not None:
        run_args = ["--part-size", str(args.part_size)]
    tasks = [
        shard_task.remote(
            kindred, lineage, k, args.shards, dirs[k], run_args,
            kill_marker if k == args.kill_shard else None,
        )
        for k in range(args.shards)
    ]
    attempts = dict(ray.get(tasks))
    ray.shutdown()
    merge = subprocess.run(
        [kindred, "merge", "--quiet", "--out", out, *dirs], capture_output=True, text=True
    )
    if merge.returncode != 0:
        raise RuntimeError(f"kindred merge failed ({merge.returncode}): {merge.stderr}")
    summary = {"out": out, "shards": args.shards, "attempts": {str(k): a for k, a in sorted(attempts.items())}}
    if kill_marker:
        with open(kill_marker) as f:
            summary["killed_by_signal"] = int(f.read().strip() or "0")
    print(json.dumps(summary))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
