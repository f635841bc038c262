// A 10,000-individual output opens in the viewer: a real `kindred run` of
// scripts/make_lineage.py's 10,000-person lineage, its page served by
// `kindred view --serve`: every person on the chart, labels drawn near the
// view only and following the scroll, then one individual's mesh loaded
// and nothing else fetched. The time from navigation to the page ready and
// painted is printed (a figure for docs/performance.md, not asserted: a busy
// machine must not fail the suite).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { rmSync } from 'node:fs';
import { benchLineage, kindred, scratch, launch, serve, canvasStats } from './helpers.mjs';

const N = 10000;
let browser;
let out;
let dir;

before(async () => {
  const toml = benchLineage(N);
  dir = scratch('n10000');
  out = path.join(dir, 'out');
  kindred('run', toml, '--quiet', '--out', out);
  kindred('view', out);
  browser = await launch();
});

after(async () => {
  if (browser) await browser.close();
  // 6 GB of GLBs: do not leave them behind.
  if (dir) rmSync(dir, { recursive: true, force: true });
});

test(`a ${N}-individual output opens, labels what is in view and loads one mesh`, async () => {
  const server = await serve(out);
  try {
    const page = await browser.newPage({ viewport: { width: 1500, height: 900 } });
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    const t0 = Date.now();
    await page.goto(server.url, { waitUntil: 'load' });
    await page.waitForFunction(() => document.body.dataset.ready === 'true');
    // One frame painted after ready.
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const ms = Date.now() - t0;
    console.log(`# ${N} individuals: page ready and painted in ${ms} ms`);
    const count = await page.$$eval('#chart g.person', (gs) => gs.length);
    assert.equal(count, N);
    // Labels come for the people in view, and follow the scroll.
    const labelled = await page.$$eval('#chart text.name', (ts) => ts.length);
    assert.ok(labelled > 0 && labelled < N, `labels near the view: ${labelled}`);
    const last = await page.$eval('#chart g.person:last-child', (g) => g.dataset.id);
    await page.$eval('#chart g.person:last-child', (g) => g.scrollIntoView());
    await page.waitForFunction((who) => {
      const t = document.querySelector(`#chart g.person[data-id="${who}"] text.name`);
      return t && t.textContent === who;
    }, last);
    // Only the clicked GLB is read.
    const glbs = [];
    page.on('request', (q) => { if (q.url().endsWith('.glb')) glbs.push(q.url()); });
    const id = await page.$eval('#chart g.person:last-child', (g) => g.dataset.id);
    await page.evaluate((who) => window.kindredViewer.pick(who), id);
    await page.waitForFunction((who) => document.getElementById('view-a').dataset.loaded === who, id, { timeout: 30000 });
    const s = await canvasStats(page, '#view-a canvas');
    assert.ok(s.painted > s.total * 0.05, 'the last individual is drawn');
    assert.equal(glbs.length, 1, `GLBs fetched: ${glbs.join(', ')}`);
    assert.deepEqual(errors, []);
    await page.close();
  } finally {
    server.stop();
  }
});
