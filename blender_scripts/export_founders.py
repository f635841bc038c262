"""export_founders.py - export founder meshes for kindred from Blender.

Exports chosen mesh objects (or every shape key of one object) as founder GLBs
into a drop folder, with glTF settings that keep vertex correspondence between
founders (no Draco, no morph targets, no animation, no vertex colours, Y-up,
modifiers not applied, normals only when every exported mesh is smooth-shaded),
writes DROP_DIR/founders.json (name, mesh, sex) and prints [[founder]] TOML
tables to paste into a lineage file.

Run it
  * inside Blender (Text Editor > Run Script: exports the selected objects;
    set the arguments below in DEFAULT_ARGS or run it from the command line);
  * headless on a .blend:
      blender --background FILE.blend --python-exit-code 1 \
          --python blender_scripts/export_founders.py -- --out DROP_DIR [--objects A B ...]
  * with the PyPI bpy module:
      python blender_scripts/export_founders.py --blend FILE.blend --out DROP_DIR ...

Each founder mesh is exported through a temporary copy: its rotation and scale
(world matrix without the translation) are baked into the vertices and the node
is written at the origin with an identity transform (--keep-transform exports the
object's transform as it is instead).

Exit codes: 0 done (warnings allowed), 1 error, 2 warnings with --strict
(topology warnings with --strict: nothing is written).
"""

import argparse
import hashlib
import json
import os
import re
import shutil
import sys
import tempfile

try:  # inside the kindred add-on package
    from . import kindred_common as kc
except ImportError:  # run as a script: kindred_common.py sits beside this file
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import kindred_common as kc

PROG = "export_founders"
SEXES = ("female", "male")


class ExportError(Exception):
    pass


_warnings = []


def warn(msg):
    _warnings.append(msg)
    sys.stderr.write("%s: warning: %s\n" % (PROG, msg))
    sys.stderr.flush()


def script_args(argv=None):
    return kc.script_args(argv, __file__)


def parse_args(args):
    p = argparse.ArgumentParser(prog=PROG, description="Export founder GLBs for kindred.")
    p.add_argument("--out", required=True, metavar="DROP_DIR", help="folder to write <name>.glb and founders.json into")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--objects", nargs="+", metavar="OBJ",
                   help="mesh objects to export (default: the selected ones; headless with none selected: all meshes)")
    g.add_argument("--shape-keys", metavar="OBJ",
                   help="export each non-basis shape key of OBJ as a founder named by the key")
    p.add_argument("--blend", metavar="FILE.blend", help="open this .blend first (needed with the bpy module)")
    p.add_argument("--no-normals", action="store_true", help="never export normals")
    p.add_argument("--keep-transform", action="store_true",
                   help="export the object's transform as is instead of baking rotation/scale at the origin")
    p.add_argument("--sex", choices=SEXES, help="sex for founders that have no kindred_sex property")
    p.add_argument("--strict", action="store_true", help="treat warnings as errors (exit code 2)")
    return p.parse_args(args)


# --------------------------------------------------------------------------


def safe_name(name):
    return re.sub(r"[^A-Za-z0-9_.-]", "_", name).strip(".") or "founder"


def norm_sex(v):
    if isinstance(v, str):
        s = v.strip().lower()
        if s in ("f", "female", "xx"):
            return "female"
        if s in ("m", "male", "xy"):
            return "male"
    return None


def object_sex(obj, key=None):
    """kindred_sex on the object; for shape keys kindred_sex:<key> (or _<key>),
    or kindred_sex holding a JSON object / dict {key: sex}, or one string for all."""
    if key is not None:
        for k in ("kindred_sex:" + key, "kindred_sex_" + key):
            if k in obj.keys():
                return norm_sex(obj[k]), obj[k]
    if "kindred_sex" not in obj.keys():
        return None, None
    v = obj["kindred_sex"]
    if hasattr(v, "to_dict"):
        v = v.to_dict()
    if isinstance(v, str) and v.strip().startswith("{"):
        try:
            v = json.loads(v)
        except ValueError:
            pass
    if isinstance(v, dict):
        if key is None:
            return None, v
        return norm_sex(v.get(key)), v.get(key)
    return norm_sex(v), v


