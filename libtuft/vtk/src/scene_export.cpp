#include "tuft/vtk/scene_export.h"

#include "fbx_repair.h"
#include "gltf_rig.h"
#include "tuft/atomic_file.h"
#include "tuft/error.h"
#include "tuft/vtk/polydata.h"
#include "tuft/vtk/scene_rig.h"

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <regex>
#include <string_view>
#include <unordered_map>

namespace tuft::vtk {

namespace fs = std::filesystem;

namespace {

// Assimp's format ids (Assimp::Exporter::GetExportFormatDescription).
const char* assimpFormatId(SceneFormat format) {
  switch (format) {
  case SceneFormat::Gltf:
    return "gltf2";
  case SceneFormat::Glb:
    return "glb2";
  case SceneFormat::Fbx:
    return "fbx";
  }
  return "";
}

float srgbToLinear(std::uint8_t value) {
  const float c = value / 255.0f;
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// The colour as the format wants it: linear for glTF (its specification says so), the sRGB
// values as they are for FBX (what DCC tools show in their colour swatches).
aiColor4D fileColor(const Color& c, SceneFormat format) {
  if (format == SceneFormat::Fbx) return {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f};
  return {srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b), 1.0f};
}

std::string hexColor(const Color& c) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", c.r, c.g, c.b);
  return text;
}

// A triangle whose u values span more than one half runs across the seam, from the last
// column of the ring (u = (M-1)/M) back to u = 0; its vertices on the low side take copies
// with u + 1.
bool crossesSeam(float ua, float ub, float uc) {
  return std::max({ua, ub, uc}) - std::min({ua, ub, uc}) > 0.5f;
}

// One tuft (or the head) as the vertex and index lists of an aiMesh, with the seam cut.
struct MeshPart {
  std::vector<std::uint32_t> source;  // mesh vertex of each part vertex
  std::vector<bool> shifted;          // u + 1 (a seam copy)
  std::vector<std::uint32_t> indices; // three per triangle, into the part's vertices
};

MeshPart splitPart(const HairMesh& mesh, const TuftRange& range, bool cutSeam) {
  MeshPart part;
  part.source.reserve(range.vertexCount + range.vertexCount / 3);
  for (std::uint32_t i = 0; i < range.vertexCount; ++i)
    part.source.push_back(range.firstVertex + i);
  part.shifted.assign(range.vertexCount, false);
  std::unordered_map<std::uint32_t, std::uint32_t> copies; // mesh vertex -> its seam copy
  part.indices.reserve(3 * std::size_t(range.triangleCount));
  const std::uint32_t end = range.firstVertex + range.vertexCount;
  for (std::uint32_t t = range.firstTriangle; t < range.firstTriangle + range.triangleCount; ++t) {
    const std::uint32_t* v = &mesh.triangles[3 * std::size_t(t)];
    for (int k = 0; k < 3; ++k) {
      if (v[k] < range.firstVertex || v[k] >= end) {
        throw InvalidInput("triangle " + std::to_string(t) + " of tuft " +
                           std::to_string(range.tuftId) + " uses vertex " + std::to_string(v[k]) +
                           ", outside the tuft's vertices");
      }
    }
    const float u[3] = {mesh.texCoords[v[0]].x, mesh.texCoords[v[1]].x, mesh.texCoords[v[2]].x};
    const bool seam = cutSeam && crossesSeam(u[0], u[1], u[2]);
    const float high = std::max({u[0], u[1], u[2]});
    for (int k = 0; k < 3; ++k) {
      std::uint32_t local = v[k] - range.firstVertex;
      if (seam && u[k] < high - 0.5f) {
        auto [it, added] = copies.try_emplace(v[k], static_cast<std::uint32_t>(part.source.size()));
        if (added) {
          part.source.push_back(v[k]);
          part.shifted.push_back(true);
        }
        local = it->second;
      }
      part.indices.push_back(local);
    }
  }
  return part;
}

// The tuft ranges must cover every triangle: the scene is made of them.
void requireTuftsCoverTriangles(const HairMesh& mesh) {
  std::size_t covered = 0;
  for (const TuftRange& r : mesh.tufts) covered += r.triangleCount;
  std::vector<bool> seen(mesh.triangleCount(), false);
  for (const TuftRange& r : mesh.tufts) {
    for (std::uint32_t t = r.firstTriangle; t < r.firstTriangle + r.triangleCount; ++t) {
      if (seen[t]) {
        throw InvalidInput("triangle " + std::to_string(t) + " lies in two tuft ranges");
      }
      seen[t] = true;
    }
  }
  if (covered != mesh.triangleCount()) {
    const auto missing = std::find(seen.begin(), seen.end(), false) - seen.begin();
    throw InvalidInput("triangle " + std::to_string(missing) + " lies in no tuft range");
  }
}

aiMesh* makeAiMesh(const HairMesh& mesh, const MeshPart& part, const std::string& name,
                   unsigned material, bool withColors, bool withTexCoords, const aiColor4D& color) {
  auto out = std::make_unique<aiMesh>();
  out->mName = name;
  out->mMaterialIndex = material;
  out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  const auto n = static_cast<unsigned>(part.source.size());
  out->mNumVertices = n;
  out->mVertices = new aiVector3D[n];
  out->mNormals = new aiVector3D[n];
  if (withTexCoords) {
    out->mTextureCoords[0] = new aiVector3D[n];
    out->mNumUVComponents[0] = 2;
  }
  if (withColors) out->mColors[0] = new aiColor4D[n];
  for (unsigned i = 0; i < n; ++i) {
    const std::uint32_t s = part.source[i];
    const glm::vec3& p = mesh.positions[s];
    const glm::vec3& q = mesh.normals[s];
    out->mVertices[i] = aiVector3D(p.x, p.y, p.z);
    out->mNormals[i] = aiVector3D(q.x, q.y, q.z);
    if (withTexCoords) {
      const glm::vec2& uv = mesh.texCoords[s];
      // Assimp's convention is OpenGL's (v up); its glTF writer turns v into glTF's (v down).
      out->mTextureCoords[0][i] = aiVector3D(part.shifted[i] ? uv.x + 1.0f : uv.x, uv.y, 0.0f);
    }
    if (withColors) out->mColors[0][i] = color;
  }
  const auto faces = static_cast<unsigned>(part.indices.size() / 3);
  out->mNumFaces = faces;
  out->mFaces = new aiFace[faces];
  for (unsigned f = 0; f < faces; ++f) {
    aiFace& face = out->mFaces[f];
    face.mNumIndices = 3;
    face.mIndices =
        new unsigned[3]{part.indices[3 * f], part.indices[3 * f + 1], part.indices[3 * f + 2]};
  }
  return out.release();
}

aiMaterial* makeMaterial(const std::string& name, const aiColor4D& baseColor,
                         const aiColor4D& diffuse) {
  auto material = std::make_unique<aiMaterial>();
  const aiString text(name);
  material->AddProperty(&text, AI_MATKEY_NAME);
  material->AddProperty(&baseColor, 1, AI_MATKEY_BASE_COLOR);
  const aiColor3D diffuse3(diffuse.r, diffuse.g, diffuse.b);
  material->AddProperty(&diffuse3, 1, AI_MATKEY_COLOR_DIFFUSE);
  // Hair is not metal; a fairly rough surface keeps the anime look of flat shading.
  const float metallic = 0.0f, roughness = 0.6f;
  material->AddProperty(&metallic, 1, AI_MATKEY_METALLIC_FACTOR);
  material->AddProperty(&roughness, 1, AI_MATKEY_ROUGHNESS_FACTOR);
  return material.release();
}

aiNode* makeNode(const std::string& name, aiNode* parent) {
  auto* node = new aiNode(name);
  node->mParent = parent;
  return node;
}

void setChildren(aiNode* node, const std::vector<aiNode*>& children) {
  node->mNumChildren = static_cast<unsigned>(children.size());
  node->mChildren = new aiNode*[children.size()];
  std::copy(children.begin(), children.end(), node->mChildren);
}

void setMeshes(aiNode* node, std::initializer_list<unsigned> meshes) {
  node->mNumMeshes = static_cast<unsigned>(meshes.size());
  node->mMeshes = new unsigned[meshes.size()];
  std::copy(meshes.begin(), meshes.end(), node->mMeshes);
}

// The FBX skeleton (docs/rig.md, "Export"): the `head` joint under the root, each chain under
// it, joint k+1 under joint k, translations only, in FBX's frame and unit (centimetres, Y up).
// Returns the head joint; `chainNodes` gets each chain's joint nodes by tuft id.
aiNode* makeFbxSkeleton(const HairMesh& mesh, const SceneRig& rig, aiNode* root,
                        std::unordered_map<std::int32_t, std::vector<aiNode*>>& chainNodes) {
  aiNode* head = makeNode("head", root);
  const glm::dvec3 h = detail::toSceneFrame(rig.headJoint, 1.0);
  head->mTransformation = aiMatrix4x4(aiVector3D(1), aiQuaternion(),
                                      aiVector3D(ai_real(h.x), ai_real(h.y), ai_real(h.z)));
  const auto chains = detail::chainsById(rig);
  std::vector<aiNode*> roots;
  for (const TuftRange& range : mesh.tufts) {
    if (range.triangleCount == 0) continue;
    const TuftRig& chain = *chains.at(range.tuftId);
    std::vector<aiNode*>& nodes = chainNodes[range.tuftId];
    aiNode* parent = head;
    glm::dvec3 from = h;
    for (std::size_t k = 0; k < chain.joints.size(); ++k) {
      aiNode* joint =
          makeNode("tuft " + std::to_string(range.tuftId) + " joint " + std::to_string(k), parent);
      const glm::dvec3 at = detail::toSceneFrame(chain.joints[k].position, 1.0);
      const glm::dvec3 step = at - from;
      joint->mTransformation =
          aiMatrix4x4(aiVector3D(1), aiQuaternion(),
                      aiVector3D(ai_real(step.x), ai_real(step.y), ai_real(step.z)));
      if (k == 0)
        roots.push_back(joint);
      else
        setChildren(parent, {joint});
      nodes.push_back(joint);
      parent = joint;
      from = at;
    }
  }
  setChildren(head, roots);
  return head;
}

// The world transform of a node: its parents' transforms and its own.
aiMatrix4x4 worldOf(const aiNode* node) {
  aiMatrix4x4 world;
  for (; node; node = node->mParent) world = node->mTransformation * world;
  return world;
}

// The FBX skin of one tuft: a bone per joint of its chain and one for `head` (the writer
// makes a cluster for every node above a bone, which needs the bone's bind matrix), each
// with the weights of the mesh vertices it moves and the mesh's bind pose in the bone's space.
void addFbxBones(aiMesh* out, const MeshPart& part, const SceneRig& rig,
                 const std::vector<aiNode*>& joints, const aiNode* head, const aiNode* meshNode) {
  std::vector<std::vector<aiVertexWeight>> weights(joints.size());
  for (std::size_t i = 0; i < part.source.size(); ++i) {
    const VertexWeights& w = rig.weights[part.source[i]];
    for (int k = 0; k < 4; ++k) {
      if (w.weights[k] > 0)
        weights[w.joints[k]].emplace_back(static_cast<unsigned>(i), ai_real(w.weights[k]));
    }
  }
  const aiMatrix4x4 meshWorld = worldOf(meshNode);
  std::vector<aiBone*> bones;
  auto bone = [&](const aiNode* node, const std::vector<aiVertexWeight>& list) {
    auto* b = new aiBone();
    b->mName = node->mName;
    aiMatrix4x4 inverse = worldOf(node);
    inverse.Inverse();
    b->mOffsetMatrix = inverse * meshWorld;
    b->mNumWeights = static_cast<unsigned>(list.size());
    if (!list.empty()) {
      b->mWeights = new aiVertexWeight[list.size()];
      std::copy(list.begin(), list.end(), b->mWeights);
    }
    bones.push_back(b);
  };
  bone(head, {});
  for (std::size_t k = 0; k < joints.size(); ++k) bone(joints[k], weights[k]);
  out->mNumBones = static_cast<unsigned>(bones.size());
  out->mBones = new aiBone*[bones.size()];
  std::copy(bones.begin(), bones.end(), out->mBones);
}

std::unique_ptr<aiScene> buildScene(const HairMesh& mesh, SceneFormat format,
                                    const HairFileOptions& options,
                                    std::vector<detail::ScenePart>& parts) {
  auto scene = std::make_unique<aiScene>();
  std::vector<aiMesh*> meshes;
  std::vector<aiMaterial*> materials;
  std::map<std::tuple<int, int, int>, unsigned> materialOfColor;
  const bool gltf = format != SceneFormat::Fbx;
  const aiColor4D white(1, 1, 1, 1);

  // The scene owns what is attached to it; until then the vectors do.
  auto attach = [&] {
    scene->mNumMeshes = static_cast<unsigned>(meshes.size());
    scene->mMeshes = new aiMesh*[meshes.size()];
    std::copy(meshes.begin(), meshes.end(), scene->mMeshes);
    meshes.clear();
    scene->mNumMaterials = static_cast<unsigned>(materials.size());
    scene->mMaterials = new aiMaterial*[materials.size()];
    std::copy(materials.begin(), materials.end(), scene->mMaterials);
    materials.clear();
  };
  struct Guard {
    std::vector<aiMesh*>& meshes;
    std::vector<aiMaterial*>& materials;
    ~Guard() {
      for (aiMesh* m : meshes) delete m;
      for (aiMaterial* m : materials) delete m;
    }
  } guard{meshes, materials};

  scene->mRootNode =
      makeNode(options.projectName.empty() ? "hairstyle" : options.projectName, nullptr);
  aiNode* root = scene->mRootNode;
  // Z up, face towards -Y  ->  Y up, front towards +Z: (x, y, z) -> (x, z, -y). On "hair" and
  // "head", not on the root: the FBX writer makes the root FBX's implicit root node, whose
  // transformation it drops. Project units are centimetres (those of the bundled head):
  // FBX's own unit, while glTF's is the metre, hence the 0.01 there.
  const ai_real unit = gltf ? ai_real(0.01) : ai_real(1);
  const aiMatrix4x4 frame(unit, 0, 0, 0, 0, 0, unit, 0, 0, -unit, 0, 0, 0, 0, 0, 1);

  std::vector<aiNode*> rootChildren;
  aiNode* hair = makeNode("hair", root);
  hair->mTransformation = frame;
  rootChildren.push_back(hair);
  // glTF gets its rig after Assimp wrote the scene (gltf_rig.h); FBX through Assimp's bones.
  const SceneRig* rig = options.rig;
  aiNode* headJoint = nullptr;
  std::unordered_map<std::int32_t, std::vector<aiNode*>> chainNodes;
  if (rig && !gltf) headJoint = makeFbxSkeleton(mesh, *rig, root, chainNodes);
  std::vector<aiNode*> tuftNodes;
  for (std::size_t i = 0; i < mesh.tufts.size(); ++i) {
    const TuftRange& range = mesh.tufts[i];
    if (range.triangleCount == 0) continue;
    const Color& c = range.color;
    const auto key = std::make_tuple(int(c.r), int(c.g), int(c.b));
    auto found = materialOfColor.find(key);
    if (found == materialOfColor.end()) {
      const aiColor4D color = fileColor(c, format);
      materials.push_back(makeMaterial("hair " + hexColor(c), gltf ? white : color, color));
      found = materialOfColor.emplace(key, static_cast<unsigned>(materials.size() - 1)).first;
    }
    std::string name = "tuft " + std::to_string(range.tuftId);
    if (i < options.tuftNames.size() && !options.tuftNames[i].empty())
      name += " " + options.tuftNames[i];
    MeshPart part = splitPart(mesh, range, true);
    meshes.push_back(makeAiMesh(mesh, part, name, found->second, true, true, fileColor(c, format)));
    aiNode* node = makeNode(name, hair);
    setMeshes(node, {static_cast<unsigned>(meshes.size() - 1)});
    tuftNodes.push_back(node);
    if (headJoint)
      addFbxBones(meshes.back(), part, *rig, chainNodes.at(range.tuftId), headJoint, node);
    if (rig) parts.push_back({static_cast<int>(i), name, std::move(part.source)});
  }
  setChildren(hair, tuftNodes);

  if (options.head) {
    const HairMesh head = headAsHairMesh(*options.head);
    const aiColor4D skin = fileColor(kHeadColor, format);
    materials.push_back(makeMaterial("skin", skin, skin));
    MeshPart part = splitPart(head, head.tufts.front(), false);
    meshes.push_back(makeAiMesh(head, part, "head", static_cast<unsigned>(materials.size() - 1),
                                false, false, skin));
    if (rig) parts.push_back({-1, "head mesh", std::move(part.source)});
    if (headJoint) {
      // Under the `head` joint, which moves it: the frame, less the joint's translation.
      aiNode* node = makeNode("head mesh", headJoint);
      aiMatrix4x4 inverse = headJoint->mTransformation;
      inverse.Inverse();
      node->mTransformation = inverse * frame;
      setMeshes(node, {static_cast<unsigned>(meshes.size() - 1)});
      std::vector<aiNode*> children(headJoint->mChildren,
                                    headJoint->mChildren + headJoint->mNumChildren);
      delete[] headJoint->mChildren;
      children.push_back(node);
      setChildren(headJoint, children);
    } else {
      aiNode* node = makeNode("head", root);
      node->mTransformation = frame;
      setMeshes(node, {static_cast<unsigned>(meshes.size() - 1)});
      rootChildren.push_back(node);
    }
  }
  if (headJoint) rootChildren.push_back(headJoint);
  setChildren(root, rootChildren);
  if (materials.empty()) { // Assimp's writers expect at least one material
    materials.push_back(makeMaterial("hair", white, white));
  }
  attach();
  return scene;
}

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// The first `count` bytes of a file (fewer when it is shorter).
std::vector<std::uint8_t> readStart(const std::string& file, std::size_t count) {
  std::ifstream in(file, std::ios::binary);
  std::vector<char> bytes(count);
  in.read(bytes.data(), static_cast<std::streamsize>(count));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
}

// Runs Assimp's exporter into `file` (a temporary path). Its failure on a full disk is
// reported as the system would.
void exportScene(const aiScene& scene, SceneFormat format, const std::string& file,
                 const AtomicFile& out) {
  Assimp::Exporter exporter;
  if (exporter.Export(&scene, assimpFormatId(format), file) != aiReturn_SUCCESS) {
    // Assimp gives no text for what it caught itself (a failed allocation among them).
    const std::string text = exporter.GetErrorString();
    out.failShort(text.empty() ? std::string("the glTF writer failed") : text);
  }
}

// --- .glb and .fbx: one file each --------------------------------------------------------------

// What is added to a glTF Assimp wrote (the rig, gltf_rig.h): its JSON and its one buffer.
using GltfEdit = std::function<void(nlohmann::json& document, std::string& buffer)>;

std::uint32_t littleEndian32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
  return v;
}

