"""Kindred add-on: the parts that need no bpy.

* finding the kindred binary (preferences, else PATH) with a clear message;
* Job: one kindred subprocess whose output is read by a thread, polled from a
  Blender timer so the UI never waits on it;
* preview lineages: the lineage's own TOML with N new children of a pair
  added, in a temporary folder that links to the lineage's folder;
* reading `kindred inspect` output and the zones of a regions TOML.
"""

import collections
import os
import re
import secrets
import shutil
import subprocess
import sys
import tempfile
import threading
import time


class AddonError(Exception):
    """A message for the artist (shown in Blender's status bar and panel)."""


MISSING_BINARY = ("the kindred program was not found: set its path in Edit > Preferences > Add-ons > "
                  "Kindred > kindred binary, or put `kindred` on PATH (build it with `cargo build --release`; "
                  "it is target/release/kindred)")


def find_kindred(preferred=""):
    """The kindred executable: the preferences' path if set, else `kindred`
    on PATH; AddonError naming what is wrong otherwise."""
    preferred = (preferred or "").strip()
    if preferred:
        path = os.path.abspath(os.path.expanduser(preferred))
        if not os.path.isfile(path):
            raise AddonError("kindred binary %s (add-on preferences) does not exist; fix the path or clear it "
                             "to use `kindred` from PATH" % path)
        if not os.access(path, os.X_OK):
            raise AddonError("kindred binary %s (add-on preferences) is not executable" % path)
        return path
    found = shutil.which("kindred")
    if not found:
        raise AddonError(MISSING_BINARY)
    return found


def clean_env():
    """The environment for kindred: without Python variables of the Blender
    session, which must not leak into the Blender kindred may start."""
    env = dict(os.environ)
    for k in ("PYTHONPATH", "PYTHONHOME", "PYTHONSTARTUP"):
        env.pop(k, None)
    return env


class Job:
    """A kindred subprocess: started at once, its merged output collected by a
    reader thread, never waited for on the caller's thread."""

    def __init__(self, argv, what, cwd=None):
        self.argv = [str(a) for a in argv]
        self.what = what
        self.started = time.time()
        self.lines = collections.deque(maxlen=400)
        try:
            self.proc = subprocess.Popen(self.argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                         stdin=subprocess.DEVNULL, cwd=cwd, env=clean_env(),
                                         text=True, errors="replace", bufsize=1)
        except OSError as e:
            raise AddonError("cannot start %s: %s" % (self.argv[0], e.strerror or e))
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self):
        for line in self.proc.stdout:
            # kindred's progress bar redraws with carriage returns
            for part in line.replace("\r", "\n").split("\n"):
                if part.strip():
                    self.lines.append(part.rstrip())
        self.proc.stdout.close()

    def poll(self):
        """None while running, else the exit code (after all output is read)."""
        code = self.proc.poll()
        if code is None:
            return None
        self.reader.join(timeout=5)
        return code

    def last_line(self):
        return self.lines[-1] if self.lines else ""

    def elapsed(self):
        return time.time() - self.started

    def output(self):
        return "\n".join(self.lines)

    def cancel(self):
        if self.proc.poll() is None:
            self.proc.terminate()

    def failure(self, code):
        """A one-paragraph message for a failed run: the exit code and the last
        lines kindred printed (its errors name the file and field)."""
        tail = [l for l in self.lines if l.strip()][-6:]
        return "%s failed (exit %d): %s" % (self.what, code, " | ".join(tail) or "no output")


def run_quick(argv, what, timeout=120):
    """Run a short kindred command to completion (init, inspect)."""
    try:
        p = subprocess.run([str(a) for a in argv], capture_output=True, text=True, errors="replace",
                           stdin=subprocess.DEVNULL, env=clean_env(), timeout=timeout)
    except OSError as e:
        raise AddonError("cannot start %s: %s" % (argv[0], e.strerror or e))
    except subprocess.TimeoutExpired:
        raise AddonError("%s did not finish within %d s" % (what, timeout))
    return p


def default_out_dir(lineage):
    """Where the add-on breeds a lineage: out/<lineage file stem> beside it."""
    lineage = os.path.abspath(lineage)
    stem = os.path.splitext(os.path.basename(lineage))[0]
    return os.path.join(os.path.dirname(lineage), "out", stem)


