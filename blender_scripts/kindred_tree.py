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
import sys

try:  # inside the kindred add-on package (rigged individuals: kindred_rig.py and kindred_rig_bpy.py)
    from . import kindred_common as kc, kindred_rig as kr, kindred_rig_bpy as kb
except ImportError:  # run as a script (or from `kindred tree`): kindred_common.py sits beside this file
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import kindred_common as kc, kindred_rig as kr, kindred_rig_bpy as kb  # noqa: E401

PROG = "kindred_tree"
FORMAT = "kindred.manifest"
VERSION = 1


class KindredError(Exception):
    """An error reported as one line on stderr (exit code 1)."""


# --------------------------------------------------------------------------
# Arguments


def script_args(argv=None):
    """Arguments after "--" (Blender), else sys.argv[1:] (python SCRIPT ARGS)."""
    return kc.script_args(argv, __file__)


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
    g = p.add_argument_group("portraits (head close-ups, front and three-quarter view)")
    g.add_argument("--portraits", metavar="OUT.png",
                   help="render every individual's head, front and three-quarter, laid out as the tree")
    g.add_argument("--contact-sheet", metavar="OUT.png",
                   help="render one couple and their children, front and three-quarter")
    g.add_argument("--couple", metavar="FATHER,MOTHER",
                   help="the couple of --contact-sheet (default: the couple of the last generation "
                        "with the most children)")
    g.add_argument("--tile", type=int, default=256, metavar="PX",
                   help="size of one head tile in pixels (default: 256)")
    g.add_argument("--three-quarter", type=float, default=40.0, metavar="DEG",
                   help="turn of the three-quarter view, degrees (default: 40; negative: other side)")
    g.add_argument("--lens", type=float, default=85.0, metavar="MM",
                   help="portrait focal length in mm on a 36 mm sensor (default: 85; 0: orthographic)")
    g.add_argument("--head-fraction", type=float, default=0.13, metavar="F",
                   help="the head is the top F of each mesh's height (default: 0.13)")
    kr.add_arguments(p)  # --pose, --expression
    ns = p.parse_args(args)
    if ns.couple is not None and not ns.contact_sheet:
        p.error("--couple needs --contact-sheet")
    if ns.couple is not None:
        parts = [x.strip() for x in ns.couple.split(",")]
        if len(parts) != 2 or not all(parts):
            p.error("--couple expects FATHER,MOTHER (two ids separated by a comma)")
        ns.couple = parts
    if not 32 <= ns.tile <= 2048:
        p.error("--tile must be between 32 and 2048")
    if not -89.0 <= ns.three_quarter <= 89.0:
        p.error("--three-quarter must be between -89 and 89 degrees")
    if ns.lens != 0 and not 10.0 <= ns.lens <= 1000.0:
        p.error("--lens must be 0 (orthographic) or between 10 and 1000 mm")
    if not 0.02 <= ns.head_fraction <= 0.5:
        p.error("--head-fraction must be between 0.02 and 0.5")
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
    return expressed_only(data)


def expressed_only(m):
    """Keeps the individuals with a mesh (`[output] express` leaves the
    others at `"mesh": null`), the couples of two of them and their expressed
    children; when some are left out, each generation's row is closed up in
    its layout order, so a sample of a population sits side by side."""
    inds = m["individuals"]
    kept = [i for i in inds if i.get("mesh")]
    if len(kept) == len(inds):
        return m
    if not kept:
        raise KindredError("the manifest expresses no individual (every mesh is null)")
    ids = {i["id"] for i in kept}
    # Rows close up too: the k-th generation kept takes the k-th row's height.
    row_y = sorted({float(i["layout"][1]) for i in inds})
    gens = sorted({i["generation"] for i in kept})
    rows = {}
    for ind in sorted(kept, key=lambda i: (i["generation"], i["layout"][0])):
        x = rows.get(ind["generation"], 0)
        rows[ind["generation"]] = x + 1
        k = gens.index(ind["generation"])
        y = row_y[k] if k < len(row_y) else float(ind["layout"][1])
        ind["layout"] = [float(x), y]
    couples = []
    for c in m.get("couples", []):
        if c["father"] in ids and c["mother"] in ids:
            couples.append(dict(c, children=[x for x in c.get("children", []) if x in ids]))
    m = dict(m, individuals=kept, couples=couples)
    # The rows were closed up: the shared connectors no longer fit them.
    m.pop("connectors", None)
    return m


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
        if "mesh" not in ind:
            bad(f + ".mesh", "missing (null when not expressed)")
        if ind.get("mesh") is not None and (not isinstance(ind.get("mesh"), str) or not ind.get("mesh")):
            bad(f + ".mesh", "expected a relative path to a GLB, or null (not expressed)")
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
    try:
        kc.check_glb_file(path, "(mesh of individual %r in %s)" % (iid, manifest_path))
    except kc.GlbError as e:
        raise KindredError(str(e))


# --------------------------------------------------------------------------
# Blender helpers


fix_numpy_for_old_gltf = kc.fix_numpy_for_old_gltf


def clear_scene(bpy):
    for coll in (bpy.data.objects, bpy.data.meshes, bpy.data.curves, bpy.data.cameras,
                 bpy.data.lights, bpy.data.materials, bpy.data.collections, bpy.data.images,
                 bpy.data.worlds):
        for item in list(coll):
            try:
                coll.remove(item)
            except Exception:
                pass


def import_glb(bpy, path):
    """Import one GLB; return the list of objects it created."""
    op = bpy.ops.import_scene.gltf
    kwargs = kc.filter_op_kwargs(op, kc.gltf_import_options())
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
# Tree geometry (pure: no bpy)


