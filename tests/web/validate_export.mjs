// Checks an export against the specifications, with the validators of their owners where they
// exist:
//  - every .glb with the Khronos glTF validator (npm gltf-validator): 0 errors, 0 warnings, and
//    no information message but the validator saying it cannot check EXT_mesh_gpu_instancing and
//    so sees that extension's accessors as unused; the extension is then checked here against
//    its specification (attribute types, equal counts, no buffer-view target, unit rotations);
//  - a tileset.json against the rules of the 3D Tiles 1.1 JSON schemas for what we emit (no
//    3D Tiles validator is published on npm): asset.version, geometricError, bounding volumes,
//    transforms, refine, content URIs that exist and are glTF, children; and two rules of the
//    specification's text: a child's geometric error is not above its parent's, and a tile's
//    bounding volume encloses its children's (spatial coherence).
//
//   node validate_export.mjs --tileset DIR | --glb FILE...
//
// Prints one JSON summary; exits 1 with each problem on stderr when anything fails.
import fs from 'node:fs';
import path from 'node:path';
import validator from 'gltf-validator';

const problems = [];
const fail = (where, what) => problems.push(`${where}: ${what}`);
const kInstancing = 'EXT_mesh_gpu_instancing';

function glbChunks(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (view.getUint32(0, true) !== 0x46546c67) return null;
  const jsonLength = view.getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength)));
  const binAt = 20 + jsonLength;
  const bin = binAt + 8 <= bytes.length ? bytes.subarray(binAt + 8, binAt + 8 + view.getUint32(binAt, true)) : null;
  return { json, bin };
}

// EXT_mesh_gpu_instancing's rules (its README, "Extending Nodes").
function checkInstancing(file, gltf, bin, instancingAccessors) {
  (gltf.nodes || []).forEach((node, n) => {
    const ext = node.extensions && node.extensions[kInstancing];
    if (!ext) return;
    if (node.mesh === undefined) fail(file, `node ${n} is instanced without a mesh`);
    const want = { TRANSLATION: 'VEC3', ROTATION: 'VEC4', SCALE: 'VEC3' };
    let count = null;
    for (const [name, index] of Object.entries(ext.attributes || {})) {
      const a = gltf.accessors[index];
      instancingAccessors.add(index);
      if (!a || a.type !== want[name] || a.componentType !== 5126) { fail(file, `node ${n} ${name} is not a float ${want[name]}`); continue; }
      if (count !== null && a.count !== count) fail(file, `node ${n} ${name} has ${a.count} instances, not ${count}`);
      count = a.count;
      const bv = gltf.bufferViews[a.bufferView];
      if (bv.target !== undefined) fail(file, `node ${n} ${name}'s buffer view has a target`);
      if (name === 'ROTATION') {
        const q = new Float32Array(bin.buffer.slice(bin.byteOffset + bv.byteOffset + (a.byteOffset || 0),
          bin.byteOffset + bv.byteOffset + (a.byteOffset || 0) + a.count * 16));
        for (let i = 0; i < a.count; i++) {
          const len = Math.hypot(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
          if (Math.abs(len - 1) > 5e-4) { fail(file, `node ${n} rotation ${i} has length ${len}`); break; }
        }
      }
    }
    if (count === null) fail(file, `node ${n} has no instance attributes`);
  });
  const used = gltf.extensionsUsed || [];
  if (instancingAccessors.size && !used.includes(kInstancing)) fail(file, `${kInstancing} is not in extensionsUsed`);
}

async function checkGlb(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, { maxIssues: 0 });
  const chunks = glbChunks(bytes);
  if (!chunks) { fail(file, 'not a binary glTF'); return null; }
  const instancingAccessors = new Set();
  checkInstancing(file, chunks.json, chunks.bin, instancingAccessors);
  for (const m of report.issues.messages) {
    const expected = (m.code === 'UNSUPPORTED_EXTENSION' && m.message.includes(kInstancing)) ||
      (m.code === 'UNUSED_OBJECT' && instancingAccessors.has(Number((/^\/accessors\/(\d+)$/.exec(m.pointer) || [])[1])));
    if (m.severity <= 1 || !expected) fail(file, `validator ${['error', 'warning', 'info', 'hint'][m.severity]} ${m.code} at ${m.pointer}: ${m.message}`);
  }
  return { errors: report.issues.numErrors, warnings: report.issues.numWarnings, json: chunks.json };
}

