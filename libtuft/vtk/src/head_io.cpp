#include "tuft/vtk/head_io.h"

#include "tuft/error.h"

#include <nlohmann/json.hpp>

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSTLReader.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>
#include <vtksys/SystemTools.hxx>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <new>
#include <optional>
#include <sstream>

namespace fs = std::filesystem;

namespace tuft::vtk {

namespace {

// Collects whatever VTK would print (errors and warnings of readers and executives) so that
// a bad file becomes one InvalidInput instead of console noise.
class CapturingOutputWindow : public vtkOutputWindow {
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow) void DisplayText(const char* text) override {
    if (text) messages.emplace_back(text);
  }
  std::vector<std::string> messages;
};
vtkStandardNewMacro(CapturingOutputWindow);

// Installs a CapturingOutputWindow for its lifetime and puts the previous window back after.
// VTK 9 also sends every error to vtkLogger, which prints to stderr on its own: its stderr
// level is turned off meanwhile (and restored to the cut-off in force before, which is the
// stderr level unless a log file asks for more).
class MessageCapture {
public:
  MessageCapture()
      : previous_(vtkOutputWindow::GetInstance()),
        previousVerbosity_(vtkLogger::GetCurrentVerbosityCutoff()) {
    vtkOutputWindow::SetInstance(window_);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  ~MessageCapture() {
    vtkLogger::SetStderrVerbosity(previousVerbosity_);
    vtkOutputWindow::SetInstance(previous_);
  }
  MessageCapture(const MessageCapture&) = delete;
  MessageCapture& operator=(const MessageCapture&) = delete;

  bool empty() const { return window_->messages.empty(); }

  //! The first message without VTK's "ERROR: In file, line N" header and "vtkClass (0x..): "
  //! prefix.
  std::string first() const {
    for (const std::string& message : window_->messages) {
      std::istringstream lines(message);
      std::string line;
      while (std::getline(lines, line)) {
        if (line.rfind("ERROR: In ", 0) == 0 || line.rfind("Warning: In ", 0) == 0 ||
            line.rfind("Generic Warning: In ", 0) == 0)
          continue;
        const auto prefix = line.find("): ");
        if (line.rfind("vtk", 0) == 0 && prefix != std::string::npos) line.erase(0, prefix + 3);
        while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back())))
          line.pop_back();
        // Readers quote the offending bytes: keep the message printable and short.
        for (char& c : line)
          if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
        if (line.size() > 160) line = line.substr(0, 160) + "...";
        if (!line.empty()) return line;
      }
    }
    return "unreadable content";
  }

private:
  vtkSmartPointer<vtkOutputWindow> previous_;
  vtkLogger::Verbosity previousVerbosity_;
  vtkNew<CapturingOutputWindow> window_;
};

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// The triangles of polydata (after vtkTriangleFilter: polygons only, all triangles).
tuft::HeadMesh toHeadMesh(vtkPolyData* data, const std::string& name) {
  tuft::HeadMesh head;
  head.name = name;
  if (!data || !data->GetPoints()) return head;
  const vtkIdType pointCount = data->GetNumberOfPoints();
  head.vertices.resize(static_cast<std::size_t>(pointCount));
  for (vtkIdType i = 0; i < pointCount; ++i) {
    double p[3];
    data->GetPoint(i, p);
    head.vertices[static_cast<std::size_t>(i)] = Vec3(p[0], p[1], p[2]);
  }
  vtkCellArray* polys = data->GetPolys();
  if (!polys) return head;
  head.triangles.reserve(static_cast<std::size_t>(polys->GetNumberOfCells()));
  vtkNew<vtkIdList> cell;
  for (polys->InitTraversal(); polys->GetNextCell(cell);) {
    if (cell->GetNumberOfIds() != 3) continue;
    head.triangles.push_back({static_cast<std::uint32_t>(cell->GetId(0)),
                              static_cast<std::uint32_t>(cell->GetId(1)),
                              static_cast<std::uint32_t>(cell->GetId(2))});
  }
  return head;
}

const char* const kSupported = ".obj, .ply, .stl, .vtp";

