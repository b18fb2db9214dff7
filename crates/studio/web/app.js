// NeuForm Studio's page. The document being edited is {edits, swaps}: the
// `[[edit]]` entries of an edit file (parts named by where they come from,
// `{shape, part}`) and the part swaps of a mix, sent as a composition
// `{recipient, edit, swap}` (a mix recipe's entries). Every change pushes the document on the undo
// stack and asks the server for a mesh: a coarse preview while a gizmo is
// dragged, the refined mesh when it is released. Requests share one
// channel, so the server drops a stale one when a newer one arrives; the
// page also ignores any answer older than the mesh on screen.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { TransformControls } from 'three/addons/controls/TransformControls.js';

const PALETTE = [[78, 121, 167], [242, 142, 43], [225, 87, 89], [118, 183, 178], [89, 161, 79], [237, 201, 72],
  [176, 122, 161], [255, 157, 167], [156, 117, 95], [186, 176, 172], [31, 119, 180], [148, 103, 189]];
const $ = (id) => document.getElementById(id);

const S = {
  config: null,
  shape: null, // the recipient's folder
  info: null, // its ShapeInfo
  doc: { edits: [], swaps: [] },
  undo: [], redo: [],
  parts: [], // the composed parts (from the last mesh, or the shape's)
  selected: null,
  variant: 'neuform', shown: null, colour: 'parts',
  donor: null, donorPart: null,
  seq: 0, appliedSeq: 0,
  previewBusy: false, previewQueued: false,
  lastMesh: null,
  timings: [], // {kind, resolution, ms} from request to mesh on screen
  jobs: {},
};
window.studio = S; // for the end-to-end test and the curious

// ---------- scene ----------
const canvas = $('view');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f4f2);
const camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);
camera.position.set(2.3, 1.5, 3.4); // the normalised cube, from the front left
scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(2, 3, 2.5);
scene.add(sun);
const orbit = new OrbitControls(camera, canvas);
const meshMaterial = new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.75, metalness: 0.0, side: THREE.DoubleSide });
let meshObject = null;
const cuboidGroup = new THREE.Group();
scene.add(cuboidGroup);
const proxy = new THREE.Object3D(); // what the gizmo moves: the selected cuboid's frame
scene.add(proxy);
const gizmo = new TransformControls(camera, canvas);
gizmo.setSize(0.8);
scene.add(gizmo.getHelper());
let dragBase = null;
S.three = { camera, gizmo, proxy, renderer };

function resize() {
  const r = canvas.parentElement.getBoundingClientRect();
  renderer.setSize(r.width, r.height, false);
  camera.aspect = r.width / Math.max(r.height, 1);
  camera.updateProjectionMatrix();
}

// Frames are drawn on demand, not in a loop: an idle page then leaves the
// cores to the server (a page redrawing 60 times a second in software
// rendering slowed extraction beside it many times over).
let frameWanted = false;
function requestRender() {
  if (frameWanted) return;
  frameWanted = true;
  requestAnimationFrame(() => { frameWanted = false; renderer.render(scene, camera); });
}
orbit.addEventListener('change', requestRender);
gizmo.addEventListener('change', requestRender);
window.addEventListener('resize', () => { resize(); requestRender(); });
resize();

// ---------- helpers ----------
function banner(text, error = false) {
  const b = $('banner');
  b.hidden = !text;
  b.textContent = text || '';
  b.className = error ? 'error' : '';
}
function status(text) { $('status').textContent = text; }

async function api(path, body) {
  const init = body === undefined ? {} : { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(body) };
  return checked(await fetch(path, init));
}
// The API's errors (`{"error", "code"}`) as thrown Errors.
async function checked(r) {
  if (!r.ok) {
    let e = { error: `${r.status} ${r.statusText}`, code: 'http' };
    try { e = await r.json(); } catch (_) { /* not JSON */ }
    const err = new Error(e.error);
    err.code = e.code; err.status = r.status;
    throw err;
  }
  return r;
}

function heat(v) {
  v = Math.min(Math.max(v, 0), 1);
  const [a, b, t] = v < 0.5 ? [[59, 76, 192], [221, 221, 221], v * 2] : [[221, 221, 221], [180, 4, 38], v * 2 - 1];
  return a.map((x, i) => (x + (b[i] - x) * t) / 255);
}