def mesh_arrays(me):
    nv, nf, nl = len(me.vertices), len(me.polygons), len(me.loops)
    loop_total = [0] * nf
    me.polygons.foreach_get("loop_total", loop_total)
    loop_vert = [0] * nl
    me.loops.foreach_get("vertex_index", loop_vert)
    mat_index = [0] * nf
    me.polygons.foreach_get("material_index", mat_index)
    smooth = [False] * nf
    me.polygons.foreach_get("use_smooth", smooth)
    uvs = []
    for layer in me.uv_layers:
        a = [0.0] * (2 * nl)
        layer.data.foreach_get("uv", a)
        uvs.append((layer.name, a))
    sharp = 0
    try:
        e = [False] * len(me.edges)
        me.edges.foreach_get("use_edge_sharp", e)
        sharp = sum(e)
    except Exception:
        pass
    return {"nv": nv, "nf": nf, "loop_total": loop_total, "loop_vert": loop_vert,
            "mat_index": mat_index, "smooth": smooth, "uvs": uvs, "sharp_edges": sharp,
            "materials": [m.name if m else None for m in me.materials]}


def topology_diff(a, b):
    """First difference between two mesh_arrays, or None."""
    if a["nv"] != b["nv"]:
        return "%d vertices vs %d" % (b["nv"], a["nv"])
    if a["nf"] != b["nf"]:
        return "%d faces vs %d" % (b["nf"], a["nf"])
    if a["loop_total"] != b["loop_total"] or a["loop_vert"] != b["loop_vert"]:
        return "face vertex order differs"
    if len(a["uvs"]) != len(b["uvs"]):
        return "UV map count %d vs %d" % (len(b["uvs"]), len(a["uvs"]))
    for (na, ua), (nb, ub) in zip(a["uvs"], b["uvs"]):
        if any(abs(x - y) > 1e-6 for x, y in zip(ua, ub)):
            return "UV coordinates of map %r differ (UV seams split vertices differently)" % nb
    if len(a["materials"]) != len(b["materials"]):
        return "material slot count %d vs %d" % (len(b["materials"]), len(a["materials"]))
    if a["mat_index"] != b["mat_index"]:
        return "faces are assigned to different materials (primitives would differ)"
    return None


def flat_faces(arr):
    return sum(1 for s in arr["smooth"] if not s)


def glb_signature(path):
    """Per primitive: (vertex count, sha1 of the index data) of a GLB."""
    try:
        doc, binc = kc.read_glb(path)
    except kc.GlbError as e:
        raise ExportError("the exporter wrote a broken GLB: %s" % e)
    sig = []
    for mesh in doc.get("meshes", []):
        for prim in mesh["primitives"]:
            n = doc["accessors"][prim["attributes"]["POSITION"]]["count"]
            h = None
            if "indices" in prim:
                h = hashlib.sha1(kc.accessor_bytes(doc, binc, prim["indices"])).hexdigest()
            sig.append((n, h))
    return sig, doc


# --------------------------------------------------------------------------


def export_kwargs(bpy, path, normals):
    op = bpy.ops.export_scene.gltf
    return kc.filter_op_kwargs(op, kc.gltf_export_options(path, normals, apply_modifiers=False, extras=True))


def pick_objects(bpy, ns):
    meshes = sorted((o for o in bpy.data.objects if o.type == "MESH"), key=lambda o: o.name)
    if ns.shape_keys:
        obj = bpy.data.objects.get(ns.shape_keys)
        if obj is None or obj.type != "MESH":
            raise ExportError("--shape-keys %s: no mesh object of that name (meshes: %s)"
                              % (ns.shape_keys, ", ".join(o.name for o in meshes) or "none"))
        keys = obj.data.shape_keys.key_blocks if obj.data.shape_keys else []
        if len(keys) < 2:
            raise ExportError("--shape-keys %s: the object has no shape keys besides the basis" % obj.name)
        return [obj]
    if ns.objects:
        out = []
        for n in ns.objects:
            o = bpy.data.objects.get(n)
            if o is None:
                raise ExportError("--objects: no object named %r (meshes: %s)"
                                  % (n, ", ".join(x.name for x in meshes) or "none"))
            if o.type != "MESH":
                raise ExportError("--objects: %r is a %s, not a mesh" % (n, o.type.lower()))
            out.append(o)
        return out
    sel = [o for o in meshes if o.select_get()]
    if sel:
        return sel
    if bpy.app.background:
        if not meshes:
            raise ExportError("the .blend holds no mesh objects")
        return meshes
    raise ExportError("select the founder objects, or pass --objects / --shape-keys")


