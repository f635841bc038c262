"""kindred_common.py - helpers shared by kindred's Blender scripts, the
add-on and the pytest suite. Imports no bpy (and numpy only where asked), so
it loads in any Python.

What lives here (one copy each):
  * script_args(): a script's own arguments (after "--" under Blender);
  * the GLB reader: check_glb_file() (header and length only), read_glb()
    (JSON and BIN chunks), accessor() (numpy) and accessor_bytes();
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
    byteStride."""
    import numpy as np
    acc = doc["accessors"][index]
    bv = doc["bufferViews"][acc["bufferView"]]
    dt = np.dtype(COMPONENT_NUMPY[acc["componentType"]])
    n = NCOMP[acc["type"]]
    start = bv.get("byteOffset", 0) + acc.get("byteOffset", 0)
    stride = bv.get("byteStride", dt.itemsize * n)
    if stride == dt.itemsize * n:
        arr = np.frombuffer(binchunk, dtype=dt, count=acc["count"] * n, offset=start)
        return arr.reshape(acc["count"], n) if n > 1 else arr
    rows = [np.frombuffer(binchunk, dtype=dt, count=n, offset=start + i * stride)
            for i in range(acc["count"])]
    return np.array(rows)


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
