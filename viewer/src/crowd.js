// The crowd view of a pack: everyone drawn at once as instances of the
// part's shared mesh. One THREE.InstancedMesh per part x colour class x
// primitive (split in chunks of CHUNK instances: the per-instance weight
// texture has one row per instance); each instance's morph weights are set
// with InstancedMesh.setMorphAt (three's per-instance weight texture).
//
// three's own instanced morphs loop over every target for every vertex,
// and keep every target as a dense layer of a texture: a generated pack
// has 1,316 targets (of which an individual uses ~40), which would take
// 600 MB and 1,316 texture reads per vertex and instance. So the standard
// material's vertex shader is patched (onBeforeCompile): each instance's
// targets with non-zero weight are listed by the zone list their deltas
// are over (instanceTextures: slot 0 the dense targets, 1 + g zone list g),
// and a vertex adds the dense ones and those of the zone lists it is in
// (pack.js textures()), each weight read from three's weight texture, each
// delta from the pack's sparse values. Big crowds get coarse meshes
// (crowdGeometry), whose vertices keep their exact morphs.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { ROW, floatTexture, textures } from './pack.js';
import { fitCanvas, stage } from './canvas.js';

export const CHUNK = 4096;
// Vertices drawn per frame above which big crowds get coarse meshes.
export const BUDGET = 2500000;
// Primitives this small (the eyes) are left out of coarse crowds: behind a
// coarse face they would show through.
const SMALL = 1000;

const DECLARATIONS = /* glsl */`
#define CROWD_ROW ${ROW}
uniform sampler2D crowdWeights;
uniform sampler2D crowdTable;
uniform sampler2D crowdEntries;
uniform sampler2D crowdZones;
uniform sampler2D crowdValues;
attribute float crowdVertex;
attribute vec2 crowdSpan;
vec4 crowdFetch( sampler2D s, int i ) {
	return texelFetch( s, ivec2( i % CROWD_ROW, i / CROWD_ROW ), 0 );
}
// Adds the instance's targets listed under a slot (0: dense targets, 1 + g:
// the targets over zone list g) at entry e of their values.
void crowdAdd( int slot, int e, inout vec3 p, inout vec3 n ) {
	vec4 span = texelFetch( crowdTable, ivec2( slot, gl_InstanceID ), 0 );
	int start = int( span.x );
	int positions = int( span.y );
	int all = positions + int( span.z );
	for ( int j = 0; j < all; j ++ ) {
		vec2 entry = texelFetch( crowdEntries, ivec2( start + j, gl_InstanceID ), 0 ).xy;
		float w = texelFetch( crowdWeights, ivec2( int( entry.x ) + 1, gl_InstanceID ), 0 ).r;
		vec3 d = w * crowdFetch( crowdValues, int( entry.y ) + e ).xyz;
		if ( j < positions ) p += d; else n += d;
	}
}
`;

// Base + sum over the instance's targets of weight x delta: the dense
// targets, then the zone targets of each zone list the vertex is in.
const SUM = /* glsl */`
vec3 crowdPosition = vec3( 0.0 );
vec3 crowdNormal = vec3( 0.0 );
crowdAdd( 0, int( crowdVertex + 0.5 ), crowdPosition, crowdNormal );
int crowdFirst = int( crowdSpan.x );
int crowdCount = int( crowdSpan.y );
for ( int q = 0; q < crowdCount; q ++ ) {
	vec2 zone = crowdFetch( crowdZones, crowdFirst + q ).xy;
	crowdAdd( int( zone.x ) + 1, int( zone.y ), crowdPosition, crowdNormal );
}
`;

