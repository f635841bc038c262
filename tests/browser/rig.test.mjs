// A rigged individual in the web viewer (issue 21 §5): case3's children
// load in three.js as SkinnedMeshes with the GLB's 53 joints and its 52
// face units as morph targets; the clip selector plays a clip through a
// THREE.AnimationMixer, moved to a fixed time (the time slider: mixer.setTime)
// rather than by waiting; the jawOpen slider moves the jaw on the mesh and on
// the canvas; an unrigged output (case1) gets no rig controls.
// The deterministic checks use the test build (viewer/src/test.js,
// window.kindredTest), served in place of viewer/viewer.js; the committed
// bundle is checked through the page alone.
// With KINDRED_SCREENSHOTS=1 it writes docs/viewer-rigged.png.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { readFileSync, rmSync } from 'node:fs';
import path from 'node:path';
import { kindred, launch, openPage, ROOT, scratch, screenshotPath, serve } from './helpers.mjs';

let browser;
let dir;
let out3;
let out1;
let server3;
let testBundle;

// A GLB's JSON chunk.
function gltfJson(file) {
  const b = readFileSync(file);
  const length = b.readUInt32LE(12);
  return JSON.parse(b.subarray(20, 20 + length).toString('utf8'));
}

before(async () => {
  dir = scratch('rig');
  out3 = path.join(dir, 'case3');
  out1 = path.join(dir, 'case1');
  kindred('run', 'examples/case3.toml', '--quiet', '--out', out3);
  kindred('view', out3);
  kindred('run', 'examples/case1.toml', '--quiet', '--out', out1);
  kindred('view', out1);
  testBundle = path.join(dir, 'viewer-test.js');
  const r = spawnSync('npm', ['run', '--silent', 'build:test', '--', `--outfile=${testBundle}`], {
    cwd: path.join(ROOT, 'viewer'), encoding: 'utf8',
  });
  assert.equal(r.status, 0, r.stderr);
  server3 = await serve(out3);
  browser = await launch();
});

after(async () => {
  if (browser) await browser.close();
  if (server3) server3.stop();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

// The served case3 page; with `hooks`, the test build instead of the bundle.
async function openCase3(hooks) {
  const page = await browser.newPage({ viewport: { width: 1500, height: 900 } });
  if (hooks) {
    const body = readFileSync(testBundle);
    await page.route('**/viewer/viewer.js', (route) => route.fulfill({ body, contentType: 'text/javascript' }));
  }
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(server3.url);
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  return { page, errors };
}

async function show(page, id) {
  await page.click(`#chart g.person[data-id="${id}"]`);
  await page.waitForFunction((who) => {
    const el = document.getElementById('view-a');
    return el.dataset.loaded === who || el.dataset.error;
  }, id, { timeout: 60000 });
  const err = await page.$eval('#view-a', (el) => el.dataset.error || '');
  assert.equal(err, '', `${id}: ${err}`);
}

// Sets a range input as a user dragging it would (an input event).
async function slide(page, selector, value) {
  await page.$eval(selector, (el, v) => {
    el.value = String(v);
    el.dispatchEvent(new Event('input', { bubbles: true }));
  }, value);
}

// RGBA of the view's canvas inside `box` (CSS pixels), as drawn now.
async function pixels(page, box) {
  return page.evaluate(({ x0, y0, x1, y1 }) => {
    const src = document.querySelector('#view-a canvas');
    const c = document.createElement('canvas');
    c.width = src.width;
    c.height = src.height;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0);
    const s = src.width / src.clientWidth;
    const x = Math.max(0, Math.floor(x0 * s));
    const y = Math.max(0, Math.floor(y0 * s));
    const w = Math.min(src.width, Math.ceil(x1 * s)) - x;
    const h = Math.min(src.height, Math.ceil(y1 * s)) - y;
    return { w, h, data: Array.from(g.getImageData(x, y, w, h).data) };
  }, box);
}

function changed(a, b) {
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const d = Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) +
      Math.abs(a.data[i + 2] - b.data[i + 2]);
    if (d > 30) n++;
  }
  return n;
}

const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

test('case3 GLBs hold what the viewer is tested against', () => {
  const g = gltfJson(path.join(out3, 'individuals/tao.glb'));
  assert.equal(g.skins.length, 1);
  assert.equal(g.skins[0].joints.length, 53);
  assert.equal(g.meshes[0].extras.targetNames.length, 52);
  assert.deepEqual(g.animations.map((a) => a.name).sort(), ['smile', 'walk', 'wave']);
  const manifest = JSON.parse(readFileSync(path.join(out1, 'manifest.json'), 'utf8'));
  const one = gltfJson(path.join(out1, manifest.individuals.find((e) => !e.founder).mesh));
  assert.equal(one.skins, undefined, 'case1 is unrigged');
  assert.equal(one.animations, undefined);
  assert.ok(one.meshes.every((m) => m.primitives.every((p) => !p.targets)), 'case1 has no morph targets');
});

