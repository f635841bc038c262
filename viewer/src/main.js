// kindred's web viewer: the pedigree chart (inline SVG written by kindred),
// a gene picker that recolours it, and one or two three.js views of the
// individuals clicked, with their genotype, origins and hidden alleles.
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { meshBytes, loadZones } from './meshes.js';

const data = JSON.parse(document.getElementById('kindred-data').textContent);
const people = data.people;
const indexOf = new Map(people.map((p, i) => [p.id, i]));
const svg = document.querySelector('#chart svg');
const symbols = new Map();
for (const g of svg.querySelectorAll('g.person')) symbols.set(g.dataset.id, g);
const statusLine = document.getElementById('status');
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
    this.renderer = new THREE.WebGLRenderer({
      canvas: this.canvas, antialias: true, preserveDrawingBuffer: true,
    });
    this.renderer.setPixelRatio(1);
    this.renderer.setClearColor(0xeeeeea, 1);
    this.scene = new THREE.Scene();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x555560, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 2.0);
    sun.position.set(1, 2, 3);
    this.scene.add(sun);
    this.camera = new THREE.PerspectiveCamera(30, 1, 0.01, 1000);
    this.model = null;
    this.person = null;
    this.angle = 0;
    this.token = 0;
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
    const w = this.canvas.clientWidth || 400;
    const h = this.canvas.clientHeight || 400;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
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
    const bytes = await meshBytes(person, index, data.fileMeshes);
    const gltf = await loader.parseAsync(bytes, '');
    if (token !== this.token) return;
    if (this.model) {
      this.scene.remove(this.model);
      this.model.traverse((o) => { if (o.geometry) o.geometry.dispose(); });
    }
    this.model = gltf.scene;
    this.model.rotation.y = this.angle;
    this.scene.add(this.model);
    this.person = person;
    this.frame();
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
  view.show(index).catch((e) => {
    say(`${id}: ${e.message}`);
    view.root.dataset.error = e.message;
  });
}

svg.addEventListener('click', (e) => {
  const g = e.target.closest('g.person');
  if (g) pick(g.dataset.id);
});
window.addEventListener('resize', () => views.forEach((v) => v.model && v.render()));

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
window.kindredViewer = { pick, applyTrait, data };
document.body.dataset.ready = 'true';
say(`${people.length} individuals; click one to see it`);