function partColour(i) { return PALETTE[i % PALETTE.length].map((x) => x / 255); }

function matrixOf(part) {
  const r = part.rotation; // column-major local axes
  const m = new THREE.Matrix4().set(r[0], r[3], r[6], 0, r[1], r[4], r[7], 0, r[2], r[5], r[8], 0, 0, 0, 0, 1);
  return m;
}

// ---------- mesh ----------
function decode(buffer) {
  const magic = new TextDecoder().decode(new Uint8Array(buffer, 0, 4));
  if (magic !== 'NFM1') throw new Error('not a mesh from this server');
  const hlen = new DataView(buffer).getUint32(4, true);
  const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 8, hlen)));
  let o = 8 + hlen;
  const nv = header.vertices, nf = header.faces;
  const positions = new Float32Array(buffer, o, nv * 3); o += nv * 12;
  const lambda = new Float32Array(buffer, o, nv); o += nv * 4;
  const parts = new Uint32Array(buffer, o, nv); o += nv * 4;
  const faces = new Uint32Array(buffer, o, nf * 3);
  return { header, positions, lambda, parts, faces };
}

function colourMesh() {
  if (!meshObject) return;
  const m = S.lastMesh;
  const colours = new Float32Array(m.lambda.length * 3);
  for (let i = 0; i < m.lambda.length; i++) {
    let c;
    if (S.colour === 'lambda') c = heat(m.lambda[i]);
    else if (S.colour === 'joints') c = m.lambda[i] >= 0.5 ? [0.93, 0.55, 0.15] : [0.72, 0.72, 0.72];
    else c = partColour(m.parts[i]);
    colours.set(c, i * 3);
  }
  meshObject.geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
  requestRender();
}

function showMesh(m) {
  S.lastMesh = m;
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(m.positions, 3));
  g.setIndex(new THREE.BufferAttribute(m.faces, 1));
  g.computeVertexNormals();
  if (meshObject) { scene.remove(meshObject); meshObject.geometry.dispose(); }
  meshObject = new THREE.Mesh(g, meshMaterial);
  scene.add(meshObject);
  colourMesh();
}

// ---------- cuboids ----------
function drawCuboids(parts) {
  for (const c of [...cuboidGroup.children]) { cuboidGroup.remove(c); c.geometry.dispose(); }
  const box = new THREE.BoxGeometry(1, 1, 1);
  parts.forEach((p, i) => {
    const selected = S.selected !== null && (i === S.selected || (pairOn() && i === S.parts[S.selected]?.partner));
    const lines = new THREE.LineSegments(new THREE.EdgesGeometry(box), new THREE.LineBasicMaterial({ color: new THREE.Color(...partColour(i)).multiplyScalar(selected ? 1 : 0.6), transparent: true, opacity: selected ? 1 : 0.55 }));
    const pick = new THREE.Mesh(box.clone(), new THREE.MeshBasicMaterial({ color: 0x2a6fdb, transparent: true, opacity: selected ? 0.12 : 0, depthWrite: false }));
    for (const o of [lines, pick]) {
      o.matrixAutoUpdate = false;
      o.matrix.copy(new THREE.Matrix4().makeTranslation(...p.center).multiply(matrixOf(p)).multiply(new THREE.Matrix4().makeScale(...p.size)));
      o.userData.part = i;
      cuboidGroup.add(o);
    }
  });
  requestRender();
}

function pairOn() { return $('pair').checked; }

function select(i) {
  S.selected = i;
  if (i === null) { gizmo.detach(); } else {
    const p = S.parts[i];
    proxy.position.set(...p.center);
    proxy.quaternion.setFromRotationMatrix(matrixOf(p));
    proxy.scale.set(1, 1, 1);
    gizmo.attach(proxy);
  }
  $('apply').disabled = i === null;
  $('replace').disabled = !(i !== null && S.donorPart !== null && S.parts[i].source[0] === S.shape);
  drawCuboids(S.parts);
  listParts();
}

