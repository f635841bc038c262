"""kindred_tree.py - import a kindred lineage (manifest.json + GLBs) into Blender
and lay it out as a family tree.

Runs unchanged in both ways:

    blender --background --factory-startup --python-exit-code 1 \
        --python blender_scripts/kindred_tree.py -- OUT/manifest.json --blend tree.blend --render tree.png
    python blender_scripts/kindred_tree.py OUT/manifest.json --blend tree.blend --render tree.png
        (any Python where the PyPI ``bpy`` module is importable)

Scene layout (Blender is Z-up):
  * individual at layout [x, y]  ->  world (x * spacing, 0, -y * row_spacing);
    generation row 0 at the top, later generations below;
  * characters keep their glTF orientation (glTF +Z front = Blender -Y), so
    they face the camera, which sits at -Y looking along +Y (orthographic);
  * one collection "Generation N" per generation, plus "Connectors" and
    "Labels"; each individual is one object named exactly by its id (the
    imported mesh, or an empty parenting everything its GLB contained).

Exit codes: 0 success, 1 any error (message on stderr naming the file).
"""

import argparse
import json
import math
import os
import struct
import sys

PROG = "kindred_tree"
FORMAT = "kindred.manifest"
VERSION = 1


class KindredError(Exception):
    """An error reported as one line on stderr (exit code 1)."""


# --------------------------------------------------------------------------
# Arguments


def script_args(argv=None):
    """Arguments after "--" (Blender), else sys.argv[1:] (python SCRIPT ARGS)."""
    argv = list(sys.argv if argv is None else argv)
    if "--" in argv:
        return argv[argv.index("--") + 1:]
    if argv and os.path.abspath(argv[0]) == os.path.abspath(__file__):
        return argv[1:]
    return []  # inside Blender without "--": every argument is Blender's own


def parse_args(args):
    p = argparse.ArgumentParser(
        prog=PROG,
        description="Import a kindred manifest.json and its GLBs as a family tree.")
    p.add_argument("manifest", metavar="MANIFEST", help="path to manifest.json written by `kindred run`")
    p.add_argument("--blend", metavar="OUT.blend", help="save the scene to this .blend file")
    p.add_argument("--render", metavar="OUT.png", help="render a PNG preview (headless is fine)")
    p.add_argument("--engine", default="workbench",
                   choices=["workbench", "eevee", "cycles"],
                   help="render engine for --render (default: workbench)")
    p.add_argument("--spacing", type=float, default=None,
                   help="metres per layout unit along a row (default: 1.2 x the widest mesh)")
    p.add_argument("--row-spacing", type=float, default=None,
                   help="metres between generation rows (default: 1.6 x the tallest mesh)")
    p.add_argument("--resolution", type=int, nargs=2, metavar=("W", "H"), default=[1920, 1080],
                   help="render resolution in pixels (default: 1920 1080)")
    p.add_argument("--samples", type=int, default=16, help="samples for eevee/cycles (default: 16)")
    ns = p.parse_args(args)
    if ns.spacing is not None and not ns.spacing > 0:
        p.error("--spacing must be > 0")
    if ns.row_spacing is not None and not ns.row_spacing > 0:
        p.error("--row-spacing must be > 0")
    if ns.resolution[0] < 4 or ns.resolution[1] < 4:
        p.error("--resolution must be at least 4 4")
    return ns


# --------------------------------------------------------------------------
# Manifest


def _is_num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def load_manifest(path):
    try:
        with open(path, "rb") as f:
            raw = f.read()
    except FileNotFoundError:
        raise KindredError("%s: manifest not found" % path)
    except OSError as e:
        raise KindredError("%s: cannot read manifest: %s" % (path, e.strerror or e))
    try:
        data = json.loads(raw.decode("utf-8"))
    except UnicodeDecodeError as e:
        raise KindredError("%s: manifest is not UTF-8 text (byte %d)" % (path, e.start))
    except ValueError as e:
        lineno = getattr(e, "lineno", "?")
        colno = getattr(e, "colno", "?")
        msg = getattr(e, "msg", str(e))
        raise KindredError("%s: invalid JSON at line %s column %s: %s" % (path, lineno, colno, msg))
    validate_manifest(path, data)
    return data


