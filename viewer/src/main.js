// kindred's web viewer: the pedigree chart (inline SVG written by kindred),
// a gene picker that recolours it, and one or two three.js views of the
// individuals clicked, with their genotype, origins and hidden alleles;
// for a crowd pack, the whole crowd as instances (crowd.js); a rigged
// individual's clips and blendshapes (rig.js).
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { meshBytes, loadPart, loadZones } from './meshes.js';
import { individual } from './pack.js';
import { Crowd } from './crowd.js';
import { fitCanvas, stage } from './canvas.js';
import { Rig } from './rig.js';

const data = JSON.parse(document.getElementById('kindred-data').textContent);
const people = data.people;
const indexOf = new Map(people.map((p, i) => [p.id, i]));
const svg = document.querySelector('#chart svg');
const symbols = new Map();
for (const g of svg.querySelectorAll('g.person')) symbols.set(g.dataset.id, g);
const statusLine = document.getElementById('status');
// A pack's part is one mesh for many people: the first of them names its
// wrapper script (file://).
const firstWith = new Map();
people.forEach((p, i) => { if (p.mesh && !firstWith.has(p.mesh)) firstWith.set(p.mesh, i); });
const CLASSES = { E: 'expresses', C: 'carrier', X: 'clear', U: 'unknown' };
let currentTrait = data.traits[data.initial];

function say(text) {
  statusLine.textContent = text;
}

// ------------------------------------------------------------ gene picker
const select = document.getElementById('trait');
data.traits.forEach((t, i) => {
  const o = document.createElement('option');
  o.value = String(i);
  o.textContent = `${t.gene} = ${t.allele}`;
  select.append(o);
});
select.value = String(data.initial);
select.addEventListener('change', () => applyTrait(Number(select.value)));

function addMark(g, tag, attrs) {
  const m = document.createElementNS('http://www.w3.org/2000/svg', tag);
  for (const [k, v] of Object.entries(attrs)) m.setAttribute(k, v);
  g.querySelector('.symbol').after(m);
}

function applyTrait(i) {
  const t = data.traits[i];
  currentTrait = t;
  people.forEach((p, k) => {
    const g = symbols.get(p.id);
    if (!g) return;
    const cls = CLASSES[t.status[k]];
    // kindred writes a carrier's dot and an unknown's line only where they
    // show: add them when a status needs them.
    if (cls === 'carrier' && !g.querySelector('.dot')) addMark(g, 'circle', { class: 'dot', r: '4.5' });
    if (cls === 'unknown' && !g.querySelector('.slash')) {
      addMark(g, 'line', { class: 'slash', x1: '-21', y1: '21', x2: '21', y2: '-21' });
    }
    g.classList.remove('expresses', 'carrier', 'clear', 'unknown');
    g.classList.add(cls);
    g.dataset.status = cls;
  });
  svg.dataset.gene = t.gene;
  svg.dataset.allele = t.allele;
  const heading = svg.querySelector('.heading');
  if (heading) heading.textContent = `${data.lineage}: ${t.gene} = ${t.allele}`;
  for (const v of views) v.highlight(t.gene);
}

// ------------------------------------------------------------ genotype panel
// Where an allele came from: walk "origin" (which homolog of the parent it
// was copied from) up to a founder, as `kindred inspect` does.
const geneIndex = new Map(data.genes.map((g, i) => [g, i]));
function chain(person, gene, slot) {
  const out = [];
  const g = geneIndex.get(gene);
  let at = person;
  let side = slot;
  while (at.father && at.mother) {
    const from = at.origin[2 * g + (side === 'P' ? 0 : 1)];
    if (from !== 'P' && from !== 'M') break;
    at = people[indexOf.get(side === 'P' ? at.father : at.mother)];
    out.push(at.id);
    side = from;
  }
  return out;
}

function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

