#!/usr/bin/env python3
"""Side-by-side performance of kindred against its baselines (SPEC section 9).

Run after scripts/setup.sh (the venv has numpy and bpy 5.0.1) and
`cargo build --release`:

    .venv/bin/python scripts/side_by_side.py                 # N = 100, 1000, 10000
    .venv/bin/python scripts/side_by_side.py --sizes 100,1000 --bpy 30

On the same generated lineage (scripts/make_lineage.py, MakeHuman founders of
examples/founders, 18 shape genes, region expression) and the same disk, for
each N it measures, each in its own child process (wall time and peak RSS from
wait4), each into a fresh folder after a `sync`:

  raw     writing the same files (count and sizes) as kindred's output, with
          one writer and with one per core (the faster is the baseline; only
          the writes are timed, not the writer's start-up);
  kindred `target/release/kindred run LINEAGE --out DIR`;
  numpy   the same children as a vectorised numpy program (founder GLBs read,
          sex averages, displacements and zones from the regions TOML, each
          child expressed with array ops from the genotype weights of kindred's
          manifest, one GLB per child written);
and once, on the first --bpy children of the N = 100 lineage:
  bpy     the artists' way in Blender Python (bpy 5.0.1): one object whose
          basis is the female average, a `male` key, and one shape key per
          (gene, founder) masked by a vertex group of the gene's zone; per
          child the key values are set, the mix is baked into a temporary mesh
          (the glTF exporter writes the basis, not the mix) and exported as one
          GLB. Setup (building the keys) is timed apart from the children.

raw and kindred alternate --repeats times (medians reported; disks are noisy).
The numbers are printed and written as JSON (--json, default
target/side_by_side/results.json); `--plot FILE.svg` draws time and peak
memory against N (a hand-written SVG: no matplotlib needed).

Internal modes (used by the script itself): --worker raw|numpy|bpy ARGS.
"""

import argparse
import json
import os
import shutil
import statistics
import struct
import subprocess
import sys
import time
import tomllib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
KINDRED = os.path.join(ROOT, "target", "release", "kindred")
SCRATCH = os.path.join(ROOT, "target", "side_by_side")


# --------------------------------------------------------------- measuring


def measured(cmd, env=None):
    """Runs cmd as a child; returns (seconds, peak RSS in MiB, stdout).

    The peak RSS comes from GNU time (`/usr/bin/time -f %M`), which starts
    the command from its own small process: a child forked from this Python
    would report at least this process's RSS (Linux keeps the high-water mark
    across exec)."""
    os.sync()
    rss_file = os.path.join(SCRATCH, "rss.txt")
    start = time.perf_counter()
    p = subprocess.run(["/usr/bin/time", "-f", "%M", "-o", rss_file] + cmd, capture_output=True, env=env)
    seconds = time.perf_counter() - start
    if p.returncode != 0:
        sys.stderr.write(p.stderr.decode(errors="replace"))
        raise SystemExit(f"failed ({p.returncode}): {' '.join(cmd)}")
    with open(rss_file) as f:
        kib = int(f.read().split()[-1])
    return seconds, kib / 1024.0, p.stdout.decode(errors="replace")


def fresh(path):
    if os.path.exists(path):
        shutil.rmtree(path)
    return path


def lineage_for(n):
    path = os.path.join(ROOT, "target", "bench-lineages", f"n{n}.toml")
    if not os.path.exists(path):
        subprocess.run(
            [sys.executable, os.path.join(ROOT, "scripts", "make_lineage.py"), str(n), path],
            check=True,
        )
    return path


def files_of(folder):
    out = []
    for dirpath, _, names in os.walk(folder):
        for name in names:
            p = os.path.join(dirpath, name)
            out.append((os.path.relpath(p, folder), os.path.getsize(p)))
    return sorted(out)


def loadavg():
    return os.getloadavg()


