"""kindred_common.py - helpers shared by kindred's Blender scripts, the
add-on and the pytest suite. Imports no bpy (and numpy only where asked), so
it loads in any Python.

What lives here (one copy each):
  * script_args(): a script's own arguments (after "--" under Blender);
  * the GLB reader: check_glb_file() (header and length only), read_glb()
    (JSON and BIN chunks), accessor() (numpy, sparse accessors included) and
    accessor_bytes();
  * crowd packs: PackPart (one pack/part-NNNNN.glb read once) and
    pack_object(), which makes one individual of a part a Blender object
    with shape keys (bpy is passed in, never imported here);
  * the glTF exporter options for founders (gltf_export_options()) and
    operator keyword filtering (filter_op_kwargs()) that drops options an
    older or newer Blender does not have;
  * fix_numpy_for_old_gltf(): the np.bool shim Blender 3.4's importer needs.

The scripts import it as a sibling module (their folder is put on sys.path);
inside the add-on package it is imported relatively.
"""

import json
import os
import struct
import sys
import traceback

GLB_MAGIC = b"glTF"
CHUNK_JSON = 0x4E4F534A
CHUNK_BIN = 0x004E4942


class GlbError(ValueError):
    """A file that is not a complete GLB 2.0 (the message names the file)."""


# --------------------------------------------------------------------------
# Arguments


def script_args(argv=None, script=None):
    """A script's own arguments: those after "--" (Blender's convention), else
    argv[1:] when argv[0] is the script itself (python SCRIPT ARGS), else
    none (inside Blender without "--" every argument is Blender's own)."""
    argv = list(sys.argv if argv is None else argv)
    if "--" in argv:
        return argv[argv.index("--") + 1:]
    if argv and script is not None and os.path.abspath(argv[0]) == os.path.abspath(script):
        return argv[1:]
    return []


# --------------------------------------------------------------------------
# GLB reading


def run_script(main, name):
    """Runs a script's `main()` as glTF-Blender-IO's scripts do: any
    exception is printed with its traceback and exits 1 (Blender otherwise
    exits 0 after an exception); `SystemExit` passes through."""
    try:
        main()
    except SystemExit:
        raise
    except BaseException as e:  # noqa: BLE001
        traceback.print_exc()
        print(f"[{name}] ERROR: {e}", file=sys.stderr, flush=True)
        sys.exit(1)


def check_glb_file(path, where=""):
    """Fail early, naming the file, on a missing, truncated or non-GLB file,
    reading only its 12-byte header. `where` is appended to messages."""
    suffix = (" " + where) if where else ""
    if not os.path.isfile(path):
        raise GlbError("%s: GLB file not found%s" % (path, suffix))
    try:
        with open(path, "rb") as f:
            head = f.read(12)
        size = os.path.getsize(path)
    except OSError as e:
        raise GlbError("%s: cannot read GLB%s: %s" % (path, suffix, e.strerror or e))
    if len(head) < 12 or head[:4] != GLB_MAGIC:
        raise GlbError("%s: not a GLB file (no glTF binary header)%s" % (path, suffix))
    _magic, version, length = struct.unpack("<4sII", head)
    if version != 2:
        raise GlbError("%s: unsupported glTF version %d%s" % (path, version, suffix))
    if length != size:
        raise GlbError("%s: truncated or damaged GLB (header says %d bytes, file has %d)%s"
                       % (path, length, size, suffix))


def parse_glb(data, path="<bytes>"):
    """(JSON document, BIN chunk bytes) of GLB bytes."""
    if len(data) < 12:
        raise GlbError("%s: not a GLB file (%d bytes)" % (path, len(data)))
    magic, version, length = struct.unpack_from("<4sII", data, 0)
    if magic != GLB_MAGIC:
        raise GlbError("%s: not a GLB file (no glTF binary header)" % path)
    if version != 2:
        raise GlbError("%s: unsupported glTF version %d" % (path, version))
    if length != len(data):
        raise GlbError("%s: truncated or damaged GLB (header says %d bytes, file has %d)"
                       % (path, length, len(data)))
    off, doc, binchunk = 12, None, b""
    while off + 8 <= length:
        clen, ctype = struct.unpack_from("<II", data, off)
        chunk = data[off + 8:off + 8 + clen]
        if len(chunk) != clen:
            raise GlbError("%s: chunk at byte %d runs past the end of the file" % (path, off))
        if ctype == CHUNK_JSON:
            try:
                doc = json.loads(chunk.decode("utf-8"))
            except ValueError as e:
                raise GlbError("%s: the JSON chunk is not valid JSON: %s" % (path, e))
        elif ctype == CHUNK_BIN:
            binchunk = chunk
        off += 8 + clen
    if doc is None:
        raise GlbError("%s: no JSON chunk" % path)
    return doc, binchunk