function infoPanel(person) {
  const box = el('div');
  const parents = person.father ? `child of ${person.father} and ${person.mother}` : 'founder';
  box.append(el('h2', {}, `${person.number} ${person.id}`));
  box.append(el('p', {}, `${person.sex}, generation ${person.generation}, ${parents}`));
  const table = el('table', { class: 'genotype' });
  const head = el('tr');
  for (const h of ['gene', 'paternal allele', 'maternal allele']) head.append(el('th', {}, h));
  table.append(head);
  const hidden = person.hidden || {};
  data.genes.forEach((gene, g) => {
    const pair = [data.labels[person.alleles[2 * g]], data.labels[person.alleles[2 * g + 1]]];
    const tr = el('tr', { 'data-gene': gene });
    tr.append(el('td', {}, gene));
    ['P', 'M'].forEach((slot, k) => {
      const via = chain(person, gene, slot);
      const hides = (hidden[gene] || []).includes(pair[k]) && pair[0] !== pair[1];
      const td = el('td', { class: hides ? 'hidden-allele' : '' },
        pair[k] + (via.length ? ` via ${via.join(' < ')}` : '') + (hides ? ' (hidden)' : ''));
      tr.append(td);
    });
    if (currentTrait && gene === currentTrait.gene) tr.classList.add('picked');
    table.append(tr);
  });
  box.append(table);
  const list = Object.entries(hidden).flatMap(([g, as]) => as.map((a) => `${g}: ${a}`));
  box.append(el('h3', {}, 'carries hidden'));
  box.append(el('p', { class: 'carries' }, list.length ? list.join(', ') : 'nothing'));
  return box;
}

// ------------------------------------------------------------ 3D views
const loader = new GLTFLoader();

class View {
  constructor(root) {
    this.root = root;
    this.canvas = root.querySelector('canvas');
    this.info = root.querySelector('.info');
    Object.assign(this, stage(this.canvas));
    this.model = null;
    this.person = null;
    this.angle = 0;
    this.token = 0;
    this.rig = new Rig(root, () => this.render());
    let drag = null;
    this.canvas.addEventListener('pointerdown', (e) => { drag = e.clientX; });
    window.addEventListener('pointerup', () => { drag = null; });
    this.canvas.addEventListener('pointermove', (e) => {
      if (drag === null || !this.model) return;
      this.angle += (e.clientX - drag) * 0.01;
      drag = e.clientX;
      this.model.rotation.y = this.angle;
      this.render();
    });
  }

  resize() {
    fitCanvas(this.renderer, this.camera, this.canvas, [400, 400]);
  }

  render() {
    this.resize();
    this.renderer.render(this.scene, this.camera);
  }

  async show(index) {
    const person = people[index];
    const token = ++this.token;
    this.root.dataset.loaded = '';
    this.info.replaceChildren(infoPanel(person));
    say(`loading ${person.id}`);
    let model;
    let clips = [];
    if (data.crowd) {
      // A pack: the person's node evaluated from their part.
      const part = await loadPart(person, firstWith.get(person.mesh), data.fileMeshes);
      const node = part.nodeOf.get(person.id);
      if (node === undefined) throw new Error(`${person.id} is not in ${person.mesh}`);
      model = individual(part, node);
    } else {
      const bytes = await meshBytes(person, index, data.fileMeshes);
      const gltf = await loader.parseAsync(bytes, '');
      model = gltf.scene;
      clips = gltf.animations;
    }
    if (token !== this.token) return;
    if (this.model) {
      this.rig.detach();
      this.scene.remove(this.model);
      this.model.traverse((o) => { if (o.geometry) o.geometry.dispose(); });
    }
    this.model = model;
    this.model.rotation.y = this.angle;
    this.scene.add(this.model);
    this.person = person;
    this.frame();
    this.rig.attach(this.model, clips);
    await this.highlight(currentTrait && currentTrait.gene);
    this.render();
    this.root.dataset.loaded = person.id;
    say(`${person.id} loaded`);
  }