def validate_manifest(path, m):
    def bad(field, what):
        raise KindredError("%s: %s: %s" % (path, field, what))

    if not isinstance(m, dict):
        bad("(top level)", "expected a JSON object")
    if m.get("format") != FORMAT:
        bad("format", "expected %r, found %r (is this a kindred manifest?)" % (FORMAT, m.get("format")))
    if m.get("version") != VERSION or isinstance(m.get("version"), bool):
        bad("version", "unsupported version %r (this script reads version %d)" % (m.get("version"), VERSION))
    inds = m.get("individuals")
    if not isinstance(inds, list) or not inds:
        bad("individuals", "expected a non-empty list")
    ids = set()
    for i, ind in enumerate(inds):
        f = "individuals[%d]" % i
        if not isinstance(ind, dict):
            bad(f, "expected an object")
        iid = ind.get("id")
        if not isinstance(iid, str) or not iid:
            bad(f + ".id", "expected a non-empty string")
        f = "individuals[%d] (%s)" % (i, iid)
        if iid in ids:
            bad(f + ".id", "duplicated id")
        ids.add(iid)
        if ind.get("sex") not in ("female", "male"):
            bad(f + ".sex", "expected \"female\" or \"male\", found %r" % (ind.get("sex"),))
        g = ind.get("generation")
        if not isinstance(g, int) or isinstance(g, bool) or g < 0:
            bad(f + ".generation", "expected an integer >= 0, found %r" % (g,))
        if not isinstance(ind.get("founder"), bool):
            bad(f + ".founder", "expected true or false")
        for k in ("father", "mother"):
            if k not in ind:
                bad(f + "." + k, "missing (use null for none)")
            if ind[k] is not None and (not isinstance(ind[k], str) or not ind[k]):
                bad(f + "." + k, "expected an id or null")
        if not isinstance(ind.get("mesh"), str) or not ind.get("mesh"):
            bad(f + ".mesh", "expected a relative path to a GLB")
        lay = ind.get("layout")
        if not (isinstance(lay, list) and len(lay) == 2 and all(_is_num(v) for v in lay)):
            bad(f + ".layout", "expected [x, y] numbers, found %r" % (lay,))
        for k in ("genotype", "phenotype"):
            if k in ind and not isinstance(ind[k], dict):
                bad(f + "." + k, "expected an object")
    for i, ind in enumerate(inds):
        for k in ("father", "mother"):
            if ind[k] is not None and ind[k] not in ids:
                bad("individuals[%d] (%s).%s" % (i, ind["id"], k), "unknown individual %r" % ind[k])
    couples = m.get("couples", [])
    if not isinstance(couples, list):
        bad("couples", "expected a list")
    for i, c in enumerate(couples):
        f = "couples[%d]" % i
        if not isinstance(c, dict):
            bad(f, "expected an object")
        for k in ("father", "mother"):
            if c.get(k) not in ids:
                bad(f + "." + k, "unknown individual %r" % (c.get(k),))
        ch = c.get("children", [])
        if not isinstance(ch, list) or any(x not in ids for x in ch):
            bad(f + ".children", "expected a list of known ids, found %r" % (ch,))


def check_glb(path, iid, manifest_path):
    """Fail early, naming the file, on a missing, truncated or non-GLB file."""
    where = "(mesh of individual %r in %s)" % (iid, manifest_path)
    if not os.path.isfile(path):
        raise KindredError("%s: GLB file not found %s" % (path, where))
    try:
        with open(path, "rb") as f:
            head = f.read(12)
        size = os.path.getsize(path)
    except OSError as e:
        raise KindredError("%s: cannot read GLB %s: %s" % (path, where, e.strerror or e))
    if len(head) < 12 or head[:4] != b"glTF":
        raise KindredError("%s: not a GLB file (no glTF binary header) %s" % (path, where))
    _magic, version, length = struct.unpack("<4sII", head)
    if version != 2:
        raise KindredError("%s: unsupported glTF version %d %s" % (path, version, where))
    if length != size:
        raise KindredError("%s: truncated or damaged GLB (header says %d bytes, file has %d) %s"
                           % (path, length, size, where))


# --------------------------------------------------------------------------
# Blender helpers


def fix_numpy_for_old_gltf():
    """Blender 3.4's glTF importer uses np.bool, removed in numpy 1.24."""
    import warnings
    try:
        import numpy as np
    except ImportError:
        return
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # numpy 1.24-1.26 warn on np.bool lookups
        if not hasattr(np, "bool"):
            np.bool = bool


