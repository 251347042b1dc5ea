//! \file fuzz_head_structure.cpp
//! Structure-aware fuzz target of the OBJ and PLY head readers (docs/reliability.md,
//! "Fuzzing"): the input bytes are not the file but the choices that build one, a head of a
//! few vertices far from the origin or not, written as OBJ (positive and negative indices, with
//! and without texture and normal indices) or as PLY (ASCII, little or big endian; float or
//! double coordinates; any count and index type; properties and elements a head does not use),
//! then left whole, cut inside its data, given an index past its vertices, or given one wrong
//! byte. The readers are checked against what was written: a whole file must be read as the
//! exact values it holds (a float file's floats, a double file's doubles) and its triangles in
//! their order; a cut PLY and an index out of range must be refused with a tuft::Error; any
//! file must be read or refused without a crash.

#include "fuzz_check.h"

#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/vtk/head_io.h"

#include <glm/geometric.hpp>

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using tuft::fuzz::check;

// The input, read as a stream of choices; past its end every choice is 0 (the first option).
class Choices {
public:
  Choices(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint32_t word() {
    std::uint32_t w = 0;
    for (int i = 0; i < 4; ++i) w = w << 8 | byte();
    return w;
  }

private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

// A PLY scalar type: its name, its size, whether it is an integer of a sign.
struct Type {
  const char* name;
  int size;
  bool isFloat;
};
constexpr Type kIntegers[] = {{"uchar", 1, false}, {"char", 1, false},  {"ushort", 2, false},
                              {"short", 2, false}, {"uint", 4, false},  {"int", 4, false},
                              {"uint8", 1, false}, {"int32", 4, false}, {"uint16", 2, false}};

std::string exact(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string binary(double value, const Type& type, bool bigEndian) {
  std::uint64_t bits = 0;
  if (type.isFloat && type.size == 4) {
    const float f = static_cast<float>(value);
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    bits = u;
  } else if (type.isFloat) {
    std::memcpy(&bits, &value, 8);
  } else {
    bits = static_cast<std::uint64_t>(static_cast<std::int64_t>(value));
  }
  std::string out(static_cast<std::size_t>(type.size), '\0');
  for (int k = 0; k < type.size; ++k)
    out[static_cast<std::size_t>(bigEndian ? type.size - 1 - k : k)] =
        static_cast<char>(bits >> (8 * k) & 0xff);
  return out;
}

const std::string& inputPath(const char* extension) {
  static std::string paths[2];
  std::string& path = paths[std::string(extension) == ".obj" ? 0 : 1];
  if (path.empty()) {
    std::error_code error;
    std::filesystem::path folder = std::filesystem::temp_directory_path(error);
    if (error) folder = "/tmp";
    path = (folder / ("tuft-fuzz-structure-" + std::to_string(::getpid()) + extension)).string();
  }
  return path;
}

struct RemoveAtExit {
  ~RemoveAtExit() {
    std::remove(inputPath(".obj").c_str());
    std::remove(inputPath(".ply").c_str());
  }
} removeAtExit;

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Choices c(data, size);
  const int format = c.byte() % 4; // OBJ, PLY ascii, PLY little endian, PLY big endian
  const bool obj = format == 0;
  const bool ascii = format == 1;
  const bool bigEndian = format == 3;
  const Type coordinate = c.byte() % 2 ? Type{"double", 8, true} : Type{"float", 4, true};
  const Type countType = kIntegers[c.byte() % std::size(kIntegers)];
  const Type indexType = kIntegers[c.byte() % std::size(kIntegers)];

  // The head: vertices at an offset inside the coordinate range, each a small integer over a
  // power of two, so that every value is exact as a double; a float file holds their floats.
  constexpr double kOffsets[] = {0.0, 1e5, 1e8, -9.9e8};
  const double offset = kOffsets[c.byte() % 4];
  const std::size_t vertexCount = 3 + c.byte() % 22;
  std::vector<tuft::Vec3> vertices(vertexCount);
  for (tuft::Vec3& v : vertices)
    for (int axis = 0; axis < 3; ++axis) {
      const auto step = static_cast<std::int16_t>(c.byte() << 8 | c.byte());
      v[axis] = offset + std::ldexp(static_cast<double>(step), -(c.byte() % 24));
      // A volatile float: GCC 12's vectorizer drops the rounding to float and back here.
      const volatile float asFloat = static_cast<float>(v[axis]);
      if (!obj && coordinate.size == 4) v[axis] = asFloat;
    }
  const std::size_t faceCount = 1 + c.byte() % 24;
  std::vector<std::vector<std::uint32_t>> faces(faceCount);
  bool polygons = false;
  for (auto& face : faces) {
    const std::size_t corners = c.byte() % 8 == 0 ? 4 + c.byte() % 3 : 3;
    polygons = polygons || corners > 3;
    for (std::size_t k = 0; k < corners; ++k)
      face.push_back(static_cast<std::uint32_t>(c.byte() % vertexCount));
  }
  // Whether some triangle has an area, as validateHead judges it (head.cpp: a cross product
  // not zero, in the double precision the reader keeps): a head of none is refused.
  bool anyArea = false;
  for (const auto& face : faces) {
    const tuft::Vec3& a = vertices[face[0]];
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      anyArea = anyArea ||
                glm::cross(vertices[face[k]] - a, vertices[face[k + 1]] - a) != tuft::Vec3(0.0);
  }
  const int extras = c.byte(); // bits: which unused properties and elements the file has

  // The mutation: 0 none, 1 a cut inside the data, 2 an index past the vertices, 3 a wrong byte.
  const int mutation = c.byte() % 4;
  const std::uint32_t where = c.word();
  const std::size_t badFace = where % faceCount;
  const std::uint32_t badIndex = static_cast<std::uint32_t>(vertexCount + c.byte() % 50);
  if (mutation == 2) faces[badFace][0] = badIndex;

  std::string text;
  std::size_t dataStart = 0;
  if (obj) {
    if (extras & 1) text += "# a head\nvt 0.5 0.5\nvn 0 0 1\ng head\n";
    for (const tuft::Vec3& v : vertices)
      text += "v " + exact(v.x) + " " + exact(v.y) + " " + exact(v.z) + "\n";
    for (const auto& face : faces) {
      text += "f";
      for (std::uint32_t index : face) {
        const int form = c.byte() % 4;
        // Negative indices count back from the line: all vertices come before the faces. The
        // index past the vertices is past them either way (before the first, or after the
        // last).
        const auto i = static_cast<long long>(index);
        const auto n = static_cast<long long>(vertexCount);
        const long long written = form != 1 ? i + 1 : i < n ? i - n : -(i + 1);
        text += " " + std::to_string(written);
        if ((extras & 1) && form == 2) text += "/1/1";
        if ((extras & 1) && form == 3) text += "//1";
      }
      text += "\n";
    }
  } else {
    text = std::string("ply\nformat ") +
           (ascii       ? "ascii"
            : bigEndian ? "binary_big_endian"
                        : "binary_little_endian") +
           " 1.0\n";
    text += "element vertex " + std::to_string(vertexCount) + "\n";
    if (extras & 1) text += "property uchar red\n";
    for (const char* axis : {"x", "y", "z"})
      text += std::string("property ") + coordinate.name + " " + axis + "\n";
    if (extras & 2) text += "property float nx\n";
    text += "element face " + std::to_string(faceCount) + "\n";
    text +=
        std::string("property list ") + countType.name + " " + indexType.name + " vertex_indices\n";
    if (extras & 4) text += "property list uchar float texcoord\n";
    if (extras & 8) text += "element edge 1\nproperty int vertex1\nproperty int vertex2\n";
    text += "end_header\n";
    dataStart = text.size();
    const auto value = [&](double v, const Type& type) {
      if (!ascii) return binary(v, type, bigEndian);
      return (type.isFloat ? exact(v) : std::to_string(static_cast<long long>(v))) + " ";
    };
    const auto endLine = [&] {
      if (ascii) text.back() = '\n';
    };
    const Type uchar{"uchar", 1, false}, floatType{"float", 4, true}, intType{"int", 4, false};
    for (const tuft::Vec3& v : vertices) {
      if (extras & 1) text += value(7, uchar);
      for (int axis = 0; axis < 3; ++axis) text += value(v[axis], coordinate);
      if (extras & 2) text += value(0.25, floatType);
      endLine();
    }
    for (const auto& face : faces) {
      text += value(static_cast<double>(face.size()), countType);
      for (std::uint32_t index : face) text += value(index, indexType);
      if (extras & 4) text += value(2, uchar) + value(0.5, floatType) + value(0.75, floatType);
      endLine();
    }
    if (extras & 8) {
      text += value(0, intType) + value(1, intType);
      endLine();
    }
  }
  if (mutation == 1 && text.size() > dataStart + 1)
    text.resize(dataStart + where % (text.size() - dataStart - 1));
  if (mutation == 3) text[where % text.size()] = static_cast<char>(c.byte());

  const std::string& path = inputPath(obj ? ".obj" : ".ply");
  {
    std::FILE* file = std::fopen(path.c_str(), "wb");
    check(file != nullptr, "the input can be written to a temporary file");
    const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
    check(std::fclose(file) == 0 && written, "the input can be written to a temporary file");
  }

  tuft::HeadMesh head;
  try {
    head = tuft::vtk::readHeadFile(path);
  } catch (const tuft::Error&) {
    // A whole file of triangles is a head, unless every triangle has no area (a head that is
    // refused as degenerate); of polygons, the ear cut may find none in a degenerate one
    // (then the file has no triangles and is refused).
    check(mutation != 0 || polygons || !anyArea, "a whole file of triangles is read");
    return 0;
  }
  check(mutation != 2, "an index past the vertices is refused");
  check(mutation != 1 || obj, "a PLY cut inside its data is refused");
  for (const auto& t : head.triangles)
    for (std::uint32_t index : t) check(index < head.vertices.size(), "indices name vertices");
  if (mutation != 0) return 0;
  check(head.vertices == vertices, "the vertices are the file's values, exactly");
  if (!polygons) {
    check(head.triangles.size() == faces.size(), "one triangle a face");
    for (std::size_t f = 0; f < faces.size(); ++f)
      check(head.triangles[f] ==
                std::array<std::uint32_t, 3>{faces[f][0], faces[f][1], faces[f][2]},
            "the triangles are the file's, in its order");
  }
  return 0;
}
