// Reading head files: the reader chosen by the extension. OBJ and PLY are read in double
// precision straight into a HeadMesh (head_read_obj.cpp, head_read_ply.cpp); STL and VTP are
// checked first (head_check.h, one file per format), read by VTK's reader with its messages
// captured, then the cells checked, triangulated and turned into a HeadMesh. Also the data
// folder and the head as polydata. What follows the reading (orientation, transform, the bundled
// heads' metadata, H) is the core's (tuft/head_load.h), given this reader.

#include "tuft/vtk/head_io.h"

#include "head_check.h"
#include "tuft/error.h"
#include "tuft/head_load.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkDataArraySelection.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSTLReader.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>

namespace fs = std::filesystem;

namespace tuft::vtk {

namespace {

// Collects whatever VTK would print (errors and warnings of readers and executives) so that
// a bad file becomes one InvalidInput instead of console noise.
class CapturingOutputWindow : public vtkOutputWindow {
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow) void DisplayText(const char* text) override {
    if (text) messages.emplace_back(text);
  }
  std::vector<std::string> messages;
};
vtkStandardNewMacro(CapturingOutputWindow);

// Installs a CapturingOutputWindow for its lifetime and puts the previous window back after.
// VTK 9 also sends every error to vtkLogger, which prints to stderr on its own: its stderr
// level is turned off meanwhile (and restored to the cut-off in force before, which is the
// stderr level unless a log file asks for more).
class MessageCapture {
public:
  MessageCapture()
      : previous_(vtkOutputWindow::GetInstance()),
        previousVerbosity_(vtkLogger::GetCurrentVerbosityCutoff()) {
    vtkOutputWindow::SetInstance(window_);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  ~MessageCapture() {
    vtkLogger::SetStderrVerbosity(previousVerbosity_);
    vtkOutputWindow::SetInstance(previous_);
  }
  MessageCapture(const MessageCapture&) = delete;
  MessageCapture& operator=(const MessageCapture&) = delete;

  bool empty() const { return window_->messages.empty(); }

  //! The first message without VTK's "ERROR: In file, line N" header and "vtkClass (0x..): "
  //! prefix.
  std::string first() const {
    for (const std::string& message : window_->messages) {
      std::istringstream lines(message);
      std::string line;
      while (std::getline(lines, line)) {
        if (line.rfind("ERROR: In ", 0) == 0 || line.rfind("Warning: In ", 0) == 0 ||
            line.rfind("Generic Warning: In ", 0) == 0)
          continue;
        const auto prefix = line.find("): ");
        if (line.rfind("vtk", 0) == 0 && prefix != std::string::npos) line.erase(0, prefix + 3);
        while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back())))
          line.pop_back();
        // Readers quote the offending bytes: keep the message printable and short.
        for (char& c : line)
          if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
        if (line.size() > 160) line = line.substr(0, 160) + "...";
        if (!line.empty()) return line;
      }
    }
    return "unreadable content";
  }

private:
  vtkSmartPointer<vtkOutputWindow> previous_;
  vtkLogger::Verbosity previousVerbosity_;
  vtkNew<CapturingOutputWindow> window_;
};

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// The triangles of polydata (after vtkTriangleFilter: polygons only, all triangles).
tuft::HeadMesh toHeadMesh(vtkPolyData* data, const std::string& name) {
  tuft::HeadMesh head;
  head.name = name;
  if (!data || !data->GetPoints()) return head;
  const vtkIdType pointCount = data->GetNumberOfPoints();
  head.vertices.resize(static_cast<std::size_t>(pointCount));
  for (vtkIdType i = 0; i < pointCount; ++i) {
    double p[3];
    data->GetPoint(i, p);
    head.vertices[static_cast<std::size_t>(i)] = Vec3(p[0], p[1], p[2]);
  }
  vtkCellArray* polys = data->GetPolys();
  if (!polys) return head;
  head.triangles.reserve(static_cast<std::size_t>(polys->GetNumberOfCells()));
  vtkNew<vtkIdList> cell;
  for (polys->InitTraversal(); polys->GetNextCell(cell);) {
    if (cell->GetNumberOfIds() != 3) continue;
    head.triangles.push_back({static_cast<std::uint32_t>(cell->GetId(0)),
                              static_cast<std::uint32_t>(cell->GetId(1)),
                              static_cast<std::uint32_t>(cell->GetId(2))});
  }
  return head;
}

const char* const kSupported = ".obj, .ply, .stl, .vtp";

