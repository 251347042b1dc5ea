#include "tuft/vtk/scene_export.h"

#include "fbx_repair.h"
#include "tuft/error.h"
#include "tuft/vtk/polydata.h"

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <stdlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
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

std::unique_ptr<aiScene> buildScene(const HairMesh& mesh, SceneFormat format,
                                    const HairFileOptions& options) {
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
    meshes.push_back(makeAiMesh(mesh, splitPart(mesh, range, true), name, found->second, true, true,
                                fileColor(c, format)));
    aiNode* node = makeNode(name, hair);
    setMeshes(node, {static_cast<unsigned>(meshes.size() - 1)});
    tuftNodes.push_back(node);
  }
  setChildren(hair, tuftNodes);

  if (options.head) {
    const HairMesh head = headAsHairMesh(*options.head);
    const aiColor4D skin = fileColor(kHeadColor, format);
    materials.push_back(makeMaterial("skin", skin, skin));
    meshes.push_back(makeAiMesh(head, splitPart(head, head.tufts.front(), false), "head",
                                static_cast<unsigned>(materials.size() - 1), false, false, skin));
    aiNode* node = makeNode("head", root);
    node->mTransformation = frame;
    setMeshes(node, {static_cast<unsigned>(meshes.size() - 1)});
    rootChildren.push_back(node);
  }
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

// Removes the temporary folder however the export ends.
struct TemporaryFolder {
  fs::path path;
  ~TemporaryFolder() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

// Debian's Assimp 5.2.5 leaves out the null records of binary FBX (fbx_repair.h).
void repairFbxFile(const fs::path& file, const std::string& target) {
  std::vector<std::uint8_t> bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (!in && !in.eof()) throw IoError("cannot write " + target + ": cannot read back the FBX");
  }
  const std::vector<std::uint8_t> repaired = detail::repairFbxNullRecords(bytes, target);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(repaired.data()), std::streamsize(repaired.size()));
  out.close();
  if (!out) throw IoError("cannot write " + target + ": " + std::strerror(errno));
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

void writeHairScene(const HairMesh& mesh, const std::string& path, SceneFormat format,
                    const HairFileOptions& options) {
  validateHairMesh(mesh,
                   options.projectName.empty() ? "hair mesh" : options.projectName + ": hair mesh");
  requireTuftsCoverTriangles(mesh);
  std::unique_ptr<aiScene> scene = buildScene(mesh, format, options);

  const fs::path target(path);
  if (target.filename().empty()) throw IoError("cannot write " + path + ": not a file name");
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) {
    throw IoError("cannot write " + path + ": folder " + folder.string() + " does not exist");
  }
  // A hidden folder beside the target (one file system, so the renames are atomic), named
  // like writeFileAtomically's temporary files.
  std::string pattern = (folder / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
  if (!::mkdtemp(pattern.data())) {
    throw IoError("cannot write " + path + ": " + std::string(std::strerror(errno)));
  }
  TemporaryFolder temporary{pattern};
  const fs::path inner = temporary.path / target.filename();

  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), assimpFormatId(format), inner.string()) != aiReturn_SUCCESS) {
    throw IoError("cannot write " + path + ": " + exporter.GetErrorString());
  }
  if (!fs::is_regular_file(inner, ec) || fs::file_size(inner, ec) == 0) {
    throw IoError("cannot write " + path + ": nothing was written");
  }
  if (format == SceneFormat::Fbx) repairFbxFile(inner, path);
  // Companion files (a .gltf's .bin) first, so that the main file never names a missing one.
  std::vector<fs::path> companions;
  for (const fs::directory_entry& entry : fs::directory_iterator(temporary.path)) {
    if (entry.path() != inner) companions.push_back(entry.path());
  }
  for (const fs::path& file : companions) {
    fs::rename(file, folder / file.filename(), ec);
    if (ec)
      throw IoError("cannot write " + (folder / file.filename()).string() + ": " + ec.message());
  }
  fs::rename(inner, target, ec);
  if (ec) throw IoError("cannot write " + path + ": " + ec.message());
}

} // namespace tuft::vtk
