// Where a person's GLB bytes come from. Over http(s) the page fetches the
// GLB named by the person's "mesh" (only when clicked). From file://,
// browsers refuse fetch, so `kindred view --file-meshes` writes one script
// per GLB (viewer/meshes/INDEX.js calling kindredMesh(INDEX, base64)).
// A crowd pack's part (one GLB for up to 50,000 people) is read once
// (loadPart) and shared by everyone in it; its wrapper script is named by
// the first person whose mesh it is.
import { readPart } from './pack.js';

const pending = new Map();

window.kindredMesh = (index, b64) => {
  const waiting = pending.get(index);
  if (!waiting) return;
  pending.delete(index);
  let bytes;
  if (Uint8Array.fromBase64) bytes = Uint8Array.fromBase64(b64);
  else {
    const bin = atob(b64);
    bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  }
  for (const w of waiting) w.resolve(bytes.buffer);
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
    if (pending.has(index)) {
      pending.get(index).push({ resolve, reject });
      return;
    }
    pending.set(index, [{ resolve, reject }]);
    const s = document.createElement('script');
    s.src = `viewer/meshes/${index}.js`;
    s.onload = () => s.remove();
    s.onerror = () => {
      const waiting = pending.get(index) || [];
      pending.delete(index);
      s.remove();
      for (const w of waiting) w.reject(new Error(`cannot load viewer/meshes/${index}.js`));
    };
    document.head.append(s);
  });
}

const parts = new Map();
// A pack part, read (pack.js readPart) once per path. `index`: the first
// person whose mesh the part is (its wrapper's name).
export function loadPart(person, index, fileMeshes) {
  if (!parts.has(person.mesh)) {
    const part = meshBytes(person, index, fileMeshes).then(readPart);
    part.catch(() => parts.delete(person.mesh));
    parts.set(person.mesh, part);
  }
  return parts.get(person.mesh);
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
