#include "head_check.h"

#include "tuft/error.h"

#include <vtkNew.h>
#include <vtkType.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

namespace tuft::vtk::detail {

namespace {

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

} // namespace tuft::vtk::detail
