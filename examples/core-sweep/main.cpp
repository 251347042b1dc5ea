// Builds one tuft of four control points, sweeps it with the paper's tube (sections 3.1, 3.2)
// and prints how big the mesh is: the smallest use of tuft::core.
#include <tuft/project.h>
#include <tuft/sweep.h>

#include <cstdio>

int main() {
  tuft::Tuft tuft;
  tuft.id = 1;
  tuft.points = {{0, -2, 9}, {0, -6, 8}, {0, -9, 4}, {0, -10, -1}};
  tuft.d = 60;
  tuft.p = 30;
  const tuft::ProjectSettings settings;
  const tuft::Vec3 headCenter(0, 0, 0);
  const tuft::HairMesh mesh = tuft::sweepHairstyle({tuft::tuftGeometry(tuft, settings)}, headCenter,
                                                   settings.f, settings.sweep);
  std::printf("tufts %zu vertices %zu triangles %zu\n", mesh.tufts.size(), mesh.vertexCount(),
              mesh.triangleCount());
  return 0;
}