def clear_scene(bpy):
    for coll in (bpy.data.objects, bpy.data.meshes, bpy.data.curves, bpy.data.cameras,
                 bpy.data.lights, bpy.data.materials, bpy.data.collections, bpy.data.images,
                 bpy.data.worlds):
        for item in list(coll):
            try:
                coll.remove(item)
            except Exception:
                pass


def op_props(op):
    return set(op.get_rna_type().properties.keys())


def import_glb(bpy, path):
    """Import one GLB; return the list of objects it created."""
    op = bpy.ops.import_scene.gltf
    props = op_props(op)
    wanted = {
        "merge_vertices": False,          # keep glTF vertices as they are
        "import_scene_as_collection": False,  # 4.5+: we make our own collections
        "import_scene_extras": True,       # 4.4+: node extras -> custom properties
        "import_select_created_objects": True,
        "import_shading": "NORMALS",
    }
    kwargs = {k: v for k, v in wanted.items() if k in props}
    before = set(bpy.data.objects)
    try:
        result = op(filepath=path, **kwargs)
    except Exception as e:  # RuntimeError from the operator, or importer bugs
        msg = str(e).strip().splitlines()
        raise KindredError("%s: glTF import failed: %s" % (path, msg[-1] if msg else type(e).__name__))
    if "FINISHED" not in result:
        raise KindredError("%s: glTF import failed (%s)" % (path, ", ".join(sorted(result))))
    created = [o for o in bpy.data.objects if o not in before]
    if not any(o.type == "MESH" for o in created):
        raise KindredError("%s: the GLB holds no mesh" % path)
    return created


def link_only(obj, coll):
    for c in list(obj.users_collection):
        c.objects.unlink(obj)
    coll.objects.link(obj)


def new_collection(bpy, name, parent):
    c = bpy.data.collections.new(name)
    parent.children.link(c)
    return c


def flat_material(bpy, name, rgba):
    mat = bpy.data.materials.new(name)
    mat.diffuse_color = rgba
    try:
        if bpy.app.version < (5, 0, 0):
            mat.use_nodes = True
        bsdf = mat.node_tree.nodes.get("Principled BSDF")
        if bsdf is not None:
            bsdf.inputs["Base Color"].default_value = rgba
            bsdf.inputs["Roughness"].default_value = 0.8
    except Exception:
        pass
    return mat


def sync_viewport_colors(mat):
    """Workbench (MATERIAL colour) shows diffuse_color: copy the glTF base colour."""
    try:
        nt = mat.node_tree
        if nt is None:
            return
        for node in nt.nodes:
            if node.type == "BSDF_PRINCIPLED":
                inp = node.inputs["Base Color"]
                if not inp.is_linked:
                    mat.diffuse_color = tuple(inp.default_value)
                return
    except Exception:
        pass


def world_bbox(objs):
    """(min xyz, max xyz) of the evaluated world-space bounding boxes of objs."""
    from mathutils import Vector
    lo = [math.inf] * 3
    hi = [-math.inf] * 3
    for o in objs:
        if o.type not in ("MESH", "CURVE", "FONT"):
            continue
        for corner in o.bound_box:
            w = o.matrix_world @ Vector(corner)
            for k in range(3):
                lo[k] = min(lo[k], w[k])
                hi[k] = max(hi[k], w[k])
    if lo[0] == math.inf:
        return None
    return lo, hi


def poly_curve(bpy, name, points, coll, mat, thickness):
    cu = bpy.data.curves.new(name, "CURVE")
    cu.dimensions = "3D"
    cu.bevel_depth = thickness
    cu.bevel_resolution = 2
    sp = cu.splines.new("POLY")
    sp.points.add(len(points) - 1)
    flat = []
    for p in points:
        flat.extend((p[0], p[1], p[2], 1.0))
    sp.points.foreach_set("co", flat)
    cu.materials.append(mat)
    ob = bpy.data.objects.new(name, cu)
    coll.objects.link(ob)
    return ob


# --------------------------------------------------------------------------
# Build


