//! \file fuzz_png_baseline.cpp
//! Fuzz target: a baseline picture of `tuft render --baseline` on arbitrary bytes
//! (docs/reliability.md, "Fuzzing"). The bytes are written to a .png file and read with
//! tuft::vtk::readPng, as the CLI reads a baseline; a picture it returns is compared with
//! itself (error 0, passed) and with a picture of another size (failed), as the CLI compares.
//! Refusing the file with a tuft::Error is the only acceptable failure.

#include "fuzz_check.h"

#include "tuft/error.h"
#include "tuft/vtk/render.h"

#include <unistd.h>
#include <vtkImageData.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace {

const std::string& inputPath() {
  static const std::string path = [] {
    std::error_code error;
    std::filesystem::path folder = std::filesystem::temp_directory_path(error);
    if (error) folder = "/tmp";
    return (folder / ("tuft-fuzz-png-" + std::to_string(::getpid()) + ".png")).string();
  }();
  return path;
}

struct RemoveAtExit {
  ~RemoveAtExit() { std::remove(inputPath().c_str()); }
} removeAtExit;

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using tuft::fuzz::check;
  const std::string& path = inputPath();
  {
    std::FILE* file = std::fopen(path.c_str(), "wb");
    check(file != nullptr, "the input can be written to a temporary file");
    const bool written = std::fwrite(data, 1, size, file) == size;
    check(std::fclose(file) == 0 && written, "the input can be written to a temporary file");
  }
  vtkSmartPointer<vtkImageData> picture;
  try {
    picture = tuft::vtk::readPng(path);
  } catch (const tuft::Error&) {
    return 0;
  }
  check(picture != nullptr, "readPng returns a picture or throws");
  int dims[3];
  picture->GetDimensions(dims);
  check(dims[0] >= 1 && dims[0] <= 8192 && dims[1] >= 1 && dims[1] <= 8192 && dims[2] == 1,
        "a picture read has 1..8192 pixels a side");
  check(picture->GetNumberOfScalarComponents() == 3 &&
            picture->GetScalarType() == VTK_UNSIGNED_CHAR,
        "a picture read is 8-bit RGB");
  // Large pictures are compared with themselves only up to a size, to keep each run short.
  if (static_cast<long long>(dims[0]) * dims[1] <= 512 * 512) {
    const tuft::vtk::ImageComparison same = tuft::vtk::compareImages(picture, picture, 0.0);
    check(same.error == 0.0 && same.passed, "a picture equals itself");
  }
  auto other = vtkSmartPointer<vtkImageData>::New();
  other->SetDimensions(dims[0] + 1, 1, 1);
  other->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  const tuft::vtk::ImageComparison differs = tuft::vtk::compareImages(picture, other, 1e9);
  check(!differs.passed, "pictures of different sizes differ");
  return 0;
}
