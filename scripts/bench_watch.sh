#!/usr/bin/env bash
# Latency of `kindred watch` (SPEC section 9: under 100 ms): from the start of
# a founder save to the updated manifest.json, for the 20-individual MakeHuman
# lineage tests/lineages/watch/family.toml, over SAVES saves (default 20).
#
#   scripts/bench_watch.sh [SAVES] [extra `kindred watch` options...]
#
# Builds the release binary, makes a temporary drop folder (founders from
# examples/founders), starts the daemon, then alternately writes two different
# meshes over one founder (wade: 9 of the 20 individuals change per save) and
# waits for the manifest to be replaced (the output folder is swapped in
# atomically, so a new manifest inode means the new output is in place).
# Prints min / median / max in milliseconds. Needs python3 for the timing.
set -euo pipefail
cd "$(dirname "$0")/.."
saves="${1:-20}"
shift || true
cargo build --release --quiet
bin="$PWD/target/release/kindred"
drop="$(mktemp -d)"
trap 'kill "${pid:-0}" 2>/dev/null || true; wait "${pid:-0}" 2>/dev/null || true; rm -rf "$drop"' EXIT
mkdir -p "$drop/founders" "$drop/makehuman"
cp examples/founders/*.glb "$drop/founders/"
cp examples/makehuman/regions.toml "$drop/makehuman/"
cp tests/lineages/watch/family.toml "$drop/"
"$bin" watch "$drop" "$@" 2>"$drop.log" &
pid=$!
python3 - "$drop" "$saves" <<'PY'
import json, os, statistics, sys, time
drop, saves = sys.argv[1], int(sys.argv[2])
out = os.path.join(drop, "out")
manifest = os.path.join(out, "family", "manifest.json")
status = os.path.join(out, "family.status.json")
def wait(pred, timeout=30.0):
    start = time.perf_counter()
    while not pred():
        if time.perf_counter() - start > timeout:
            sys.exit("timed out; see the daemon's log")
        time.sleep(0.0002)
def ino():
    try:
        return os.stat(manifest).st_ino
    except FileNotFoundError:
        return None
wait(lambda: ino() is not None)
founder = os.path.join(drop, "founders", "wide_chin_male.glb")
meshes = [open(os.path.join(drop, "founders", n), "rb").read()
          for n in ("african_male.glb", "wide_chin_male.glb")]
times, builds = [], []
for k in range(saves):
    time.sleep(0.3)  # separate saves
    before = ino()
    t0 = time.perf_counter()
    with open(founder, "wb") as f:  # in place, like Blender
        f.write(meshes[k % 2])
    wait(lambda: ino() != before)
    times.append((time.perf_counter() - t0) * 1000)
    s = json.load(open(status))
    assert s["state"] == "ok", s
    builds.append(s["seconds"] * 1000)
print(f"kindred watch latency, founder save -> new manifest, {saves} saves, "
      f"20 individuals (9 rewritten per save): "
      f"min {min(times):.1f} ms, median {statistics.median(times):.1f} ms, max {max(times):.1f} ms; "
      f"of which the build itself (status seconds): min {min(builds):.1f}, "
      f"median {statistics.median(builds):.1f}, max {max(builds):.1f} ms")
PY
