// Swings the spring bones of an exported .glb in three.js with pixiv's VRMC_springBone runtime
// (@pixiv/three-vrm-springbone), in Node: no browser, no WebGL. The motion is the one
// `tuft swing` simulates (docs/rig.md, "Spring bones"): the `head` node rocks about the
// glTF +Y axis (the modelling frame's +Z) through its own origin by
// amplitude * sin(2 pi t / period), t = k dt at frame k, and the manager's update(dt) runs once
// per frame after the head is posed.
//
// Usage: node swing.mjs THREE_VRM_DIR FILE.glb [--frames N] [--dt S] [--amplitude DEG]
//        [--period S] [--check]
//   THREE_VRM_DIR  the folder npm installed three and @pixiv/three-vrm-springbone into
//                  (setup-tools.sh: BUILD/interop-tools/three-vrm)
// Prints one JSON object (the same layout as `tuft swing --json`):
//   {"dt", "frames", "amplitudeDegrees", "period",
//    "chains": [{"tuft": ID, "joints": COUNT}, ...]          one per spring, in file order,
//    "positions": [[[[x, y, z], ...], ...], ...]}            [frame][chain][joint], world
// positions in metres in the glTF frame; frame 0 is the rest pose, frames 1..N follow the
// updates.
// --check: also checks what a user sees, and exits 1 saying what failed: every chain's tip (its
// last joint) moves (at least 1 mm from its rest position at some frame), and no tip comes
// nearer to a collider of its spring than that collider's radius plus the hitRadius of the
// joint that carries it (the joint before it), less kPenetrationTolerance: three-vrm pushes a
// tail out of each collider in turn and then puts it back at the bone's length from its
// joint, which can leave it a little inside.

import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const kPenetrationTolerance = 1e-3; // metres
const kLeastTipTravel = 1e-3; // metres

function usage(message) {
  if (message) console.error(`swing.mjs: ${message}`);
  console.error(
    'usage: node swing.mjs THREE_VRM_DIR FILE.glb [--frames N] [--dt S] [--amplitude DEG] ' +
      '[--period S] [--check]',
  );
  process.exit(2);
}

const args = process.argv.slice(2);
const positional = [];
const options = { frames: 120, dt: 1 / 60, amplitude: 20, period: 1.2, check: false };
for (let i = 0; i < args.length; ++i) {
  const a = args[i];
  if (a === '--check') {
    options.check = true;
  } else if (['--frames', '--dt', '--amplitude', '--period'].includes(a)) {
    if (i + 1 >= args.length) usage(`${a} needs a value`);
    const value = Number(args[++i]);
    if (!Number.isFinite(value)) usage(`${a} ${args[i]} is not a number`);
    options[a.slice(2)] = value;
  } else if (a.startsWith('--')) {
    usage(`unknown option ${a}`);
  } else {
    positional.push(a);
  }
}
if (positional.length !== 2) usage();
if (!Number.isInteger(options.frames) || options.frames < 0) usage('--frames must be 0 or more');
if (!(options.dt > 0) || !(options.period > 0)) usage('--dt and --period must be more than 0');
const [toolsDir, glbPath] = positional;

// The three.js the runtime imports as 'three' (its package's "import" entry), by URL: this
// script lives outside the folder npm installed into, where a bare 'three' would not resolve.
const modules = join(toolsDir, 'node_modules');
const importFrom = async (relative) => {
  try {
    return await import(pathToFileURL(join(modules, relative)).href);
  } catch (e) {
    console.error(
      `swing.mjs: cannot load ${relative} from ${modules} (${e.message}); ` +
        'tests/interop/setup-tools.sh installs three and @pixiv/three-vrm-springbone there',
    );
    process.exit(1);
  }
};
const THREE = await importFrom('three/build/three.module.js');
const { GLTFLoader } = await importFrom('three/examples/jsm/loaders/GLTFLoader.js');
const { VRMSpringBoneLoaderPlugin } = await importFrom(
  '@pixiv/three-vrm-springbone/lib/three-vrm-springbone.module.js',
);

let bytes;
try {
  bytes = readFileSync(glbPath);
} catch (e) {
  console.error(`swing.mjs: cannot read ${glbPath}: ${e.message}`);
  process.exit(1);
}
const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);

const loader = new GLTFLoader();
loader.register((parser) => new VRMSpringBoneLoaderPlugin(parser));
const gltf = await new Promise((resolve, reject) => loader.parse(buffer, '', resolve, reject)).catch(
  (e) => {
    console.error(`swing.mjs: three.js cannot load ${glbPath}: ${e.message ?? e}`);
    process.exit(1);
  },
);
const manager = gltf.userData.vrmSpringBoneManager;
if (!manager) {
  console.error(`swing.mjs: ${glbPath} has no VRMC_springBone spring bones three-vrm reads`);
  process.exit(1);
}

const json = gltf.parser.json;
const extension = json.extensions.VRMC_springBone;
const nodes = await gltf.parser.getDependencies('node');
// GLTFLoader renames nodes (spaces to underscores); the file's names are in its JSON.
const headIndex = json.nodes.findIndex((n) => n.name === 'head');
if (headIndex < 0) {
  console.error(`swing.mjs: ${glbPath} has no node named "head"`);
  process.exit(1);
}
const head = nodes[headIndex];

// One chain per spring, its joints in the file's order, the tuft's id from the joints' names
// ("tuft <id> joint <k>").
const chains = extension.springs.map((spring, s) => {
  const name = json.nodes[spring.joints[0].node].name ?? '';
  const match = /^tuft (-?\d+) joint 0$/.exec(name);
  if (!match) {
    console.error(`swing.mjs: spring ${s}'s first joint is "${name}", not "tuft <id> joint 0"`);
    process.exit(1);
  }
  return {
    tuft: Number(match[1]),
    nodes: spring.joints.map((j) => nodes[j.node]),
  };
});

