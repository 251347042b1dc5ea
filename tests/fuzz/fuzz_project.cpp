//! \file fuzz_project.cpp
//! Fuzz target: tuft::parseProject on arbitrary bytes. Refusing the bytes with InvalidInput is
//! the only acceptable failure; any other exception, a crash or a sanitizer report is a
//! finding. A project that loads must also pass validateProject (the in-memory rules agree
//! with the reader) and must survive saving exactly (load(save(x)) == x, and the text of the
//! second save equals the first).

#include "fuzz_check.h"

#include "tuft/error.h"
#include "tuft/project.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using tuft::fuzz::check;
  const std::string text(reinterpret_cast<const char*>(data), size);
  tuft::Project project;
  try {
    // No folder: head paths are checked lexically, so the result does not depend on the disk.
    project = tuft::parseProject(text, "input");
  } catch (const tuft::InvalidInput&) {
    return 0;
  }
  try {
    tuft::validateProject(project, "input");
  } catch (const tuft::InvalidInput& e) {
    std::fprintf(stderr, "validateProject refused a project that parsed: %s\n", e.what());
    check(false, "validateProject accepts what parseProject accepts");
  }
  const std::string saved = tuft::serializeProject(project);
  tuft::Project again;
  try {
    again = tuft::parseProject(saved, "saved");
  } catch (const tuft::InvalidInput& e) {
    std::fprintf(stderr, "the saved text does not load: %s\n", e.what());
    check(false, "a saved project loads again");
  }
  check(again == project, "load(save(x)) == x");
  check(tuft::serializeProject(again) == saved, "save(load(save(x))) == save(x)");
  return 0;
}
