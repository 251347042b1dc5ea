#pragma once
//! \file fuzz_check.h
//! What the fuzz targets share: a check that stops the run the way a crash does (libFuzzer
//! and the replay driver both report an abort with the input that caused it).

#include <cstdio>
#include <cstdlib>

namespace tuft::fuzz {

//! Aborts with `what` on stderr when `condition` is false: a broken property of a loaded input
//! is a finding, like a crash.
inline void check(bool condition, const char* what) {
  if (condition) return;
  std::fprintf(stderr, "fuzz check failed: %s\n", what);
  std::abort();
}

} // namespace tuft::fuzz