// The head's rotation is given in the world (glTF +Y through the head's origin): turned into
// its local rotation through its parent's world rotation, so that any parent of `head` works.
const scene = gltf.scene;
// The loader takes the spring bones' initial state (setInitState) before any world matrix of
// the scene is computed, so every tail starts where it would be with `head` and its parents at
// the origin, and the first update flings the chain. An application places the model in its
// scene and takes the initial state again; so does this: world matrices first, then the rest
// state (docs/rig.md, "Checked against three-vrm").
scene.updateMatrixWorld(true);
manager.setInitState();
const restQuaternion = head.quaternion.clone();
const parentWorld = new THREE.Quaternion();
if (head.parent) head.parent.getWorldQuaternion(parentWorld);
const parentWorldInverse = parentWorld.clone().invert();
const yAxis = new THREE.Vector3(0, 1, 0);
const turn = new THREE.Quaternion();
// Only the head's own rotation is set, as an animation does: the manager's update recomputes
// the world matrices of the joints' ancestors (the head) itself, and each joint's at its
// turn, so a joint's child is where the previous update left it when the bone's length is
// measured (VRMSpringBoneJoint._calcWorldSpaceBoneLength), as in an application that draws
// (scene.updateMatrixWorld) after each update. Refreshing the whole scene here instead would
// move the children with the head first and give the bones other lengths.
function poseHead(t) {
  const angle = THREE.MathUtils.degToRad(options.amplitude) * Math.sin((2 * Math.PI * t) / options.period);
  turn.setFromAxisAngle(yAxis, angle);
  head.quaternion
    .copy(parentWorldInverse)
    .multiply(turn)
    .multiply(parentWorld)
    .multiply(restQuaternion);
}

const world = new THREE.Vector3();
function snapshot() {
  return chains.map((c) =>
    c.nodes.map((node) => {
      node.getWorldPosition(world);
      return [world.x, world.y, world.z];
    }),
  );
}

// How often a tail was pushed out of a collider during the updates (reported with --check):
// a swing whose chains never touch the head tests no collision code.
let pushes = 0;
for (const collider of manager.colliders) {
  const shape = collider.shape;
  const calculate = shape.calculateCollision.bind(shape);
  shape.calculateCollision = (...a) => {
    const distance = calculate(...a);
    if (distance < 0) ++pushes;
    return distance;
  };
}

const positions = [snapshot()];
for (let k = 1; k <= options.frames; ++k) {
  poseHead(k * options.dt);
  manager.update(options.dt);
  positions.push(snapshot());
}

if (options.check) {
  const failures = [];
  // What three-vrm collides each tip with: the colliders and the hitRadius of the joint whose
  // tail it is (the joint before it), as the loader made them.
  const jointOfBone = new Map([...manager.joints].map((j) => [j.bone, j]));
  chains.forEach((c, ci) => {
    const last = c.nodes.length - 1;
    const rest = positions[0][ci][last];
    let travel = 0;
    for (const frame of positions)
      travel = Math.max(travel, Math.hypot(...frame[ci][last].map((v, i) => v - rest[i])));
    if (travel < kLeastTipTravel) failures.push(`tuft ${c.tuft}: its tip moves ${travel} m only`);
    c.joint = jointOfBone.get(c.nodes[last - 1]);
    if (!c.joint) failures.push(`tuft ${c.tuft}: three-vrm made no joint of its last bone`);
  });
  const counted = pushes;
  // The head posed again at each frame, the colliders' matrices read back from the collider
  // objects three-vrm uses (colliderMatrix, updated with their world matrix).
  const tip = new THREE.Vector3();
  const direction = new THREE.Vector3();
  let nearest = Infinity;
  for (let k = 0; k <= options.frames; ++k) {
    if (k === 0) {
      head.quaternion.copy(restQuaternion);
      head.updateMatrix();
      head.updateMatrixWorld(true);
    } else {
      poseHead(k * options.dt);
      head.updateMatrixWorld(true);
    }
    chains.forEach((c, ci) => {
      if (!c.joint) return;
      tip.fromArray(positions[k][ci][c.nodes.length - 1]);
      c.joint.colliderGroups.forEach((group) =>
        group.colliders.forEach((collider) => {
          collider.updateWorldMatrix(true, false);
          const distance = collider.shape.calculateCollision(
            collider.colliderMatrix,
            tip,
            c.joint.settings.hitRadius,
            direction,
          );
          nearest = Math.min(nearest, distance);
          if (distance < -kPenetrationTolerance)
            failures.push(
              `frame ${k}: tuft ${c.tuft}'s tip is ${-distance} m inside a ${collider.shape.type} collider`,
            );
        }),
      );
    });
  }
  if (failures.length) {
    for (const f of failures.slice(0, 20)) console.error(`swing.mjs: ${f}`);
    if (failures.length > 20) console.error(`swing.mjs: and ${failures.length - 20} more`);
    process.exit(1);
  }
  console.error(
    `swing.mjs: ${chains.length} tips move and stay outside the head's colliders over ` +
      `${options.frames} frames (nearest: ${nearest} m from a collider's surface, hitRadius ` +
      `included; ${counted} tails pushed out of a collider during the updates)`,
  );
}

process.stdout.write(
  JSON.stringify({
    dt: options.dt,
    frames: options.frames,
    amplitudeDegrees: options.amplitude,
    period: options.period,
    chains: chains.map((c) => ({ tuft: c.tuft, joints: c.nodes.length })),
    positions,
  }) + '\n',
);
