// A crowd pack part (docs/pack.md): one GLB holding the shared base mesh,
// the morph targets (sparse accessors for the gene zones) and one node per
// individual with its morph weights and colour class (the node's mesh).
//
// GLTFLoader would expand every sparse target into a dense array (1,316
// targets x 14,677 vertices x 2 in a generated lineage: 460 MB), so the
// targets are read here, kept sparse, and only the base mesh and the
// colour classes' materials go through GLTFLoader (the same materials and
// geometry as an individual GLB gives). Two uses:
// - evaluate(): one individual's positions and normals, base + sum of
//   weight x target, on the CPU (the single view);
// - textures(): the targets as data textures for the crowd's vertex
//   shader (crowd.js), which sums the same terms per instance.
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

const GLB_MAGIC = 0x46546c67;
const CHUNK_JSON = 0x4e4f534a;
const CHUNK_BIN = 0x004e4942;
const COMPONENTS = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 };
const ARRAYS = { 5121: Uint8Array, 5123: Uint16Array, 5125: Uint32Array, 5126: Float32Array };
// Targets' index lists and values in one texture are addressed by floats:
// exact up to 2^24.
const EXACT = 1 << 24;
// Width of the 2D textures that hold long 1D arrays.
export const ROW = 4096;

export function splitGlb(buffer) {
  const dv = new DataView(buffer);
  if (buffer.byteLength < 20 || dv.getUint32(0, true) !== GLB_MAGIC) throw new Error('not a GLB file');
  let json = null;
  let bin = null;
  let binChunk = null;
  for (let off = 12; off + 8 <= buffer.byteLength;) {
    const len = dv.getUint32(off, true);
    const type = dv.getUint32(off + 4, true);
    if (type === CHUNK_JSON) json = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, off + 8, len)));
    else if (type === CHUNK_BIN && !bin) {
      bin = new Uint8Array(buffer, off + 8, len);
      binChunk = new Uint8Array(buffer, off, 8 + len);
    }
    off += 8 + len;
  }
  if (!json) throw new Error('GLB without JSON');
  return { json, bin, binChunk };
}

// The typed array of a bufferView's slice (a view when aligned, else a copy).
function slice(bin, byteOffset, Type, length) {
  const at = bin.byteOffset + byteOffset;
  if (at % Type.BYTES_PER_ELEMENT === 0) return new Type(bin.buffer, at, length);
  return new Type(bin.buffer.slice(at, at + length * Type.BYTES_PER_ELEMENT));
}

// A float accessor: { dense: Float32Array } or { indices: Uint32Array,
// values: Float32Array } for a sparse one without a base view.
function readAccessor(json, bin, index) {
  const a = json.accessors[index];
  const n = COMPONENTS[a.type];
  if (a.componentType !== 5126) throw new Error(`accessor ${index}: not float`);
  let dense = null;
  if (a.bufferView !== undefined) {
    const v = json.bufferViews[a.bufferView];
    const stride = v.byteStride || n * 4;
    const off = (v.byteOffset || 0) + (a.byteOffset || 0);
    if (stride === n * 4) dense = slice(bin, off, Float32Array, a.count * n);
    else {
      dense = new Float32Array(a.count * n);
      const dv = new DataView(bin.buffer, bin.byteOffset + off);
      for (let i = 0; i < a.count; i++) {
        for (let k = 0; k < n; k++) dense[i * n + k] = dv.getFloat32(i * stride + k * 4, true);
      }
    }
  }
  if (!a.sparse) return { dense: dense || new Float32Array(a.count * n) };
  const s = a.sparse;
  const iv = json.bufferViews[s.indices.bufferView];
  const vv = json.bufferViews[s.values.bufferView];
  const IndexType = ARRAYS[s.indices.componentType];
  const indices = Uint32Array.from(slice(bin, (iv.byteOffset || 0) + (s.indices.byteOffset || 0), IndexType, s.count));
  const values = slice(bin, (vv.byteOffset || 0) + (s.values.byteOffset || 0), Float32Array, s.count * n);
  if (dense) {
    // A sparse accessor over a base view: apply it, keep it dense.
    const out = Float32Array.from(dense);
    for (let k = 0; k < s.count; k++) {
      for (let c = 0; c < n; c++) out[indices[k] * n + c] = values[k * n + c];
    }
    return { dense: out };
  }
  return { indices, values };
}

function hashList(a) {
  let h = 2166136261;
  for (let i = 0; i < a.length; i++) h = Math.imul(h ^ a[i], 16777619);
  return `${a.length}:${h >>> 0}`;
}