// The points, polygons and strips of what a reader made, once every cell is known to name
// existing points only (a corrupted file can hold any index, and the filters downstream
// trust them).
vtkSmartPointer<vtkPolyData> checkedSurface(vtkPolyData* data, const std::string& path) {
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  if (!data || !data->GetPoints()) return surface;
  const vtkIdType pointCount = data->GetNumberOfPoints();
  for (vtkCellArray* cells : {data->GetPolys(), data->GetStrips()}) {
    if (!cells) continue;
    if (!cells->IsValid()) throw InvalidInput(path + ": the file's cell offsets are corrupt");
    const char* kind = cells == data->GetStrips() ? "triangle strip " : "polygon ";
    vtkNew<vtkIdList> cell;
    vtkIdType index = 0;
    for (cells->InitTraversal(); cells->GetNextCell(cell); ++index) {
      // vtkTriangleFilter reads the first points of a strip without looking at its size (a
      // strip of no points: SEGV in vtkTriangleStrip::DecomposeStrip, found by fuzz_head_vtp).
      if (cell->GetNumberOfIds() < 3)
        throw InvalidInput(path + ": " + kind + std::to_string(index) + " has " +
                           std::to_string(cell->GetNumberOfIds()) +
                           " points, at least 3 are needed");
      for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k) {
        const vtkIdType id = cell->GetId(k);
        if (id < 0 || id >= pointCount)
          throw InvalidInput(path + ": polygon " + std::to_string(index) + " refers to point " +
                             std::to_string(id) + " of " + std::to_string(pointCount));
      }
    }
  }
  surface->SetPoints(data->GetPoints());
  if (data->GetPolys()) surface->SetPolys(data->GetPolys());
  if (data->GetStrips()) surface->SetStrips(data->GetStrips());
  return surface;
}

