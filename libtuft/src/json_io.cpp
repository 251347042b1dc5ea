#include "json_io.h"

#include "tuft/error.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string_view>
#include <unordered_set>
#include <vector>

namespace tuft::json_io {

namespace {

// The bytes a message may quote of one string or token: enough to recognise it, short enough
// that a huge value does not become a huge message.
constexpr std::size_t kQuotedBytes = 40;
constexpr std::size_t kReasonBytes = 200;

// Cuts `text` to at most `bytes` bytes without splitting a UTF-8 sequence.
std::string truncateUtf8(const std::string& text, std::size_t bytes) {
  if (text.size() <= bytes) return text;
  std::size_t end = bytes;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  return text.substr(0, end);
}

// Length of the valid UTF-8 sequence at text[i], or 0 when the byte there does not start one
// (overlong forms, surrogates and code points past U+10FFFF are not valid).
std::size_t utf8SequenceLength(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned c = byte(i);
  if (c < 0x80) return 1;
  std::size_t length = 0;
  unsigned lowest = 0, code = 0;
  if ((c & 0xE0) == 0xC0) {
    length = 2, lowest = 0x80, code = c & 0x1F;
  } else if ((c & 0xF0) == 0xE0) {
    length = 3, lowest = 0x800, code = c & 0x0F;
  } else if ((c & 0xF8) == 0xF0) {
    length = 4, lowest = 0x10000, code = c & 0x07;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    code = (code << 6) | (byte(i + k) & 0x3F);
  }
  if (code < lowest || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return length;
}

// The text with each byte that is not part of valid UTF-8 written as \xHH. nlohmann quotes the
// bytes it stopped at, which in a binary file are anything; a message must stay text that a
// terminal or a dialog shows as it is.
std::string printableUtf8(const std::string& text) {
  static const char* const digits = "0123456789ABCDEF";
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = utf8SequenceLength(text, i);
    if (length > 0) {
      out.append(text, i, length);
      i += length;
      continue;
    }
    const auto c = static_cast<unsigned char>(text[i++]);
    out += "\\x";
    out += digits[c >> 4];
    out += digits[c & 0xF];
  }
  return out;
}

// A container that is not kept, where a scalar or the other kind of container is expected,
// is stored as a NaN (which JSON text cannot hold), its sign telling an object from an array:
// a reader's message about it still says what it was ("expected a string, got an array").
Json standIn(bool isArray) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return Json(isArray ? nan : -nan);
}

// The last element of an array some of whose elements were only counted: a binary value
// (which JSON text cannot hold) of the array's length in the text.
Json countMarker(std::size_t length) {
  std::vector<std::uint8_t> bytes(sizeof length);
  std::memcpy(bytes.data(), &length, sizeof length);
  return Json::binary(std::move(bytes));
}

bool isStandIn(const Json& value, bool& isArray) {
  if (!value.is_number_float()) return false;
  const double d = value.get<double>();
  if (!std::isnan(d)) return false;
  isArray = !std::signbit(d);
  return true;
}

std::string displayPath(const std::string& path) {
  return path.empty() ? "top level" : path;
}

// Builds the document from nlohmann's SAX events. Doing it here rather than with
// Json::parse lets the reader stop at the nesting limit, refuse duplicate keys (which
// Json::parse silently resolves to the last one) and name the JSON path of a number that
// overflows, all before anything deep or large has been built; and build only what the
// document's Shape says its reader reads, so that a large value nobody reads (under an
// unknown key, say) costs no memory.
class DocumentBuilder {
public:
  enum class Failure { None, Syntax, Overflow, TooDeep, DuplicateKey };

  DocumentBuilder(Json& root, const Shape* shape) : root_(root), rootShape_(shape) {}

  bool null() {
    return scalar([] { return Json(nullptr); });
  }
  bool boolean(bool value) {
    return scalar([value] { return Json(value); });
  }
  bool number_integer(Json::number_integer_t value) {
    return scalar([value] { return Json(value); });
  }
  bool number_unsigned(Json::number_unsigned_t value) {
    return scalar([value] { return Json(value); });
  }
  bool number_float(Json::number_float_t value, const Json::string_t& /*text*/) {
    return scalar([value] { return Json(value); });
  }
  bool string(Json::string_t& value) {
    return scalar([&value] { return Json(std::move(value)); });
  }
  // The JSON reader never produces binary values; they exist for CBOR and friends.
  bool binary(Json::binary_t& /*value*/) {
    return scalar([] { return Json(nullptr); });
  }