function sameList(a, b) {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

function allZero(values) {
  for (let i = 0; i < values.length; i++) if (values[i] !== 0) return false;
  return true;
}

// One primitive's targets, sparse. A target attribute's `group` is -2 when
// it does not touch the primitive, -1 when dense, else the index of its
// vertex list in `groups` (the zone targets of one gene share one list).
// `values` holds every target attribute's deltas back to back (xyz, then
// an unused w, as the texture has them), `offset` where each starts.
function primitiveTargets(json, bin, prim, vertexCount) {
  const groups = [];
  const byHash = new Map();
  const chunks = [];
  let total = 0;
  const attr = (index) => {
    if (index === undefined) return { group: -2, offset: 0 };
    const a = readAccessor(json, bin, index);
    if (a.dense) {
      if (allZero(a.dense)) return { group: -2, offset: 0 };
      const offset = total;
      chunks.push(a.dense);
      total += vertexCount;
      return { group: -1, offset };
    }
    if (allZero(a.values)) return { group: -2, offset: 0 };
    const key = hashList(a.indices);
    let list = byHash.get(key);
    let group = list ? list.find((g) => sameList(groups[g], a.indices)) : undefined;
    if (group === undefined) {
      group = groups.length;
      groups.push(a.indices);
      if (!list) byHash.set(key, (list = []));
      list.push(group);
    }
    const offset = total;
    chunks.push(a.values);
    total += a.indices.length;
    return { group, offset };
  };
  const targets = (prim.targets || []).map((t) => ({ position: attr(t.POSITION), normal: attr(t.NORMAL) }));
  if (total >= EXACT) throw new Error(`a pack primitive with ${total} target entries (more than 2^24)`);
  // Padded to whole texture rows: the crowd's texture uses it as it is.
  const values = new Float32Array(Math.max(1, Math.ceil(total / ROW)) * ROW * 4);
  let at = 0;
  for (const c of chunks) {
    const n = c.length / 3;
    for (let i = 0; i < n; i++) {
      values[(at + i) * 4] = c[i * 3];
      values[(at + i) * 4 + 1] = c[i * 3 + 1];
      values[(at + i) * 4 + 2] = c[i * 3 + 2];
    }
    at += n;
  }
  return { vertexCount, groups, targets, values };
}

// The GLB GLTFLoader is given: the part's accessors and materials, its
// colour class meshes without targets, one node per class.
function loaderGlb(json, binChunk) {
  const lite = { ...json };
  lite.meshes = json.meshes.map((m) => ({
    name: m.name,
    primitives: m.primitives.map(({ targets, ...p }) => p),
  }));
  lite.nodes = lite.meshes.map((m, i) => ({ mesh: i, name: `class ${i}` }));
  lite.scenes = [{ nodes: lite.nodes.map((_, i) => i) }];
  lite.scene = 0;
  delete lite.animations;
  delete lite.skins;
  let text = new TextEncoder().encode(JSON.stringify(lite));
  const padded = (text.length + 3) & ~3;
  const total = 12 + 8 + padded + (binChunk ? binChunk.length : 0);
  const out = new Uint8Array(total);
  const dv = new DataView(out.buffer);
  dv.setUint32(0, GLB_MAGIC, true);
  dv.setUint32(4, 2, true);
  dv.setUint32(8, total, true);
  dv.setUint32(12, padded, true);
  dv.setUint32(16, CHUNK_JSON, true);
  out.set(text, 20);
  out.fill(0x20, 20 + text.length, 20 + padded);
  text = null;
  if (binChunk) out.set(binChunk, 20 + padded);
  return out.buffer;
}

const loader = new GLTFLoader();

// Reads a part: its nodes (individuals), the base geometry and each colour
// class's materials (per primitive), and each primitive's targets.
export async function readPart(buffer) {
  const { json, bin, binChunk } = splitGlb(buffer);
  const mesh0 = json.meshes && json.meshes[0];
  if (!mesh0) throw new Error('pack part without meshes');
  const targetNames = (mesh0.extras && mesh0.extras.targetNames) || [];
  const T = (mesh0.primitives[0].targets || []).length;
  const gltf = await loader.parseAsync(loaderGlb(json, binChunk), '');
  const classes = gltf.scene.children.map((node) => {
    const meshes = [];
    node.traverse((o) => { if (o.isMesh) meshes.push(o); });
    return meshes;
  });
  const geometries = classes[0].map((m) => m.geometry);
  const primitives = mesh0.primitives.map((p, k) => primitiveTargets(json, bin, p, geometries[k].attributes.position.count));
  // Each individual: its colour class and its non-zero weights.
  const nodes = (json.nodes || []).map((n) => {
    const active = [];
    const w = n.weights || [];
    for (let t = 0; t < w.length; t++) if (w[t] !== 0) active.push(t);
    return {
      name: n.name,
      colourClass: n.mesh,
      targets: Uint16Array.from(active),
      weights: Float32Array.from(active, (t) => w[t]),
    };
  });
  const nodeOf = new Map(nodes.map((n, i) => [n.name, i]));
  return { targetNames, targetCount: T, geometries, classes, primitives, nodes, nodeOf };
}

// Individual `node`'s positions and normals per primitive, evaluated as an
// engine does: base + sum of weight x target (normals normalised).
export function evaluate(part, node) {
  const n = part.nodes[node];
  return part.primitives.map((prim, k) => {
    const g = part.geometries[k];
    const pos = Float32Array.from(g.attributes.position.array);
    const nor = Float32Array.from(g.attributes.normal.array);
    for (let a = 0; a < n.targets.length; a++) {
      const t = prim.targets[n.targets[a]];
      const w = n.weights[a];
      for (const [which, out] of [['position', pos], ['normal', nor]]) {
        const { group, offset } = t[which];
        if (group === -2) continue;
        const v = prim.values;
        if (group === -1) {
          for (let i = 0; i < prim.vertexCount; i++) {
            const s = (offset + i) * 4;
            out[i * 3] += w * v[s];
            out[i * 3 + 1] += w * v[s + 1];
            out[i * 3 + 2] += w * v[s + 2];
          }
        } else {
          const list = prim.groups[group];
          for (let e = 0; e < list.length; e++) {
            const i = list[e];
            const s = (offset + e) * 4;
            out[i * 3] += w * v[s];
            out[i * 3 + 1] += w * v[s + 1];
            out[i * 3 + 2] += w * v[s + 2];
          }
        }
      }
    }
    for (let i = 0; i < nor.length; i += 3) {
      const l = Math.hypot(nor[i], nor[i + 1], nor[i + 2]) || 1;
      nor[i] /= l; nor[i + 1] /= l; nor[i + 2] /= l;
    }
    return { position: pos, normal: nor };
  });
}

// One individual as a three.js object: a mesh per primitive with its
// evaluated positions and normals and its colour class's materials.
export function individual(part, node) {
  const group = new THREE.Group();
  const n = part.nodes[node];
  evaluate(part, node).forEach(({ position, normal }, k) => {
    const base = part.geometries[k];
    const g = new THREE.BufferGeometry();
    g.setIndex(base.index);
    g.setAttribute('position', new THREE.BufferAttribute(position, 3));
    g.setAttribute('normal', new THREE.BufferAttribute(normal, 3));
    if (base.attributes.uv) g.setAttribute('uv', base.attributes.uv);
    const mesh = new THREE.Mesh(g, part.classes[n.colourClass][k].material);
    group.add(mesh);
  });
  group.name = n.name;
  return group;
}

export function floatTexture(data, width, height, format) {
  const t = new THREE.DataTexture(data, width, height, format, THREE.FloatType);
  t.minFilter = THREE.NearestFilter;
  t.magFilter = THREE.NearestFilter;
  t.generateMipmaps = false;
  t.needsUpdate = true;
  return t;
}

// A 1D array of `n` texels (`c` floats each) as a ROW-wide texture.
export function rowsTexture(array, n, c) {
  n = Math.max(1, n);
  const height = Math.max(1, Math.ceil(n / ROW));
  let data = array;
  if (data.length !== ROW * height * c) {
    data = new Float32Array(ROW * height * c);
    data.set(array.subarray(0, n * c));
  }
  const format = { 1: THREE.RedFormat, 2: THREE.RGFormat, 4: THREE.RGBAFormat }[c];
  return floatTexture(data, ROW, height, format);
}

// A primitive's targets for the crowd's shader (cached on it):
// - values: every delta (xyz), as a texture;
// - zones: per vertex, the zone lists it is in, as (group, entry in the
//   group's list) pairs, as a texture, and `span`: where each vertex's
//   pairs start and how many there are (a vertex attribute).
// What each instance adds is listed per instance (crowd.js), by group.
export function textures(prim) {
  if (prim.tex) return prim.tex;
  const V = prim.vertexCount;
  const count = new Uint32Array(V);
  for (const list of prim.groups) for (const v of list) count[v]++;
  const span = new Float32Array(V * 2);
  let total = 0;
  for (let v = 0; v < V; v++) {
    span[v * 2] = total;
    span[v * 2 + 1] = count[v];
    total += count[v];
  }
  if (total >= EXACT) throw new Error('a pack primitive with too many zone vertices');
  const zones = new Float32Array(Math.max(1, total) * 2);
  const next = new Uint32Array(V);
  prim.groups.forEach((list, g) => {
    list.forEach((v, e) => {
      const at = span[v * 2] + next[v]++;
      zones[at * 2] = g;
      zones[at * 2 + 1] = e;
    });
  });
  prim.tex = {
    groups: prim.groups.length,
    span,
    zones: rowsTexture(zones, Math.max(1, total), 2),
    values: rowsTexture(prim.values, prim.values.length / 4, 4),
  };
  return prim.tex;
}
