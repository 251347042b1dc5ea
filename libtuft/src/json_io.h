#pragma once
//! \file json_io.h
//! Internal to libtuft: reading JSON text into a document without ever crashing, and writing
//! a document in the project file's layout. nlohmann-json stays behind this header's users
//! (it is a private dependency of tuft_core and never appears in public headers).

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace tuft::json_io {

//! Objects keep their keys in document order, so that the first unknown key reported is the
//! first one in the file and written files keep the schema's key order.
using Json = nlohmann::ordered_json;

//! How deeply arrays and objects may nest; the project format needs 4 levels.
constexpr int kMaxNesting = 64;

//! Parses JSON text (strict: no comments, no trailing text, UTF-8 strings). Throws
//! InvalidInput "<source>: line L, column C: <reason>" for syntax errors and nesting deeper
//! than kMaxNesting, "<source>: <json path>: duplicate key" for a key given twice in one
//! object, and "<source>: <json path>: expected a finite number" for a number that overflows
//! a double (1e999). An empty (or all-whitespace) text is "<source>: top level: the file is
//! empty". Messages are valid UTF-8 whatever the text: a byte of the text quoted in a reason
//! that is not part of valid UTF-8 is written as \xHH.
Json parseText(const std::string& text, const std::string& source);

//! "line L, column C" of the 1-based byte position `position` (nlohmann's count of bytes read
//! when an error is found; a position past the end is the end of the text). Columns count
//! bytes.
std::string lineColumn(const std::string& text, std::size_t position);

//! The value as a short phrase for "got ..." in messages: strings quoted (at most 40 bytes
//! shown), numbers as formatNumber, true/false/null, "an array", "an object".
std::string describe(const Json& value);

//! The shortest decimal text that reads back as exactly `value`, with a plain exponent
//! ("0.05", "-1", "1e12", "2.5e-7"); "inf", "-inf" and "nan" for the rest.
std::string formatNumber(double value);

//! The document as text: 2-space indent, objects one key per line, arrays of scalars on one
//! line ([1.5, 2, 3]), other arrays one element per line, a final newline. Numbers are written
//! so that they read back exactly; invalid UTF-8 in strings is replaced (U+FFFD) rather than
//! thrown on.
std::string writeText(const Json& document);

//! Whether `text` is valid UTF-8 (no overlong forms, surrogates or code points past U+10FFFF).
bool validUtf8(const std::string& text);

} // namespace tuft::json_io