def tree_geometry(inds, couples, boxes, spacing, row_spacing, pos=None, connectors=None):
    """Where everything of the tree goes, in Blender world units (Z up, the
    tree in the y = 0 plane), from the layout and the meshes' local bounding
    boxes `boxes` {id: (lo xyz, hi xyz)}.

    `pos` {id: (x, z)} overrides an individual's place (the add-on passes the
    objects' current places, so connectors follow what the artist moved).
    `connectors` is the manifest's shared connector geometry (kindred's
    src/layout): its bar heights are used, with x following the people's
    places; without it (an older or hand-written manifest) every couple's bar
    sits in the middle of its gap.
    Returns a dict: pos {id: (x, z)}; marriages [(father, mother, [a, b])];
    descents [(father, mother, child, points)]; labels [(id, text, (x, y, z))];
    thickness (connector bevel), label_size, widest, tallest."""
    widest = max(hi[0] - lo[0] for lo, hi in boxes.values())
    tallest = max(hi[2] - lo[2] for lo, hi in boxes.values())
    widest = widest if widest > 1e-6 else 1.0
    tallest = tallest if tallest > 1e-6 else 1.0
    place = {}
    for ind in inds:
        x, y = ind["layout"]
        place[ind["id"]] = (x * spacing, -y * row_spacing)
    if pos:
        place.update({k: v for k, v in pos.items() if k in place})

    def box(iid):
        lo, hi = boxes[iid]
        px, pz = place[iid]
        return (px + lo[0], pz + lo[2], px + hi[0], pz + hi[2])  # xmin, zmin, xmax, zmax

    front = 0.0  # connectors in the y = 0 plane
    if connectors:
        marriages, descents = shared_geometry(connectors, couples, place, box, boxes, spacing,
                                              row_spacing, widest, tallest, front)
    else:
        marriages, descents = own_geometry(couples, place, box, widest, tallest, front)
    size = max(0.05, 0.07 * tallest)
    labels = []
    for ind in inds:
        iid = ind["id"]
        labels.append((iid, "%s\n%s" % (iid, ind["sex"]), (place[iid][0], front, box(iid)[1] - 0.4 * size)))
    return {"pos": place, "marriages": marriages, "descents": descents, "labels": labels,
            "thickness": max(0.01, 0.012 * tallest), "label_size": size,
            "widest": widest, "tallest": tallest}


def descent_line(mid, level, cx, top, front):
    """The polyline from a couple's midpoint down to `level`, across to the
    child's x and down to `top` above its head, without repeated points (a
    child straight under the midpoint)."""
    pts = [mid, (mid[0], front, level), (cx, front, level), (cx, front, top)]
    clean = [pts[0]]
    for p in pts[1:]:
        if max(abs(p[k] - clean[-1][k]) for k in range(3)) > 1e-6:
            clean.append(p)
    if len(clean) == 1:
        clean.append((cx, front, top - 1e-3))
    return clean


def own_geometry(couples, place, box, widest, tallest, front):
    """Connectors of a manifest without "connectors": every couple's bar in
    the middle of its gap (bars of two families may merge)."""
    marriages, descents = [], []
    for c in couples:
        f, mo = c["father"], c["mother"]
        if f not in place or mo not in place:
            continue
        bf, bm = box(f), box(mo)
        zf = bf[1] + 0.55 * (bf[3] - bf[1])
        zm = bm[1] + 0.55 * (bm[3] - bm[1])
        if abs(place[f][1] - place[mo][1]) < 1e-6:  # same row: a level line
            zf = zm = (zf + zm) / 2
        left, right = (f, mo) if place[f][0] <= place[mo][0] else (mo, f)
        bl, br = box(left), box(right)
        zl = zf if left == f else zm
        zr = zm if left == f else zf
        xl = bl[2] + 0.02 * widest
        xr = br[0] - 0.02 * widest
        if xr <= xl:  # overlapping people: join their centres
            xl, xr = place[left][0], place[right][0]
        a = (xl, front, zl)
        b = (xr, front, zr)
        marriages.append((f, mo, [a, b]))
        mid = ((a[0] + b[0]) / 2, front, (a[2] + b[2]) / 2)
        for ch in c.get("children", []):
            if ch not in place:
                continue
            bc = box(ch)
            top = bc[3] + 0.06 * tallest
            cx = place[ch][0]
            parents_low = min(bf[1], bm[1])
            bus = (parents_low + top) / 2 if top < parents_low else (mid[2] + top) / 2
            descents.append((f, mo, ch, descent_line(mid, bus, cx, top, front)))
    return marriages, descents


def shared_geometry(connectors, couples, place, box, boxes, spacing, row_spacing, widest, tallest, front):
    """The manifest's "connectors" (layout units): one marriage line per
    couple between the spouses' boxes, and per child its descent line, its
    stretch of the sibship bar at the bar's own height, and its drop to the
    child's top. Heights come from the connectors (layout y maps to height
    like a person's row, centred on the people's mid-height); x follows the
    people's places, so connectors follow what the artist moved."""
    centres = [lo[2] + 0.55 * (hi[2] - lo[2]) for lo, hi in boxes.values()]
    zc = sum(centres) / len(centres)

    def Z(v):
        return -v * row_spacing + zc

    segs = {}
    for seg in connectors:
        segs.setdefault((seg["father"], seg["mother"]), []).append(seg)
    marriages, descents = [], []
    for c in couples:
        f, mo = c["father"], c["mother"]
        if f not in place or mo not in place:
            continue
        own = segs.get((f, mo), [])
        mar = next((seg for seg in own if seg["kind"] == "marriage"), None)
        if mar is None:
            raise KindredError("manifest connectors: no marriage line for %s+%s" % (f, mo))
        left, right = (f, mo) if place[f][0] <= place[mo][0] else (mo, f)
        xl = box(left)[2] + 0.02 * widest
        xr = box(right)[0] - 0.02 * widest
        if xr <= xl:  # overlapping people: join their centres
            xl, xr = place[left][0], place[right][0]
        a, b = (xl, front, Z(mar["from"][1])), (xr, front, Z(mar["to"][1]))
        marriages.append((f, mo, [a, b]))
        mid = ((a[0] + b[0]) / 2, front, (a[2] + b[2]) / 2)
        for seg in own:
            if seg["kind"] != "drop" or seg.get("child") not in place:
                continue
            ch = seg["child"]
            bar = Z(seg["from"][1])
            top = box(ch)[3] + 0.06 * tallest
            cx = place[ch][0]
            descents.append((f, mo, ch, descent_line(mid, bar, cx, top, front)))
    return marriages, descents


