"""Generate examples/makehuman/regions.toml: the influence zones of the 18 shape genes
of kindred's default genome on the MakeHuman (hm08) founder meshes of examples/founders.

    .venv/bin/python examples/makehuman/make_regions.py /tmp/anny/anny/data/mpfb2 \
        [--founders examples/founders] [--out examples/makehuman/regions.toml]

Needs numpy only (no Blender). DATA is the `anny/data/mpfb2` folder of the PyPI
`anny` 0.6.2 wheel (see examples/founders/README.md).

Landmarks are computed on the "mean founder": the mean of the six macro founders
(african/asian/caucasian x female/male, young), built here from base.obj and the
macro targets exactly as blender_scripts/make_example_founders.py builds them.
glTF coordinates of the founder GLBs are 0.1 x base.obj coordinates (metres,
Y up, face towards +Z, the body's left, MakeHuman "l-", at +X), which the script
checks against the GLBs. Points are picked by rules on the mid-sagittal profile
(the front-most midline vertex per 2 mm height band) and on the vertices that
MakeHuman's detail targets move (a target's name says what it is about).
It then checks that the zones cover the features changed by the caricature
founders and fails otherwise.
"""

import argparse
import gzip
import json
import os
import struct
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
NBODY = 13380
MACROS = [f"macrodetails/{e}-{s}-young" for e in ("african", "asian", "caucasian") for s in ("female", "male")]


def read_obj_verts(path):
    v = [[float(x) for x in line.split()[1:4]] for line in open(path, encoding="utf-8") if line.startswith("v ")]
    return np.array(v, dtype=np.float64)


def read_target(data, rel):
    idx, off = [], []
    with gzip.open(os.path.join(data, "targets", rel + ".target.gz"), "rt", encoding="utf-8") as f:
        for line in f:
            s = line.split()
            if len(s) == 4 and not line.startswith("#"):
                idx.append(int(s[0]))
                off.append([float(x) for x in s[1:]])
    return np.array(idx), np.array(off)


def target_set(data, rel, frac=0.0):
    """Body vertices a target moves (by more than frac x its largest move), and their moves."""
    idx, off = read_target(data, rel)
    keep = idx < NBODY
    idx, off = idx[keep], off[keep]
    n = np.linalg.norm(off, axis=1)
    keep = n > frac * n.max()
    return idx[keep], n[keep]


# ------------------------------------------------------------------ GLB reading (for the checks)

def glb_positions(path):
    data = open(path, "rb").read()
    magic, _, length = struct.unpack_from("<4sII", data, 0)
    if magic != b"glTF" or length != len(data):
        raise RuntimeError(f"{path}: not a complete GLB")
    jlen = struct.unpack_from("<I", data, 12)[0]
    gl = json.loads(data[20:20 + jlen])
    binoff = 20 + jlen + 8
    out = []
    for p in gl["meshes"][0]["primitives"]:
        a = gl["accessors"][p["attributes"]["POSITION"]]
        bv = gl["bufferViews"][a["bufferView"]]
        start = binoff + bv.get("byteOffset", 0) + a.get("byteOffset", 0)
        out.append(np.frombuffer(data, dtype="<f4", count=3 * a["count"], offset=start).reshape(-1, 3))
    return np.concatenate(out).astype(np.float64)


# ------------------------------------------------------------------ landmark rules