def founders_to_export(bpy, ns, objs):
    """[(name, source_object, key_block_or_None, sex)]"""
    items = []
    if ns.shape_keys:
        obj = objs[0]
        kb = obj.data.shape_keys.key_blocks
        basis = obj.data.shape_keys.reference_key
        for key in kb:
            if key == basis:
                continue
            items.append((key.name, obj, key))
    else:
        items = [(o.name, o, None) for o in objs]
    out = []
    for name, obj, key in items:
        sex, raw = object_sex(obj, key.name if key is not None else None)
        if sex is None:
            if ns.sex:
                sex = ns.sex
            else:
                what = "shape key %r of %r" % (name, obj.name) if key is not None else "object %r" % name
                if raw is None:
                    warn("%s has no kindred_sex property (\"female\"/\"male\"); set it or pass --sex" % what)
                else:
                    warn("%s: kindred_sex %r is not \"female\" or \"male\"" % (what, raw))
        out.append((name, obj, key, sex))
    return out


def founder_coords(obj, key):
    """Local vertex coordinates of a founder: the object's vertices, or its
    shape key applied on the basis (relative keys)."""
    src = obj.data
    nv = len(src.vertices)
    co = [0.0] * (3 * nv)
    if key is not None:
        key.data.foreach_get("co", co)
        rel = key.relative_key
        if rel is not None and rel != key:
            ref = [0.0] * (3 * nv)
            basis = [0.0] * (3 * nv)
            rel.data.foreach_get("co", ref)
            obj.data.shape_keys.reference_key.data.foreach_get("co", basis)
            co = [b + (c - r) for b, c, r in zip(basis, co, ref)]
    else:
        src.vertices.foreach_get("co", co)
    return co


def reference_coords(obj, key, first):
    """The coordinates every founder's faces are split on: the basis for shape
    keys, else the first founder's vertices (when the vertex count matches)."""
    if key is not None:
        nv = len(obj.data.vertices)
        co = [0.0] * (3 * nv)
        obj.data.shape_keys.reference_key.data.foreach_get("co", co)
        return co
    if first is not None and len(first) == 3 * len(obj.data.vertices):
        return first
    return None


def non_triangles(me):
    totals = [0] * len(me.polygons)
    me.polygons.foreach_get("loop_total", totals)
    return sum(1 for t in totals if t > 3)


def triangulate_like(me, ref_co):
    """Split every quad and n-gon of `me` into triangles with diagonals that
    depend on the topology and `ref_co` only, never on `me`'s own shape.

    Blender's glTF exporter splits a quad along the diagonal that suits its
    shape, so founders of one quad topology would get different index buffers.
    Here the faces are split while the mesh holds the reference coordinates
    (quads on their first-third vertex diagonal, n-gons by the beauty rule on
    the reference shape); bmesh keeps the vertices, their order and the UVs,
    so every founder triangulated this way gets the same triangles."""
    import bmesh
    own = [0.0] * (3 * len(me.vertices))
    me.vertices.foreach_get("co", own)
    if ref_co is not None:
        me.vertices.foreach_set("co", ref_co)
    bm = bmesh.new()
    try:
        bm.from_mesh(me)
        faces = [f for f in bm.faces if len(f.verts) > 3]
        bmesh.ops.triangulate(bm, faces=faces, quad_method="FIXED", ngon_method="BEAUTY")
        bm.to_mesh(me)
    finally:
        bm.free()
    me.vertices.foreach_set("co", own)
    me.update()


def make_temp(bpy, name, obj, key, keep_transform, ref_co):
    """A temporary object named `name` holding the mesh to export: a copy of
    the source mesh with the founder's coordinates, triangulated like every
    other founder (triangulate_like) when it has quads or n-gons."""
    from mathutils import Matrix
    co = founder_coords(obj, key)
    me = obj.data.copy()
    me.name = "__kindred_export__" + name
    clash = bpy.data.objects.get(name)
    renamed = None
    if clash is not None:
        renamed = (clash, clash.name)
        clash.name = "__kindred_export_clash__" + clash.name
    tmp = bpy.data.objects.new(name, me)
    bpy.context.scene.collection.objects.link(tmp)
    if me.shape_keys is not None:
        drop_shape_keys(bpy, tmp)
    me.vertices.foreach_set("co", co)
    if non_triangles(me):
        triangulate_like(me, ref_co)
    if keep_transform:
        tmp.matrix_world = obj.matrix_world.copy()
    else:
        m = obj.matrix_world.to_3x3().to_4x4()
        if m != Matrix.Identity(4):
            me.transform(m)
            if m.determinant() < 0:
                me.flip_normals()
    me.update()
    return tmp, renamed


def drop_shape_keys(bpy, tmp):
    """Clear the copied shape keys of a temporary object and delete their Key
    datablock: shape_key_clear() leaves it behind with no owner, and saving
    the .blend then reports "ShapeKey ... has an invalid 'from' pointer"."""
    name = tmp.data.shape_keys.name
    tmp.shape_key_clear()
    key = bpy.data.shape_keys.get(name)
    if key is not None and tmp.data.shape_keys is None:  # the copy's Key, now nobody's
        bpy.data.batch_remove(ids=(key,))


