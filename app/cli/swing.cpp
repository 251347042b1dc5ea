//! \file swing.cpp
//! `tuft swing` and the posing behind `tuft render --swing-time` (swing.h).

#include "swing.h"

#include "commands.h"
#include "messages.h"

#include "tuft/error.h"
#include "tuft/rig.h"
#include "tuft/spring.h"

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

namespace tuft::cli {

namespace {

// The glTF frame of an export (docs/rig.md, "Units and frames"): Y up, metres; the modelling
// frame's (x, y, z) is glTF's (x, z, -y).
std::array<double, 3> toGltf(const Vec3& p, double metresPerUnit) {
  return {p.x * metresPerUnit, p.z * metresPerUnit, -p.y * metresPerUnit};
}

HeadRock rockOf(const SpringRig& rig, double amplitudeDegrees, double period) {
  HeadRock rock;
  rock.amplitudeDegrees = amplitudeDegrees;
  rock.period = period;
  rock.pivot = rig.headJoint;
  return rock;
}

std::string formatCm(double value) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << value;
  return out.str();
}

} // namespace

ExitStatus runSwing(const SwingOptions& options) {
  const vtk::Scene scene = vtk::loadSceneUnswept(options.project);
  SpringSimulation simulation(buildSpringRig(scene.project, scene.hairstyle, *scene.surface));
  const SpringRig& rig = simulation.rig();
  const HeadRock rock = rockOf(rig, options.amplitude, options.period);
  simulation.reset(headPoseAt(rock, 0.0));
  const std::size_t chains = rig.chains.size();

  // Frame 0 is the rest pose, frame k the state after k steps, the head at k dt. Each frame is
  // printed or measured as it is made: nothing grows with the number of frames.
  if (options.json) {
    // The layout of tests/interop/three-vrm/swing.mjs, which prints the same for an export.
    nlohmann::ordered_json header;
    header["dt"] = options.dt;
    header["frames"] = options.frames;
    header["amplitudeDegrees"] = options.amplitude;
    header["period"] = options.period;
    const auto head = toGltf(rig.headJoint, rig.metresPerUnit);
    header["head"] = {head[0], head[1], head[2]};
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const SpringChain& chain : rig.chains)
      list.push_back({{"tuft", chain.tuftId}, {"joints", chain.rest.size()}});
    header["chains"] = list;
    header["positions"] = nlohmann::ordered_json::array();
    std::string text = header.dump();
    text.resize(text.size() - 2); // "[]}": the frames go between the brackets
    std::cout << text;
    for (int k = 0; k <= options.frames; ++k) {
      if (k > 0) simulation.step(headPoseAt(rock, k * options.dt), options.dt);
      nlohmann::ordered_json frame = nlohmann::ordered_json::array();
      for (const std::vector<Vec3>& chain : simulation.joints()) {
        nlohmann::ordered_json c = nlohmann::ordered_json::array();
        for (const Vec3& p : chain) {
          const auto g = toGltf(p, rig.metresPerUnit);
          c.push_back({g[0], g[1], g[2]});
        }
        frame.push_back(std::move(c));
      }
      std::cout << (k > 0 ? "," : "") << frame.dump();
    }
    std::cout << "]}\n";
    return 0;
  }

  // Travel: how far a tip gets from its rest position; swing: how far from where the head
  // alone would carry it (the rigid pose), which is what the spring bones add.
  std::vector<Vec3> restTips;
  for (const std::vector<Vec3>& chain : simulation.joints()) restTips.push_back(chain.back());
  std::vector<double> travel(chains, 0.0), swing(chains, 0.0);
  for (int k = 1; k <= options.frames; ++k) {
    const glm::dmat4 pose = headPoseAt(rock, k * options.dt);
    simulation.step(pose, options.dt);
    for (std::size_t c = 0; c < chains; ++c) {
      const Vec3 tip = simulation.joints()[c].back();
      travel[c] = std::max(travel[c], glm::length(tip - restTips[c]));
      swing[c] = std::max(swing[c], glm::length(tip - Vec3(pose * glm::dvec4(restTips[c], 1.0))));
    }
  }

  std::map<std::int32_t, std::string> names;
  for (const Tuft& tuft : scene.hairstyle.tufts) names[tuft.id] = tuft.name;
  std::cout << "swing: " << printable(options.project) << ": " << chains
            << (chains == 1 ? " tuft" : " tufts") << ", " << options.frames << " frames of "
            << formatCm(options.dt * 1000.0) << " ms, the head rocking " << options.amplitude
            << " degrees every " << options.period << " s\n";
  std::cout << "tips (cm): the farthest from rest, the farthest from where the head carries "
               "them\n";
  double most = 0.0, mostSwing = 0.0;
  for (std::size_t c = 0; c < chains; ++c) {
    const SpringChain& chain = rig.chains[c];
    most = std::max(most, travel[c]);
    mostSwing = std::max(mostSwing, swing[c]);
    std::cout << "  tuft " << chain.tuftId;
    const std::string& name = names[chain.tuftId];
    if (!name.empty()) std::cout << " \"" << printable(name) << "\"";
    std::cout << ": " << chain.rest.size() << " joints, travel " << formatCm(travel[c])
              << ", swing " << formatCm(swing[c]) << "\n";
  }
  std::cout << "most: travel " << formatCm(most) << " cm, swing " << formatCm(mostSwing) << " cm\n";
  return 0;
}

void poseSwing(const vtk::Scene& scene, double t, HairMesh& hair, HeadMesh& head,
               std::array<double, 6>& restBounds) {
  const Bounds hairBounds = scene.mesh.bounds();
  const Bounds headBox = headBounds(scene.head);
  restBounds = {
      std::min(hairBounds.min.x, headBox.min.x), std::max(hairBounds.max.x, headBox.max.x),
      std::min(hairBounds.min.y, headBox.min.y), std::max(hairBounds.max.y, headBox.max.y),
      std::min(hairBounds.min.z, headBox.min.z), std::max(hairBounds.max.z, headBox.max.z)};

  SpringSimulation simulation(buildSpringRig(scene.project, scene.hairstyle, *scene.surface));
  const HeadRock rock = rockOf(simulation.rig(), HeadRock{}.amplitudeDegrees, HeadRock{}.period);
  simulation.reset(headPoseAt(rock, 0.0));
  const long steps = std::lround(t / kSwingTimeStep);
  glm::dmat4 pose = headPoseAt(rock, 0.0);
  for (long k = 1; k <= steps; ++k) {
    pose = headPoseAt(rock, double(k) * kSwingTimeStep);
    simulation.step(pose, kSwingTimeStep);
  }

  const std::vector<TuftRig> rigs = buildRigs(scene.project, scene.hairstyle, scene.head.center);
  const std::vector<VertexWeights> weights = skinWeights(scene.mesh, rigs);
  poseMesh(scene.mesh, weights, jointTransforms(simulation.rig(), simulation.joints(), pose), hair);

  head = scene.head;
  for (Vec3& v : head.vertices) v = Vec3(pose * glm::dvec4(v, 1.0));
  head.center = Vec3(pose * glm::dvec4(head.center, 1.0));
}

} // namespace tuft::cli
