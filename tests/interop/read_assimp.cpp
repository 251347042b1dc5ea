// Reads a mesh file with Assimp's importers (code this project did not write) and checks what
// came back: the numbers of points and triangles, every face a triangle, every number finite;
// for the scene formats also the node layout (one node per tuft, "head" when expected) and the
// texture coordinates (inside [0, 1], u reaching 1 on the seam copies).
//
//   tuft-interop-read FILE --points N --triangles N [--tufts N] [--head] [--join] [--rig gltf|fbx]
//
// --join merges the vertices a format stores per face corner (OBJ, FBX) back into shared ones
// (aiProcess_JoinIdenticalVertices): two vertices merge only when position, normal, texture
// coordinates and colour are all equal.
//
// --rig (docs/rig.md, "Export"): the file has a `head` joint node with one chain of joint nodes
// "tuft <id> joint <k>" per tuft under it (the head's mesh, with --head, is "head mesh"); each
// tuft's meshes have bones, each the node of a joint of that tuft, one bone per joint (the
// tail joint, past the tip, moves no vertex and may be left out), and every vertex's weights
// sum to 1. The rest pose, every vertex moved by its bones' node world transforms times their
// offset matrices, is where the unrigged file puts it: for fbx the mesh node's transform of
// the vertex, for gltf (whose skinned mesh nodes are roots, their transforms unused) the glTF
// frame (x, z, -y) / 100 of docs/interop.md.
//
// Prints what it read; exit status 0 when everything matches, 1 when something does not, 2
// for a bad command line or an unreadable file.

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

struct Expected {
  long points = -1;
  long triangles = -1;
  long tufts = -1;
  bool head = false;
  bool join = false;
  std::string rig; // "", "gltf" or "fbx"
};

