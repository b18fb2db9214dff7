// End-to-end test of NeuForm Studio in headless Chromium: starts
// `neuform studio` on a fresh data folder, makes a procedural chair in the
// page, waits for its overfitting, selects the legs, scales them with the
// gizmo, waits for the refined mesh, checks that the mesh changed, toggles
// the three views and the colourings, undoes, mixes in another chair's
// back, saves the edit file and the mesh, imports a GLB made here and edits
// it, and takes screenshots.
//
//   node studio.test.mjs            (from this folder; after `cargo build`)
//   NEUFORM_BIN=../../../target/release/neuform E2E_OUT=/tmp/shots PREVIEW=48 REFINED=128 node studio.test.mjs
//
// Prints the latencies the page measured (request to mesh on screen).

import { chromium } from 'playwright-core';
import { spawn } from 'node:child_process';
import { mkdtempSync, mkdirSync, existsSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';

const here = dirname(fileURLToPath(import.meta.url));
const bin = resolve(process.env.NEUFORM_BIN || join(here, '../../../target/debug/neuform'));
const out = process.env.E2E_OUT || mkdtempSync(join(tmpdir(), 'studio-e2e-shots-'));
mkdirSync(out, { recursive: true });
const data = mkdtempSync(join(tmpdir(), 'studio-e2e-data-'));
const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';
assert.ok(existsSync(bin), `no neuform binary at ${bin}: build it first (cargo build -p neuform-cli)`);
assert.ok(existsSync(chromiumPath), `no Chromium at ${chromiumPath}: apt-get install chromium (or set CHROMIUM)`);

const server = spawn(bin, ['studio', '--data', data, '--port', '0', '--steps', process.env.STEPS || '30', '--latent-steps', process.env.LATENT_STEPS || '20',
  '--preview-resolution', process.env.PREVIEW || '48', '--refined-resolution', process.env.REFINED || '96'],
{ stdio: ['ignore', 'pipe', 'pipe'], env: { ...process.env, OMP_NUM_THREADS: '1' } });
let log = '';
server.stderr.on('data', (d) => { log += d; });
const url = await new Promise((ok, fail) => {
  let buf = '';
  server.stdout.on('data', (d) => {
    buf += d;
    const m = buf.match(/http:\/\/[0-9.:]+\//);
    if (m) ok(m[0]);
  });
  server.on('exit', (code) => fail(new Error(`the server exited (${code}):\n${log}`)));
  setTimeout(() => fail(new Error(`the server printed no address in 60 s:\n${log}`)), 60000);
});

// A GLB of a chair as a modeller exports one: a unit cube mesh placed by
// named nodes under a parent that lifts the whole chair.
function chairGlb() {
  const corners = [];
  for (let k = 0; k < 8; k++) corners.push(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5);
  const quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
  const tris = quads.flatMap((q) => [q[0], q[1], q[2], q[0], q[2], q[3]]);
  const bin = Buffer.concat([Buffer.from(new Float32Array(corners).buffer), Buffer.from(new Uint16Array([...tris, 0, 0]).buffer)]);
  const node = (name, translation, scale) => ({ name, mesh: 0, translation, scale });
  const doc = {
    asset: { version: '2.0', generator: 'studio.test.mjs' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [
      { name: 'Chair', translation: [0, 0.1, 0], children: [1, 2, 3, 4, 5, 6] },
      node('Seat', [0, 0.425, 0], [0.5, 0.05, 0.5]),
      node('Backrest', [0, 0.7, -0.225], [0.5, 0.5, 0.05]),
      node('Leg.001', [-0.2, 0.2, 0.2], [0.06, 0.4, 0.06]),
      node('Leg.002', [0.2, 0.2, 0.2], [0.06, 0.4, 0.06]),
      node('Leg.003', [-0.2, 0.2, -0.2], [0.06, 0.4, 0.06]),
      node('Leg.004', [0.2, 0.2, -0.2], [0.06, 0.4, 0.06]),
    ],
    meshes: [{ name: 'Cube', primitives: [{ attributes: { POSITION: 0 }, indices: 1 }] }],
    accessors: [
      { bufferView: 0, componentType: 5126, count: 8, type: 'VEC3', min: [-0.5, -0.5, -0.5], max: [0.5, 0.5, 0.5] },
      { bufferView: 1, componentType: 5123, count: 36, type: 'SCALAR' },
    ],
    bufferViews: [{ buffer: 0, byteOffset: 0, byteLength: 96 }, { buffer: 0, byteOffset: 96, byteLength: 72 }],
    buffers: [{ byteLength: bin.length }],
  };
  let json = Buffer.from(JSON.stringify(doc));
  json = Buffer.concat([json, Buffer.alloc((4 - json.length % 4) % 4, 0x20)]);
  const header = Buffer.alloc(12);
  header.write('glTF', 0); header.writeUInt32LE(2, 4); header.writeUInt32LE(12 + 8 + json.length + 8 + bin.length, 8);
  const chunk = (data, type) => { const h = Buffer.alloc(8); h.writeUInt32LE(data.length, 0); h.write(type, 4, 'latin1'); return Buffer.concat([h, data]); };
  return Buffer.concat([header, chunk(json, 'JSON'), chunk(bin, 'BIN\0')]);
}

const browser = await chromium.launch({
  executablePath: chromiumPath,
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'],
});
let failed = false;
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  const shot = (name) => page.screenshot({ path: join(out, `${name}.png`) });
  const seq = () => page.evaluate(() => Number(document.body.dataset.meshSeq || 0));
  // Waits for a refined mesh newer than `after` (of `variant`, if given).
  const refined = async (after, variant) => {
    await page.waitForFunction(([a, v]) => {
      const S = window.studio, t = S.timings[S.timings.length - 1];
      return Number(document.body.dataset.meshSeq || 0) > a && document.body.dataset.meshKind === 'refined' && S.seq === S.appliedSeq && (!v || t.variant === v);
    }, [after, variant], { timeout: 240000 });
  };
  const minY = () => page.evaluate(() => { const p = window.studio.lastMesh.positions; let m = Infinity; for (let i = 1; i < p.length; i += 3) m = Math.min(m, p[i]); return m; });
  // Selects a part in the list (clicking a selected part deselects it).
  const selectPart = async (name) => {
    const b = page.locator(`#parts button:has-text("${name}")`).first();
    if (!(await b.getAttribute('class')).includes('on')) await b.click();
  };
  // Scales the selected leg and its partner along y about their tops, by exact values, and waits for the mesh.
  const stretchLegs = async (factor) => {
    await selectPart('leg');
    await page.fill('#sy', String(factor));
    await page.selectOption('#pivot', 'top');
    const before = await seq();
    await page.click('#apply');
    await refined(before, 'neuform');
  };
  const fingerprint = () => page.evaluate(() => { const m = window.studio.lastMesh; let s = 0; for (let i = 0; i < m.positions.length; i += 97) s += m.positions[i] * (i % 7 + 1); return `${m.header.faces}:${s.toFixed(5)}`; });

  await page.goto(url);
  await page.waitForSelector('body[data-ready="1"]');

  // A procedural chair, made and opened from the page.
  await page.selectOption('#category', 'chair');
  await page.fill('#seed', '3');
  let s0 = await seq();
  await page.click('#procedural button');
  await refined(s0);
  await page.waitForFunction(() => window.studio.jobs['chair-000003']?.state === 'done', null, { timeout: 240000 });
  await refined(0, 'neuform');
  await shot('1-opened');
  // The page says how the chair model overfits and blends (models/chair/method.toml).
  const method = await page.textContent('#method');
  assert.ok(method.includes('blending policy narrowed') && method.includes('points inside other parts'), method);
  const original = await fingerprint();
  const originalMinY = await minY();

  // Clicking a cuboid in the view selects its part (here the back, high above the others), and again deselects it.
  const back = await page.evaluate(() => {
    const S = window.studio, { camera, renderer } = S.three;
    const i = S.parts.findIndex((p) => p.name === 'chair_back');
    const c = S.parts[i].center, r = renderer.domElement.getBoundingClientRect();
    const p = new camera.position.constructor(c[0], c[1] + 0.25 * S.parts[i].size[1], c[2]).project(camera);
    return { i, x: r.left + (p.x + 1) / 2 * r.width, y: r.top + (1 - p.y) / 2 * r.height };
  });
  await page.mouse.click(back.x, back.y);
  assert.equal(await page.evaluate(() => window.studio.selected), back.i, 'a click on the back cuboid selects the back');
  await page.click(`#parts button[data-part="${back.i}"]`);
  assert.equal(await page.evaluate(() => window.studio.selected), null);

  // Select a leg (with its mirror partner) in the part list, and scale it with the gizmo's y handle.
  await selectPart('leg');
  await page.selectOption('#pivot', 'top');
  await page.click('#modes button[data-mode="scale"]');
  await page.waitForTimeout(300);
  const handle = await page.evaluate(() => {
    const { camera, gizmo, proxy, renderer } = window.studio.three;
    const THREEV = proxy.position.clone();
    const factor = THREEV.distanceTo(camera.position) * Math.min(1.9 * Math.tan(Math.PI * camera.fov / 360) / camera.zoom, 7);
    const local = proxy.position.clone().add(proxy.up.clone().applyQuaternion(proxy.quaternion).multiplyScalar(0.45 * factor * gizmo.size / 4));
    const r = renderer.domElement.getBoundingClientRect();
    const p = local.project(camera);
    return { x: r.left + (p.x + 1) / 2 * r.width, y: r.top + (1 - p.y) / 2 * r.height, ux: r.left + (THREEV.project(camera).x + 1) / 2 * r.width, uy: r.top + (1 - THREEV.project(camera).y) / 2 * r.height };
  });
  s0 = await seq();
  await page.mouse.move(handle.x, handle.y);
  await page.mouse.down();
  // Drag away from the centre: the leg grows. Previews arrive while dragging.
  const dx = handle.x - handle.ux, dy = handle.y - handle.uy;
  for (let k = 1; k <= 20; k++) {
    await page.mouse.move(handle.x + dx * 0.018 * k, handle.y + dy * 0.018 * k);
    await page.waitForTimeout(200);
  }
  await page.waitForFunction(() => window.studio.timings.some((t) => t.kind === 'preview'), null, { timeout: 120000 });
  await shot('2-dragging');
  await page.mouse.up();
  await refined(s0, 'neuform');
  const edits = await page.evaluate(() => window.studio.doc.edits);
  assert.equal(edits.length, 1, `the gizmo made one edit: ${JSON.stringify(edits)}`);
  assert.ok(edits[0].scale && edits[0].scale[1] > 1.1, `the legs were scaled up along y: ${JSON.stringify(edits[0])}`);
  assert.equal(edits[0].symmetric, true);
  const edited = await fingerprint();
  assert.notEqual(edited, original, 'the mesh changed');
  await shot('3-legs-scaled');
  const editedMinY = await minY();
  console.log(`legs scaled by ${edits[0].scale[1].toFixed(3)}: lowest point ${originalMinY.toFixed(3)} -> ${editedMinY.toFixed(3)}`);
  assert.ok(editedMinY < originalMinY - 0.02, 'longer legs reach lower');

  // The three views and the colourings.
  for (const v of ['generalizable', 'overfitted', 'neuform']) {
    s0 = await seq();
    await page.click(`#variants button[data-variant="${v}"]`);
    await refined(s0, v);
    await shot(`4-view-${v}`);
  }
  const views = await page.evaluate(() => window.studio.timings.filter((t) => t.kind === 'refined').slice(-3).map((t) => t.variant));
  assert.deepEqual(views, ['generalizable', 'overfitted', 'neuform']);
  await page.selectOption('#colour', 'lambda');
  await shot('5-blending-field');
  await page.selectOption('#colour', 'joints');
  await shot('6-joint-regions');
  await page.selectOption('#colour', 'parts');

  // A bad exact value: the server's message appears, nothing is kept.
  await selectPart('leg');
  await page.fill('#sy', '0');
  await page.click('#apply');
  await page.waitForFunction(() => document.getElementById('banner').className === 'error' && /greater than 0/.test(document.getElementById('banner').textContent), null, { timeout: 120000 });
  await shot('7-bad-input');
  assert.equal((await page.evaluate(() => window.studio.doc.edits)).length, 1);

  // Undo: back to the original mesh.
  s0 = await seq();
  await page.click('#undo');
  await refined(s0, 'neuform');
  assert.equal(await fingerprint(), original, 'undo restores the original mesh');
  s0 = await seq();
  await page.click('#redo');
  await refined(s0, 'neuform');
  assert.equal(await fingerprint(), edited, 'redo restores the edit');

  // Mix: another chair's back in place of this one's.
  await page.fill('#seed', '23');
  s0 = await seq();
  await page.click('#procedural button');
  await refined(s0);
  await page.waitForFunction(() => window.studio.jobs['chair-000023']?.state === 'done', null, { timeout: 240000 });
  s0 = await seq();
  await page.click('#gallery figure[data-shape="chair-000003"]');
  await refined(s0, 'neuform');
  await stretchLegs(1.3);
  await page.selectOption('#donor', 'chair-000023');
  await page.click('#donor-parts button:has-text("chair_back")');
  await selectPart('chair_back');
  s0 = await seq();
  await page.click('#replace');
  await refined(s0, 'neuform');
  const parts = await page.evaluate(() => window.studio.parts.map((p) => `${p.name}@${p.source[0]}`));
  assert.ok(parts.includes('chair_back@chair-000023') && !parts.includes('chair_back@chair-000003'), parts.join(', '));
  assert.ok((await page.evaluate(() => window.studio.doc.edits[0].parts.length)) === 1, 'the leg edit survived the swap');
  await shot('8-mixed');

  // Save, and download the edit file from the page.
  await page.fill('#save-name', 'e2e');
  await page.click('#save');
  await page.waitForSelector('#saved a', { timeout: 240000 });
  const links = await page.$$eval('#saved a', (as) => as.map((a) => a.textContent));
  assert.deepEqual(links.map((l) => l.split('/').pop()), ['edit.toml', 'mix.toml', 'neuform.glb', 'neuform.obj']);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#saved a:has-text("edit.toml")')]);
  const text = readFileSync(await download.path(), 'utf8');
  assert.match(text, /\[\[edit\]\]/);
  assert.match(text, /scale = \[/);
  assert.ok(existsSync(join(data, 'chair-000003/studio/e2e/neuform.glb')));
  await shot('9-saved');

  // Import: a file that is no mesh is refused with a message; a GLB made here
  // (one box placed by named nodes, as a modeller exports a chair) becomes a
  // new shape, opens with PartNet's part names, and is edited.
  await page.setInputFiles('#import-file', { name: 'notes.glb', mimeType: 'model/gltf-binary', buffer: Buffer.from('not a mesh') });
  await page.waitForFunction(() => document.getElementById('banner').className === 'error' && /^notes\.glb: malformed glTF/.test(document.getElementById('banner').textContent), null, { timeout: 60000 });
  s0 = await seq();
  await page.setInputFiles('#import-file', { name: 'my-chair.glb', mimeType: 'model/gltf-binary', buffer: chairGlb() });
  await page.waitForFunction(() => window.studio.shape === 'my-chair', null, { timeout: 120000 });
  const imported = await page.evaluate(() => window.studio.parts.map((p) => p.name).sort());
  assert.deepEqual(imported, ['chair_back', 'chair_seat', 'leg', 'leg', 'leg', 'leg']);
  await page.waitForFunction(() => window.studio.jobs['my-chair']?.state === 'done', null, { timeout: 240000 });
  await refined(s0, 'neuform');
  const importedMinY = await minY();
  await shot('10-imported');
  await stretchLegs(1.3);
  await shot('11-imported-legs-scaled');
  const importedEditedMinY = await minY();
  console.log(`imported chair, legs x1.3: lowest point ${importedMinY.toFixed(3)} -> ${importedEditedMinY.toFixed(3)}`);
  assert.ok(importedEditedMinY < importedMinY - 0.02, 'the imported chair\'s longer legs reach lower');
  assert.deepEqual(errors, [], 'no errors in the page');

  const timings = await page.evaluate(() => window.studio.timings);
  const stat = (kind) => {
    const ms = timings.filter((t) => t.kind === kind && t.variant === 'neuform').map((t) => t.ms);
    return ms.length ? `${kind}: ${ms.length} meshes, median ${(ms.sort((a, b) => a - b)[ms.length >> 1] / 1000).toFixed(2)} s, max ${(Math.max(...ms) / 1000).toFixed(2)} s` : `${kind}: none`;
  };
  console.log(`NeuForm latency from request to mesh on screen (preview ${process.env.PREVIEW || 48}^3, refined ${process.env.REFINED || 96}^3):\n  ${stat('preview')}\n  ${stat('refined')}`);
  for (const t of timings) console.log(`  ${t.kind.padEnd(8)} ${String(t.resolution).padStart(3)}^3 ${t.variant.padEnd(14)} ${(t.ms / 1000).toFixed(2)} s on screen, ${t.server_s.toFixed(2)} s in the server, ${t.faces} faces`);
  console.log(`screenshots in ${out}`);
  console.log('studio end-to-end test: ok');
} catch (e) {
  failed = true;
  console.error(e);
  console.error(`server log:\n${log.slice(-4000)}`);
} finally {
  await browser.close();
  server.kill('SIGINT');
}
process.exit(failed ? 1 : 0);
