"""Shared fixtures for the Blender script tests.

Every test runs in BOTH Blenders, as subprocesses:
  * "blender-3.4": Debian's `blender --background --factory-startup
    --python-exit-code 1 --python SCRIPT -- ARGS`
  * "bpy-5.0":     `.venv/bin/python SCRIPT ARGS` (PyPI bpy 5.0.1)
A missing Blender or venv is a failure (never a skip): run scripts/setup.sh.
"""
import json
import os
import shutil
import struct
import subprocess
import sys
import zlib
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
SCRIPTS = REPO / "blender_scripts"
sys.path.insert(0, str(SCRIPTS))
import kindred_common as kc  # noqa: E402  (the scripts' bpy-free helpers)
HERE = Path(__file__).resolve().parent
VENV_PY = REPO / ".venv" / "bin" / "python"
SETUP_HINT = "run scripts/setup.sh (installs Debian's blender 3.4 and .venv with bpy==5.0.1)"

BLENDERS = ["blender-3.4", "bpy-5.0"]
EXAMPLE_LINEAGES = ["case1", "case2"]


class Blender:
    """Runs a bpy script in one of the two Blenders."""

    def __init__(self, kind):
        self.kind = kind

    def command(self, script, args):
        script = str(script)
        args = [str(a) for a in args]
        if self.kind == "blender-3.4":
            return ["blender", "--background", "--factory-startup", "--python-exit-code", "1",
                    "--python", script, "--"] + args
        return [str(VENV_PY), script] + args

    def command_with_blend(self, blend, script, args):
        """Script run on an opened .blend (Blender: FILE.blend before --python)."""
        if self.kind == "blender-3.4":
            return ["blender", "--background", str(blend), "--python-exit-code", "1",
                    "--python", str(script), "--"] + [str(a) for a in args]
        return [str(VENV_PY), str(script), "--blend", str(blend)] + [str(a) for a in args]

    def run(self, script, *args, timeout=900, check=False, cwd=None, env=None):
        return self._run(self.command(script, args), timeout, check, cwd, env)

    def run_on_blend(self, blend, script, *args, timeout=900, check=False):
        return self._run(self.command_with_blend(blend, script, args), timeout, check, None)

    def _run(self, cmd, timeout, check, cwd, extra_env=None):
        env = dict(os.environ)
        env.pop("PYTHONPATH", None)
        env.update(extra_env or {})
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout,
                           cwd=cwd or str(REPO), env=env, stdin=subprocess.DEVNULL)
        if check and p.returncode != 0:
            pytest.fail("%s failed (exit %d)\n--- cmd: %s\n--- stdout (tail):\n%s\n--- stderr (tail):\n%s"
                        % (self.kind, p.returncode, " ".join(cmd), p.stdout[-4000:], p.stderr[-4000:]))
        return p

    def inspect(self, blend, out_json):
        self.run(HERE / "inspect_blend.py", blend, out_json, check=True)
        with open(out_json) as f:
            return json.load(f)


_checked = {}


def require(kind):
    if kind in _checked:
        if _checked[kind] is not True:
            pytest.fail(_checked[kind])
        return
    msg = True
    if kind == "blender-3.4":
        exe = shutil.which("blender")
        if exe is None:
            msg = "Debian's `blender` is not on PATH: " + SETUP_HINT
        else:
            p = subprocess.run([exe, "--background", "--factory-startup", "--version"],
                               capture_output=True, text=True, timeout=120)
            if p.returncode != 0 or "Blender" not in p.stdout:
                msg = "`blender --version` failed: %s\n%s" % (SETUP_HINT, p.stderr[-2000:])
    else:
        if not VENV_PY.exists():
            msg = "%s does not exist: %s" % (VENV_PY, SETUP_HINT)
        else:
            p = subprocess.run([str(VENV_PY), "-c", "import bpy; print(bpy.app.version_string)"],
                               capture_output=True, text=True, timeout=300)
            if p.returncode != 0:
                msg = "`import bpy` fails in %s: %s\n%s" % (VENV_PY, SETUP_HINT, p.stderr[-2000:])
    _checked[kind] = msg
    if msg is not True:
        pytest.fail(msg)