function crowdMaterial(base, uniforms) {
  const m = base.clone();
  m.onBeforeCompile = (shader) => {
    Object.assign(shader.uniforms, uniforms);
    shader.vertexShader = shader.vertexShader
      .replace('#include <common>', `#include <common>\n${DECLARATIONS}`)
      .replace('#include <morphinstance_vertex>', SUM)
      .replace('#include <morphnormal_vertex>', 'objectNormal += crowdNormal;')
      .replace('#include <morphtarget_vertex>', 'transformed += crowdPosition;');
  };
  m.customProgramCacheKey = () => 'kindred-crowd';
  return m;
}

// What the instances of `list` (node indices) add on primitive `prim`:
// - table: per instance (row) and slot (0: dense, 1 + g: zone list g),
//   where its entries start, how many are positions, how many normals;
// - entries: per instance, (target, offset of the target's values).
export function instanceTextures(prim, nodes, list) {
  const slots = prim.groups.length + 1;
  const per = list.map((node) => {
    const bySlot = Array.from({ length: slots }, () => [[], []]);
    for (const t of nodes[node].targets) {
      const target = prim.targets[t];
      ['position', 'normal'].forEach((which, k) => {
        const { group, offset } = target[which];
        if (group !== -2) bySlot[group + 1][k].push(t, offset);
      });
    }
    return bySlot;
  });
  let width = 1;
  for (const bySlot of per) {
    let n = 0;
    for (const [p, q] of bySlot) n += (p.length + q.length) / 2;
    width = Math.max(width, n);
  }
  const table = new Float32Array(slots * list.length * 4);
  const entries = new Float32Array(width * list.length * 2);
  per.forEach((bySlot, row) => {
    let at = 0;
    bySlot.forEach(([p, q], slot) => {
      table.set([at, p.length / 2, q.length / 2, 0], (row * slots + slot) * 4);
      entries.set(p, (row * width + at) * 2);
      entries.set(q, (row * width + at + p.length / 2) * 2);
      at += (p.length + q.length) / 2;
    });
  });
  return {
    table: floatTexture(table, slots, list.length, THREE.RGBAFormat),
    entries: floatTexture(entries, width, list.length, THREE.RGFormat),
  };
}

