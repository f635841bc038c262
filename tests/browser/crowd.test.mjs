// The crowd view of a pack in a real browser (Debian chromium, headless):
// case1 written with `kindred run --pack`, its page from file:// (with
// --file-meshes) and from `kindred view --serve`. Everyone is an instance
// of the part's mesh with the node's morph weights; the evaluated morphs
// are checked against the GLBs of a `format = "glb"` run of the same
// lineage; so are those of the same pack cut into parts of at most 4
// (`--part-size 4`: 5 parts, each with targets of its own). KINDRED_SCREENSHOTS=1 writes the screenshot for the docs
// (docs/viewer-crowd.png).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { readFileSync, rmSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { canvasStats, difference, kindred, launch, openPage, scratch, screenshotPath, serve } from './helpers.mjs';

let browser;
let dir;
let pack;
let glbs;
let manifest;
let parts;

before(async () => {
  dir = scratch('crowd');
  pack = path.join(dir, 'pack');
  glbs = path.join(dir, 'glb');
  kindred('run', 'examples/case1.toml', '--pack', '--quiet', '--out', pack);
  kindred('view', pack, '--file-meshes');
  kindred('run', 'examples/case1.toml', '--quiet', '--out', glbs);
  parts = path.join(dir, 'parts');
  kindred('run', 'examples/case1.toml', '--part-size', '4', '--quiet', '--out', parts);
  kindred('view', parts, '--file-meshes');
  manifest = JSON.parse(readFileSync(path.join(pack, 'manifest.json'), 'utf8'));
  browser = await launch();
});

