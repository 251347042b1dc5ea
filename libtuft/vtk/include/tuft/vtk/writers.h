#pragma once
//! \file writers.h
//! Writing the swept hair to mesh files, the format chosen by the file's extension:
//! - .vtp: VTK XML PolyData, binary, ZLib-compressed, appended; every array of
//!   hairToPolyData plus the per-vertex tuft colours "Colors";
//! - .ply: binary, triangles, per-vertex RGB colours and texture coordinates (u, v). VTK 9.1's
//!   PLY writer writes no normals: a reader recomputes them from the closed, consistently
//!   oriented triangles;
//! - .obj: Wavefront OBJ with normals (vn) and texture coordinates (vt);
//! - .stl: binary STL (facet normals only, every vertex repeated per facet);
//! - .gltf (with its .bin beside it), .glb, .fbx: through Assimp, one node per tuft (see
//!   scene_export.h and docs/interop.md).
//! Every write goes through the atomic writer (tuft/atomic_file.h): the data goes to a
//! temporary file in the target's folder that is renamed over the target, so a failure never
//! leaves a partial file behind, and the file keeps its mode and stays behind its symbolic link.

#include "tuft/atomic_file.h"
#include "tuft/head.h"
#include "tuft/mesh.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

class vtkObject;

namespace tuft::vtk {

//! The extensions writeHair accepts, with the dot, lower case: ".vtp", ".ply", ".obj", ".stl",
//! ".gltf", ".glb", ".fbx".
std::vector<std::string> hairFormats();

//! The tuft id the head's vertices and triangles carry when it is written with the hair.
constexpr std::int32_t kHeadTuftId = -1;
//! The head's colour in files (the skin colour of the renderer).
constexpr tuft::Color kHeadColor{255, 227, 204};

struct SceneRig;

//! What a hair file holds besides the hair.
struct HairFileOptions {
  std::string projectName;              //!< .vtp field data, .stl header, glTF/FBX root node name
  const tuft::HeadMesh* head = nullptr; //!< also write this head (see writeHair)
  std::vector<std::string>
      tuftNames; //!< glTF/FBX node names, one per mesh.tufts entry; empty = "tuft <id>"
  //! .gltf/.glb/.fbx: also the joints and skins (scene_rig.h); the other formats refuse it.
  const SceneRig* rig = nullptr;
};

//! Writes `mesh` to `path` in the format of its extension (case-insensitive). With
//! options.head, the head goes into the same file: in .vtp/.ply/.obj/.stl merged into the one
//! mesh after the hair, its points and cells carrying TuftId kHeadTuftId (Radius, ArcFraction
//! and TCoords 0, Colors kHeadColor), so that TuftId >= 0 selects the hair again; in
//! .gltf/.glb/.fbx as its own node "head". Throws InvalidInput for an unknown extension
//! (listing the supported ones) or an invalid mesh or head, IoError when the file cannot be
//! written; the target is then left as it was. Returns the files written: `path`, then the
//! .bin of a .gltf (its name depends on its content, see writeHairScene).
std::vector<std::string> writeHair(const tuft::HairMesh& mesh, const std::string& path,
                                   const HairFileOptions& options);

//! writeHair with the project's name only.
std::vector<std::string> writeHair(const tuft::HairMesh& mesh, const std::string& path,
                                   const std::string& projectName);

//! The head in the hair mesh layout: one range with id kHeadTuftId and colour kHeadColor,
//! float positions, area-weighted unit normals ((0, 0, 1) where a vertex touches no triangle
//! with an area), texture coordinates, radius and arc fraction 0. Validates the head first.
tuft::HairMesh headAsHairMesh(const tuft::HeadMesh& head);

//! The atomic writer of tuft/atomic_file.h, under the name the bridge's writers (writePng)
//! have always called it by.
using tuft::writeFileAtomically;

//! Runs `run` (a VTK reader's or writer's Update/Write) with `object`'s error and warning
//! events caught instead of printed. Throws IoError "<what>: <VTK's message>" when `object`
//! reported an error or `run` returned false.
void runCatchingVtkErrors(vtkObject* object, const std::string& what,
                          const std::function<bool()>& run);

} // namespace tuft::vtk
