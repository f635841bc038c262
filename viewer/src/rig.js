// A rigged individual's controls in its view (main.js View): the GLB's
// clips played by a THREE.AnimationMixer (looped; Play/Pause and a time
// slider) and its morph targets (blendshapes: the 52 ARKit face units) on
// sliders driving morphTargetInfluences, grouped by their names' first word
// (brow, cheek, eye, jaw, mouth, nose, tongue). An unrigged individual (no
// skin, no clip, no morph target) gets no panel. The crowd view (crowd.js)
// stays in rest pose.
import * as THREE from 'three';

function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

// The meshes of `model` with morph targets, and the skinned ones.
function parts(model) {
  const morphed = [];
  const skinned = [];
  model.traverse((o) => {
    if (!o.isMesh) return;
    if (o.morphTargetInfluences && o.morphTargetInfluences.length) morphed.push(o);
    if (o.isSkinnedMesh) skinned.push(o);
  });
  return { morphed, skinned };
}

// The target names in index order (the GLB's mesh.extras.targetNames, which
// three.js's GLTFLoader turns into morphTargetDictionary), else "target K".
function targetNames(mesh) {
  const names = mesh.morphTargetInfluences.map((_, k) => `target ${k}`);
  for (const [name, k] of Object.entries(mesh.morphTargetDictionary || {})) names[k] = name;
  return names;
}

export function isRigged(model, clips) {
  const { morphed, skinned } = parts(model);
  return clips.length > 0 || morphed.length > 0 || skinned.length > 0;
}

export class Rig {
  // `root`: the view's element (the panel goes after its canvas);
  // `render`: draws the view once.
  constructor(root, render) {
    this.root = root;
    this.draw = render;
    this.panel = null;
    this.mixer = null;
    this.model = null;
    this.clips = [];
    this.action = null;
    this.playing = false;
    this.last = 0;
    this.frame = 0;
    this.tick = (now) => {
      this.frame = 0;
      if (!this.playing) return;
      this.mixer.update(Math.max(0, now - this.last) / 1000);
      this.last = now;
      this.sync();
      this.draw();
      this.frame = requestAnimationFrame(this.tick);
    };
  }

  // Shows the controls for `model` (a GLTF scene) and its `clips` when it is
  // rigged; true if it is.
  attach(model, clips) {
    this.detach();
    if (!isRigged(model, clips)) return false;
    const { morphed, skinned } = parts(model);
    this.model = model;
    this.clips = clips;
    this.morphed = morphed;
    this.mixer = new THREE.AnimationMixer(model);
    this.names = morphed.length ? targetNames(morphed[0]) : [];
    this.panel = this.build(skinned);
    this.root.querySelector('canvas').after(this.panel);
    this.select(clips.length ? clips[0].name : '');
    this.root.dataset.rig = 'true';
    return true;
  }

  // Stops the clip and removes the panel; frees the mixer's caches and the
  // skeletons' bone textures (the geometry is the view's to dispose).
  detach() {
    this.pause();
    if (this.mixer) {
      this.mixer.stopAllAction();
      this.mixer.uncacheRoot(this.model);
      this.model.traverse((o) => { if (o.isSkinnedMesh) o.skeleton.dispose(); });
    }
    if (this.panel) this.panel.remove();
    this.panel = null;
    this.mixer = null;
    this.model = null;
    this.action = null;
    this.clips = [];
    delete this.root.dataset.rig;
  }

