#pragma once
//! \file head_files.h
//! Head meshes written to files by VTK's own writers (OBJ, PLY, STL, VTP), for the tests that
//! read heads back (tuft/vtk/head_io.h).

#include "tuft/head.h"
#include "tuft/vtk/head_io.h"

#include <gtest/gtest.h>

#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <cctype>
#include <filesystem>
#include <string>

namespace tuft::test {

//! Writes `mesh` with the VTK writer for the file's extension (any case), binary or ASCII; a
//! failed write fails the test.
inline void writeMesh(const HeadMesh& mesh, const std::string& path, bool binary = true) {
  vtkSmartPointer<vtkPolyData> data = tuft::vtk::headToPolyData(mesh);
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  int ok = 0;
  if (ext == ".obj") {
    vtkNew<vtkOBJWriter> w;
    w->SetInputData(data);
    w->SetFileName(path.c_str());
    ok = w->Write();
  } else if (ext == ".ply") {
    // The PLY writer appends ".ply" to a name that does not end in it (case-sensitively).
    const std::string lower = path + ".tmp.ply";
    vtkNew<vtkPLYWriter> w;
    w->SetInputData(data);
    w->SetFileName(lower.c_str());
    if (binary)
      w->SetFileTypeToBinary();
    else
      w->SetFileTypeToASCII();
    ok = w->Write();
    std::filesystem::rename(lower, path);
  } else if (ext == ".stl") {
    vtkNew<vtkSTLWriter> w;
    w->SetInputData(data);
    w->SetFileName(path.c_str());
    if (binary)
      w->SetFileTypeToBinary();
    else
      w->SetFileTypeToASCII();
    ok = w->Write();
  } else if (ext == ".vtp") {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(data);
    w->SetFileName(path.c_str());
    if (binary)
      w->SetDataModeToBinary();
    else
      w->SetDataModeToAscii();
    ok = w->Write();
  }
  ASSERT_EQ(ok, 1) << path;
}

} // namespace tuft::test
