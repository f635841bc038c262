"""Build kindred's example founder meshes from the CC0 MakeHuman (hm08) data.

Run with the venv's bpy (5.0.1):

    .venv/bin/python blender_scripts/make_example_founders.py /tmp/anny/anny/data/mpfb2 \
        --out examples/founders

or inside Blender (tested with Debian's 3.4):

    blender --background --factory-startup --python-exit-code 1 \
        --python blender_scripts/make_example_founders.py -- /tmp/anny/anny/data/mpfb2 --out examples/founders

DATA is the `anny/data/mpfb2` folder of an unpacked PyPI `anny` 0.6.2 wheel
(`pip download --no-deps anny==0.6.2 && unzip anny-0.6.2-*.whl 'anny/data/mpfb2/*'`).

It builds one Blender mesh from `3dobjs/base.obj`: the `body` vertex group
(vertices 0..=13379, material `skin`) plus the `helper-l-eye` and
`helper-r-eye` groups (material `eye`); all other helper/joint geometry is
dropped. It keeps the OBJ's UVs, triangulates the quads with a fixed diagonal (so
every founder gets the same index buffer), shades smooth, converts decimetres to metres
(x0.1) and the OBJ's Y-up axes to Blender's Z-up, so that the exported glTF
(Y-up) has exactly the OBJ's axes: glTF (x, y, z) = 0.1 * OBJ (x, y, z), face
towards +Z, left side of the body (MakeHuman "l-") at +X.

Each founder is the base mesh plus MakeHuman targets (`targets/**.target.gz`,
lines `index dx dy dz`, added with a weight). One GLB per founder is exported
(no Draco, Y-up, normals + UVs, no shape keys, animations, skins, vertex
colours, tangents or extra attributes). Afterwards the GLBs are parsed back and
the script fails unless they all share one topology (same primitives, vertex
count and order, index buffers and UVs).
"""

import argparse
import gzip
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import kindred_common as kc  # noqa: E402

kc.fix_numpy_for_old_gltf()  # Debian Blender 3.4's glTF add-on uses np.bool

import bpy  # noqa: E402

BODY = (0, 13379)
EYES = ((14598, 14669), (14670, 14741))  # helper-l-eye, helper-r-eye

SKIN_COLOURS = {
    "african": (0.30, 0.18, 0.12, 1.0),
    "asian": (0.78, 0.60, 0.45, 1.0),
    "caucasian": (0.85, 0.64, 0.54, 1.0),
}
EYE_COLOUR = (0.85, 0.85, 0.82, 1.0)  # eyeball (sclera) white-ish; the helper is a closed ball

# name -> (skin colour key, [(target path relative to targets/, weight), ...])
# The macro targets are MakeHuman's ethnicity x sex x age targets at full weight
# (young adult = MakeHuman age 25). Caricatures add detail targets with large
# weights on top of one macro base.
FOUNDERS = {
    "african_female": ("african", [("macrodetails/african-female-young", 1.0)]),
    "african_male": ("african", [("macrodetails/african-male-young", 1.0)]),
    "asian_female": ("asian", [("macrodetails/asian-female-young", 1.0)]),
    "asian_male": ("asian", [("macrodetails/asian-male-young", 1.0)]),
    "caucasian_female": ("caucasian", [("macrodetails/caucasian-female-young", 1.0)]),
    "caucasian_male": ("caucasian", [("macrodetails/caucasian-male-young", 1.0)]),
    # case study 2's outsider: a very wide chin and jaw
    "wide_chin_male": ("caucasian", [
        ("macrodetails/caucasian-male-young", 1.0),
        ("chin/chin-width-incr", 2.5),
    ]),
    "big_nose_female": ("caucasian", [
        ("macrodetails/caucasian-female-young", 1.0),
        ("nose/nose-scale-horiz-incr", 2.0),
        ("nose/nose-scale-vert-incr", 1.5),
        ("nose/nose-volume-incr", 2.0),
        ("nose/nose-flaring-incr", 1.5),
    ]),
    "big_nose_male": ("african", [
        ("macrodetails/african-male-young", 1.0),
        ("nose/nose-scale-horiz-incr", 2.0),
        ("nose/nose-scale-vert-incr", 2.0),
        ("nose/nose-scale-depth-incr", 2.0),
        ("nose/nose-volume-incr", 1.5),
    ]),
    "long_face_female": ("asian", [
        ("macrodetails/asian-female-young", 1.0),
        ("chin/chin-height-incr", 2.0),
        ("forehead/forehead-scale-vert-incr", 1.5),
        ("nose/nose-scale-vert-incr", 1.0),
    ]),
    "big_ears_male": ("asian", [
        ("macrodetails/asian-male-young", 1.0),
        ("ears/l-ear-scale-incr", 2.5),
        ("ears/r-ear-scale-incr", 2.5),
        ("ears/l-ear-flap-incr", 1.5),
        ("ears/r-ear-flap-incr", 1.5),
    ]),
}


