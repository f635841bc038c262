// Where a person's GLB bytes come from. Over http(s) the page fetches the
// GLB named by the person's "mesh" (only when clicked). From file://,
// browsers refuse fetch, so `kindred view --file-meshes` writes one script
// per GLB (viewer/meshes/INDEX.js calling kindredMesh(INDEX, base64)).
// A crowd pack (one GLB, one node per individual with morph weights) would
// be one more source here: load the pack once, pick the person's node.

const pending = new Map();

window.kindredMesh = (index, b64) => {
  const done = pending.get(index);
  if (!done) return;
  pending.delete(index);
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  done.resolve(bytes.buffer);
};

export function meshBytes(person, index, fileMeshes) {
  if (!person.mesh) {
    return Promise.reject(new Error(
      `${person.id} has no mesh: the lineage's [output] express left this person out`));
  }
  if (location.protocol !== 'file:') {
    return fetch(person.mesh).then((r) => {
      if (!r.ok) throw new Error(`${person.mesh}: HTTP ${r.status}`);
      return r.arrayBuffer();
    });
  }
  if (!fileMeshes) {
    return Promise.reject(new Error(
      'browsers do not let a file:// page read GLBs: open it with `kindred view OUT --serve`, ' +
      'or write it with `kindred view OUT --file-meshes`'));
  }
  return new Promise((resolve, reject) => {
    pending.set(index, { resolve, reject });
    const s = document.createElement('script');
    s.src = `viewer/meshes/${index}.js`;
    s.onload = () => s.remove();
    s.onerror = () => {
      pending.delete(index);
      s.remove();
      reject(new Error(`cannot load viewer/meshes/${index}.js`));
    };
    document.head.append(s);
  });
}

let zones = null;
// The shape genes' zones ({gene: [[vertex, weight], ...]}), loaded once.
export function loadZones() {
  if (zones) return zones;
  zones = new Promise((resolve) => {
    if (window.kindredZones) return resolve(window.kindredZones);
    const s = document.createElement('script');
    s.src = 'viewer/zones.js';
    s.onload = () => resolve(window.kindredZones || {});
    s.onerror = () => resolve({});
    document.head.append(s);
  });
  return zones;
}
