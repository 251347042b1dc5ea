#include "messages.h"

#include <algorithm>
#include <cstdio>
#include <new>
#include <stdexcept>
#include <system_error>

namespace tuft::cli {

namespace {

std::string hexByte(unsigned char byte) {
  char text[5];
  std::snprintf(text, sizeof text, "\\x%02X", byte);
  return text;
}

// The length of the UTF-8 sequence at `at` and its code point; 0 when it is not one
// (overlong, a surrogate, beyond U+10FFFF, cut short).
std::size_t utf8Sequence(std::string_view text, std::size_t at, char32_t& code) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  std::size_t length = 0;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
    code = lead & 0x1F;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    code = lead & 0x0F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    code = lead & 0x07;
  } else {
    return 0;
  }
  if (at + length > text.size()) return 0;
  for (std::size_t i = 1; i < length; ++i) {
    if ((byte(at + i) & 0xC0) != 0x80) return 0;
    code = (code << 6) | (byte(at + i) & 0x3F);
  }
  const char32_t least = length == 3 ? 0x800 : length == 4 ? 0x10000 : 0x80;
  if (code < least || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return length;
}

bool reordersOrControls(char32_t code) {
  return (code >= 0x80 && code <= 0x9F) || (code >= 0x202A && code <= 0x202E) ||
         (code >= 0x2066 && code <= 0x2069);
}

} // namespace

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte >= 0x20 && byte < 0x7F) {
      out += static_cast<char>(byte);
      ++i;
      continue;
    }
    if (byte < 0x80) {
      switch (byte) {
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      case 0x1B:
        out += "\\e";
        break;
      default:
        out += hexByte(byte);
      }
      ++i;
      continue;
    }
    char32_t code = 0;
    const std::size_t length = utf8Sequence(text, i, code);
    if (length == 0) {
      out += hexByte(byte);
      ++i;
    } else if (reordersOrControls(code)) {
      char escaped[12];
      std::snprintf(escaped, sizeof escaped, "\\u{%04X}", static_cast<unsigned>(code));
      out += escaped;
      i += length;
    } else {
      out.append(text.substr(i, length));
      i += length;
    }
  }
  return out;
}

std::string shortened(std::string_view text, std::size_t limit) {
  if (text.size() <= limit) return std::string(text);
  std::size_t cut = limit;
  // Not inside a UTF-8 sequence: back to the start of the character the cut falls in.
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return std::string(text.substr(0, cut)) + "... (" + std::to_string(text.size()) + " bytes)";
}

std::string withShortenedArguments(std::string message,
                                   const std::vector<EchoedArgument>& arguments) {
  std::vector<const EchoedArgument*> order;
  for (const EchoedArgument& argument : arguments)
    if (argument.text.size() > argument.limit) order.push_back(&argument);
  std::stable_sort(order.begin(), order.end(),
                   [](const auto* a, const auto* b) { return a->text.size() > b->text.size(); });
  for (const EchoedArgument* argument : order) {
    const std::string replacement = shortened(argument->text, kMaxEchoedValue);
    for (std::size_t at = message.find(argument->text); at != std::string::npos;
         at = message.find(argument->text, at + replacement.size())) {
      message.replace(at, argument->text.size(), replacement);
    }
  }
  return message;
}

std::string describeUnexpected(const std::exception& error, const std::string& file,
                               const std::string& command) {
  const std::string start = file + ": cannot " + command + " it: ";
  if (dynamic_cast<const std::bad_alloc*>(&error) || dynamic_cast<const std::length_error*>(&error))
    return start + "out of memory";
  if (const auto* system = dynamic_cast<const std::system_error*>(&error))
    return start + system->code().message();
  return start + "an internal error";
}

} // namespace tuft::cli
