#include "tuft/vtk/writers.h"

#include "tuft/error.h"
#include "tuft/vtk/polydata.h"
#include "tuft/vtk/scene_export.h"

#include <vtkCommand.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <glm/geometric.hpp>
#include <string>

namespace tuft::vtk {

namespace {

// Collects the messages of VTK error and warning events; having an observer also keeps
// VTK from printing them to stderr, so the front end reports one clean line.
class MessageCollector : public vtkCommand {
public:
  static MessageCollector* New() { return new MessageCollector; }
  void Execute(vtkObject*, unsigned long event, void* callData) override {
    const char* text = static_cast<const char*>(callData);
    std::string message = text ? text : "";
    // VTK's text is "ERROR: In <file>, line <n>\n<Class> (<address>): <reason>\n\n";
    // keep the reason only, on one line.
    if (message.rfind("ERROR: In ", 0) == 0 || message.rfind("Warning: In ", 0) == 0) {
      const std::size_t newline = message.find('\n');
      if (newline != std::string::npos) message.erase(0, newline + 1);
      const std::size_t close = message.find("): ");
      if (close != std::string::npos) message.erase(0, close + 3);
    }
    std::replace(message.begin(), message.end(), '\n', ' ');
    while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
      message.pop_back();
    if (event == vtkCommand::ErrorEvent) {
      if (!error.empty()) error += "; ";
      error += message;
    }
  }
  std::string error; //!< every error message, joined
};

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

std::string systemError(int code) {
  return std::strerror(code);
}

// Flushes the file's data to the disk, so that the rename never exposes an empty file
// after a crash.
void syncFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

} // namespace

void runCatchingVtkErrors(vtkObject* object, const std::string& what,
                          const std::function<bool()>& run) {
  auto collector = vtkSmartPointer<MessageCollector>::New();
  const unsigned long errorTag = object->AddObserver(vtkCommand::ErrorEvent, collector);
  const unsigned long warningTag = object->AddObserver(vtkCommand::WarningEvent, collector);
  bool ok = false;
  try {
    ok = run();
  } catch (...) {
    object->RemoveObserver(errorTag);
    object->RemoveObserver(warningTag);
    throw;
  }
  object->RemoveObserver(errorTag);
  object->RemoveObserver(warningTag);
  if (!collector->error.empty()) throw IoError(what + ": " + collector->error);
  if (!ok) throw IoError(what + ": VTK reported a failure");
}

void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string&)>& write) {
  const std::filesystem::path target(path);
  if (target.filename().empty()) throw IoError("cannot write " + path + ": not a file name");
  const std::filesystem::path folder =
      target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    throw IoError("cannot write " + path + ": folder " + folder.string() + " does not exist");
  }

  // A hidden name beside the target, so the rename stays within one file system, ending in
  // the target's extension, because some writers (PLY) append theirs to any other name.
  const std::string extension = target.extension().string();
  std::string pattern =
      (folder / ("." + target.filename().string() + ".tmp-XXXXXX" + extension)).string();
  const int fd = ::mkstemps(pattern.data(), static_cast<int>(extension.size()));
  if (fd < 0) throw IoError("cannot write " + path + ": " + systemError(errno));
  // mkstemps creates the file 0600; give it the mode any new file would have.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  ::close(fd);
  const std::string temporary = pattern;

  try {
    write(temporary);
    struct stat info {};
    if (::stat(temporary.c_str(), &info) != 0 || info.st_size == 0) {
      throw IoError("cannot write " + path + ": nothing was written");
    }
    syncFile(temporary);
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
      throw IoError("cannot write " + path + ": " + systemError(errno));
    }
  } catch (const Error&) {
    std::remove(temporary.c_str());
    throw;
  } catch (const std::exception& e) {
    std::remove(temporary.c_str());
    throw IoError("cannot write " + path + ": " + e.what());
  }
}

std::vector<std::string> hairFormats() {
  return {".vtp", ".ply", ".obj", ".stl", ".gltf", ".glb", ".fbx"};
}