  frame() {
    const box = new THREE.Box3().setFromObject(this.model);
    const size = box.getSize(new THREE.Vector3());
    const centre = box.getCenter(new THREE.Vector3());
    // The head and shoulders: the top fifth of the body.
    const h = Math.max(size.y * 0.2, 1e-3);
    const target = new THREE.Vector3(centre.x, box.max.y - h * 0.5, centre.z);
    const dist = h / Math.tan((this.camera.fov * Math.PI) / 360) * 1.4;
    this.camera.position.set(target.x, target.y, target.z + dist + size.z / 2);
    this.camera.near = dist / 100;
    this.camera.far = dist * 100;
    this.camera.lookAt(target);
    this.camera.updateProjectionMatrix();
  }

  // Tints the picked gene's zone: vertex colours blend to red by weight.
  async highlight(gene) {
    if (!this.model) return;
    const zones = await loadZones();
    const zone = (gene && zones[gene]) || [];
    const meshes = [];
    this.model.traverse((o) => { if (o.isMesh) meshes.push(o); });
    let start = 0;
    for (const mesh of meshes) {
      const n = mesh.geometry.attributes.position.count;
      const colours = new Float32Array(n * 3).fill(1);
      for (const [v, w] of zone) {
        const i = v - start;
        if (i < 0 || i >= n) continue;
        colours[i * 3 + 1] = 1 - 0.9 * w;
        colours[i * 3 + 2] = 1 - 0.9 * w;
      }
      mesh.geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
      if (!mesh.userData.ownMaterial) {
        mesh.material = mesh.material.clone();
        mesh.userData.ownMaterial = true;
      }
      mesh.material.vertexColors = true;
      mesh.material.needsUpdate = true;
      start += n;
    }
    this.root.dataset.zone = gene && zones[gene] ? gene : '';
    this.render();
  }
}

const viewA = new View(document.getElementById('view-a'));
const viewB = new View(document.getElementById('view-b'));
const views = [viewA, viewB];
const compare = document.getElementById('compare');
compare.addEventListener('change', () => {
  document.getElementById('view-b').hidden = !compare.checked;
  document.body.classList.toggle('comparing', compare.checked);
  // The views' canvases changed size: draw them again at the new size.
  for (const v of views) if (v.model) v.render();
});

let selected = [];
function pick(id) {
  const index = indexOf.get(id);
  if (index === undefined) return;
  const second = compare.checked && selected.length > 0;
  const view = second ? viewB : viewA;
  if (second) selected = [selected[0], id]; else selected = [id];
  for (const g of symbols.values()) g.classList.remove('selected', 'selected-b');
  symbols.get(selected[0]).classList.add('selected');
  if (selected[1]) symbols.get(selected[1]).classList.add('selected-b');
  if (crowd) crowd.mark(index);
  view.show(index).catch((e) => {
    say(`${id}: ${e.message}`);
    view.root.dataset.error = e.message;
  });
}

// ------------------------------------------------------------ crowd
// A pack's people all at once: every part read, every person an instance.
let crowd = null;
let crowdLoading = null;
const crowdRoot = document.getElementById('crowd');
const crowdToggle = document.getElementById('crowd-toggle');
const crowdFull = document.getElementById('crowd-full');
const crowdNote = crowdRoot.querySelector('.crowd-note');
function chartX(id) {
  const g = symbols.get(id);
  const m = g && /translate\(([-\d.]+),([-\d.]+)\)/.exec(g.getAttribute('transform'));
  return m ? Number(m[1]) : 0;
}

async function loadCrowd() {
  const t0 = performance.now();
  const byPart = new Map();
  people.forEach((p, i) => {
    if (!p.mesh) return;
    if (!byPart.has(p.mesh)) byPart.set(p.mesh, []);
    byPart.get(p.mesh).push(i);
  });
  const parts = [];
  let k = 0;
  for (const [mesh, who] of byPart) {
    say(`crowd: reading ${mesh} (${++k} of ${byPart.size})`);
    const part = await loadPart(people[who[0]], who[0], data.fileMeshes);
    parts.push({ part, people: who });
  }
  const c = new Crowd(crowdRoot);
  c.onPick = (i) => pick(people[i].id);
  crowdRoot.dataset.readMs = String(Math.round(performance.now() - t0));
  await drawCrowd(c, () => c.build(parts, people, people.map((p) => chartX(p.id)), crowdFull.checked));
  crowd = c;
  if (selected[0]) c.mark(indexOf.get(selected[0]));
  return c;
}