def init_lineage(kindred, drop_dir, lineage):
    """`kindred init DROP_DIR --out LINEAGE`; the message of a kindred that has
    no init command says so."""
    p = run_quick([kindred, "init", drop_dir, "--out", lineage], "kindred init")
    if p.returncode != 0:
        text = (p.stderr or p.stdout).strip()
        if "unrecognized subcommand" in text and "init" in text:
            raise AddonError("this kindred (%s) has no `init` command yet: update kindred, or pick a lineage "
                             "TOML you wrote" % kindred)
        raise AddonError("kindred init failed (exit %d): %s" % (p.returncode, text.splitlines()[-1] if text
                                                                 else "no output"))
    if not os.path.isfile(lineage):
        raise AddonError("kindred init wrote no %s" % lineage)
    return p.stdout


# --------------------------------------------------------------------------
# Preview children


COUPLE_HEADER = re.compile(r"^\s*\[\[\s*couple\s*\]\]\s*(#.*)?$")
TABLE_HEADER = re.compile(r"^\s*\[")
KEY_VALUE = re.compile(r'^\s*(father|mother)\s*=\s*"([^"]*)"')
CHILDREN_KEY = re.compile(r"^(\s*children\s*=\s*\[)")


def preview_ids(n, nonce=None):
    """N child ids never used before: the children's meioses are drawn from
    the seed and their ids, so new ids give fresh meioses (and nobody else in
    the lineage changes)."""
    nonce = nonce or secrets.token_hex(3)
    return ["preview_%s_%d" % (nonce, k + 1) for k in range(n)]


def add_children(text, father, mother, ids):
    """The lineage TOML `text` with children `ids` of (father, mother) added:
    into that couple's `children = [` when the couple exists (a couple may be
    listed once), else as a new [[couple]] at the end."""
    entries = "".join('{ id = "%s" }, ' % i for i in ids)
    lines = text.splitlines(True)
    start = None
    blocks = []
    for n, line in enumerate(lines):
        if TABLE_HEADER.match(line):
            if start is not None:
                blocks.append((start, n))
                start = None
            if COUPLE_HEADER.match(line):
                start = n
    if start is not None:
        blocks.append((start, len(lines)))
    for a, b in blocks:
        vals = {}
        for line in lines[a:b]:
            m = KEY_VALUE.match(line)
            if m:
                vals[m.group(1)] = m.group(2)
        if vals.get("father") == father and vals.get("mother") == mother:
            for n in range(a, b):
                m = CHILDREN_KEY.match(lines[n])
                if m:
                    lines[n] = m.group(1) + entries + lines[n][m.end():]
                    return "".join(lines)
            lines.insert(a + 1, "children = [%s]\n" % entries.rstrip(", "))
            return "".join(lines)
    tail = "" if text.endswith("\n") else "\n"
    return text + tail + '\n[[couple]]\nfather = "%s"\nmother = "%s"\nchildren = [%s]\n' % (
        father, mother, entries.rstrip(", "))


def preview_lineage(lineage, father, mother, n, nonce=None):
    """A temporary folder holding preview.toml (the lineage plus N new
    children of the pair) and links to every entry of the lineage's folder, so
    its relative paths resolve as before; nothing is written beside the
    lineage. Returns (folder, toml path, child ids)."""
    lineage = os.path.abspath(lineage)
    src = os.path.dirname(lineage)
    with open(lineage, encoding="utf-8") as f:
        text = f.read()
    ids = preview_ids(n, nonce)
    tmp = tempfile.mkdtemp(prefix="kindred-preview-")
    for name in os.listdir(src):
        if name in ("out",) or name.startswith(".kindred"):
            continue
        os.symlink(os.path.join(src, name), os.path.join(tmp, name))
    path = os.path.join(tmp, ".preview.toml")  # hidden: no watcher takes it for a lineage
    with open(path, "w", encoding="utf-8") as f:
        f.write(add_children(text, father, mother, ids))
    return tmp, path, ids


# --------------------------------------------------------------------------
# kindred inspect


