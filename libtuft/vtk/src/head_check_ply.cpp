#include "head_check.h"

#include "tuft/error.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace tuft::vtk::detail {

namespace {

// The most corners of one PLY face that vtkPLYReader reads as they are (see below).
constexpr double kMaxPlyFaceCorners = 255;

// vtkPLYReader trusts the file: a truncated or corrupted PLY makes it index past its arrays
// and crash. So the whole file is walked first, as the header describes it, and refused
// unless every element is complete and every face index names an existing vertex.
class PlyCheck {
public:
  // Only the header is read at first: its counts are checked against the file's size and the
  // limit of a head before the rest of the file is read (readHeader).
  explicit PlyCheck(const std::string& path) : path_(path), in_(path, std::ios::binary) {}

  void run() {
    readHeader();
    // What vtkPLYReader looks up without checking: x, y, z of "vertex" and the index list of
    // "face".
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
    // vtkPLYReader reads the data of "vertex" and "face" in header order and does not skip
    // the data of any other element: an element before them, or one of them declared twice,
    // makes it read the wrong bytes (garbage vertices, face indices past the arrays). Elements
    // after both (edges, materials) are never reached and so harmless.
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
    for (const Element& e : elements_) {
      for (std::uint64_t i = 0; i < e.count; ++i) {
        for (const Property& p : e.properties) {
          if (!p.list) {
            scalar(p.type, e, i);
            continue;
          }
          const double n = scalar(p.countType, e, i);
          if (!(n >= 0) || n != std::floor(n))
            fail("PLY " + e.name + " " + std::to_string(i) + " has a bad list length");
          // Every item takes a byte at least: a longer list cannot be in the file (and the
          // count could be any float).
          if (n > static_cast<double>(data_.size() - pos_)) truncated(e, i);
          const bool indices =
              e.name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index");
          // vtkPLYReader reads a face's corners into a struct whose count is an unsigned char
          // (its property table asks for the count as PLY_UCHAR whatever the file's type): a
          // face of 300 corners would be read as its first 44 (300 modulo 256), in silence.
          if (indices && n > kMaxPlyFaceCorners)
            fail("PLY face " + std::to_string(i) + " has " + number(n) +
                 " corners, more than the " + number(kMaxPlyFaceCorners) +
                 " the PLY reader can read (split it into smaller faces)");
          for (std::uint64_t k = 0; k < static_cast<std::uint64_t>(n); ++k) {
            const double index = scalar(p.type, e, i);
            if (indices && !(index >= 0 && index < static_cast<double>(vertexCount_)))
              fail("PLY face " + std::to_string(i) + " refers to vertex " + number(index) + " of " +
                   std::to_string(vertexCount_));
          }
        }
        if (ascii_) endOfLine(e, i);
      }
    }
    // vtkPLYReader frees a line twice when the last one has no line break.
    if (ascii_ && data_.back() != '\n') fail("the PLY data does not end with a line break");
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

  // vtkPLYReader reads the header and ASCII data a line at a time with fgets into a buffer
  // of 4096 characters and splits it with C string functions: a longer line is read as
  // two, and a NUL ends a line early, so that it finds fewer words than it indexes (a SEGV in
  // its number parsing). Such lines are refused rather than read differently here.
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
    while (more()) {
    }
    if (ascii_) {
      for (std::size_t start = pos_; start < data_.size();) {
        std::size_t end = data_.find('\n', start);
        if (end == std::string::npos) end = data_.size();
        checkTextLine(data_.substr(start, end - start), "data");
        start = end + 1;
      }
    }
    for (const Element& e : elements_)
      if (e.name == "vertex") vertexCount_ = e.count;
  }

  // The header's counts, before the data are read and before vtkPLYReader allocates for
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

  // Reads the next piece of the file into data_; false at its end.
  bool more() {
    char buffer[65536];
    in_.read(buffer, sizeof buffer);
    const auto got = static_cast<std::size_t>(in_.gcount());
    data_.append(buffer, got);
    return got > 0;
  }

  double scalar(const Type& type, const Element& e, std::uint64_t i) {
    if (ascii_) {
      while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\t')) ++pos_;
      const std::size_t start = pos_;
      while (pos_ < data_.size() && !std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
      if (start == pos_) truncated(e, i);
      const std::string token = data_.substr(start, pos_ - start);
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end != token.c_str() + token.size())
        fail("PLY " + e.name + " " + std::to_string(i) + ": \"" + token + "\" is not a number");
      return v;
    }
    const int size = type.size;
    if (data_.size() - pos_ < static_cast<std::size_t>(size)) truncated(e, i);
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
    while (pos_ < data_.size() &&
           (data_[pos_] == ' ' || data_[pos_] == '\t' || data_[pos_] == '\r'))
      ++pos_;
    if (pos_ < data_.size() && data_[pos_] != '\n')
      fail("PLY " + e.name + " " + std::to_string(i) + " has more values than its properties");
    if (pos_ < data_.size()) ++pos_;
  }

  [[noreturn]] void truncated(const Element& e, std::uint64_t i) const {
    fail("truncated PLY: the file ends inside " + e.name + " " + std::to_string(i) + " of " +
         std::to_string(e.count));
  }

  std::string path_;
  std::ifstream in_;
  std::uint64_t fileSize_ = std::filesystem::file_size(path_);
  std::string data_;
  std::size_t pos_ = 0;
  bool ascii_ = false;
  bool bigEndian_ = false;
  std::uint64_t vertexCount_ = 0;
  std::vector<Element> elements_;
};

} // namespace

void checkPly(const std::string& path) {
  PlyCheck(path).run();
}

} // namespace tuft::vtk::detail
