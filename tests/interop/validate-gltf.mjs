// Validates glTF 2.0 files (.gltf with its external buffers, .glb) with the Khronos glTF
// validator (npm package gltf-validator, a library) and fails when any file has an error.
//
//   node validate-gltf.mjs VALIDATOR_PREFIX FILE...
//
// VALIDATOR_PREFIX is the folder npm installed gltf-validator into (`npm install --prefix`).
// Prints one line per file: its numbers of errors, warnings, infos and hints, then each error
// and warning with its code and JSON pointer. Exit status: 0 when no file has an error or one
// of the warnings counted as failures below, 1 when one has, 2 for a bad command line or an
// unreadable file.
import { createRequire } from 'node:module';
import { readFile } from 'node:fs/promises';
import path from 'node:path';

const [prefix, ...files] = process.argv.slice(2);
if (!prefix || files.length === 0) {
  console.error('usage: node validate-gltf.mjs VALIDATOR_PREFIX FILE...');
  process.exit(2);
}

let validator;
try {
  validator = createRequire(path.resolve(prefix) + '/')('gltf-validator');
} catch (e) {
  console.error(`validate-gltf: gltf-validator is not installed under ${prefix} (${e.message})`);
  process.exit(2);
}

// Warnings that fail too: a skinned mesh under a transformed node is drawn elsewhere by engines
// that follow the specification (it ignores its parents) than by those that do not.
const refusedWarnings = new Set(['NODE_SKINNED_MESH_NON_ROOT']);

let failed = false;
for (const file of files) {
  let bytes;
  try {
    bytes = new Uint8Array(await readFile(file));
  } catch (e) {
    console.error(`validate-gltf: cannot read ${file}: ${e.message}`);
    process.exit(2);
  }
  const folder = path.dirname(file);
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 100,
    // External buffers and images are looked up beside the file, the way a loader does.
    externalResourceFunction: (uri) =>
      readFile(path.join(folder, decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
  });
  const issues = report.issues;
  console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
              `${issues.numInfos} infos, ${issues.numHints} hints`);
  for (const message of issues.messages) {
    if (message.severity <= 1) { // 0 error, 1 warning
      const kind = message.severity === 0 ? 'error' : 'warning';
      console.log(`  ${kind} ${message.code} at ${message.pointer ?? '(file)'}: ${message.message}`);
      if (refusedWarnings.has(message.code)) failed = true;
    }
  }
  if (issues.numErrors > 0) failed = true;
}
process.exit(failed ? 1 : 0);