// The crowd's mesh of a primitive: its index, positions and normals, and
// each vertex's index in the pack's mesh (`crowdVertex`, which the shader
// looks the targets up by). `target`: about how many vertices to keep;
// fewer than the primitive has makes a coarse mesh for big crowds: the
// vertices are clustered on a grid, each cluster kept as the one of its
// vertices nearest to its mean (so the targets apply to it unchanged), and
// the triangles that do not collapse are kept.
export function crowdGeometry(base, span, target = Infinity) {
  const V = base.attributes.position.count;
  const g = new THREE.BufferGeometry();
  if (target >= V * 0.75) {
    g.setIndex(base.index);
    g.setAttribute('position', base.attributes.position);
    g.setAttribute('normal', base.attributes.normal);
    g.setAttribute('crowdVertex', new THREE.BufferAttribute(Float32Array.from({ length: V }, (_, i) => i), 1));
    g.setAttribute('crowdSpan', new THREE.BufferAttribute(span, 2));
    g.morphTargetsRelative = true;
    g.userData.vertices = V;
    return g;
  }
  const pos = base.attributes.position.array;
  base.computeBoundingBox();
  const lo = base.boundingBox.min;
  const cells = (size) => {
    const key = new Float64Array(V);
    for (let v = 0; v < V; v++) {
      const x = Math.floor((pos[v * 3] - lo.x) / size);
      const y = Math.floor((pos[v * 3 + 1] - lo.y) / size);
      const z = Math.floor((pos[v * 3 + 2] - lo.z) / size);
      key[v] = (x * 131072 + y) * 131072 + z;
    }
    return key;
  };
  const occupied = (key) => new Set(key).size;
  // The cell size that keeps about `target` vertices (halving on a log scale).
  let big = base.boundingBox.getSize(new THREE.Vector3()).length();
  let small = big / 1e5;
  for (let i = 0; i < 24; i++) {
    const mid = Math.sqrt(small * big);
    if (occupied(cells(mid)) > target) small = mid; else big = mid;
  }
  const key = cells(big);
  const members = new Map();
  for (let v = 0; v < V; v++) {
    if (!members.has(key[v])) members.set(key[v], []);
    members.get(key[v]).push(v);
  }
  const rep = new Int32Array(V);
  const kept = [];
  for (const list of members.values()) {
    let mx = 0; let my = 0; let mz = 0;
    for (const v of list) { mx += pos[v * 3]; my += pos[v * 3 + 1]; mz += pos[v * 3 + 2]; }
    mx /= list.length; my /= list.length; mz /= list.length;
    let best = list[0];
    let bestD = Infinity;
    for (const v of list) {
      const d = (pos[v * 3] - mx) ** 2 + (pos[v * 3 + 1] - my) ** 2 + (pos[v * 3 + 2] - mz) ** 2;
      if (d < bestD) { bestD = d; best = v; }
    }
    kept.push(best);
    for (const v of list) rep[v] = best;
  }
  kept.sort((a, b) => a - b);
  const local = new Map(kept.map((v, i) => [v, i]));
  const index = base.index.array;
  const triangles = [];
  const seen = new Set();
  for (let t = 0; t < index.length; t += 3) {
    const a = local.get(rep[index[t]]);
    const b = local.get(rep[index[t + 1]]);
    const c = local.get(rep[index[t + 2]]);
    if (a === b || b === c || a === c) continue;
    const k = [a, b, c].sort((x, y) => x - y).join(',');
    if (seen.has(k)) continue;
    seen.add(k);
    triangles.push(a, b, c);
  }
  const p = new Float32Array(kept.length * 3);
  const zs = new Float32Array(kept.length * 2);
  kept.forEach((v, i) => {
    p.set(pos.subarray(v * 3, v * 3 + 3), i * 3);
    zs.set(span.subarray(v * 2, v * 2 + 2), i * 2);
  });
  g.setIndex(triangles);
  g.setAttribute('position', new THREE.BufferAttribute(p, 3));
  // The coarse surface's own normals (a kept vertex's normal belongs to
  // the fine surface around it: the face's folds would catch the light).
  g.computeVertexNormals();
  g.setAttribute('crowdVertex', new THREE.BufferAttribute(Float32Array.from(kept), 1));
  g.setAttribute('crowdSpan', new THREE.BufferAttribute(zs, 2));
  g.userData.vertices = kept.length;
  return g;
}

// Everyone's place: a grid in family order, founders at the back. Each
// generation starts a new row; in a generation, people keep the chart's
// left-to-right order (`xs`).
export function layout(people, xs, size) {
  const n = people.length;
  const columns = Math.max(4, Math.ceil(Math.sqrt(n)));
  const order = people.map((p, i) => i)
    .sort((a, b) => people[a].generation - people[b].generation || xs[a] - xs[b] || a - b);
  const cell = [];
  let row = 0;
  let col = 0;
  let gen = people.length ? people[order[0]].generation : 0;
  for (const i of order) {
    if (people[i].generation !== gen || col === columns) {
      row += people[i].generation !== gen ? 1.5 : 1;
      col = 0;
      gen = people[i].generation;
    }
    cell[i] = [col, row];
    col++;
  }
  const dx = size.x * 1.15;
  const dz = size.y * 0.75;
  return cell.map(([c, r]) => new THREE.Vector3((c - (columns - 1) / 2) * dx, 0, (r - row) * dz));
}

export class Crowd {
  constructor(root) {
    this.root = root;
    this.canvas = root.querySelector('canvas');
    Object.assign(this, stage(this.canvas));
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.addEventListener('change', () => this.render());
    this.meshes = [];
    this.where = [];
    this.offsets = [];
    this.count = 0;
    this.marker = null;
    this.onPick = null;
    let down = null;
    this.canvas.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
    this.canvas.addEventListener('pointerup', (e) => {
      if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return;
      down = null;
      const i = this.pickAt(e.clientX, e.clientY);
      if (i !== null && this.onPick) this.onPick(i);
    });
  }

