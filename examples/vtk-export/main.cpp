// vtk-export OUT.vtp: sweeps one tuft and writes it as VTK XML polydata through tuft::vtk,
// then reads the file back with VTK and prints its counts.
#include <tuft/project.h>
#include <tuft/sweep.h>
#include <tuft/vtk/writers.h>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: vtk-export OUT.vtp\n");
    return 2;
  }
  try {
    tuft::Tuft tuft;
    tuft.id = 1;
    tuft.points = {{0, -2, 9}, {0, -6, 8}, {0, -9, 4}, {0, -10, -1}};
    tuft.d = 60;
    tuft.p = 30;
    const tuft::ProjectSettings settings;
    const tuft::HairMesh mesh = tuft::sweepHairstyle(
        {tuft::tuftGeometry(tuft, settings)}, tuft::Vec3(0, 0, 0), settings.f, settings.sweep);
    tuft::vtk::writeHair(mesh, argv[1], "example");
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(argv[1]);
    reader->Update();
    std::printf("wrote %s: points %lld polygons %lld\n", argv[1],
                static_cast<long long>(reader->GetOutput()->GetNumberOfPoints()),
                static_cast<long long>(reader->GetOutput()->GetNumberOfPolys()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vtk-export: %s\n", e.what());
    return 1;
  }
  return 0;
}