after(async () => {
  if (browser) await browser.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

// A GLB's JSON and binary chunks.
function glb(file) {
  const b = readFileSync(file);
  const jsonLength = b.readUInt32LE(12);
  const json = JSON.parse(b.subarray(20, 20 + jsonLength).toString('utf8'));
  const bin = b.subarray(20 + jsonLength + 8);
  return { json, bin };
}

// Every primitive's positions, in order, from an individual's GLB (dense
// accessors, as kindred writes them).
function glbPositions(file) {
  const { json, bin } = glb(file);
  const out = [];
  for (const m of json.meshes) {
    for (const p of m.primitives) {
      const a = json.accessors[p.attributes.POSITION];
      const v = json.bufferViews[a.bufferView];
      const at = (v.byteOffset || 0) + (a.byteOffset || 0);
      for (let i = 0; i < a.count * 3; i++) out.push(bin.readFloatLE(at + 4 * i));
    }
  }
  return out;
}

function diagonal(p) {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i++) {
    lo[i % 3] = Math.min(lo[i % 3], p[i]);
    hi[i % 3] = Math.max(hi[i % 3], p[i]);
  }
  return Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

function maxError(a, b) {
  assert.equal(a.length, b.length, 'same number of vertices');
  let worst = 0;
  for (let i = 0; i < a.length; i += 3) {
    worst = Math.max(worst, Math.hypot(a[i] - b[i], a[i + 1] - b[i + 1], a[i + 2] - b[i + 2]));
  }
  return worst;
}

async function crowdReady(page) {
  await page.waitForFunction(() => {
    const c = document.getElementById('crowd');
    return c.dataset.ready === 'true' || c.dataset.error;
  }, null, { timeout: 120000 });
  const err = await page.$eval('#crowd', (el) => el.dataset.error || '');
  assert.equal(err, '', `crowd: ${err}`);
}

async function shown(page, id) {
  await page.waitForFunction((who) => {
    const el = document.getElementById('view-a');
    return el.dataset.loaded === who || el.dataset.error;
  }, id, { timeout: 30000 });
  const err = await page.$eval('#view-a', (el) => el.dataset.error || '');
  assert.equal(err, '', `${id}: ${err}`);
}

test('file:// pack page: the whole crowd as instances, every instance with its node\'s weights', async () => {
  const { page, errors } = await openPage(browser, pathToFileURL(path.join(pack, 'index.html')).href);
  await crowdReady(page);
  const n = manifest.individuals.length;
  assert.equal(await page.evaluate(() => window.kindredViewer.crowd.instances), n);
  assert.equal(await page.$eval('#crowd', (el) => Number(el.dataset.instances)), n);
  const stats = await canvasStats(page, '#crowd canvas');
  assert.ok(stats.painted > stats.total * 0.1, `the crowd is drawn: ${stats.painted}/${stats.total} pixels`);
  await page.click('#chart g.person[data-id="nia"]');
  await shown(page, 'nia');
  await page.screenshot({ path: screenshotPath('viewer-crowd.png') });

  // setMorphAt's weights (read back from the instanced meshes) are the
  // nodes' weights, as the part's JSON has them.
  const { json } = glb(path.join(pack, 'pack/part-00000.glb'));
  const nodes = new Map(json.nodes.map((node) => [node.name, node.weights]));
  for (const e of manifest.individuals) {
    const got = await page.evaluate((id) => window.kindredViewer.crowd.weights(id), e.id);
    const want = nodes.get(e.id).map(Math.fround);
    assert.deepEqual(got, want, `${e.id}'s instance weights`);
  }
  assert.deepEqual(errors, []);
  await page.close();
});

test('every individual\'s morph, evaluated in the page, is its GLB of a glb run (within 1e-5 of the diagonal)', async () => {
  const { page, errors } = await openPage(browser, pathToFileURL(path.join(pack, 'index.html')).href);
  await crowdReady(page);
  let worstCpu = 0;
  let worstShader = 0;
  for (const e of manifest.individuals) {
    const want = glbPositions(path.join(glbs, 'individuals', `${e.id}.glb`));
    const d = diagonal(want);
    // base + sum of weight x target, on the CPU (the individual view) and
    // as the crowd's vertex shader reads its textures.
    const cpu = await page.evaluate((id) => window.kindredViewer.crowd.evaluated(id), e.id);
    const shader = await page.evaluate((id) => window.kindredViewer.crowd.emulated(id), e.id);
    assert.equal(shader.ids.length * 3, want.length, 'the crowd draws every vertex');
    worstCpu = Math.max(worstCpu, maxError(cpu, want) / d);
    worstShader = Math.max(worstShader, maxError(shader.positions, shader.ids.flatMap((v) => want.slice(3 * v, 3 * v + 3))) / d);
  }
  console.log(`# worst vertex error / bbox diagonal over ${manifest.individuals.length} individuals: ` +
    `evaluated ${worstCpu.toExponential(2)}, crowd shader's texture reads ${worstShader.toExponential(2)}`);
  assert.ok(worstCpu <= 1e-5, `evaluated: ${worstCpu}`);
  assert.ok(worstShader <= 1e-5, `shader's reads: ${worstShader}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the crowd\'s shader draws each instance as its evaluated mesh', async () => {
  const { page, errors } = await openPage(browser, pathToFileURL(path.join(pack, 'index.html')).href);
  await crowdReady(page);
  // An instance alone, framed on its head, against the CPU-evaluated mesh
  // of the same individual and of another one, drawn with the same camera.
  for (const [id, other] of [['leo', 'mia'], ['kwame', 'haruto'], ['nia', 'sora']]) {
    const r = await page.evaluate(([a, b]) => window.kindredViewer.crowd.check(a, [a, b]), [id, other]);
    const [same, different] = r.differences;
    console.log(`# ${id}: crowd vs evaluated ${same.toFixed(3)}, vs ${other} ${different.toFixed(3)} (mean |RGB| difference), ${r.painted}/${r.total} painted`);
    assert.ok(r.painted > r.total * 0.05, `${id}'s head is drawn`);
    assert.ok(same < 0.5, `${id}: crowd and evaluated mesh differ by ${same}`);
    assert.ok(different > 4 * same + 0.5, `${id} and ${other} differ: ${different} vs ${same}`);
  }
  assert.deepEqual(errors, []);
  await page.close();
});

test('a crowd over the vertex budget is drawn with coarse meshes whose vertices keep their exact morphs', async () => {
  const { page, errors } = await openPage(browser, pathToFileURL(path.join(pack, 'index.html')).href);
  await crowdReady(page);
  assert.equal(await page.evaluate(() => window.kindredViewer.crowd.coarse), false, 'case1 is drawn in full');
  // A budget of 1,000 vertices for the 19: coarse meshes.
  await page.evaluate(() => window.kindredViewer.crowd.rebuild(1000));
  await crowdReady(page);
  assert.equal(await page.evaluate(() => window.kindredViewer.crowd.coarse), true);
  assert.equal(await page.evaluate(() => window.kindredViewer.crowd.instances), manifest.individuals.length);
  const vertices = await page.$eval('#crowd', (el) => Number(el.dataset.vertices));
  assert.ok(vertices > 200 && vertices < 1000, `coarse: ${vertices} vertices a person`);
  const stats = await canvasStats(page, '#crowd canvas');
  assert.ok(stats.painted > stats.total * 0.05, `the coarse crowd is drawn: ${stats.painted}/${stats.total}`);
  let worst = 0;
  for (const e of manifest.individuals) {
    const want = glbPositions(path.join(glbs, 'individuals', `${e.id}.glb`));
    const shader = await page.evaluate((id) => window.kindredViewer.crowd.emulated(id), e.id);
    assert.equal(shader.ids.length, vertices);
    worst = Math.max(worst, maxError(shader.positions, shader.ids.flatMap((v) => want.slice(3 * v, 3 * v + 3))) / diagonal(want));
  }
  assert.ok(worst <= 1e-5, `coarse vertices: ${worst}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('served pack page: clicking on the chart or on an instance shows that individual alone', async () => {
  const server = await serve(pack);
  try {
    const { page, errors } = await openPage(browser, server.url);
    await crowdReady(page);
    assert.equal(await page.evaluate(() => window.kindredViewer.crowd.instances), manifest.individuals.length);
    await page.click('#chart g.person[data-id="leo"]');
    await shown(page, 'leo');
    const leo = await canvasStats(page, '#view-a canvas');
    assert.ok(leo.painted > leo.total * 0.05, `leo drawn: ${leo.painted}/${leo.total}`);
    const info = await page.$eval('#view-a .info', (el) => el.textContent);
    assert.match(info, /leo/);
    assert.match(info, /chin_width/);
    // The picked gene's zone is tinted on the evaluated mesh too.
    const gene = await page.evaluate(() => window.kindredViewer.data.traits[window.kindredViewer.data.initial].gene);
    await page.waitForFunction((g) => document.getElementById('view-a').dataset.zone === g, gene);
    await page.click('#chart g.person[data-id="mia"]');
    await shown(page, 'mia');
    const mia = await canvasStats(page, '#view-a canvas');
    assert.ok(mia.painted > mia.total * 0.05, 'mia drawn');
    assert.ok(difference(leo, mia) > 1, `leo and mia look different: ${difference(leo, mia)}`);
    // Side by side: a second individual of the pack in the second view.
    await page.check('#compare');
    await page.click('#chart g.person[data-id="leo"]');
    await page.waitForFunction(() => document.getElementById('view-b').dataset.loaded === 'leo', null, { timeout: 30000 });
    const b = await canvasStats(page, '#view-b canvas');
    assert.ok(difference(b, mia) > 1, 'leo beside mia');
    await page.uncheck('#compare');
    // An instance clicked in the crowd.
    for (const id of ['kwame', 'zara']) {
      const at = await page.evaluate((who) => window.kindredViewer.crowd.screen(who), id);
      await page.mouse.click(at.x, at.y);
      await shown(page, id);
    }
    // One read of the part for everyone.
    assert.deepEqual(errors, []);
    await page.close();
  } finally {
    server.stop();
  }
});

test('a pack of several parts: every instance has its own part\'s weights and evaluates to its GLB', async () => {
  const cut = JSON.parse(readFileSync(path.join(parts, 'manifest.json'), 'utf8'));
  const meshes = [...new Set(cut.individuals.map((e) => e.mesh))];
  assert.ok(meshes.length >= 5, `${meshes.length} parts`);
  const nodes = new Map();
  const targets = new Set();
  for (const mesh of meshes) {
    const { json } = glb(path.join(parts, mesh));
    targets.add(json.meshes[0].extras.targetNames.length);
    for (const node of json.nodes) nodes.set(node.name, node.weights);
  }
  assert.ok(targets.size > 1, `parts hold targets of their own: ${[...targets]}`);
  const { page, errors } = await openPage(browser, pathToFileURL(path.join(parts, 'index.html')).href);
  await crowdReady(page);
  assert.equal(await page.evaluate(() => window.kindredViewer.crowd.instances), cut.individuals.length);
  let worst = 0;
  for (const e of cut.individuals) {
    const got = await page.evaluate((id) => window.kindredViewer.crowd.weights(id), e.id);
    assert.deepEqual(got, nodes.get(e.id).map(Math.fround), `${e.id}'s instance weights`);
    const want = glbPositions(path.join(glbs, 'individuals', `${e.id}.glb`));
    const shader = await page.evaluate((id) => window.kindredViewer.crowd.emulated(id), e.id);
    const cpu = await page.evaluate((id) => window.kindredViewer.crowd.evaluated(id), e.id);
    const d = diagonal(want);
    worst = Math.max(worst, maxError(cpu, want) / d,
      maxError(shader.positions, shader.ids.flatMap((v) => want.slice(3 * v, 3 * v + 3))) / d);
  }
  console.log(`# ${meshes.length} parts: worst vertex error / bbox diagonal ${worst.toExponential(2)}`);
  assert.ok(worst <= 1e-5, `worst: ${worst}`);
  const stats = await canvasStats(page, '#crowd canvas');
  assert.ok(stats.painted > stats.total * 0.1, `the crowd is drawn: ${stats.painted}/${stats.total} pixels`);
  await page.click('#chart g.person[data-id="nia"]');
  await shown(page, 'nia');
  assert.deepEqual(errors, []);
  await page.close();
});