  // parts: [{ part, people: [person index, ...] }]; people: everyone;
  // xs: the chart's x of each person; full: every vertex whatever the
  // crowd's size (else coarse meshes above `budget` vertices).
  build(parts, people, xs, full = false, budget = BUDGET) {
    this.clear();
    this.parts = parts;
    this.people = people;
    this.xs = xs;
    const first = parts[0].part;
    this.box = new THREE.Box3();
    for (const g of first.geometries) {
      g.computeBoundingBox();
      this.box.union(g.boundingBox);
    }
    this.size = this.box.getSize(new THREE.Vector3());
    this.offsets = layout(people, xs, this.size);
    const n = parts.reduce((a, p) => a + p.people.length, 0);
    const total = first.geometries.reduce((a, g) => a + g.attributes.position.count, 0);
    this.coarse = !full && n * total > budget;
    // The share of vertices kept.
    const share = Math.max(300 / total, budget / Math.max(1, n) / total);
    this.vertices = 0;
    const matrix = new THREE.Matrix4();
    const influences = { morphTargetInfluences: null };
    for (const { part, people: who } of parts) {
      const T = part.targetCount;
      if (T + 1 > this.renderer.capabilities.maxTextureSize) {
        throw new Error(`a pack of ${T} targets: more than this browser's texture width`);
      }
      const tex = part.primitives.map(textures);
      const key = this.coarse ? `coarse${share}` : 'full';
      part.crowdGeometries = part.crowdGeometries || {};
      if (!part.crowdGeometries[key]) {
        part.crowdGeometries[key] = part.geometries.map((g, k) => {
          const v = g.attributes.position.count;
          if (!this.coarse) return crowdGeometry(g, tex[k].span);
          return v <= SMALL ? null : crowdGeometry(g, tex[k].span, Math.round(v * share));
        });
      }
      const geometries = part.crowdGeometries[key];
      if (part === first) this.vertices = geometries.reduce((a, g) => a + (g ? g.userData.vertices : 0), 0);
      const weights = new Float32Array(T);
      influences.morphTargetInfluences = weights;
      // The part's people by colour class, in chunks.
      const byClass = new Map();
      for (const person of who) {
        const node = part.nodeOf.get(people[person].id);
        if (node === undefined) continue;
        const c = part.nodes[node].colourClass;
        if (!byClass.has(c)) byClass.set(c, []);
        byClass.get(c).push([person, node]);
      }
      for (const [c, members] of byClass) {
        for (let s = 0; s < members.length; s += CHUNK) {
          const chunk = members.slice(s, s + CHUNK);
          const nodes = chunk.map(([, node]) => node);
          // glTF targets are relative: the base influence is 1.
          const relative = new THREE.BufferGeometry();
          relative.morphTargetsRelative = true;
          const im0 = new THREE.InstancedMesh(relative, null, chunk.length);
          chunk.forEach(([person, node], i) => {
            const nd = part.nodes[node];
            weights.fill(0);
            nd.targets.forEach((t, a) => { weights[t] = nd.weights[a]; });
            im0.setMorphAt(i, influences);
            const o = this.offsets[person];
            im0.setMatrixAt(i, matrix.makeTranslation(o.x, o.y, o.z));
          });
          // One weight texture and instance matrices for all the primitives.
          const weightTexture = im0.morphTexture;
          weightTexture.needsUpdate = true;
          const group = [];
          geometries.forEach((geometry, k) => {
            if (!geometry) return;
            const im = new THREE.InstancedMesh(geometry, null, chunk.length);
            im.instanceMatrix.copy(im0.instanceMatrix);
            im.instanceMatrix.needsUpdate = true;
            im.morphTexture = weightTexture;
            const own = instanceTextures(part.primitives[k], part.nodes, nodes);
            const uniforms = {
              crowdWeights: { value: weightTexture },
              crowdTable: { value: own.table },
              crowdEntries: { value: own.entries },
              crowdZones: { value: tex[k].zones },
              crowdValues: { value: tex[k].values },
            };
            im.material = crowdMaterial(part.classes[c][k].material, uniforms);
            im.material.userData.crowd = uniforms;
            // Morphs move vertices outside the base mesh's bounds.
            im.frustumCulled = false;
            im.userData = { part, primitive: k, own: [own.table, own.entries] };
            this.scene.add(im);
            this.meshes.push(im);
            group.push(im);
          });
          // im0 only filled the weight texture (setMorphAt) and matrices.
          im0.morphTexture = null;
          im0.dispose();
          relative.dispose();
          chunk.forEach(([person], i) => { this.where[person] = { meshes: group, instance: i }; });
          this.count += chunk.length;
        }
      }
    }
    if (!this.marker) {
      const cone = new THREE.ConeGeometry(this.size.x * 0.1, this.size.y * 0.15, 16);
      cone.rotateX(Math.PI);
      this.marker = new THREE.Mesh(cone, new THREE.MeshBasicMaterial({ color: 0xe01010 }));
      this.marker.visible = false;
      this.scene.add(this.marker);
      this.frameAll();
    }
  }