@pytest.fixture(scope="session", params=BLENDERS)
def blender(request):
    require(request.param)
    return Blender(request.param)


@pytest.fixture(scope="session")
def bpy50():
    """The venv bpy, used to make test inputs whatever Blender is under test."""
    require("bpy-5.0")
    return Blender("bpy-5.0")


# --------------------------------------------------------------------------
# Lineage inputs


@pytest.fixture(scope="session")
def synthetic_lineage(tmp_path_factory, bpy50):
    """A small manifest + GLBs made by Blender itself (no Rust needed)."""
    out = tmp_path_factory.mktemp("synthetic")
    bpy50.run(HERE / "make_synthetic.py", out, check=True)
    assert (out / "manifest.json").is_file()
    return out


@pytest.fixture(scope="session")
def founders_lineage(tmp_path_factory):
    """A hand-written manifest over the real founder GLBs in examples/founders/
    (MakeHuman meshes exported by Blender): real meshes, no Rust needed."""
    src = REPO / "examples" / "founders"
    glbs = sorted(src.glob("*.glb"))
    if len(glbs) < 4:
        pytest.fail("%s holds fewer than 4 GLBs" % src)
    out = tmp_path_factory.mktemp("founders")
    (out / "individuals").mkdir()
    glbs = glbs[:7]
    ids = ["p%d_%s" % (i, g.stem) for i, g in enumerate(glbs)]
    for iid, g in zip(ids, glbs):
        shutil.copy(g, out / "individuals" / (iid + ".glb"))
    # gen 0: two couples; gen 1: a child of each couple, married; gen 2: their child
    spec = [  # index: (sex, generation, father, mother, layout)
        ("male", 0, None, None, [0.0, 0.0]), ("female", 0, None, None, [1.0, 0.0]),
        ("male", 0, None, None, [3.0, 0.0]), ("female", 0, None, None, [4.0, 0.0]),
        ("male", 1, 0, 1, [0.5, 1.0]), ("female", 1, 2, 3, [1.5, 1.0]),
        ("female", 2, 4, 5, [1.0, 2.0]),
    ][:len(ids)]
    inds = []
    for i, (sex, gen, f, m, lay) in enumerate(spec):
        inds.append({"id": ids[i], "sex": sex, "generation": gen, "founder": f is None,
                     "father": ids[f] if f is not None else None,
                     "mother": ids[m] if m is not None else None,
                     "mesh": "individuals/%s.glb" % ids[i], "layout": lay,
                     "genotype": {"sex": ["X", "Y" if sex == "male" else "X"]},
                     "phenotype": {"skin": {"dominant_alleles": 1, "color": "#8d5524"}}})
    couples = {}
    for ind in inds:
        if ind["father"]:
            couples.setdefault((ind["father"], ind["mother"]), []).append(ind["id"])
    manifest = {"format": "kindred.manifest", "version": 1, "lineage": "founders", "seed": 1,
                "individuals": inds,
                "couples": [{"father": f, "mother": m, "children": c} for (f, m), c in couples.items()]}
    (out / "manifest.json").write_text(json.dumps(manifest, indent=1))
    return out


@pytest.fixture(scope="session")
def kindred_bin():
    """Build the kindred binary (release) once per session."""
    if not (REPO / "Cargo.toml").is_file():
        pytest.fail("Cargo.toml not found in %s: the Rust side is not there yet" % REPO)
    cargo = shutil.which("cargo") or str(Path.home() / ".cargo" / "bin" / "cargo")
    p = subprocess.run([cargo, "build", "--release", "--bin", "kindred"], cwd=str(REPO),
                       capture_output=True, text=True, timeout=3600)
    if p.returncode != 0:
        pytest.fail("cargo build --release failed:\n" + p.stderr[-4000:])
    exe = REPO / "target" / "release" / "kindred"
    if not exe.is_file():
        pytest.fail("%s was not built" % exe)
    return exe


