#include "gltf_rig.h"

#include "tuft/error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace tuft::vtk::detail {

namespace {

// glTF 2.0's enumerations ("Accessor", "BufferView").
constexpr int kUnsignedByte = 5121;
constexpr int kFloat = 5126;
constexpr int kArrayBuffer = 34962;
// Project units (centimetres) to the metres of glTF (docs/rig.md, "Export").
constexpr double kUnit = 0.01;

template <class T> void appendValue(std::string& buffer, const T& value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  buffer.append(bytes, sizeof(T));
}

void padTo4(std::string& buffer) {
  while (buffer.size() % 4 != 0) buffer.push_back('\0');
}

nlohmann::json array3(const glm::dvec3& v) {
  return nlohmann::json::array({v.x, v.y, v.z});
}

// A position as a 32-bit engine holds it: the joints' translations and inverse bind matrices
// are made of these, so that a joint's world translation (the sum of its chain's translations,
// exact in double) and the inverse bind matrix's translation cancel exactly at rest.
// Each value goes through a volatile float: GCC 12 at -O2 dropped the rounding of two of the
// three components of this function inlined into addGltfRig (seen in its output).
double asFloat(double value) {
  volatile float rounded = static_cast<float>(value);
  return rounded;
}

glm::dvec3 asFloats(const glm::dvec3& v) {
  return {asFloat(v.x), asFloat(v.y), asFloat(v.z)};
}

// The glTF frame's linear part F (scale `unit`) and the translation -t, column major: the
// inverse bind matrix of a joint at t (docs/rig.md: inverse(joint world) * F, the joint
// world a translation), and the matrix of the head's mesh under the `head` joint.
std::array<double, 16> frameMinus(const glm::dvec3& t) {
  const double u = double(float(kUnit)); // the float Assimp writes on the unrigged "hair" node
  return {u, 0, 0, 0, 0, 0, -u, 0, 0, u, 0, 0, -t.x, -t.y, -t.z, 1};
}

const nlohmann::json& member(const nlohmann::json& object, const char* key) {
  if (!object.is_object() || !object.contains(key))
    throw Error(std::string("the glTF writer's output has no \"") + key + "\"");
  return object[key];
}

} // namespace

glm::dvec3 toSceneFrame(const Vec3& p, double unit) {
  // 0 - y, not -y: no -0 in the file for a point on the y = 0 plane.
  return {unit * p.x, unit * p.z, 0.0 - unit * p.y};
}

std::unordered_map<std::int32_t, const TuftRig*> chainsById(const SceneRig& rig) {
  std::unordered_map<std::int32_t, const TuftRig*> byId;
  for (const TuftRig& chain : rig.chains) byId.emplace(chain.tuftId, &chain);
  return byId;
}

void validateSceneRig(const HairMesh& mesh, const SceneRig& rig) {
  if (rig.weights.size() != mesh.vertexCount()) {
    throw InvalidInput("the rig has skin weights for " + std::to_string(rig.weights.size()) +
                       " vertices, the hair has " + std::to_string(mesh.vertexCount()));
  }
  const auto chains = chainsById(rig);
  std::unordered_map<std::int32_t, const SpringChain*> springs;
  if (rig.springBones)
    for (const SpringChain& s : rig.springBones->chains) springs.emplace(s.tuftId, &s);
  for (const TuftRange& range : mesh.tufts) {
    if (range.triangleCount == 0) continue;
    const std::string tuft = "tuft " + std::to_string(range.tuftId);
    const auto found = chains.find(range.tuftId);
    if (found == chains.end()) throw InvalidInput("the rig has no chain for " + tuft);
    const std::size_t joints = found->second->joints.size();
    // JOINTS_0 is written as unsigned bytes.
    if (joints < 2 || joints > 256) {
      throw InvalidInput("the chain of " + tuft + " has " + std::to_string(joints) +
                         " joints, not 2..256");
    }
    for (std::uint32_t v = range.firstVertex; v < range.firstVertex + range.vertexCount; ++v) {
      const VertexWeights& w = rig.weights[v];
      for (int k = 0; k < 4; ++k) {
        if (w.joints[k] >= joints || !std::isfinite(w.weights[k]) || w.weights[k] < 0) {
          throw InvalidInput("vertex " + std::to_string(v) + " of " + tuft +
                             " has a skin weight outside its chain");
        }
      }
    }
    if (rig.springBones) {
      const auto spring = springs.find(range.tuftId);
      if (spring == springs.end()) throw InvalidInput("the spring bones have no chain for " + tuft);
      if (spring->second->rest.size() != joints || spring->second->hitRadius.size() != joints) {
        throw InvalidInput("the spring chain of " + tuft + " has other joints than its rig");
      }
    }
  }
}