  // Removes the instanced meshes (a rebuild at another detail).
  clear() {
    for (const im of this.meshes) {
      this.scene.remove(im);
      im.material.dispose();
      for (const t of im.userData.own) t.dispose();
      im.dispose();
    }
    this.meshes = [];
    this.where = [];
    this.count = 0;
  }

  // The camera in front of the crowd, a little above, as near as it can be
  // with everyone in view.
  frameAll() {
    const all = new THREE.Box3();
    for (const o of this.offsets) {
      if (!o) continue;
      all.expandByPoint(o.clone().add(this.box.min));
      all.expandByPoint(o.clone().add(this.box.max));
    }
    this.resize();
    const centre = all.getCenter(new THREE.Vector3());
    const up = Math.PI / 7;
    const back = new THREE.Vector3(0, Math.sin(up), Math.cos(up));
    const right = new THREE.Vector3(1, 0, 0);
    const top = new THREE.Vector3().crossVectors(back, right);
    const tanV = Math.tan((this.camera.fov * Math.PI) / 360);
    const tanH = tanV * this.camera.aspect;
    let dist = 0;
    for (let k = 0; k < 8; k++) {
      const c = new THREE.Vector3(k & 1 ? all.max.x : all.min.x, k & 2 ? all.max.y : all.min.y,
        k & 4 ? all.max.z : all.min.z).sub(centre);
      const a = c.dot(back);
      dist = Math.max(dist, a + Math.abs(c.dot(right)) / tanH, a + Math.abs(c.dot(top)) / tanV);
    }
    dist *= 1.05;
    this.camera.position.copy(centre).addScaledVector(back, dist);
    this.camera.near = dist / 1000;
    this.camera.far = dist * 10;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(centre);
    this.controls.update();
  }

  resize() {
    fitCanvas(this.renderer, this.camera, this.canvas, [600, 400]);
  }

  render() {
    this.resize();
    this.renderer.render(this.scene, this.camera);
  }

