// Shared by the browser tests: the kindred binary, temporary outputs, and
// Debian's chromium driven by playwright-core (no browser download).
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const KINDRED = process.env.KINDRED_BIN || path.join(ROOT, 'target/release/kindred');
export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

export function kindred(...args) {
  const r = spawnSync(KINDRED, args, { cwd: ROOT, encoding: 'utf8', maxBuffer: 1 << 28 });
  if (r.status !== 0) {
    throw new Error(`kindred ${args.join(' ')} exited ${r.status}:\n${r.stderr}`);
  }
  return r.stdout;
}

// Where a screenshot for the docs goes: docs/NAME when refreshing them
// (KINDRED_SCREENSHOTS=1), else a temporary file, so a test run leaves the
// committed pictures alone.
export function screenshotPath(name) {
  if (process.env.KINDRED_SCREENSHOTS === '1') return path.join(ROOT, 'docs', name);
  return path.join(mkdtempSync(path.join(tmpdir(), 'kindred-shot-')), name);
}

// The generated lineage of `n` individuals, where the Rust benches keep
// theirs (target/bench-lineages/, out of examples/); made once.
export function benchLineage(n) {
  const toml = path.join(ROOT, 'target/bench-lineages', `n${n}.toml`);
  if (!existsSync(toml)) {
    const r = spawnSync('python3', ['scripts/make_lineage.py', String(n), toml], { cwd: ROOT, encoding: 'utf8' });
    if (r.status !== 0) throw new Error(`make_lineage.py ${n} failed:\n${r.stderr}`);
  }
  return toml;
}

export function scratch(name) {
  return mkdtempSync(path.join(tmpdir(), `kindred-browser-${name}-`));
}

// Headless chromium with WebGL in software (SwiftShader): no GPU needed.
export function launch() {
  return chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: [
      '--no-sandbox',
      '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader',
      '--ignore-gpu-blocklist',
      '--allow-file-access-from-files',
    ],
  });
}

// A page that records console errors and uncaught exceptions.
export async function openPage(browser, url, viewport = { width: 1500, height: 900 }) {
  const page = await browser.newPage({ viewport });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  return { page, errors };
}

// `kindred view OUT --serve --port 0`; resolves to { url, stop }.
export function serve(out, extra = []) {
  return new Promise((resolve, reject) => {
    const child = spawn(KINDRED, ['view', out, ...extra, '--serve', '--port', '0'], { cwd: ROOT });
    let text = '';
    child.stdout.on('data', (d) => {
      text += d;
      const m = text.match(/serving (http:\/\/\S+)/);
      if (m) resolve({ url: m[1], stop: () => child.kill() });
    });
    child.on('exit', (code) => reject(new Error(`kindred view --serve exited ${code}`)));
  });
}

// Statistics of a view's WebGL canvas, read back in the page: how many
// pixels differ from the clear colour, how many are tinted red (a gene's
// zone), and a 32x32 thumbnail to compare.
export async function canvasStats(page, selector) {
  return page.evaluate((sel) => {
    const src = document.querySelector(sel);
    const c = document.createElement('canvas');
    c.width = 32; c.height = 32;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0, 32, 32);
    const small = Array.from(g.getImageData(0, 0, 32, 32).data);
    const big = document.createElement('canvas');
    big.width = src.width; big.height = src.height;
    const gb = big.getContext('2d');
    gb.drawImage(src, 0, 0);
    const d = gb.getImageData(0, 0, big.width, big.height).data;
    let painted = 0;
    let tinted = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - 0xee) + Math.abs(d[i + 1] - 0xee) + Math.abs(d[i + 2] - 0xea) > 24) painted++;
      // A gene's zone is tinted red (green and blue scaled down).
      if (d[i] - d[i + 1] > 60 && d[i] - d[i + 2] > 60) tinted++;
    }
    return { painted, tinted, total: d.length / 4, small };
  }, selector);
}

export function difference(a, b) {
  let sum = 0;
  for (let i = 0; i < a.small.length; i++) sum += Math.abs(a.small[i] - b.small[i]);
  return sum / a.small.length;
}
