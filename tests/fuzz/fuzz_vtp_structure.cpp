//! \file fuzz_vtp_structure.cpp
//! Structure-aware fuzz target of the .vtp head reader (docs/reliability.md, "Fuzzing"): the
//! input bytes are not the file but the choices that build one, so that every run is a
//! well-formed VTKFile whose structure is hostile: nesting depth, sibling elements, attribute
//! counts and lengths, long comments, a document type declaration, NumberOfPoints and
//! NumberOfPolys, extra point, cell and field data arrays with any NumberOfComponents and
//! NumberOfTuples, ASCII, inline base64 or appended (raw or base64) data, zlib compression and
//! the size words of the binary data, right or wrong. The file goes through the same reading
//! and use as fuzz_head_vtp (readAndUseHead); besides, a file beyond one of the XML limits
//! (head_check.h) must be refused.

#include "fuzz_check.h"
#include "fuzz_head.h"

#include <zlib.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace {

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
  //! One of `options`, or, for the byte value just past them, a raw 32-bit word.
  template <std::size_t N> std::uint64_t pick(const std::uint64_t (&options)[N]) {
    const std::size_t k = byte() % (N + 1);
    return k < N ? options[k] : word();
  }

private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

struct Settings {
  bool bigEndian = false;
  bool header64 = false;
  bool compressed = false;
  bool appendedBase64 = false;
  bool wrongSizes = false; // size words that do not match the data
};

std::string base64(const std::string& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
    out += alphabet[v >> 18 & 63];
    out += alphabet[v >> 12 & 63];
    out += i + 1 < bytes.size() ? alphabet[v >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? alphabet[v & 63] : '=';
  }
  return out;
}

std::string headerWord(std::uint64_t value, const Settings& s) {
  const int size = s.header64 ? 8 : 4;
  std::string out(static_cast<std::size_t>(size), '\0');
  for (int b = 0; b < size; ++b)
    out[static_cast<std::size_t>(s.bigEndian ? size - 1 - b : b)] =
        static_cast<char>(value >> (8 * b) & 0xff);
  return out;
}

// The binary form of an array's bytes as VTK writes it: a size word and the bytes, or a
// compression header (one block) and the zlib stream. `claim` replaces the sizes when the
// settings ask for wrong ones.
std::string binaryBlock(const std::string& bytes, const Settings& s, std::uint64_t claim) {
  if (!s.compressed) return headerWord(s.wrongSizes ? claim : bytes.size(), s) + bytes;
  uLongf length = compressBound(static_cast<uLong>(bytes.size()));
  std::string packed(length, '\0');
  compress(reinterpret_cast<Bytef*>(&packed[0]), &length,
           reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uLong>(bytes.size()));
  packed.resize(length);
  const std::uint64_t blocks = bytes.empty() ? 0 : 1;
  return headerWord(s.wrongSizes ? claim : blocks, s) + headerWord(bytes.size(), s) +
         headerWord(bytes.size(), s) + (blocks ? headerWord(packed.size(), s) : std::string()) +
         packed;
}

struct Array {
  std::string type;
  std::string name;
  std::uint64_t components = 1;
  std::uint64_t tuples = 0; // written as NumberOfTuples when `withTuples`
  bool withTuples = false;
  int format = 0;             // 0 ascii, 1 inline binary, 2 appended
  std::vector<double> values; // what the data hold (as many as the file gets)
};

int wordBytes(const std::string& type) {
  if (type == "Float64" || type == "Int64" || type == "UInt64") return 8;
  if (type == "Float32" || type == "Int32" || type == "UInt32") return 4;
  if (type == "Int16" || type == "UInt16") return 2;
  return 1;
}

std::string rawValues(const Array& a, const Settings& s) {
  const int size = wordBytes(a.type);
  std::string out;
  for (double v : a.values) {
    std::uint64_t bits = 0;
    if (a.type == "Float64") {
      std::memcpy(&bits, &v, 8);
    } else if (a.type == "Float32") {
      const float f = static_cast<float>(v);
      std::uint32_t b32 = 0;
      std::memcpy(&b32, &f, 4);
      bits = b32;
    } else {
      bits = static_cast<std::uint64_t>(static_cast<std::int64_t>(v));
    }
    for (int b = 0; b < size; ++b)
      out += static_cast<char>(bits >> (8 * (s.bigEndian ? size - 1 - b : b)) & 0xff);
  }
  return out;
}

class Builder {
public:
  Builder(Choices& c, const Settings& s) : c_(c), s_(s) {}