// vtkPLYReader trusts the file: a truncated or corrupted PLY makes it index past its arrays
// and crash. So the whole file is walked first, as the header describes it, and refused
// unless every element is complete and every face index names an existing vertex.
class PlyCheck {
public:
  explicit PlyCheck(const std::string& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }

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
    if (data_.compare(0, 4, "ply\n") != 0 && data_.compare(0, 5, "ply\r\n") != 0)
      fail("not a PLY file (bad header)");
    std::size_t lineStart = 0;
    int lineNumber = 0;
    bool sawFormat = false;
    for (;;) {
      const std::size_t end = data_.find('\n', lineStart);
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
    if (ascii_) {
      for (std::size_t start = pos_; start < data_.size();) {
        std::size_t end = data_.find('\n', start);
        if (end == std::string::npos) end = data_.size();
        checkTextLine(data_.substr(start, end - start), "data");
        start = end + 1;
      }
    }
    for (const Element& e : elements_) {
      if (e.name == "vertex") vertexCount_ = e.count;
      // Every instance takes at least a byte per property (binary) or two characters
      // (ascii): a count beyond that cannot be in the file.
      const std::uint64_t least = e.properties.size() * (ascii_ ? 2 : 1);
      if (least > 0 && e.count > data_.size() / least)
        fail("truncated PLY: " + std::to_string(e.count) + " " + e.name +
             " elements cannot fit in " + std::to_string(data_.size()) + " bytes");
    }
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
  std::string data_;
  std::size_t pos_ = 0;
  bool ascii_ = false;
  bool bigEndian_ = false;
  std::uint64_t vertexCount_ = 0;
  std::vector<Element> elements_;
};

// vtkOBJReader does not check the texture-coordinate and normal indices of faces: one out of
// range, as a corrupted file easily has, makes it write past its arrays. So the text is
// checked first: every v, vt and vn line must hold numbers, and every index of every f, l and
// p line must name one of them (negative indices count back from the line, as OBJ says).
void checkObj(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  std::size_t total[3] = {0, 0, 0}; // v, vt, vn in the whole file
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "v")
      ++total[0];
    else if (keyword == "vt")
      ++total[1];
    else if (keyword == "vn")
      ++total[2];
  }
  const auto fail = [&](std::size_t number, const std::string& reason) {
    throw InvalidInput(path + ": line " + std::to_string(number + 1) + ": " + reason);
  };
  std::size_t sofar[3] = {0, 0, 0};
  for (std::size_t n = 0; n < lines.size(); ++n) {
    // vtkOBJReader splits words and reads numbers in its own way (strtol skips any white
    // space, so "1/\v2" would give it a texture index): a line with control characters could
    // be read differently there than here, so none is accepted outside comments.
    if (lines[n].rfind('#', 0) != 0)
      for (char c : lines[n])
        if ((static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r') || c == 0x7f)
          fail(n, "control character in the line");
    std::istringstream words(lines[n]);
    std::string keyword;
    words >> keyword;
    const int kind = keyword == "v" ? 0 : keyword == "vt" ? 1 : keyword == "vn" ? 2 : -1;
    if (kind >= 0) {
      const int needed = kind == 1 ? 1 : 3;
      for (int k = 0; k < needed; ++k) {
        std::string word;
        words >> word;
        char* end = nullptr;
        const double value = std::strtod(word.c_str(), &end);
        // vtkOBJReader's own number parser reads "nan" and "inf" as 0: refused here, or a
        // vertex that is not a number would silently move to the origin.
        if (word.empty() || *end != '\0')
          fail(n, "\"" + keyword + "\" needs " + std::to_string(needed) + " numbers");
        if (!std::isfinite(value))
          fail(n, "\"" + keyword + "\": \"" + word + "\" is not a finite number");
      }
      ++sofar[kind];
      continue;
    }
    if (keyword != "f" && keyword != "l" && keyword != "p") continue;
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
      if (!wellFormed) fail(n, "bad index \"" + corner + "\"");
      for (std::size_t part = 0; part < parts.size(); ++part) {
        const std::string& text = parts[part];
        if (text.empty()) continue; // the vt of v//vn
        char* end = nullptr;
        errno = 0;
        const long long index = std::strtoll(text.c_str(), &end, 10);
        // Out of range, strtoll gives its limits: refused (and -LLONG_MIN is not a number).
        if (*end != '\0' || index == 0 || errno == ERANGE ||
            !(std::isdigit(static_cast<unsigned char>(text.back()))))
          fail(n, "bad index \"" + corner + "\"");
        const bool inRange = index > 0 ? static_cast<std::size_t>(index) <= total[part]
                                       : static_cast<std::size_t>(-index) <= sofar[part];
        if (!inRange)
          fail(n, "index \"" + corner + "\" refers to a missing " +
                      (part == 0   ? "vertex"
                       : part == 1 ? "texture coordinate"
                                   : "normal"));
      }
    }
  }
}

// A binary STL has no magic number, so vtkSTLReader takes any bytes for triangles. Its size
// is exact, though: an 80-byte header, a 4-byte count n, and 50 bytes per triangle. A file of
// another size has to be ASCII STL, which starts with "solid".
void checkStlSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char header[84] = {};
  in.read(header, sizeof header);
  const auto got = static_cast<std::uintmax_t>(in.gcount());
  const std::uintmax_t size = fs::file_size(path);
  if (got == sizeof header) {
    const std::uint32_t count =
        static_cast<std::uint32_t>(static_cast<unsigned char>(header[80])) |
        static_cast<std::uint32_t>(static_cast<unsigned char>(header[81])) << 8 |
        static_cast<std::uint32_t>(static_cast<unsigned char>(header[82])) << 16 |
        static_cast<std::uint32_t>(static_cast<unsigned char>(header[83])) << 24;
    if (size == 84 + 50 * static_cast<std::uintmax_t>(count)) return;
  }
  // vtkSTLReader tells ASCII from binary by the bytes, not by the "solid" that binary headers
  // may start with too: a "solid" file it takes for binary has to have the binary size, or
  // its triangle count is believed (400 million triangles is 24 GB of allocations).
  if (std::string(header, std::min<std::uintmax_t>(got, 5)) == "solid" &&
      vtksys::SystemTools::DetectFileType(path.c_str()) == vtksys::SystemTools::FileTypeText)
    return;
  throw InvalidInput(path + ": not an STL file (neither ASCII \"solid\" nor a binary STL of " +
                     "the size its triangle count gives; truncated?)");
}