// The points, polygons and strips of what a reader made, once every cell is known to name
// existing points only (a corrupted file can hold any index, and the filters downstream
// trust them).
vtkSmartPointer<vtkPolyData> checkedSurface(vtkPolyData* data, const std::string& path) {
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  if (!data || !data->GetPoints()) return surface;
  const vtkIdType pointCount = data->GetNumberOfPoints();
  for (vtkCellArray* cells : {data->GetPolys(), data->GetStrips()}) {
    if (!cells) continue;
    if (!cells->IsValid()) throw InvalidInput(path + ": the file's cell offsets are corrupt");
    const char* kind = cells == data->GetStrips() ? "triangle strip " : "polygon ";
    vtkNew<vtkIdList> cell;
    vtkIdType index = 0;
    for (cells->InitTraversal(); cells->GetNextCell(cell); ++index) {
      // vtkTriangleFilter reads the first points of a strip without looking at its size (a
      // strip of no points: SEGV in vtkTriangleStrip::DecomposeStrip, found by fuzz_head_vtp).
      if (cell->GetNumberOfIds() < 3)
        throw InvalidInput(path + ": " + kind + std::to_string(index) + " has " +
                           std::to_string(cell->GetNumberOfIds()) +
                           " points, at least 3 are needed");
      for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k) {
        const vtkIdType id = cell->GetId(k);
        if (id < 0 || id >= pointCount)
          throw InvalidInput(path + ": polygon " + std::to_string(index) + " refers to point " +
                             std::to_string(id) + " of " + std::to_string(pointCount));
      }
    }
  }
  surface->SetPoints(data->GetPoints());
  if (data->GetPolys()) surface->SetPolys(data->GetPolys());
  if (data->GetStrips()) surface->SetStrips(data->GetStrips());
  return surface;
}

// The mesh of a head file as stored (the file's frame, H at the origin): the file's checks,
// its format's reader, the cells checked and triangulated.
tuft::HeadMesh readStoredHead(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw InvalidInput(path + ": no such file");
  if (fs::is_directory(status)) throw InvalidInput(path + ": is a directory, not a mesh file");
  if (!fs::is_regular_file(status)) throw InvalidInput(path + ": not a regular file");
  if (fs::file_size(path, ec) == 0 || ec) throw InvalidInput(path + ": empty file");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw InvalidInput(path + ": cannot be opened for reading");
  }

  const std::string extension = lowercase(fs::path(path).extension().string());
  if (extension == ".obj" || extension == ".ply") {
    const std::string format = extension == ".obj" ? "OBJ" : "PLY";
    tuft::HeadMesh head;
    try {
      head = extension == ".obj" ? detail::readObj(path) : detail::readPly(path);
    } catch (const std::bad_alloc&) {
      throw InvalidInput(path + ": cannot be read as " + format +
                         ": it asks for more memory than there is (a corrupt size or count)");
    }
    if (head.triangles.empty())
      throw InvalidInput(path + ": not a triangle mesh (the " + format + " file has no polygons)");
    return head;
  }
  vtkSmartPointer<vtkAlgorithm> reader;
  std::string format;
  if (extension == ".stl") {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(path.c_str());
    // STL stores every triangle's corners on their own; the reader's merging (on by default)
    // joins equal points so that the mesh is connected.
    r->MergingOn();
    reader = r;
    format = "STL";
  } else if (extension == ".vtp") {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
    format = "VTP";
  } else {
    throw InvalidInput(path + ": unknown extension \"" + fs::path(path).extension().string() +
                       "\" (supported: " + kSupported + ")");
  }

  tuft::HeadMesh head;
  {
    MessageCapture capture;
    if (format == "STL") detail::checkStl(path);
    if (format == "VTP") detail::checkVtp(path);
    // What the checks cannot see, sizes read from inside the data (the cell offsets of a .vtp,
    // say), can still make the reader ask for more memory than there is: a refusal too.
    try {
      if (auto* vtp = vtkXMLPolyDataReader::SafeDownCast(reader)) {
        // A head is its points and cells: the point and cell data arrays are not read at
        // all. vtkXMLDataReader::ReadPieceData names the Piece's <PointData> in its message
        // about a cell data array it cannot read, and crashes (SIGSEGV, a null pointer) when
        // the Piece has none (found by fuzz_vtp_structure); unread, they cannot fail.
        vtp->UpdateInformation();
        vtp->GetPointDataArraySelection()->DisableAllArrays();
        vtp->GetCellDataArraySelection()->DisableAllArrays();
      }
      reader->Update();
    } catch (const std::bad_alloc&) {
      throw InvalidInput(path + ": cannot be read as " + format +
                         ": it asks for more memory than there is (a corrupt size or count)");
    }
    if (!capture.empty() || reader->GetErrorCode() != 0)
      throw InvalidInput(path + ": cannot be read as " + format + ": " + capture.first());
    vtkSmartPointer<vtkPolyData> surface =
        checkedSurface(vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0)), path);
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetInputData(surface);
    triangulate->PassVertsOff();
    triangulate->PassLinesOff();
    triangulate->Update();
    if (!capture.empty()) throw InvalidInput(path + ": cannot be triangulated: " + capture.first());
    head = toHeadMesh(triangulate->GetOutput(), path);
  }
  if (head.triangles.empty())
    throw InvalidInput(path + ": not a triangle mesh (the " + format + " file has no polygons)");
  return head;
}

} // namespace

