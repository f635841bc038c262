// The bundle committed in viewer/dist (embedded in the kindred binary) is
// what viewer/src builds to with the committed esbuild and three.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { readFileSync, rmSync } from 'node:fs';
import path from 'node:path';
import { ROOT, scratch } from './helpers.mjs';

test('viewer/dist/viewer.js is the build of viewer/src', () => {
  const viewer = path.join(ROOT, 'viewer');
  const dir = scratch('bundle');
  const built = path.join(dir, 'viewer.js');
  const r = spawnSync('npm', ['run', '--silent', 'build', '--', `--outfile=${built}`], {
    cwd: viewer, encoding: 'utf8',
  });
  assert.equal(r.status, 0, r.stderr);
  const committed = readFileSync(path.join(viewer, 'dist/viewer.js'));
  const same = readFileSync(built).equals(committed);
  rmSync(dir, { recursive: true, force: true });
  assert.ok(same,
    'viewer/dist/viewer.js is stale: run `npm run build` in viewer/ and commit it');
});
