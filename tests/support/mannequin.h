#pragma once
//! \file mannequin.h
//! The bundled heads (data/heads/*.ply: binary little-endian, float x y z, faces as a uchar
//! count and int indices; the mannequin's H at the origin, data/heads/mannequin.json), read
//! without VTK, for the core's tests that need the real head.

#include "tuft/error.h"
#include "tuft/head.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace tuft::test {

//! A bundled head's PLY file as tuft-make-head writes it (binary little-endian, float x y z,
//! faces as a uchar count and int indices), named after its path, its H left unset; InvalidInput
//! for a missing, broken or other file.
inline HeadMesh readBundledHeadPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(path + ": cannot open");
  std::string line;
  std::size_t vertices = 0, faces = 0;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream words(line);
    std::string a, b;
    std::size_t n = 0;
    words >> a >> b;
    if (a == "format" && b != "binary_little_endian")
      throw InvalidInput(path + ": not binary little-endian");
    words >> n;
    if (a == "element" && b == "vertex") vertices = n;
    if (a == "element" && b == "face") faces = n;
  }
  HeadMesh mesh;
  mesh.name = path;
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  std::size_t at = 0;
  const auto take = [&](void* out, std::size_t size) {
    if (at + size > bytes.size()) throw InvalidInput(path + ": truncated");
    std::memcpy(out, bytes.data() + at, size);
    at += size;
  };
  for (std::size_t i = 0; i < vertices; ++i) {
    float xyz[3];
    take(xyz, sizeof xyz);
    mesh.vertices.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  for (std::size_t i = 0; i < faces; ++i) {
    std::uint8_t n = 0;
    take(&n, 1);
    if (n != 3) throw InvalidInput(path + ": a face is not a triangle");
    std::int32_t idx[3];
    take(idx, sizeof idx);
    mesh.triangles.push_back({std::uint32_t(idx[0]), std::uint32_t(idx[1]), std::uint32_t(idx[2])});
  }
  return mesh;
}

//! The mannequin as a mesh, H at the origin (mannequin.json); InvalidInput for a missing or
//! broken file.
inline HeadMesh readMannequinHead() {
  HeadMesh mesh = readBundledHeadPly(std::string(TUFT_TEST_DATA_DIR) + "/heads/mannequin.ply");
  mesh.name = "mannequin";
  mesh.center = Vec3(0.0);
  return mesh;
}

//! The mannequin's surface, built once.
inline const HeadSurface& mannequinSurface() {
  static const HeadSurface surface(readMannequinHead());
  return surface;
}

} // namespace tuft::test