// The most points or cells a head file may declare; far beyond any head (the default one has
// 19 010 points), and small enough that the arrays the readers allocate for it fit in memory.
constexpr double kMaxHeadElements = 20e6;

// Decodes base64 from `text` at `pos` (white space skipped) until `bytes` bytes are out or the
// text stops being base64; returns what it got.
std::string decodeBase64(const std::string& text, std::size_t pos, std::size_t bytes) {
  const auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  std::uint32_t bits = 0;
  int count = 0;
  for (; pos < text.size() && out.size() < bytes; ++pos) {
    const char c = text[pos];
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    const int v = value(c);
    if (v < 0) break;
    bits = bits << 6 | static_cast<std::uint32_t>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out += static_cast<char>((bits >> count) & 0xff);
    }
  }
  return out;
}

// vtkXMLPolyDataReader believes the sizes a file declares: it allocates the arrays of a Piece's
// NumberOfPoints and NumberOfPolys before reading them, and, for a compressed file, one entry
// per block, a buffer of the block size and one of each block's compressed size that each
// data array's compression header claims (a 2.8 KB file can claim 2.8 billion blocks: 11 GB
// written). So those are looked at first, and refused when the file could not hold them. The
// file is parsed by VTK's own XML data parser, so that elements, attributes and the start of
// the appended data are found exactly where the reader finds them.
void checkVtpSizes(const std::string& path) {
  std::string data;
  {
    std::ifstream in(path, std::ios::binary);
    data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::ifstream stream(path, std::ios::binary);
  vtkNew<vtkXMLDataParser> parser;
  parser->SetStream(&stream);
  if (!parser->Parse() || !parser->GetRootElement()) return; // the reader's parse error says it
  vtkXMLDataElement* root = parser->GetRootElement();
  const auto fail = [&](const std::string& reason) { throw InvalidInput(path + ": " + reason); };

  std::vector<vtkXMLDataElement*> elements{root};
  for (std::size_t i = 0; i < elements.size(); ++i)
    for (int k = 0; k < elements[i]->GetNumberOfNestedElements(); ++k)
      elements.push_back(elements[i]->GetNestedElement(k));
  // The counts of every element (the reader reads them as integers, as here).
  for (vtkXMLDataElement* e : elements)
    for (const char* count :
         {"NumberOfPoints", "NumberOfVerts", "NumberOfLines", "NumberOfStrips", "NumberOfPolys"}) {
      long long n = 0;
      if (e->GetScalarAttribute(count, n) && static_cast<double>(n) > kMaxHeadElements)
        fail(std::string(count) + " is " + std::to_string(n) + ", more than a head may have (" +
             std::to_string(static_cast<long long>(kMaxHeadElements)) + ")");
    }

  const char* compressor = root->GetAttribute("compressor");
  if (!compressor || !*compressor) return;
  const char* headerType = root->GetAttribute("header_type");
  const std::size_t word = headerType && std::string(headerType) == "UInt64" ? 8 : 4;
  const char* byteOrder = root->GetAttribute("byte_order");
  const bool bigEndian = byteOrder && std::string(byteOrder) == "BigEndian";
  bool appendedBase64 = false;
  if (vtkXMLDataElement* appended = root->FindNestedElementWithName("AppendedData")) {
    const char* encoding = appended->GetAttribute("encoding");
    appendedBase64 = encoding && std::string(encoding) == "base64";
  }
  const vtkTypeInt64 appendedStart = parser->GetAppendedDataPosition();

  for (vtkXMLDataElement* e : elements) {
    // The header's first `bytes` bytes: blocks, block size, last block size, then the
    // compressed size of each block. As vtkXMLReader::ReadArrayValues: an element with an
    // offset reads appended data, whatever its format says; one without reads its own text,
    // base64 when it says binary.
    std::function<std::string(std::size_t)> headerBytes;
    long long offset = 0;
    const char* format = e->GetAttribute("format");
    if (e->GetScalarAttribute("offset", offset)) {
      if (appendedStart <= 0 || offset < 0 ||
          static_cast<unsigned long long>(appendedStart) + offset >= data.size())
        continue; // the reader says it
      const std::size_t at = static_cast<std::size_t>(appendedStart + offset);
      headerBytes = [&, at](std::size_t bytes) {
        return appendedBase64 ? decodeBase64(data, at, bytes) : data.substr(at, bytes);
      };
    } else if (format && std::string(format) == "binary") {
      // The inline data start after the element's start tag.
      const std::size_t tag = data.find('>', static_cast<std::size_t>(e->GetXMLByteIndex()));
      if (tag == std::string::npos) continue;
      headerBytes = [&, tag](std::size_t bytes) { return decodeBase64(data, tag + 1, bytes); };
    } else {
      continue;
    }
    const auto wordAt = [&](const std::string& header, std::size_t w) {
      std::uint64_t value = 0;
      for (std::size_t b = 0; b < word; ++b)
        value = value << 8 |
                static_cast<unsigned char>(header[w * word + (bigEndian ? b : word - 1 - b)]);
      return value;
    };
    const std::string header = headerBytes(3 * word);
    if (header.size() < 3 * word) continue; // too short: the reader's own error
    const std::uint64_t words[3] = {wordAt(header, 0), wordAt(header, 1), wordAt(header, 2)};
    const char* nameText = e->GetAttribute("Name");
    const std::string name = nameText ? nameText : "?";
    if (words[0] > data.size() / word)
      fail("the compressed data array \"" + name + "\" claims " + std::to_string(words[0]) +
           " blocks, more than the file can hold");
    // vtkXMLDataParser::ReadCompressedData takes the size of the data to be (blocks - 1) *
    // block size + last block size: with no blocks and a partial last block that wraps to
    // almost 2^64 and it reads block 0, which does not exist; a block size of 0 divides by 0.
    if (words[0] == 0 && words[2] != 0)
      fail("the compressed data array \"" + name + "\" claims a last block of " +
           std::to_string(words[2]) + " bytes but no blocks");
    if (words[0] != 0 && words[1] == 0)
      fail("the compressed data array \"" + name + "\" claims blocks of 0 bytes");
    constexpr std::uint64_t kMaxBlockBytes = std::uint64_t(1) << 30;
    if (words[1] > kMaxBlockBytes || words[2] > kMaxBlockBytes)
      fail("the compressed data array \"" + name + "\" claims blocks of " +
           std::to_string(std::max(words[1], words[2])) + " bytes, more than 1 GiB");
    // vtkXMLDataParser::ReadBlock allocates each block's compressed size before it reads.
    const std::string full = headerBytes((3 + words[0]) * word);
    if (full.size() < (3 + words[0]) * word) continue; // too short: the reader's own error
    std::uint64_t compressed = 0;
    for (std::uint64_t k = 0; k < words[0]; ++k) {
      const std::uint64_t size = wordAt(full, 3 + k);
      if (size > data.size() || (compressed += size) > data.size())
        fail("the compressed data array \"" + name + "\" claims compressed blocks of " +
             std::to_string(size) + " bytes, more than the file holds");
    }
  }
}

// Applies a row-major affine 4x4 to the vertices and H; a mirroring matrix also reverses the
// triangles so that they stay outward-oriented.
void applyTransform(tuft::HeadMesh& head, const std::array<double, 16>& m, bool moveCenter) {
  for (double v : m)
    if (!std::isfinite(v)) throw InvalidInput("head.transform: an entry is not finite");
  if (m[12] != 0 || m[13] != 0 || m[14] != 0 || m[15] != 1)
    throw InvalidInput("head.transform: the last row must be 0 0 0 1 (an affine transform)");
  const double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
                     m[2] * (m[4] * m[9] - m[5] * m[8]);
  if (det == 0) throw InvalidInput("head.transform: the matrix is singular");
  const auto map = [&](const Vec3& p) {
    return Vec3(m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3],
                m[4] * p.x + m[5] * p.y + m[6] * p.z + m[7],
                m[8] * p.x + m[9] * p.y + m[10] * p.z + m[11]);
  };
  for (Vec3& v : head.vertices) v = map(v);
  if (moveCenter) head.center = map(head.center);
  if (det < 0)
    for (auto& t : head.triangles) std::swap(t[1], t[2]);
}

