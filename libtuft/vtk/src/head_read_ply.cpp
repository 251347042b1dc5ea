#include "head_check.h"

#include "tuft/error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace tuft::vtk::detail {

namespace {

// A PLY head read in one pass, as the header describes it, in double precision: VTK 9.1's
// vtkPLYReader gives float points even for "property double" (a head far from the origin
// became planar), believed any index and any count (a truncated or corrupted file made it index
// past its arrays), and kept a face's corner count in a byte. The file is refused unless every
// element is complete and every face index names an existing vertex.
//
// The data are streamed through a buffer (fill), so that the memory of a head is its HeadMesh.
// What is refused, in which order and in which words, is what the check run before
// vtkPLYReader refused: a file refused before is refused with the same message.
class PlyReader {
public:
  // Only the header is read at first: its counts are checked against the file's size and the
  // limit of a head before the rest of the file is read (readHeader).
  explicit PlyReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {}

  tuft::HeadMesh run() {
    readHeader();
    // What a head is read from: x, y, z of "vertex" and the index list of "face".
    const auto find = [&](const std::string& name) -> const Element* {
      for (const Element& e : elements_)
        if (e.name == name) return &e;
      return nullptr;
    };
    const auto has = [](const Element& e, const std::string& name, bool list) {
      for (const Property& p : e.properties)
        if (p.name == name && p.list == list) return true;
      return false;
    };
    const Element* vertex = find("vertex");
    if (!vertex) fail("the PLY header declares no vertex element");
    for (const char* axis : {"x", "y", "z"})
      if (!has(*vertex, axis, false)) fail(std::string("the PLY vertex has no ") + axis);
    const Element* face = find("face");
    if (!face) fail("not a triangle mesh (the PLY file has no face element)");
    if (!has(*face, "vertex_indices", true) && !has(*face, "vertex_index", true))
      fail("the PLY face has no vertex_indices list");
    // vtkPLYReader read the data of "vertex" and "face" in header order and did not skip the
    // data of any other element: an element before them, or one of them declared twice, made
    // it read the wrong bytes. Such files are still refused, as they were, rather than read
    // differently by other programs than here. Elements after both (edges, materials) are read
    // past.
    for (std::size_t i = 0; i < elements_.size(); ++i) {
      const Element& e = elements_[i];
      if ((e.name == "vertex" || e.name == "face") && &e != find(e.name))
        fail("the PLY header declares the element \"" + e.name + "\" twice");
      const bool core = e.name == "vertex" || e.name == "face";
      const bool beforeBoth = i < indexOf(*vertex) || i < indexOf(*face);
      if (!core && beforeBoth)
        fail("PLY element \"" + e.name +
             "\" comes before the vertices and faces; such files are not supported (move it "
             "after them)");
    }
    // Where x, y, z and the index list are among the properties (the first of each name).
    const auto propertyIndex = [](const Element& e, const std::string& name, bool list) {
      for (std::size_t k = 0; k < e.properties.size(); ++k)
        if (e.properties[k].name == name && e.properties[k].list == list) return k;
      return e.properties.size();
    };
    const std::size_t xyz[3] = {propertyIndex(*vertex, "x", false),
                                propertyIndex(*vertex, "y", false),
                                propertyIndex(*vertex, "z", false)};
    std::size_t indexList = propertyIndex(*face, "vertex_indices", true);
    if (indexList == face->properties.size())
      indexList = propertyIndex(*face, "vertex_index", true);

    tuft::HeadMesh head;
    head.name = path_;
    // Both counts are within kMaxHeadElements and what the file can hold (checkCounts).
    head.vertices.reserve(static_cast<std::size_t>(vertex->count));
    head.triangles.reserve(static_cast<std::size_t>(face->count));
    PolygonTriangulator triangulator;
    std::vector<std::uint32_t> corners;
    // The first face of fewer than 3 corners: refused once the whole file is known to be
    // complete, so that a truncated file is called truncated first, as it was.
    std::string shortFace;
    for (const Element& e : elements_) {
      const bool isVertex = &e == vertex;
      const bool isFace = &e == face;
      for (std::uint64_t i = 0; i < e.count; ++i) {
        Vec3 position(0.0);
        corners.clear();
        for (std::size_t k = 0; k < e.properties.size(); ++k) {
          const Property& p = e.properties[k];
          if (!p.list) {
            const double value = scalar(p.type, e, i);
            if (isVertex)
              for (int axis = 0; axis < 3; ++axis)
                if (k == xyz[axis]) position[axis] = ascii_ ? asType(p.type, value) : value;
            continue;
          }
          const double n = scalar(p.countType, e, i);
          if (!(n >= 0) || n != std::floor(n))
            fail("PLY " + e.name + " " + std::to_string(i) + " has a bad list length");
          // Every item takes a byte at least: a longer list cannot be in the file (and the
          // count could be any float).
          if (n > static_cast<double>(left())) truncated(e, i);
          const bool indices = isFace && k == indexList;
          if (indices && n > kMaxPlyFaceCorners)
            fail("PLY face " + std::to_string(i) + " has " + number(n) +
                 " corners, more than the " + number(kMaxPlyFaceCorners) +
                 " the PLY reader can read (split it into smaller faces)");
          for (std::uint64_t c = 0; c < static_cast<std::uint64_t>(n); ++c) {
            const double index = scalar(p.type, e, i);
            if (!indices) continue;
            if (!(index >= 0 && index < static_cast<double>(vertexCount_)))
              fail("PLY face " + std::to_string(i) + " refers to vertex " + number(index) + " of " +
                   std::to_string(vertexCount_));
            corners.push_back(static_cast<std::uint32_t>(index));
          }
        }
        if (ascii_) endOfLine(e, i);
        if (isVertex) head.vertices.push_back(position);
        if (isFace) {
          if (corners.size() >= 3)
            triangulator.append(head.vertices, corners.data(), corners.size(), head.triangles);
          else if (shortFace.empty())
            shortFace = "polygon " + std::to_string(i) + " has " + std::to_string(corners.size()) +
                        " points, at least 3 are needed";
        }
      }
    }
    // vtkPLYReader freed a line twice when the last one had no line break: such files were
    // refused, and still are.
    if (ascii_ && lastByte_ != '\n') fail("the PLY data does not end with a line break");
    if (!shortFace.empty()) fail(shortFace);
    return head;
  }

private:
  // A PLY scalar type, resolved once from its name.
  struct Type {
    int size = 0; // bytes; 0 for an unknown name
    bool isSigned = false;
    bool isFloat = false;
  };
  struct Property {
    std::string name;
    Type type;      // value type (list: the item type)
    Type countType; // list length type
    bool list = false;
  };
  struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
  };

