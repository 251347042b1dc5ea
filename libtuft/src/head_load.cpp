// The head a project refers to, after its file is read: orientation, transform, the bundled
// heads' metadata and H (tuft/head_load.h).

#include "tuft/head_load.h"

#include "tuft/error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <utility>

namespace fs = std::filesystem;

namespace tuft {

namespace {

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

} // namespace

HeadMesh readHead(const std::string& path, Axis up, Axis front, const HeadFileReader& read) {
  HeadMesh head = read(path);
  orientHead(head, up, front);
  validateHead(head, path);
  return head;
}

std::vector<std::string> builtinHeads(const std::string& dataDirectory) {
  std::vector<std::string> names;
  const fs::path dir = fs::path(dataDirectory) / "heads";
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path p = it->path();
    if (lowercase(p.extension().string()) != ".ply") continue;
    fs::path json = p;
    json.replace_extension(".json");
    if (fs::is_regular_file(json, ec)) names.push_back(p.stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

HeadMesh loadBuiltinHead(const std::string& name, const std::string& dataDirectory,
                         const HeadFileReader& read) {
  const std::vector<std::string> names = builtinHeads(dataDirectory);
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InvalidInput("head \"" + name + "\": no such builtin head (available: " +
                       (list.empty() ? "none in " + dataDirectory + "/heads" : list) + ")");
  }
  const fs::path dir = fs::path(dataDirectory) / "heads";
  const std::string jsonPath = (dir / (name + ".json")).string();
  nlohmann::json meta;
  try {
    std::ifstream in(jsonPath);
    meta = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(jsonPath + ": not valid JSON: " + e.what());
  }
  const auto axis = [&](const char* key, const char* fallback) {
    if (!meta.contains(key)) return parseAxis(fallback, jsonPath + ": " + key);
    if (!meta[key].is_string()) throw InvalidInput(jsonPath + ": " + key + ": not a string");
    return parseAxis(meta[key].get<std::string>(), jsonPath + ": " + key);
  };
  const Axis up = axis("up", "+z");
  const Axis front = axis("front", "-y");
  const nlohmann::json& c = meta["center"];
  if (!c.is_array() || c.size() != 3 || !c[0].is_number() || !c[1].is_number() || !c[2].is_number())
    throw InvalidInput(jsonPath + ": center: expected an array of 3 numbers");

  HeadMesh head = readHead((dir / (name + ".ply")).string(), up, front, read);
  head.name = name;
  // The stored H is in the file's frame, like the vertices: rotate it the same way.
  HeadMesh centerOnly;
  centerOnly.center = Vec3(c[0].get<double>(), c[1].get<double>(), c[2].get<double>());
  orientHead(centerOnly, up, front);
  head.center = centerOnly.center;
  validateHead(head, name);
  return head;
}

bool isIdentityTransform(const std::array<double, 16>& m) {
  for (int i = 0; i < 16; ++i)
    if (m[static_cast<std::size_t>(i)] != (i % 5 == 0 ? 1.0 : 0.0)) return false;
  return true;
}

void transformHead(HeadMesh& head, const std::array<double, 16>& m, bool moveCenter) {
  for (double v : m)
    if (!std::isfinite(v)) throw InvalidInput("head.transform: an entry is not finite");
  if (m[12] != 0 || m[13] != 0 || m[14] != 0 || m[15] != 1)
    throw InvalidInput("head.transform: the last row must be 0 0 0 1 (an affine transform)");
  const double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
                     m[2] * (m[4] * m[9] - m[5] * m[8]);
  if (det == 0) throw InvalidInput("head.transform: the matrix is singular");
  const auto map = [&](const Vec3& p) {
    return Vec3(m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3],
                m[4] * p.x + m[5] * p.y + m[6] * p.z + m[7],
                m[8] * p.x + m[9] * p.y + m[10] * p.z + m[11]);
  };
  for (Vec3& v : head.vertices) v = map(v);
  if (moveCenter) head.center = map(head.center);
  // A mirror turns the triangles inside out: swapping two corners turns them back.
  if (det < 0)
    for (auto& t : head.triangles) std::swap(t[1], t[2]);
}

HeadMesh loadHead(const HeadReference& ref, const std::string& projectDir,
                  const std::string& dataDirectory, const HeadFileReader& read) {
  const Axis up = parseAxis(ref.up, "head.up");
  const Axis front = parseAxis(ref.front, "head.front");
  HeadMesh head;
  const bool builtin = ref.path.empty();
  if (builtin) {
    if (ref.builtin.empty()) throw InvalidInput("head: neither a builtin name nor a path is set");
    head = loadBuiltinHead(ref.builtin, dataDirectory, read);
    orientHead(head, up, front);
  } else {
    fs::path file(ref.path);
    if (file.is_relative() && !projectDir.empty()) file = fs::path(projectDir) / file;
    head = readHead(file.string(), up, front, read);
  }
  if (!isIdentityTransform(ref.transform)) transformHead(head, ref.transform, builtin);
  if (ref.center)
    head.center = *ref.center;
  else if (!builtin)
    head.center = fitCraniumCenter(head);
  validateHead(head, head.name);
  return head;
}

} // namespace tuft
