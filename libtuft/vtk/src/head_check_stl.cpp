#include "head_check.h"

#include "tuft/error.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace tuft::vtk::detail {

// A binary STL has no magic number, so vtkSTLReader takes any bytes for triangles. Its size
// is exact, though: an 80-byte header, a 4-byte count n, and 50 bytes per triangle. A file of
// another size has to be ASCII STL, which starts with "solid".
void checkStl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char header[84] = {};
  in.read(header, sizeof header);
  const auto got = static_cast<std::uintmax_t>(in.gcount());
  const std::uintmax_t size = fs::file_size(path);
  if (got == sizeof header) {
    const std::uint32_t count =
        static_cast<std::uint32_t>(static_cast<unsigned char>(header[80])) |
        static_cast<std::uint32_t>(static_cast<unsigned char>(header[81])) << 8 |
        static_cast<std::uint32_t>(static_cast<unsigned char>(header[82])) << 16 |
        static_cast<std::uint32_t>(static_cast<unsigned char>(header[83])) << 24;
    if (size == 84 + 50 * static_cast<std::uintmax_t>(count)) {
      // The reader allocates for the count before it reads (and merges the points after).
      if (static_cast<double>(count) > kMaxHeadElements)
        throw InvalidInput(path + ": the binary STL holds " + std::to_string(count) +
                           " triangles, more than a head may have (" +
                           std::to_string(static_cast<long long>(kMaxHeadElements)) + ")");
      return;
    }
  }
  // vtkSTLReader tells ASCII from binary by the bytes, not by the "solid" that binary headers
  // may start with too: a "solid" file it takes for binary has to have the binary size, or
  // its triangle count is believed (400 million triangles is 24 GB of allocations).
  if (std::string(header, std::min<std::uintmax_t>(got, 5)) == "solid" &&
      vtksys::SystemTools::DetectFileType(path.c_str()) == vtksys::SystemTools::FileTypeText)
    return;
  throw InvalidInput(path + ": not an STL file (neither ASCII \"solid\" nor a binary STL of " +
                     "the size its triangle count gives; truncated?)");
}

} // namespace tuft::vtk::detail
