#!/usr/bin/env node
// Loads a kindred crowd pack with three.js's GLTFLoader (in Node, no browser) and compares
// every individual's morphed vertices (Mesh.getVertexPosition applies the node's morph
// influences, as three.js's renderer does) with the same individual's own GLB.
//
//   node tests/validator/three_pack.mjs PACK.glb INDIVIDUALS_DIR
//
// Prints one JSON line: {"nodes": N, "targets": T, "worst": max deviation / bounding-box diagonal}.
// Exit code 0, or 2 on a load error. Installed by scripts/setup.sh (npm ci in tests/validator).
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { Vector3 } from 'three';

const [pack, individuals] = process.argv.slice(2);
if (!pack || !individuals) {
  process.stderr.write('usage: node tests/validator/three_pack.mjs PACK.glb INDIVIDUALS_DIR\n');
  process.exit(2);
}

function load(file) {
  const buf = readFileSync(file);
  const ab = buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.byteLength);
  return new Promise((resolve, reject) => new GLTFLoader().parse(ab, '', resolve, reject));
}

// The primitives of a node, in file order (a multi-primitive glTF mesh is a Group).
function meshes(node) {
  return node.isMesh ? [node] : node.children.filter((c) => c.isMesh);
}

function positions(node, morphed) {
  const out = [];
  const v = new Vector3();
  for (const m of meshes(node)) {
    const count = m.geometry.attributes.position.count;
    for (let i = 0; i < count; i++) {
      if (morphed) m.getVertexPosition(i, v);
      else v.fromBufferAttribute(m.geometry.attributes.position, i);
      out.push(v.x, v.y, v.z);
    }
  }
  return out;
}

try {
  const gltf = await load(pack);
  let worst = 0;
  let targets = 0;
  for (const node of gltf.scene.children) {
    const first = meshes(node)[0];
    targets = Object.keys(first.morphTargetDictionary || {}).length;
    const got = positions(node, true);
    const own = await load(path.join(individuals, `${node.name}.glb`));
    const want = positions(own.scene.children[0], false);
    if (got.length !== want.length) throw new Error(`${node.name}: ${got.length / 3} vertices, its GLB has ${want.length / 3}`);
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < want.length; i++) {
      lo[i % 3] = Math.min(lo[i % 3], want[i]);
      hi[i % 3] = Math.max(hi[i % 3], want[i]);
    }
    const diagonal = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    for (let i = 0; i < want.length; i += 3) {
      const d = Math.hypot(got[i] - want[i], got[i + 1] - want[i + 1], got[i + 2] - want[i + 2]);
      worst = Math.max(worst, d / diagonal);
    }
  }
  process.stdout.write(JSON.stringify({ nodes: gltf.scene.children.length, targets, worst }) + '\n');
} catch (e) {
  process.stderr.write(`three.js could not load ${pack}: ${e}\n`);
  process.exit(2);
}