  // The person whose instance is nearest along the ray through a client
  // point, or null: the instances whose box the ray enters, nearest first,
  // tried against their primitives' triangles (the base mesh, without its
  // morphs) until no box is nearer than the nearest hit.
  pickAt(x, y) {
    const r = this.canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2(((x - r.left) / r.width) * 2 - 1, -((y - r.top) / r.height) * 2 + 1);
    const ray = new THREE.Raycaster();
    ray.setFromCamera(ndc, this.camera);
    const box = new THREE.Box3();
    const hit = new THREE.Vector3();
    const boxes = [];
    this.offsets.forEach((o, i) => {
      if (!o || !this.where[i]) return;
      box.min.copy(this.box.min).add(o);
      box.max.copy(this.box.max).add(o);
      if (ray.ray.intersectBox(box, hit)) boxes.push([hit.distanceTo(ray.ray.origin), i]);
    });
    boxes.sort((a, b) => a[0] - b[0]);
    let best = null;
    let bestD = Infinity;
    const probe = new THREE.Mesh(undefined, new THREE.MeshBasicMaterial({ side: THREE.DoubleSide }));
    for (const [d, i] of boxes) {
      if (d > bestD) break;
      probe.position.copy(this.offsets[i]);
      probe.updateMatrixWorld();
      for (const im of this.where[i].meshes) {
        probe.geometry = im.geometry;
        const hits = ray.intersectObject(probe, false);
        if (hits.length && hits[0].distance < bestD) {
          bestD = hits[0].distance;
          best = i;
        }
      }
    }
    probe.material.dispose();
    return best;
  }

  // Client coordinates of person `i`'s chest on the canvas.
  screenOf(i) {
    const o = this.offsets[i];
    const p = new THREE.Vector3(o.x + (this.box.min.x + this.box.max.x) / 2,
      this.box.min.y + this.size.y * 0.7, o.z).project(this.camera);
    const r = this.canvas.getBoundingClientRect();
    return { x: r.left + (p.x + 1) / 2 * r.width, y: r.top + (1 - p.y) / 2 * r.height };
  }

  // Points at person `i` in the crowd.
  mark(i) {
    const o = this.offsets[i];
    if (!this.marker || !o || !this.where[i]) return;
    this.marker.position.set(o.x + (this.box.min.x + this.box.max.x) / 2, this.box.max.y + this.size.y * 0.1, o.z);
    this.marker.visible = true;
    this.render();
  }

  // Test hooks: the weights given to setMorphAt for person `i`, read back
  // from the instanced mesh (InstancedMesh.getMorphAt), and its targets
  // with non-zero weight as the shader reads them.
  weightsOf(i) {
    const w = this.where[i];
    if (!w) return null;
    const im = w.meshes[0];
    const out = { morphTargetInfluences: new Array(im.userData.part.targetCount).fill(0) };
    im.getMorphAt(w.instance, out);
    return out.morphTargetInfluences;
  }

  // Test hook: person `i`'s crowd vertices, computed on the CPU exactly as
  // the patched shader reads its textures: { ids (the vertices' indices in
  // the pack's mesh, all primitives in a row), positions (xyz per id) }.
  emulate(i) {
    const w = this.where[i];
    if (!w) return null;
    const part = w.meshes[0].userData.part;
    const row = w.instance;
    const ids = [];
    const out = [];
    let start = 0;
    part.geometries.forEach((full, k) => {
      const im = w.meshes.find((m) => m.userData.primitive === k);
      if (!im) {
        start += full.attributes.position.count;
        return;
      }
      const geometry = im.geometry;
      const u = im.material.userData.crowd;
      // texelFetch(tex, (x, y)) and crowdFetch(tex, i), of c floats.
      const texel = (tex, x, y, c) => {
        const s = (y * tex.image.width + x) * c;
        return Array.from(tex.image.data.subarray(s, s + c));
      };
      const fetch = (tex, at, c) => texel(tex, at % ROW, Math.floor(at / ROW), c);
      const add = (slot, e, p, n) => {
        const [first, positions, normals] = texel(u.crowdTable.value, slot, row, 4);
        for (let j = 0; j < positions + normals; j++) {
          const [t, offset] = texel(u.crowdEntries.value, first + j, row, 2);
          const [wt] = texel(u.crowdWeights.value, t + 1, row, 1);
          const d = fetch(u.crowdValues.value, offset + e, 4);
          const to = j < positions ? p : n;
          to[0] += wt * d[0]; to[1] += wt * d[1]; to[2] += wt * d[2];
        }
      };
      const base = geometry.attributes.position.array;
      const vertex = geometry.attributes.crowdVertex.array;
      const span = geometry.attributes.crowdSpan.array;
      for (let j = 0; j < geometry.attributes.position.count; j++) {
        const v = Math.round(vertex[j]);
        const p = [base[j * 3], base[j * 3 + 1], base[j * 3 + 2]];
        const n = [0, 0, 0];
        add(0, v, p, n);
        for (let q = 0; q < span[j * 2 + 1]; q++) {
          const [g, e] = fetch(u.crowdZones.value, span[j * 2] + q, 2);
          add(g + 1, e, p, n);
        }
        ids.push(start + v);
        out.push(p[0], p[1], p[2]);
      }
      start += full.attributes.position.count;
    });
    return { ids, positions: out };
  }