def tree_spacing(boxes, spacing=None, row_spacing=None):
    """Metres per layout unit along a row and between rows: the options, or
    1.2 x the widest and 1.6 x the tallest mesh."""
    widest = max(hi[0] - lo[0] for lo, hi in boxes.values())
    tallest = max(hi[2] - lo[2] for lo, hi in boxes.values())
    widest = widest if widest > 1e-6 else 1.0
    tallest = tallest if tallest > 1e-6 else 1.0
    return (spacing if spacing else 1.2 * widest, row_spacing if row_spacing else 1.6 * tallest)


def camera_frame(lo, hi, width, height):
    """Orthographic camera framing the world box (lo, hi), looking along +Y:
    (location, ortho_scale, clip_end)."""
    cx, cz = (lo[0] + hi[0]) / 2, (lo[2] + hi[2]) / 2
    bw, bh = max(hi[0] - lo[0], 1e-3), max(hi[2] - lo[2], 1e-3)
    depth = max(hi[1] - lo[1], 1.0)
    return (cx, lo[1] - 10.0 * depth - 10.0, cz), max(bw, bh * width / height) * 1.08, 20.0 * depth + 100.0


# --------------------------------------------------------------------------
# Build (bpy object creation)


def set_person_props(obj, ind):
    """Manifest data as custom properties (genotype/phenotype as JSON)."""
    iid = ind["id"]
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


def import_person(bpy, path, iid, coll):
    """Import one individual's GLB into `coll` as one object named exactly
    `iid` (the mesh, or an empty parenting all the GLB held): (obj, created)."""
    created = import_glb(bpy, path)
    rigged = kb.tidy_rig(bpy, created, iid, path)  # a skinned mesh, parented to its armature <iid>_rig
    roots = [o for o in created if o.parent is None or o.parent not in created]
    for mat in {s.material for o in created for s in getattr(o, "material_slots", []) if s.material}:
        sync_viewport_colors(mat)
    if rigged is not None or len(roots) == 1 and roots[0].type == "MESH":
        obj = roots[0] if rigged is None else rigged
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
        link_only(o, coll)
    if obj not in created:
        coll.objects.link(obj)
    return obj, created


def local_bbox(bpy, obj, created):
    """The bounding box of an individual's objects relative to its origin."""
    bpy.context.view_layer.update()
    lo, hi = world_bbox(created)
    loc = obj.matrix_world.translation
    return ([lo[k] - loc[k] for k in range(3)], [hi[k] - loc[k] for k in range(3)])


def make_connectors(bpy, geo, coll, mat):
    """Curve objects for the marriages and descents of tree_geometry()."""
    thick = geo["thickness"]
    for f, mo, pts in geo["marriages"]:
        ob = poly_curve(bpy, "marriage:%s+%s" % (f, mo), pts, coll, mat, thick)
        ob["kindred_father"] = f
        ob["kindred_mother"] = mo
    for f, mo, ch, pts in geo["descents"]:
        ob = poly_curve(bpy, "descent:%s+%s->%s" % (f, mo, ch), pts, coll, mat, thick)
        ob["kindred_father"] = f
        ob["kindred_mother"] = mo
        ob["kindred_child"] = ch


def make_labels(bpy, geo, coll, mat):
    """Text objects beneath each individual, facing the camera (-Y)."""
    for iid, text, loc in geo["labels"]:
        cu = bpy.data.curves.new("label:" + iid, "FONT")
        cu.body = text
        cu.align_x = "CENTER"
        cu.align_y = "TOP"
        cu.size = geo["label_size"]
        cu.materials.append(mat)
        ob = bpy.data.objects.new("label:" + iid, cu)
        ob.location = loc
        ob.rotation_euler = (math.pi / 2, 0.0, 0.0)
        ob["kindred_id"] = iid
        coll.objects.link(ob)


class TreeBuilder:
    """Imports a manifest as the family tree in steps, so the add-on can import
    one individual per timer tick without freezing Blender: start(), then
    step() until it returns False, then finish(). build() runs them at once."""

    def __init__(self, bpy, manifest_path, spacing=None, row_spacing=None, resolution=(1920, 1080),
                 clear=True):
        self.bpy = bpy
        self.manifest_path = os.path.abspath(manifest_path)
        self.spacing, self.row_spacing = spacing, row_spacing
        self.resolution = resolution
        self.clear = clear
        self.people = {}
        self.boxes = {}
        self.next = 0

    def start(self):
        bpy = self.bpy
        self.m = m = load_manifest(self.manifest_path)
        base = os.path.dirname(self.manifest_path)
        self.inds = m["individuals"]
        self.glbs = {}
        self.packed = set()  # ids whose mesh is a node of a pack part
        self.parts = {}  # pack part path -> kc.PackPart, read when first needed
        checked = set()  # a pack's parts are each checked once
        for ind in self.inds:
            p = os.path.normpath(os.path.join(base, ind["mesh"]))
            if p not in checked:
                check_glb(p, ind["id"], self.manifest_path)
                checked.add(p)
            self.glbs[ind["id"]] = p
            if kc.is_pack_mesh(ind["mesh"]):
                self.packed.add(ind["id"])
        fix_numpy_for_old_gltf()
        if self.clear:
            clear_scene(bpy)
        root = bpy.context.scene.collection
        self.gen_coll = {g: new_collection(bpy, "Generation %d" % g, root)
                         for g in sorted({ind["generation"] for ind in self.inds})}
        self.conn_coll = new_collection(bpy, "Connectors", root)
        self.label_coll = new_collection(bpy, "Labels", root)
        return len(self.inds)

    def step(self):
        """Import the next individual; False when all are in."""
        if self.next >= len(self.inds):
            return False
        ind = self.inds[self.next]
        self.next += 1
        coll = self.gen_coll[ind["generation"]]
        if ind["id"] in self.packed:
            obj, created = self.pack_person(ind["id"], coll)
        else:
            obj, created = import_person(self.bpy, self.glbs[ind["id"]], ind["id"], coll)
        set_person_props(obj, ind)
        self.people[ind["id"]] = (obj, created)
        self.boxes[ind["id"]] = local_bbox(self.bpy, obj, created)
        return self.next < len(self.inds)

    def pack_person(self, iid, coll):
        """An individual of a crowd pack: its node of the part expanded into
        an object with shape keys (importing the part would bring in all of
        its nodes, sharing one mesh and so one set of shape-key values)."""
        path = self.glbs[iid]
        if path not in self.parts:
            try:
                self.parts[path] = kc.PackPart(path)
            except kc.GlbError as e:
                raise KindredError(str(e))
        part = self.parts[path]
        if iid not in part.nodes:
            raise KindredError("%s: no node named %r (the mesh of individual %r in %s)"
                               % (path, iid, iid, self.manifest_path))
        obj = kc.pack_object(self.bpy, part, iid, coll)
        if obj.name != iid:  # a name clash with a leftover object
            other = self.bpy.data.objects.get(iid)
            if other is not None and other is not obj:
                other.name = iid + ".clash"
            obj.name = iid
        for slot in obj.material_slots:
            if slot.material:
                sync_viewport_colors(slot.material)
        return obj, [obj]

    def finish(self):
        bpy = self.bpy
        scene = bpy.context.scene
        spacing, row_spacing = tree_spacing(self.boxes, self.spacing, self.row_spacing)
        scene["kindred_spacing"] = spacing
        scene["kindred_row_spacing"] = row_spacing
        scene["kindred_manifest"] = self.manifest_path
        scene["kindred_lineage"] = str(self.m.get("lineage", ""))
        scene["kindred_seed"] = str(self.m.get("seed", ""))
        geo = tree_geometry(self.inds, self.m.get("couples", []), self.boxes, spacing, row_spacing,
                            connectors=self.m.get("connectors"))
        for iid, (obj, _) in self.people.items():
            x, z = geo["pos"][iid]
            kb.mover(obj).location = (x, 0.0, z)  # a rigged individual's armature
        bpy.context.view_layer.update()
        line_mat = flat_material(bpy, "kindred connector", (0.08, 0.08, 0.1, 1.0))
        text_mat = flat_material(bpy, "kindred label", (0.05, 0.05, 0.05, 1.0))
        make_connectors(bpy, geo, self.conn_coll, line_mat)
        make_labels(bpy, geo, self.label_coll, text_mat)
        bpy.context.view_layer.update()
        frame_tree(bpy, scene, self.resolution)
        return self.m, self.people