def build(bpy, ns):
    manifest_path = os.path.abspath(ns.manifest)
    m = load_manifest(manifest_path)
    base = os.path.dirname(manifest_path)
    inds = m["individuals"]

    glbs = {}
    for ind in inds:
        p = os.path.normpath(os.path.join(base, ind["mesh"]))
        check_glb(p, ind["id"], manifest_path)
        glbs[ind["id"]] = p

    fix_numpy_for_old_gltf()
    clear_scene(bpy)
    scene = bpy.context.scene
    root = scene.collection
    import_coll = new_collection(bpy, "kindred import", root)
    try:
        bpy.context.view_layer.active_layer_collection = \
            bpy.context.view_layer.layer_collection.children[import_coll.name]
    except Exception:
        pass

    gens = sorted({ind["generation"] for ind in inds})
    gen_coll = {g: new_collection(bpy, "Generation %d" % g, root) for g in gens}
    conn_coll = new_collection(bpy, "Connectors", root)
    label_coll = new_collection(bpy, "Labels", root)

    # Import every GLB and make one object per individual named by its id.
    people = {}
    for ind in inds:
        iid = ind["id"]
        created = import_glb(bpy, glbs[iid])
        roots = [o for o in created if o.parent is None or o.parent not in created]
        for mat in {s.material for o in created for s in getattr(o, "material_slots", []) if s.material}:
            sync_viewport_colors(mat)
        if len(roots) == 1 and roots[0].type == "MESH":
            obj = roots[0]
        else:
            obj = bpy.data.objects.new(iid, None)
            obj.empty_display_type = "PLAIN_AXES"
            for r in roots:
                r.parent = obj
        obj.name = iid
        if obj.name != iid:  # a name clash (e.g. mesh data or a leftover object)
            other = bpy.data.objects.get(iid)
            if other is not None and other is not obj:
                other.name = iid + ".clash"
            obj.name = iid
        for o in created:
            link_only(o, gen_coll[ind["generation"]])
        if obj not in created:
            gen_coll[ind["generation"]].objects.link(obj)
        # Manifest data as custom properties (genotype/phenotype as JSON).
        obj["kindred_id"] = iid
        obj["kindred_sex"] = ind["sex"]
        obj["kindred_generation"] = ind["generation"]
        obj["kindred_founder"] = ind["founder"]
        obj["kindred_father"] = ind["father"] or ""
        obj["kindred_mother"] = ind["mother"] or ""
        obj["kindred_mesh"] = ind["mesh"]
        obj["kindred_layout"] = [float(ind["layout"][0]), float(ind["layout"][1])]
        obj["kindred_genotype"] = json.dumps(ind.get("genotype", {}), sort_keys=True)
        obj["kindred_phenotype"] = json.dumps(ind.get("phenotype", {}), sort_keys=True)
        people[iid] = (obj, created)
    bpy.data.collections.remove(import_coll)

    # Sizes of the meshes (local bounding boxes, objects still at the origin).
    bpy.context.view_layer.update()
    boxes = {}
    for iid, (obj, created) in people.items():
        bb = world_bbox(created)
        lo, hi = bb
        loc = obj.matrix_world.translation
        boxes[iid] = ([lo[k] - loc[k] for k in range(3)], [hi[k] - loc[k] for k in range(3)])
    widest = max(hi[0] - lo[0] for lo, hi in boxes.values())
    tallest = max(hi[2] - lo[2] for lo, hi in boxes.values())
    widest = widest if widest > 1e-6 else 1.0
    tallest = tallest if tallest > 1e-6 else 1.0
    spacing = ns.spacing if ns.spacing else 1.2 * widest
    row_spacing = ns.row_spacing if ns.row_spacing else 1.6 * tallest
    scene["kindred_spacing"] = spacing
    scene["kindred_row_spacing"] = row_spacing
    scene["kindred_manifest"] = manifest_path
    scene["kindred_lineage"] = str(m.get("lineage", ""))
    scene["kindred_seed"] = str(m.get("seed", ""))

    # Place: x along the row, generation rows downwards.
    pos = {}
    for ind in inds:
        obj, _ = people[ind["id"]]
        x, y = ind["layout"]
        obj.location = (x * spacing, 0.0, -y * row_spacing)
        pos[ind["id"]] = (x * spacing, -y * row_spacing)
    bpy.context.view_layer.update()

    def box(iid):
        lo, hi = boxes[iid]
        px, pz = pos[iid]
        return (px + lo[0], pz + lo[2], px + hi[0], pz + hi[2])  # xmin, zmin, xmax, zmax

    thick = max(0.01, 0.012 * tallest)
    line_mat = flat_material(bpy, "kindred connector", (0.08, 0.08, 0.1, 1.0))
    text_mat = flat_material(bpy, "kindred label", (0.05, 0.05, 0.05, 1.0))
    front = -max(abs(b[0][1]) for b in boxes.values()) * 0.0  # connectors in the y=0 plane

    # Marriage and descent connectors.
    for c in m.get("couples", []):
        f, mo = c["father"], c["mother"]
        bf, bm = box(f), box(mo)
        zf = bf[1] + 0.55 * (bf[3] - bf[1])
        zm = bm[1] + 0.55 * (bm[3] - bm[1])
        if abs(pos[f][1] - pos[mo][1]) < 1e-6:  # same row: a level line
            zf = zm = (zf + zm) / 2
        left, right = (f, mo) if pos[f][0] <= pos[mo][0] else (mo, f)
        bl, br = box(left), box(right)
        zl = zf if left == f else zm
        zr = zm if left == f else zf
        xl = bl[2] + 0.02 * widest
        xr = br[0] - 0.02 * widest
        if xr <= xl:  # overlapping people: join their centres
            xl, xr = pos[left][0], pos[right][0]
        a = (xl, front, zl)
        b = (xr, front, zr)
        ob = poly_curve(bpy, "marriage:%s+%s" % (f, mo), [a, b], conn_coll, line_mat, thick)
        ob["kindred_father"] = f
        ob["kindred_mother"] = mo
        mid = ((a[0] + b[0]) / 2, front, (a[2] + b[2]) / 2)
        for ch in c.get("children", []):
            bc = box(ch)
            top = bc[3] + 0.06 * tallest
            cx = pos[ch][0]
            parents_low = min(bf[1], bm[1])
            bus = (parents_low + top) / 2 if top < parents_low else (mid[2] + top) / 2
            pts = [mid, (mid[0], front, bus), (cx, front, bus), (cx, front, top)]
            # Drop repeated points (a child straight under the midpoint).
            clean = [pts[0]]
            for p in pts[1:]:
                if max(abs(p[k] - clean[-1][k]) for k in range(3)) > 1e-6:
                    clean.append(p)
            if len(clean) == 1:
                clean.append((cx, front, top - 1e-3))
            ob = poly_curve(bpy, "descent:%s+%s->%s" % (f, mo, ch), clean, conn_coll, line_mat, thick)
            ob["kindred_father"] = f
            ob["kindred_mother"] = mo
            ob["kindred_child"] = ch

    # Labels beneath each individual.
    size = max(0.05, 0.07 * tallest)
    for ind in inds:
        iid = ind["id"]
        bx = box(iid)
        cu = bpy.data.curves.new("label:" + iid, "FONT")
        cu.body = "%s\n%s" % (iid, ind["sex"])
        cu.align_x = "CENTER"
        cu.align_y = "TOP"
        cu.size = size
        cu.materials.append(text_mat)
        ob = bpy.data.objects.new("label:" + iid, cu)
        ob.location = (pos[iid][0], front, bx[1] - 0.4 * size)
        ob.rotation_euler = (math.pi / 2, 0.0, 0.0)  # text faces -Y, the camera
        ob["kindred_id"] = iid
        label_coll.objects.link(ob)

    bpy.context.view_layer.update()

    # Camera framing everything, sun, plain world.
    everything = [o for o in scene.objects if o.type in ("MESH", "CURVE", "FONT")]
    lo, hi = world_bbox(everything)
    W, H = ns.resolution
    cx, cz = (lo[0] + hi[0]) / 2, (lo[2] + hi[2]) / 2
    bw, bh = max(hi[0] - lo[0], 1e-3), max(hi[2] - lo[2], 1e-3)
    cam_data = bpy.data.cameras.new("Tree Camera")
    cam_data.type = "ORTHO"
    cam_data.sensor_fit = "HORIZONTAL"
    cam_data.ortho_scale = max(bw, bh * W / H) * 1.08
    depth = max(hi[1] - lo[1], 1.0)
    cam_data.clip_start = 0.01
    cam_data.clip_end = 20.0 * depth + 100.0
    cam = bpy.data.objects.new("Tree Camera", cam_data)
    cam.location = (cx, lo[1] - 10.0 * depth - 10.0, cz)
    cam.rotation_euler = (math.pi / 2, 0.0, 0.0)
    root.objects.link(cam)
    scene.camera = cam

    sun_data = bpy.data.lights.new("Sun", "SUN")
    sun_data.energy = 3.0
    sun = bpy.data.objects.new("Sun", sun_data)
    sun.location = (cx, lo[1] - 5.0, hi[2] + 5.0)
    sun.rotation_euler = (math.radians(55), 0.0, math.radians(-20))
    root.objects.link(sun)

    bg = (0.92, 0.92, 0.90)
    world = bpy.data.worlds.new("kindred world")
    world.color = bg
    if bpy.app.version < (5, 0, 0):
        world.use_nodes = True
    try:
        if world.node_tree is not None:
            for node in world.node_tree.nodes:
                if node.type == "BACKGROUND":
                    node.inputs["Color"].default_value = bg + (1.0,)
                    node.inputs["Strength"].default_value = 1.0
    except Exception:
        pass
    scene.world = world

    r = scene.render
    r.resolution_x, r.resolution_y = W, H
    r.resolution_percentage = 100
    r.film_transparent = False
    r.dither_intensity = 0.0  # a plain background, no noise
    r.image_settings.file_format = "PNG"
    r.image_settings.color_mode = "RGB"
    try:
        scene.view_settings.view_transform = "Standard"
    except Exception:
        pass
    shading = scene.display.shading
    shading.light = "STUDIO"
    shading.color_type = "MATERIAL"
    return m, people


