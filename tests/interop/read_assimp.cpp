// Reads a mesh file with Assimp's importers (code this project did not write) and checks what
// came back: the numbers of points and triangles, every face a triangle, every number finite;
// for the scene formats also the node layout (one node per tuft, "head" when expected) and the
// texture coordinates (inside [0, 1], u reaching 1 on the seam copies).
//
//   tuft-interop-read FILE --points N --triangles N [--tufts N] [--head] [--join]
//
// --join merges the vertices a format stores per face corner (OBJ, FBX) back into shared ones
// (aiProcess_JoinIdenticalVertices): two vertices merge only when position, normal, texture
// coordinates and colour are all equal. Prints what it read; exit status 0 when everything
// matches, 1 when something does not, 2 for a bad command line or an unreadable file.

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace {

struct Expected {
  long points = -1;
  long triangles = -1;
  long tufts = -1;
  bool head = false;
  bool join = false;
};

bool finite(const aiVector3D& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Counts the nodes whose name starts with "tuft " and whether a node "head" exists.
void walk(const aiNode* node, long& tufts, bool& head) {
  const std::string name = node->mName.C_Str();
  if (name.rfind("tuft ", 0) == 0) ++tufts;
  if (name == "head") head = true;
  for (unsigned i = 0; i < node->mNumChildren; ++i) walk(node->mChildren[i], tufts, head);
}

int usage() {
  std::cerr << "usage: tuft-interop-read FILE --points N --triangles N [--tufts N] [--head] "
               "[--join]\n";
  return 2;
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string file = argv[1];
  Expected expected;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> long {
      if (i + 1 >= argc) std::exit(usage());
      return std::atol(argv[++i]);
    };
    if (arg == "--points")
      expected.points = value();
    else if (arg == "--triangles")
      expected.triangles = value();
    else if (arg == "--tufts")
      expected.tufts = value();
    else if (arg == "--head")
      expected.head = true;
    else if (arg == "--join")
      expected.join = true;
    else
      return usage();
  }

  Assimp::Importer importer;
  unsigned flags = aiProcess_ValidateDataStructure;
  if (expected.join) flags |= aiProcess_JoinIdenticalVertices;
  const aiScene* scene = importer.ReadFile(file, flags);
  if (!scene) {
    std::cerr << file << ": Assimp cannot read it: " << importer.GetErrorString() << "\n";
    return 2;
  }

  long points = 0, triangles = 0, other = 0, notFinite = 0, uvOutside = 0;
  float maxU = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    points += mesh->mNumVertices;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      if (mesh->mFaces[f].mNumIndices == 3)
        ++triangles;
      else
        ++other;
    }
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      if (!finite(mesh->mVertices[v])) ++notFinite;
      if (mesh->mNormals && !finite(mesh->mNormals[v])) ++notFinite;
      if (mesh->mTextureCoords[0]) {
        const aiVector3D& uv = mesh->mTextureCoords[0][v];
        if (!finite(uv)) ++notFinite;
        if (uv.x < -1e-6f || uv.x > 1 + 1e-6f || uv.y < -1e-6f || uv.y > 1 + 1e-6f) ++uvOutside;
        maxU = std::max(maxU, uv.x);
      }
      if (mesh->mColors[0]) {
        const aiColor4D& c = mesh->mColors[0][v];
        if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b)) ++notFinite;
      }
    }
  }
  long tuftNodes = 0;
  bool headNode = false;
  walk(scene->mRootNode, tuftNodes, headNode);

  std::cout << file << ": " << scene->mNumMeshes << " meshes, " << points << " points, "
            << triangles << " triangles, " << tuftNodes << " tuft nodes"
            << (headNode ? ", a head node" : "") << ", " << scene->mNumMaterials << " materials\n";
  int status = 0;
  auto fail = [&](const std::string& what) {
    std::cout << "  MISMATCH: " << what << "\n";
    status = 1;
  };
  if (expected.points >= 0 && points != expected.points)
    fail(std::to_string(points) + " points, expected " + std::to_string(expected.points));
  if (expected.triangles >= 0 && triangles != expected.triangles)
    fail(std::to_string(triangles) + " triangles, expected " + std::to_string(expected.triangles));
  if (other != 0) fail(std::to_string(other) + " faces that are not triangles");
  if (notFinite != 0) fail(std::to_string(notFinite) + " vertices with a value that is not finite");
  if (uvOutside != 0) fail(std::to_string(uvOutside) + " texture coordinates outside [0, 1]");
  if (expected.tufts >= 0) {
    if (tuftNodes != expected.tufts)
      fail(std::to_string(tuftNodes) + " tuft nodes, expected " + std::to_string(expected.tufts));
    // The seam copies carry u = 1: without them u would stop at (sides - 1) / sides.
    if (std::abs(maxU - 1.0f) > 1e-6f) fail("largest u is " + std::to_string(maxU) + ", not 1");
  }
  if (expected.head != headNode)
    fail(expected.head ? "no node \"head\"" : "a node \"head\" that was not asked for");
  return status;
}