def parse_inspect(text):
    """`kindred inspect` text -> {"title", "genes": [(gene, paternal, maternal,
    expressed)], "traits": [line], "hidden": [line]}."""
    out = {"title": "", "genes": [], "traits": [], "hidden": []}
    section = None
    for line in text.splitlines():
        if not line.strip():
            continue
        if not out["title"]:
            out["title"] = line.strip()
            continue
        s = line.strip()
        if s.startswith("gene ") and "paternal allele" in s:
            section = "genes"
            continue
        if s == "traits":
            section = "traits"
            continue
        if s == "carries hidden":
            section = "hidden"
            continue
        if section == "genes":
            cols = re.split(r"\s{2,}", s)
            if len(cols) == 4:
                out["genes"].append(tuple(cols))
        elif section in ("traits", "hidden"):
            out[section].append(s)
    return out


def manifest_view(ind):
    """What the manifest alone says of an individual: per gene (paternal,
    maternal, expressed, hidden). Shape alleles are named by their founder of
    origin; colour alleles by their letter."""
    geno = ind.get("genotype", {}) or {}
    pheno = ind.get("phenotype", {}) or {}
    rows = []
    for gene, pair in geno.items():
        pat, mat = (list(pair) + ["", ""])[:2]
        ph = pheno.get(gene)
        if isinstance(ph, dict) and ph and all(isinstance(v, (int, float)) for v in ph.values()):
            expressed = "+".join(sorted(ph))
            hidden = sorted({a for a in (pat, mat) if a not in ph})
        else:
            expressed, hidden = "", []
        rows.append((gene, pat, mat, expressed, hidden))
    return rows


# --------------------------------------------------------------------------
# Zones


def load_toml(path):
    try:
        import tomllib
    except ImportError:  # Python < 3.11 (Blender before 4.2)
        try:
            import tomli as tomllib
        except ImportError:
            raise AddonError("reading zones needs Python 3.11's tomllib (Blender 4.2+); this Blender runs "
                             "Python %d.%d" % sys.version_info[:2])
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except OSError as e:
        raise AddonError("%s: cannot read: %s" % (path, e.strerror or e))
    except tomllib.TOMLDecodeError as e:
        raise AddonError("%s: invalid TOML: %s" % (path, e))


def gene_zone(lineage, gene):
    """(landmark vertex indices, radius) of `gene` in the regions file the
    lineage's [mesh] names (landmark zones with the linear falloff
    (R - d) / R, docs/expression.md)."""
    lineage = os.path.abspath(lineage)
    doc = load_toml(lineage)
    regions = doc.get("mesh", {}).get("regions")
    where = lineage
    if isinstance(regions, str):
        where = os.path.join(os.path.dirname(lineage), regions)
        table = load_toml(where).get("region", {})
    else:
        table = doc.get("region", {})
    zone = table.get(gene)
    if zone is None:
        raise AddonError("%s: no region for gene %r (genes with regions: %s)"
                         % (where, gene, ", ".join(sorted(table)) or "none"))
    if zone.get("rest"):
        raise AddonError("%s: %r is the rest zone (everything the other zones leave)" % (where, gene))
    marks = zone.get("landmarks")
    radius = zone.get("radius")
    if not marks or not isinstance(radius, (int, float)):
        raise AddonError("%s: region.%s has no landmarks and radius (weight-map zones are not shown yet)"
                         % (where, gene))
    verts = []
    for m in marks:
        v = m.get("vertex") if isinstance(m, dict) else None
        if not isinstance(v, int):
            raise AddonError("%s: region.%s: a landmark without a vertex index" % (where, gene))
        verts.append(v)
    return verts, float(radius)


def zone_weights(co, landmarks, radius):
    """Per vertex the zone weight max over landmarks of (R - d) / R, clipped
    at 0; `co` is a flat [x, y, z, ...] list."""
    n = len(co) // 3
    for v in landmarks:
        if not 0 <= v < n:
            raise AddonError("landmark vertex %d is outside this mesh (%d vertices)" % (v, n))
    centres = [co[3 * v:3 * v + 3] for v in landmarks]
    r2 = radius * radius
    w = [0.0] * n
    for i in range(n):
        x, y, z = co[3 * i], co[3 * i + 1], co[3 * i + 2]
        best = 0.0
        for cx, cy, cz in centres:
            d2 = (x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2
            if d2 < r2:
                best = max(best, (radius - d2 ** 0.5) / radius)
        w[i] = best
    return w


def file_sha1(path):
    import hashlib
    h = hashlib.sha1()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()