function listParts() {
  const el = $('parts');
  el.replaceChildren();
  S.parts.forEach((p, i) => {
    const b = document.createElement('button');
    b.dataset.part = i;
    b.className = (i === S.selected ? 'on ' : '') + (p.changed ? 'changed' : '');
    const sw = document.createElement('span');
    sw.className = 'swatch';
    sw.style.background = `rgb(${PALETTE[i % PALETTE.length].join(',')})`;
    b.append(sw, `${i} ${p.name}${p.source[0] !== S.shape ? ' (donor)' : ''}`);
    b.onclick = () => select(i === S.selected ? null : i);
    el.append(b);
  });
}

const ray = new THREE.Raycaster();
let downAt = null;
canvas.addEventListener('pointerdown', (e) => { downAt = [e.clientX, e.clientY]; });
canvas.addEventListener('pointerup', (e) => {
  if (!downAt || Math.hypot(e.clientX - downAt[0], e.clientY - downAt[1]) > 4 || gizmo.dragging) return;
  const r = canvas.getBoundingClientRect();
  ray.setFromCamera(new THREE.Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1), camera);
  const picks = cuboidGroup.children.filter((o) => o.isMesh);
  const hits = ray.intersectObjects(picks, false);
  if (hits.length) select(hits[0].object.userData.part);
});

// ---------- edits from the gizmo and the panel ----------
const WORLD = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)];

/// The edit that takes the selected cuboid from `base` to where the proxy is now.
function gizmoEdit() {
  const i = S.selected;
  // Moves and rotations keep the pivot of the panel too (top: legs grow downwards).
  const e = { parts: [S.parts[i].from], pivot: $('pivot').value, symmetric: pairOn() };
  const mode = gizmo.getMode();
  if (mode === 'translate') {
    const d = proxy.position.clone().sub(dragBase.position);
    e.translate = d.toArray();
  } else if (mode === 'rotate') {
    const q = proxy.quaternion.clone().multiply(dragBase.quaternion.clone().invert());
    const angle = 2 * Math.acos(Math.min(1, Math.abs(q.w)));
    const s = Math.sqrt(Math.max(1e-12, 1 - q.w * q.w));
    const axis = new THREE.Vector3(q.x / s, q.y / s, q.z / s).multiplyScalar(Math.sign(q.w) || 1);
    if (angle < 1e-6) return null;
    e.rotate = { axis: axis.toArray(), degrees: THREE.MathUtils.radToDeg(angle) };
  } else {
    // The gizmo scales along the cuboid's own axes; the edit file scales along
    // world axes, each local axis taking the factor of the world axis nearest to it.
    const world = [1, 1, 1];
    const m = matrixOf(S.parts[i]);
    const cols = [0, 1, 2].map((k) => new THREE.Vector3().setFromMatrixColumn(m, k));
    const local = proxy.scale.toArray().map((v) => Math.max(0.05, Math.abs(v)));
    cols.forEach((c, k) => {
      const near = [0, 1, 2].reduce((a, b) => (Math.abs(c.dot(WORLD[b])) > Math.abs(c.dot(WORLD[a])) ? b : a), 0);
      world[near] = local[k];
    });
    e.scale = world;
  }
  return e;
}

gizmo.addEventListener('dragging-changed', (ev) => {
  orbit.enabled = !ev.value;
  if (ev.value) {
    dragBase = { position: proxy.position.clone(), quaternion: proxy.quaternion.clone() };
  } else if (dragBase) {
    const e = gizmoEdit();
    dragBase = null;
    S.pendingEdit = null;
    if (e) commit(e); else select(S.selected);
  }
});
gizmo.addEventListener('objectChange', () => {
  if (!dragBase) return;
  const e = gizmoEdit();
  S.pendingEdit = e;
  if (e) preview();
});