bool finite(const aiVector3D& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Counts the nodes whose name starts with "tuft " and whether a node "head" exists. With a
// rig, the joint nodes are not tufts and the head's node is "head mesh".
void walk(const aiNode* node, long& tufts, bool& head, bool rig) {
  const std::string name = node->mName.C_Str();
  if (name.rfind("tuft ", 0) == 0 && (!rig || node->mNumMeshes > 0)) ++tufts;
  if (name == (rig ? "head mesh" : "head")) head = true;
  for (unsigned i = 0; i < node->mNumChildren; ++i) walk(node->mChildren[i], tufts, head, rig);
}

const aiNode* findNode(const aiNode* node, const std::string& name) {
  if (name == node->mName.C_Str()) return node;
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    if (const aiNode* found = findNode(node->mChildren[i], name)) return found;
  return nullptr;
}

aiMatrix4x4 worldOf(const aiNode* node) {
  aiMatrix4x4 world;
  for (; node; node = node->mParent) world = node->mTransformation * world;
  return world;
}

void tuftMeshNodes(const aiNode* node, std::vector<const aiNode*>& out) {
  if (std::string(node->mName.C_Str()).rfind("tuft ", 0) == 0 && node->mNumMeshes > 0)
    out.push_back(node);
  for (unsigned i = 0; i < node->mNumChildren; ++i) tuftMeshNodes(node->mChildren[i], out);
}

// The rig's checks (see the top of this file); prints what it found, returns the mismatches.
std::vector<std::string> checkRig(const aiScene* scene, const std::string& frame) {
  std::vector<std::string> problems;
  const aiNode* head = findNode(scene->mRootNode, "head");
  if (!head) return {"no joint node \"head\""};
  // The chains: joint k of tuft <id> is the child of joint k-1, joint 0 a child of head.
  const std::regex jointName(R"(tuft (-?[0-9]+) joint ([0-9]+))");
  std::map<std::string, std::vector<const aiNode*>> chains;
  std::vector<const aiNode*> stack{head};
  while (!stack.empty()) {
    const aiNode* node = stack.back();
    stack.pop_back();
    std::smatch m;
    const std::string name = node->mName.C_Str();
    if (std::regex_match(name, m, jointName)) {
      auto& chain = chains[m[1]];
      const std::size_t k = std::stoul(m[2]);
      if (chain.size() <= k) chain.resize(k + 1, nullptr);
      chain[k] = node;
      const aiNode* parent = node->mParent;
      const std::string expectedParent =
          k == 0 ? std::string("head")
                 : "tuft " + std::string(m[1]) + " joint " + std::to_string(k - 1);
      if (!parent || expectedParent != parent->mName.C_Str())
        problems.push_back(name + " is not a child of " + expectedParent);
    }
    for (unsigned i = 0; i < node->mNumChildren; ++i) stack.push_back(node->mChildren[i]);
  }
  std::vector<const aiNode*> meshNodes;
  tuftMeshNodes(scene->mRootNode, meshNodes);
  long bones = 0, joints = 0, vertices = 0;
  double worst = 0, size = 0, worstSum = 0;
  for (const aiNode* node : meshNodes) {
    std::smatch m;
    const std::string name = node->mName.C_Str();
    std::regex_search(name, m, std::regex(R"(^tuft (-?[0-9]+))"));
    const std::string id = m[1];
    const auto& chain = chains[id];
    joints += static_cast<long>(chain.size());
    if (chain.size() < 2 || std::count(chain.begin(), chain.end(), nullptr) != 0) {
      problems.push_back(name + ": its chain of joints is incomplete");
      continue;
    }
    const aiMatrix4x4 meshWorld = worldOf(node);
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
      std::set<std::size_t> weighted;
      std::vector<double> sums(mesh->mNumVertices, 0.0);
      std::vector<aiVector3D> posed(mesh->mNumVertices, aiVector3D(0, 0, 0));
      for (unsigned b = 0; b < mesh->mNumBones; ++b) {
        const aiBone* bone = mesh->mBones[b];
        std::smatch j;
        const std::string boneName = bone->mName.C_Str();
        if (!std::regex_match(boneName, j, jointName) || j[1] != id) {
          if (boneName != "head")
            problems.push_back(name + ": bone " + boneName + " of another tuft");
          continue;
        }
        const std::size_t k = std::stoul(j[2]);
        if (k >= chain.size()) {
          problems.push_back(name + ": bone " + boneName + " has no node");
          continue;
        }
        const aiMatrix4x4 skin = worldOf(chain[k]) * bone->mOffsetMatrix;
        bool any = false;
        for (unsigned w = 0; w < bone->mNumWeights; ++w) {
          const aiVertexWeight& vw = bone->mWeights[w];
          if (vw.mVertexId >= mesh->mNumVertices || vw.mWeight == 0) continue;
          any = true;
          sums[vw.mVertexId] += vw.mWeight;
          posed[vw.mVertexId] += vw.mWeight * (skin * mesh->mVertices[vw.mVertexId]);
        }
        if (any) {
          if (!weighted.insert(k).second) problems.push_back(name + ": two bones for " + boneName);
        }
      }
      bones += static_cast<long>(weighted.size());
      // One bone per joint; the tail joint (the last) moves no vertex.
      for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
        if (!weighted.count(k))
          problems.push_back(name + ": no bone with weights for joint " + std::to_string(k));
      }
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        const aiVector3D& p = mesh->mVertices[v];
        const aiVector3D rest =
            frame == "gltf" ? aiVector3D(p.x, p.z, -p.y) * ai_real(0.01) : meshWorld * p;
        worst = std::max(worst, double((posed[v] - rest).Length()));
        size = std::max(size, double(rest.Length()));
        worstSum = std::max(worstSum, std::abs(sums[v] - 1.0));
      }
      vertices += mesh->mNumVertices;
    }
  }
  std::cout << "  rig: " << chains.size() << " chains, " << joints << " joints, " << bones
            << " bones with weights over " << vertices << " vertices; weight sums within "
            << worstSum << " of 1; rest pose within " << worst << " of the unrigged one\n";
  if (chains.size() != meshNodes.size())
    problems.push_back(std::to_string(chains.size()) + " chains for " +
                       std::to_string(meshNodes.size()) + " tuft meshes");
  if (worstSum > 1e-5) problems.push_back("weights that do not sum to 1");
  // Float positions of the size of a head: a few ulps.
  if (!(worst <= 1e-6 * std::max(size, 1e-3))) problems.push_back("the rest pose moved the hair");
  if (bones == 0) problems.push_back("no bones");
  return problems;
}

int usage() {
  std::cerr << "usage: tuft-interop-read FILE --points N --triangles N [--tufts N] [--head] "
               "[--join] [--rig gltf|fbx]\n";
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
    else if (arg == "--rig" && i + 1 < argc &&
             (std::string(argv[i + 1]) == "gltf" || std::string(argv[i + 1]) == "fbx"))
      expected.rig = argv[++i];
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
  walk(scene->mRootNode, tuftNodes, headNode, !expected.rig.empty());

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
  if (!expected.rig.empty()) {
    for (const std::string& problem : checkRig(scene, expected.rig)) fail(problem);
  }
  return status;
}
