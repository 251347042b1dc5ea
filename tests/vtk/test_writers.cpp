#include "files.h"
#include "hair_samples.h"

#include "tuft/error.h"
#include "tuft/vtk/writers.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <sys/mount.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using tuft::HairMesh;
using tuft::test::twoTufts;

namespace {

class HairWriters : public ::testing::Test {
protected:
  std::string path(const std::string& name) const { return temp_.file(name); }
  // Every entry of the folder, hidden temporary files included.
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {}));
  }
  static std::string contents(const std::string& file) { return tuft::test::readFile(file); }
  static void expectBounds(vtkPolyData* pd) {
    double b[6];
    pd->GetBounds(b);
    const double expected[6] = {-1, 4, -1, 1, -1, 1};
    for (int i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(b[i], expected[i]) << "bound " << i;
  }

  const tuft::test::TempDir temp_{"tuft-writers"};
  const fs::path dir_ = temp_.path();
};

} // namespace

TEST(HairFormats, ListsTheSevenFormats) {
  EXPECT_EQ(tuft::vtk::hairFormats(),
            (std::vector<std::string>{".vtp", ".ply", ".obj", ".stl", ".gltf", ".glb", ".fbx"}));
}

TEST_F(HairWriters, VtpReadsBackWithEveryArray) {
  const std::string file = path("hair.vtp");
  tuft::vtk::writeHair(twoTufts(), file, "anime bob");
  const std::string text = contents(file);
  EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);

  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* pd = reader->GetOutput();
  EXPECT_EQ(pd->GetNumberOfPoints(), 12);
  EXPECT_EQ(pd->GetNumberOfPolys(), 16);
  expectBounds(pd);
  ASSERT_NE(pd->GetPointData()->GetNormals(), nullptr);
  EXPECT_STREQ(pd->GetPointData()->GetNormals()->GetName(), "Normals");
  ASSERT_NE(pd->GetPointData()->GetTCoords(), nullptr);
  for (const char* name : {"Radius", "ArcFraction", "TuftId", "Colors"}) {
    EXPECT_NE(pd->GetPointData()->GetArray(name), nullptr) << name;
  }
  vtkDataArray* colors = pd->GetPointData()->GetArray("Colors");
  ASSERT_NE(colors, nullptr);
  EXPECT_EQ(colors->GetDataType(), VTK_UNSIGNED_CHAR);
  EXPECT_EQ(colors->GetComponent(6, 1), tuft::test::kGreen.g);
  auto* name = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("ProjectName"));
  ASSERT_NE(name, nullptr);
  EXPECT_EQ(name->GetValue(0), "anime bob");
  EXPECT_NE(pd->GetFieldData()->GetArray("FormatVersion"), nullptr);
  EXPECT_EQ(entries(), 1u);
}

TEST_F(HairWriters, PlyReadsBackWithTuftColoursAndNoNormals) {
  const std::string file = path("hair.ply");
  tuft::vtk::writeHair(twoTufts(), file, "bob");
  EXPECT_EQ(contents(file).rfind("ply\nformat binary_", 0), 0u);

  auto reader = vtkSmartPointer<vtkPLYReader>::New();
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* pd = reader->GetOutput();
  EXPECT_EQ(pd->GetNumberOfPoints(), 12);
  EXPECT_EQ(pd->GetNumberOfPolys(), 16);
  expectBounds(pd);
  vtkDataArray* rgb = pd->GetPointData()->GetArray("RGB");
  ASSERT_NE(rgb, nullptr);
  ASSERT_EQ(rgb->GetNumberOfComponents(), 3);
  EXPECT_EQ(rgb->GetComponent(0, 0), tuft::test::kRed.r);
  EXPECT_EQ(rgb->GetComponent(0, 1), tuft::test::kRed.g);
  EXPECT_EQ(rgb->GetComponent(0, 2), tuft::test::kRed.b);
  EXPECT_EQ(rgb->GetComponent(11, 0), tuft::test::kGreen.r);
  EXPECT_EQ(rgb->GetComponent(11, 1), tuft::test::kGreen.g);
  EXPECT_EQ(rgb->GetComponent(11, 2), tuft::test::kGreen.b);
  // VTK 9.1's PLY writer writes no normals (documented in writers.h); this fails when it does.
  EXPECT_EQ(pd->GetPointData()->GetNormals(), nullptr);
}

