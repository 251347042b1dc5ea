//! tuft_compare_heads COMMITTED_DIR MADE_DIR NAME: exits 0 when MADE_DIR/NAME.ply has the
//! vertex and triangle counts of COMMITTED_DIR/NAME.ply and bounds within 1e-6, and the two
//! NAME.json hold the same metadata; else says what differs and how to remake the files.

#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/vtk/head_io.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iostream>

namespace {

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw tuft::InvalidInput(path + ": no such file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw tuft::InvalidInput(path + ": not valid JSON: " + e.what());
  }
}

} // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: tuft_compare_heads COMMITTED_DIR MADE_DIR NAME\n";
    return 2;
  }
  const std::string committedDir = argv[1], madeDir = argv[2], name = argv[3];
  const std::string committedPly = committedDir + "/" + name + ".ply";
  try {
    const tuft::HeadMesh committed = tuft::vtk::readHeadFile(committedPly);
    const tuft::HeadMesh made = tuft::vtk::readHeadFile(madeDir + "/" + name + ".ply");
    std::vector<std::string> problems;
    if (committed.vertices.size() != made.vertices.size())
      problems.push_back("vertices: committed " + std::to_string(committed.vertices.size()) +
                         ", made " + std::to_string(made.vertices.size()));
    if (committed.triangles.size() != made.triangles.size())
      problems.push_back("triangles: committed " + std::to_string(committed.triangles.size()) +
                         ", made " + std::to_string(made.triangles.size()));
    const tuft::Bounds a = tuft::headBounds(committed), b = tuft::headBounds(made);
    for (int i = 0; i < 3; ++i) {
      if (std::abs(a.min[i] - b.min[i]) > 1e-6 || std::abs(a.max[i] - b.max[i]) > 1e-6)
        problems.push_back("bounds along axis " + std::to_string(i) + ": committed [" +
                           std::to_string(a.min[i]) + ", " + std::to_string(a.max[i]) +
                           "], made [" + std::to_string(b.min[i]) + ", " +
                           std::to_string(b.max[i]) + "]");
    }
    const nlohmann::json committedMeta = readJson(committedDir + "/" + name + ".json");
    const nlohmann::json madeMeta = readJson(madeDir + "/" + name + ".json");
    if (committedMeta != madeMeta) problems.push_back("the .json metadata differs");
    if (problems.empty()) {
      std::cout << committedPly << " is what tuft-make-head makes: " << made.vertices.size()
                << " vertices, " << made.triangles.size() << " triangles\n";
      return 0;
    }
    std::cerr << committedPly << " is not what tuft-make-head makes now:\n";
    for (const std::string& p : problems) std::cerr << "  " << p << "\n";
    std::cerr << "Remake it with `tuft-make-head data/heads` (see data/heads/README.md), look at "
                 "it, and commit both files.\n";
    return 1;
  } catch (const tuft::Error& e) {
    std::cerr << "tuft_compare_heads: " << e.what() << "\n";
    return 1;
  }
}
