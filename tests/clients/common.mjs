// What the client checks share: node stand-ins for the browser, the Khronos validator's verdict, and three.js's
// GLTFLoader on bytes in memory.
import validator from 'gltf-validator';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

// three.js decodes embedded images through createImageBitmap; node has none. The checks need only the size,
// which a PNG states in its IHDR chunk.
globalThis.self = globalThis;
globalThis.createImageBitmap = async (blob) => {
  const b = new DataView(await blob.arrayBuffer());
  return { width: b.getUint32(16), height: b.getUint32(20), close() {} };
};

let failures = 0;

/// Reports a failed check (the process then exits non-zero).
export function fail(msg) {
  console.error(`FAIL ${msg}`);
  failures += 1;
  process.exitCode = 1;
}

/// Whether any check failed so far.
export const failed = () => failures > 0;

/// Runs the Khronos validator on `bytes` (options as `validateBytes` takes them) and fails on any error or warning.
export async function validate(file, bytes, options = {}) {
  const report = await validator.validateBytes(bytes, { maxIssues: 0, writeTimestamp: false, ...options });
  const { numErrors, numWarnings, numInfos, numHints } = report.issues;
  console.log(`${file}: validator errors ${numErrors}, warnings ${numWarnings}, infos ${numInfos}, hints ${numHints}`);
  for (const m of report.issues.messages.filter((m) => m.severity <= 2)) {
    console.log(`  ${['error', 'warning', 'info'][m.severity]} ${m.code} at ${m.pointer}: ${m.message}`);
  }
  if (numErrors !== 0 || numWarnings !== 0) fail(`${file}: validator reports ${numErrors} errors, ${numWarnings} warnings`);
}

/// three.js's GLTFLoader on `bytes`, with `plugins` (functions of the parser) registered.
export function loadGltf(bytes, plugins = []) {
  const loader = new GLTFLoader();
  for (const p of plugins) loader.register(p);
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  return new Promise((resolve, reject) => loader.parse(buffer, '', resolve, reject));
}