def frame_tree(bpy, scene, resolution):
    """Camera framing everything kindred made, a sun, a plain world, still
    settings (replacing a previous tree camera, sun and world)."""
    root = scene.collection
    everything = [o for o in scene.objects if o.type in ("MESH", "CURVE", "FONT")]
    lo, hi = world_bbox(everything)
    W, H = resolution
    loc, scale, clip_end = camera_frame(lo, hi, W, H)
    for name in ("Tree Camera", "Sun"):
        old = bpy.data.objects.get(name)
        if old is not None:
            bpy.data.objects.remove(old)
    cam_data = bpy.data.cameras.new("Tree Camera")
    cam_data.type = "ORTHO"
    cam_data.sensor_fit = "HORIZONTAL"
    cam_data.ortho_scale = scale
    cam_data.clip_start = 0.01
    cam_data.clip_end = clip_end
    cam = bpy.data.objects.new("Tree Camera", cam_data)
    cam.location = loc
    cam.rotation_euler = (math.pi / 2, 0.0, 0.0)
    root.objects.link(cam)
    scene.camera = cam

    sun_data = bpy.data.lights.new("Sun", "SUN")
    sun_data.energy = 3.0
    sun = bpy.data.objects.new("Sun", sun_data)
    sun.location = (loc[0], lo[1] - 5.0, hi[2] + 5.0)
    sun.rotation_euler = (math.radians(55), 0.0, math.radians(-20))
    root.objects.link(sun)

    bg = (0.92, 0.92, 0.90)
    scene.world = plain_world(bpy, "kindred world", bg, bg, 1.0)

    still_settings(scene, W, H, transparent=False)
    shading = scene.display.shading
    shading.light = "STUDIO"
    shading.color_type = "MATERIAL"


def build(bpy, ns):
    """Import ns.manifest as the family tree (the whole scene is replaced)."""
    tb = TreeBuilder(bpy, ns.manifest, ns.spacing, ns.row_spacing, tuple(ns.resolution))
    tb.start()
    while tb.step():
        pass
    return tb.finish()


def plain_world(bpy, name, colour, background, strength):
    """A world of one colour: `colour` for Workbench, and a background node of
    `background` at `strength` for EEVEE and Cycles (node worlds are always
    on from 5.0, opt-in before)."""
    world = bpy.data.worlds.new(name)
    world.color = colour
    if bpy.app.version < (5, 0, 0):
        world.use_nodes = True
    try:
        if world.node_tree is not None:
            for node in world.node_tree.nodes:
                if node.type == "BACKGROUND":
                    node.inputs["Color"].default_value = tuple(background) + (1.0,)
                    node.inputs["Strength"].default_value = strength
    except Exception:
        pass
    return world


def still_settings(scene, width, height, transparent):
    """A W x H PNG, 8-bit, plain colours (no dither, Standard view transform);
    RGBA on a transparent film, or RGB."""
    r = scene.render
    r.resolution_x, r.resolution_y = width, height
    r.resolution_percentage = 100
    r.film_transparent = transparent
    r.dither_intensity = 0.0  # a plain background, no noise
    r.image_settings.file_format = "PNG"
    r.image_settings.color_mode = "RGBA" if transparent else "RGB"
    r.image_settings.color_depth = "8"
    try:
        scene.view_settings.view_transform = "Standard"
    except Exception:
        pass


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


# --------------------------------------------------------------------------
# Portraits: head close-ups composed into one PNG
#
# Each head is rendered alone into a square tile (front, then three-quarter)
# in a scene of its own, so the tree scene is left as it was; the tiles are
# pasted with numpy onto a canvas laid out like the tree, connectors are drawn
# there, and the labels come from one render of text objects. Sheet geometry
# (pixels, T = --tile), also in docs/blender.md:
#   gap between a person's two tiles G = T // 16; cell width CW = 2T + G;
#   label strip LH = T // 4 under the tiles; cell height CH = T + LH;
#   one layout unit along a row PX = CW + T // 2; one row PY = CH + T // 2;
#   margin M = T // 4 all round; title strip TH = T // 4 at the top;
#   a cell's top-left corner = (M + rnd((x - xmin) PX), M + TH + rnd((y - ymin) PY));
#   W = 2M + rnd((xmax - xmin) PX) + CW;  H = 2M + TH + rnd((ymax - ymin) PY) + CH.