  // The <DataArray> element of `a`; its appended bytes go to appended_.
  std::string dataArray(const Array& a) {
    std::string xml = "<DataArray type=\"" + a.type + "\" Name=\"" + a.name +
                      "\" NumberOfComponents=\"" + std::to_string(a.components) + "\"";
    if (a.withTuples) xml += " NumberOfTuples=\"" + std::to_string(a.tuples) + "\"";
    const std::uint64_t claim = c_.pick(kClaims);
    if (a.format == 2) {
      const std::string block = binaryBlock(rawValues(a, s_), s_, claim);
      xml += " format=\"appended\" offset=\"" + std::to_string(appended_.size()) + "\"/>\n";
      appended_ += s_.appendedBase64 ? base64(block) : block;
      return xml;
    }
    if (a.format == 1) {
      std::string text;
      if (s_.compressed) {
        text = base64(binaryBlock(rawValues(a, s_), s_, claim));
      } else {
        // VTK encodes the size word and the data separately.
        const std::string bytes = rawValues(a, s_);
        text = base64(headerWord(s_.wrongSizes ? claim : bytes.size(), s_)) + base64(bytes);
      }
      return xml + " format=\"binary\">" + text + "</DataArray>\n";
    }
    std::string text;
    for (double v : a.values) text += std::to_string(v) + " ";
    return xml + " format=\"ascii\">" + text + "</DataArray>\n";
  }

  std::string appended() const { return appended_; }
  bool hasAppended() const { return !appended_.empty(); }

  static constexpr std::uint64_t kClaims[] = {0, 1, 2, 0xffffffffu, 1u << 30};

private:
  Choices& c_;
  const Settings& s_;
  std::string appended_;
};

constexpr std::uint64_t kPointCounts[] = {4, 0, 3, 5, 1000, 20000000, 20000001, 2147483648u};
constexpr std::uint64_t kPolyCounts[] = {4, 0, 1, 2, 20000001};
constexpr std::uint64_t kComponents[] = {1, 3, 4, 9, 1024, 1025, 100000000, 0};
constexpr std::uint64_t kTuples[] = {4, 0, 1, 20000000, 20000001, 4294967295u};
constexpr std::uint64_t kDepths[] = {0, 1, 26, 27, 28, 1000, 200000};
constexpr std::uint64_t kSiblings[] = {0, 1, 9980, 10001};
constexpr std::uint64_t kAttributes[] = {0, 1, 64, 65, 150000};
constexpr std::uint64_t kAttributeLengths[] = {0, 10, 4096, 4097, 70000};
constexpr std::uint64_t kCommentLengths[] = {0, 10, 65000, 70000};
const char* const kTypes[] = {"Float32", "Float64", "Int32",  "Int64", "UInt8",
                              "UInt64",  "Int16",   "String", "Bit",   "Nonsense"};

