#pragma once
//! \file writers.h
//! Writing the swept hair to mesh files, the format chosen by the file's extension:
//! - .vtp: VTK XML PolyData, binary, ZLib-compressed, appended; every array of
//!   hairToPolyData plus the per-vertex tuft colours "Colors";
//! - .ply: binary, triangles, per-vertex RGB colours and texture coordinates (u, v). VTK 9.1's
//!   PLY writer writes no normals: a reader recomputes them from the closed, consistently
//!   oriented triangles;
//! - .obj: Wavefront OBJ with normals (vn) and texture coordinates (vt);
//! - .stl: binary STL (facet normals only, every vertex repeated per facet).
//! Every write is atomic: the data goes to a temporary file in the target's folder that is
//! renamed over the target, so a failure never leaves a partial file behind.

#include "tuft/mesh.h"

#include <functional>
#include <string>
#include <vector>

class vtkObject;

namespace tuft::vtk {

//! The extensions writeHair accepts, with the dot, lower case: ".vtp", ".ply", ".obj", ".stl".
std::vector<std::string> hairFormats();

//! Writes `mesh` to `path` in the format of its extension (case-insensitive), naming the
//! project `projectName` where the format has room for it (.vtp field data, .stl header).
//! Throws InvalidInput for an unknown extension (listing the supported ones) or an invalid
//! mesh, IoError when the file cannot be written; the target is then left as it was.
void writeHair(const tuft::HairMesh& mesh, const std::string& path, const std::string& projectName);

//! Runs `write(temporaryPath)` to produce the file, then renames the temporary file over
//! `path`. The temporary file lies in the folder of `path` (so the rename is atomic) and gets
//! the permissions a new file would get. When `write` throws, or leaves no file, the temporary
//! file is removed and an IoError naming `path` is thrown (a tuft::Error from `write` is
//! passed on as it is).
void writeFileAtomically(const std::string& path,
                         const std::function<void(const std::string& temporaryPath)>& write);

//! Runs `run` (a VTK reader's or writer's Update/Write) with `object`'s error and warning
//! events caught instead of printed. Throws IoError "<what>: <VTK's message>" when `object`
//! reported an error or `run` returned false.
void runCatchingVtkErrors(vtkObject* object, const std::string& what,
                          const std::function<bool()>& run);

} // namespace tuft::vtk
