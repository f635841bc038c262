// A 10,000-individual crowd pack in the viewer: scripts/make_lineage.py's
// 10,000-person lineage run with --pack (one 87 MB part), its page served
// by `kindred view --serve`. Times (printed): the page ready, the part
// read, the crowd built, its first frame drawn, a second frame. In
// software WebGL (SwiftShader) on 2 cores a frame takes seconds. A closer
// view for the docs: docs/viewer-crowd-10000.png, with KINDRED_SCREENSHOTS=1.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { rmSync } from 'node:fs';
import { benchLineage, canvasStats, kindred, launch, scratch, screenshotPath, serve } from './helpers.mjs';

const N = 10000;
let browser;
let out;
let dir;

before(async () => {
  const toml = benchLineage(N);
  dir = scratch('crowd-n10000');
  out = path.join(dir, 'out');
  kindred('run', toml, '--pack', '--quiet', '--out', out);
  browser = await launch();
});

after(async () => {
  if (browser) await browser.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

test(`a ${N}-individual pack opens as a crowd`, async () => {
  const server = await serve(out);
  try {
    const page = await browser.newPage({ viewport: { width: 1500, height: 900 } });
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    const t0 = Date.now();
    await page.goto(server.url, { waitUntil: 'load' });
    await page.waitForFunction(() => document.body.dataset.ready === 'true');
    const ready = Date.now() - t0;
    await page.waitForFunction(() => {
      const c = document.getElementById('crowd');
      return c.dataset.ready === 'true' || c.dataset.error;
    }, null, { timeout: 900000, polling: 500 });
    const drawn = Date.now() - t0;
    const d = await page.$eval('#crowd', (el) => ({ ...el.dataset }));
    assert.equal(d.error, undefined, d.error);
    const frame = await page.evaluate(() => window.kindredViewer.crowd.frame());
    console.log(`# ${N} individuals: page ready in ${ready} ms; crowd drawn ${drawn} ms after navigation ` +
      `(part read ${d.readMs} ms, built ${d.buildMs} ms, first frame ${d.drawMs} ms including the build); ` +
      `next frame ${Math.round(frame)} ms; ${d.meshes} instanced meshes of ${d.vertices} vertices a person`);
    assert.equal(Number(d.instances), N);
    const s = await canvasStats(page, '#crowd canvas');
    assert.ok(s.painted > s.total * 0.1, `the crowd is drawn: ${s.painted}/${s.total}`);
    // An instance clicked: that individual alone, from the part already read.
    const glbs = [];
    page.on('request', (q) => { if (q.url().endsWith('.glb')) glbs.push(q.url()); });
    const id = await page.evaluate(() => window.kindredViewer.data.people.at(-1).id);
    const at = await page.evaluate((who) => window.kindredViewer.crowd.screen(who), id);
    await page.mouse.click(at.x, at.y);
    await page.waitForFunction(() => document.getElementById('view-a').dataset.loaded, null, { timeout: 120000 });
    const shown = await page.$eval('#view-a', (el) => el.dataset.loaded);
    assert.equal(shown, id, 'the clicked instance is shown');
    const v = await canvasStats(page, '#view-a canvas');
    assert.ok(v.painted > v.total * 0.05, `${shown} is drawn`);
    assert.deepEqual(glbs, [], 'the part is not read again');
    // Closer: the front rows.
    await page.evaluate(() => {
      // The front row stands at z = 0, rows 0.75 heights apart.
      const c = window.kindredViewer.crowd.view;
      const h = c.size.y;
      c.camera.position.set(0, h * 1.2, h * 4);
      c.controls.target.set(0, 0, -h * 3);
      c.controls.update();
    });
    await page.evaluate(() => window.kindredViewer.crowd.frame());
    await page.locator('#crowd canvas').screenshot({ path: screenshotPath('viewer-crowd-10000.png') });
    assert.deepEqual(errors, []);
    await page.close();
  } finally {
    server.stop();
  }
});