  [[noreturn]] void fail(const std::string& reason) const {
    throw InvalidInput(path_ + ": " + reason);
  }

  // vtkPLYReader read the header and ASCII data a line at a time with fgets into a buffer of
  // 4096 characters and split it with C string functions: a longer line was read as two, and a
  // NUL ended a line early (a SEGV in its number parsing). Such lines are still refused, so that
  // no reader reads them differently from this one.
  void checkTextLine(const std::string& line, const char* part) const {
    if (line.size() >= 4000)
      fail("a PLY " + std::string(part) + " line is longer than 4000 characters");
    for (char c : line)
      if ((static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r') || c == 0x7f)
        fail("control character in the PLY " + std::string(part));
  }

  std::size_t indexOf(const Element& e) const {
    return static_cast<std::size_t>(&e - elements_.data());
  }

  static std::string number(double v) {
    std::ostringstream text;
    text << v;
    return text.str();
  }

  Type parseType(const std::string& t) const {
    if (t == "char" || t == "int8") return {1, true, false};
    if (t == "uchar" || t == "uint8") return {1, false, false};
    if (t == "short" || t == "int16") return {2, true, false};
    if (t == "ushort" || t == "uint16") return {2, false, false};
    if (t == "int" || t == "int32") return {4, true, false};
    if (t == "uint" || t == "uint32") return {4, false, false};
    if (t == "float" || t == "float32") return {4, true, true};
    if (t == "double" || t == "float64") return {8, true, true};
    fail("unknown PLY type \"" + t + "\"");
  }

  void readHeader() {
    more();
    if (data_.compare(0, 4, "ply\n") != 0 && data_.compare(0, 5, "ply\r\n") != 0)
      fail("not a PLY file (bad header)");
    std::size_t lineStart = 0;
    int lineNumber = 0;
    bool sawFormat = false;
    for (;;) {
      std::size_t end = data_.find('\n', lineStart);
      // Each piece of the file searched once, so that a long line costs no more than its
      // length.
      for (std::size_t searched = data_.size();
           end == std::string::npos && lineNumber <= 10000 && more(); searched = data_.size())
        end = data_.find('\n', searched);
      if (end == std::string::npos || lineNumber > 10000) fail("the PLY header has no end_header");
      std::string line = data_.substr(lineStart, end - lineStart);
      checkTextLine(line, "header");
      lineStart = end + 1;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      std::istringstream words(line);
      std::string word;
      words >> word;
      ++lineNumber;
      if (lineNumber == 1) {
        if (word != "ply") fail("not a PLY file (bad header)");
        continue;
      }
      if (word == "end_header") break;
      if (word == "format") {
        // Readers differ on which of two format lines counts: refused.
        if (sawFormat) fail("the PLY header has more than one format line");
        sawFormat = true;
        std::string format;
        words >> format;
        if (format == "ascii")
          ascii_ = true;
        else if (format == "binary_little_endian")
          bigEndian_ = false;
        else if (format == "binary_big_endian")
          bigEndian_ = true;
        else
          fail("unknown PLY format \"" + format + "\"");
      } else if (word == "element") {
        Element e;
        long double count = -1;
        words >> e.name >> count;
        if (!words || count < 0 || count > 1e12) fail("bad PLY element line \"" + line + "\"");
        e.count = static_cast<std::uint64_t>(count);
        elements_.push_back(e);
      } else if (word == "property") {
        if (elements_.empty()) fail("PLY property before any element");
        Property p;
        std::string type;
        words >> type;
        if (type == "list") {
          p.list = true;
          std::string countType, itemType;
          words >> countType >> itemType;
          p.countType = parseType(countType);
          p.type = parseType(itemType);
        } else {
          p.type = parseType(type);
        }
        words >> p.name;
        elements_.back().properties.push_back(p);
      } else if (word != "comment" && word != "obj_info") {
        // vtkPLYReader's header parser leaks what it read so far on a line it does not know,
        // and reads the first word of an empty one (there is none).
        fail(word.empty() ? "empty line in the PLY header"
                          : "unknown PLY header line \"" + line.substr(0, 80) + "\"");
      }
    }
    pos_ = lineStart;
    checkCounts();
    if (ascii_) checkAsciiLines();
    for (const Element& e : elements_)
      if (e.name == "vertex") vertexCount_ = e.count;
  }

  // The lines of ASCII data, each checked as a header line is, in one streaming pass before the
  // data are read (as they were before vtkPLYReader read them); it also notes the file's last
  // byte. A line is kept only up to the length that refuses it.
  void checkAsciiLines() {
    std::ifstream text(path_, std::ios::binary);
    text.seekg(static_cast<std::streamoff>(pos_));
    lastByte_ = data_[pos_ - 1];
    std::string line;
    char buffer[65536];
    for (;;) {
      text.read(buffer, sizeof buffer);
      const auto got = static_cast<std::size_t>(text.gcount());
      if (got == 0) break;
      lastByte_ = buffer[got - 1];
      for (std::size_t k = 0; k < got; ++k) {
        if (buffer[k] == '\n') {
          checkTextLine(line, "data");
          line.clear();
        } else {
          line += buffer[k];
          if (line.size() >= 4000) checkTextLine(line, "data");
        }
      }
    }
    if (!line.empty()) checkTextLine(line, "data");
  }

  // The header's counts, before the data are read and before anything is allocated for
  // them: no more vertices or faces than a head may have, and no more elements than the
  // bytes after the header can hold. Each instance takes at least the size of each scalar
  // property and of each list's count (binary) or two characters a property (ASCII: a
  // digit and a separator), the elements one after the other.
  void checkCounts() const {
    for (const Element& e : elements_)
      if ((e.name == "vertex" || e.name == "face") &&
          static_cast<double>(e.count) > kMaxHeadElements)
        fail("the PLY header declares " + std::to_string(e.count) + " " + e.name +
             " elements, more than a head may have (" +
             std::to_string(static_cast<long long>(kMaxHeadElements)) + ")");
    std::uint64_t left = fileSize_ > pos_ ? fileSize_ - pos_ : 0;
    for (const Element& e : elements_) {
      std::uint64_t least = 0;
      for (const Property& p : e.properties)
        least += ascii_ ? 2 : static_cast<std::uint64_t>(p.list ? p.countType.size : p.type.size);
      if (least == 0) continue;
      if (e.count > left / least)
        fail("truncated PLY: " + std::to_string(e.count) + " " + e.name +
             " elements cannot fit in " + std::to_string(left) + " bytes");
      left -= e.count * least;
    }
  }

  // The value of ASCII text for a property of `type`: a float property holds a float (the text
  // of a float read as the float it names, as vtkPLYReader read it), beyond the floats an
  // infinity (refused as not finite by validateHead).
  static double asType(const Type& type, double value) {
    if (!type.isFloat || type.size != 4 || !std::isfinite(value)) return value;
    if (std::fabs(value) > static_cast<double>(std::numeric_limits<float>::max()))
      return std::copysign(std::numeric_limits<double>::infinity(), value);
    return static_cast<double>(static_cast<float>(value));
  }

  // Reads the next piece of the file into data_; false at its end.
  bool more() {
    char buffer[65536];
    in_.read(buffer, sizeof buffer);
    const auto got = static_cast<std::size_t>(in_.gcount());
    data_.append(buffer, got);
    return got > 0;
  }

  // At least `n` bytes from pos_ in data_, unless the file ends first (false). What was read
  // already is dropped first, so that data_ stays a buffer of the file, not the file.
  bool fill(std::size_t n) {
    if (data_.size() - pos_ >= n) return true;
    if (pos_ > 0) {
      data_.erase(0, pos_);
      base_ += pos_;
      pos_ = 0;
    }
    while (data_.size() < n && more()) {
    }
    return data_.size() >= n;
  }

  // The next byte of the data, or -1 at the end of the file.
  int peek() {
    if (pos_ >= data_.size() && !fill(1)) return -1;
    return static_cast<unsigned char>(data_[pos_]);
  }

  // The bytes of the file after pos_.
  std::uint64_t left() const {
    const std::uint64_t at = base_ + pos_;
    return fileSize_ > at ? fileSize_ - at : 0;
  }

  double scalar(const Type& type, const Element& e, std::uint64_t i) {
    if (ascii_) {
      for (int c = peek(); c == ' ' || c == '\t'; c = peek()) ++pos_;
      std::string token;
      for (int c = peek(); c >= 0 && !std::isspace(c); c = peek()) {
        token += static_cast<char>(c);
        ++pos_;
      }
      if (token.empty()) truncated(e, i);
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end != token.c_str() + token.size())
        fail("PLY " + e.name + " " + std::to_string(i) + ": \"" + token + "\" is not a number");
      return v;
    }
    const int size = type.size;
    if (!fill(static_cast<std::size_t>(size))) truncated(e, i);
    unsigned char b[8];
    for (int k = 0; k < size; ++k)
      b[k] = static_cast<unsigned char>(
          data_[pos_ + static_cast<std::size_t>(bigEndian_ ? size - 1 - k : k)]);
    pos_ += static_cast<std::size_t>(size);
    std::uint64_t bits = 0;
    for (int k = size - 1; k >= 0; --k) bits = bits << 8 | b[k];
    if (type.isFloat && size == 4) {
      float f;
      const auto u = static_cast<std::uint32_t>(bits);
      std::memcpy(&f, &u, 4);
      return f;
    }
    if (type.isFloat) {
      double d;
      std::memcpy(&d, &bits, 8);
      return d;
    }
    if (type.isSigned) {
      const int shift = 64 - 8 * size;
      return static_cast<double>(static_cast<std::int64_t>(bits << shift) >> shift);
    }
    return static_cast<double>(bits);
  }

  void endOfLine(const Element& e, std::uint64_t i) {
    int c = peek();
    for (; c == ' ' || c == '\t' || c == '\r'; c = peek()) ++pos_;
    if (c >= 0 && c != '\n')
      fail("PLY " + e.name + " " + std::to_string(i) + " has more values than its properties");
    if (c >= 0) ++pos_;
  }

  [[noreturn]] void truncated(const Element& e, std::uint64_t i) const {
    fail("truncated PLY: the file ends inside " + e.name + " " + std::to_string(i) + " of " +
         std::to_string(e.count));
  }

  std::string path_;
  std::ifstream in_;
  std::uint64_t fileSize_ = std::filesystem::file_size(path_);
  std::string data_;       // a piece of the file: the header, then a buffer of the data
  std::uint64_t base_ = 0; // where data_ starts in the file
  std::size_t pos_ = 0;    // the next byte, in data_
  char lastByte_ = '\0';   // the file's last byte (ASCII only: checkAsciiLines)
  bool ascii_ = false;
  bool bigEndian_ = false;
  std::uint64_t vertexCount_ = 0;
  std::vector<Element> elements_;
};

} // namespace

tuft::HeadMesh readPly(const std::string& path) {
  return PlyReader(path).run();
}

} // namespace tuft::vtk::detail