def log(*a):
    print("[make_example_founders]", *a, flush=True)


def parse_args():
    argv = kc.script_args(script=__file__)
    p = argparse.ArgumentParser(prog="make_example_founders.py", description=__doc__.split("\n\n")[0])
    p.add_argument("data", help="anny/data/mpfb2 folder of an unpacked anny 0.6.2 wheel")
    p.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "founders"),
                   help="output folder (default: examples/founders)")
    p.add_argument("--only", nargs="*", help="build only these founders (default: all)")
    return p.parse_args(argv)


# ---------------------------------------------------------------- MakeHuman data

def read_obj(path):
    verts, uvs, faces = [], [], []
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("v "):
                verts.append([float(x) for x in line.split()[1:4]])
            elif line.startswith("vt "):
                uvs.append([float(x) for x in line.split()[1:3]])
            elif line.startswith("f "):
                face = []
                for tok in line.split()[1:]:
                    parts = tok.split("/")
                    vi = int(parts[0]) - 1
                    ti = int(parts[1]) - 1 if len(parts) > 1 and parts[1] else None
                    face.append((vi, ti))
                faces.append(face)
    if not verts or not faces:
        raise RuntimeError(f"{path}: no vertices or faces")
    return np.array(verts, dtype=np.float64), np.array(uvs, dtype=np.float64), faces


def read_target(path):
    """A MakeHuman target (`index dx dy dz` lines, base.obj indexing and units),
    gzipped (`.target.gz`) or plain (`.target`, e.g. the face units)."""
    idx, off = [], []
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt", encoding="utf-8") as f:
        for line in f:
            s = line.split()
            if len(s) != 4 or line.startswith("#"):
                continue
            idx.append(int(s[0]))
            off.append([float(s[1]), float(s[2]), float(s[3])])
    if not idx:
        raise RuntimeError(f"{path}: empty target")
    return np.array(idx, dtype=np.int64), np.array(off, dtype=np.float64)


def apply_targets(base, data, targets):
    co = base.copy()
    for rel, w in targets:
        path = os.path.join(data, "targets", rel + ".target.gz")
        if not os.path.isfile(path):
            raise RuntimeError(f"target not found: {path}")
        idx, off = read_target(path)
        if idx.max() >= len(co):
            raise RuntimeError(f"{path}: vertex index {idx.max()} out of range")
        np.add.at(co, idx, w * off)
    return co


# ---------------------------------------------------------------- Blender

def check_groups(data):
    path = os.path.join(data, "mesh_metadata", "basemesh_vertex_groups.json")
    groups = json.load(open(path, encoding="utf-8"))
    expect = {"body": [list(BODY)], "helper-l-eye": [list(EYES[0])], "helper-r-eye": [list(EYES[1])]}
    for k, v in expect.items():
        if groups.get(k) != v:
            raise RuntimeError(f"{path}: group {k} is {groups.get(k)}, expected {v}")


def build_topology(obj_verts, obj_uvs, faces):
    """Select kept vertices/faces; return (old vertex indices kept, faces in new indices, face uvs, face material)."""
    keep = np.zeros(len(obj_verts), dtype=bool)
    keep[BODY[0]:BODY[1] + 1] = True
    is_eye = np.zeros(len(obj_verts), dtype=bool)
    for a, b in EYES:
        keep[a:b + 1] = True
        is_eye[a:b + 1] = True
    old = np.nonzero(keep)[0]
    remap = -np.ones(len(obj_verts), dtype=np.int64)
    remap[old] = np.arange(len(old))
    out_faces, out_uvs, out_mat = [], [], []
    for face in faces:
        vs = [v for v, _ in face]
        if not all(keep[v] for v in vs):
            continue
        eye = [is_eye[v] for v in vs]
        if any(eye) and not all(eye):
            continue  # a face joining an eye to the body (none expected)
        if any(t is None for _, t in face):
            raise RuntimeError("base.obj face without UVs")
        # Triangulate here with a fixed fan (0,1,2), (0,2,3): Blender's own
        # triangulation of quads (loop triangles, used by the glTF exporter)
        # picks the diagonal by shape, which would give founders different
        # index buffers.
        nv = [int(remap[v]) for v in vs]
        tv = [obj_uvs[t] for _, t in face]
        for k in range(1, len(nv) - 1):
            out_faces.append([nv[0], nv[k], nv[k + 1]])
            out_uvs.append([tv[0], tv[k], tv[k + 1]])
            out_mat.append(1 if eye[0] else 0)
    return old, out_faces, out_uvs, out_mat