def set_engine(bpy, scene, engine, samples):
    if engine == "workbench":
        candidates = ["BLENDER_WORKBENCH"]
    elif engine == "cycles":
        candidates = ["CYCLES"]
    else:  # EEVEE is BLENDER_EEVEE_NEXT in 4.2-4.5, BLENDER_EEVEE before and after
        candidates = ["BLENDER_EEVEE_NEXT", "BLENDER_EEVEE"]
    ident = None
    for c in candidates:
        try:
            scene.render.engine = c
            ident = c
            break
        except TypeError:
            continue
    if ident is None:
        raise KindredError("render engine %r is not available in this Blender %s"
                           % (engine, bpy.app.version_string))
    if ident == "CYCLES":
        scene.cycles.device = "CPU"
        scene.cycles.samples = samples
        try:
            scene.cycles.use_denoising = False
        except Exception:
            pass
    elif ident.startswith("BLENDER_EEVEE"):
        try:
            scene.eevee.taa_render_samples = samples
        except Exception:
            pass


def main(argv=None):
    ns = parse_args(script_args(argv))
    import bpy

    build(bpy, ns)
    scene = bpy.context.scene
    if ns.blend:
        out = os.path.abspath(ns.blend)
        d = os.path.dirname(out)
        if d and not os.path.isdir(d):
            raise KindredError("%s: folder does not exist for --blend" % out)
        try:
            res = bpy.ops.wm.save_as_mainfile(filepath=out)
        except Exception as e:
            raise KindredError("%s: cannot save .blend: %s" % (out, str(e).strip()))
        if "FINISHED" not in res or not os.path.isfile(out):
            raise KindredError("%s: cannot save .blend" % out)
        print("%s: saved %s" % (PROG, out))
    if ns.render:
        out = os.path.abspath(ns.render)
        d = os.path.dirname(out)
        if d and not os.path.isdir(d):
            raise KindredError("%s: folder does not exist for --render" % out)
        set_engine(bpy, scene, ns.engine, ns.samples)
        scene.render.filepath = out
        try:
            bpy.ops.render.render(write_still=True)
        except Exception as e:
            raise KindredError("%s: render failed: %s" % (out, str(e).strip()))
        if not os.path.isfile(out):
            raise KindredError("%s: render wrote no file" % out)
        print("%s: rendered %s" % (PROG, out))
    return 0


def run():
    try:
        code = main()
    except KindredError as e:
        sys.stdout.flush()
        sys.stderr.write("%s: error: %s\n" % (PROG, e))
        sys.stderr.flush()
        code = 1
    except SystemExit as e:  # argparse
        code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
    except Exception as e:  # anything unexpected: still one line, non-zero
        import traceback
        traceback.print_exc()
        sys.stderr.write("%s: error: unexpected %s: %s\n" % (PROG, type(e).__name__, e))
        sys.stderr.flush()
        code = 1
    if code:
        sys.stdout.flush()
        sys.stderr.flush()
        # sys.exit inside Blender's --python does not always end Blender with
        # that code; os._exit does, in both run modes.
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