def machine():
    def out(cmd):
        try:
            return subprocess.run(cmd, capture_output=True, text=True).stdout.strip()
        except OSError:
            return ""

    model = [l.split(":", 1)[1].strip() for l in out(["lscpu"]).splitlines() if l.startswith("Model name")]
    return {"cpu": model[0] if model else "", "cores": os.cpu_count(), "kernel": os.uname().release,
            "df": out(["df", "-h", ROOT]).splitlines()[-1:], "memory_kib": out(["grep", "MemTotal", "/proc/meminfo"])}


# --------------------------------------------------------------- raw worker


def worker_raw(listing, out, threads="1"):
    """Writes the files listed in `listing` (JSON [[rel, size], ...]) into out,
    as kindred does: create + write each (by `threads` writers, as kindred's
    workers), then flush the folders' entries."""
    from concurrent.futures import ThreadPoolExecutor

    with open(listing) as f:
        files = json.load(f)
    biggest = max(s for _, s in files)
    payload = (bytes(range(251)) * (biggest // 251 + 1))[:biggest]
    views = {s: memoryview(payload)[:s] for s in {s for _, s in files}}
    # Timed from here: only the writes (not Python's start-up), so the
    # baseline is as fast as it can be.
    start = time.perf_counter()
    os.makedirs(os.path.join(out, "individuals"))

    def put(item):
        rel, size = item
        with open(os.path.join(out, rel), "wb", buffering=0) as f:
            f.write(views[size])

    threads = int(threads)
    if threads == 1:
        for item in files:
            put(item)
    else:
        with ThreadPoolExecutor(threads) as pool:
            list(pool.map(put, files, chunksize=16))
    for d in (os.path.join(out, "individuals"), out):
        fd = os.open(d, os.O_RDONLY)
        os.fsync(fd)
        os.close(fd)
    print(json.dumps({"write_s": time.perf_counter() - start}))


# --------------------------------------------------------------- shared model (numpy, bpy)


def read_glb(path):
    """(json, positions (n,3) f32, normals, uvs per primitive, indices per
    primitive, vertex ranges) of a GLB's only mesh."""
    import numpy as np

    data = open(path, "rb").read()
    jlen = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20 : 20 + jlen])
    bin_start = 20 + jlen + 8
    comp = {5126: np.float32, 5123: np.uint16, 5125: np.uint32, 5121: np.uint8}
    width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3}

    def accessor(i):
        a = doc["accessors"][i]
        v = doc["bufferViews"][a["bufferView"]]
        off = bin_start + v.get("byteOffset", 0) + a.get("byteOffset", 0)
        arr = np.frombuffer(data, comp[a["componentType"]], a["count"] * width[a["type"]], off)
        return arr.reshape(a["count"], width[a["type"]]) if width[a["type"]] > 1 else arr

    pos, nor, uvs, idx, ranges = [], [], [], [], []
    start = 0
    for p in doc["meshes"][0]["primitives"]:
        at = p["attributes"]
        pos.append(accessor(at["POSITION"]))
        nor.append(accessor(at["NORMAL"]))
        uvs.append(accessor(at["TEXCOORD_0"]).astype(np.float32))
        idx.append(accessor(p["indices"]).astype(np.uint32))
        ranges.append((start, start + len(pos[-1])))
        start += len(pos[-1])
    return doc, np.concatenate(pos), np.concatenate(nor), uvs, idx, ranges


def unit(v):
    import numpy as np

    n = np.linalg.norm(v, axis=1, keepdims=True)
    ok = (n > 1e-20) & np.isfinite(n)
    out = np.where(ok, v / np.where(ok, n, 1.0), np.array([0.0, 1.0, 0.0], np.float32))
    return out.astype(np.float32)


