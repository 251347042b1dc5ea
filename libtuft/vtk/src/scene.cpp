#include "tuft/vtk/scene.h"

#include "tuft/error.h"
#include "tuft/sweep.h"
#include "tuft/vtk/head_io.h"

#include <filesystem>

namespace tuft::vtk {

namespace {

// Errors of the generator and the sweep name a fill or a tuft; the file is put in front, as
// the project reader does for its own errors.
template <class Work> void namingTheFile(const std::string& path, Work work) {
  try {
    work();
  } catch (const LimitExceeded& e) {
    throw LimitExceeded(path + ": " + e.what());
  } catch (const InvalidInput& e) {
    throw InvalidInput(path + ": " + e.what());
  }
}

} // namespace

Scene loadSceneUnswept(const std::string& projectPath) {
  Scene scene;
  scene.path = projectPath;
  scene.project = loadProject(projectPath);
  // Head paths in a project are relative to the project file's folder.
  const std::filesystem::path folder = std::filesystem::path(projectPath).parent_path();
  scene.head = loadHead(scene.project.head, folder.empty() ? "." : folder.string());
  scene.surface = std::make_unique<HeadSurface>(scene.head);
  namingTheFile(projectPath,
                [&] { scene.hairstyle = expandHairstyle(scene.project, *scene.surface); });
  return scene;
}

void sweepScene(Scene& scene, const SweepOptions& options) {
  const ProjectSettings& settings = scene.project.settings;
  namingTheFile(scene.path, [&] {
    sweepHairstyle(hairGeometry(scene.hairstyle.tufts, settings), scene.head.center, settings.f,
                   options, scene.mesh);
  });
}

Scene loadScene(const std::string& projectPath, int threads) {
  Scene scene = loadSceneUnswept(projectPath);
  SweepOptions sweep = scene.project.settings.sweep;
  sweep.threads = threads;
  sweepScene(scene, sweep);
  return scene;
}

} // namespace tuft::vtk