TEST_F(HairWriters, ObjReadsBackWithNormalsAndTextureCoordinates) {
  const std::string file = path("hair.obj");
  tuft::vtk::writeHair(twoTufts(), file, "bob");
  auto reader = vtkSmartPointer<vtkOBJReader>::New();
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* pd = reader->GetOutput();
  EXPECT_EQ(pd->GetNumberOfPolys(), 16);
  EXPECT_GE(pd->GetNumberOfPoints(), 12);
  expectBounds(pd);
  ASSERT_NE(pd->GetPointData()->GetNormals(), nullptr);
  ASSERT_NE(pd->GetPointData()->GetTCoords(), nullptr);
  EXPECT_EQ(pd->GetPointData()->GetNormals()->GetNumberOfTuples(), pd->GetNumberOfPoints());
}

TEST_F(HairWriters, StlReadsBackWithTheSameTriangles) {
  const std::string file = path("hair.STL"); // extensions are case-insensitive
  tuft::vtk::writeHair(twoTufts(), file, "bob");
  // Binary STL: 80-byte header, a 32-bit count, 50 bytes per triangle.
  EXPECT_EQ(fs::file_size(file), 80u + 4u + 16u * 50u);
  EXPECT_EQ(contents(file).rfind("tuft hairstyle bob", 0), 0u);
  auto reader = vtkSmartPointer<vtkSTLReader>::New();
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* pd = reader->GetOutput();
  EXPECT_EQ(pd->GetNumberOfPolys(), 16);
  EXPECT_EQ(pd->GetNumberOfPoints(), 12); // the reader merges the repeated corners
  expectBounds(pd);
}

TEST_F(HairWriters, UnknownExtensionIsInvalidInputAndWritesNothing) {
  const std::string file = path("hair.dae");
  try {
    tuft::vtk::writeHair(twoTufts(), file, "bob");
    FAIL() << "no InvalidInput";
  } catch (const tuft::InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), file + ": unknown file type \".dae\"; supported: .vtp, .ply, "
                                            ".obj, .stl, .gltf, .glb, .fbx");
  }
  EXPECT_EQ(entries(), 0u);
}

TEST_F(HairWriters, MissingFolderIsIoErrorAndWritesNothing) {
  const std::string file = path("no/such/folder/hair.vtp");
  try {
    tuft::vtk::writeHair(twoTufts(), file, "bob");
    FAIL() << "no IoError";
  } catch (const tuft::IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write " + file + ": folder " + path("no/such/folder") + " does not exist");
  }
  EXPECT_EQ(entries(), 0u);
}

TEST_F(HairWriters, UnwritableFolderIsIoError) {
  // Even root cannot create files in /proc.
  EXPECT_THROW(tuft::vtk::writeHair(twoTufts(), "/proc/tuft-hair.ply", "bob"), tuft::IoError);
  EXPECT_FALSE(fs::exists("/proc/tuft-hair.ply"));
}

TEST_F(HairWriters, InvalidMeshLeavesTheOldFileAsItWas) {
  const std::string file = path("hair.vtp");
  std::ofstream(file) << "old";
  HairMesh broken = twoTufts();
  broken.triangles[0] = 99;
  EXPECT_THROW(tuft::vtk::writeHair(broken, file, "bob"), tuft::InvalidInput);
  EXPECT_EQ(contents(file), "old");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(HairWriters, ReplacesAnExistingFile) {
  const std::string file = path("hair.stl");
  std::ofstream(file) << "old";
  tuft::vtk::writeHair(twoTufts(), file, "bob");
  EXPECT_EQ(fs::file_size(file), 80u + 4u + 16u * 50u);
  EXPECT_EQ(entries(), 1u);
}

TEST_F(HairWriters, AtomicWriteRemovesTheTemporaryFileOnFailure) {
  const std::string file = path("out.bin");
  std::ofstream(file) << "old";
  std::string temporary;
  // A writer that fails half way: the partial temporary file must go.
  try {
    tuft::vtk::writeFileAtomically(file, [&](const std::string& t) {
      temporary = t;
      std::ofstream(t) << "partial";
      throw std::runtime_error("disk on fire");
    });
    FAIL() << "no IoError";
  } catch (const tuft::IoError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + file + ": disk on fire");
  }
  EXPECT_EQ(fs::path(temporary).parent_path(), dir_);
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_EQ(contents(file), "old");
  EXPECT_EQ(entries(), 1u);

  // A writer that writes nothing.
  EXPECT_THROW(tuft::vtk::writeFileAtomically(file, [](const std::string&) {}), tuft::IoError);
  EXPECT_EQ(contents(file), "old");
  EXPECT_EQ(entries(), 1u);

  // A tuft::Error from the writer is passed on as it is.
  EXPECT_THROW(tuft::vtk::writeFileAtomically(
                   file, [](const std::string&) { throw tuft::InvalidInput("bad"); }),
               tuft::InvalidInput);
  EXPECT_EQ(entries(), 1u);
}