class Setup:
    """Founders, averages, displacements and dense zones, as kindred's model."""

    def __init__(self, lineage_path):
        import numpy as np

        folder = os.path.dirname(lineage_path)
        with open(lineage_path, "rb") as f:
            lineage = tomllib.load(f)
        self.founders = [(f["id"], f["sex"]) for f in lineage["founder"]]
        self.index = {fid: i for i, (fid, _) in enumerate(self.founders)}
        meshes = [read_glb(os.path.join(folder, f["mesh"])) for f in lineage["founder"]]
        self.doc, _, _, self.uvs, self.indices, self.ranges = meshes[0]
        P = np.stack([m[1] for m in meshes])  # (F, n, 3)
        N = np.stack([unit(m[2]) for m in meshes])
        sexes = np.array([s for _, s in self.founders])
        self.avg, self.avg_n = {}, {}
        for s in ("female", "male"):
            members = sexes == s
            if not members.any():
                members = np.ones(len(sexes), bool)
            self.avg[s] = P[members].mean(0).astype(np.float32)
            self.avg_n[s] = unit(N[members].sum(0))
        self.D = np.stack([P[i] - self.avg[s] for i, s in enumerate(sexes)])
        self.DN = np.stack([N[i] - self.avg_n[s] for i, s in enumerate(sexes)])
        self.P, self.N = P, N

        # Zones: landmark spheres on the mean of the sex averages, the union
        # by max, overlaps above 1 scaled down, the rest gene takes the rest.
        reference = (self.avg["female"] + self.avg["male"]) * 0.5
        with open(os.path.join(folder, lineage["mesh"]["regions"]), "rb") as f:
            regions = tomllib.load(f)["region"]
        n = reference.shape[0]
        zones, rest = {}, None
        for gene, r in regions.items():
            if r.get("rest"):
                rest = gene
                continue
            dense = np.zeros(n, np.float32)
            for lm in r["landmarks"]:
                if "vertex" in lm:
                    c = reference[lm["vertex"]]
                else:
                    p = np.array(lm["position"], np.float32)
                    c = reference[np.argmin(((reference - p) ** 2).sum(1))]
                radius = lm.get("radius", r.get("radius"))
                d = np.linalg.norm(reference - c, axis=1)
                w = np.where(d < radius, (radius - d) / radius, 0.0)
                w = np.where(w > 1e-6, w, 0.0)
                dense = np.maximum(dense, w.astype(np.float32))
            zones[gene] = dense
        total = sum(zones.values())
        scale = np.where(total > 1.0, total, 1.0)
        for g in zones:
            zones[g] = zones[g] / scale
        if rest:
            left = np.maximum(1.0 - total, 0.0)
            zones[rest] = np.where(left > 1e-6, left, 0.0).astype(np.float32)
        self.genes = list(zones)
        self.W = np.stack([zones[g] for g in self.genes]).astype(np.float32)  # (G, n)

    def weights(self, individual):
        """X (G, F): each gene's expressed weight per founder, from the manifest."""
        import numpy as np

        X = np.zeros((len(self.genes), len(self.founders)), np.float32)
        ph = individual["phenotype"]
        for g, gene in enumerate(self.genes):
            for label, w in ph.get(gene, {}).items():
                X[g, self.index[label]] += w
        return X


def srgb_to_linear(hexcolour):
    out = []
    for k in (1, 3, 5):
        c = int(hexcolour[k : k + 2], 16) / 255.0
        out.append(c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4)
    return out


# --------------------------------------------------------------- numpy worker