  // Test hook: person `i` drawn by the crowd's shader (the other instances
  // hidden) and, with the same camera and lights, the CPU-evaluated meshes
  // `objects` (THREE.Group each, placed where `i` stands); returns the
  // mean pixel difference of each against the crowd's picture, and how
  // many pixels the crowd's picture covers.
  check(i, objects) {
    const w = this.where[i];
    const o = this.offsets[i];
    const own = new Set(w.meshes);
    const saved = this.camera.clone();
    const target = this.controls.target.clone();
    const hidden = new THREE.Matrix4().makeScale(0, 0, 0);
    const keep = new THREE.Matrix4();
    const matrices = [];
    for (const im of this.meshes) {
      im.visible = own.has(im);
      if (!im.visible) continue;
      matrices.push(im.instanceMatrix.array.slice());
      im.getMatrixAt(w.instance, keep);
      for (let k = 0; k < im.count; k++) im.setMatrixAt(k, k === w.instance ? keep : hidden);
      im.instanceMatrix.needsUpdate = true;
    }
    const marked = this.marker.visible;
    this.marker.visible = false;
    // Head and shoulders, as the individual view frames them.
    const h = this.size.y * 0.2;
    const look = new THREE.Vector3(o.x + (this.box.min.x + this.box.max.x) / 2, this.box.max.y - h * 0.5, o.z);
    const dist = h / Math.tan((this.camera.fov * Math.PI) / 360) * 1.4;
    this.camera.position.set(look.x, look.y, look.z + dist + this.size.z);
    this.camera.lookAt(look);
    this.resize();
    const pixels = (scene) => {
      this.renderer.render(scene, this.camera);
      const c = document.createElement('canvas');
      c.width = this.canvas.width; c.height = this.canvas.height;
      const g = c.getContext('2d');
      g.drawImage(this.canvas, 0, 0);
      return g.getImageData(0, 0, c.width, c.height).data;
    };
    const crowd = pixels(this.scene);
    let painted = 0;
    for (let p = 0; p < crowd.length; p += 4) {
      if (Math.abs(crowd[p] - 0xee) + Math.abs(crowd[p + 1] - 0xee) + Math.abs(crowd[p + 2] - 0xea) > 24) painted++;
    }
    const differences = objects.map((object) => {
      const scene = new THREE.Scene();
      for (const l of this.scene.children) if (l.isLight) scene.add(l.clone());
      object.position.copy(o);
      scene.add(object);
      const d = pixels(scene);
      let sum = 0;
      for (let p = 0; p < d.length; p++) if (p % 4 !== 3) sum += Math.abs(d[p] - crowd[p]);
      return sum / (d.length * 0.75);
    });
    let at = 0;
    for (const im of this.meshes) {
      if (im.visible) {
        im.instanceMatrix.array.set(matrices[at++]);
        im.instanceMatrix.needsUpdate = true;
      }
      im.visible = true;
    }
    this.marker.visible = marked;
    this.camera.copy(saved);
    this.controls.target.copy(target);
    this.controls.update();
    this.render();
    return { painted, total: crowd.length / 4, differences };
  }
}
