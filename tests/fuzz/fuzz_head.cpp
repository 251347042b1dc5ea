//! \file fuzz_head.cpp
//! Fuzz target: a head mesh file of one format (TUFT_FUZZ_HEAD_EXTENSION, ".obj", ".ply",
//! ".stl" or ".vtp", chosen when it is compiled) on arbitrary bytes. The bytes are written to a
//! file with that extension, read with tuft::vtk::readHeadFile, and what it returns is used as
//! the CLI uses a head: validateHead, the fitted H, the ray queries of HeadSurface and the
//! polydata for rendering. Refusing the file with a tuft::Error is the only acceptable failure.
//! The VTK readers themselves are not instrumented (Debian's VTK), but a crash in them counts.
//! The work is readAndUseHead (fuzz_head.h), which fuzz_vtp_structure.cpp calls too.

#include "fuzz_head.h"
#include "fuzz_check.h"

#include "tuft/error.h"
#include "tuft/head.h"
#include "tuft/vtk/head_io.h"

#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#ifndef TUFT_FUZZ_HEAD_EXTENSION
#error "TUFT_FUZZ_HEAD_EXTENSION must name the file extension, e.g. \".obj\""
#endif

namespace {

// One file per process, so that parallel runs (ctest -j, libFuzzer -jobs) never share one.
const std::string& inputPath() {
  static const std::string path = [] {
    std::error_code error;
    std::filesystem::path folder = std::filesystem::temp_directory_path(error);
    if (error) folder = "/tmp";
    return (folder / ("tuft-fuzz-head-" + std::to_string(::getpid()) + TUFT_FUZZ_HEAD_EXTENSION))
        .string();
  }();
  return path;
}

struct RemoveAtExit {
  ~RemoveAtExit() { std::remove(inputPath().c_str()); }
} removeAtExit;

bool writeFile(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return false;
  const bool written = std::fwrite(data, 1, size, file) == size;
  return std::fclose(file) == 0 && written;
}

bool finite(const tuft::Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace

bool tuft::fuzz::readAndUseHead(const std::uint8_t* data, std::size_t size) {
  using tuft::fuzz::check;
  const std::string& path = inputPath();
  check(writeFile(path, data, size), "the input can be written to a temporary file");

  tuft::HeadMesh head;
  try {
    head = tuft::vtk::readHeadFile(path);
  } catch (const tuft::Error&) {
    return false;
  }
  // readHeadFile promises a validated mesh; validateHead must agree.
  try {
    tuft::validateHead(head, "input");
  } catch (const tuft::Error& e) {
    std::fprintf(stderr, "readHeadFile returned a mesh validateHead refuses: %s\n", e.what());
    check(false, "readHeadFile returns only valid meshes");
  }

  // What loadHead does for an imported head without a stored H; it may refuse the shape.
  try {
    head.center = tuft::fitCraniumCenter(head);
  } catch (const tuft::Error&) {
    head.center = tuft::Vec3(0.0);
  }
  check(finite(head.center), "the fitted H is finite");

  try {
    const tuft::HeadSurface surface(head);
    // The generator's queries: rays from H in a spread of directions, and from outside.
    const tuft::Vec3 directions[] = {
        {1, 0, 0},  {-1, 0, 0}, {0, 1, 0},    {0, -1, 0}, {0, 0, 1},
        {0, 0, -1}, {1, 1, 1},  {-1, 2, 0.5}, {0, 0, 0}}; // the zero direction must not break it
    for (const tuft::Vec3& direction : directions) {
      if (const std::optional<tuft::SurfaceHit> hit = surface.scalpPoint(direction)) {
        check(finite(hit->point) && std::isfinite(hit->distance), "a hit is finite");
        check(hit->triangle < head.triangles.size(), "a hit names an existing triangle");
      }
      (void)surface.firstHit(head.center + 1e3 * direction, -direction);
    }
    (void)tuft::vtk::headToPolyData(head);
  } catch (const tuft::Error&) {
    return true;
  }
  return true;
}

#ifndef TUFT_FUZZ_HEAD_NO_ENTRY
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)tuft::fuzz::readAndUseHead(data, size);
  return 0;
}
#endif
