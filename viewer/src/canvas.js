// What the individual views and the crowd share about their canvas: the
// renderer and camera follow the canvas's size on the page.

// Sizes `renderer` and `camera` to `canvas` (`fallback` [w, h] while the
// canvas has no layout size yet, as when hidden).
export function fitCanvas(renderer, camera, canvas, [fw, fh]) {
  const w = canvas.clientWidth || fw;
  const h = canvas.clientHeight || fh;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