bool isIdentity(const std::array<double, 16>& m) {
  for (int i = 0; i < 16; ++i)
    if (m[static_cast<std::size_t>(i)] != (i % 5 == 0 ? 1.0 : 0.0)) return false;
  return true;
}

} // namespace

tuft::HeadMesh readHeadFile(const std::string& path, tuft::Axis up, tuft::Axis front) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw InvalidInput(path + ": no such file");
  if (fs::is_directory(status)) throw InvalidInput(path + ": is a directory, not a mesh file");
  if (!fs::is_regular_file(status)) throw InvalidInput(path + ": not a regular file");
  if (fs::file_size(path, ec) == 0 || ec) throw InvalidInput(path + ": empty file");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw InvalidInput(path + ": cannot be opened for reading");
  }

  const std::string extension = lowercase(fs::path(path).extension().string());
  vtkSmartPointer<vtkAlgorithm> reader;
  std::string format;
  if (extension == ".obj") {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
    format = "OBJ";
  } else if (extension == ".ply") {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
    format = "PLY";
  } else if (extension == ".stl") {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(path.c_str());
    // STL stores every triangle's corners on their own; the reader's merging (on by default)
    // joins equal points so that the mesh is connected.
    r->MergingOn();
    reader = r;
    format = "STL";
  } else if (extension == ".vtp") {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
    format = "VTP";
  } else {
    throw InvalidInput(path + ": unknown extension \"" + fs::path(path).extension().string() +
                       "\" (supported: " + kSupported + ")");
  }

  tuft::HeadMesh head;
  {
    MessageCapture capture;
    if (format == "PLY") {
      // Our check first: vtkPLYReader's own reading of the header is not safe on any bytes.
      PlyCheck(path).run();
      if (!vtkPLYReader::CanReadFile(path.c_str()))
        throw InvalidInput(path + ": not a PLY file (bad header)");
    }
    if (format == "STL") checkStlSize(path);
    if (format == "OBJ") checkObj(path);
    if (format == "VTP") checkVtpSizes(path);
    // What the checks cannot see, sizes read from inside the data (the cell offsets of a .vtp,
    // say), can still make the reader ask for more memory than there is: a refusal too.
    try {
      reader->Update();
    } catch (const std::bad_alloc&) {
      throw InvalidInput(path + ": cannot be read as " + format +
                         ": it asks for more memory than there is (a corrupt size or count)");
    }
    if (!capture.empty() || reader->GetErrorCode() != 0)
      throw InvalidInput(path + ": cannot be read as " + format + ": " + capture.first());
    vtkSmartPointer<vtkPolyData> surface =
        checkedSurface(vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0)), path);
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetInputData(surface);
    triangulate->PassVertsOff();
    triangulate->PassLinesOff();
    triangulate->Update();
    if (!capture.empty()) throw InvalidInput(path + ": cannot be triangulated: " + capture.first());
    head = toHeadMesh(triangulate->GetOutput(), path);
  }
  if (head.triangles.empty())
    throw InvalidInput(path + ": not a triangle mesh (the " + format + " file has no polygons)");
  orientHead(head, up, front);
  validateHead(head, path);
  return head;
}