HairMesh headAsHairMesh(const HeadMesh& head) {
  validateHead(head, head.name.empty() ? "head" : head.name);
  HairMesh out;
  const std::size_t n = head.vertices.size();
  out.positions.reserve(n);
  for (const Vec3& v : head.vertices) out.positions.emplace_back(v);
  // Area-weighted normals: the cross product of two edges is twice the area times the unit
  // normal, so summing them weights each triangle by its area.
  std::vector<Vec3> sum(n, Vec3(0.0));
  out.triangles.reserve(3 * head.triangles.size());
  for (const auto& t : head.triangles) {
    const Vec3 normal = glm::cross(head.vertices[t[1]] - head.vertices[t[0]],
                                   head.vertices[t[2]] - head.vertices[t[0]]);
    for (std::uint32_t v : t) {
      sum[v] += normal;
      out.triangles.push_back(v);
    }
  }
  out.normals.reserve(n);
  for (const Vec3& s : sum) {
    const double length = glm::length(s);
    out.normals.emplace_back(length > 0 ? glm::vec3(s / length) : glm::vec3(0, 0, 1));
  }
  out.texCoords.assign(n, glm::vec2(0.0f));
  out.radius.assign(n, 0.0f);
  out.arcFraction.assign(n, 0.0f);
  out.vertexTuft.assign(n, kHeadTuftId);
  out.triangleTuft.assign(head.triangles.size(), kHeadTuftId);
  TuftRange range;
  range.tuftId = kHeadTuftId;
  range.vertexCount = static_cast<std::uint32_t>(n);
  range.triangleCount = static_cast<std::uint32_t>(head.triangles.size());
  range.color = kHeadColor;
  out.tufts.push_back(range);
  return out;
}

HairMesh appendMesh(const HairMesh& hair, const HairMesh& part) {
  HairMesh out = hair;
  const auto vertexOffset = static_cast<std::uint32_t>(hair.vertexCount());
  const auto triangleOffset = static_cast<std::uint32_t>(hair.triangleCount());
  auto append = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
  append(out.positions, part.positions);
  append(out.normals, part.normals);
  append(out.texCoords, part.texCoords);
  append(out.radius, part.radius);
  append(out.arcFraction, part.arcFraction);
  append(out.vertexTuft, part.vertexTuft);
  append(out.triangleTuft, part.triangleTuft);
  out.triangles.reserve(hair.triangles.size() + part.triangles.size());
  for (std::uint32_t v : part.triangles) out.triangles.push_back(v + vertexOffset);
  for (TuftRange range : part.tufts) {
    range.firstVertex += vertexOffset;
    range.firstTriangle += triangleOffset;
    out.tufts.push_back(range);
  }
  return out;
}

void writeHair(const HairMesh& mesh, const std::string& path, const std::string& projectName) {
  HairFileOptions options;
  options.projectName = projectName;
  writeHair(mesh, path, options);
}

void writeHair(const HairMesh& hair, const std::string& path, const HairFileOptions& options) {
  const std::string ext = lowerExtension(path);
  const std::vector<std::string> formats = hairFormats();
  if (std::find(formats.begin(), formats.end(), ext) == formats.end()) {
    throw InvalidInput(path + ": unknown file type \"" + ext + "\"; supported: " + joined(formats));
  }
  if (const std::optional<SceneFormat> format = sceneFormatFor(path)) {
    writeHairScene(hair, path, *format, options);
    return;
  }
  // The VTK formats hold one mesh: the head joins it after the hair, with TuftId -1.
  HairMesh merged;
  if (options.head) merged = appendMesh(hair, headAsHairMesh(*options.head));
  const HairMesh& mesh = options.head ? merged : hair;
  const std::string& projectName = options.projectName;
  vtkSmartPointer<vtkPolyData> polyData = hairToPolyData(mesh, projectName);
  const std::string what = "cannot write " + path;

  writeFileAtomically(path, [&](const std::string& temporary) {
    if (ext == ".vtp") {
      polyData->GetPointData()->AddArray(tuftColors(mesh));
      auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
      writer->SetInputData(polyData);
      writer->SetFileName(temporary.c_str());
      writer->SetDataModeToAppended();
      writer->EncodeAppendedDataOff(); // raw binary, not base64
      writer->SetCompressorTypeToZLib();
      runCatchingVtkErrors(writer, what, [&] { return writer->Write() == 1; });
    } else if (ext == ".ply") {
      polyData->GetPointData()->AddArray(tuftColors(mesh));
      auto writer = vtkSmartPointer<vtkPLYWriter>::New();
      writer->SetInputData(polyData);
      writer->SetFileName(temporary.c_str());
      writer->SetFileTypeToBinary();
      writer->SetArrayName(arrays::kColors);
      writer->SetColorModeToDefault();
      runCatchingVtkErrors(writer, what, [&] { return writer->Write() == 1; });
    } else if (ext == ".obj") {
      auto writer = vtkSmartPointer<vtkOBJWriter>::New();
      writer->SetInputData(polyData);
      writer->SetFileName(temporary.c_str());
      runCatchingVtkErrors(writer, what, [&] { return writer->Write() == 1; });
    } else {
      auto writer = vtkSmartPointer<vtkSTLWriter>::New();
      writer->SetInputData(polyData);
      writer->SetFileName(temporary.c_str());
      writer->SetFileTypeToBinary();
      // A binary STL header must not start with "solid" (readers would take it for ASCII).
      const std::string header = "tuft hairstyle " + projectName;
      writer->SetHeader(header.substr(0, 80).c_str());
      runCatchingVtkErrors(writer, what, [&] { return writer->Write() == 1; });
    }
  });
}

} // namespace tuft::vtk