_rust_runs = {}


def rust_lineage(name, request, tmp_path_factory):
    """Run `kindred run examples/<name>.toml --out <tmp>` (once per session)."""
    if name in _rust_runs:
        return _rust_runs[name]
    toml = REPO / "examples" / f"{name}.toml"
    if not toml.is_file():
        pytest.fail("%s not found: the example lineage is not written yet" % toml)
    kindred_bin = request.getfixturevalue("kindred_bin")
    out = tmp_path_factory.mktemp("kindred-" + name)
    p = subprocess.run([str(kindred_bin), "run", str(toml), "--out", str(out)], cwd=str(REPO),
                       capture_output=True, text=True, timeout=1800, stdin=subprocess.DEVNULL)
    if p.returncode != 0:
        pytest.fail("kindred run %s failed (exit %d):\n%s" % (toml, p.returncode, p.stderr[-4000:]))
    if not (out / "manifest.json").is_file():
        pytest.fail("kindred run %s wrote no manifest.json in %s" % (toml, out))
    _rust_runs[name] = out
    return out


# --------------------------------------------------------------------------
# GLB and PNG readers (pure Python + numpy)


def read_glb(path):
    """(JSON document, BIN chunk) of a GLB (kindred_common's reader)."""
    return kc.read_glb(str(path))


accessor = kc.accessor


def glb_vertex_count(path):
    """Sum of the POSITION accessor counts of every primitive of every mesh."""
    return kc.glb_vertex_count(read_glb(path)[0])


def read_png(path):
    """Decode an 8/16-bit greyscale/RGB/RGBA non-interlaced PNG into an HxWxC array."""
    data = Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "%s: not a PNG" % path
    off, idat, ihdr = 8, [], None
    while off < len(data):
        ln, typ = struct.unpack_from(">I4s", data, off)
        body = data[off + 8: off + 8 + ln]
        if typ == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif typ == b"IDAT":
            idat.append(body)
        elif typ == b"IEND":
            break
        off += 12 + ln
    w, h, depth, ctype, _c, _f, interlace = ihdr
    assert interlace == 0 and depth in (8, 16) and ctype in (0, 2, 4, 6), "unsupported PNG %r" % (ihdr,)
    ch = {0: 1, 2: 3, 4: 2, 6: 4}[ctype]
    bpp = ch * depth // 8
    raw = zlib.decompress(b"".join(idat))
    stride = w * bpp
    rows = []
    prev = bytearray(stride)
    pos = 0
    for y in range(h):
        ft = raw[pos]
        cur = bytearray(raw[pos + 1: pos + 1 + stride])
        pos += 1 + stride
        if ft == 1:
            for i in range(bpp, stride):
                cur[i] = (cur[i] + cur[i - bpp]) & 255
        elif ft == 2:
            for i in range(stride):
                cur[i] = (cur[i] + prev[i]) & 255
        elif ft == 3:
            for i in range(stride):
                a = cur[i - bpp] if i >= bpp else 0
                cur[i] = (cur[i] + ((a + prev[i]) >> 1)) & 255
        elif ft == 4:
            for i in range(stride):
                if i >= bpp:
                    a, c = cur[i - bpp], prev[i - bpp]
                else:
                    a = c = 0
                b = prev[i]
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                pr = a if (pa <= pb and pa <= pc) else (b if pb <= pc else c)
                cur[i] = (cur[i] + pr) & 255
        rows.append(bytes(cur))
        prev = cur
    px = np.frombuffer(b"".join(rows), dtype=np.uint8).reshape(h, stride)
    if depth == 16:
        px = px.reshape(h, w * ch, 2)
        return (px[..., 0].astype(np.uint16) << 8 | px[..., 1]).reshape(h, w, ch)
    return px.reshape(h, w, ch)