def read_glb(path):
    """(JSON document, BIN chunk bytes) of a GLB file."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise GlbError("%s: cannot read GLB: %s" % (path, e.strerror or e))
    return parse_glb(data, path)


COMPONENT_SIZE = {5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4}
COMPONENT_NUMPY = {5120: "i1", 5121: "u1", 5122: "<i2", 5123: "<u2", 5125: "<u4", 5126: "<f4"}
NCOMP = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}


def accessor_bytes(doc, binchunk, index):
    """The raw bytes of a tightly packed accessor (index buffers are)."""
    acc = doc["accessors"][index]
    bv = doc["bufferViews"][acc["bufferView"]]
    size = COMPONENT_SIZE[acc["componentType"]] * NCOMP[acc["type"]]
    start = bv.get("byteOffset", 0) + acc.get("byteOffset", 0)
    return binchunk[start:start + size * acc["count"]]


def accessor(doc, binchunk, index):
    """An accessor as a numpy array (count x components, or count), honouring
    byteStride and sparse substitution (a sparse accessor without a buffer
    view is zeros but at its listed indices)."""
    import numpy as np
    acc = doc["accessors"][index]
    dt = np.dtype(COMPONENT_NUMPY[acc["componentType"]])
    n = NCOMP[acc["type"]]
    shape = (acc["count"], n) if n > 1 else (acc["count"],)
    if "bufferView" not in acc:
        arr = np.zeros(shape, dtype=dt)
    else:
        bv = doc["bufferViews"][acc["bufferView"]]
        start = bv.get("byteOffset", 0) + acc.get("byteOffset", 0)
        stride = bv.get("byteStride", dt.itemsize * n)
        if stride == dt.itemsize * n:
            arr = np.frombuffer(binchunk, dtype=dt, count=acc["count"] * n, offset=start).reshape(shape)
        else:
            arr = np.array([np.frombuffer(binchunk, dtype=dt, count=n, offset=start + i * stride)
                            for i in range(acc["count"])]).reshape(shape)
    sparse = acc.get("sparse")
    if sparse:
        def view(part, dtype, count):
            bv = doc["bufferViews"][part["bufferView"]]
            return np.frombuffer(binchunk, dtype=dtype, count=count,
                                 offset=bv.get("byteOffset", 0) + part.get("byteOffset", 0))
        k = sparse["count"]
        idx = view(sparse["indices"], np.dtype(COMPONENT_NUMPY[sparse["indices"]["componentType"]]), k)
        arr = np.array(arr)  # writable
        arr[idx.astype(np.int64)] = view(sparse["values"], dt, k * n).reshape((k, n) if n > 1 else (k,))
    return arr


def glb_positions(doc, binchunk, mesh=0):
    """glTF POSITIONs of one mesh, primitives in order (numpy, n x 3)."""
    import numpy as np
    prims = doc["meshes"][mesh]["primitives"]
    return np.concatenate([accessor(doc, binchunk, p["attributes"]["POSITION"]) for p in prims])


def glb_vertex_count(doc):
    """Sum of the POSITION counts of every primitive of every mesh."""
    return sum(doc["accessors"][p["attributes"]["POSITION"]]["count"]
               for m in doc.get("meshes", []) for p in m["primitives"])


# --------------------------------------------------------------------------
# Crowd packs (docs/pack.md)


def is_pack_mesh(relative):
    """Whether a manifest's `mesh` names a crowd-pack part, not a GLB of its own."""
    return relative.replace("\\", "/").startswith("pack/")


def to_blender(points):
    """glTF Y-up to Blender Z-up, as Blender's glTF importer: (x, -z, y)."""
    import numpy as np
    return np.stack([points[:, 0], -points[:, 2], points[:, 1]], axis=1)


