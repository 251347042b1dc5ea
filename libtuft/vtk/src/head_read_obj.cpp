#include "head_check.h"

#include "tuft/error.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace tuft::vtk::detail {

// An OBJ head, read in double precision (VTK 9.1's vtkOBJReader read float points, so that a
// head far from the origin became planar). Every v, vt and vn line must hold numbers, and every
// index of every f, l and p line must name one of them (negative indices count back from the
// line, as OBJ says): vtkOBJReader did not check the texture-coordinate and normal indices,
// and wrote past its arrays on one out of range, so such files were refused before it read
// them, and still are, with the same messages.
//
// The file is read twice, a line at a time, rather than kept as lines: a file of 60 million
// empty lines would be 2 GB of strings. The first pass counts, so that the limits are checked
// and the vertices allocated once, before the second reads them.
tuft::HeadMesh readObj(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::size_t total[3] = {0, 0, 0}; // v, vt, vn in the whole file
  std::size_t faces = 0;            // f lines
  // The first word of a line, without a stream (a stream a line costs seconds on a file of
  // millions of empty lines).
  const auto keywordOf = [](const std::string& text) {
    std::size_t start = 0;
    while (start < text.size() && std::isspace(static_cast<unsigned char>(text[start]))) ++start;
    std::size_t end = start;
    while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end]))) ++end;
    return text.substr(start, end - start);
  };
  for (std::string line; std::getline(in, line);) {
    const std::string keyword = keywordOf(line);
    if (keyword == "v")
      ++total[0];
    else if (keyword == "vt")
      ++total[1];
    else if (keyword == "vn")
      ++total[2];
    else if (keyword == "f")
      ++faces;
  }
  // Counted before any of them is read (or allocated for).
  for (const auto& [count, what] :
       {std::pair{total[0], "vertices (v lines)"}, std::pair{faces, "faces (f lines)"}})
    if (static_cast<double>(count) > kMaxHeadElements)
      throw InvalidInput(path + ": " + std::to_string(count) + " " + what +
                         ", more than a head may have (" +
                         std::to_string(static_cast<long long>(kMaxHeadElements)) + ")");
  const auto fail = [&](std::size_t number, const std::string& reason) {
    throw InvalidInput(path + ": line " + std::to_string(number + 1) + ": " + reason);
  };
  // Words from the file in messages: printable and short (a line can be megabytes long).
  const auto quote = [](const std::string& word) {
    std::string out = word.substr(0, 40);
    for (char& c : out)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
    return "\"" + out + (word.size() > 40 ? "...\"" : "\"");
  };
  tuft::HeadMesh head;
  head.name = path;
  head.vertices.reserve(total[0]);
  head.triangles.reserve(faces);
  PolygonTriangulator triangulator;
  // A polygon naming a vertex of a later line is cut once every vertex is read; it is put back
  // in its place among the triangles then (`at`), so that the order is the file's.
  struct LaterPolygon {
    std::size_t at;
    std::vector<std::uint32_t> corners;
  };
  std::vector<LaterPolygon> later;
  std::vector<std::uint32_t> corners;
  // The first f line of fewer than 3 corners: refused once the whole file is checked, in the
  // words vtkOBJReader used for it, so that a file refused before is refused as it was.
  std::size_t shortFaceLine = 0;
  std::size_t sofar[3] = {0, 0, 0};
  in.clear();
  in.seekg(0);
  std::string line;
  for (std::size_t n = 0; std::getline(in, line); ++n) {
    // Readers split words and read numbers in their own ways (strtol skips any white space, so
    // "1/\v2" gave vtkOBJReader a texture index): a line with control characters could be read
    // differently elsewhere than here, so none is accepted outside comments.
    if (line.rfind('#', 0) != 0)
      for (char c : line)
        if ((static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r') || c == 0x7f)
          fail(n, "control character in the line");
    const std::string keyword = keywordOf(line);
    if (keyword != "v" && keyword != "vt" && keyword != "vn" && keyword != "f" && keyword != "l" &&
        keyword != "p")
      continue;
    std::istringstream words(line);
    words >> std::ws;
    words.ignore(static_cast<std::streamsize>(keyword.size()));
    const int kind = keyword == "v" ? 0 : keyword == "vt" ? 1 : keyword == "vn" ? 2 : -1;
    if (kind >= 0) {
      const int needed = kind == 1 ? 1 : 3;
      double values[3] = {0.0, 0.0, 0.0};
      for (int k = 0; k < needed; ++k) {
        std::string word;
        words >> word;
        char* end = nullptr;
        const double value = std::strtod(word.c_str(), &end);
        // Not a number and infinities are refused (vtkOBJReader read "nan" and "inf" as 0, so
        // that a vertex that is not a number silently moved to the origin).
        if (word.empty() || *end != '\0')
          fail(n, "\"" + keyword + "\" needs " + std::to_string(needed) + " numbers");
        if (!std::isfinite(value))
          fail(n, "\"" + keyword + "\": " + quote(word) + " is not a finite number");
        values[k] = value;
      }
      if (kind == 0) head.vertices.emplace_back(values[0], values[1], values[2]);
      ++sofar[kind];
      continue;
    }
    if (keyword != "f" && keyword != "l" && keyword != "p") continue;
    corners.clear();
    for (std::string corner; words >> corner;) {
      // The forms are v, v/vt, v//vn and v/vt/vn.
      std::vector<std::string> parts(1);
      for (char c : corner) {
        if (c == '/')
          parts.emplace_back();
        else
          parts.back() += c;
      }
      const bool wellFormed = parts.size() <= 3 && !parts[0].empty() &&
                              !(parts.size() == 2 && parts[1].empty()) &&
                              !(parts.size() == 3 && parts[2].empty());
      if (!wellFormed) fail(n, "bad index " + quote(corner));
      for (std::size_t part = 0; part < parts.size(); ++part) {
        const std::string& text = parts[part];
        if (text.empty()) continue; // the vt of v//vn
        char* end = nullptr;
        errno = 0;
        const long long index = std::strtoll(text.c_str(), &end, 10);
        // Out of range, strtoll gives its limits: refused (and -LLONG_MIN is not a number).
        if (*end != '\0' || index == 0 || errno == ERANGE ||
            !(std::isdigit(static_cast<unsigned char>(text.back()))))
          fail(n, "bad index " + quote(corner));
        const bool inRange = index > 0 ? static_cast<std::size_t>(index) <= total[part]
                                       : static_cast<std::size_t>(-index) <= sofar[part];
        if (!inRange)
          fail(n, "index " + quote(corner) + " refers to a missing " +
                      (part == 0   ? "vertex"
                       : part == 1 ? "texture coordinate"
                                   : "normal"));
        // Within kMaxHeadElements: an index of 32 bits.
        if (part == 0)
          corners.push_back(static_cast<std::uint32_t>(
              index > 0 ? index - 1 : static_cast<long long>(sofar[0]) + index));
      }
    }
    if (keyword != "f") continue;
    if (corners.size() < 3) {
      if (shortFaceLine == 0) shortFaceLine = n + 1;
      continue;
    }
    const bool known = std::all_of(corners.begin(), corners.end(),
                                   [&](std::uint32_t c) { return c < head.vertices.size(); });
    if (corners.size() == 3 || known)
      triangulator.append(head.vertices, corners.data(), corners.size(), head.triangles);
    else
      later.push_back({head.triangles.size(), corners});
  }
  if (shortFaceLine != 0)
    throw InvalidInput(path + ": cannot be read as OBJ: Error reading file near line " +
                       std::to_string(shortFaceLine) + " while processing the 'f' command");
  if (!later.empty()) {
    std::vector<std::array<std::uint32_t, 3>> triangles;
    triangles.reserve(head.triangles.size() + later.size());
    std::size_t next = 0;
    for (const LaterPolygon& polygon : later) {
      triangles.insert(triangles.end(), head.triangles.begin() + static_cast<std::ptrdiff_t>(next),
                       head.triangles.begin() + static_cast<std::ptrdiff_t>(polygon.at));
      next = polygon.at;
      triangulator.append(head.vertices, polygon.corners.data(), polygon.corners.size(), triangles);
    }
    triangles.insert(triangles.end(), head.triangles.begin() + static_cast<std::ptrdiff_t>(next),
                     head.triangles.end());
    head.triangles = std::move(triangles);
  }
  return head;
}

} // namespace tuft::vtk::detail
