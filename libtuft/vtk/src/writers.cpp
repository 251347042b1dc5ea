#include "tuft/vtk/writers.h"

#include "tuft/atomic_file.h"
#include "tuft/error.h"
#include "tuft/vtk/polydata.h"
#include "tuft/vtk/scene_export.h"

#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <optional>
#include <sstream>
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

// A binary STL claims its size in its header: 80 bytes of text, the triangle count, 50 bytes
// per triangle.
std::uintmax_t binaryStlSize(vtkPolyData* polyData) {
  return 84u + 50u * static_cast<std::uintmax_t>(polyData->GetNumberOfPolys());
}

// The size a binary PLY file of triangles claims in its header: the header itself, then per
// element the count times its properties' sizes, a face being its list's count and 3 indices.
// nullopt when the header cannot be read (the commit then checks only that there is a file).
std::optional<std::uintmax_t> binaryPlySize(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::string header;
  std::string line;
  while (header.size() < 65536 && std::getline(in, line)) {
    header += line + "\n";
    if (line == "end_header") break;
  }
  if (line != "end_header") return std::nullopt;
  const auto typeSize = [](const std::string& type) -> std::uintmax_t {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
        type == "float32")
      return 4;
    if (type == "double" || type == "float64") return 8;
    return 0;
  };
  std::uintmax_t size = header.size();
  std::uintmax_t count = 0, element = 0;
  std::istringstream lines(header);
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string keyword, a, b;
    words >> keyword >> a >> b;
    if (keyword == "element") {
      size += count * element;
      count = std::strtoull(b.c_str(), nullptr, 10);
      element = 0;
    } else if (keyword == "property" && a == "list") {
      std::string index;
      words >> index; // "property list uchar int vertex_indices": triangles, 3 indices each
      element += typeSize(b) + 3 * typeSize(index);
    } else if (keyword == "property") {
      element += typeSize(a);
    }
  }
  return size + count * element;
}

// VTK's OBJ writer does not check its stream: a file cut short by a full disk is told by its
// end, which must be the last triangle's face line ("f a/a/a b/b/b c/c/c" with 1-based
// indices, for a mesh with normals and texture coordinates).
void checkObjEnd(const std::string& file, vtkPolyData* polyData, const AtomicFile& out) {
  const vtkIdType polys = polyData->GetNumberOfPolys();
  if (polys == 0) return;
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  polyData->GetPolys()->GetCellAtId(polys - 1, npts, pts);
  std::string last = "f";
  for (vtkIdType i = 0; i < npts; ++i) {
    const std::string index = std::to_string(pts[i] + 1);
    last += " " + index + "/" + index + "/" + index;
  }
  last += "\n";
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  const std::streamoff size = in.tellg();
  std::string end(last.size(), '\0');
  if (size >= static_cast<std::streamoff>(last.size())) {
    in.seekg(size - static_cast<std::streamoff>(last.size()));
    in.read(end.data(), static_cast<std::streamsize>(end.size()));
  }
  if (!in || end != last) out.failShort("the OBJ writer stopped before the last face");
}

// Runs a VTK writer on its file. On a full disk VTK's XML writer may stop with no error of its
// own, only its executive's "returned failure for request", and still return success: the
// executive is watched too (and kept from printing). A failure is reported as the system
// would (AtomicFile::failShort), like every other failed write; the writer's own message only
// when the file system shows no error.
// (vtkWriter and vtkXMLWriter share no base with Write().)
template <typename Writer>
void runWriter(Writer* writer, const AtomicFile& file, const std::string& what) {
  bool writerFailed = false;
  try {
    runCatchingVtkErrors(writer->GetExecutive(), what, [&] {
      try {
        runCatchingVtkErrors(writer, what, [&] { return writer->Write() == 1; });
      } catch (const IoError&) {
        writerFailed = true;
        throw;
      }
      return true;
    });
  } catch (const IoError& e) {
    // VTK's writers say "out of disk space" for any failed write and lose the system's
    // error: the file system says why (failShort), VTK's words are the last resort.
    if (writer->GetErrorCode() == vtkErrorCode::OutOfDiskSpaceError)
      file.failShort(std::strerror(ENOSPC));
    std::string reason = "the VTK writer's pipeline reported a failure";
    const std::string message = e.what();
    if (writerFailed && message.rfind(what + ": ", 0) == 0)
      reason = message.substr(what.size() + 2);
    file.failShort(reason);
  }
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

std::vector<std::string> writeHair(const HairMesh& mesh, const std::string& path,
                                   const std::string& projectName) {
  HairFileOptions options;
  options.projectName = projectName;
  return writeHair(mesh, path, options);
}

std::vector<std::string> writeHair(const HairMesh& hair, const std::string& path,
                                   const HairFileOptions& options) {
  const std::string ext = lowerExtension(path);
  const std::vector<std::string> formats = hairFormats();
  if (std::find(formats.begin(), formats.end(), ext) == formats.end()) {
    throw InvalidInput(path + ": unknown file type \"" + ext + "\"; supported: " + joined(formats));
  }
  if (const std::optional<SceneFormat> format = sceneFormatFor(path)) {
    return writeHairScene(hair, path, *format, options);
  }
  if (options.rig) {
    throw InvalidInput(path + ": a " + ext +
                       " file cannot carry joints and skins (.gltf, .glb "
                       "and .fbx can)");
  }
  // The VTK formats hold one mesh: the head joins it after the hair, with TuftId -1.
  HairMesh merged;
  if (options.head) {
    merged = hair;
    appendTuft(merged, headAsHairMesh(*options.head), kHeadTuftId, kHeadColor);
  }
  const HairMesh& mesh = options.head ? merged : hair;
  const std::string& projectName = options.projectName;
  vtkSmartPointer<vtkPolyData> polyData = hairToPolyData(mesh, projectName);
  const std::string what = "cannot write " + path;

  AtomicFile file(path);
  const std::string& temporary = file.temporaryPath();
  if (ext == ".vtp") {
    polyData->GetPointData()->AddArray(tuftColors(mesh));
    auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    writer->SetInputData(polyData);
    writer->SetFileName(temporary.c_str());
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff(); // raw binary, not base64
    writer->SetCompressorTypeToZLib();
    runWriter(writer.Get(), file, what);
    file.commit();
  } else if (ext == ".ply") {
    polyData->GetPointData()->AddArray(tuftColors(mesh));
    auto writer = vtkSmartPointer<vtkPLYWriter>::New();
    writer->SetInputData(polyData);
    writer->SetFileName(temporary.c_str());
    writer->SetFileTypeToBinary();
    writer->SetArrayName(arrays::kColors);
    writer->SetColorModeToDefault();
    runWriter(writer.Get(), file, what);
    file.commit(binaryPlySize(temporary));
  } else if (ext == ".obj") {
    auto writer = vtkSmartPointer<vtkOBJWriter>::New();
    writer->SetInputData(polyData);
    writer->SetFileName(temporary.c_str());
    runWriter(writer.Get(), file, what);
    checkObjEnd(temporary, polyData, file);
    file.commit();
  } else {
    auto writer = vtkSmartPointer<vtkSTLWriter>::New();
    writer->SetInputData(polyData);
    writer->SetFileName(temporary.c_str());
    writer->SetFileTypeToBinary();
    // A binary STL header must not start with "solid" (readers would take it for ASCII).
    const std::string header = "tuft hairstyle " + projectName;
    writer->SetHeader(header.substr(0, 80).c_str());
    runWriter(writer.Get(), file, what);
    file.commit(binaryStlSize(polyData));
  }
  return {path};
}

} // namespace tuft::vtk
