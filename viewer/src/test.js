// The test build's entry (`npm run build:test`): the page (main.js) plus
// window.kindredTest, hooks into its views' three.js objects for
// tests/browser/rig.test.mjs. The test builds it into a scratch folder and
// serves it in place of viewer/viewer.js; it is never in viewer/dist, so
// the production bundle (entry main.js) has none of these.
import * as THREE from 'three';
import { viewA, viewB } from './main.js';

function view(v = 'a') {
  const found = { a: viewA, b: viewB }[v];
  if (!found || !found.model) throw new Error(`view ${v} shows no individual`);
  return found;
}

function meshesOf(model) {
  const out = [];
  model.traverse((o) => { if (o.isMesh) out.push(o); });
  return out;
}

function names(mesh) {
  const out = [];
  for (const [name, k] of Object.entries(mesh.morphTargetDictionary || {})) out[k] = name;
  return out;
}

// The first skinned mesh with morph targets (the body: "skin" material).
function body(v) {
  const m = meshesOf(view(v).model).find((o) => o.isSkinnedMesh && o.morphTargetInfluences);
  if (!m) throw new Error('no skinned mesh with morph targets');
  return m;
}

// The vertices `target` moves (by more than `min`), largest move first.
function moved(mesh, target, min) {
  const k = mesh.morphTargetDictionary[target];
  if (k === undefined) throw new Error(`no target ${target}`);
  const delta = mesh.geometry.morphAttributes.position[k];
  const out = [];
  for (let i = 0; i < delta.count; i++) {
    const d = Math.hypot(delta.getX(i), delta.getY(i), delta.getZ(i));
    if (d > min) out.push([i, d]);
  }
  return out.sort((a, b) => b[1] - a[1]);
}

function xyz(v) {
  return [v.x, v.y, v.z];
}

window.kindredTest = {
  // What three.js made of the GLB: its meshes and the clips.
  loaded(v) {
    const { model, rig } = view(v);
    return {
      meshes: meshesOf(model).map((m) => ({
        name: m.name,
        type: m.type,
        skinned: m.isSkinnedMesh === true,
        bones: m.isSkinnedMesh ? m.skeleton.bones.map((b) => b.name) : [],
        boneType: m.isSkinnedMesh ? [...new Set(m.skeleton.bones.map((b) => b.type))] : [],
        targets: names(m),
        influences: m.morphTargetInfluences ? [...m.morphTargetInfluences] : [],
      })),
      clips: rig.clips.map((c) => ({ name: c.name, duration: c.duration, tracks: c.tracks.length })),
      mixer: rig.mixer !== null,
      playing: rig.playing,
      time: rig.action && rig.action.isScheduled() ? rig.action.time : null,
    };
  },
  // Every bone's world position.
  bones(v) {
    const mesh = body(v);
    view(v).scene.updateMatrixWorld(true);
    const out = {};
    for (const b of mesh.skeleton.bones) out[b.name] = xyz(b.getWorldPosition(new THREE.Vector3()));
    return out;
  },
  // The vertex `target` moves most: its delta and where it is now (the
  // mesh's morphs and skinning as three.js computes them on the CPU,
  // getVertexPosition: morph targets then applyBoneTransform).
  vertex(v, target) {
    const mesh = body(v);
    view(v).scene.updateMatrixWorld(true);
    const [[index, length]] = moved(mesh, target, 0);
    const k = mesh.morphTargetDictionary[target];
    const delta = new THREE.Vector3().fromBufferAttribute(mesh.geometry.morphAttributes.position[k], index);
    const at = mesh.getVertexPosition(index, new THREE.Vector3());
    return { index, length, delta: xyz(delta), position: xyz(at), influence: mesh.morphTargetInfluences[k] };
  },
  // The canvas pixels (CSS pixels from its top left) around the vertices
  // `target` moves by more than 2 mm, as drawn now.
  box(v, target) {
    const { camera, canvas, scene } = view(v);
    const mesh = body(v);
    scene.updateMatrixWorld(true);
    const p = new THREE.Vector3();
    let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
    for (const [i] of moved(mesh, target, 0.002)) {
      mesh.getVertexPosition(i, p).applyMatrix4(mesh.matrixWorld).project(camera);
      const x = (p.x + 1) / 2 * canvas.clientWidth;
      const y = (1 - p.y) / 2 * canvas.clientHeight;
      x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
    }
    return { x0, y0, x1, y1 };
  },
};