def remove_temp(bpy, tmp, renamed):
    me = tmp.data
    bpy.data.objects.remove(tmp)
    bpy.data.meshes.remove(me)
    if renamed:
        renamed[0].name = renamed[1]
    # Without this, iterating view_layer.objects for the next founder read
    # freed memory: bpy 5.0.1 segfaulted (exit 139) in 8 of 20 runs.
    bpy.context.view_layer.update()


def export_one(bpy, tmp, path, normals):
    for o in bpy.context.view_layer.objects:
        try:
            o.select_set(False)
        except Exception:
            pass
    tmp.select_set(True)
    bpy.context.view_layer.objects.active = tmp
    try:
        res = bpy.ops.export_scene.gltf(**export_kwargs(bpy, path, normals))
    except Exception as e:
        raise ExportError("%s: glTF export failed: %s" % (path, str(e).strip().splitlines()[-1:]))
    if "FINISHED" not in res or not os.path.isfile(path):
        raise ExportError("%s: glTF export failed" % path)


def write_founders_json(out_dir, entries):
    path = os.path.join(out_dir, "founders.json")
    existing = []
    if os.path.isfile(path):
        try:
            with open(path) as f:
                existing = json.load(f).get("founders", [])
            if not isinstance(existing, list):
                existing = []
        except (ValueError, OSError, AttributeError):
            warn("%s: not valid JSON, rewriting it" % path)
            existing = []
    names = {e["name"] for e in entries}
    merged = [e for e in existing if isinstance(e, dict) and e.get("name") not in names] + entries
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump({"founders": merged}, f, indent=2)
        f.write("\n")
    os.replace(tmp, path)
    return path


def toml_snippet(entries):
    lines = ["# kindred founders exported by export_founders.py: paste into your lineage TOML"]
    for e in entries:
        lines.append("")
        lines.append("[[founder]]")
        lines.append("id = %s" % json.dumps(e["name"]))
        if e["sex"]:
            lines.append("sex = %s" % json.dumps(e["sex"]))
        else:
            lines.append("sex = \"\"  # TODO: \"female\" or \"male\"")
        lines.append("mesh = %s" % json.dumps(e["mesh"]))
    return "\n".join(lines)


def open_blend(bpy, path):
    blend = os.path.abspath(path)
    if not os.path.isfile(blend):
        raise ExportError("%s: .blend file not found" % blend)
    try:
        bpy.ops.wm.open_mainfile(filepath=blend)
    except Exception as e:
        raise ExportError("%s: cannot open: %s" % (blend, str(e).strip()))


def main():
    ns = parse_args(script_args())
    import bpy

    if ns.blend:
        open_blend(bpy, ns.blend)
    code, _entries = export(bpy, ns)
    return code


