#pragma once
// The message of an expected error, for tests that check messages word for word or for a part
// of them (a path, a reader's words).

#include "tuft/error.h"

#include <string>

namespace tuft::test {

//! The message of the InvalidInput that `f` throws; "" when it throws none (so that comparing
//! it with the expected message fails).
template <class F> std::string invalidInputMessage(F&& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

//! Whether `text` contains `part`.
inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

} // namespace tuft::test
