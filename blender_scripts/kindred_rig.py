"""kindred_rig.py - rigged individuals without bpy: what a kindred GLB holds
for posing (its skin's joints, its clips and their times, its face units),
the tree script's --pose and --expression options, and checking them against
a run's output before anything is imported.

The Blender side (importing an individual as an armature with its skinned
mesh, posing it, its head for portraits) is kindred_rig_bpy.py; this module
imports no bpy and loads in any Python (the pytest suite tests it directly).
"""

import difflib
import math
import os

try:  # inside the kindred add-on package
    from . import kindred_common as kc
except ImportError:  # a script beside kindred_common.py (its folder is on sys.path)
    import kindred_common as kc


class RigError(Exception):
    """A bad --pose or --expression, reported as one line (exit code 1)."""


# --------------------------------------------------------------------------
# What a GLB holds


def glb_json(path):
    """The JSON document of a GLB, reading only its header and JSON chunk."""
    import json
    import struct
    try:
        with open(path, "rb") as f:
            head = f.read(20)
            if len(head) < 20 or head[:4] != kc.GLB_MAGIC:
                raise kc.GlbError("%s: not a GLB file (no glTF binary header)" % path)
            clen, ctype = struct.unpack_from("<II", head, 12)
            chunk = f.read(clen)
    except OSError as e:
        raise kc.GlbError("%s: cannot read GLB: %s" % (path, e.strerror or e))
    if ctype != kc.CHUNK_JSON or len(chunk) != clen:
        raise kc.GlbError("%s: truncated GLB or no JSON chunk first" % path)
    try:
        return json.loads(chunk.decode("utf-8"))
    except ValueError as e:
        raise kc.GlbError("%s: the JSON chunk is not valid JSON: %s" % (path, e))


class GlbRig:
    """The rig of one GLB, from its JSON: `joints` (the first skin's joint
    names, in order; empty without a skin), `clips` {name: (first s, last s)}
    (each animation's times, from its samplers' input accessors), `targets`
    (the skinned mesh's morph target names, `extras.targetNames`) and
    `weights` {name: default weight} (the node's `weights`, else the
    mesh's, else 0)."""

    def __init__(self, doc):
        nodes = doc.get("nodes") or []
        skins = doc.get("skins") or []
        self.joints = [nodes[j].get("name", "joint %d" % j) for j in skins[0].get("joints", [])] if skins else []
        skinned = [n for n in nodes if "skin" in n and "mesh" in n]
        meshes = doc.get("meshes") or []
        mesh = skinned[0]["mesh"] if skinned else 0
        extras = (meshes[mesh].get("extras") or {}) if mesh < len(meshes) else {}
        self.targets = [str(t) for t in extras.get("targetNames") or []]
        w = (skinned[0].get("weights") if skinned else None) or \
            (meshes[mesh].get("weights") if mesh < len(meshes) else None) or []
        self.weights = {t: float(w[k]) if k < len(w) else 0.0 for k, t in enumerate(self.targets)}
        self.clips = {}
        accessors = doc.get("accessors") or []
        for k, anim in enumerate(doc.get("animations") or []):
            times = [accessors[s["input"]] for s in anim.get("samplers", [])]
            lo = [float(a["min"][0]) for a in times if a.get("min")]
            hi = [float(a["max"][0]) for a in times if a.get("max")]
            self.clips[anim.get("name") or "Animation_%d" % k] = (min(lo, default=0.0), max(hi, default=0.0))

    @property
    def rigged(self):
        return bool(self.joints)


def glb_rig(path):
    """The GlbRig of a GLB file (kc.GlbError when it is not one)."""
    return GlbRig(glb_json(path))


def bind_joints(doc, binchunk):
    """{joint name: glTF position} of the first skin's bind pose: the
    translation of each inverse bind matrix's inverse (the skinned mesh
    node has no transform in kindred's files), in glTF coordinates (Y up)."""
    import numpy as np
    skin = doc["skins"][0]
    ibm = kc.accessor(doc, binchunk, skin["inverseBindMatrices"]).reshape(-1, 4, 4)
    out = {}
    for j, m in zip(skin["joints"], ibm):
        world = np.linalg.inv(m.astype(np.float64).T)  # glTF matrices are column-major
        out[doc["nodes"][j].get("name", "joint %d" % j)] = world[:3, 3]
    return out


# --------------------------------------------------------------------------
# Options


def pose_arg(text):
    """--pose CLIP[@SECONDS] -> (clip, seconds or None)."""
    import argparse
    clip, _, at = text.partition("@")
    clip = clip.strip()
    if not clip:
        raise argparse.ArgumentTypeError("expected CLIP or CLIP@SECONDS (e.g. wave or wave@0.5), found %r" % text)
    if not at:
        return clip, None
    try:
        seconds = float(at)
    except ValueError:
        seconds = math.nan
    if not math.isfinite(seconds) or seconds < 0:
        raise argparse.ArgumentTypeError("%r: the time after @ must be seconds >= 0 (e.g. wave@0.5)" % text)
    return clip, seconds