// Builds (or rebuilds) the crowd and draws it; the time until the GPU has
// drawn the first frame is waited for with a fence, not a read-back, so
// that the page stays responsive.
async function drawCrowd(c, build) {
  crowdRoot.dataset.ready = '';
  say(`crowd: placing ${people.length} individuals`);
  await new Promise((r) => requestAnimationFrame(r));
  const t1 = performance.now();
  build();
  crowdRoot.dataset.buildMs = String(Math.round(performance.now() - t1));
  c.render();
  const gl = c.renderer.getContext();
  const fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
  gl.flush();
  while (gl.getSyncParameter(fence, gl.SYNC_STATUS) !== gl.SIGNALED) {
    await new Promise((r) => setTimeout(r, 20));
  }
  gl.deleteSync(fence);
  const t2 = performance.now();
  crowdRoot.dataset.instances = String(c.count);
  crowdRoot.dataset.meshes = String(c.meshes.length);
  crowdRoot.dataset.vertices = String(c.vertices);
  crowdRoot.dataset.drawMs = String(Math.round(t2 - t1));
  crowdRoot.dataset.ready = 'true';
  const detail = `${c.coarse ? 'coarse meshes of ' : ''}${c.vertices.toLocaleString('en')} vertices each`;
  crowdNote.textContent = `${c.count.toLocaleString('en')} individuals in ${c.meshes.length} instanced meshes, ` +
    `${detail}. Drag to turn, right-drag to move, wheel to zoom, click one to see it.`;
  say(`crowd of ${c.count} drawn in ${Math.round(t2 - t1)} ms`);
}

function showCrowd(on) {
  crowdRoot.hidden = !on;
  if (!on) return;
  if (crowd) { crowd.render(); return; }
  if (!crowdLoading) {
    crowdLoading = loadCrowd().catch((e) => {
      crowdLoading = null;
      crowdRoot.dataset.error = e.message;
      crowdNote.textContent = `crowd: ${e.message}`;
      say(`crowd: ${e.message}`);
    });
  }
}

if (data.crowd) {
  document.getElementById('crowd-label').hidden = false;
  crowdToggle.addEventListener('change', () => showCrowd(crowdToggle.checked));
  crowdFull.addEventListener('change', () => {
    if (!crowd) return;
    drawCrowd(crowd, () => crowd.build(crowd.parts, crowd.people, crowd.xs, crowdFull.checked))
      .catch((e) => { crowdNote.textContent = `crowd: ${e.message}`; });
  });
}

svg.addEventListener('click', (e) => {
  const g = e.target.closest('g.person');
  if (g) pick(g.dataset.id);
});
window.addEventListener('resize', () => {
  views.forEach((v) => v.model && v.render());
  if (crowd && !crowdRoot.hidden) crowd.render();
});