class PackPart:
    """One part of a crowd pack, read once: the base mesh (the first mesh's
    primitives, concatenated), its triangles and their primitive, the
    target names, the nodes by name, and each target's position deltas
    (decoded on first use: a node uses a few of many)."""

    def __init__(self, path):
        import numpy as np
        self.path = path
        self.doc, self.bin = read_glb(path)
        meshes = self.doc.get("meshes") or []
        if not meshes or not self.doc.get("nodes"):
            raise GlbError("%s: not a kindred pack part (no meshes or nodes)" % path)
        self.names = (meshes[0].get("extras") or {}).get("targetNames", [])
        self.primitives = meshes[0]["primitives"]
        self.base = np.concatenate([accessor(self.doc, self.bin, p["attributes"]["POSITION"])
                                    for p in self.primitives]).astype(np.float32)
        faces, owner, start = [], [], 0
        for k, p in enumerate(self.primitives):
            tris = accessor(self.doc, self.bin, p["indices"]).reshape(-1, 3).astype(np.int64) + start
            faces.append(tris)
            owner.append(np.full(len(tris), k, dtype=np.int32))
            start += self.doc["accessors"][p["attributes"]["POSITION"]]["count"]
        self.faces = np.concatenate(faces)
        self.face_primitive = np.concatenate(owner)
        self.nodes = {n.get("name", "node %d" % i): n for i, n in enumerate(self.doc["nodes"])}
        self.base_normals = None
        if all("NORMAL" in p["attributes"] for p in self.primitives):
            self.base_normals = np.concatenate([accessor(self.doc, self.bin, p["attributes"]["NORMAL"])
                                                for p in self.primitives]).astype(np.float32)
        self._deltas = {}
        self._materials = {}
        self._pydata = None

    def delta(self, t, attribute="POSITION"):
        """Target t's deltas of `attribute` (POSITION or NORMAL), all
        primitives concatenated (None when a primitive has none)."""
        import numpy as np
        if (t, attribute) not in self._deltas:
            targets = [p["targets"][t] for p in self.primitives]
            self._deltas[t, attribute] = None if any(attribute not in x for x in targets) else \
                np.concatenate([accessor(self.doc, self.bin, x[attribute]) for x in targets])
        return self._deltas[t, attribute]

    def normals(self, name):
        """A node's normals as the pack gives them (base + sum of weight x
        normal target, normalised), or None without normals."""
        import numpy as np
        if self.base_normals is None:
            return None
        out = self.base_normals.astype(np.float64)
        for t, w in enumerate(self.nodes[name].get("weights", [])):
            d = self.delta(t, "NORMAL") if w else None
            if d is not None:
                out += w * d
        length = np.linalg.norm(out, axis=1, keepdims=True)
        return (out / np.where(length > 0, length, 1)).astype(np.float32)

    def material(self, bpy, index):
        """A Blender material for glTF material `index` (its name and base
        colour), made once per part."""
        if index not in self._materials:
            gm = self.doc.get("materials", [])[index]
            mat = bpy.data.materials.new(gm.get("name") or "material %d" % index)
            pbr = gm.get("pbrMetallicRoughness") or {}
            rgba = tuple(pbr.get("baseColorFactor", [1, 1, 1, 1]))
            mat.use_nodes = True
            bsdf = next((n for n in mat.node_tree.nodes if n.type == "BSDF_PRINCIPLED"), None)
            if bsdf is not None:  # the glTF defaults, as Blender's importer reads them
                bsdf.inputs["Base Color"].default_value = rgba
                bsdf.inputs["Metallic"].default_value = pbr.get("metallicFactor", 1.0)
                bsdf.inputs["Roughness"].default_value = pbr.get("roughnessFactor", 1.0)
                if "IOR" in bsdf.inputs:
                    bsdf.inputs["IOR"].default_value = 1.5  # glTF's (KHR_materials_ior default)
            mat.diffuse_color = rgba
            self._materials[index] = mat
        return self._materials[index]


