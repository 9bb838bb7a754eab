// Checks GLB files with real clients: the Khronos glTF validator (0 errors, 0 warnings) and three.js's
// GLTFLoader in node (counts of bones, morph targets and animations, clip durations, a texture, and bone world
// positions sampled at given times against the values our own code computed).
//
//   node tests/clients/check.mjs FILE.glb EXPECTED.json [FILE.glb EXPECTED.json ...]
//   node tests/clients/check.mjs --validate FILE.gltf [...]     (validator only; .bin/.png read beside it)
//
// EXPECTED.json: {"bones": n, "morph_targets": [names], "animations": [{"name", "duration"}],
//                 "texture": [w, h] | null, "samples": [{"animation", "time", "bone", "world_position": [x,y,z]}],
//                 "lowest_points": [{"animation" | null (rest), "time", "y"}],
//                 "ground": true when the file must stand on y = 0 (a character asset)}
import fs from 'node:fs';
import path from 'node:path';
import * as THREE from 'three';
import { fail, loadGltf, validate } from './common.mjs';

async function check(file, expectedFile) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const expected = JSON.parse(fs.readFileSync(expectedFile, 'utf8'));
  await validate(file, bytes);

  const gltf = await loadGltf(bytes);
  const bones = [];
  let skinned = null;
  gltf.scene.traverse((o) => {
    if (o.isBone) bones.push(o);
    if (o.isSkinnedMesh || (o.isMesh && !skinned)) skinned = o;
  });
  const morphs = skinned && skinned.morphTargetDictionary ? Object.keys(skinned.morphTargetDictionary) : [];
  const clips = gltf.animations.map((a) => ({ name: a.name, duration: a.duration, tracks: a.tracks.length }));
  const map = skinned && skinned.material && skinned.material.map;
  const texture = map && map.image ? [map.image.width, map.image.height] : null;
  console.log(`  three.js: ${bones.length} bones, morph targets [${morphs.join(', ')}], animations ${JSON.stringify(clips)}, texture ${JSON.stringify(texture)}`);

  if (bones.length !== expected.bones) fail(`${file}: ${bones.length} bones, expected ${expected.bones}`);
  if (JSON.stringify(morphs) !== JSON.stringify(expected.morph_targets)) fail(`${file}: morph targets ${morphs}, expected ${expected.morph_targets}`);
  if (clips.length !== expected.animations.length) fail(`${file}: ${clips.length} animations, expected ${expected.animations.length}`);
  for (const e of expected.animations) {
    const c = clips.find((c) => c.name === e.name);
    if (!c) fail(`${file}: no animation ${e.name}`);
    else if (Math.abs(c.duration - e.duration) > 1e-4) fail(`${file}: ${e.name} lasts ${c.duration}, expected ${e.duration}`);
  }
  if (JSON.stringify(texture) !== JSON.stringify(expected.texture ?? null)) fail(`${file}: texture ${texture}, expected ${expected.texture}`);

  let worst = 0;
  for (const s of expected.samples ?? []) {
    const mixer = new THREE.AnimationMixer(gltf.scene);
    const clip = gltf.animations.find((a) => a.name === s.animation);
    mixer.clipAction(clip).play();
    mixer.setTime(s.time);
    gltf.scene.updateMatrixWorld(true);
    const bone = bones.find((b) => b.name === s.bone);
    if (!bone) { fail(`${file}: no bone ${s.bone}`); continue; }
    const p = bone.getWorldPosition(new THREE.Vector3());
    const d = Math.hypot(p.x - s.world_position[0], p.y - s.world_position[1], p.z - s.world_position[2]);
    worst = Math.max(worst, d);
    if (d > 1e-4) fail(`${file}: ${s.bone} at t=${s.time} is at (${p.x}, ${p.y}, ${p.z}), expected ${s.world_position} (off by ${d})`);
    mixer.stopAllAction();
  }
  if ((expected.samples ?? []).length) console.log(`  bone positions: ${expected.samples.length} samples, largest difference ${worst.toExponential(2)} m`);

  // Where the character stands: the lowest point of the skinned mesh as three.js draws it.
  let worstLow = 0;
  const lows = [];
  for (const e of expected.lowest_points ?? []) {
    if (!skinned || !skinned.isSkinnedMesh) break;
    const mixer = new THREE.AnimationMixer(gltf.scene);
    if (e.animation !== null) {
      mixer.clipAction(gltf.animations.find((a) => a.name === e.animation)).play();
      mixer.setTime(e.time);
    }
    gltf.scene.updateMatrixWorld(true);
    skinned.skeleton.update();
    const v = new THREE.Vector3();
    let low = Infinity;
    for (let i = 0; i < skinned.geometry.attributes.position.count; i++) {
      skinned.getVertexPosition(i, v);
      v.applyMatrix4(skinned.matrixWorld);
      low = Math.min(low, v.y);
    }
    mixer.stopAllAction();
    lows.push(low);
    worstLow = Math.max(worstLow, Math.abs(low - e.y));
    if (Math.abs(low - e.y) > 1e-4) fail(`${file}: lowest point at t=${e.time} (${e.animation}) is y=${low}, expected ${e.y}`);
  }
  // A character asset stands on y = 0: at rest exactly, and never below it while animated.
  if (expected.ground && lows.length) {
    if (Math.abs(lows[0]) > 1e-3) fail(`${file}: at rest the lowest point is y=${lows[0]}, not on the ground`);
    if (lows.some((y) => y < -1e-3)) fail(`${file}: the mesh goes below the ground: ${lows}`);
  }
  if (lows.length) console.log(`  lowest point: ${lows.map((y) => y.toFixed(4)).join(', ')} m (rest, then the sample times), largest difference ${worstLow.toExponential(2)} m`);
}

async function validateOnly(file) {
  const dir = path.dirname(file);
  await validate(file, new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file),
    externalResourceFunction: async (uri) => new Uint8Array(fs.readFileSync(path.join(dir, decodeURIComponent(uri)))),
  });
}

let args = process.argv.slice(2);
if (args[0] === '--validate') {
  for (const f of args.slice(1)) await validateOnly(f);
  if (process.exitCode) console.error('client checks FAILED');
  else console.log(`validator passed for ${args.length - 1} file(s)`);
  process.exit();
}
if (args.length === 0 || args.length % 2) {
  console.error('usage: node check.mjs FILE.glb EXPECTED.json [...]');
  process.exit(2);
}
for (let i = 0; i < args.length; i += 2) await check(args[i], args[i + 1]);
if (process.exitCode) console.error('client checks FAILED');
else console.log(`client checks passed for ${args.length / 2} file(s)`);