// ------------------------------------------------------------ lazy labels
// A crowd's chart comes without names and numbers (thousands of SVG texts
// are slow to lay out): label the people near the visible part instead.
if (data.lazyLabels) {
  const chartBox = document.getElementById('chart');
  const spots = people.map((p) => {
    const g = symbols.get(p.id);
    const m = /translate\(([-\d.]+),([-\d.]+)\)/.exec(g.getAttribute('transform'));
    return { g, x: Number(m[1]), y: Number(m[2]), p, done: false };
  });
  const text = (cls, y, body) => {
    const t = document.createElementNS('http://www.w3.org/2000/svg', 'text');
    t.setAttribute('class', cls);
    t.setAttribute('y', y);
    t.textContent = body;
    return t;
  };
  let queued = false;
  const label = () => {
    queued = false;
    const margin = 200;
    const x0 = chartBox.scrollLeft - margin;
    const x1 = chartBox.scrollLeft + chartBox.clientWidth + margin;
    const y0 = chartBox.scrollTop - margin;
    const y1 = chartBox.scrollTop + chartBox.clientHeight + margin;
    for (const s of spots) {
      if (s.done || s.x < x0 || s.x > x1 || s.y < y0 || s.y > y1) continue;
      s.g.append(text('name', '30', s.p.id), text('number', '42', s.p.number));
      s.done = true;
    }
  };
  // Open on the founders: the top row's middle.
  const top = spots.filter((s) => s.p.generation === 0);
  if (top.length) {
    const mid = top.reduce((a, s) => a + s.x, 0) / top.length;
    chartBox.scrollLeft = Math.max(0, mid - chartBox.clientWidth / 2);
  }
  chartBox.addEventListener('scroll', () => {
    if (!queued) { queued = true; requestAnimationFrame(label); }
  });
  label();
}
// Test hooks; `crowd` only for packs.
window.kindredViewer = { pick, applyTrait, data };
if (data.crowd) {
  const person = (id) => {
    const i = indexOf.get(id);
    if (i === undefined) throw new Error(`no individual ${id}`);
    return i;
  };
  window.kindredViewer.crowd = {
    get instances() { return crowd ? crowd.count : null; },
    get view() { return crowd; },
    // The weights given to setMorphAt, read back from the instanced mesh.
    weights: (id) => crowd.weightsOf(person(id)),
    // The node's weights as the pack has them (dense).
    nodeWeights: async (id) => {
      const p = people[person(id)];
      const part = await loadPart(p, firstWith.get(p.mesh), data.fileMeshes);
      const n = part.nodes[part.nodeOf.get(id)];
      const w = new Array(part.targetCount).fill(0);
      n.targets.forEach((t, a) => { w[t] = n.weights[a]; });
      return w;
    },
    // Positions of all primitives in one array: evaluated on the CPU
    // (the individual view's mesh) and as the crowd's shader reads them.
    evaluated: async (id) => {
      const p = people[person(id)];
      const part = await loadPart(p, firstWith.get(p.mesh), data.fileMeshes);
      return individualPositions(individual(part, part.nodeOf.get(id)));
    },
    emulated: (id) => crowd.emulate(person(id)),
    // The crowd's picture of `id` against CPU-evaluated meshes of `ids`.
    check: async (id, ids) => {
      const objects = [];
      for (const other of ids) {
        const p = people[person(other)];
        const part = await loadPart(p, firstWith.get(p.mesh), data.fileMeshes);
        objects.push(individual(part, part.nodeOf.get(other)));
      }
      return crowd.check(person(id), objects);
    },
    // Builds the crowd again with another vertex budget (coarse meshes
    // when the crowd has more vertices).
    rebuild: (budget) => drawCrowd(crowd, () => crowd.build(crowd.parts, crowd.people, crowd.xs, false, budget)),
    get coarse() { return crowd ? crowd.coarse : null; },
    // One frame of the crowd drawn and waited for: milliseconds.
    frame: () => {
      const t = performance.now();
      crowd.render();
      crowd.renderer.getContext().readPixels(0, 0, 1, 1, 0x1908, 0x1401, new Uint8Array(4));
      return performance.now() - t;
    },
    // Client coordinates of `id`'s instance's chest on the crowd canvas.
    screen: (id) => crowd.screenOf(person(id)),
  };
}

// The test build's entry (test.js) reaches the views through these; the
// production bundle (entry main.js) exports nothing.
export { viewA, viewB };

function individualPositions(group) {
  const out = [];
  group.traverse((o) => {
    if (!o.isMesh) return;
    for (const x of o.geometry.attributes.position.array) out.push(x);
  });
  return out;
}

document.body.dataset.ready = 'true';
say(`${people.length} individuals; click one to see it`);
// A crowd of more than this many is drawn only when asked (every part is
// read into the page: 10,000 people are a 87 MB part).
const CROWD_AUTO = 20000;
if (data.crowd && people.length > CROWD_AUTO) {
  crowdToggle.checked = false;
  say(`${people.length} individuals; click one to see it, or tick "crowd" to read every part`);
}
if (data.crowd && crowdToggle.checked) showCrowd(true);
