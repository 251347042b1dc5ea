// Compares two swings of the same hair, joint by joint and frame by frame: what three-vrm made
// of an exported .glb (swing.mjs) and what `tuft swing --json` simulated from its project.
// Chains are matched by tuft id; each must have as many joints and each swing as many frames.
//
// Usage: node compare.mjs THREE_VRM.json TUFT.json TOLERANCE_METRES
// Prints the largest distance between the two positions of a joint, where it is, and the first
// frame at which a joint is farther apart than TOLERANCE_METRES; exits 1 when any is.

import { readFileSync } from 'node:fs';

if (process.argv.length !== 5) {
  console.error('usage: node compare.mjs THREE_VRM.json TUFT.json TOLERANCE_METRES');
  process.exit(2);
}
const [aPath, bPath, toleranceText] = process.argv.slice(2);
const tolerance = Number(toleranceText);
if (!(tolerance >= 0)) {
  console.error(`compare.mjs: tolerance ${toleranceText} is not a number of 0 or more`);
  process.exit(2);
}
const read = (path) => {
  try {
    return JSON.parse(readFileSync(path, 'utf8'));
  } catch (e) {
    console.error(`compare.mjs: cannot read ${path}: ${e.message}`);
    process.exit(1);
  }
};
const a = read(aPath);
const b = read(bPath);

const problems = [];
for (const key of ['dt', 'frames', 'amplitudeDegrees', 'period'])
  if (a[key] !== b[key]) problems.push(`${key}: ${a[key]} in ${aPath}, ${b[key]} in ${bPath}`);
if (a.chains.length !== b.chains.length)
  problems.push(`${a.chains.length} chains in ${aPath}, ${b.chains.length} in ${bPath}`);
const bIndex = new Map(b.chains.map((c, i) => [c.tuft, i]));
const pairs = [];
a.chains.forEach((c, i) => {
  const j = bIndex.get(c.tuft);
  if (j === undefined) problems.push(`tuft ${c.tuft} is in ${aPath} only`);
  else if (b.chains[j].joints !== c.joints)
    problems.push(`tuft ${c.tuft}: ${c.joints} joints in ${aPath}, ${b.chains[j].joints} in ${bPath}`);
  else pairs.push([i, j, c.tuft, c.joints]);
});
if (problems.length) {
  for (const p of problems) console.error(`compare.mjs: ${p}`);
  process.exit(1);
}

let worst = { distance: -1 };
let firstOver = null;
const worstPerFrame = [];
a.positions.forEach((frameA, k) => {
  const frameB = b.positions[k];
  let frameWorst = 0;
  for (const [i, j, tuft, joints] of pairs) {
    for (let n = 0; n < joints; ++n) {
      const p = frameA[i][n];
      const q = frameB[j][n];
      const distance = Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      frameWorst = Math.max(frameWorst, distance);
      if (distance > worst.distance) worst = { distance, frame: k, tuft, joint: n, p, q };
      if (distance > tolerance && !firstOver) firstOver = { distance, frame: k, tuft, joint: n, p, q };
    }
  }
  worstPerFrame.push(frameWorst);
});

const where = (w) =>
  `frame ${w.frame}, tuft ${w.tuft} joint ${w.joint}: ${JSON.stringify(w.p)} in ${aPath}, ` +
  `${JSON.stringify(w.q)} in ${bPath}`;
const joints = pairs.reduce((n, p) => n + p[3], 0);
console.log(
  `compare.mjs: ${pairs.length} chains, ${joints} joints, ${a.positions.length} frames; ` +
    `largest distance ${worst.distance.toExponential(3)} m (${where(worst)}); tolerance ${tolerance} m`,
);
const samples = [1, 10, 30, 60, 120, a.positions.length - 1].filter((k) => k < a.positions.length);
console.log(
  'compare.mjs: largest distance at frames ' +
    [...new Set(samples)].map((k) => `${k}: ${worstPerFrame[k].toExponential(2)}`).join(', '),
);
if (firstOver) {
  console.error(`compare.mjs: first joint farther apart than ${tolerance} m: ${firstOver.distance} m at ${where(firstOver)}`);
  process.exit(1);
}
