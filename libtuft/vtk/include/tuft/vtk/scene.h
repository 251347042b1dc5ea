#pragma once
//! \file scene.h
//! A project file turned into everything a front end shows: the project, its head (with the
//! ray queries the generator needs), every tuft after the fills ran, and the swept mesh.
//! Shared by the command-line tool and the modeler.

#include "tuft/hairstyle.h"
#include "tuft/head.h"
#include "tuft/mesh.h"
#include "tuft/project.h"
#include "tuft/sweep.h"

#include <memory>
#include <string>

namespace tuft::vtk {

//! A loaded project and what it makes.
struct Scene {
  tuft::Project project;                      //!< the project as read
  std::string path;                           //!< the project file
  tuft::HeadMesh head;                        //!< the head, in the modelling frame
  std::unique_ptr<tuft::HeadSurface> surface; //!< ray queries on `head`
  tuft::Hairstyle hairstyle;                  //!< user tufts and every fill's output
  tuft::HairMesh mesh;                        //!< the swept hair
};

//! Loads `projectPath` (loadProject), its head relative to the project's folder (loadHead),
//! runs the fills (expandHairstyle) and sweeps every tuft with the project's sweep settings
//! and `threads` worker threads (0 = all hardware threads). Throws InvalidInput or IoError
//! naming the file and the problem; nothing is returned half made.
Scene loadScene(const std::string& projectPath, int threads = 0);

//! loadScene without the sweep: scene.mesh is left empty, so that a front end can choose
//! other sweep options (a triangle budget, see budget.h) before sweepScene.
Scene loadSceneUnswept(const std::string& projectPath);

//! Sweeps every tuft of scene.hairstyle with `options` into scene.mesh (replacing it).
void sweepScene(Scene& scene, const tuft::SweepOptions& options);

} // namespace tuft::vtk
