#pragma once
//! \file head_io.h
//! Reading head meshes (OBJ, PLY, STL, VTP), the bundled heads, and the head a project refers
//! to; and the head as vtkPolyData for rendering.

#include "tuft/atomic_file.h"
#include "tuft/head.h"
#include "tuft/project.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace tuft::vtk {

//! Reads a triangle mesh from an OBJ, PLY, STL or VTP file (chosen by the extension, case
//! ignored), triangulates its polygons, rotates it from the file's `up`/`front` axes into the
//! modelling frame (orientHead) and validates it. H is left at the origin. Throws
//! InvalidInput naming the file: missing, a directory, empty, an unknown extension, content
//! the reader rejects, or no triangles in it.
tuft::HeadMesh readHeadFile(const std::string& path, tuft::Axis up = tuft::Axis::PosZ,
                            tuft::Axis front = tuft::Axis::NegY);

//! The folder of bundled data: $TUFT_DATA_DIR when set and not empty, else <prefix>/share/tuft
//! beside the running program's <prefix>/bin (an installed tree), else the share/tuft link of
//! the build tree the program is in, else the configured install folder (docs/install.md).
std::string dataDirectory();

//! Names of the bundled heads (dataDirectory()/heads/<name>.ply with a <name>.json beside it),
//! sorted.
std::vector<std::string> builtinHeads();

//! A bundled head in the modelling frame with its stored H. Throws InvalidInput for an unknown
//! name (listing the available ones) or a broken file.
tuft::HeadMesh loadBuiltinHead(const std::string& name);

//! The head a project refers to: the builtin or the file (relative to `projectDir`), rotated
//! by ref.up/ref.front (which describe the mesh as stored: "+z"/"-y" leave a builtin as it
//! is), then ref.transform (row-major 4x4, affine) applied; H = ref.center when set, else the
//! builtin's stored H carried along, else fitCraniumCenter of the final mesh.
tuft::HeadMesh loadHead(const tuft::HeadReference& ref, const std::string& projectDir);

//! Declares the files `loadHead` reads for `ref` as inputs of the command (docs/reliability.md,
//! "Outputs"), so that no output of it replaces them: the head file (relative to `projectDir`),
//! or a builtin's mesh and its description under dataDirectory()/heads.
void declareHeadFiles(tuft::CommandInputs& inputs, const tuft::HeadReference& ref,
                      const std::string& projectDir);

//! The head as polydata: double points, one triangle cell per triangle, and area-weighted
//! unit point normals (array "Normals", set as the active normals).
vtkSmartPointer<vtkPolyData> headToPolyData(const tuft::HeadMesh& head);

} // namespace tuft::vtk