// 4x4 column-major helpers for the spatial-coherence rule.
const mul = (a, b) => { const r = new Array(16).fill(0); for (let c = 0; c < 4; c++) for (let rr = 0; rr < 4; rr++) for (let k = 0; k < 4; k++) r[c * 4 + rr] += a[k * 4 + rr] * b[c * 4 + k]; return r; };
const apply = (m, p) => [0, 1, 2].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
const boxCorners = (b) => { const out = []; for (let i = 0; i < 8; i++) out.push([0, 1, 2].map((r) => b[r] + (i & 1 ? 1 : -1) * b[3 + r] + (i & 2 ? 1 : -1) * b[6 + r] + (i & 4 ? 1 : -1) * b[9 + r])); return out; };
// Whether world point p is inside box b (given in the frame `m` takes to world), to `slack` metres.
function inside(b, m, p, slack) {
  // The box's axes in world space: columns of m applied to the half axes.
  const c = apply(m, b.slice(0, 3));
  const d = p.map((v, i) => v - c[i]);
  for (let a = 0; a < 3; a++) {
    const axis = [0, 1, 2].map((r) => m[r] * b[3 + 3 * a] + m[4 + r] * b[4 + 3 * a] + m[8 + r] * b[5 + 3 * a]);
    const len2 = axis.reduce((s, v) => s + v * v, 0);
    const t = d.reduce((s, v, i) => s + v * axis[i], 0) / len2;
    if (Math.abs(t) > 1 + slack / Math.sqrt(len2)) return false;
  }
  return true;
}

const isNumbers = (a, n) => Array.isArray(a) && a.length === n && a.every((v) => typeof v === 'number' && Number.isFinite(v));

function checkTileset(dir, summary) {
  const file = path.join(dir, 'tileset.json');
  const ts = JSON.parse(fs.readFileSync(file, 'utf8'));
  if (!ts.asset || ts.asset.version !== '1.1') fail(file, 'asset.version is not "1.1"');
  if (typeof ts.geometricError !== 'number' || ts.geometricError < 0) fail(file, 'no geometricError >= 0');
  if (!ts.root) { fail(file, 'no root'); return []; }
  if (!['ADD', 'REPLACE'].includes(ts.root.refine)) fail(file, 'the root has no refine ADD or REPLACE');
  const uris = [];
  const walk = (tile, where, parentWorld, parent) => {
    if (typeof tile.geometricError !== 'number' || tile.geometricError < 0) fail(where, 'no geometricError >= 0');
    if (parent && tile.geometricError > parent.geometricError) fail(where, `geometricError ${tile.geometricError} above its parent's ${parent.geometricError}`);
    if (tile.refine !== undefined && !['ADD', 'REPLACE'].includes(tile.refine)) fail(where, `refine ${tile.refine}`);
    if (tile.transform !== undefined && !isNumbers(tile.transform, 16)) fail(where, 'transform is not 16 numbers');
    const world = mul(parentWorld, tile.transform || identity);
    const bv = tile.boundingVolume || {};
    const kinds = ['box', 'region', 'sphere'].filter((k) => bv[k] !== undefined);
    if (kinds.length !== 1) fail(where, 'boundingVolume is not one of box, region, sphere');
    if (bv.box !== undefined && !isNumbers(bv.box, 12)) fail(where, 'box is not 12 numbers');
    if (parent && bv.box && parent.boundingVolume.box) {
      const outside = boxCorners(bv.box).map((p) => apply(world, p)).filter((p) => !inside(parent.boundingVolume.box, parentWorld, p, 1e-3));
      if (outside.length) fail(where, `${outside.length} corners of its box are outside its parent's`);
    }
    if (tile.content) {
      if (typeof tile.content.uri !== 'string') fail(where, 'content has no uri');
      else if (!fs.existsSync(path.join(dir, tile.content.uri))) fail(where, `content ${tile.content.uri} does not exist`);
      else uris.push(path.join(dir, tile.content.uri));
    }
    summary.tiles++;
    const level = where.split('/').length - 1;
    summary.levels = Math.max(summary.levels, level + 1);
    if (tile.children !== undefined) {
      if (!Array.isArray(tile.children) || !tile.children.length) fail(where, 'children is not a non-empty array');
      else tile.children.forEach((c, i) => walk(c, `${where}/${i}`, world, { ...tile, boundingVolume: bv }));
    }
  };
  walk(ts.root, 'root', identity, null);
  return uris;
}

const summary = { tiles: 0, levels: 0, glb_files: 0, validator_errors: 0, validator_warnings: 0 };
const tilesetAt = process.argv.indexOf('--tileset');
let files = [];
if (tilesetAt > 0) files = checkTileset(process.argv[tilesetAt + 1], summary);
const glbAt = process.argv.indexOf('--glb');
if (glbAt > 0) files.push(...process.argv.slice(glbAt + 1));
summary.node_names = {};
for (const f of files) {
  const r = await checkGlb(f);
  if (!r) continue;
  summary.glb_files++;
  summary.validator_errors += r.errors;
  summary.validator_warnings += r.warnings;
  if (glbAt > 0) summary.node_names[path.basename(f)] = (r.json.nodes || []).map((n) => n.name);
}
if (!files.length) fail('validate_export', 'nothing to check');
console.log(JSON.stringify(summary, null, 1));
for (const p of problems.slice(0, 20)) console.error(`validate_export: ${p}`);
if (problems.length > 20) console.error(`validate_export: ... ${problems.length - 20} more`);
process.exit(problems.length ? 1 : 0);