  bool start_object(std::size_t /*size*/) { return open(false); }
  bool start_array(std::size_t /*size*/) { return open(true); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(Json::string_t& name) {
    if (skipped_ > 0) return true; // not kept: neither are its keys checked
    Frame& frame = frames_.back();
    const bool known = !frame.shape || frame.shape->member(name) != nullptr;
    // The first unknown key of an object is kept (its reader reports it); later ones are not,
    // so that an object of a million unknown keys costs no more than one.
    frame.drop = !known && frame.unknownKept;
    if (frame.drop) return true;
    if (!known) frame.unknownKept = true;
    if (!frame.keys.insert(name).second) {
      failure_ = Failure::DuplicateKey;
      failurePath_ = childPath(containerPath(), frame, name, 0);
      return false;
    }
    frame.key = std::move(name);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& /*lastToken*/,
                   const nlohmann::json::exception& error) {
    position_ = position;
    if (error.id == 406) { // out_of_range.406: a number too large for a double
      failure_ = Failure::Overflow;
      failurePath_ = skipped_ > 0 ? skippedPath_ : nextValuePath();
    } else {
      failure_ = Failure::Syntax;
      what_ = error.what();
    }
    return false;
  }

  Failure failure() const { return failure_; }
  const std::string& failurePath() const { return failurePath_; }
  std::size_t position() const { return position_; }
  const std::string& what() const { return what_; }

private:
  struct Frame {
    Json* value;                          // the open array or object
    const Shape* shape;                   // what of it is kept (nullptr: everything)
    std::unordered_set<std::string> keys; // keys seen so far (objects)
    std::string key;                      // the key of the value being read (objects)
    bool wrong = false;       // (arrays) an element of the wrong kind is kept: later ones are not
    std::size_t counted = 0;  // (arrays) elements counted but not kept (elementCount)
    bool unknownKept = false; // (objects) an unknown key is kept: later ones are not
    bool drop = false;        // (objects) the value being read is not stored at all
  };

  // What becomes of the next value: stored as it comes (with the shape of what is under it),
  // stored as a discarded value (its place stays, its content is never read), only counted
  // (an array's element that is never read), or not stored at all.
  enum class Fate { Keep, Discard, Count, Drop };
  struct Next {
    Fate fate = Fate::Keep;
    const Shape* shape = nullptr;
  };

  Next next() const {
    if (frames_.empty()) return {Fate::Keep, rootShape_};
    const Frame& top = frames_.back();
    if (!top.shape) return {Fate::Keep, nullptr};
    if (top.value->is_array()) {
      if (top.wrong || top.value->size() >= top.shape->maxElements) return {Fate::Count, nullptr};
      return {Fate::Keep, top.shape->element};
    }
    if (top.drop) return {Fate::Drop, nullptr};
    const Shape* member = top.shape->member(top.key);
    if (!member) return {Fate::Discard, nullptr};
    return {Fate::Keep, member};
  }

  static bool fits(const Shape* shape, Shape::Kind kind) {
    return !shape || shape->kind == Shape::Kind::Any || shape->kind == kind;
  }

  // A value of the wrong kind is kept (its reader reports it). In an array of containers,
  // read one element after the other, the elements after it are never read, so they are only
  // counted; an array of scalars may be read in any order (and is short: maxElements).
  void wrongKind() {
    if (frames_.empty() || !frames_.back().value->is_array()) return;
    Frame& top = frames_.back();
    const Shape* element = top.shape ? top.shape->element : nullptr;
    if (element && element->kind != Shape::Kind::Scalar && element->kind != Shape::Kind::Any)
      top.wrong = true;
  }

  template <class Make> bool scalar(Make make) {
    if (skipped_ > 0) return true;
    const Next n = next();
    if (n.fate == Fate::Drop) return true;
    if (n.fate == Fate::Count) return ++frames_.back().counted, true;
    if (n.fate == Fate::Discard) return add(Json(Json::value_t::discarded));
    if (!fits(n.shape, Shape::Kind::Scalar)) wrongKind();
    return add(make());
  }

  static std::string childPath(std::string path, const Frame& frame, const std::string& key,
                               std::size_t index) {
    if (frame.value->is_array()) return path + "[" + std::to_string(index) + "]";
    return path.empty() ? key : path + "." + key;
  }

  // The path of the innermost open container: every outer container's last element is open.
  std::string containerPath() const {
    std::string path;
    for (std::size_t i = 0; i + 1 < frames_.size(); ++i)
      path = childPath(path, frames_[i], frames_[i].key, frames_[i].value->size() - 1);
    return path;
  }

  std::string nextValuePath() const {
    if (frames_.empty()) return "";
    const Frame& top = frames_.back();
    return childPath(containerPath(), top, top.key, top.value->size() + top.counted);
  }

  // Puts a value where the parser is. Pointers to open containers stay valid: a container
  // only grows after its open child has been closed.
  Json* place(Json&& value) {
    if (frames_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Frame& top = frames_.back();
    if (top.value->is_array()) {
      top.value->push_back(std::move(value));
      return &top.value->back();
    }
    // key() has checked the key is new, so the ordered map's linear search is not needed.
    auto& object = top.value->get_ref<Json::object_t&>();
    object.emplace_back(top.key, std::move(value));
    return &object.back().second;
  }

  bool add(Json&& value) {
    place(std::move(value));
    return true;
  }

  bool open(bool isArray) {
    if (frames_.size() + skipped_ >= static_cast<std::size_t>(kMaxNesting)) {
      failure_ = Failure::TooDeep;
      return false;
    }
    if (skipped_ > 0) {
      ++skipped_;
      return true;
    }
    const Next n = next();
    const Shape::Kind kind = isArray ? Shape::Kind::Array : Shape::Kind::Object;
    if (n.fate != Fate::Keep || !fits(n.shape, kind)) {
      // Not kept: read to its end for the syntax and the nesting only.
      skippedPath_ = nextValuePath();
      if (n.fate == Fate::Keep) {
        wrongKind();
        add(standIn(isArray));
      } else if (n.fate == Fate::Discard) {
        add(Json(Json::value_t::discarded));
      } else if (n.fate == Fate::Count) {
        ++frames_.back().counted;
      }
      skipped_ = 1;
      return true;
    }
    Json* value = place(isArray ? Json::array() : Json::object());
    frames_.push_back(Frame{value, n.shape, {}, {}});
    return true;
  }

  bool close() {
    if (skipped_ > 0) {
      --skipped_;
      return true;
    }
    // An array with elements that were only counted ends in a marker of its length.
    if (const std::size_t counted = frames_.back().counted; counted > 0)
      frames_.back().value->push_back(countMarker(frames_.back().value->size() + counted));
    frames_.pop_back();
    return true;
  }

  Json& root_;
  const Shape* rootShape_;
  std::vector<Frame> frames_;
  std::size_t skipped_ = 0; // open containers inside one that is not kept, itself included
  std::string skippedPath_; // the path of the container not kept
  Failure failure_ = Failure::None;
  std::string failurePath_;
  std::size_t position_ = 0;
  std::string what_;
};

// 1-based position of the first bracket that opens a level deeper than kMaxNesting. The
// builder stops there; this scan finds where "there" is in the text.
std::size_t tooDeepPosition(const std::string& text) {
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxNesting) return i + 1;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return text.size() + 1;
}

// nlohmann's message is "[json.exception.parse_error.101] parse error at line 1, column 5:
// syntax error while parsing ..."; the location is given separately, so keep the reason.
std::string syntaxReason(const std::string& what) {
  std::string reason = what;
  const std::size_t column = what.find(", column ");
  const std::size_t colon = column == std::string::npos ? column : what.find(": ", column);
  if (colon != std::string::npos) {
    reason = what.substr(colon + 2);
  } else if (const std::size_t bracket = what.find("] "); bracket != std::string::npos) {
    reason = what.substr(bracket + 2);
  }
  if (reason.size() > kReasonBytes) reason = truncateUtf8(reason, kReasonBytes) + "...";
  return printableUtf8(reason);
}

bool isScalar(const Json& value) {
  return !value.is_array() && !value.is_object();
}

std::string scalarText(const Json& value) {
  return value.dump(-1, ' ', false, Json::error_handler_t::replace);
}

void writeValue(std::string& out, const Json& value, std::size_t indent) {
  if (value.is_object()) {
    if (value.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    bool first = true;
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (!first) out += ",\n";
      first = false;
      out.append(indent + 2, ' ');
      out += scalarText(Json(it.key()));
      out += ": ";
      writeValue(out, it.value(), indent + 2);
    }
    out += '\n';
    out.append(indent, ' ');
    out += '}';
  } else if (value.is_array()) {
    if (value.empty()) {
      out += "[]";
      return;
    }
    bool flat = true;
    for (const Json& element : value) flat = flat && isScalar(element);
    if (flat) { // points, centres and matrices read best on one line each
      out += '[';
      bool first = true;
      for (const Json& element : value) {
        if (!first) out += ", ";
        first = false;
        out += scalarText(element);
      }
      out += ']';
      return;
    }
    out += "[\n";
    bool first = true;
    for (const Json& element : value) {
      if (!first) out += ",\n";
      first = false;
      out.append(indent + 2, ' ');
      writeValue(out, element, indent + 2);
    }
    out += '\n';
    out.append(indent, ' ');
    out += ']';
  } else {
    out += scalarText(value);
  }
}

} // namespace

std::string lineColumn(const std::string& text, std::size_t position) {
  // The byte at `position` is the one being read; everything before it is behind.
  const std::size_t before = std::min(position > 0 ? position - 1 : 0, text.size());
  std::size_t line = 1;
  std::size_t lineStart = 0; // 0-based offset of the first byte of the current line
  for (std::size_t i = 0; i < before; ++i) {
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(before - lineStart + 1);
}

std::size_t elementCount(const Json& array) {
  if (!array.is_array()) return 0;
  if (array.empty() || !array.back().is_binary()) return array.size();
  const auto& bytes = array.back().get_binary();
  std::size_t length = 0;
  if (bytes.size() == sizeof length) std::memcpy(&length, bytes.data(), sizeof length);
  return length;
}

const Shape* Shape::member(const std::string& key) const {
  for (const auto& [name, shape] : members)
    if (name == key) return shape;
  return nullptr;
}

Json parseText(const std::string& text, const std::string& source, const Shape* shape) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InvalidInput(source + ": top level: the file is empty");
  Json root;
  DocumentBuilder builder(root, shape);
  if (Json::sax_parse(text, &builder)) return root;
  switch (builder.failure()) {
  case DocumentBuilder::Failure::TooDeep:
    throw InvalidInput(source + ": " + lineColumn(text, tooDeepPosition(text)) +
                       ": arrays and objects nest deeper than " + std::to_string(kMaxNesting) +
                       " levels");
  case DocumentBuilder::Failure::DuplicateKey:
    throw InvalidInput(source + ": " + displayPath(builder.failurePath()) + ": duplicate key");
  case DocumentBuilder::Failure::Overflow:
    throw InvalidInput(source + ": " + displayPath(builder.failurePath()) +
                       ": expected a finite number");
  case DocumentBuilder::Failure::Syntax:
  case DocumentBuilder::Failure::None:
    break;
  }
  throw InvalidInput(source + ": " + lineColumn(text, builder.position()) + ": " +
                     syntaxReason(builder.what()));
}

std::string describe(const Json& value) {
  switch (value.type()) {
  case Json::value_t::null:
    return "null";
  case Json::value_t::boolean:
    return value.get<bool>() ? "true" : "false";
  case Json::value_t::number_integer:
    return std::to_string(value.get<std::int64_t>());
  case Json::value_t::number_unsigned:
    return std::to_string(value.get<std::uint64_t>());
  case Json::value_t::number_float: {
    bool isArray = false;
    if (isStandIn(value, isArray)) return isArray ? "an array" : "an object";
    return formatNumber(value.get<double>());
  }
  case Json::value_t::string: {
    const std::string& text = value.get_ref<const std::string&>();
    if (text.size() <= kQuotedBytes) return scalarText(value);
    std::string quoted = scalarText(Json(truncateUtf8(text, kQuotedBytes)));
    quoted.insert(quoted.size() - 1, "...");
    return quoted;
  }
  case Json::value_t::array:
    return "an array";
  case Json::value_t::object:
    return "an object";
  case Json::value_t::binary:
  case Json::value_t::discarded:
    break;
  }
  return "an unsupported value";
}

std::string formatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  // to_chars gives the shortest text that reads back exactly, independent of the C locale
  // (a Qt application sets LC_NUMERIC from the environment; printf would write "0,05").
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string text(buffer, result.ptr);
  const std::size_t e = text.find('e');
  if (e == std::string::npos) return text;
  // "1e+12" -> "1e12", "2.5e-07" -> "2.5e-7".
  std::string mantissa = text.substr(0, e);
  std::string exponent = text.substr(e + 1);
  std::string sign;
  if (!exponent.empty() && (exponent[0] == '+' || exponent[0] == '-')) {
    if (exponent[0] == '-') sign = "-";
    exponent.erase(0, 1);
  }
  const std::size_t digit = exponent.find_first_not_of('0');
  exponent = digit == std::string::npos ? "0" : exponent.substr(digit);
  return mantissa + "e" + sign + exponent;
}

std::string writeText(const Json& document) {
  std::string out;
  writeValue(out, document, 0);
  out += '\n';
  return out;
}

bool validUtf8(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = utf8SequenceLength(text, i);
    if (length == 0) return false;
    i += length;
  }
  return true;
}

} // namespace tuft::json_io
