// Checks a VRM 1.0 file with the clients avatar tools use: the Khronos validator (0 errors, 0 warnings) and
// @pixiv/three-vrm's loader plugin on three.js in node — every humanoid bone we wrote found (the required ones
// among them), every expression found, and each expression driving exactly its morph targets with its weights.
//
//   node tests/clients/check_vrm.mjs FILE.vrm EXPECTED.json     (EXPECTED.json: `manikin avatar --vrm --expect`)
import fs from 'node:fs';
import { VRMLoaderPlugin } from '@pixiv/three-vrm';
import { fail, failed, loadGltf, validate } from './common.mjs';

const REQUIRED = ['hips', 'spine', 'head', 'leftUpperArm', 'leftLowerArm', 'leftHand', 'rightUpperArm',
  'rightLowerArm', 'rightHand', 'leftUpperLeg', 'leftLowerLeg', 'leftFoot', 'rightUpperLeg', 'rightLowerLeg', 'rightFoot'];

const [file, expectedFile] = process.argv.slice(2);
if (!file || !expectedFile) {
  console.error('usage: node check_vrm.mjs FILE.vrm EXPECTED.json');
  process.exit(2);
}
const bytes = new Uint8Array(fs.readFileSync(file));
const expected = JSON.parse(fs.readFileSync(expectedFile, 'utf8')).vrm;
if (!expected) { console.error(`${expectedFile} has no "vrm" block`); process.exit(2); }

await validate(file, bytes);
const gltf = await loadGltf(bytes, [(parser) => new VRMLoaderPlugin(parser)]);
const vrm = gltf.userData.vrm;
if (!vrm) {
  fail(`${file}: three-vrm found no VRM`);
} else {
  console.log(`  three-vrm: VRM ${vrm.meta.metaVersion}, "${vrm.meta.name}", licence ${vrm.meta.licenseUrl}`);
  const found = expected.bones.filter((b) => vrm.humanoid.getRawBoneNode(b));
  console.log(`  humanoid: ${found.length} of ${expected.bones.length} bones found`);
  for (const b of expected.bones) if (!vrm.humanoid.getRawBoneNode(b)) fail(`${file}: bone ${b} not found`);
  for (const b of REQUIRED) if (!vrm.humanoid.getRawBoneNode(b)) fail(`${file}: required bone ${b} missing`);

  // Each expression at 1, the others at 0: the skinned mesh's influences must be its binds, nothing else.
  const mesh = [];
  vrm.scene.traverse((o) => { if (o.isMesh && o.morphTargetDictionary) mesh.push(o); });
  const m = mesh[0];
  const names = expected.expressions.map((e) => e.name);
  const em = vrm.expressionManager;
  let checked = 0;
  for (const e of expected.expressions) {
    if (!em.getExpression(e.name)) { fail(`${file}: expression ${e.name} not found`); continue; }
    for (const n of names) em.setValue(n, n === e.name ? 1 : 0);
    em.update();
    const want = new Array(m.morphTargetInfluences.length).fill(0);
    for (const [morph, w] of e.binds) want[m.morphTargetDictionary[morph]] += w;
    const off = m.morphTargetInfluences.map((v, i) => Math.abs(v - want[i])).reduce((a, b) => Math.max(a, b), 0);
    if (off > 1e-6) fail(`${file}: expression ${e.name} sets [${[...m.morphTargetInfluences]}], expected [${want}]`);
    checked += 1;
  }
  const presets = expected.expressions.filter((e) => e.preset).map((e) => e.name);
  console.log(`  expressions: ${checked} drive their morph targets (presets ${presets.join(', ')}; ${checked - presets.length} custom)`);
}
if (failed()) { console.error('VRM checks FAILED'); process.exit(1); }
console.log('VRM checks passed');