TEST_F(HairWriters, AtomicWriteGivesTheUsualPermissions) {
  const std::string file = path("out.txt");
  tuft::vtk::writeFileAtomically(file, [](const std::string& t) { std::ofstream(t) << "new"; });
  EXPECT_EQ(contents(file), "new");
  const mode_t mask = ::umask(0);
  ::umask(mask);
  const auto perms = fs::status(file).permissions();
  EXPECT_EQ(static_cast<unsigned>(perms) & 0777u, 0666u & ~static_cast<unsigned>(mask));
}

TEST_F(HairWriters, WritingThroughASymbolicLinkKeepsTheLinkAndTheMode) {
  const std::string real = path("real.stl");
  std::ofstream(real) << "old";
  ASSERT_EQ(::chmod(real.c_str(), 0640), 0);
  fs::create_symlink("real.stl", dir_ / "link.stl");
  tuft::vtk::writeHair(twoTufts(), path("link.stl"), "bob");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(path("link.stl"))));
  EXPECT_EQ(fs::file_size(real), 80u + 4u + 16u * 50u);
  EXPECT_EQ(static_cast<unsigned>(fs::status(real).permissions()) & 0777u, 0640u);
  EXPECT_EQ(entries(), 2u);
}

// Every format on a full file system: a 4 KiB tmpfs filled up, where one can be mounted (root
// in a container that permits mount(2)). Writers that check their writes, and writers that do
// not (VTK's PLY and OBJ writers, Assimp's), all end in the same error, and nothing is left.
TEST_F(HairWriters, AFullDiskIsReportedAndLeavesNothing) {
  const fs::path small = dir_ / "small";
  fs::create_directory(small);
  if (::mount("none", small.c_str(), "tmpfs", 0, "size=4k") != 0)
    GTEST_SKIP() << "no tmpfs can be mounted here: " << std::strerror(errno)
                 << " (tests/unit/test_atomic_file.cpp checks the writer with a file size limit)";
  std::ofstream(small / "old.vtp") << "old";
  {
    std::ofstream filler(small / "filler", std::ios::binary);
    filler << std::string(8192, 'x');
  }
  std::vector<std::string> errors;
  for (const std::string& ext : tuft::vtk::hairFormats()) {
    const std::string file = (small / ("hair" + ext)).string();
    try {
      tuft::vtk::writeHair(twoTufts(), file, "bob");
      errors.push_back(file + " was written");
    } catch (const tuft::IoError& e) {
      if (std::string(e.what()) != "cannot write " + file + ": No space left on device")
        errors.push_back(e.what());
    }
  }
  // The old file stays when it is replaced.
  try {
    tuft::vtk::writeHair(twoTufts(), (small / "old.vtp").string(), "bob");
    errors.push_back("old.vtp was written");
  } catch (const tuft::IoError&) {
  }
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(small)) left.push_back(e.path().filename());
  std::sort(left.begin(), left.end());
  const std::string old = contents((small / "old.vtp").string());
  ::umount(small.c_str());
  EXPECT_EQ(errors, std::vector<std::string>{});
  EXPECT_EQ(left, (std::vector<std::string>{"filler", "old.vtp"}));
  EXPECT_EQ(old, "old");
}