void putLittleEndian32(std::string& bytes, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

// A GLB's JSON and BIN chunks, edited, as a new GLB (glTF 2.0, "GLB File Format
// Specification": the JSON padded with spaces, the BIN with zeros, to 4 bytes).
std::string editGlb(const std::string& glb, const GltfEdit& edit, const AtomicFile& file) {
  if (glb.size() < 20 || littleEndian32(glb, 16) != 0x4E4F534A)
    file.failShort("the GLB writer's output has no JSON chunk");
  const std::size_t jsonLength = littleEndian32(glb, 12);
  if (20 + jsonLength > glb.size()) file.failShort("the GLB writer's JSON chunk is cut short");
  nlohmann::json document = nlohmann::json::parse(glb.substr(20, jsonLength), nullptr, false);
  if (!document.is_object()) file.fail("the GLB writer's JSON chunk is not JSON");
  std::string buffer;
  const std::size_t binAt = 20 + jsonLength;
  if (binAt + 8 <= glb.size()) {
    const std::size_t binLength = littleEndian32(glb, binAt);
    if (littleEndian32(glb, binAt + 4) != 0x004E4942 || binAt + 8 + binLength > glb.size())
      file.failShort("the GLB writer's BIN chunk is cut short");
    std::size_t used = binLength;
    if (document.contains("buffers") && document["buffers"].is_array() &&
        !document["buffers"].empty())
      used = std::min<std::size_t>(used, document["buffers"][0].value("byteLength", used));
    buffer = glb.substr(binAt + 8, used);
  }
  edit(document, buffer);
  std::string json = document.dump();
  while (json.size() % 4 != 0) json.push_back(' ');
  while (buffer.size() % 4 != 0) buffer.push_back('\0');
  const std::size_t total = 12 + 8 + json.size() + (buffer.empty() ? 0 : 8 + buffer.size());
  if (total > 0xffffffffu) file.fail("the rigged GLB would be over 4 GiB");
  std::string out = "glTF";
  putLittleEndian32(out, 2);
  putLittleEndian32(out, static_cast<std::uint32_t>(total));
  putLittleEndian32(out, static_cast<std::uint32_t>(json.size()));
  putLittleEndian32(out, 0x4E4F534A);
  out += json;
  if (!buffer.empty()) {
    putLittleEndian32(out, static_cast<std::uint32_t>(buffer.size()));
    putLittleEndian32(out, 0x004E4942);
    out += buffer;
  }
  return out;
}

std::string readAll(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void writeGlb(const aiScene& scene, const std::string& path, const GltfEdit& edit) {
  AtomicFile file(path);
  exportScene(scene, SceneFormat::Glb, file.temporaryPath(), file);
  // The header claims the file's length (glTF 2.0, "GLB File Format Specification").
  const std::vector<std::uint8_t> b = readStart(file.temporaryPath(), 12);
  if (b.size() < 12 || std::string(b.begin(), b.begin() + 4) != "glTF")
    file.failShort("the GLB writer's output has no GLB header");
  const std::uint32_t length = std::uint32_t(b[8]) | std::uint32_t(b[9]) << 8 |
                               std::uint32_t(b[10]) << 16 | std::uint32_t(b[11]) << 24;
  if (edit) {
    const std::string glb = readAll(file.temporaryPath());
    if (glb.size() != length)
      file.failShort(std::to_string(glb.size()) + " of " + std::to_string(length) +
                     " bytes of the GLB were written");
    file.write(editGlb(glb, edit, file));
    file.commit();
    return;
  }
  file.commit(length);
}

// The FBX file's bytes, made by Assimp into memory and repaired, written to `file`'s
// temporary. Run in the child process of writeFbx: what it throws is reported there.
void exportFbxBytes(const aiScene& scene, const std::string& path, AtomicFile& file) {
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(&scene, assimpFormatId(SceneFormat::Fbx));
  if (!blob) file.fail(exporter.GetErrorString());
  const auto* data = static_cast<const std::uint8_t*>(blob->data);
  // Debian's Assimp 5.2.5 leaves out the null records of binary FBX (fbx_repair.h).
  const std::vector<std::uint8_t> repaired =
      detail::repairFbxNullRecords(std::vector<std::uint8_t>(data, data + blob->size), path);
  file.write(std::string_view(reinterpret_cast<const char*>(repaired.data()), repaired.size()));
}

// Assimp 5.2's FBX writer ends the program in two ways: an ai_assert on a stream position
// when its file cannot be written (a full disk), and std::terminate when an allocation fails
// inside it (a second std::bad_alloc from a destructor while the first unwinds: SIGABRT). So
// it writes into memory, and does so in a child process, which writes the bytes through the
// atomic writer, whose writes are checked: the program sees how the child ended and what it
// wrote, and only then commits. The child reports an error as one byte of its kind ('I' an
// InvalidInput, 'E' any other tuft::Error, 'R' a reason) and the message.
void writeFbx(const aiScene& scene, const std::string& path) {
  AtomicFile file(path);
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) file.fail(std::strerror(errno));
  const pid_t child = ::fork();
  if (child < 0) {
    const int error = errno;
    ::close(report[0]);
    ::close(report[1]);
    file.fail(std::strerror(error));
  }
  if (child == 0) {
    // Ended by std::terminate: without the default handler's lines on the terminal.
    std::set_terminate([] { std::abort(); });
    std::string message;
    try {
      exportFbxBytes(scene, path, file);
    } catch (const InvalidInput& e) {
      message = std::string("I") + e.what();
    } catch (const Error& e) {
      message = std::string("E") + e.what();
    } catch (const std::bad_alloc&) {
      message = "Rthe FBX writer ran out of memory";
    } catch (...) {
      message = "Rthe FBX writer failed";
    }
    for (std::size_t done = 0; done < message.size();) {
      const ssize_t n = ::write(report[1], message.data() + done, message.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    // No destructor, no atexit handler: the temporary file is the parent's to keep or remove.
    ::_exit(message.empty() ? 0 : 1);
  }
  ::close(report[1]);
  std::string message;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(report[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    message.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(report[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) {
    file.failShort(std::string("the FBX writer crashed (") + ::strsignal(WTERMSIG(status)) +
                   "), most likely out of memory");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !message.empty()) {
    const std::string text = message.empty() ? std::string() : message.substr(1);
    if (!message.empty() && message[0] == 'I') throw InvalidInput(text);
    if (!message.empty() && message[0] == 'E') throw IoError(text);
    file.failShort(text.empty() ? std::string("the FBX writer failed") : text);
  }
  file.commit();
}

// --- .gltf and its .bin (docs/interop.md, "File names") ----------------------------------------
//
// The .bin is named after its content, "<stem>.<16 hex digits>.bin", and committed before the
// .gltf that names it; the .bin the old .gltf named is removed last. At every moment the .gltf
// on disk names a .bin that is there and holds its buffer: before the .gltf's rename the old
// pair is untouched (the new .bin has another name, or the same name and the same bytes),
// after it the new pair is complete. A kill in between leaves at most an unnamed .bin.

// The name Assimp gives the buffer of a scene exported as kExportName: its stem with ".bin".
constexpr const char* kExportName = "scene.gltf";
constexpr const char* kExportBuffer = "scene.bin";

// FNV-1a, 64 bits, of a file: names the .bin by its content. A different file that happens to
// have the same hash gets another name (uniqueBinName), so this needs no cryptographic hash.
std::uint64_t contentHash(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::uint64_t hash = 14695981039346656037ull;
  std::vector<char> buffer(1 << 20);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const std::streamsize got = in.gcount();
    for (std::streamsize i = 0; i < got; ++i) {
      hash ^= static_cast<unsigned char>(buffer[static_cast<std::size_t>(i)]);
      hash *= 1099511628211ull;
    }
  }
  return hash;
}

bool sameContent(const std::string& a, const std::string& b) {
  std::error_code errorA, errorB;
  const std::uintmax_t sizeA = fs::file_size(a, errorA), sizeB = fs::file_size(b, errorB);
  if (errorA || errorB || sizeA != sizeB) return false;
  std::ifstream x(a, std::ios::binary), y(b, std::ios::binary);
  return std::equal(std::istreambuf_iterator<char>(x), std::istreambuf_iterator<char>(),
                    std::istreambuf_iterator<char>(y), std::istreambuf_iterator<char>());
}

// The stem in characters every reader takes in a URI as they are (RFC 3986's unreserved
// characters): readers that decode percent escapes and readers that do not find the same file.
// Cut to 231 bytes, so that "<stem>.<16 hex digits>-<k>.bin" fits in a file name (255 bytes)
// whatever the .gltf's own name.
std::string uriSafeStem(const std::string& stem) {
  std::string out = stem.substr(0, 231);
  for (char& c : out) {
    const bool unreserved = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                            (c >= '0' && c <= '9') || c == '-' || c == '.' || c == '_' || c == '~';
    if (!unreserved) c = '_';
  }
  return out;
}

// "<stem>.<hash>.bin" in `folder`, or "<stem>.<hash>-<k>.bin" when a file of that name holds
// other bytes.
std::string uniqueBinName(const fs::path& folder, const std::string& stem, const std::string& bin,
                          const AtomicFile& out) {
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(contentHash(bin)));
  for (int k = 1; k < 100; ++k) {
    const std::string name =
        stem + "." + hash + (k == 1 ? std::string() : "-" + std::to_string(k)) + ".bin";
    std::error_code ec;
    if (!fs::exists(folder / name, ec) || sameContent((folder / name).string(), bin)) return name;
  }
  out.fail("no free name for the .bin");
}

// The buffers an existing .gltf written by this program names: "<stem>.bin" (the name before
// buffers were named by content) or "<uri-safe stem>.<hash>[-<k>].bin", beside it. Any other
// file a .gltf names may belong to something else and is left alone.
std::vector<std::string> ownBuffersOf(const std::string& gltf, const std::string& stem) {
  std::error_code ec;
  if (!fs::is_regular_file(gltf, ec) || fs::file_size(gltf, ec) > (64u << 20)) return {};
  std::ifstream in(gltf, std::ios::binary);
  const nlohmann::json document = nlohmann::json::parse(in, nullptr, false);
  if (!document.is_object() || !document.contains("buffers") || !document["buffers"].is_array())
    return {};
  const std::regex own(
      std::regex_replace(uriSafeStem(stem), std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
      R"(\.[0-9a-f]{16}(-[0-9]+)?\.bin)");
  std::vector<std::string> names;
  for (const nlohmann::json& buffer : document["buffers"]) {
    if (!buffer.is_object() || !buffer.contains("uri") || !buffer["uri"].is_string()) continue;
    const std::string uri = buffer["uri"];
    if (uri == stem + ".bin" || std::regex_match(uri, own)) names.push_back(uri);
  }
  return names;
}

// Returns the name of the .bin beside it (empty for a scene without a buffer).
std::string writeGltf(const aiScene& scene, const std::string& path, const GltfEdit& edit) {
  AtomicFile gltf(path);
  const fs::path target(gltf.target());
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string stem = target.stem().string();

  // Assimp writes the .gltf and its .bin by their names: into a folder of its own.
  const TemporaryFolder work(path);
  const fs::path exported = fs::path(work.path()) / kExportName;
  const fs::path exportedBin = fs::path(work.path()) / kExportBuffer;
  exportScene(scene, SceneFormat::Gltf, exported.string(), gltf);
  std::string text = readAll(exported.string());
  nlohmann::json document = nlohmann::json::parse(text, nullptr, false);
  if (!document.is_object()) gltf.failShort("the glTF writer's output is not JSON");
  if (edit) {
    // The rig goes after the buffer Assimp wrote; the JSON is written anew (with Assimp's
    // "key": value spacing, which the uri replacement below relies on).
    std::error_code ec;
    std::string buffer;
    if (fs::exists(exportedBin, ec)) buffer = readAll(exportedBin.string());
    const std::size_t before = buffer.size();
    edit(document, buffer);
    if (buffer.size() != before) writeFileAtomically(exportedBin.string(), buffer);
    text = document.dump(2);
  }

  std::string binName;
  std::optional<std::uintmax_t> binSize;
  if (document.contains("buffers")) {
    const nlohmann::json& buffers = document["buffers"];
    if (!buffers.is_array() || buffers.size() != 1 || !buffers[0].is_object() ||
        buffers[0].value("uri", "") != kExportBuffer || !buffers[0].contains("byteLength") ||
        !buffers[0]["byteLength"].is_number_unsigned())
      gltf.fail("the glTF writer's buffers are not the one expected (" + buffers.dump() + ")");
    binSize = buffers[0]["byteLength"].get<std::uintmax_t>();
    // The .gltf claims the .bin's length.
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(exportedBin, ec);
    if (ec) gltf.failShort("the glTF writer wrote no .bin");
    if (size != *binSize)
      gltf.failShort(std::to_string(size) + " of " + std::to_string(*binSize) +
                     " bytes of the .bin were written");
    binName = uniqueBinName(folder, uriSafeStem(stem), exportedBin.string(), gltf);
    // Assimp's pretty writer puts the key, a colon and a space before the value; a quote in a
    // name or any other string is escaped, so this text is the uri and nothing else.
    const std::string from = std::string("\"uri\": \"") + kExportBuffer + "\"";
    const std::size_t at = text.find(from);
    if (at == std::string::npos || text.find(from, at + 1) != std::string::npos)
      gltf.fail("the glTF writer's buffer uri was not found");
    text.replace(at, from.size(), "\"uri\": \"" + binName + "\"");
  }

  const std::vector<std::string> oldBuffers = ownBuffersOf(gltf.target(), stem);
  bool binCreated = false; // a .bin of that name was not there: nothing else names it
  if (binSize) {
    AtomicFile bin((folder / binName).string());
    bin.setMode(gltf.mode()); // the pair is one export: a private .gltf has a private .bin
    std::error_code ec;
    binCreated = !fs::exists(bin.target(), ec);
    fs::rename(exportedBin, bin.temporaryPath(), ec);
    if (ec) bin.fail(ec.message());
    bin.commit(*binSize);
  }
  try {
    gltf.write(text);
    gltf.commit();
  } catch (...) {
    // Nothing left behind: the old .gltf names its own .bin, never this new one.
    std::error_code ec;
    if (binCreated) fs::remove(folder / binName, ec);
    throw;
  }
  // The new pair is in place: the old .bin is named by nothing this export wrote.
  for (const std::string& old : oldBuffers) {
    if (old == binName) continue;
    std::error_code ec;
    fs::remove(folder / old, ec);
  }
  return binName;
}

} // namespace

std::optional<SceneFormat> sceneFormatFor(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".gltf") return SceneFormat::Gltf;
  if (ext == ".glb") return SceneFormat::Glb;
  if (ext == ".fbx") return SceneFormat::Fbx;
  return std::nullopt;
}

std::size_t sceneVertexCount(const HairMesh& mesh) {
  std::size_t count = 0;
  for (const TuftRange& range : mesh.tufts) count += splitPart(mesh, range, true).source.size();
  return count;
}

std::vector<std::string> writeHairScene(const HairMesh& mesh, const std::string& path,
                                        SceneFormat format, const HairFileOptions& options) {
  validateHairMesh(mesh,
                   options.projectName.empty() ? "hair mesh" : options.projectName + ": hair mesh");
  requireTuftsCoverTriangles(mesh);
  if (options.rig) {
    if (options.rig->springBones && format == SceneFormat::Fbx) {
      throw InvalidInput(path + ": spring bones (VRMC_springBone) are a glTF extension; "
                                "write .gltf or .glb");
    }
    detail::validateSceneRig(mesh, *options.rig);
  }
  std::vector<detail::ScenePart> parts;
  std::unique_ptr<aiScene> scene = buildScene(mesh, format, options, parts);
  GltfEdit edit;
  if (options.rig && format != SceneFormat::Fbx) {
    edit = [&](nlohmann::json& document, std::string& buffer) {
      detail::addGltfRig(document, buffer, mesh, parts, *options.rig, options.projectName);
    };
  }

  switch (format) {
  case SceneFormat::Gltf: {
    const std::string bin = writeGltf(*scene, path, edit);
    if (bin.empty()) return {path};
    return {path, (fs::path(path).parent_path() / bin).string()};
  }
  case SceneFormat::Glb:
    writeGlb(*scene, path, edit);
    break;
  case SceneFormat::Fbx:
    writeFbx(*scene, path);
    break;
  }
  return {path};
}

} // namespace tuft::vtk