// The tetrahedron's points and faces, repeated as far as the counts ask (a few thousand
// values at most: larger counts get data shorter than they declare).
constexpr double kTetra[] = {0, 0, 0, 10, 0, 0, 0, 10, 0, 0, 0, 10};
constexpr int kFaces[] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
constexpr std::size_t kMaxWritten = 3000;

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Choices c(data, size);
  Settings s;
  const std::uint8_t flags = c.byte();
  s.bigEndian = flags & 1;
  s.header64 = flags & 2;
  s.compressed = flags & 4;
  s.appendedBase64 = flags & 8;
  s.wrongSizes = flags & 16;
  const bool doctype = flags & 32;
  const bool unclosedComment = flags & 64;
  const int pointsFormat = c.byte() % 3;

  const std::uint64_t points = c.pick(kPointCounts);
  const std::uint64_t polys = c.pick(kPolyCounts);
  const std::uint64_t depth = c.pick(kDepths) % 300001;
  const std::uint64_t siblings = c.pick(kSiblings) % 20001;
  const std::uint64_t attributes = c.pick(kAttributes) % 200001;
  const std::uint64_t attributeLength = c.pick(kAttributeLengths) % 100001;
  const std::uint64_t commentLength = c.pick(kCommentLengths) % 100001;
  const int extraArrays = c.byte() % 4;

  Builder b(c, s);
  std::string piece;
  Array pointsArray{"Float32", "Points", 3, points, false, pointsFormat, {}};
  if (c.byte() & 1) pointsArray.type = "Float64";
  for (std::size_t i = 0; i < points * 3 && i < kMaxWritten; ++i)
    pointsArray.values.push_back(kTetra[i % 12]);
  piece += "<Points>\n" + b.dataArray(pointsArray) + "</Points>\n";
  Array connectivity{"Int64", "connectivity", 1, 0, false, pointsFormat, {}};
  Array offsets{"Int64", "offsets", 1, 0, false, pointsFormat, {}};
  for (std::size_t i = 0; i < polys && 3 * i < kMaxWritten; ++i) {
    for (int k = 0; k < 3; ++k) connectivity.values.push_back(kFaces[(3 * i + k) % 12]);
    offsets.values.push_back(static_cast<double>(3 * (i + 1)));
  }
  piece += "<Polys>\n" + b.dataArray(connectivity) + b.dataArray(offsets) + "</Polys>\n";

  std::string pointData, cellData, fieldData;
  for (int i = 0; i < extraArrays; ++i) {
    Array a;
    a.type = kTypes[c.byte() % (sizeof kTypes / sizeof kTypes[0])];
    a.name = "extra" + std::to_string(i);
    a.components = c.pick(kComponents) % 4294967296u;
    a.format = c.byte() % 3;
    const int group = c.byte() % 3;
    std::uint64_t tuples = group == 0 ? points : group == 1 ? polys : c.pick(kTuples);
    a.withTuples = group == 2;
    a.tuples = tuples;
    if (a.components <= 1025)
      for (std::size_t k = 0; k < tuples * a.components && k < kMaxWritten; ++k)
        a.values.push_back(k % 7);
    (group == 0 ? pointData : group == 1 ? cellData : fieldData) += b.dataArray(a);
  }

  std::string attributeText;
  for (std::uint64_t i = 0; i < attributes; ++i)
    attributeText += " a" + std::to_string(i) + "=\"\"";
  if (attributeLength > 0) attributeText += " long=\"" + std::string(attributeLength, 'x') + "\"";

  std::string xml = "<?xml version=\"1.0\"?>\n";
  if (doctype) xml += "<!DOCTYPE VTKFile [<!ENTITY e \"entity\">]>\n";
  xml += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"";
  xml += s.bigEndian ? "BigEndian" : "LittleEndian";
  xml += "\" header_type=\"";
  xml += s.header64 ? "UInt64" : "UInt32";
  xml += "\"";
  if (s.compressed) xml += " compressor=\"vtkZLibDataCompressor\"";
  xml += ">\n";
  if (commentLength > 0) xml += "<!--" + std::string(commentLength, 'c') + " -->\n";
  xml += "<PolyData>\n";
  if (!fieldData.empty()) xml += "<FieldData>\n" + fieldData + "</FieldData>\n";
  // Nesting and siblings beside the Piece, where the reader does not look for data.
  for (std::uint64_t i = 0; i < depth; ++i) xml += "<n>";
  for (std::uint64_t i = 0; i < depth; ++i) xml += "</n>";
  for (std::uint64_t i = 0; i < siblings; ++i) xml += "<s/>";
  xml += "<Piece NumberOfPoints=\"" + std::to_string(points) + "\" NumberOfPolys=\"" +
         std::to_string(polys) + "\"" + attributeText + ">\n";
  if (!pointData.empty()) xml += "<PointData>\n" + pointData + "</PointData>\n";
  if (!cellData.empty()) xml += "<CellData>\n" + cellData + "</CellData>\n";
  xml += piece + "</Piece>\n</PolyData>\n";
  if (b.hasAppended()) {
    xml += "<AppendedData encoding=\"";
    xml += s.appendedBase64 ? "base64" : "raw";
    xml += "\">\n_" + b.appended() + "\n</AppendedData>\n";
  }
  if (unclosedComment)
    xml += "<!--" + std::string(70000, 'x');
  else
    xml += "</VTKFile>\n";

  const bool refused =
      !tuft::fuzz::readAndUseHead(reinterpret_cast<const std::uint8_t*>(xml.data()), xml.size());
  // Beyond the XML limits (head_check.h: depth 32, counting VTKFile, PolyData and <n>; 10 000
  // elements; 64 attributes of 4096 bytes; 65 536 bytes a tag or comment) the file is refused.
  const std::uint64_t elements = 4 + depth + siblings;
  const bool beyond = depth + 2 > 32 || elements > 10000 || attributes + 2 > 64 ||
                      attributeLength > 4096 || commentLength + 8 > 65536 || doctype ||
                      (unclosedComment && !b.hasAppended());
  if (beyond) tuft::fuzz::check(refused, "a .vtp beyond the XML limits is refused");
  return 0;
}