VIEWS = ("front", "three_quarter")
SHEET_BG = (0.955, 0.952, 0.940)
TILE_BG = (0.80, 0.81, 0.82)
INK = (0.10, 0.10, 0.12)  # sRGB
NOTE = (0.45, 0.45, 0.47)


def rnd(v):
    return int(math.floor(v + 0.5))


def sheet_geometry(tile):
    T = tile
    g = {"T": T, "G": T // 16, "LH": T // 4, "M": T // 4, "TH": T // 4}
    g["CW"] = 2 * T + g["G"]
    g["CH"] = T + g["LH"]
    g["PX"] = g["CW"] + T // 2
    g["PY"] = g["CH"] + T // 2
    return g


def sheet_cells(layout, tile):
    """layout: {id: (x, y)} -> (width, height, {id: (left, top)}) in pixels."""
    g = sheet_geometry(tile)
    xs = [p[0] for p in layout.values()]
    ys = [p[1] for p in layout.values()]
    xmin, ymin = min(xs), min(ys)
    cells = {iid: (g["M"] + rnd((x - xmin) * g["PX"]), g["M"] + g["TH"] + rnd((y - ymin) * g["PY"]))
             for iid, (x, y) in layout.items()}
    w = 2 * g["M"] + rnd((max(xs) - xmin) * g["PX"]) + g["CW"]
    h = 2 * g["M"] + g["TH"] + rnd((max(ys) - ymin) * g["PY"]) + g["CH"]
    return w, h, cells, g


def mesh_world_vertices(objs):
    """World vertices of the meshes as evaluated (shape keys and modifiers
    applied: a pack's individuals are shape-keyed)."""
    import bpy
    import numpy as np
    deps = bpy.context.evaluated_depsgraph_get()
    parts = []
    for o in objs:
        if o.type != "MESH" or len(o.data.vertices) == 0:
            continue
        ev = o.evaluated_get(deps)
        me = ev.to_mesh()
        n = len(me.vertices)
        co = np.empty(n * 3, dtype=np.float32)
        me.vertices.foreach_get("co", co)
        ev.to_mesh_clear()
        mw = np.array([list(row) for row in o.matrix_world], dtype=np.float64)
        parts.append(co.reshape(n, 3).astype(np.float64) @ mw[:3, :3].T + mw[:3, 3])
    if not parts:
        return None
    return np.concatenate(parts)


def head_vertices(objs, fraction):
    """World vertices of the top `fraction` of the meshes' height (Z up; rigged: kindred_rig_bpy)."""
    return kb.head_vertices(objs, fraction, mesh_world_vertices)


def view_basis(angle_deg):
    """(right, up, forward) of a camera turned angle_deg about Z from the front
    view (front: the camera at -Y looking along +Y, at the glTF face)."""
    import numpy as np
    t = math.radians(angle_deg)
    fwd = np.array([-math.sin(t), math.cos(t), 0.0])
    right = np.array([math.cos(t), math.sin(t), 0.0])
    up = np.array([0.0, 0.0, 1.0])
    return right, up, fwd


FILL_W = 0.80  # the head's width covers at most this share of the tile
FILL_H = 0.86  # its height at most this share
HEADROOM = 0.06  # free share of the tile above the crown; the neck leaves at the bottom


def frame_head(cam, head, angle_deg, lens):
    """Point cam at the head vertices from angle_deg, perspective (lens mm on
    a 36 mm sensor) or orthographic (lens 0): the head is centred across, its
    crown HEADROOM below the top edge, and it fills FILL_W / FILL_H of the
    square frame (whichever binds)."""
    import numpy as np
    from mathutils import Vector
    right, up, fwd = view_basis(angle_deg)
    lo, hi = head.min(axis=0), head.max(axis=0)
    c = (lo + hi) / 2
    rel = head - c
    r, u, f = rel @ right, rel @ up, rel @ fwd
    size = float((hi - lo).max()) or 1.0
    cd = cam.data
    cd.sensor_fit = "HORIZONTAL"
    cd.sensor_width = 36.0

    def need(u0, u1, v0, v1):  # frame side needed, in the units of the extents
        return max((u1 - u0) / FILL_W, (v1 - v0) / FILL_H)

    if lens <= 0:
        cd.type = "ORTHO"
        side = need(r.min(), r.max(), u.min(), u.max())
        cd.ortho_scale = side
        cd.shift_x = cd.shift_y = 0.0
        rc = (r.min() + r.max()) / 2
        uc = u.max() + HEADROOM * side - side / 2
        dist = 4.0 * size + 1.0
        loc = c + rc * right + uc * up - dist * fwd
    else:
        cd.type = "PERSP"
        cd.lens = lens
        side = 36.0 / lens  # frame side at unit depth

        def extents(d):
            depth = f + d
            pu, pv = r / depth, u / depth
            return pu.min(), pu.max(), pv.min(), pv.max()

        near = float(-f.min()) + 1e-3
        a, b = near, near + 1000.0 * size
        for _ in range(80):  # the extents shrink as the camera backs off
            mid = (a + b) / 2
            if need(*extents(mid)) > side:
                a = mid
            else:
                b = mid
        dist = b
        u0, u1, v0, v1 = extents(dist)
        cd.shift_x = ((u0 + u1) / 2) / side
        cd.shift_y = (v1 + HEADROOM * side - side / 2) / side
        loc = c - dist * fwd
    cd.clip_start = max(1e-3, 0.02 * size)
    cd.clip_end = float(dist + 20 * size + 10)
    cam.location = Vector([float(x) for x in loc])
    cam.rotation_euler = (math.pi / 2, 0.0, math.radians(angle_deg))


def light_towards(obj, direction):
    """Rotate a light object (parented to the camera) so that it comes from
    `direction` in camera space (x right, y up, z towards the viewer)."""
    from mathutils import Vector
    obj.rotation_euler = Vector(direction).normalized().to_track_quat("Z", "Y").to_euler()


def portrait_scene(bpy, ns):
    """A scene of its own for the head tiles: camera, key and fill light
    (following the camera), grey world, transparent film."""
    s = bpy.data.scenes.new("kindred portraits")
    still_settings(s, ns.tile, ns.tile, transparent=True)
    cam = bpy.data.objects.new("Portrait Camera", bpy.data.cameras.new("Portrait Camera"))
    s.collection.objects.link(cam)
    s.camera = cam
    for name, direction, energy in (("Key", (-0.55, 0.45, 1.0), 2.2), ("Fill", (0.9, 0.05, 0.55), 0.5)):
        ld = bpy.data.lights.new("Portrait " + name, "SUN")
        ld.energy = energy
        try:
            ld.angle = math.radians(12)
        except Exception:
            pass
        lo = bpy.data.objects.new("Portrait " + name, ld)
        s.collection.objects.link(lo)
        lo.parent = cam
        light_towards(lo, direction)
        lo["kindred_direction"] = list(direction)
    s.world = plain_world(bpy, "kindred portrait world", (0.25, 0.25, 0.25), (0.5, 0.5, 0.5), 0.25)
    set_engine(bpy, s, ns.engine, ns.samples)
    sh = s.display.shading
    sh.light = "STUDIO"
    sh.color_type = "MATERIAL"
    names = {l.name for l in bpy.context.preferences.studio_lights}
    if "basic.sl" in names:  # a soft key from the upper left, with a rim: reads on dark skin too
        sh.studio_light = "basic.sl"
    try:
        sh.use_world_space_lighting = False  # the lighting turns with the camera
        sh.show_specular_highlight = True
        sh.show_cavity = True
        sh.cavity_type = "WORLD"
        sh.cavity_ridge_factor = 0.5
        sh.cavity_valley_factor = 0.8
    except Exception:
        pass
    if s.render.engine == "BLENDER_WORKBENCH":
        s.view_settings.exposure = 0.25
    return s, cam


def render_still(bpy, scene, path):
    scene.render.filepath = path
    try:
        bpy.ops.render.render(write_still=True, scene=scene.name)
    except Exception as e:
        raise KindredError("%s: render failed: %s" % (path, str(e).strip()))
    if not os.path.isfile(path):
        raise KindredError("%s: render wrote no file" % path)


def load_rgba(bpy, path):
    """A PNG as a top-down HxWx4 float array (straight alpha, as stored)."""
    import numpy as np
    img = bpy.data.images.load(path)
    try:
        w, h = img.size
        px = np.empty(w * h * 4, dtype=np.float32)
        img.pixels.foreach_get(px)
    finally:
        bpy.data.images.remove(img)
    return px.reshape(h, w, 4)[::-1]


def write_png(path, rgb):
    """Write an HxWx3 float array (0..1, sRGB) as an 8-bit RGB PNG."""
    import numpy as np
    import zlib
    import struct
    a = np.clip(np.rint(rgb * 255.0), 0, 255).astype(np.uint8)
    h, w = a.shape[:2]
    raw = np.concatenate([np.zeros((h, 1), np.uint8), a.reshape(h, w * 3)], axis=1).tobytes()

    def chunk(t, body):
        return struct.pack(">I", len(body)) + t + body + struct.pack(">I", zlib.crc32(t + body) & 0xFFFFFFFF)

    data = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))
    tmp = path + ".part"
    try:
        with open(tmp, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    except OSError as e:
        raise KindredError("%s: cannot write PNG: %s" % (path, e.strerror or e))


class Portraits:
    """Renders head tiles on demand (each once) and composes sheets."""

    def __init__(self, bpy, ns, manifest, people):
        import tempfile
        self.bpy, self.ns, self.m, self.people = bpy, ns, manifest, people
        self.tmp = tempfile.mkdtemp(prefix="kindred-portraits-")
        self.scene, self.cam = portrait_scene(bpy, ns)
        self.tiles = {}
        self.heads = {}
        self.seconds = 0.0

    def close(self):
        import shutil
        shutil.rmtree(self.tmp, ignore_errors=True)
        try:
            self.bpy.data.scenes.remove(self.scene)
        except Exception:
            pass

    def tile(self, iid, view):
        import time
        key = (iid, view)
        if key in self.tiles:
            return self.tiles[key]
        bpy = self.bpy
        obj, created = self.people[iid]
        objs = list(created) + ([obj] if obj not in created else [])
        if iid not in self.heads:
            head = head_vertices(objs, self.ns.head_fraction)
            if head is None or len(head) < 4:
                raise KindredError("%s: individual %r has no mesh vertices to frame"
                                   % (obj.get("kindred_mesh", iid), iid))
            self.heads[iid] = head
        angle = 0.0 if view == "front" else self.ns.three_quarter
        frame_head(self.cam, self.heads[iid], angle, self.ns.lens)
        for light in self.cam.children:  # the key stays on the side the face turns to
            d = list(light["kindred_direction"])
            light_towards(light, (-d[0] if angle < 0 else d[0], d[1], d[2]))
        for o in objs:
            self.scene.collection.objects.link(o)
        t0 = time.time()
        path = os.path.join(self.tmp, "%d-%s.png" % (len(self.tiles), view))
        try:
            render_still(bpy, self.scene, path)
        finally:
            for o in objs:
                self.scene.collection.objects.unlink(o)
        self.seconds += time.time() - t0
        px = load_rgba(bpy, path)
        os.remove(path)
        self.tiles[key] = px
        return px

    def sheet(self, out, layout, couples, title):
        """layout {id: (x, y)}; couples [(father, mother, [children])] among them."""
        import numpy as np
        import time
        T = self.ns.tile
        W, H, cells, g = sheet_cells(layout, T)
        canvas = np.empty((H, W, 3), dtype=np.float32)
        canvas[:] = SHEET_BG
        ink = np.array(INK, dtype=np.float32)
        th = max(2, T // 64)

        def hline(x0, x1, y):
            x0, x1 = sorted((int(x0), int(x1)))
            canvas[max(0, y - th // 2):y - th // 2 + th, max(0, x0 - th // 2):x1 + th - th // 2] = ink

        def vline(x, y0, y1):
            y0, y1 = sorted((int(y0), int(y1)))
            canvas[max(0, y0 - th // 2):y1 + th - th // 2, max(0, x - th // 2):x - th // 2 + th] = ink

        # Connectors first: tiles and labels go over them.
        for kind, a, b, c in connector_segments(cells, couples, g):
            if kind == "h":
                hline(a, b, c)
            else:
                vline(a, b, c)

        t0 = time.time()
        for iid, (x, y) in cells.items():
            canvas[y:y + T, x:x + g["CW"]] = SHEET_BG
            for k, view in enumerate(VIEWS):
                px = self.tile(iid, view)
                tx = x + k * (T + g["G"])
                a = px[..., 3:4]
                canvas[y:y + T, tx:tx + T] = px[..., :3] * a + np.array(TILE_BG, np.float32) * (1 - a)
        self.compose_labels(canvas, cells, g, title)
        write_png(out, canvas)
        return W, H, time.time() - t0

    def compose_labels(self, canvas, cells, g, title):
        """Id labels and the title, from text objects: the labels are rendered
        stacked in one narrow image (cheap: a full-sheet render costs ~10x
        more), the title in a strip of its own, then blended in."""
        import numpy as np
        H, W = canvas.shape[:2]
        T, LH = g["T"], g["LH"]
        AW = min(W, g["PX"])
        by_id = {i["id"]: i for i in self.m["individuals"]}
        order = list(cells)
        texts = []
        for k, iid in enumerate(order):
            ind = by_id[iid]
            note = "%s, generation %d%s" % (ind["sex"], ind["generation"],
                                             ", founder" if ind["founder"] else "")
            texts.append((iid, AW / 2.0, k * LH + 0.10 * LH, 0.46 * LH, INK))
            texts.append((note, AW / 2.0, k * LH + 0.60 * LH, 0.28 * LH, NOTE))
        atlas = self.render_texts(AW, LH * len(order), texts, "labels")
        for k, iid in enumerate(order):
            x, y = cells[iid]
            x0 = x + g["CW"] // 2 - AW // 2
            blend_over(canvas, atlas[k * LH:(k + 1) * LH], x0, y + T)
        if title:
            strip = self.render_texts(W, g["TH"], [(title, W / 2.0, 0.2 * g["TH"], 0.55 * g["TH"], INK)],
                                      "title")
            blend_over(canvas, strip, 0, g["M"] // 2)

    def render_texts(self, W, H, texts, name):
        """Render [(body, centre x, top y, size, sRGB colour)] (pixels, y down)
        into a WxH RGBA array: Workbench, flat light, transparent film."""
        bpy = self.bpy
        s = bpy.data.scenes.new("kindred portrait " + name)
        made = []
        try:
            still_settings(s, W, H, transparent=True)
            set_engine(bpy, s, "workbench", 1)
            s.display.shading.light = "FLAT"
            s.display.shading.color_type = "MATERIAL"
            cd = bpy.data.cameras.new("Label Camera")
            cd.type = "ORTHO"
            cd.sensor_fit = "AUTO"
            cd.ortho_scale = float(max(W, H))
            cd.clip_start, cd.clip_end = 1.0, 100.0
            cam = bpy.data.objects.new("Label Camera", cd)
            cam.location = (W / 2.0, -10.0, -H / 2.0)
            cam.rotation_euler = (math.pi / 2, 0.0, 0.0)
            s.collection.objects.link(cam)
            s.camera = cam
            made += [cam, cd]
            mats = {}
            for body, x, y, size, colour in texts:
                if colour not in mats:
                    mats[colour] = flat_material(bpy, "kindred portrait text",
                                                 tuple(srgb_to_linear(c) for c in colour) + (1.0,))
                    made.append(mats[colour])
                cu = bpy.data.curves.new("label", "FONT")
                cu.body = body
                cu.align_x = "CENTER"
                cu.align_y = "TOP"
                cu.size = size
                cu.materials.append(mats[colour])
                ob = bpy.data.objects.new("label", cu)
                ob.location = (x, 0.0, -y)
                ob.rotation_euler = (math.pi / 2, 0.0, 0.0)
                s.collection.objects.link(ob)
                made.extend([ob, cu])
            path = os.path.join(self.tmp, name + ".png")
            render_still(bpy, s, path)
            px = load_rgba(bpy, path)
            os.remove(path)
        finally:
            for d in made:
                for coll in (bpy.data.objects, bpy.data.cameras, bpy.data.curves, bpy.data.materials):
                    try:
                        if d.name in coll and coll[d.name] == d:
                            coll.remove(d)
                            break
                    except Exception:
                        pass
            bpy.data.scenes.remove(s)
        return px


def connector_segments(cells, couples, g):
    """Marriage and descent lines of a sheet as ("h", x0, x1, y) and
    ("v", x, y0, y1) segments (pixels). Each couple's children hang from a
    bus line in the gap above their row; couples whose buses would overlap in
    one gap get buses at different heights, so each child's line leads back
    to its own parents."""
    T, CW = g["T"], g["CW"]
    gap = g["PY"] - g["CH"]
    segs, buses = [], []
    for f, mo, kids in couples:
        (fx, fy), (mx, my) = cells[f], cells[mo]
        left, right = sorted(((fx, fy), (mx, my)))
        y_mar = rnd((fy + my) / 2 + T / 2)
        x0, x1 = left[0] + CW, right[0]
        if x1 <= x0:  # overlapping cells: join their centres
            x0, x1 = left[0] + CW // 2, right[0] + CW // 2
        if left[1] != right[1]:  # spouses in different rows: a dog-leg
            segs.append(("v", x0, left[1] + T // 2, y_mar))
            segs.append(("v", x1, right[1] + T // 2, y_mar))
        segs.append(("h", x0, x1, y_mar))
        xm = rnd((x0 + x1) / 2)
        rows = {}
        for ch in kids:
            rows.setdefault(cells[ch][1], []).append(cells[ch][0] + CW // 2)
        for cy, xs in sorted(rows.items()):
            buses.append({"row": cy, "lo": min(xs + [xm]), "hi": max(xs + [xm]), "xm": xm,
                          "y_mar": y_mar, "kids": xs})
    # Interval colouring per row: a bus takes the lowest level free at its span.
    levels = {}
    for bus in sorted(buses, key=lambda b: (b["row"], b["lo"], b["hi"])):
        ends = levels.setdefault(bus["row"], [])
        for k, end in enumerate(ends):
            if end < bus["lo"] - max(4, T // 16):
                ends[k] = bus["hi"]
                bus["level"] = k
                break
        else:
            bus["level"] = len(ends)
            ends.append(bus["hi"])
    for bus in buses:
        n = len(levels[bus["row"]])
        y = bus["row"] - rnd(gap * (bus["level"] + 1) / (n + 1))
        if y <= bus["y_mar"]:  # children beside their parents: halfway down
            y = rnd((bus["y_mar"] + bus["row"]) / 2)
        segs.append(("v", bus["xm"], bus["y_mar"], y))
        segs.append(("h", bus["lo"], bus["hi"], y))
        for x in bus["kids"]:
            segs.append(("v", x, y, bus["row"]))
    return segs


def srgb_to_linear(c):
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def blend_over(canvas, rgba, x0, y0):
    """Alpha-blend an RGBA array onto canvas at (x0, y0), clipped to it."""
    H, W = canvas.shape[:2]
    h, w = rgba.shape[:2]
    cx0, cy0 = max(0, x0), max(0, y0)
    cx1, cy1 = min(W, x0 + w), min(H, y0 + h)
    if cx1 <= cx0 or cy1 <= cy0:
        return
    src = rgba[cy0 - y0:cy1 - y0, cx0 - x0:cx1 - x0]
    a = src[..., 3:4]
    dst = canvas[cy0:cy1, cx0:cx1]
    dst[:] = src[..., :3] * a + dst * (1 - a)


def default_couple(m):
    """The couple of the last generation with the most children (first in the
    manifest on a tie), else the first couple with children."""
    gen = {i["id"]: i["generation"] for i in m["individuals"]}
    withkids = [c for c in m.get("couples", []) if c.get("children")]
    if not withkids:
        return None
    last = max(max(gen[c["father"]], gen[c["mother"]]) for c in withkids)
    best = None
    for c in withkids:
        if max(gen[c["father"]], gen[c["mother"]]) == last:
            if best is None or len(c["children"]) > len(best["children"]):
                best = c
    return best or withkids[0]


CONTACT_COLUMNS = 4


def contact_layout(father, mother, kids):
    """Layout of a contact sheet: the parents side by side in row 0, the
    children below, CONTACT_COLUMNS a row when there are more (a short last
    row centred), the parents centred over the columns."""
    n = len(kids)
    cols = n if n <= CONTACT_COLUMNS else CONTACT_COLUMNS
    layout = {father: ((cols - 1) / 2.0 - 0.5, 0.0), mother: ((cols - 1) / 2.0 + 0.5, 0.0)}
    for k, ch in enumerate(kids):
        row, col = divmod(k, cols)
        in_row = min(cols, n - row * cols)
        layout[ch] = (col + (cols - in_row) / 2.0, 1.0 + row)
    return layout


def find_couple(m, manifest_path, pair):
    for c in m.get("couples", []):
        if {c["father"], c["mother"]} == set(pair) and len(set(pair)) == 2:
            return c
    ids = {i["id"] for i in m["individuals"]}
    unknown = [x for x in pair if x not in ids]
    if unknown:
        raise KindredError("%s: --couple: unknown individual %r" % (manifest_path, unknown[0]))
    raise KindredError("%s: --couple: %s and %s are not a couple in this manifest"
                       % (manifest_path, pair[0], pair[1]))


def plan_portraits(ns, m):
    """The sheets asked for, checked before anything is imported or saved:
    [(out, flag, layout {id: (x, y)}, couples [(father, mother, children)], title)]."""
    manifest_path = os.path.abspath(ns.manifest)
    jobs = []
    if ns.portraits:
        layout = {i["id"]: (float(i["layout"][0]), float(i["layout"][1])) for i in m["individuals"]}
        couples = [(c["father"], c["mother"], list(c.get("children", []))) for c in m.get("couples", [])]
        name = m.get("lineage") or os.path.basename(os.path.dirname(manifest_path))
        jobs.append((ns.portraits, "--portraits", layout, couples, "%s: portraits" % name))
    if ns.contact_sheet:
        c = find_couple(m, manifest_path, ns.couple) if ns.couple else default_couple(m)
        if c is None:
            raise KindredError("%s: no couple with children for --contact-sheet" % manifest_path)
        layout = contact_layout(c["father"], c["mother"], list(c["children"]))
        title = "%s \u00d7 %s and their children" % (c["father"], c["mother"])
        jobs.append((ns.contact_sheet, "--contact-sheet", layout, [(c["father"], c["mother"], list(c["children"]))], title))
    for out, flag, *_ in jobs:
        d = os.path.dirname(os.path.abspath(out))
        if d and not os.path.isdir(d):
            raise KindredError("%s: folder does not exist for %s" % (os.path.abspath(out), flag))
    return jobs


def render_portrait_sheets(bpy, ns, m, people, jobs):
    import time
    if not jobs:
        return
    rig = Portraits(bpy, ns, m, people)
    try:
        for out, flag, layout, couples, title in jobs:
            out = os.path.abspath(out)
            t0 = time.time()
            before = rig.seconds
            w, h, _ = rig.sheet(out, layout, couples, title)
            print("%s: %s %s (%dx%d, %d individuals, %.1f s, %.1f s in tile renders)"
                  % (PROG, flag.lstrip("-").replace("-", " "), out, w, h, len(layout),
                     time.time() - t0, rig.seconds - before))
    finally:
        rig.close()


def main(argv=None):
    ns = parse_args(script_args(argv))
    m = load_manifest(os.path.abspath(ns.manifest))
    portrait_jobs, pose = plan_portraits(ns, m), kr.plan(ns, m, os.path.abspath(ns.manifest))
    import bpy

    built = build(bpy, ns)  # then --pose and --expression, the camera framing the posed tree:
    kb.apply_pose(bpy, built[1], pose, lambda: frame_tree(bpy, bpy.context.scene, tuple(ns.resolution)))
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
    m, people = built
    render_portrait_sheets(bpy, ns, m, people, portrait_jobs)
    return 0


def run():
    try:
        code = main()
    except (KindredError, kr.RigError) as e:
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
