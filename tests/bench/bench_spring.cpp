// The per-frame work of the Swing preview and `tuft swing` (docs/performance.md, "Swing in the
// modeler") on the rigged sample data/samples/anime-bob-rig.tuft.json: one fixed step of the
// spring-bone simulation (SpringSimulation::step), and posing the hair from its joints
// (jointTransforms, then poseMesh's linear blend skinning). No timings are asserted anywhere.
#include "bench_fixtures.h"

#include "tuft/rig.h"
#include "tuft/spring.h"
#include "tuft/vtk/scene.h"
#include "tuft/vtk/scene_rig.h"

#include <benchmark/benchmark.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace tuft::bench {
namespace {

constexpr double kStep = 1.0 / 60.0; // the preview's fixed step (seconds)

// The sample loaded as `tuft export --spring-bones` loads it: its scene swept with its own
// settings, the chains and weights of the rig and the spring rig, all in mesh order.
struct SwingCase {
  vtk::Scene scene;
  vtk::SceneRig rig;
  std::size_t joints = 0;
};

const SwingCase& riggedBob() {
  static const std::unique_ptr<SwingCase> made = [] {
    auto c = std::make_unique<SwingCase>();
    c->scene = vtk::loadScene(std::string(TUFT_BENCH_SAMPLES_DIR) + "/anime-bob-rig.tuft.json");
    c->rig = vtk::buildSceneRig(c->scene, true);
    for (const SpringChain& chain : c->rig.springBones->chains) c->joints += chain.rest.size();
    return c;
  }();
  return *made;
}

// The preview's rock about the vertical through the `head` joint.
HeadRock rockOf(const SwingCase& c) {
  HeadRock rock;
  rock.pivot = c.rig.springBones->headJoint;
  return rock;
}

void counters(benchmark::State& state, const SwingCase& c) {
  state.counters["chains"] = double(c.rig.springBones->chains.size());
  state.counters["joints"] = double(c.joints);
  state.counters["vertices"] = double(c.scene.mesh.vertexCount());
}

// One step of the simulation, the head rocking (the time moves on every step, as in the
// preview; started 30 steps in, so that the hair is moving).
void Spring_Step(benchmark::State& state) {
  const SwingCase& c = riggedBob();
  const HeadRock rock = rockOf(c);
  SpringSimulation simulation(*c.rig.springBones);
  double t = 0;
  simulation.reset(headPoseAt(rock, t));
  for (int i = 0; i < 30; ++i) simulation.step(headPoseAt(rock, t += kStep), kStep);
  for (auto _ : state) {
    simulation.step(headPoseAt(rock, t += kStep), kStep);
    benchmark::DoNotOptimize(simulation.joints().data());
  }
  counters(state, c);
}
BENCHMARK(Spring_Step)->Apply(common);

// The joints' skinning transforms and the posed hair (every position and normal), half a
// period into the rock.
void Spring_PoseMesh(benchmark::State& state) {
  const SwingCase& c = riggedBob();
  const HeadRock rock = rockOf(c);
  SpringSimulation simulation(*c.rig.springBones);
  double t = 0;
  simulation.reset(headPoseAt(rock, t));
  for (int i = 0; i < 36; ++i) simulation.step(headPoseAt(rock, t += kStep), kStep);
  const glm::dmat4 pose = headPoseAt(rock, t);
  HairMesh posed;
  for (auto _ : state) {
    const auto transforms = jointTransforms(simulation.rig(), simulation.joints(), pose);
    poseMesh(c.scene.mesh, c.rig.weights, transforms, posed);
    benchmark::ClobberMemory();
  }
  counters(state, c);
}
BENCHMARK(Spring_PoseMesh)->Apply(common);

// poseMesh alone (the transforms made once).
void Spring_PoseMeshOnly(benchmark::State& state) {
  const SwingCase& c = riggedBob();
  const HeadRock rock = rockOf(c);
  SpringSimulation simulation(*c.rig.springBones);
  double t = 0;
  simulation.reset(headPoseAt(rock, t));
  for (int i = 0; i < 36; ++i) simulation.step(headPoseAt(rock, t += kStep), kStep);
  const auto transforms =
      jointTransforms(simulation.rig(), simulation.joints(), headPoseAt(rock, t));
  HairMesh posed;
  for (auto _ : state) {
    poseMesh(c.scene.mesh, c.rig.weights, transforms, posed);
    benchmark::ClobberMemory();
  }
  counters(state, c);
}
BENCHMARK(Spring_PoseMeshOnly)->Apply(common);

} // namespace
} // namespace tuft::bench