function exactEdit() {
  const n = (id) => Number($(id).value);
  const e = { parts: [S.parts[S.selected].from], pivot: $('pivot').value, symmetric: pairOn() };
  const t = ['tx', 'ty', 'tz'].map(n), s = ['sx', 'sy', 'sz'].map(n), a = ['rx', 'ry', 'rz'].map(n);
  if (t.some((v) => v !== 0)) e.translate = t;
  if (s.some((v) => v !== 1)) e.scale = s;
  if (n('rdeg') !== 0) e.rotate = { axis: a, degrees: n('rdeg') };
  return e.translate || e.scale || e.rotate ? e : null;
}
for (const el of document.querySelectorAll('#exact input, #exact select')) {
  el.addEventListener('input', () => {
    if (S.selected === null) return;
    S.pendingEdit = exactEdit();
    preview();
  });
}
$('apply').onclick = () => {
  const e = exactEdit();
  S.pendingEdit = null;
  if (e) commit(e);
  for (const [id, v] of [['tx', 0], ['ty', 0], ['tz', 0], ['sx', 1], ['sy', 1], ['sz', 1], ['rdeg', 0]]) $(id).value = v;
};

function setDoc(doc, record = true) {
  if (record) { S.undo.push(JSON.stringify(S.doc)); S.redo = []; }
  S.doc = doc;
  updateButtons();
  refine();
}
function commit(edit) {
  setDoc({ ...S.doc, edits: [...S.doc.edits, edit] });
}
function updateButtons() {
  $('undo').disabled = !S.undo.length;
  $('redo').disabled = !S.redo.length;
  $('reset').disabled = !S.doc.edits.length && !S.doc.swaps.length;
  $('save').disabled = !S.shape;
}
$('undo').onclick = () => { S.redo.push(JSON.stringify(S.doc)); S.doc = JSON.parse(S.undo.pop()); updateButtons(); refine(); };
$('redo').onclick = () => { S.undo.push(JSON.stringify(S.doc)); S.doc = JSON.parse(S.redo.pop()); updateButtons(); refine(); };
$('reset').onclick = () => setDoc({ edits: [], swaps: [] });

// ---------- requests ----------
function composition(extra) {
  return { recipient: S.shape, edit: extra ? [...S.doc.edits, extra] : S.doc.edits, swap: S.doc.swaps };
}

/// Asks for a mesh; `kind` is 'preview' or 'refined'. Answers that arrive
/// after a newer mesh is on screen are dropped.
async function requestMesh(kind, extra) {
  const seq = ++S.seq;
  const resolution = kind === 'preview' ? S.config.preview_resolution : S.config.refined_resolution;
  const variant = S.variant;
  const t0 = performance.now();
  status(`${kind} ${resolution}\u00b3 ...`);
  try {
    const r = await api('/api/extract', { composition: composition(extra), variant: S.shown === 'fallback' ? 'generalizable' : variant, resolution, preview: kind === 'preview', channel: 'view' });
    const m = decode(await r.arrayBuffer());
    if (seq < S.appliedSeq) return;
    S.appliedSeq = seq;
    showMesh(m);
    S.parts = m.header.parts;
    if (!dragBase) select(S.selected !== null && S.selected < S.parts.length ? S.selected : null);
    else drawCuboids(S.parts);
    await new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))); // on screen
    const ms = performance.now() - t0;
    S.timings.push({ kind, resolution, variant: m.header.variant, ms, server_s: m.header.seconds, faces: m.header.faces });
    status(`${m.header.variant}: ${kind} ${resolution}\u00b3, ${m.header.faces} faces, ${(ms / 1000).toFixed(2)} s (server ${m.header.seconds.toFixed(2)} s)`);
    document.body.dataset.meshSeq = seq;
    document.body.dataset.meshKind = kind;
    if (kind === 'refined') banner(S.shown === 'fallback' ? 'overfitting is not finished: showing the generalizable network until it is' : '');
    else if ($('banner').className === 'error') banner('');
  } catch (e) {
    if (e.code === 'superseded') return;
    if (e.code === 'not_ready' && S.shown !== 'fallback') {
      S.shown = 'fallback';
      banner(e.message);
      return requestMesh(kind, extra);
    }
    banner(e.message, true);
    status('');
    if (extra === undefined && kind === 'refined' && e.status === 422 && S.undo.length) {
      // A refused edit is not kept: the document goes back to the last good one.
      S.doc = JSON.parse(S.undo.pop());
      updateButtons();
    }
  }
}

async function preview() {
  if (S.previewBusy) { S.previewQueued = true; return; }
  S.previewBusy = true;
  try { await requestMesh('preview', S.pendingEdit || undefined); } finally {
    S.previewBusy = false;
    if (S.previewQueued && (dragBase || S.pendingEdit)) { S.previewQueued = false; preview(); }
    S.previewQueued = false;
  }
}
function refine() { S.previewQueued = false; return requestMesh('refined'); }

