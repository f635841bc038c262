"""The real exporter and the real daemon: export_founders.py (in both
Blenders) writes founders into a drop folder, `kindred init` makes a lineage
of them that `kindred check` passes with no warning, and a re-export into the
folder while `kindred watch` runs is built once, with no error."""
import json
import subprocess
import time

import pytest

from conftest import HERE, REPO, SCRIPTS

EXPORT = SCRIPTS / "export_founders.py"
TIMEOUT = 60


@pytest.fixture(scope="session")
def watch_variants(blender, tmp_path_factory):
    d = tmp_path_factory.mktemp("watch-variants-" + blender.kind)
    blend = d / "variants.blend"
    blender.run(HERE / "build_variants.py", blend, d / "expected.json", check=True)
    return blend


def export(blender, blend, drop, *objects):
    p = blender.run_on_blend(blend, EXPORT, "--out", drop, "--objects", *objects)
    assert p.returncode == 0, "exit %d\n%s" % (p.returncode, p.stderr[-3000:])


def status(drop):
    try:
        return json.loads((drop / "out" / "lineage.status.json").read_text())
    except (OSError, ValueError):
        return None


def wait_build(daemon, drop, build, log):
    start = time.monotonic()
    while True:
        s = status(drop)
        if s and s["build"] == build and s["state"] == "ok":
            return
        assert daemon.poll() is None, "kindred watch exited:\n" + log.read_text()
        assert time.monotonic() - start < TIMEOUT, "no ok build %d: %s\n%s" % (build, s, log.read_text())
        time.sleep(0.05)


def test_an_export_into_a_watched_folder_is_one_build(blender, watch_variants, kindred_bin, tmp_path):
    drop = tmp_path / "drop"
    export(blender, watch_variants, drop, "v_a", "v_b", "v_c")
    assert (drop / "founders.json").is_file()

    init = subprocess.run([str(kindred_bin), "init", str(drop)], capture_output=True, text=True,
                          cwd=str(REPO), timeout=120)
    assert init.returncode == 0, init.stderr
    assert "3 founders from founders.json" in init.stdout, init.stdout
    assert "warning" not in init.stdout, init.stdout
    check = subprocess.run([str(kindred_bin), "check", str(drop / "lineage.toml")],
                           capture_output=True, text=True, cwd=str(REPO), timeout=120)
    assert check.returncode == 0 and "warning" not in check.stdout, check.stdout + check.stderr

    log = tmp_path / "watch.log"
    with open(log, "w") as err:
        daemon = subprocess.Popen([str(kindred_bin), "watch", str(drop), "--jobs", "1"],
                                  stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=err)
    try:
        wait_build(daemon, drop, 1, log)
        export(blender, watch_variants, drop, "v_a", "v_b", "v_c")
        wait_build(daemon, drop, 2, log)
        time.sleep(2.0)  # anything more would come within this
        assert status(drop)["build"] == 2, "one build per export:\n" + log.read_text()
        assert "error" not in log.read_text(), log.read_text()
    finally:
        daemon.terminate()
        daemon.wait(timeout=30)