def expression_arg(text):
    """--expression NAME=WEIGHT[,NAME=WEIGHT...] -> [(name, weight)], in order."""
    import argparse
    out = []
    for item in text.split(","):
        name, eq, value = item.partition("=")
        name = name.strip()
        try:
            weight = float(value) if eq else math.nan
        except ValueError:
            weight = math.nan
        if not name or not math.isfinite(weight):
            raise argparse.ArgumentTypeError(
                "expected NAME=WEIGHT[,NAME=WEIGHT...] (e.g. jawOpen=1,eyeBlinkLeft=0.5), found %r" % item.strip())
        if any(n == name for n, _ in out):
            raise argparse.ArgumentTypeError("shape key %r is given twice" % name)
        out.append((name, weight))
    return out


def add_arguments(parser):
    """The tree script's options for rigged individuals."""
    g = parser.add_argument_group("rigged individuals (applied before --render, --portraits and --contact-sheet)")
    g.add_argument("--pose", type=pose_arg, metavar="CLIP[@SECONDS]",
                   help="pose every rigged individual with this clip at this time (default: the clip's middle)")
    g.add_argument("--expression", type=expression_arg, metavar="NAME=WEIGHT[,...]",
                   help="set these shape keys (face units such as jawOpen) on every individual")


class Plan:
    """What to apply once the tree is in: `clip` (or None), `seconds` {id:
    time in the clip}, `clips` {id: (first s, last s)}, `expression`
    [(name, weight)], `ids` (the individuals posed or given the expression)."""

    def __init__(self, clip, seconds, clips, expression, ids):
        self.clip, self.seconds, self.clips, self.expression, self.ids = clip, seconds, clips, expression, ids

    def describe(self):
        parts = []
        if self.clip:
            t = sorted(set(round(s, 3) for s in self.seconds.values()))
            parts.append("%s at %s s" % (self.clip, "/".join("%g" % x for x in t)))
        if self.expression:
            parts.append("expression " + ", ".join("%s=%g" % nw for nw in self.expression))
        return "%d individuals: %s" % (len(self.ids), "; ".join(parts))


def _nearest(name, names):
    near = difflib.get_close_matches(name, names, n=3)
    return (" (did you mean %s?)" % " or ".join(near)) if near else ""


def plan(ns, m, manifest_path):
    """Check --pose and --expression against the output's GLBs (their JSON
    only) before anything is imported: a Plan, or None when neither is given.
    RigError names the clip, shape key or time that does not fit, and says
    when the output is not rigged."""
    clip, at = ns.pose if ns.pose else (None, None)
    expression = ns.expression or []
    if clip is None and not expression:
        return None
    flag = " ".join(x for x in ("--pose" if clip else "", "--expression" if expression else "") if x)
    base = os.path.dirname(os.path.abspath(manifest_path))
    packed = [i["id"] for i in m["individuals"] if kc.is_pack_mesh(i["mesh"])]
    if packed:
        raise RigError("%s: %s: the output is a crowd pack, not rigged in the tree (its individuals are "
                       "imported without a skeleton or face units); breed without --pack to pose them"
                       % (manifest_path, flag))
    rigs = {}
    for ind in m["individuals"]:
        path = os.path.normpath(os.path.join(base, ind["mesh"]))
        try:
            rigs[ind["id"]] = (path, glb_rig(path))
        except kc.GlbError as e:
            raise RigError(str(e))
    rigged = [iid for iid, (_, r) in rigs.items() if r.rigged]
    keyed = [iid for iid, (_, r) in rigs.items() if r.targets]
    if not (rigged if clip is not None else keyed):
        raise RigError("%s: %s: the output is not rigged (no individual's GLB has a skin%s); breed rigged "
                       "founders (e.g. examples/case3.toml) to pose them"
                       % (manifest_path, flag, "" if clip is not None else " or morph targets"))
    seconds, clips = {}, {}
    if clip is not None:
        for iid in rigged:
            path, r = rigs[iid]
            if clip not in r.clips:
                raise RigError("%s: --pose: no clip %r in %s (individual %r)%s; its clips: %s"
                               % (manifest_path, clip, path, iid, _nearest(clip, list(r.clips)),
                                  ", ".join(sorted(r.clips)) or "none"))
            t0, t1 = r.clips[clip]
            t = (t0 + t1) / 2 if at is None else at
            if not t0 - 1e-6 <= t <= t1 + 1e-6:
                raise RigError("%s: --pose %s@%g: %s runs from %g to %g s in %s (individual %r)"
                               % (manifest_path, clip, at, clip, t0, t1, path, iid))
            seconds[iid], clips[iid] = min(max(t, t0), t1), (t0, t1)
    ids = rigged if clip is not None else []
    if expression:
        ids = [iid for iid in rigs if iid in keyed or iid in ids]
        for iid in ids:
            path, r = rigs[iid]
            for name, _ in expression:
                if name not in r.targets:
                    raise RigError("%s: --expression: no shape key %r on individual %r (%s)%s; it has %d: %s"
                                   % (manifest_path, name, iid, path, _nearest(name, r.targets), len(r.targets),
                                      ", ".join(r.targets[:8]) + (", ..." if len(r.targets) > 8 else "")))
    return Plan(clip, seconds, clips, expression, ids)


def frame_at(seconds, times, frames):
    """The frame of a clip's action at `seconds`: the importer maps the
    clip's times (first, last) linearly onto the action's frame range."""
    (t0, t1), (f0, f1) = times, frames
    if t1 - t0 <= 1e-9:
        return float(f0)
    return f0 + (seconds - t0) * (f1 - f0) / (t1 - t0)
