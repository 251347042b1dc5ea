#include "head_check.h"

#include "tuft/error.h"

#include <vtkNew.h>
#include <vtkType.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace tuft::vtk::detail {

namespace {

// The most bytes a zlib stream gives for each of its own: deflate's longest match (258 bytes)
// takes two bits at the least, 1032 bytes a byte (RFC 1951, section 3.2.5). The data of a
// compressed array (vtkZLibDataCompressor) are never more than this times their size.
constexpr double kMaxZlibRatio = 1032;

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

// A name from the file, for a message: printable and short.
std::string printable(const std::string& text) {
  std::string out = text.substr(0, 40);
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  return text.size() > 40 ? out + "..." : out;
}

// The tuples vtkXMLPolyDataReader allocates for the data array `e` before it reads its data,
// from the counts the file declares, or -1 when it sizes the array otherwise (connectivity,
// from the offsets' data) or does not read it: the first child of <Points> and the arrays of
// <PointData> get the Piece's NumberOfPoints, those of <CellData> its cells, the offsets of
// <Verts>, <Lines>, <Strips> and <Polys> their NumberOf...; those of <FieldData> their own
// NumberOfTuples (vtkXMLReader::ReadFieldData). Counts are read as the reader reads them.
double tuplesAllocated(vtkXMLDataElement* e) {
  vtkXMLDataElement* parent = e->GetParent();
  if (!parent || !parent->GetName()) return -1;
  const auto count = [](vtkXMLDataElement* element, const std::string& attribute) {
    long long n = 0;
    return element && element->GetScalarAttribute(attribute.c_str(), n) && n > 0
               ? static_cast<double>(n)
               : 0.0;
  };
  const std::string group = parent->GetName();
  if (group == "FieldData") return count(e, "NumberOfTuples");
  vtkXMLDataElement* piece = parent->GetParent();
  if (!piece || !piece->GetName() || std::string(piece->GetName()) != "Piece") return -1;
  if (group == "Points" || group == "PointData") return count(piece, "NumberOfPoints");
  if (group == "CellData")
    return count(piece, "NumberOfVerts") + count(piece, "NumberOfLines") +
           count(piece, "NumberOfStrips") + count(piece, "NumberOfPolys");
  const char* name = e->GetAttribute("Name");
  if ((group == "Verts" || group == "Lines" || group == "Strips" || group == "Polys") && name &&
      std::string(name) == "offsets")
    return count(piece, "NumberOf" + group);
  return -1;
}

// Bytes per value of an array of `e`'s type: in the file at least (a string ends in a byte at
// least, a bit array holds 8 per byte), and in memory once read (a vtkStringArray holds a
// std::string per value). An unknown type is refused by the reader before it allocates.
double fileBytes(vtkXMLDataElement* e) {
  const char* typeText = e->GetAttribute("type");
  const std::string type = typeText ? typeText : "";
  if (type == "Int16" || type == "UInt16") return 2;
  if (type == "Int32" || type == "UInt32" || type == "Float32") return 4;
  if (type == "Int64" || type == "UInt64" || type == "Float64" || type == "IdType") return 8;
  if (type == "Bit") return 1.0 / 8;
  return 1;
}
double memoryBytes(vtkXMLDataElement* e) {
  const char* typeText = e->GetAttribute("type");
  if (typeText && std::string(typeText) == "String") return sizeof(std::string);
  return fileBytes(e);
}

// Any count the file gives, in full (a cast to an integer type could overflow).
std::string integer(double v) {
  char text[400];
  std::snprintf(text, sizeof text, "%.0f", v);
  return text;
}

// NumberOfComponents as vtkXMLReader::CreateArray reads it (1 when absent or not positive).
int componentsOf(vtkXMLDataElement* e) {
  int components = 1;
  if (!e->GetScalarAttribute("NumberOfComponents", components) || components < 1) components = 1;
  return components;
}

// "<tuples> tuples of <components> components", for a message.
std::string declaredCount(vtkXMLDataElement* e, double tuples) {
  return integer(tuples) + " tuples of " + std::to_string(componentsOf(e)) + " components";
}

// The bytes of the data of an array the reader sizes from the declared counts (`tuples`, from
// tuplesAllocated), as VTK's writers write them (a bit array rounded up to whole bytes); -1
// when unknown: no declared count, a String array (its values have any length) or components
// beyond the limit (refused by checkArray).
double declaredFileBytes(vtkXMLDataElement* e, double tuples) {
  const char* type = e->GetAttribute("type");
  if (tuples < 0 || (type && std::string(type) == "String") || componentsOf(e) > kMaxVtpComponents)
    return -1;
  return std::ceil(tuples * componentsOf(e) * fileBytes(e));
}

// Refuses the data array `e` when what the reader would allocate for it (`tuples` of its
// NumberOfComponents, read as vtkXMLReader::CreateArray reads it) exceeds the limits or the
// `available` bytes its data in the file can give; adds it to `totalBytes`.
void checkArray(const std::string& path, vtkXMLDataElement* e, double tuples, double available,
                double& totalBytes) {
  if (tuples < 0) return;
  const char* nameText = e->GetAttribute("Name");
  vtkXMLDataElement* parent = e->GetParent();
  const std::string name =
      nameText ? "the data array \"" + printable(nameText) + "\""
               : "the data array of <" +
                     printable(parent && parent->GetName() ? parent->GetName() : "?") + ">";
  const auto fail = [&](const std::string& reason) {
    throw InvalidInput(path + ": " + name + " " + reason);
  };
  const int components = componentsOf(e);
  if (components > kMaxVtpComponents)
    fail("has " + std::to_string(components) + " components (NumberOfComponents), at most " +
         std::to_string(kMaxVtpComponents) + " are allowed");
  const double values = tuples * components;
  const std::string declared = declaredCount(e, tuples);
  const double memory = values * memoryBytes(e);
  if (memory > kMaxVtpArrayBytes)
    fail("would take " + integer(memory) + " bytes (" + declared + "), more than 1 GiB");
  if (values * fileBytes(e) > available)
    fail("declares " + declared + ", more than its data in the file can hold (" +
         integer(available) + " bytes at most)");
  totalBytes += memory;
  if (totalBytes > kMaxVtpTotalBytes) fail("makes the data arrays take more than 2 GiB together");
}

} // namespace