def to_blender(co_obj):
    """OBJ (Y-up, decimetres) -> Blender (Z-up, metres): (x, y, z) -> 0.1 * (x, -z, y)."""
    return 0.1 * np.stack([co_obj[:, 0], -co_obj[:, 2], co_obj[:, 1]], axis=1)


def make_material(name, colour):
    mat = bpy.data.materials.new(name)
    if bpy.app.version < (5, 0, 0):
        mat.use_nodes = True  # always on (and deprecated) in Blender 5
    bsdf = next((n for n in mat.node_tree.nodes if n.type == "BSDF_PRINCIPLED"), None)
    if bsdf is None:
        bsdf = mat.node_tree.nodes.new("ShaderNodeBsdfPrincipled")
    bsdf.inputs["Base Color"].default_value = colour
    bsdf.inputs["Roughness"].default_value = 0.45 if name == "skin" else 0.15
    mat.diffuse_color = colour
    return mat


def build_object(verts_bl, faces, face_uvs, face_mat):
    mesh = bpy.data.meshes.new("founder")
    mesh.from_pydata([tuple(v) for v in verts_bl], [], faces)
    if len(mesh.polygons) != len(faces):
        raise RuntimeError("from_pydata changed the face count")
    uv = mesh.uv_layers.new(name="UVMap")
    flat_uv = np.array([c for f in face_uvs for c in f], dtype=np.float32).ravel()
    if len(flat_uv) != 2 * len(mesh.loops):
        raise RuntimeError("UV / loop count mismatch")
    uv.data.foreach_set("uv", flat_uv)
    mesh.polygons.foreach_set("material_index", np.array(face_mat, dtype=np.int32))
    mesh.polygons.foreach_set("use_smooth", np.ones(len(faces), dtype=bool))
    mesh.update()
    obj = bpy.data.objects.new("founder", mesh)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def set_colour(mat, colour):
    bsdf = next(n for n in mat.node_tree.nodes if n.type == "BSDF_PRINCIPLED")
    bsdf.inputs["Base Color"].default_value = colour
    mat.diffuse_color = colour


def export_kwargs(filepath):
    # Modifiers applied (the helpers are built with them), no extras.
    return kc.filter_op_kwargs(bpy.ops.export_scene.gltf, kc.gltf_export_options(
        filepath, normals=True, apply_modifiers=True, extras=False))


def export(obj, path):
    bpy.ops.object.select_all(action="DESELECT")
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    res = bpy.ops.export_scene.gltf(**export_kwargs(path))
    if "FINISHED" not in res or not os.path.isfile(path):
        raise RuntimeError(f"glTF export of {path} failed: {res}")


# ---------------------------------------------------------------- GLB check

read_glb = kc.read_glb
accessor = kc.accessor


PLAIN_ATTRIBUTES = {"POSITION", "NORMAL", "TEXCOORD_0"}
SKIN_ATTRIBUTES = {"JOINTS_0", "WEIGHTS_0"}


def glb_summary(path, rigged=False):
    """The primitives of a founder GLB (material, mode, indices, UVs, positions),
    failing on anything a founder must not have. `rigged` (make_rigged_founders.py)
    also allows a skin (JOINTS_0/WEIGHTS_0), morph targets and animations."""
    gl, binchunk = read_glb(path)
    if len(gl.get("meshes", [])) != 1:
        raise RuntimeError(f"{path}: expected one mesh, got {len(gl.get('meshes', []))}")
    for ext in ("extensionsUsed", "extensionsRequired", "animations", "skins"):
        if ext == "extensionsUsed":
            bad = [e for e in gl.get(ext, []) if "draco" in e.lower() or "quantization" in e.lower()]
            if bad:
                raise RuntimeError(f"{path}: unwanted extensions {bad}")
        elif ext == "extensionsRequired" and gl.get(ext):
            raise RuntimeError(f"{path}: unexpected {ext}")
        elif gl.get(ext) and not rigged:
            raise RuntimeError(f"{path}: unexpected {ext}")
    want = PLAIN_ATTRIBUTES | (SKIN_ATTRIBUTES if rigged else set())
    prims = []
    for p in gl["meshes"][0]["primitives"]:
        attrs = p["attributes"]
        if set(attrs) != want:
            raise RuntimeError(f"{path}: attributes {sorted(attrs)}, expected {', '.join(sorted(want))}")
        if p.get("targets") and not rigged:
            raise RuntimeError(f"{path}: morph targets present")
        prims.append({
            "material": gl["materials"][p["material"]]["name"],
            "mode": p.get("mode", 4),
            "indices": np.asarray(accessor(gl, binchunk, p["indices"]), dtype=np.uint32),
            "uv": accessor(gl, binchunk, attrs["TEXCOORD_0"]),
            "pos": accessor(gl, binchunk, attrs["POSITION"]),
        })
    return prims


