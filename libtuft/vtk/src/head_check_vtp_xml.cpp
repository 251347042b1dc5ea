// The structure of a .vtp file's XML, checked with expat before any VTK code parses it
// (docs/reliability.md, "Readers"). VTK's vtkXMLDataParser builds a tree of vtkXMLDataElement
// objects from the same expat events and has no limit of its own: the tree is freed
// recursively (200 000 nested elements overflow the stack), each attribute is looked up among
// the element's earlier ones as it is stored (quadratic in their number), and the file is
// given to expat in small pieces, so that one long token (a 12 MB attribute, a comment without
// its end) is scanned again from its start with every piece (quadratic in its length). This
// pass gives expat the same bytes in one piece, counts as it goes and stops at the first limit.

#include "head_check.h"

#include "tuft/error.h"

#include <expat.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string>
#include <utility>

namespace tuft::vtk::detail {

namespace {

struct XmlPass {
  XML_Parser parser = nullptr;
  std::string reason;       // why the pass stopped at a limit; empty while within them
  unsigned long line = 0;   // where
  int depth = 0;            // elements open
  std::size_t elements = 0; // elements started
  XML_Index eventEnd = 0;   // the byte after the last event, to measure a token that fails
};

void stop(XmlPass& pass, const std::string& reason) {
  if (!pass.reason.empty()) return;
  pass.reason = reason;
  pass.line = static_cast<unsigned long>(XML_GetCurrentLineNumber(pass.parser));
  XML_StopParser(pass.parser, XML_FALSE);
}

// Every event: a markup token (a tag, comment, declaration or processing instruction) longer
// than kMaxVtpMarkupBytes is refused; character data are reported line by line and piece by
// piece, also by VTK's parser, and are not limited here.
void event(XmlPass& pass, bool markup) {
  const XML_Index start = XML_GetCurrentByteIndex(pass.parser);
  const int count = XML_GetCurrentByteCount(pass.parser);
  if (start >= 0) pass.eventEnd = std::max(pass.eventEnd, start + count);
  if (markup && static_cast<std::size_t>(count) > kMaxVtpMarkupBytes)
    stop(pass, "an XML tag, comment or declaration of " + std::to_string(count) +
                   " bytes, more than " + std::to_string(kMaxVtpMarkupBytes));
}

std::string quoted(const char* text) {
  std::string name(text, std::min<std::size_t>(std::strlen(text), 40));
  for (char& c : name)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  return name;
}

void XMLCALL startElement(void* data, const XML_Char* name, const XML_Char** attributes) {
  auto& pass = *static_cast<XmlPass*>(data);
  if (++pass.depth > kMaxVtpDepth)
    return stop(pass, "XML elements nest deeper than " + std::to_string(kMaxVtpDepth) + " levels");
  if (++pass.elements > kMaxVtpElements)
    return stop(pass, "more than " + std::to_string(kMaxVtpElements) + " XML elements");
  std::size_t count = 0;
  for (const XML_Char** a = attributes; a[0] && a[1]; a += 2, ++count) {
    const std::size_t length = std::strlen(a[1]);
    if (length > kMaxVtpAttributeBytes)
      return stop(pass, "the attribute \"" + quoted(a[0]) + "\" of <" + quoted(name) + "> is " +
                            std::to_string(length) + " bytes long, more than " +
                            std::to_string(kMaxVtpAttributeBytes));
  }
  if (count > kMaxVtpAttributes)
    return stop(pass, "<" + quoted(name) + "> has " + std::to_string(count) +
                          " attributes, more than " + std::to_string(kMaxVtpAttributes));
  event(pass, true); // long names and white space
}

void XMLCALL endElement(void* data, const XML_Char*) {
  auto& pass = *static_cast<XmlPass*>(data);
  event(pass, true);
  --pass.depth;
}

void XMLCALL characterData(void* data, const XML_Char*, int) {
  event(*static_cast<XmlPass*>(data), false);
}

// Comments, processing instructions, the XML declaration, CDATA markers: all other markup.
void XMLCALL otherMarkup(void* data, const XML_Char*, int) {
  event(*static_cast<XmlPass*>(data), true);
}

// A document type declaration can define entities that expand in attributes and text; no VTK
// file has one.
void XMLCALL doctype(void* data, const XML_Char*, const XML_Char*, const XML_Char*, int) {
  stop(*static_cast<XmlPass*>(data),
       "a document type declaration (<!DOCTYPE>), which VTK files do not have");
}

// The bytes VTK's parser gives expat (vtkXMLDataParser::ParseBuffer): the file up to the
// first "<AppendedData" anywhere in it, that element's start tag up to its '>', then "/>" to
// close it (or ">" after a "/") and "\n</VTKFile>\n"; the appended data are never parsed.
// Returned as the length of the file's part and what follows it.
std::pair<std::size_t, std::string> xmlPart(const std::string& data) {
  static const std::string marker = "<AppendedData";
  const std::size_t at = data.find(marker);
  if (at == std::string::npos) return {data.size(), ""};
  const std::size_t tagEnd = std::min(data.find('>', at + marker.size()), data.size());
  return {tagEnd, std::string(data[tagEnd - 1] == '/' ? "" : "/") + ">\n</VTKFile>\n"};
}

} // namespace

void checkVtpXml(const std::string& path, const std::string& data) {
  const auto [length, ending] = xmlPart(data);
  XmlPass pass;
  pass.parser = XML_ParserCreate(nullptr);
  if (!pass.parser) throw InvalidInput(path + ": cannot be read as VTP: out of memory");
  XML_SetUserData(pass.parser, &pass);
  XML_SetElementHandler(pass.parser, startElement, endElement);
  XML_SetCharacterDataHandler(pass.parser, characterData);
  XML_SetDefaultHandlerExpand(pass.parser, otherMarkup);
  XML_SetStartDoctypeDeclHandler(pass.parser, doctype);

  // In pieces of at most 256 MiB (expat takes an int length), the ending last; a token split
  // between two pieces is scanned twice at most.
  constexpr std::size_t kPiece = std::size_t(1) << 28;
  XML_Status status = XML_STATUS_OK;
  for (std::size_t pos = 0; status == XML_STATUS_OK && pos < length;) {
    const std::size_t size = std::min(kPiece, length - pos);
    status = XML_Parse(pass.parser, data.data() + pos, static_cast<int>(size), XML_FALSE);
    pos += size;
  }
  if (status == XML_STATUS_OK)
    status = XML_Parse(pass.parser, ending.data(), static_cast<int>(ending.size()), XML_TRUE);
  const std::size_t xmlSize = length + ending.size();
  std::string reason = pass.reason;
  unsigned long line = pass.line;
  if (reason.empty() && status != XML_STATUS_OK) {
    // A syntax error is the reader's to report, in its own words, unless the token it is in
    // is one VTK's parser would scan again and again on its way there: the bytes from the end
    // of the last complete event to the error (to the end, for a token never closed).
    const XML_Error error = XML_GetErrorCode(pass.parser);
    const XML_Index at = XML_GetCurrentByteIndex(pass.parser);
    const bool unclosed = error == XML_ERROR_UNCLOSED_TOKEN || error == XML_ERROR_PARTIAL_CHAR ||
                          error == XML_ERROR_UNCLOSED_CDATA_SECTION;
    const XML_Index end = unclosed ? static_cast<XML_Index>(xmlSize) : at;
    if (end - pass.eventEnd > static_cast<XML_Index>(kMaxVtpMarkupBytes)) {
      reason = "an XML tag, comment or declaration longer than " +
               std::to_string(kMaxVtpMarkupBytes) + " bytes";
      line = static_cast<unsigned long>(XML_GetCurrentLineNumber(pass.parser));
    }
  }
  XML_ParserFree(pass.parser);
  if (!reason.empty()) throw InvalidInput(path + ": line " + std::to_string(line) + ": " + reason);
}

} // namespace tuft::vtk::detail