test('the committed bundle: a rigged child gets a clip selector, Play/Pause and a slider per blendshape', async () => {
  const g = gltfJson(path.join(out3, 'individuals/tao.glb'));
  const { page, errors } = await openCase3(false);
  await show(page, 'tao');
  const panel = await page.$eval('#view-a', (v) => ({
    rig: v.dataset.rig,
    panels: v.querySelectorAll('.rig').length,
    clips: [...v.querySelectorAll('.rig-clip option')].map((o) => o.value),
    sliders: [...v.querySelectorAll('.rig-shapes input[type=range]')].map((i) => i.dataset.target),
    groups: [...v.querySelectorAll('.rig-shapes fieldset')].map((f) => f.dataset.group),
    note: v.querySelector('.rig-note').textContent,
    play: v.querySelector('.rig-play').textContent,
  }));
  assert.equal(panel.rig, 'true');
  assert.equal(panel.panels, 1);
  assert.deepEqual(panel.clips, g.animations.map((a) => a.name));
  assert.deepEqual(panel.sliders, g.meshes[0].extras.targetNames);
  assert.deepEqual(panel.groups, ['brow', 'cheek', 'eye', 'jaw', 'mouth', 'nose', 'tongue']);
  assert.match(panel.note, /^53 bones, 3 clips, 52 blendshapes\. The crowd view stays in rest pose\.$/);
  assert.equal(panel.play, 'Play');

  // Play runs the clip on the page's own frames; Pause stops it.
  await page.selectOption('#view-a .rig-clip', 'wave');
  await page.click('#view-a .rig-play');
  assert.equal(await page.$eval('#view-a .rig-play', (b) => b.textContent), 'Pause');
  await page.waitForFunction(() => document.querySelector('#view-a .rig-time-text').textContent !== '0.00 s',
    null, { timeout: 60000 });
  await page.click('#view-a .rig-play');
  assert.equal(await page.$eval('#view-a .rig-play', (b) => b.textContent), 'Play');

  // Another individual: one panel, for them, from rest.
  await show(page, 'ines');
  const next = await page.$eval('#view-a', (v) => ({
    panels: v.querySelectorAll('.rig').length,
    time: v.querySelector('.rig-time-text').textContent,
    play: v.querySelector('.rig-play').textContent,
  }));
  assert.deepEqual(next, { panels: 1, time: '0.00 s', play: 'Play' });
  assert.deepEqual(errors, []);
  await page.close();
});