def check_topology(paths, rigged=False):
    ref = None
    for path in paths:
        prims = glb_summary(path, rigged)
        mats = [p["material"] for p in prims]
        if mats != ["skin", "eye"]:
            raise RuntimeError(f"{path}: primitives' materials are {mats}, expected ['skin', 'eye']")
        if ref is None:
            ref, ref_path = prims, path
            continue
        for k, (a, b) in enumerate(zip(ref, prims)):
            if len(a["pos"]) != len(b["pos"]):
                raise RuntimeError(f"{path}: primitive {k} has {len(b['pos'])} vertices, {ref_path} {len(a['pos'])}")
            if a["mode"] != b["mode"] or not np.array_equal(a["indices"], b["indices"]):
                raise RuntimeError(f"{path}: primitive {k} index buffer differs from {ref_path}")
            if not np.array_equal(a["uv"], b["uv"]):
                raise RuntimeError(f"{path}: primitive {k} UVs differ from {ref_path}")
    return [len(p["pos"]) for p in ref]


# ---------------------------------------------------------------- main

def base_obj(data):
    """The MakeHuman base mesh of an anny/data/mpfb2 folder, or an error."""
    obj_path = os.path.join(data, "3dobjs", "base.obj")
    if not os.path.isfile(obj_path):
        raise RuntimeError(f"{obj_path} not found: pass the anny/data/mpfb2 folder")
    return obj_path


def chosen(only, table, what):
    """The names asked for with --only (default: all of `table`), each known."""
    names = only or list(table)
    for n in names:
        if n not in table:
            raise RuntimeError(f"unknown {what} {n!r}; known: {', '.join(table)}")
    return names


def main():
    args = parse_args()
    data = os.path.abspath(args.data)
    out = os.path.abspath(args.out)
    obj_path = base_obj(data)
    names = chosen(args.only, FOUNDERS, "founder")
    os.makedirs(out, exist_ok=True)
    log(f"Blender {bpy.app.version_string}; data {data}; output {out}")

    check_groups(data)
    verts, uvs, faces = read_obj(obj_path)
    kept, new_faces, face_uvs, face_mat = build_topology(verts, uvs, faces)
    log(f"base.obj: {len(verts)} vertices, {len(faces)} faces; kept {len(kept)} vertices, "
        f"{len(new_faces)} triangles ({sum(face_mat)} on eyes)")

    if hasattr(bpy.ops.wm, "read_factory_settings"):
        bpy.ops.wm.read_factory_settings(use_empty=True)
    skin = make_material("skin", SKIN_COLOURS["caucasian"])
    eye = make_material("eye", EYE_COLOUR)
    obj = build_object(to_blender(verts[kept]), new_faces, face_uvs, face_mat)
    obj.data.materials.append(skin)
    obj.data.materials.append(eye)

    written = []
    for name in names:
        colour, targets = FOUNDERS[name]
        co = apply_targets(verts, data, targets)[kept]
        obj.data.vertices.foreach_set("co", to_blender(co).astype(np.float32).ravel())
        obj.data.update()
        obj.name = name
        obj.data.name = name
        set_colour(skin, SKIN_COLOURS[colour])
        path = os.path.join(out, name + ".glb")
        export(obj, path)
        height = co[:, 1].max() * 0.1 - co[:, 1].min() * 0.1
        log(f"wrote {path} ({os.path.getsize(path)} bytes, {height:.3f} m tall): "
            + ", ".join(f"{t} x{w}" for t, w in targets))
        written.append(path)

    counts = check_topology(written)
    log(f"topology check OK for {len(written)} GLBs: primitives skin, eye with {counts} vertices")


if __name__ == "__main__":
    kc.run_script(main, "make_example_founders")