// ---------- shapes ----------
async function loadGallery(selectShape) {
  const list = await (await api('/api/shapes')).json();
  const g = $('gallery');
  g.replaceChildren();
  const donor = $('donor');
  donor.replaceChildren(new Option('donor shape...', ''));
  for (const s of list) {
    const f = document.createElement('figure');
    f.dataset.shape = s.shape;
    const img = new Image();
    img.src = `/api/thumbnail?shape=${encodeURIComponent(s.shape)}`;
    img.alt = s.shape;
    f.append(img, s.shape);
    f.onclick = () => openShape(s.shape);
    if (s.shape === S.shape) f.className = 'on';
    g.append(f);
    donor.append(new Option(s.shape, s.shape));
  }
  if (selectShape) openShape(selectShape);
}

async function openShape(shape) {
  try {
    banner(`opening ${shape} ...`);
    const info = await (await api('/api/open', { shape })).json();
    S.shape = shape; S.info = info; S.parts = info.parts;
    S.doc = { edits: [], swaps: [] }; S.undo = []; S.redo = [];
    S.shown = null; S.selected = null;
    $('title').textContent = `${info.id} (${info.category})`;
    $('title').title = `edited with the model ${info.model}`;
    // How NeuForm overfits and blends this shape (the model's method.toml, or what the command line gave), in the server's words.
    $('method').textContent = info.method_summary;
    for (const f of document.querySelectorAll('#gallery figure')) f.className = f.dataset.shape === shape ? 'on' : '';
    select(null);
    updateButtons();
    banner('');
    await refine();
  } catch (e) { banner(e.message, true); }
}

// A part-segmented mesh of one's own, uploaded, imported into the data folder and opened.
async function importFile(file) {
  const limit = S.config.import_limit_mib;
  if (file.size > limit * 1048576) {
    banner(`${file.name} is ${(file.size / 1048576).toFixed(1)} MiB: the Studio imports files up to ${limit} MiB`, true);
    return;
  }
  try {
    banner(`importing ${file.name} ...`);
    const query = `file=${encodeURIComponent(file.name)}&category=${encodeURIComponent($('category').value)}`;
    const r = await checked(await fetch(`/api/import?${query}`, { method: 'POST', headers: { 'content-type': 'application/octet-stream' }, body: file }));
    const { shape, parts } = await r.json();
    const renamed = parts.filter((p) => p.source !== p.name).length;
    status(`imported ${file.name} as ${shape}: ${parts.length} parts (${renamed} named after PartNet's)`);
    await loadGallery(shape);
  } catch (e) { banner(e.message, true); }
}
$('import-file').onchange = (ev) => {
  const f = ev.target.files[0];
  ev.target.value = '';
  if (f) importFile(f);
};
document.body.addEventListener('dragover', (ev) => { ev.preventDefault(); document.body.classList.add('dropping'); });
document.body.addEventListener('dragleave', () => document.body.classList.remove('dropping'));
document.body.addEventListener('drop', (ev) => {
  ev.preventDefault();
  document.body.classList.remove('dropping');
  const f = ev.dataTransfer.files[0];
  if (f) importFile(f);
});

$('procedural').onsubmit = async (ev) => {
  ev.preventDefault();
  try {
    banner('making the shape ...');
    const r = await (await api('/api/procedural', { category: $('category').value, seed: Number($('seed').value) })).json();
    await loadGallery(r.shape);
  } catch (e) { banner(e.message, true); }
};