test('three.js: SkinnedMesh with 53 bones and 52 targets; wave moves the right forearm only; jawOpen moves the jaw', async () => {
  const g = gltfJson(path.join(out3, 'individuals/tao.glb'));
  const joints = g.skins[0].joints.map((j) => g.nodes[j].name);
  const targetNames = g.meshes[0].extras.targetNames;
  const { page, errors } = await openCase3(true);
  await show(page, 'tao');

  const loaded = await page.evaluate(() => window.kindredTest.loaded('a'));
  // One three.js mesh per glTF primitive (skin and eyes), all skinned.
  assert.equal(loaded.meshes.length, g.meshes[0].primitives.length);
  for (const m of loaded.meshes) {
    assert.equal(m.type, 'SkinnedMesh', m.name);
    assert.equal(m.bones.length, 53, m.name);
    assert.deepEqual(m.bones, joints, m.name);
    assert.deepEqual(m.boneType, ['Bone'], m.name);
    assert.equal(m.targets.length, 52, m.name);
    assert.deepEqual(m.targets, targetNames, m.name);
    assert.ok(m.influences.every((w) => w === 0), `${m.name} starts at rest`);
  }
  const durations = Object.fromEntries(loaded.clips.map((c) => [c.name, c.duration]));
  assert.deepEqual(Object.keys(durations).sort(), ['smile', 'walk', 'wave']);
  assert.ok(Math.abs(durations.wave - 2) < 1e-3, `wave lasts ${durations.wave} s`);
  assert.ok(Math.abs(durations.walk - 1) < 1e-3, `walk lasts ${durations.walk} s`);
  assert.ok(Math.abs(durations.smile - 1.5) < 1e-3, `smile lasts ${durations.smile} s`);
  assert.equal(loaded.mixer, true);

  // wave, played, then set to 1.0 s (mixer.setTime: no waiting for frames).
  const rest = await page.evaluate(() => window.kindredTest.bones('a'));
  await page.selectOption('#view-a .rig-clip', 'wave');
  await page.click('#view-a .rig-play');
  await slide(page, '#view-a .rig-time', 1.0);
  const state = await page.evaluate(() => window.kindredTest.loaded('a'));
  assert.equal(state.playing, false, 'the time slider pauses the clip');
  assert.ok(Math.abs(state.time - 1.0) < 1e-9, `wave at ${state.time} s`);
  const posed = await page.evaluate(() => window.kindredTest.bones('a'));
  const right = distance(rest.lowerarm_r, posed.lowerarm_r);
  const left = distance(rest.lowerarm_l, posed.lowerarm_l);
  assert.ok(right > 0.05, `the right forearm moves ${right} m`);
  assert.ok(left < 1e-6, `the left forearm stays: ${left} m`);
  assert.ok(distance(rest.hand_r, posed.hand_r) > right, 'the right hand moves further');
  for (const b of ['head', 'pelvis', 'hand_l', 'calf_l', 'calf_r']) {
    assert.ok(distance(rest[b], posed[b]) < 1e-6, `${b} stays`);
  }

  // jawOpen at 1: the jaw's vertices move by their delta (the head does not
  // move in wave), and the canvas changes around them.
  const box = await page.evaluate(() => window.kindredTest.box('a', 'jawOpen'));
  assert.ok(box.x1 - box.x0 > 5 && box.y1 - box.y0 > 5, `the jaw is on the canvas: ${JSON.stringify(box)}`);
  const canvasBox = await page.$eval('#view-a canvas', (c) => [c.clientWidth, c.clientHeight]);
  assert.ok(box.x0 >= 0 && box.y0 >= 0 && box.x1 <= canvasBox[0] && box.y1 <= canvasBox[1],
    `the jaw is inside the canvas: ${JSON.stringify(box)} in ${canvasBox}`);
  const closed = await pixels(page, box);
  const before = await page.evaluate(() => window.kindredTest.vertex('a', 'jawOpen'));
  assert.equal(before.influence, 0);
  await slide(page, '#view-a .rig-shapes input[data-target="jawOpen"]', 1);
  const after = await page.evaluate(() => window.kindredTest.vertex('a', 'jawOpen'));
  assert.equal(after.index, before.index);
  assert.equal(after.influence, 1);
  const move = distance(before.position, after.position);
  assert.ok(before.length > 0.005, `jawOpen moves vertex ${before.index} by ${before.length} m`);
  assert.ok(Math.abs(move - before.length) < 1e-4, `vertex ${before.index} moved ${move} m, its delta is ${before.length} m`);
  for (let k = 0; k < 3; k++) {
    assert.ok(Math.abs(after.position[k] - before.position[k] - before.delta[k]) < 1e-4, `axis ${k}`);
  }
  const open = await pixels(page, box);
  const n = changed(closed, open);
  assert.ok(n > 0.02 * closed.w * closed.h && n > 20,
    `the open jaw changes ${n} of ${closed.w * closed.h} pixels around it`);
  assert.equal(await page.$eval('#view-a .rig-shapes input[data-target="jawOpen"] + output', (o) => o.textContent), '1.00');
  // The picture for the docs, with the jaw's sliders in sight.
  await page.$eval('#view-a .rig-shapes', (s) => {
    s.scrollTop = s.querySelector('fieldset[data-group="jaw"]').offsetTop - s.offsetTop;
  });
  await page.screenshot({ path: screenshotPath('viewer-rigged.png') });

  // Reset: rest pose and every weight 0.
  await page.click('#view-a .rig-reset');
  const reset = await page.evaluate(() => window.kindredTest.bones('a'));
  assert.ok(distance(rest.lowerarm_r, reset.lowerarm_r) < 1e-6, 'reset puts the arm back');
  const zero = await page.evaluate(() => window.kindredTest.loaded('a'));
  assert.ok(zero.meshes.every((m) => m.influences.every((w) => w === 0)), 'reset zeroes the blendshapes');

  // smile animates the morph weights: the sliders follow it.
  await page.selectOption('#view-a .rig-clip', 'smile');
  await slide(page, '#view-a .rig-time', 0.75);
  const smile = await page.evaluate(() => window.kindredTest.loaded('a'));
  const k = targetNames.indexOf('mouthSmileLeft');
  assert.ok(smile.meshes[0].influences[k] > 0.1, `mouthSmileLeft at ${smile.meshes[0].influences[k]} mid-smile`);
  const shown = await page.$eval('#view-a .rig-shapes input[data-target="mouthSmileLeft"]', (i) => Number(i.value));
  assert.ok(Math.abs(shown - smile.meshes[0].influences[k]) <= 0.005, `its slider shows ${shown}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('an unrigged output (case1) shows no rig controls', async () => {
  const server = await serve(out1);
  try {
    const { page, errors } = await openPage(browser, server.url);
    const manifest = JSON.parse(readFileSync(path.join(out1, 'manifest.json'), 'utf8'));
    const child = manifest.individuals.find((e) => !e.founder).id;
    await page.click(`#chart g.person[data-id="${child}"]`);
    await page.waitForFunction((who) => document.getElementById('view-a').dataset.loaded === who,
      child, { timeout: 60000 });
    const rig = await page.$eval('#view-a', (v) => ({
      flag: v.dataset.rig || '',
      panels: v.querySelectorAll('.rig, .rig-clip, .rig-shapes').length,
    }));
    assert.deepEqual(rig, { flag: '', panels: 0 });
    assert.deepEqual(errors, []);
    await page.close();
  } finally {
    server.stop();
  }
});
