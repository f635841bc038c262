// kindred's web viewer in a real browser (Debian chromium, headless):
// the case2 page from file:// and from `kindred view --serve`, its chart
// against `kindred pedigree`, the 3D views, the gene picker, side by side.
// Screenshots for the docs are written to docs/viewer-*.png with KINDRED_SCREENSHOTS=1.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { readFileSync, rmSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { canvasStats, difference, kindred, launch, openPage, scratch, screenshotPath, serve } from './helpers.mjs';

let browser;
let out;
let dir;
let manifest;
let table;

before(async () => {
  dir = scratch('case2');
  out = path.join(dir, 'case2');
  kindred('run', 'examples/case2.toml', '--quiet', '--out', out);
  kindred('view', out, '--trait', 'chin_width', '--file-meshes');
  manifest = JSON.parse(readFileSync(path.join(out, 'manifest.json'), 'utf8'));
  // `kindred pedigree`'s table: id -> status.
  table = new Map(kindred('pedigree', out, '--trait', 'chin_width')
    .trim().split('\n').slice(1).map((l) => l.trim().split(/\s+/)).map(([, id, st]) => [id, st]));
  browser = await launch();
});

after(async () => {
  if (browser) await browser.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

async function showAndWait(page, id, view = 'view-a') {
  await page.click(`#chart g.person[data-id="${id}"]`);
  await page.waitForFunction(([v, who]) => {
    const el = document.getElementById(v);
    return el.dataset.loaded === who || el.dataset.error;
  }, [view, id], { timeout: 30000 });
  const err = await page.$eval(`#${view}`, (el) => el.dataset.error || '');
  assert.equal(err, '', `${id}: ${err}`);
}

test('file:// page: one symbol per individual, filled as kindred pedigree says, meshes drawn', async () => {
  const { page, errors } = await openPage(browser, pathToFileURL(path.join(out, 'index.html')).href);
  const symbols = await page.$$eval('#chart g.person', (gs) => gs.map((g) => ({
    id: g.dataset.id,
    status: g.dataset.status,
    fill: getComputedStyle(g.querySelector('.symbol')).fill,
    dot: g.querySelector('.dot') ? getComputedStyle(g.querySelector('.dot')).display : 'none',
    shape: g.querySelector('.symbol').tagName,
  })));
  assert.equal(symbols.length, manifest.individuals.length);
  for (const s of symbols) {
    assert.equal(s.status, table.get(s.id), s.id);
    const filled = s.fill === 'rgb(17, 17, 17)';
    assert.equal(filled, s.status === 'expresses', `${s.id} fill ${s.fill}`);
    assert.equal(s.dot !== 'none', s.status === 'carrier', `${s.id} dot ${s.dot}`);
  }
  const sex = new Map(manifest.individuals.map((e) => [e.id, e.sex]));
  for (const s of symbols) assert.equal(s.shape, sex.get(s.id) === 'male' ? 'rect' : 'circle', s.id);
  await page.screenshot({ path: screenshotPath('viewer-chart.png') });

  await showAndWait(page, 'wade');
  const wade = await canvasStats(page, '#view-a canvas');
  assert.ok(wade.painted > wade.total * 0.05, `wade's mesh covers the canvas: ${wade.painted}/${wade.total}`);
  const info = await page.$eval('#view-a .info', (el) => el.textContent);
  assert.match(info, /chin_width/);
  assert.match(info, /founder/);
  await page.screenshot({ path: screenshotPath('viewer-individual.png') });

  await showAndWait(page, 'pia');
  const pia = await canvasStats(page, '#view-a canvas');
  assert.ok(pia.painted > pia.total * 0.05, 'pia drawn');
  assert.ok(difference(wade, pia) > 1, `wade and pia look different: ${difference(wade, pia)}`);
  const piaInfo = await page.$eval('#view-a .info', (el) => el.textContent);
  // Origins walked from the manifest, as kindred inspect prints them.
  assert.match(piaInfo, /wade via (tom|rosa)/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('served page: side by side, and the gene picker recolours the chart and the zone', async () => {
  const server = await serve(out, ['--trait', 'chin_width']);
  try {
    const { page, errors } = await openPage(browser, server.url);
    await showAndWait(page, 'tom');
    await page.check('#compare');
    await showAndWait(page, 'rosa', 'view-b');
    const a = await canvasStats(page, '#view-a canvas');
    const b = await canvasStats(page, '#view-b canvas');
    assert.ok(a.painted > a.total * 0.05 && b.painted > b.total * 0.05, 'both drawn');
    assert.ok(difference(a, b) > 1, 'tom and rosa differ');
    await page.screenshot({ path: screenshotPath('viewer-side-by-side.png') });

    // Another allele: every symbol follows its status string.
    const data = await page.evaluate(() => window.kindredViewer.data);
    const other = data.traits.findIndex((t) => t.gene !== 'chin_width');
    assert.ok(other >= 0, 'case2 hides alleles of several genes');
    const before = await canvasStats(page, '#view-a canvas');
    await page.selectOption('#trait', String(other));
    const classes = await page.$$eval('#chart g.person', (gs) => gs.map((g) => g.dataset.status));
    const codes = { E: 'expresses', C: 'carrier', X: 'clear', U: 'unknown' };
    assert.deepEqual(classes, [...data.traits[other].status].map((c) => codes[c]));
    const gene = data.traits[other].gene;
    await page.waitForFunction((g) => document.getElementById('view-a').dataset.zone === g, gene);
    const after = await canvasStats(page, '#view-a canvas');
    // chin_width's zone was tinted; now the other gene's is instead.
    assert.ok(before.tinted > 20, `the chin_width zone is tinted: ${before.tinted} pixels`);
    assert.notEqual(after.tinted, before.tinted, `the ${gene} zone replaces it`);
    assert.deepEqual(errors, []);
    await page.close();
  } finally {
    server.stop();
  }
});