// vtkXMLPolyDataReader believes the sizes a file declares: it allocates the arrays of a Piece's
// NumberOfPoints and NumberOfPolys before reading them, and, for a compressed file, one entry
// per block, a buffer of the block size and one of each block's compressed size that each
// data array's compression header claims (a 2.8 KB file can claim 2.8 billion blocks: 11 GB
// written). So those are looked at first, and refused when the file could not hold them. The
// file is parsed by VTK's own XML data parser, so that elements, attributes and the start of
// the appended data are found exactly where the reader finds them.
void checkVtp(const std::string& path) {
  std::string data;
  {
    std::ifstream in(path, std::ios::binary);
    data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // VTK's own parser is safe only on XML within limits (head_check_vtp_xml.cpp).
  checkVtpXml(path, data);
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

  const char* compressorText = root->GetAttribute("compressor");
  const bool compressedData = compressorText && *compressorText;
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

  double totalBytes = 0;        // the arrays as allocated from their declared counts
  double totalUncompressed = 0; // the compressed arrays as their headers claim them
  for (vtkXMLDataElement* e : elements) {
    const char* nameText = e->GetAttribute("Name");
    const std::string name = nameText ? nameText : "?";
    // vtkXMLDataReader::ReadPieceData crashes (SIGSEGV) on a string array of point or cell
    // data whose values are not strings ended by 0 (found by fuzz_vtp_structure); a head has
    // no use for one.
    const char* typeText = e->GetAttribute("type");
    vtkXMLDataElement* group = e->GetParent();
    // vtkXMLReader::ReadXMLInformation crashes (SIGSEGV) on an array of field data whose type
    // it does not know or that has none, for which CreateArray gives no array (found by
    // fuzz_vtp_structure); every array the reader reads must have a type it knows.
    static const char* const kGroups[] = {"FieldData", "PointData", "CellData", "Points",
                                          "Verts",     "Lines",     "Strips",   "Polys"};
    static const char* const kTypes[] = {"Int8",    "UInt8",  "Char",   "Int16",  "UInt16",
                                         "Int32",   "UInt32", "Int64",  "UInt64", "Float32",
                                         "Float64", "IdType", "String", "Bit"};
    const auto among = [](const char* text, const auto& list) {
      for (const char* item : list)
        if (text && std::string(text) == item) return true;
      return false;
    };
    if (group && among(group->GetName(), kGroups) && !among(typeText, kTypes))
      fail(
          "the data array \"" + printable(name) + "\" of <" + group->GetName() + "> has " +
          (typeText ? "the unknown type \"" + printable(typeText) + "\"" : std::string("no type")));
    if (typeText && std::string(typeText) == "String" && group && group->GetName() &&
        (std::string(group->GetName()) == "PointData" ||
         std::string(group->GetName()) == "CellData"))
      fail("the data array \"" + printable(name) + "\" of <" + group->GetName() +
           "> is a String array, which the VTP reader cannot read safely (a head needs none)");
    // What the reader allocates for the array before it reads it (tuplesAllocated), and the
    // most the file's data can give it (`available`, in bytes), found below.
    const double tuples = tuplesAllocated(e);
    double available = 0;
    // The header's first `bytes` bytes: blocks, block size, last block size, then the
    // compressed size of each block. As vtkXMLReader::ReadArrayValues: an element with an
    // offset reads appended data, whatever its format says; one without reads its own text,
    // base64 when it says binary.
    std::function<std::string(std::size_t)> headerBytes;
    long long offset = 0;
    const char* format = e->GetAttribute("format");
    // The characters of inline data: from the end of the start tag to the next markup.
    const auto inlineText = [&]() -> std::pair<std::size_t, std::size_t> {
      const std::size_t tag = data.find('>', static_cast<std::size_t>(e->GetXMLByteIndex()));
      if (tag == std::string::npos) return {data.size(), 0};
      const std::size_t end = std::min(data.find('<', tag + 1), data.size());
      return {tag + 1, end - tag - 1};
    };
    std::size_t base64Chars = 0; // the base64 text the data can be decoded from
    if (e->GetScalarAttribute("offset", offset)) {
      if (appendedStart <= 0 || offset < 0 ||
          static_cast<unsigned long long>(appendedStart) + offset >= data.size()) {
        checkArray(path, e, tuples, 0, totalBytes);
        continue; // the reader says it
      }
      const std::size_t at = static_cast<std::size_t>(appendedStart + offset);
      headerBytes = [&, at](std::size_t bytes) {
        return appendedBase64 ? decodeBase64(data, at, bytes) : data.substr(at, bytes);
      };
      available = static_cast<double>(data.size() - at);
      if (appendedBase64) base64Chars = data.size() - at;
    } else if (format && std::string(format) == "binary") {
      const auto text = inlineText();
      if (text.first >= data.size()) {
        checkArray(path, e, tuples, 0, totalBytes);
        continue;
      }
      headerBytes = [&, text](std::size_t bytes) { return decodeBase64(data, text.first, bytes); };
      base64Chars = text.second;
      available = static_cast<double>(text.second);
    } else {
      // ASCII: a value takes a character and a separator at least.
      const double values = (static_cast<double>(inlineText().second) + 1) / 2;
      checkArray(path, e, tuples, values * fileBytes(e), totalBytes);
      continue;
    }
    if (base64Chars > 0) available = static_cast<double>(base64Chars) * 3 / 4;
    if (!compressedData) {
      // Uncompressed binary data start with their size in bytes (one header word).
      const std::string header = headerBytes(word);
      if (header.size() < word) {
        checkArray(path, e, tuples, 0, totalBytes);
        continue;
      }
      std::uint64_t size = 0;
      for (std::size_t b = 0; b < word; ++b)
        size = size << 8 | static_cast<unsigned char>(header[bigEndian ? b : word - 1 - b]);
      checkArray(path, e, tuples, std::min(available, static_cast<double>(size)), totalBytes);
      continue;
    }
    const auto wordAt = [&](const std::string& header, std::size_t w) {
      std::uint64_t value = 0;
      for (std::size_t b = 0; b < word; ++b)
        value = value << 8 |
                static_cast<unsigned char>(header[w * word + (bigEndian ? b : word - 1 - b)]);
      return value;
    };
    const std::string label = "the compressed data array \"" + printable(name) + "\"";
    const std::string header = headerBytes(3 * word);
    if (header.size() < 3 * word) {
      checkArray(path, e, tuples, 0, totalBytes);
      continue; // too short: the reader's own error
    }
    const std::uint64_t words[3] = {wordAt(header, 0), wordAt(header, 1), wordAt(header, 2)};
    if (words[0] > data.size() / word)
      fail(label + " claims " + std::to_string(words[0]) + " blocks, more than the file can hold");
    // vtkXMLDataParser::ReadCompressedData takes the size of the data to be (blocks - 1) *
    // block size + last block size: with no blocks and a partial last block that wraps to
    // almost 2^64 and it reads block 0, which does not exist; a block size of 0 divides by 0.
    if (words[0] == 0 && words[2] != 0)
      fail(label + " claims a last block of " + std::to_string(words[2]) + " bytes but no blocks");
    if (words[0] != 0 && words[1] == 0) fail(label + " claims blocks of 0 bytes");
    constexpr std::uint64_t kMaxBlockBytes = std::uint64_t(1) << 30;
    if (words[1] > kMaxBlockBytes || words[2] > kMaxBlockBytes)
      fail(label + " claims blocks of " + std::to_string(std::max(words[1], words[2])) +
           " bytes, more than 1 GiB");
    // The data decompress to at most what the header says: (blocks - 1) full blocks and the
    // last, partial or full. vtkXMLDataParser::ReadBlock allocates a block's uncompressed size
    // before it decompresses into it, whatever part of the block the array needs: the header
    // may claim no more than the array's declared size, nor more than the limits of an array
    // (and of all of them together).
    const double uncompressed =
        words[0] == 0 ? 0
                      : static_cast<double>(words[0] - 1) * static_cast<double>(words[1]) +
                            static_cast<double>(words[2] != 0 ? words[2] : words[1]);
    if (uncompressed > kMaxVtpArrayBytes)
      fail(label + " claims " + integer(uncompressed) + " bytes uncompressed, more than 1 GiB");
    const double needed = declaredFileBytes(e, tuples);
    if (needed >= 0 && uncompressed > needed)
      fail(label + " claims " + integer(uncompressed) + " bytes uncompressed, more than the " +
           integer(needed) + " bytes of its " + declaredCount(e, tuples));
    totalUncompressed += uncompressed;
    if (totalUncompressed > kMaxVtpTotalBytes)
      fail(label + " makes the compressed arrays claim more than 2 GiB uncompressed together");
    // The array's data decompress to at most kMaxZlibRatio bytes for each byte of the file
    // after its start, whatever the header says.
    checkArray(path, e, tuples, std::min(uncompressed, available * kMaxZlibRatio), totalBytes);
    // vtkXMLDataParser::ReadBlock allocates each block's compressed size before it reads.
    const std::string full = headerBytes((3 + words[0]) * word);
    if (full.size() < (3 + words[0]) * word) continue; // too short: the reader's own error
    std::uint64_t compressed = 0;
    for (std::uint64_t k = 0; k < words[0]; ++k) {
      const std::uint64_t size = wordAt(full, 3 + k);
      if (size > data.size() || (compressed += size) > data.size())
        fail(label + " claims compressed blocks of " + std::to_string(size) +
             " bytes, more than the file holds");
      // A zlib stream gives at most kMaxZlibRatio bytes for each of its own: a block that
      // claims more is not one, and its buffer would be allocated for nothing.
      const std::uint64_t blockBytes = k + 1 == words[0] && words[2] != 0 ? words[2] : words[1];
      if (static_cast<double>(blockBytes) > static_cast<double>(size) * kMaxZlibRatio)
        fail(label + " claims " + std::to_string(blockBytes) + " bytes from the " +
             std::to_string(size) + " compressed bytes of block " + std::to_string(k) +
             ", more than zlib can give (" + integer(kMaxZlibRatio) + " bytes from each)");
    }
  }
}

} // namespace tuft::vtk::detail