void addGltfRig(nlohmann::json& document, std::string& buffer, const HairMesh& mesh,
                const std::vector<ScenePart>& parts, const SceneRig& rig,
                const std::string& rootName) {
  nlohmann::json& meshes = document["meshes"];
  if (!meshes.is_array() || meshes.size() != parts.size()) {
    throw Error("the glTF writer wrote " + std::to_string(meshes.is_array() ? meshes.size() : 0) +
                " meshes, not " + std::to_string(parts.size()));
  }
  const nlohmann::json& accessors = member(document, "accessors");
  const auto chains = chainsById(rig);
  std::unordered_map<std::int32_t, const SpringChain*> springChains;
  if (rig.springBones)
    for (const SpringChain& s : rig.springBones->chains) springChains.emplace(s.tuftId, &s);

  // The skin data goes after Assimp's, in three views: joints, weights, inverse bind matrices.
  std::string joints, weights, bindMatrices;
  nlohmann::json newAccessors = nlohmann::json::array();
  const std::size_t firstAccessor = accessors.size();
  const std::size_t firstView = member(document, "bufferViews").size();

  nlohmann::json nodes = nlohmann::json::array();
  nodes.push_back({{"name", rootName.empty() ? std::string("hairstyle") : rootName},
                   {"children", nlohmann::json::array({1})}});
  const glm::dvec3 head = asFloats(toSceneFrame(rig.headJoint, kUnit));
  nodes.push_back({{"name", "head"}, {"translation", array3(head)}});
  nlohmann::json headChildren = nlohmann::json::array();
  nlohmann::json sceneNodes = nlohmann::json::array({0});
  nlohmann::json skins = nlohmann::json::array();
  nlohmann::json springs = nlohmann::json::array();
  std::vector<std::pair<std::size_t, std::size_t>> meshNodes; // (mesh, skin or npos)
  constexpr std::size_t kNoSkin = static_cast<std::size_t>(-1);

  for (std::size_t m = 0; m < parts.size(); ++m) {
    const ScenePart& part = parts[m];
    nlohmann::json& primitives = meshes[m]["primitives"];
    if (!primitives.is_array() || primitives.empty())
      throw Error("the glTF writer wrote mesh " + std::to_string(m) + " without primitives");
    for (const nlohmann::json& primitive : primitives) {
      const std::size_t position = member(member(primitive, "attributes"), "POSITION");
      if (position >= accessors.size() ||
          member(accessors[position], "count") != part.source.size()) {
        throw Error("the glTF writer's mesh " + std::to_string(m) + " has other vertices");
      }
    }
    if (part.tuft < 0) {
      meshNodes.emplace_back(m, kNoSkin);
      continue;
    }
    const TuftRange& range = mesh.tufts[static_cast<std::size_t>(part.tuft)];
    const TuftRig& chain = *chains.at(range.tuftId);

    // The chain's joints: world positions in glTF space, each node translated from its parent.
    const std::size_t firstJoint = nodes.size();
    glm::dvec3 parent = head;
    nlohmann::json skinJoints = nlohmann::json::array();
    for (std::size_t k = 0; k < chain.joints.size(); ++k) {
      const glm::dvec3 world = asFloats(toSceneFrame(chain.joints[k].position, kUnit));
      nlohmann::json node = {
          {"name", "tuft " + std::to_string(range.tuftId) + " joint " + std::to_string(k)},
          {"translation", array3(world - parent)}};
      if (k + 1 < chain.joints.size()) node["children"] = nlohmann::json::array({nodes.size() + 1});
      nodes.push_back(node);
      skinJoints.push_back(firstJoint + k);
      for (double value : frameMinus(world)) appendValue(bindMatrices, float(value));
      parent = world;
    }
    headChildren.push_back(firstJoint);

    // Accessors: JOINTS_0, WEIGHTS_0, then the inverse bind matrices.
    const std::size_t n = part.source.size();
    newAccessors.push_back({{"bufferView", firstView},
                            {"byteOffset", joints.size()},
                            {"componentType", kUnsignedByte},
                            {"count", n},
                            {"type", "VEC4"}});
    newAccessors.push_back({{"bufferView", firstView + 1},
                            {"byteOffset", weights.size()},
                            {"componentType", kFloat},
                            {"count", n},
                            {"type", "VEC4"}});
    newAccessors.push_back({{"bufferView", firstView + 2},
                            {"byteOffset", bindMatrices.size() - 64 * chain.joints.size()},
                            {"componentType", kFloat},
                            {"count", chain.joints.size()},
                            {"type", "MAT4"}});
    for (const std::uint32_t s : part.source) {
      const VertexWeights& w = rig.weights[s];
      for (int k = 0; k < 4; ++k) joints.push_back(static_cast<char>(w.joints[k]));
      for (int k = 0; k < 4; ++k) appendValue(weights, w.weights[k]);
    }
    const std::size_t accessor = firstAccessor + newAccessors.size() - 3;
    for (nlohmann::json& primitive : primitives) {
      primitive["attributes"]["JOINTS_0"] = accessor;
      primitive["attributes"]["WEIGHTS_0"] = accessor + 1;
    }
    skins.push_back({{"name", part.name},
                     {"inverseBindMatrices", accessor + 2},
                     {"joints", skinJoints},
                     {"skeleton", 1}});
    meshNodes.emplace_back(m, skins.size() - 1);

    if (rig.springBones) {
      const SpringChain& spring = *springChains.at(range.tuftId);
      const SpringSettings& s = spring.settings;
      const glm::dvec3 gravity = toSceneFrame(s.gravityDir, 1.0);
      nlohmann::json springJoints = nlohmann::json::array();
      for (std::size_t k = 0; k < chain.joints.size(); ++k) {
        springJoints.push_back({{"node", firstJoint + k},
                                {"hitRadius", spring.hitRadius[k] * kUnit},
                                {"stiffness", s.stiffness},
                                {"gravityPower", s.gravityPower},
                                {"gravityDir", array3(gravity)},
                                {"dragForce", s.dragForce}});
      }
      springs.push_back({{"name", part.name}, {"joints", springJoints}});
    }
  }

  // The mesh nodes: a tuft's a root node with its skin and no transform (a skinned mesh
  // ignores its parents' transforms: glTF 2.0, "Skins"); the head's under the `head` joint,
  // which moves it, with the frame that puts its vertices where the unrigged file has them.
  for (const auto& [m, skin] : meshNodes) {
    nlohmann::json node = {{"name", parts[m].name}, {"mesh", m}};
    if (skin == kNoSkin) {
      node["matrix"] = frameMinus(head);
      headChildren.push_back(nodes.size());
    } else {
      node["skin"] = skin;
      sceneNodes.push_back(nodes.size());
    }
    nodes.push_back(node);
  }
  if (!headChildren.empty()) nodes[1]["children"] = headChildren;
  document["nodes"] = nodes;
  const std::size_t scene = document.value("scene", 0);
  if (!document["scenes"].is_array() || scene >= document["scenes"].size())
    throw Error("the glTF writer's output has no scene");
  document["scenes"][scene]["nodes"] = sceneNodes;

  if (!skins.empty()) {
    document["skins"] = skins;
    padTo4(buffer);
    nlohmann::json& views = document["bufferViews"];
    auto view = [&](const std::string& bytes, int stride) {
      nlohmann::json v = {
          {"buffer", 0}, {"byteOffset", buffer.size()}, {"byteLength", bytes.size()}};
      if (stride > 0) {
        // Vertex attributes of several meshes in one view: glTF requires the stride.
        v["byteStride"] = stride;
        v["target"] = kArrayBuffer;
      }
      views.push_back(v);
      buffer += bytes;
      padTo4(buffer);
    };
    view(joints, 4);
    view(weights, 16);
    view(bindMatrices, 0);
    for (const nlohmann::json& a : newAccessors) document["accessors"].push_back(a);
    nlohmann::json& buffers = document["buffers"];
    if (!buffers.is_array() || buffers.size() != 1)
      throw Error("the glTF writer's output has not one buffer");
    buffers[0]["byteLength"] = buffer.size();
  }

  if (rig.springBones) {
    // VRMC_springBone 1.0: colliders on the `head` node, in its space (metres, Y up; the
    // node has a translation only), one group that every spring uses.
    const HeadColliders& colliders = rig.springBones->colliders;
    nlohmann::json shapes = nlohmann::json::array();
    for (const SphereCollider& c : colliders.spheres) {
      shapes.push_back({{"node", 1},
                        {"shape",
                         {{"sphere",
                           {{"offset", array3(toSceneFrame(c.center, kUnit) - head)},
                            {"radius", c.radius * kUnit}}}}}});
    }
    for (const CapsuleCollider& c : colliders.capsules) {
      shapes.push_back({{"node", 1},
                        {"shape",
                         {{"capsule",
                           {{"offset", array3(toSceneFrame(c.a, kUnit) - head)},
                            {"radius", c.radius * kUnit},
                            {"tail", array3(toSceneFrame(c.b, kUnit) - head)}}}}}});
    }
    nlohmann::json extension = {{"specVersion", "1.0"}};
    if (!shapes.empty()) {
      nlohmann::json all = nlohmann::json::array();
      for (std::size_t i = 0; i < shapes.size(); ++i) all.push_back(i);
      extension["colliders"] = shapes;
      extension["colliderGroups"] = nlohmann::json::array({{{"name", "head"}, {"colliders", all}}});
      for (nlohmann::json& spring : springs) spring["colliderGroups"] = nlohmann::json::array({0});
    }
    extension["springs"] = springs;
    document["extensions"]["VRMC_springBone"] = extension;
    nlohmann::json& used = document["extensionsUsed"];
    if (!used.is_array()) used = nlohmann::json::array();
    if (std::find(used.begin(), used.end(), "VRMC_springBone") == used.end())
      used.push_back("VRMC_springBone");
  }
}

} // namespace tuft::vtk::detail
