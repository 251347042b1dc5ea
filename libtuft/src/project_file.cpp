#include "bounded_file.h"
#include "json_io.h"
#include "tuft/atomic_file.h"
#include "tuft/error.h"
#include "tuft/project.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <system_error>

// Project files on disk: reading one whole (with the checks a file from anywhere needs) and
// saving through the atomic writer (tuft/atomic_file.h, docs/project-format.md "Saving").

namespace tuft {

namespace {

namespace fs = std::filesystem;

// A project file of the largest allowed size (kMaxTufts tufts of many points) stays far below
// this; anything larger is not a project file.
constexpr std::uintmax_t kMaxFileBytes = 256u << 20;

// The fewest bytes serializeProject writes for the project, from its counts and numbers: each
// control point is a line "        [x, y, z]," of at least 15 bytes besides its numbers, each
// number at least the shortest text that reads back as it (json_io::formatNumber), each tuft at
// least 100 bytes besides its points and each fill at least 150 (their keys at the shortest).
std::uintmax_t fewestProjectBytes(const Project& project) {
  std::uintmax_t bytes = 100 * project.tufts.size() + 150 * project.fills.size();
  for (const Tuft& tuft : project.tufts)
    for (const Vec3& p : tuft.points)
      bytes += 15 + json_io::formatNumber(p.x).size() + json_io::formatNumber(p.y).size() +
               json_io::formatNumber(p.z).size();
  return bytes;
}

} // namespace

std::optional<ForeignFile> recogniseForeignFile(const std::string& start) {
  struct Signature {
    std::string start;
    const char* what;
    bool mesh;
  };
  static const Signature signatures[] = {
      {std::string("\x89PNG\r\n\x1a\n", 8), "a PNG picture", false},
      {"\xff\xd8\xff", "a JPEG picture", false},
      {"GIF8", "a GIF picture", false},
      {"BM", "a BMP picture", false},
      {"%PDF", "a PDF document", false},
      {std::string("PK\x03\x04", 4), "a ZIP archive", false},
      {"ply", "a PLY mesh", true},
      {"solid", "an STL mesh", true},
      {"<?xml", "an XML file, perhaps a .vtp mesh", true},
      {"<VTKFile", "a VTK XML mesh", true},
      {"glTF", "a binary glTF scene", false},
      {"Kaydara FBX", "an FBX scene", false},
  };
  for (const Signature& s : signatures)
    if (start.compare(0, s.start.size(), s.start) == 0) return ForeignFile{s.what, s.mesh};
  return std::nullopt;
}

Project loadProject(const std::string& path) {
  const std::string text = detail::readBoundedFile(path, kMaxFileBytes, "a project file");
  // A picture or a mesh would only get the JSON parser's complaint about its first byte.
  if (const auto foreign = recogniseForeignFile(text))
    throw InvalidInput(path + ": " + foreign->what + ", not a tuft project (a .tuft.json file)");
  fs::path baseDir = fs::path(path).parent_path();
  if (baseDir.empty()) baseDir = ".";
  return parseProject(text, path, baseDir.string());
}

void saveProject(const Project& project, const std::string& path) {
  if (path.empty()) throw IoError("cannot save a project to an empty path");
  // Never write a file that would not load again.
  validateProject(project, path);
  // Nor one larger than loadProject reads: first from the counts alone, before the text (and
  // the document it is made from, several times its size) exists, then exactly.
  const auto tooLarge = [&](std::uintmax_t bytes, const char* atLeast) {
    throw InvalidInput(path + ": the project would be " + atLeast +
                       std::to_string((bytes + (1u << 20) - 1) >> 20) +
                       " MiB as a file, more "
                       "than the " +
                       std::to_string(kMaxFileBytes >> 20) +
                       " MiB of a project file (it could not be loaded again)");
  };
  if (const std::uintmax_t fewest = fewestProjectBytes(project); fewest > kMaxFileBytes)
    tooLarge(fewest, "at least ");
  const std::string text = serializeProject(project);
  if (text.size() > kMaxFileBytes) tooLarge(text.size(), "");
  writeFileAtomically(path, text, path + ": cannot save");
}

} // namespace tuft