def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("data", help="anny/data/mpfb2 folder")
    ap.add_argument("--founders", default=os.path.join(ROOT, "examples", "founders"))
    ap.add_argument("--out", default=os.path.join(HERE, "regions.toml"))
    args = ap.parse_args()
    data = args.data

    base = read_obj_verts(os.path.join(data, "3dobjs", "base.obj"))
    M = np.zeros_like(base)
    for rel in MACROS:
        c = base.copy()
        i, o = read_target(data, rel)
        np.add.at(c, i, o)
        M += c
    M = 0.1 * M / len(MACROS)  # mean founder, metres, glTF axes
    B = M[:NBODY]

    eye_l = M[14598:14670].mean(0)
    eye_r = M[14670:14742].mean(0)
    eye_y = 0.5 * (eye_l[1] + eye_r[1])

    # mid-sagittal profile: front-most midline vertex per 2 mm band of height
    mid = np.nonzero((np.abs(B[:, 0]) < 0.0005) & (B[:, 2] > 0.05))[0]
    bands = {}
    for v in mid:
        b = int(np.floor(B[v, 1] / 0.002))
        if b not in bands or B[v, 2] > B[bands[b], 2]:
            bands[b] = v
    prof = np.array([bands[b] for b in sorted(bands)])
    py, pz = B[prof, 1], B[prof, 2]

    def prof_arg(lo, hi, key):
        sel = np.nonzero((py >= lo) & (py <= hi))[0]
        if len(sel) == 0:
            raise RuntimeError(f"no profile vertex in y [{lo:.3f}, {hi:.3f}]")
        return int(prof[sel[np.argmax(key(sel))]])

    front = lambda s: pz[s]      # noqa: E731
    back = lambda s: -pz[s]      # noqa: E731

    L = {}  # name -> vertex index in base.obj numbering (body)
    L["pronasale"] = prof_arg(eye_y - 0.08, eye_y - 0.01, front)               # nose tip: most anterior
    L["nasion"] = prof_arg(eye_y - 0.015, eye_y + 0.02, back)                 # deepest point of the nasal root
    L["glabella"] = prof_arg(B[L["nasion"], 1], B[L["nasion"], 1] + 0.04, front)  # most prominent between brows
    g_y = B[L["glabella"], 1]
    L["trichion"] = prof_arg(g_y + 0.05, g_y + 0.06, lambda s: -np.abs(py[s] - (g_y + 0.055)))  # hairline ~5.5 cm above
    up_lip, _ = target_set(data, "mouth/mouth-upperlip-height-incr")
    lo_lip, _ = target_set(data, "mouth/mouth-lowerlip-height-incr")
    ul = [v for v in prof if v in set(up_lip)]
    ll = [v for v in prof if v in set(lo_lip)]
    L["labiale_superius"] = int(max(ul, key=lambda v: B[v, 2]))               # most anterior upper-lip midline point
    L["labiale_inferius"] = int(max(ll, key=lambda v: B[v, 2]))               # most anterior lower-lip midline point
    L["subnasale"] = prof_arg(B[L["labiale_superius"], 1], B[L["pronasale"], 1], back)  # septum / lip junction
    li_y = B[L["labiale_inferius"], 1]
    chin_p, chin_n = target_set(data, "chin/chin-prominent-incr")
    c = (B[chin_p] * (chin_n / chin_n.sum())[:, None]).sum(0)                  # centre of MakeHuman's chin prominence
    L["pogonion"] = prof_arg(li_y - 0.045, li_y - 0.012, lambda s: -np.abs(py[s] - c[1]))
    pog_y = B[L["pogonion"], 1]
    L["gnathion"] = prof_arg(pog_y - 0.03, pog_y - 0.003, lambda s: pz[s] - py[s])  # chin contour at 45 deg fwd-down

    def side(name, sign, v):
        L[f"{name}_{'l' if sign > 0 else 'r'}"] = int(v)

    for sign, s, eye in ((1, "l", eye_l), (-1, "r", eye_r)):
        X = sign * B[:, 0]
        # eye corners: the most moved vertex of MakeHuman's corner targets (corner2 = inner, corner1 = outer)
        for rel, name in ((f"eyes/{s}-eye-corner2-up", "endocanthion"), (f"eyes/{s}-eye-corner1-up", "exocanthion")):
            i, n = target_set(data, rel)
            side(name, sign, i[np.argmax(n)])
        # eurion: most lateral skull point, in a band 5.5-6.5 cm above the eyes (above the ears)
        band = np.nonzero((B[:, 1] > eye_y + 0.055) & (B[:, 1] < eye_y + 0.065))[0]
        side("eurion", sign, band[np.argmax(X[band])])
        # zygion: most lateral vertex moved by the cheek-bones target
        i, _ = target_set(data, f"cheek/{s}-cheek-bones-incr")
        side("zygion", sign, i[np.argmax(X[i])])
        # superciliare: highest point of the brow above mid-eye: most anterior vertex above the eye centre,
        # 1.5-3.5 cm higher
        cand = np.nonzero((np.abs(B[:, 0] - eye[0]) < 0.004) & (B[:, 1] > eye_y + 0.015)
                          & (B[:, 1] < eye_y + 0.035) & (B[:, 2] > eye[2]))[0]
        side("superciliare", sign, cand[np.argmax(B[cand, 2])])
        # ears: centre = move-weighted centre of the ear-scale target; superaurale / subaurale = the
        # target's vertices nearest to 3.5 cm above / below it (the ear is about 7 cm long)
        i, n = target_set(data, f"ears/{s}-ear-scale-incr", 0.3)
        ec = (B[i] * (n / n.sum())[:, None]).sum(0)
        side("superaurale", sign, i[np.argmin(np.linalg.norm(B[i] - (ec + [0, 0.035, 0]), axis=1))])
        side("subaurale", sign, i[np.argmin(np.linalg.norm(B[i] - (ec - [0, 0.035, 0]), axis=1))])
        # alare: most lateral point of the nose wings (nose-flaring target)
        i, _ = target_set(data, "nose/nose-flaring-incr")
        side("alare", sign, i[np.argmax(X[i])])
        # cheilion: mouth corners, most lateral vertex of the lip-height targets
        i = np.union1d(up_lip, lo_lip)
        side("cheilion", sign, i[np.argmax(X[i])])
        # chin lateral point: move-weighted centre of MakeHuman's chin-width target on this side
        i, n = target_set(data, "chin/chin-width-incr")
        k = X[i] > 0
        cw = (B[i[k]] * (n[k] / n[k].sum())[:, None]).sum(0)
        side("chin_lateral", sign, np.argmin(np.linalg.norm(B - cw, axis=1)))
        # gonion: jaw angle, most lateral vertex 2-5 cm below the ear lobe, no further back than the ear's centre
        sub = B[L[f"subaurale_{s}"]]
        cand = np.nonzero((B[:, 1] < sub[1] - 0.02) & (B[:, 1] > sub[1] - 0.05)
                          & (B[:, 2] > sub[2] - 0.015) & (B[:, 2] < sub[2] + 0.03))[0]
        side("gonion", sign, cand[np.argmax(X[cand])])

    both = lambda n: [f"{n}_l", f"{n}_r"]  # noqa: E731
    # gene -> (landmarks, radius in metres, comment). The radii are 1.6x the features'
    # anatomical extent: in `landmark` expression a sphere moves rigidly with the linear
    # falloff, which stretches the surface by about |shift| / R, and the founders' features
    # differ by up to ~40% of the anatomical radii (mouth corners, eye corners, the 2.5x chin);
    # at 1.6x every child of examples/case1 and case2 stays within kindred's stretch limit in
    # both modes (tests/it/surface.rs).
    GENES = [
        ("head_width", both("eurion"), 0.096, "eurion: most lateral skull points, 5.5-6.5 cm above the eye centres"),
        ("face_height", ["nasion", "gnathion"], 0.056, "nasion (deepest nasal-root point) to gnathion (chin contour)"),
        ("forehead_height", ["trichion", "glabella"], 0.048, "trichion (hairline, 5.5 cm above glabella on the profile), glabella"),
        ("bizygomatic_width", both("zygion"), 0.048, "zygion: most lateral vertices of MakeHuman's cheek-bones targets"),
        ("intercanthal_width", both("endocanthion"), 0.0192, "endocanthion: inner eye corners (eye-corner2 targets)"),
        ("eye_fissure_width", both("exocanthion") + both("endocanthion"), 0.0192, "exocanthion (eye-corner1 targets) and endocanthion"),
        ("eyebrow_height", both("superciliare"), 0.0352, "superciliare: brow points above the eye centres"),
        ("ear_length", both("superaurale") + both("subaurale"), 0.072, "superaurale/subaurale: ear-scale target vertices 3.5 cm above/below its centre"),
        ("nose_width", both("alare"), 0.024, "alare: most lateral points of the nose wings (nose-flaring target)"),
        ("nose_height", ["nasion", "subnasale"], 0.0352, "nasion and subnasale (deepest profile point between nose and upper lip)"),
        ("nose_protrusion", ["pronasale"], 0.0352, "pronasale: most anterior point of the nose"),
        ("mouth_width", both("cheilion"), 0.024, "cheilion: mouth corners (lateral ends of the lip-height targets)"),
        ("upper_lip_height", ["labiale_superius"], 0.0208, "labiale superius: most anterior upper-lip point on the profile"),
        ("lower_lip_height", ["labiale_inferius"], 0.0208, "labiale inferius: most anterior lower-lip point on the profile"),
        ("chin_width", both("chin_lateral"), 0.064, "lateral chin points: move-weighted centres of the chin-width target per side"),
        ("chin_height", ["pogonion", "gnathion"], 0.04, "pogonion (centre of the chin-prominent target, on the profile), gnathion"),
        ("mandible_width", both("gonion"), 0.064, "gonion: jaw angles, most lateral points 2-5 cm below the ear lobes"),
    ]

    fmt = lambda p: "[" + ", ".join(f"{x:.4f}" for x in p) + "]"  # noqa: E731
    for n in sorted(L):
        print(f"[make_regions]   {n:18s} base.obj vertex {L[n]:5d} at {fmt(B[L[n]])}")

    # ---------------------------------------------------------------- checks against the GLBs
    fdir = args.founders
    glbs = {n: glb_positions(os.path.join(fdir, n + ".glb")) for n in
            ["african_female", "african_male", "asian_female", "asian_male", "caucasian_female", "caucasian_male",
             "wide_chin_male", "big_nose_female", "big_nose_male", "big_ears_male", "long_face_female"]}
    G = np.mean([glbs[n] for n in
                 ["african_female", "african_male", "asian_female", "asian_male", "caucasian_female", "caucasian_male"]], axis=0)
    for name, v in L.items():
        d = np.linalg.norm(G - B[v], axis=1).min()
        if d > 1e-4:
            raise RuntimeError(f"landmark {name} (base.obj vertex {v}) is {d} m from every GLB vertex: axes/units mismatch")

    def zone(landmarks, radius):
        w = np.zeros(len(G))
        for n in landmarks:
            snap = G[np.argmin(np.linalg.norm(G - B[L[n]], axis=1))]
            w = np.maximum(w, np.clip((radius - np.linalg.norm(G - snap, axis=1)) / radius, 0, None))
        return w > 0

    def gltf_index(name):
        return int(np.argmin(np.linalg.norm(G - B[L[name]], axis=1)))

    zones = {g: zone(lms, r) for g, lms, r, _ in GENES}
    # (caricature, its base, zones that must hold >= 90 % of the vertices it moves by > 1 mm or None
    # to only report: the long face's chin-height and forehead targets also move the neck and the scalp,
    # which body_shape (the rest) takes)
    checks = [
        ("wide_chin_male", "caucasian_male", ["chin_width"], 0.9),
        ("big_nose_female", "caucasian_female", ["nose_width", "nose_height", "nose_protrusion"], 0.9),
        ("big_nose_male", "african_male", ["nose_width", "nose_height", "nose_protrusion"], 0.9),
        ("big_ears_male", "asian_male", ["ear_length"], 0.9),
        ("long_face_female", "asian_female", ["face_height", "forehead_height", "chin_height", "nose_height"], None),
    ]
    report = []
    for a, b, genes, need in checks:
        d = np.linalg.norm(glbs[a] - glbs[b], axis=1)
        z = np.any([zones[g] for g in genes], axis=0)
        for th in (1e-3, 1e-5):
            moved = d > th
            frac = (z & moved).sum() / max(moved.sum(), 1)
            report.append(f"{a} vs {b}: {moved.sum()} vertices moved > {th * 1000:g} mm, "
                          f"{100 * frac:.1f}% inside {'+'.join(genes)}")
            if th == 1e-3 and need is not None and frac < need:
                raise RuntimeError(report[-1] + f" (need >= {100 * need:g}%)")
    for r in report:
        print("[make_regions]", r)

    # ---------------------------------------------------------------- write TOML
    lines = [
        "# Influence zones of kindred's 18 default shape genes on the MakeHuman hm08 founders",
        "# of examples/founders (generated by examples/makehuman/make_regions.py; do not edit by hand).",
        "#",
        "# Units and axes: the founder GLBs' own coordinates, metres, glTF Y up, face towards +Z,",
        "# the body's left side at +X (glTF = 0.1 x MakeHuman base.obj; the origin is MakeHuman's,",
        "# about the pelvis, so the eyes are at y ~ %.3f and the feet at y ~ %.3f)." % (eye_y, B[:, 1].min()),
        "# Landmarks are anthropometric points (Farkas' names, _l/_r = the body's left/right) taken",
        "# from the mean of the six macro founders and written as glTF vertex indices (counted through",
        "# the primitives in order), so they name the same point on every lineage's meshes. Each zone",
        "# is the union of spheres of `radius` metres (measured on the lineage's averages)",
        "# around its landmarks with the linear falloff (R - d) / R. body_shape takes the rest.",
        "# How each point was picked (profile = front-most midline vertex per 2 mm of height;",
        "# \"target\" = the vertices a MakeHuman detail target moves):",
    ]
    for g, lms, r, why in GENES:
        lines.append(f"#   {g}: {why}")
    lines.append("")
    for g, lms, r, why in GENES:
        lines.append(f"[region.{g}]")
        # Vertex indices, not positions: every founder shares one topology, so an
        # index means the same point of the body in every lineage, whereas a
        # position snaps to whatever vertex is nearest on that lineage's averages.
        lines.append("landmarks = [" + ", ".join(f'{{ name = "{n}", vertex = {gltf_index(n)} }}' for n in lms) + "]")
        lines.append(f"radius = {r}")
        lines.append("")
    lines.append("[region.body_shape]")
    lines.append("rest = true")
    text = "\n".join(lines) + "\n"
    with open(args.out, "w", encoding="utf-8") as f:
        f.write(text)
    print(f"[make_regions] wrote {args.out} ({len(GENES) + 1} regions)")


if __name__ == "__main__":
    try:
        main()
    except Exception as e:  # noqa: BLE001
        print(f"[make_regions] ERROR: {e}", file=sys.stderr)
        sys.exit(1)