std::string dataDirectory() {
  const char* env = std::getenv("TUFT_DATA_DIR");
  if (env && *env) return env;
  return TUFT_DEFAULT_DATA_DIR;
}

std::vector<std::string> builtinHeads() {
  std::vector<std::string> names;
  const fs::path dir = fs::path(dataDirectory()) / "heads";
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path p = it->path();
    if (lowercase(p.extension().string()) != ".ply") continue;
    fs::path json = p;
    json.replace_extension(".json");
    if (fs::is_regular_file(json, ec)) names.push_back(p.stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

tuft::HeadMesh loadBuiltinHead(const std::string& name) {
  const std::vector<std::string> names = builtinHeads();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InvalidInput("head \"" + name + "\": no such builtin head (available: " +
                       (list.empty() ? "none in " + dataDirectory() + "/heads" : list) + ")");
  }
  const fs::path dir = fs::path(dataDirectory()) / "heads";
  const std::string jsonPath = (dir / (name + ".json")).string();
  nlohmann::json meta;
  try {
    std::ifstream in(jsonPath);
    meta = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(jsonPath + ": not valid JSON: " + e.what());
  }
  const auto axis = [&](const char* key, const char* fallback) {
    if (!meta.contains(key)) return parseAxis(fallback, jsonPath + ": " + key);
    if (!meta[key].is_string()) throw InvalidInput(jsonPath + ": " + key + ": not a string");
    return parseAxis(meta[key].get<std::string>(), jsonPath + ": " + key);
  };
  const tuft::Axis up = axis("up", "+z");
  const tuft::Axis front = axis("front", "-y");
  const nlohmann::json& c = meta["center"];
  if (!c.is_array() || c.size() != 3 || !c[0].is_number() || !c[1].is_number() || !c[2].is_number())
    throw InvalidInput(jsonPath + ": center: expected an array of 3 numbers");

  tuft::HeadMesh head = readHeadFile((dir / (name + ".ply")).string(), up, front);
  head.name = name;
  // The stored H is in the file's frame, like the vertices: rotate it the same way.
  tuft::HeadMesh centerOnly;
  centerOnly.center = Vec3(c[0].get<double>(), c[1].get<double>(), c[2].get<double>());
  orientHead(centerOnly, up, front);
  head.center = centerOnly.center;
  validateHead(head, name);
  return head;
}

tuft::HeadMesh loadHead(const tuft::HeadReference& ref, const std::string& projectDir) {
  const tuft::Axis up = parseAxis(ref.up, "head.up");
  const tuft::Axis front = parseAxis(ref.front, "head.front");
  tuft::HeadMesh head;
  const bool builtin = ref.path.empty();
  if (builtin) {
    if (ref.builtin.empty()) throw InvalidInput("head: neither a builtin name nor a path is set");
    head = loadBuiltinHead(ref.builtin);
    orientHead(head, up, front);
  } else {
    fs::path file(ref.path);
    if (file.is_relative() && !projectDir.empty()) file = fs::path(projectDir) / file;
    head = readHeadFile(file.string(), up, front);
  }
  if (!isIdentity(ref.transform)) applyTransform(head, ref.transform, builtin);
  if (ref.center)
    head.center = *ref.center;
  else if (!builtin)
    head.center = fitCraniumCenter(head);
  validateHead(head, head.name);
  return head;
}

vtkSmartPointer<vtkPolyData> headToPolyData(const tuft::HeadMesh& head) {
  validateHead(head, head.name.empty() ? "head" : head.name);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(head.vertices.size()));
  for (std::size_t i = 0; i < head.vertices.size(); ++i) {
    const Vec3& v = head.vertices[i];
    points->SetPoint(static_cast<vtkIdType>(i), v.x, v.y, v.z);
  }
  // Area-weighted vertex normals: the cross product's length is twice the area.
  std::vector<Vec3> normals(head.vertices.size(), Vec3(0.0));
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(head.triangles.size()),
                       static_cast<vtkIdType>(head.triangles.size() * 3));
  for (const auto& t : head.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
    const Vec3 n = glm::cross(head.vertices[t[1]] - head.vertices[t[0]],
                              head.vertices[t[2]] - head.vertices[t[0]]);
    for (std::uint32_t index : t) normals[index] += n;
  }
  vtkNew<vtkDoubleArray> normalArray;
  normalArray->SetName("Normals");
  normalArray->SetNumberOfComponents(3);
  normalArray->SetNumberOfTuples(static_cast<vtkIdType>(normals.size()));
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const double len = glm::length(normals[i]);
    const Vec3 n = len > 0 ? normals[i] / len : Vec3(0, 0, 1);
    normalArray->SetTuple3(static_cast<vtkIdType>(i), n.x, n.y, n.z);
  }
  data->SetPoints(points);
  data->SetPolys(polys);
  data->GetPointData()->SetNormals(normalArray);
  return data;
}

} // namespace tuft::vtk