tuft::HeadMesh readHeadFile(const std::string& path, tuft::Axis up, tuft::Axis front) {
  return tuft::readHead(path, up, front, readStoredHead);
}

namespace {

//! A folder laid out like the bundled data (a heads/ folder in it).
bool isDataDirectory(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "heads", ec);
}

} // namespace

// The data is found from where the running program is (docs/install.md), so that an installed
// tree can be moved and no build or source folder is compiled in: <bindir>/tuft reads
// <datadir>/tuft (TUFT_DATA_DIR_FROM_BINDIR, "../share/tuft" with the usual GNUInstallDirs);
// a program in a build tree reads the tree's share/tuft (a link to the source data folder),
// the tree being the nearest folder above the program with a CMakeCache.txt in it. Other
// programs linking tuft::vtk fall back on the configured install folder.
std::string dataDirectory() {
  const char* env = std::getenv("TUFT_DATA_DIR");
  if (env && *env) return env;
  std::error_code ec;
  const fs::path program = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && program.has_parent_path()) {
    const fs::path bindir = program.parent_path();
    const fs::path installed = (bindir / TUFT_DATA_DIR_FROM_BINDIR).lexically_normal();
    if (isDataDirectory(installed)) return installed.string();
    for (fs::path dir = bindir;; dir = dir.parent_path()) {
      if (fs::is_regular_file(dir / "CMakeCache.txt", ec)) {
        const fs::path built = dir / "share" / "tuft";
        if (isDataDirectory(built)) return built.string();
        break;
      }
      if (dir == dir.parent_path()) break;
    }
  }
  return TUFT_INSTALL_DATA_DIR;
}

void declareHeadFiles(tuft::CommandInputs& inputs, const tuft::HeadReference& ref,
                      const std::string& projectDir) {
  if (ref.path.empty()) {
    if (ref.builtin.empty()) return;
    const fs::path heads = fs::path(dataDirectory()) / "heads";
    inputs.add((heads / (ref.builtin + ".ply")).string(), "the head");
    inputs.add((heads / (ref.builtin + ".json")).string(), "the head's description");
    return;
  }
  const fs::path file(ref.path);
  inputs.add(
      (file.is_relative() && !projectDir.empty() ? fs::path(projectDir) / file : file).string(),
      "the head");
}

std::vector<std::string> builtinHeads() {
  return tuft::builtinHeads(dataDirectory());
}

tuft::HeadMesh loadBuiltinHead(const std::string& name) {
  return tuft::loadBuiltinHead(name, dataDirectory(), readStoredHead);
}

tuft::HeadMesh loadHead(const tuft::HeadReference& ref, const std::string& projectDir) {
  return tuft::loadHead(ref, projectDir, dataDirectory(), readStoredHead);
}

vtkSmartPointer<vtkPolyData> headToPolyData(const tuft::HeadMesh& head) {
  validateHead(head, head.name.empty() ? "head" : head.name);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(head.vertices.size()));
  for (std::size_t i = 0; i < head.vertices.size(); ++i) {
    const Vec3& v = head.vertices[i];
    points->SetPoint(static_cast<vtkIdType>(i), v.x, v.y, v.z);
  }
  // Area-weighted vertex normals: the cross product's length is twice the area.
  std::vector<Vec3> normals(head.vertices.size(), Vec3(0.0));
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(head.triangles.size()),
                       static_cast<vtkIdType>(head.triangles.size() * 3));
  for (const auto& t : head.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    polys->InsertNextCell(3, ids);
    const Vec3 n = glm::cross(head.vertices[t[1]] - head.vertices[t[0]],
                              head.vertices[t[2]] - head.vertices[t[0]]);
    for (std::uint32_t index : t) normals[index] += n;
  }
  vtkNew<vtkDoubleArray> normalArray;
  normalArray->SetName("Normals");
  normalArray->SetNumberOfComponents(3);
  normalArray->SetNumberOfTuples(static_cast<vtkIdType>(normals.size()));
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const double len = glm::length(normals[i]);
    const Vec3 n = len > 0 ? normals[i] / len : Vec3(0, 0, 1);
    normalArray->SetTuple3(static_cast<vtkIdType>(i), n.x, n.y, n.z);
  }
  data->SetPoints(points);
  data->SetPolys(polys);
  data->GetPointData()->SetNormals(normalArray);
  return data;
}

} // namespace tuft::vtk