def worker_numpy(lineage_path, manifest_path, out):
    import numpy as np

    setup = Setup(lineage_path)
    with open(manifest_path) as f:
        manifest = json.load(f)
    os.makedirs(os.path.join(out, "individuals"))
    materials = setup.doc["materials"]
    # Constant parts of every GLB: UVs and indices.
    uv_bytes = [u.astype("<f4").tobytes() for u in setup.uvs]
    ix_bytes = [
        (i.astype("<u2") if (hi - lo) <= 65535 else i.astype("<u4")).tobytes()
        for i, (lo, hi) in zip(setup.indices, setup.ranges)
    ]
    for ind in manifest["individuals"]:
        if ind["founder"]:
            k = setup.index[ind["id"]]
            pos, nor = setup.P[k], setup.N[k]
        else:
            X = setup.weights(ind)  # (G, F)
            C = X.T @ setup.W  # (F, n): each founder's weight per vertex
            pos = setup.avg[ind["sex"]] + np.einsum("fn,fnc->nc", C, setup.D)
            nor = unit(setup.avg_n[ind["sex"]] + np.einsum("fn,fnc->nc", C, setup.DN))
        pos = pos.astype("<f4")
        nor = nor.astype("<f4")
        mats = json.loads(json.dumps(materials))
        for m in mats:
            trait = ind["phenotype"].get(m.get("name"))
            if isinstance(trait, dict) and "color" in trait:
                alpha = m["pbrMetallicRoughness"].get("baseColorFactor", [1, 1, 1, 1])[3]
                m["pbrMetallicRoughness"]["baseColorFactor"] = srgb_to_linear(trait["color"]) + [alpha]
        chunks, views, accessors, prims = [], [], [], []
        offset = 0

        def view(b, target):
            nonlocal offset
            pad = (-offset) % 4
            if pad:
                chunks.append(b"\0" * pad)
                offset += pad
            views.append({"buffer": 0, "byteLength": len(b), "byteOffset": offset, "target": target})
            chunks.append(b)
            offset += len(b)
            return len(views) - 1

        for p, (lo, hi) in enumerate(setup.ranges):
            pp, nn = pos[lo:hi], nor[lo:hi]
            a0 = len(accessors)
            accessors.append({"bufferView": view(pp.tobytes(), 34962), "byteOffset": 0, "count": hi - lo,
                              "componentType": 5126, "type": "VEC3",
                              "min": pp.min(0).tolist(), "max": pp.max(0).tolist()})
            accessors.append({"bufferView": view(nn.tobytes(), 34962), "byteOffset": 0, "count": hi - lo,
                              "componentType": 5126, "type": "VEC3"})
            accessors.append({"bufferView": view(uv_bytes[p], 34962), "byteOffset": 0, "count": hi - lo,
                              "componentType": 5126, "type": "VEC2"})
            accessors.append({"bufferView": view(ix_bytes[p], 34963), "byteOffset": 0,
                              "count": len(setup.indices[p]),
                              "componentType": 5123 if hi - lo <= 65535 else 5125, "type": "SCALAR"})
            prims.append({"attributes": {"POSITION": a0, "NORMAL": a0 + 1, "TEXCOORD_0": a0 + 2},
                          "indices": a0 + 3, "material": p})
        pad = (-offset) % 4
        chunks.append(b"\0" * pad)
        offset += pad
        doc = {
            "asset": {"generator": "numpy side-by-side", "version": "2.0"},
            "buffers": [{"byteLength": offset}],
            "bufferViews": views, "accessors": accessors, "materials": mats,
            "meshes": [{"name": ind["id"], "primitives": prims}],
            "nodes": [{"mesh": 0, "name": ind["id"], "extras": {"kindred": {
                "id": ind["id"], "sex": ind["sex"], "generation": ind["generation"],
                "father": ind["father"], "mother": ind["mother"]}}}],
            "scenes": [{"nodes": [0]}], "scene": 0,
        }
        js = json.dumps(doc, separators=(",", ":")).encode()
        js += b" " * ((-len(js)) % 4)
        total = 12 + 8 + len(js) + 8 + offset
        with open(os.path.join(out, ind["mesh"]), "wb") as f:
            f.write(struct.pack("<4sII", b"glTF", 2, total))
            f.write(struct.pack("<I4s", len(js), b"JSON"))
            f.write(js)
            f.write(struct.pack("<I4s", offset, b"BIN\0"))
            for c in chunks:
                f.write(c)


# --------------------------------------------------------------- bpy worker