def pack_object(bpy, part, name, collection):
    """Node `name` of a PackPart as an object of its own, linked into
    `collection`: a mesh of its own (Blender keeps shape-key values on the
    mesh data), its colour class's materials, a Basis and one shape key per
    target the node uses (named from targetNames, valued its weight), and
    the node's kindred extras as `kindred_<key>` properties. It is shaded
    smooth with the pack's normals for the node's weights as custom normals
    (as an imported GLB has its file's), so seams between UV islands do not
    show; they do not follow later edits of the shape-key values."""
    import numpy as np
    node = part.nodes[name]
    me = bpy.data.meshes.new(name)
    if part._pydata is None:  # the same vertices and faces for every node
        part._pydata = (to_blender(part.base).tolist(), part.faces.tolist())
    me.from_pydata(part._pydata[0], [], part._pydata[1])
    prims = part.doc["meshes"][node.get("mesh", 0)]["primitives"]
    slots = {}
    for k, p in enumerate(prims):
        m = p.get("material")
        if m is not None and m not in slots:
            slots[m] = len(me.materials)
            me.materials.append(part.material(bpy, m))
    if slots:
        index = np.array([slots.get(prims[k].get("material"), 0) for k in range(len(prims))], dtype=np.int32)
        me.polygons.foreach_set("material_index", index[part.face_primitive])
    me.polygons.foreach_set("use_smooth", np.ones(len(me.polygons), dtype=bool))
    me.update()
    normals = part.normals(name)
    if normals is not None:
        if hasattr(me, "use_auto_smooth"):  # Blender < 4.1: custom normals need it
            me.use_auto_smooth = True
        me.normals_split_custom_set_from_vertices(to_blender(normals).tolist())
    obj = bpy.data.objects.new(name, me)
    collection.objects.link(obj)
    obj.shape_key_add(name="Basis", from_mix=False)
    for t, w in enumerate(node.get("weights", [])):
        if w == 0:
            continue
        key = obj.shape_key_add(name=part.names[t] if t < len(part.names) else "target %d" % t, from_mix=False)
        key.data.foreach_set("co", to_blender(part.base + part.delta(t)).astype(np.float32).ravel())
        # Weights may be outside [0, 1] in principle; widen the slider.
        key.slider_min, key.slider_max = min(0.0, w), max(1.0, w)
        key.value = w
    for k, v in ((node.get("extras") or {}).get("kindred") or {}).items():
        if v is not None:
            obj["kindred_" + k] = v
    return obj


# --------------------------------------------------------------------------
# Operators


def op_props(op):
    """RNA properties of an operator (bpy.ops.x.y): name -> property."""
    return op.get_rna_type().properties


def filter_op_kwargs(op, wanted):
    """The options of `wanted` this Blender's operator has, with enum values it
    accepts: glTF options come and go between versions (e.g.
    `export_colors` up to 4.1, `export_vertex_color` from 4.2) and an unknown
    one is an error."""
    props = op_props(op)
    names = set(props.keys())
    out = {}
    for k, v in wanted.items():
        if k not in names:
            continue
        p = props[k]
        if getattr(p, "type", None) == "ENUM" and not getattr(p, "is_enum_flag", False):
            if v not in [i.identifier for i in p.enum_items]:
                continue
        out[k] = v
    return out


def gltf_export_options(filepath, normals, apply_modifiers=False, extras=True):
    """glTF exporter options that keep vertex correspondence between founders:
    GLB, selection only, Y-up, no Draco (it reorders vertices), no morph
    targets, animation, skins or vertex colours; normals as asked (flat
    shading splits vertices differently per shape). Filter them with
    filter_op_kwargs() before calling the operator."""
    return {
        "filepath": filepath,
        "export_format": "GLB",
        "use_selection": True,
        "export_apply": apply_modifiers,
        "export_yup": True,
        "export_draco_mesh_compression_enable": False,
        "export_morph": False,
        "export_animations": False,
        "export_skins": False,
        "export_colors": False,                 # up to 4.1
        "export_vertex_color": "NONE",          # 4.2+
        "export_all_vertex_colors": False,
        "export_active_vertex_color_when_no_material": False,
        "export_attributes": False,
        "export_normals": normals,
        "export_tangents": False,
        "export_texcoords": True,
        "export_materials": "EXPORT",
        "export_image_format": "NONE",
        "export_extras": extras,
        "export_cameras": False,
        "export_lights": False,
        "export_use_gltfpack": False,
        "export_shared_accessors": False,
        "export_gpu_instances": False,
        "export_optimize_animation_size": False,
        "will_save_settings": False,
    }


def gltf_import_options():
    """glTF importer options kindred relies on (filter with filter_op_kwargs)."""
    return {
        "merge_vertices": False,               # keep glTF vertices as they are, in order
        "import_scene_as_collection": False,   # 4.5+: callers make their own collections
        "import_scene_extras": True,           # 4.4+: node extras -> custom properties
        "import_select_created_objects": True,
        "import_shading": "NORMALS",
    }


# --------------------------------------------------------------------------
# numpy


def fix_numpy_for_old_gltf():
    """Blender 3.4's glTF add-on uses np.bool, removed in numpy 1.24: alias it
    to bool when missing. Harmless elsewhere."""
    import warnings
    try:
        import numpy as np
    except ImportError:
        return
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # numpy 1.24-1.26 warn on np.bool lookups
        if "bool" not in vars(np):
            np.bool = bool