  build(skinned) {
    const panel = el('div', { class: 'rig' });
    const bar = el('div', { class: 'rig-bar' });
    const clipLabel = el('label', {}, 'clip ');
    this.clipSelect = el('select', { class: 'rig-clip' });
    for (const c of this.clips) this.clipSelect.append(el('option', { value: c.name }, c.name));
    this.clipSelect.disabled = this.clips.length === 0;
    this.clipSelect.addEventListener('change', () => this.select(this.clipSelect.value));
    clipLabel.append(this.clipSelect);
    this.playButton = el('button', { type: 'button', class: 'rig-play' }, 'Play');
    this.playButton.disabled = this.clips.length === 0;
    this.playButton.addEventListener('click', () => (this.playing ? this.pause() : this.play()));
    const reset = el('button', { type: 'button', class: 'rig-reset' }, 'Reset');
    reset.addEventListener('click', () => this.reset());
    this.timeSlider = el('input', { type: 'range', class: 'rig-time', min: '0', max: '1', step: '0.01', value: '0' });
    this.timeSlider.disabled = this.clips.length === 0;
    this.timeSlider.addEventListener('input', () => this.seek(Number(this.timeSlider.value)));
    this.timeText = el('span', { class: 'rig-time-text' }, '0.00 s');
    bar.append(clipLabel, this.playButton, reset, this.timeSlider, this.timeText);
    panel.append(bar);

    const bones = skinned.length ? skinned[0].skeleton.bones.length : 0;
    panel.append(el('p', { class: 'rig-note' },
      `${bones} bones, ${this.clips.length} clips, ${this.names.length} blendshapes. ` +
      'The crowd view stays in rest pose.'));

    // One slider per target name, grouped by the name's first word.
    this.sliders = new Map();
    const shapes = el('div', { class: 'rig-shapes' });
    const groups = new Map();
    for (const name of this.names) {
      const word = (/^[a-z]+/.exec(name) || ['other'])[0];
      if (!groups.has(word)) {
        const set = el('fieldset', { 'data-group': word });
        set.append(el('legend', {}, word));
        groups.set(word, set);
        shapes.append(set);
      }
      const row = el('label', { class: 'rig-shape', title: name });
      const input = el('input', { type: 'range', min: '0', max: '1', step: '0.01', value: '0', 'data-target': name });
      const value = el('output', {}, '0.00');
      input.addEventListener('input', () => this.setWeight(name, Number(input.value)));
      row.append(el('span', {}, name), input, value);
      groups.get(word).append(row);
      this.sliders.set(name, { input, value });
    }
    if (this.names.length) panel.append(shapes);
    return panel;
  }

  // Makes `name` the clip Play plays (from its start).
  select(name) {
    const clip = this.clips.find((c) => c.name === name);
    if (this.action) this.action.stop();
    this.action = clip ? this.mixer.clipAction(clip) : null;
    if (this.action) this.action.setLoop(THREE.LoopRepeat, Infinity);
    if (this.clipSelect.value !== name && clip) this.clipSelect.value = name;
    this.timeSlider.max = String(clip ? clip.duration : 1);
    this.timeSlider.step = String(clip ? clip.duration / 200 : 0.01);
    if (this.playing && this.action) this.action.play();
    this.sync();
    this.draw();
  }

  play() {
    if (!this.action || this.playing) return;
    this.action.play();
    this.playing = true;
    this.playButton.textContent = 'Pause';
    this.last = performance.now();
    this.frame = requestAnimationFrame(this.tick);
  }

  pause() {
    this.playing = false;
    if (this.frame) cancelAnimationFrame(this.frame);
    this.frame = 0;
    if (this.playButton) this.playButton.textContent = 'Play';
  }

  // Pauses the clip at `time` seconds (the mixer set to it: the pose does
  // not depend on how fast frames come).
  seek(time) {
    if (!this.action) return;
    this.pause();
    this.action.play();
    this.mixer.setTime(time);
    this.sync();
    this.draw();
  }

  // Rest pose, every blendshape at 0.
  reset() {
    this.pause();
    this.mixer.stopAllAction();
    for (const m of this.morphed) m.morphTargetInfluences.fill(0);
    this.sync();
    this.draw();
  }

  setWeight(name, w) {
    for (const m of this.morphed) {
      const k = m.morphTargetDictionary ? m.morphTargetDictionary[name] : undefined;
      if (k !== undefined) m.morphTargetInfluences[k] = w;
    }
    const s = this.sliders.get(name);
    if (s) s.value.textContent = w.toFixed(2);
    this.draw();
  }

  // The sliders show the weights as they are (a clip such as smile drives
  // them), and the time slider the clip's time.
  sync() {
    if (!this.panel) return;
    if (this.morphed.length) {
      const m = this.morphed[0];
      this.names.forEach((name, k) => {
        const s = this.sliders.get(name);
        const w = m.morphTargetInfluences[k];
        if (Number(s.input.value) !== w) s.input.value = String(w);
        s.value.textContent = w.toFixed(2);
      });
    }
    const t = this.action && this.action.isScheduled() ? this.action.time : 0;
    this.timeSlider.value = String(t);
    this.timeText.textContent = `${t.toFixed(2)} s`;
  }
}