def export(bpy, ns):
    """Export the founders `ns` names (parse_args' namespace) into ns.out.
    Returns (exit code, founders.json entries written); raises ExportError
    (nothing written) or SystemExit(2) (--strict with warnings). The add-on
    calls this too."""
    del _warnings[:]
    out_dir = os.path.abspath(ns.out)
    objs = pick_objects(bpy, ns)
    founders = founders_to_export(bpy, ns, objs)

    # Names and files.
    seen = {}
    for name, obj, key, sex in founders:
        fn = safe_name(name)
        if fn != name:
            warn("founder %r is written as %s.glb (characters outside A-Z a-z 0-9 _ . -)" % (name, fn))
        if fn in seen:
            raise ExportError("founders %r and %r would both be written as %s.glb: rename one" % (seen[fn], name, fn))
        seen[fn] = name

    # Topology and shading checks before writing anything.
    arrays = {}
    first = None
    for name, obj, key, sex in founders:
        if obj.name not in arrays:
            arrays[obj.name] = mesh_arrays(obj.data)
        a = arrays[obj.name]
        if first is None:
            first = (obj.name, a)
        elif obj.name != first[0]:
            d = topology_diff(first[1], a)
            if d:
                warn("object %r has a different topology from %r: %s; kindred needs one shared topology"
                     % (obj.name, first[0], d))
    any_flat = False
    for oname, a in arrays.items():
        nflat = flat_faces(a)
        if nflat:
            any_flat = True
            warn("object %r has %d flat-shaded face(s) of %d: flat shading splits vertices differently per shape; "
                 "shade it smooth (exporting without normals)" % (oname, nflat, a["nf"]))
        if a["sharp_edges"]:
            warn("object %r has %d edge(s) marked sharp: they split normals differently per shape"
                 % (oname, a["sharp_edges"]))
        me = bpy.data.objects[oname].data
        if getattr(me, "use_auto_smooth", False):
            warn("object %r uses Auto Smooth: it splits vertices by angle, differently per shape; turn it off"
                 % oname)
        if getattr(me, "has_custom_normals", False):
            warn("object %r has custom split normals: they may split vertices differently per shape" % oname)
        mods = [m.name for m in bpy.data.objects[oname].modifiers]
        if mods:
            warn("object %r has modifiers (%s): they are NOT applied on export" % (oname, ", ".join(mods)))
        nq = non_triangles(me)
        if nq:
            print("%s: object %r has %d quad/n-gon face(s): each founder is triangulated on its export copy "
                  "with the same diagonals" % (PROG, oname, nq))
    if ns.strict and _warnings:
        raise SystemExit(2)
    normals = not ns.no_normals and not any_flat

    # Export each founder through a temporary object into a temporary folder;
    # check that the GLBs correspond; only then move them into the drop folder
    # (a watcher never sees half a file, nor a set that cannot be bred).
    os.makedirs(out_dir, exist_ok=True)
    tmpdir = tempfile.mkdtemp(prefix=".kindred-export-", dir=out_dir)
    entries = []
    sigs = []
    first_co = None
    try:
        parts = []
        for name, obj, key, sex in founders:
            fn = safe_name(name)
            ref = reference_coords(obj, key, first_co)
            if first_co is None and key is None:
                first_co = founder_coords(obj, None)
            tmp, renamed = make_temp(bpy, name, obj, key, ns.keep_transform, ref)
            if sex:
                tmp["kindred_sex"] = sex
            try:
                part = os.path.join(tmpdir, fn + ".glb")
                export_one(bpy, tmp, part, normals)
            finally:
                remove_temp(bpy, tmp, renamed)
            sig, _doc = glb_signature(part)
            sigs.append((name, sig))
            parts.append((name, fn, part, sex, sig))

        # What the exporter actually wrote must correspond too.
        n0, s0 = sigs[0]
        for n, s in sigs[1:]:
            if s == s0:
                continue
            counts, counts0 = [c for c, _ in s], [c for c, _ in s0]
            if counts != counts0:
                what = "glTF vertex counts per primitive %s vs %s" % (counts, counts0)
            else:
                what = ("same vertex counts but different index buffers: the exporter split faces "
                        "differently for the two shapes")
            src_n = [f[1] for f in founders if f[0] == n][0]
            if topology_diff(first[1], arrays[src_n.name]):  # already warned: differing meshes
                warn("exported %s.glb does not correspond to %s.glb: %s" % (safe_name(n), safe_name(n0), what))
                continue
            raise ExportError("exported %s.glb does not correspond to %s.glb although their meshes share one "
                              "topology: %s; nothing was written" % (safe_name(n), safe_name(n0), what))

        for name, fn, part, sex, sig in parts:
            final = os.path.join(out_dir, fn + ".glb")
            os.replace(part, final)
            entries.append({"name": name, "mesh": fn + ".glb", "sex": sex})
            print("%s: wrote %s (%d glTF vertices in %d primitive(s)%s)"
                  % (PROG, final, sum(n for n, _ in sig), len(sig), ", normals" if normals else ""))
        # founders.json lands while the temporary folder still exists: a
        # watcher holding changes until the export ends then sees the export
        # end with it, not once when the folder goes and again at this file.
        path = write_founders_json(out_dir, entries)
        print("%s: wrote %s" % (PROG, path))
    finally:
        shutil.rmtree(tmpdir, ignore_errors=True)
    print(toml_snippet(entries))
    if _warnings:
        sys.stderr.write("%s: %d warning(s)\n" % (PROG, len(_warnings)))
        if ns.strict:
            return 2, entries
    return 0, entries


def run():
    try:
        code = main()
    except ExportError as e:
        sys.stdout.flush()
        sys.stderr.write("%s: error: %s\n" % (PROG, e))
        code = 1
    except SystemExit as e:
        code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        if code == 2 and _warnings:
            sys.stderr.write("%s: %d warning(s) with --strict: nothing exported\n" % (PROG, len(_warnings)))
    except Exception as e:
        import traceback
        traceback.print_exc()
        sys.stderr.write("%s: error: unexpected %s: %s\n" % (PROG, type(e).__name__, e))
        code = 1
    sys.stdout.flush()
    sys.stderr.flush()
    if code:
        try:
            import bpy
            gui = not bpy.app.background
        except Exception:
            gui = False
        if gui:  # never kill an interactive Blender session
            return code
        os._exit(code)
    return code


if __name__ == "__main__":
    run()