def worker_bpy(lineage_path, manifest_path, out, count):
    import bpy
    import numpy as np

    t0 = time.perf_counter()
    setup = Setup(lineage_path)
    with open(manifest_path) as f:
        children = [i for i in json.load(f)["individuals"] if not i["founder"]][:count]
    os.makedirs(os.path.join(out, "individuals"))
    bpy.ops.wm.read_factory_settings(use_empty=True)

    # One mesh from the founders' topology, glTF Y-up to Blender Z-up.
    def to_blender(v):
        return np.stack([v[:, 0], -v[:, 2], v[:, 1]], 1).astype(np.float32)

    n = setup.avg["female"].shape[0]
    faces = np.concatenate([i.reshape(-1, 3) + lo for i, (lo, _) in zip(setup.indices, setup.ranges)])
    mesh = bpy.data.meshes.new("body")
    mesh.vertices.add(n)
    mesh.vertices.foreach_set("co", to_blender(setup.avg["female"]).ravel())
    mesh.loops.add(len(faces) * 3)
    mesh.loops.foreach_set("vertex_index", faces.ravel().astype(np.int32))
    mesh.polygons.add(len(faces))
    mesh.polygons.foreach_set("loop_start", np.arange(0, len(faces) * 3, 3, dtype=np.int32))
    mesh.polygons.foreach_set("loop_total", np.full(len(faces), 3, np.int32))
    mesh.update()
    mesh.validate()
    uv = mesh.uv_layers.new(name="UVMap")
    all_uv = np.concatenate(setup.uvs)
    loop_uv = all_uv[faces.ravel()].copy()
    loop_uv[:, 1] = 1.0 - loop_uv[:, 1]
    uv.data.foreach_set("uv", loop_uv.ravel())
    mesh.polygons.foreach_set("use_smooth", np.ones(len(faces), bool))
    tri_material = np.concatenate([np.full(len(i) // 3, p, np.int32) for p, i in enumerate(setup.indices)])
    materials = []
    for m in setup.doc["materials"]:
        mat = bpy.data.materials.new(m["name"])
        mat.use_nodes = True
        mesh.materials.append(mat)
        materials.append(mat)
    mesh.polygons.foreach_set("material_index", tri_material)
    obj = bpy.data.objects.new("body", mesh)
    bpy.context.scene.collection.objects.link(obj)

    # Shape keys: basis = female average, `male` = male average, and one key
    # per (gene, founder) = basis + the founder's displacement, masked by the
    # gene's zone as a vertex group.
    obj.shape_key_add(name="Basis")
    male = obj.shape_key_add(name="male", from_mix=False)
    male.data.foreach_set("co", to_blender(setup.avg["male"]).ravel())
    keys = {}
    for g, gene in enumerate(setup.genes):
        vg = obj.vertex_groups.new(name=gene)
        w = setup.W[g]
        for v in np.nonzero(w)[0]:
            vg.add([int(v)], float(w[v]), "REPLACE")
        for f, (fid, _) in enumerate(setup.founders):
            k = obj.shape_key_add(name=f"{gene}.{fid}", from_mix=False)
            k.data.foreach_set("co", to_blender(setup.avg["female"] + setup.D[f]).ravel())
            k.vertex_group = gene
            k.slider_min = 0.0
            k.value = 0.0
            keys[(g, f)] = k
    setup_seconds = time.perf_counter() - t0

    bsdf = [m.node_tree.nodes.get("Principled BSDF") for m in materials]
    t1 = time.perf_counter()
    for ind in children:
        X = setup.weights(ind)
        male.value = 1.0 if ind["sex"] == "male" else 0.0
        for (g, f), k in keys.items():
            k.value = float(X[g, f])
        for node, m in zip(bsdf, setup.doc["materials"]):
            trait = ind["phenotype"].get(m["name"])
            if node is not None and isinstance(trait, dict):
                node.inputs["Base Color"].default_value = srgb_to_linear(trait["color"]) + [1.0]
        # Bake the mix into a temporary mesh and export it alone.
        depsgraph = bpy.context.evaluated_depsgraph_get()
        baked = bpy.data.meshes.new_from_object(obj.evaluated_get(depsgraph))
        tmp = bpy.data.objects.new(ind["id"], baked)
        tmp["kindred"] = {"id": ind["id"], "sex": ind["sex"], "generation": ind["generation"]}
        bpy.context.scene.collection.objects.link(tmp)
        for o in bpy.context.scene.objects:
            o.select_set(o == tmp)
        bpy.context.view_layer.objects.active = tmp
        bpy.ops.export_scene.gltf(
            filepath=os.path.join(out, ind["mesh"]),
            export_format="GLB",
            use_selection=True,
            export_extras=True,
            export_yup=True,
            export_apply=False,
            export_animations=False,
            export_morph=False,
            export_skins=False,
            export_materials="EXPORT",
        )
        bpy.data.objects.remove(tmp)
        bpy.data.meshes.remove(baked)
    child_seconds = time.perf_counter() - t1
    print(json.dumps({"setup_seconds": setup_seconds, "child_seconds": child_seconds,
                      "children": len(children), "shape_keys": len(keys) + 1}))


# --------------------------------------------------------------- comparison


def compare_numpy(kindred_out, numpy_out, sample=5):
    """Largest position difference between kindred's and numpy's GLBs."""
    import numpy as np

    with open(os.path.join(kindred_out, "manifest.json")) as f:
        names = [i["mesh"][len("individuals/"):] for i in json.load(f)["individuals"] if not i["founder"]]
    names = names[:: max(1, len(names) // sample)]
    worst = 0.0
    checked = 0
    for name in names:
        if checked >= sample:
            break
        a = read_glb(os.path.join(kindred_out, "individuals", name))[1]
        b = read_glb(os.path.join(numpy_out, "individuals", name))[1]
        worst = max(worst, float(np.abs(a - b).max()))
        checked += 1
    return worst


def svg_plot(results, path):
    """Time (s) and peak RSS (MiB) against N, log-log, two panels."""
    rows = sorted(results["sizes"], key=lambda r: r["n"])
    series_t = [("kindred", "#d62728", "kindred_s"), ("raw write", "#1f77b4", "raw_s"),
                ("numpy", "#2ca02c", "numpy_s"), ("bpy (extrapolated)", "#9467bd", "bpy_s")]
    series_m = [("kindred", "#d62728", "kindred_rss_mib"), ("numpy", "#2ca02c", "numpy_rss_mib")]
    import math

    W, H, pad = 460, 320, 60
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{2 * W}" height="{H + 40}" '
             'font-family="sans-serif" font-size="12">', '<rect width="100%" height="100%" fill="white"/>']

    def panel(x0, title, series, ylabel, log=True):
        vals = [r[k] for r in rows for _, _, k in series if r.get(k)]
        ns = [r["n"] for r in rows]
        lx0, lx1 = math.log10(min(ns)) - 0.1, math.log10(max(ns)) + 0.1
        X = lambda n: x0 + pad + (math.log10(n) - lx0) / (lx1 - lx0) * (W - pad - 20)
        if log:
            ly0, ly1 = math.floor(math.log10(min(vals))), math.ceil(math.log10(max(vals)))
            if ly1 == ly0:
                ly1 += 1
            Y = lambda v: 20 + (ly1 - math.log10(v)) / (ly1 - ly0) * (H - pad)
            ticks = [10 ** e for e in range(ly0, ly1 + 1)]
        else:
            step = 10 ** math.floor(math.log10(max(vals)))
            top = step * math.ceil(max(vals) * 1.15 / step)
            Y = lambda v: 20 + (1 - v / top) * (H - pad)
            ticks = [step * k for k in range(int(top / step) + 1)]
        parts.append(f'<text x="{x0 + W / 2}" y="14" text-anchor="middle" font-weight="bold">{title}</text>')
        parts.append(f'<rect x="{x0 + pad}" y="20" width="{W - pad - 20}" height="{H - pad}" fill="none" stroke="#888"/>')
        for t in ticks:
            y = Y(t)
            parts.append(f'<line x1="{x0 + pad}" x2="{x0 + W - 20}" y1="{y}" y2="{y}" stroke="#eee"/>')
            parts.append(f'<text x="{x0 + pad - 4}" y="{y + 4}" text-anchor="end">{t:g}</text>')
        for n in ns:
            parts.append(f'<text x="{X(n)}" y="{H - pad + 36}" text-anchor="middle">{n:,}</text>')
        parts.append(f'<text x="{x0 + W / 2}" y="{H - pad + 52}" text-anchor="middle">individuals</text>')
        parts.append(f'<text x="{x0 + 14}" y="{20 + (H - pad) / 2}" text-anchor="middle" '
                     f'transform="rotate(-90 {x0 + 14} {20 + (H - pad) / 2})">{ylabel}</text>')
        for i, (label, colour, key) in enumerate(series):
            pts = [(X(r["n"]), Y(r[key])) for r in rows if r.get(key)]
            if not pts:
                continue
            dash = ' stroke-dasharray="5,4"' if "extrapolated" in label else ""
            parts.append(f'<polyline fill="none" stroke="{colour}" stroke-width="2"{dash} points="'
                         + " ".join(f"{x:.1f},{y:.1f}" for x, y in pts) + '"/>')
            for x, y in pts:
                parts.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3" fill="{colour}"/>')
            parts.append(f'<text x="{x0 + W - 28}" y="{H - pad + 8 - 15 * (len(series) - i)}" '
                         f'text-anchor="end" fill="{colour}">{label}</text>')

    panel(0, "wall time", series_t, "seconds (log)")
    panel(W, "peak memory (RSS)", series_m, "MiB", log=False)
    parts.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(parts) + "\n")


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "--worker":
        kind, args = sys.argv[2], sys.argv[3:]
        if kind == "raw":
            worker_raw(*args)
        elif kind == "numpy":
            worker_numpy(*args)
        elif kind == "bpy":
            worker_bpy(args[0], args[1], args[2], int(args[3]))
        return
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", default="100,1000,10000")
    ap.add_argument("--repeats", type=int, default=3, help="raw/kindred alternations per N (1 for N >= 10000)")
    ap.add_argument("--numpy-max", type=int, default=1000, help="largest N for the numpy program")
    ap.add_argument("--bpy", type=int, default=30, help="children made in bpy (0: skip)")
    ap.add_argument("--jobs", type=int, default=0, help="kindred --jobs (0: one per core)")
    ap.add_argument("--json", default=os.path.join(SCRATCH, "results.json"))
    ap.add_argument("--plot", default=None, help="write an SVG plot here")
    a = ap.parse_args()
    if not os.path.exists(KINDRED):
        subprocess.run(["cargo", "build", "--release", "--quiet"], cwd=ROOT, check=True)
    os.makedirs(SCRATCH, exist_ok=True)
    py = sys.executable
    me = os.path.abspath(__file__)
    results = {"date": time.strftime("%Y-%m-%d %H:%M:%S %Z"), "load_before": loadavg(), "sizes": [],
               "machine": machine()}
    jobs = ["--jobs", str(a.jobs)] if a.jobs else []
    bpy_manifest = None
    for n in [int(s) for s in a.sizes.split(",")]:
        lineage = lineage_for(n)
        row = {"n": n, "load": loadavg()}
        repeats = a.repeats if n < 10000 else 1
        ko, ro = os.path.join(SCRATCH, f"kindred-{n}"), os.path.join(SCRATCH, f"raw-{n}")
        # A first run gives the file list (and warms the founders' page cache).
        fresh(ko)
        subprocess.run([KINDRED, "run", "-q", lineage, "--out", ko] + jobs, check=True)
        files = files_of(ko)
        listing = os.path.join(SCRATCH, f"files-{n}.json")
        with open(listing, "w") as f:
            json.dump(files, f)
        row["files"], row["bytes"] = len(files), sum(s for _, s in files)
        manifest = os.path.join(SCRATCH, f"manifest-{n}.json")
        shutil.copyfile(os.path.join(ko, "manifest.json"), manifest)
        if n == min(int(s) for s in a.sizes.split(",")):
            bpy_manifest = (lineage, manifest)
        raw_t, raw2_t, kin_t, kin_m, raw_m = [], [], [], [], []
        for _ in range(repeats):
            fresh(ro)
            _, m, out = measured([py, me, "--worker", "raw", listing, ro, "1"])
            raw_t.append(json.loads(out)["write_s"])
            raw_m.append(m)
            fresh(ro)
            _, _, out = measured([py, me, "--worker", "raw", listing, ro, str(os.cpu_count())])
            raw2_t.append(json.loads(out)["write_s"])
            fresh(ro)
            fresh(ko)
            t, m, _ = measured([KINDRED, "run", "-q", lineage, "--out", ko] + jobs)
            kin_t.append(t)
            kin_m.append(m)
        row["raw1_s"], row["raw1_all_s"] = statistics.median(raw_t), raw_t
        row["rawp_s"], row["rawp_all_s"] = statistics.median(raw2_t), raw2_t
        # The baseline: the faster of one writer and one writer per core.
        row["raw_s"] = min(row["raw1_s"], row["rawp_s"])
        row["kindred_s"], row["kindred_all_s"] = statistics.median(kin_t), kin_t
        row["kindred_rss_mib"] = max(kin_m)
        row["raw_rss_mib"] = max(raw_m)
        row["kindred_per_s"] = n / row["kindred_s"]
        row["raw_files_per_s"] = len(files) / row["raw_s"]
        row["kindred_over_raw"] = row["kindred_s"] / row["raw_s"]
        if n <= a.numpy_max:
            no = fresh(os.path.join(SCRATCH, f"numpy-{n}"))
            t, m, _ = measured([py, me, "--worker", "numpy", lineage, manifest, no])
            row["numpy_s"], row["numpy_rss_mib"] = t, m
            row["numpy_over_kindred"] = t / row["kindred_s"]
            row["numpy_max_position_diff_m"] = compare_numpy(ko, no)
            print(f"numpy vs kindred, largest position difference: {row['numpy_max_position_diff_m']:.2g} m", flush=True)
            fresh(no)
        fresh(ko)
        results["sizes"].append(row)
        print(json.dumps(row), flush=True)

    if a.bpy and bpy_manifest:
        lineage, manifest = bpy_manifest
        bo = fresh(os.path.join(SCRATCH, "bpy"))
        t, m, out = measured([py, me, "--worker", "bpy", lineage, manifest, bo, str(a.bpy)])
        info = json.loads(out.strip().splitlines()[-1])
        info["rss_mib"], info["wall_s"] = m, t
        info["children_per_s"] = info["children"] / info["child_seconds"]
        info["load"] = loadavg()
        results["bpy"] = info
        for row in results["sizes"]:
            row["bpy_s"] = row["n"] / info["children_per_s"]
            row["bpy_over_kindred"] = row["bpy_s"] / row["kindred_s"]
        fresh(bo)
        print(json.dumps(info), flush=True)
    results["load_after"] = loadavg()
    with open(a.json, "w") as f:
        json.dump(results, f, indent=1)
    print()
    print(f"{'N':>7} {'raw s':>8} {'kindred s':>10} {'k/raw':>6} {'numpy s':>8} {'np/k':>6} "
          f"{'bpy s*':>9} {'bpy/k':>7} {'kindred MiB':>11} {'load':>5}")
    for r in results["sizes"]:
        f = lambda k, fmt: format(r[k], fmt) if k in r else "-"
        print(f"{r['n']:>7} {f('raw_s', '8.3f')} {f('kindred_s', '10.3f')} {f('kindred_over_raw', '6.2f')} "
              f"{f('numpy_s', '8.2f')} {f('numpy_over_kindred', '6.1f')} {f('bpy_s', '9.1f')} "
              f"{f('bpy_over_kindred', '7.0f')} {f('kindred_rss_mib', '11.1f')} {r['load'][0]:5.2f}")
    if "bpy" in results:
        b = results["bpy"]
        print(f"bpy: {b['children']} children in {b['child_seconds']:.2f} s = {b['children_per_s']:.2f} children/s "
              f"(setup {b['setup_seconds']:.1f} s, {b['shape_keys']} shape keys, peak RSS {b['rss_mib']:.0f} MiB); "
              "* bpy s = N / children/s")
    if a.plot:
        svg_plot(results, a.plot)
        print("plot:", a.plot)


if __name__ == "__main__":
    main()