// ---------- views ----------
for (const b of document.querySelectorAll('#variants button')) {
  b.onclick = () => {
    S.variant = b.dataset.variant;
    for (const o of document.querySelectorAll('#variants button')) o.classList.toggle('on', o === b);
    refine();
  };
}
$('colour').onchange = () => { S.colour = $('colour').value; colourMesh(); };
for (const b of document.querySelectorAll('#modes button')) {
  b.onclick = () => setMode(b.dataset.mode);
}
function setMode(mode) {
  gizmo.setMode(mode);
  for (const o of document.querySelectorAll('#modes button')) o.classList.toggle('on', o.dataset.mode === mode);
}
window.addEventListener('keydown', (e) => {
  if (e.target.tagName === 'INPUT') return;
  if (e.key === 'w') setMode('translate');
  if (e.key === 'e') setMode('rotate');
  if (e.key === 'r') setMode('scale');
  if ((e.ctrlKey || e.metaKey) && e.key === 'z') { e.preventDefault(); (e.shiftKey ? $('redo') : $('undo')).click(); }
});
$('pair').onchange = () => drawCuboids(S.parts);

// ---------- mixing ----------
$('donor').onchange = async () => {
  const shape = $('donor').value;
  S.donor = null; S.donorPart = null;
  $('donor-parts').replaceChildren();
  if (!shape) return;
  try {
    const info = await (await api('/api/open', { shape })).json();
    S.donor = info;
    info.parts.forEach((p, i) => {
      const b = document.createElement('button');
      b.dataset.part = i;
      b.textContent = `${i} ${p.name}`;
      b.onclick = () => {
        S.donorPart = i;
        for (const o of $('donor-parts').children) o.classList.toggle('on', o === b);
        select(S.selected);
      };
      $('donor-parts').append(b);
    });
  } catch (e) { banner(e.message, true); }
};

$('replace').onclick = () => {
  const target = S.parts[S.selected];
  const swaps = [...S.doc.swaps, { donor: S.donor.shape, parts: [S.donorPart], replace: [target.source[1]] }];
  // Edits name parts by where they come from ({shape, part}), which a swap
  // leaves as they were; only the replaced part's own edits go.
  const gone = (p) => p.shape === 0 && p.part === target.source[1];
  const edits = S.doc.edits
    .map((e) => ({ ...e, parts: e.parts.filter((p) => !gone(p)) }))
    .filter((e) => e.parts.length);
  S.selected = null;
  setDoc({ edits, swaps });
};

// ---------- save ----------
$('save').onclick = async () => {
  try {
    banner('saving (extracting the mesh at full resolution) ...');
    const r = await (await api('/api/save', { composition: composition(), variant: S.variant, name: $('save-name').value })).json();
    const el = $('saved');
    el.replaceChildren('Saved in the data folder:');
    for (const f of r.files) {
      const a = document.createElement('a');
      a.href = `/api/file?path=${encodeURIComponent(f)}`;
      a.download = f.split('/').pop();
      a.textContent = f;
      el.append(a);
    }
    banner('');
  } catch (e) { banner(e.message, true); }
};

// ---------- overfitting progress ----------
async function pollJobs() {
  try {
    const { jobs } = await (await api('/api/jobs')).json();
    S.jobs = jobs;
    // The shapes the view needs (the recipient, its donors, a donor being picked).
    const needed = S.shape ? [S.shape, ...S.doc.swaps.map((w) => w.donor), ...(S.donor ? [S.donor.shape] : [])] : [];
    const pending = needed.find((n) => jobs[n] && jobs[n].state !== 'done');
    const j = pending && jobs[pending];
    const bar = $('progress');
    if (j) {
      bar.hidden = false;
      const frac = j.state === 'running' ? j.step / j.steps : 0;
      $('progress-bar').style.width = `${(frac * 100).toFixed(1)}%`;
      $('progress-text').textContent = j.state === 'failed' ? `${pending}: overfitting failed: ${j.error}` : j.state === 'queued' ? `${pending}: overfitting queued` : `${pending}: overfitting ${j.step}/${j.steps}`;
    } else {
      bar.hidden = true;
    }
    const inView = [S.shape, ...S.doc.swaps.map((w) => w.donor)];
    if (S.shape && S.shown === 'fallback' && inView.every((n) => jobs[n]?.state === 'done')) {
      S.shown = null;
      refine();
    }
  } catch (_) { /* the server is away; try again */ }
  setTimeout(pollJobs, 1000);
}

// ---------- start ----------
(async () => {
  S.config = await (await api('/api/config')).json();
  for (const c of S.config.categories) $('category').append(new Option(c, c));
  await loadGallery();
  pollJobs();
  document.body.dataset.ready = '1';
})();
