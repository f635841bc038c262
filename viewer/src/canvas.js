// What the individual views and the crowd share about their canvas: one
// stage (renderer, lit scene, camera), sized to the canvas on the page.

import * as THREE from 'three';

// A renderer on `canvas` (its pixels kept for screenshots), a scene lit by
// sky and sun, and a camera: the same light and background in every view.
export function stage(canvas) {
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setClearColor(0xeeeeea, 1);
  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x555560, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 2.0);
  sun.position.set(1, 2, 3);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(30, 1, 0.01, 1000);
  return { renderer, scene, camera };
}

// Sizes `renderer` and `camera` to `canvas` (`fallback` [w, h] while the
// canvas has no layout size yet, as when hidden).
export function fitCanvas(renderer, camera, canvas, [fw, fh]) {
  const w = canvas.clientWidth || fw;
  const h = canvas.clientHeight || fh;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
