#pragma once
//! \file polydata.h
//! The swept hair as one vtkPolyData, the way F3D adds a mesh: validate the plain arrays
//! first, then convert. Triangles go into a 32-bit vtkCellArray in one SetData call (no
//! per-cell insertion), so a hairstyle of a million triangles converts in a few copies; or in
//! none, when the mesh is handed over (the HairMesh&& overload) or the arrays of an earlier
//! conversion are reused (updateHairPolyData), or only the edited tufts' ranges are written
//! (updateHairPolyDataRanges).

#include "tuft/mesh.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <cstddef>
#include <string>
#include <vector>

namespace tuft::vtk {

//! Names of the arrays hairToPolyData writes; readers of exported files may rely on them.
namespace arrays {
constexpr const char* kNormals = "Normals";         //!< point, float x3, active normals
constexpr const char* kTCoords = "TCoords";         //!< point, float x2, active texture coordinates
constexpr const char* kRadius = "Radius";           //!< point, float
constexpr const char* kArcFraction = "ArcFraction"; //!< point, float, s in [0, 1]
constexpr const char* kTuftId = "TuftId";           //!< point and cell, int
constexpr const char* kColors = "Colors";           //!< point, unsigned char x3 (tuftColors)
constexpr const char* kFormatVersion = "FormatVersion"; //!< field, int: kProjectFormatVersion
constexpr const char* kProjectName = "ProjectName";     //!< field, string
} // namespace arrays

//! Throws InvalidInput (naming `source`) unless every per-vertex array has one entry per
//! position, the triangle list is a multiple of three with every index in range, there is one
//! tuft id per triangle, every position is finite, the tuft ranges lie inside the arrays, and
//! the counts fit VTK's 32-bit cell arrays.
void validateHairMesh(const tuft::HairMesh& mesh, const std::string& source = "hair mesh");

//! The whole hairstyle as one vtkPolyData: float points; triangles (32-bit offsets and
//! connectivity); point arrays Normals (active normals), TCoords (active texture
//! coordinates), Radius, ArcFraction, TuftId; cell array TuftId; field data FormatVersion
//! and ProjectName. Validates first (validateHairMesh).
vtkSmartPointer<vtkPolyData> hairToPolyData(const tuft::HairMesh& mesh,
                                            const std::string& projectName);

//! The same vtkPolyData as hairToPolyData(const HairMesh&, ...), array for array and bit for
//! bit, without copying: the mesh's eight arrays are handed to the VTK arrays, which free
//! them when VTK releases them (or reallocates them: a VTK array that grows copies itself
//! first). Only the cell offsets (0, 3, 6, ...) are a new array. Validates first and throws
//! like the other overload, leaving `mesh` as it was; otherwise `mesh` is left empty (every
//! array, the tuft ranges too: call tuftColors before, if its colours are wanted).
vtkSmartPointer<vtkPolyData> hairToPolyData(tuft::HairMesh&& mesh, const std::string& projectName);

//! Whether a polydata also has tuftColors' "Colors" point array (the modeler shows it).
enum class HairColors {
  None,   //!< only hairToPolyData's arrays
  PerTuft //!< and "Colors" after them, as hairToPolyData followed by AddArray(tuftColors(mesh))
};

//! Makes `polyData` what hairToPolyData(mesh, projectName) would make (and, with
//! HairColors::PerTuft, the "Colors" array of tuftColors(mesh) after it), array for array and
//! bit for bit, but into the arrays `polyData` already has where they have the right type,
//! components and size (as after an earlier call for a mesh of the same vertex and triangle
//! counts: then nothing is allocated and the arrays keep their addresses); other arrays are
//! made anew. Other arrays that hairToPolyData does not make ("Colors" without PerTuft, say)
//! are removed. Validates first and throws like hairToPolyData, leaving `polyData` as it was.
//! Returns true when every one of the arrays went into an existing VTK array.
bool updateHairPolyData(const tuft::HairMesh& mesh, const std::string& projectName,
                        vtkPolyData& polyData, HairColors colors = HairColors::None);

//! The in-place update of a mesh of the same layout: `polyData` holds updateHairPolyData(old,
//! ..., colors) of a mesh `old` with the tuft ranges of `mesh`, and `mesh` differs from it only
//! inside the ranges of tufts `tufts` (indices into mesh.tufts). Writes those ranges of every
//! array (points, triangles, Normals, TCoords, Radius, ArcFraction, both TuftId, and "Colors"
//! from the tufts' colours with PerTuft) and the ProjectName, and marks what it wrote modified;
//! `polyData` is then what updateHairPolyData(mesh, projectName, colors) makes, and nothing
//! is allocated or copied outside those ranges. Validates what it writes (the ranges lie inside
//! the mesh, their positions are finite, their triangles' indices are below its vertex count)
//! and that every array of `polyData` has the mesh's type, components and size; throws
//! InvalidInput (naming the project, as hairToPolyData does) otherwise, leaving `polyData` as
//! it was.
void updateHairPolyDataRanges(const tuft::HairMesh& mesh, const std::vector<std::size_t>& tufts,
                              const std::string& projectName, vtkPolyData& polyData,
                              HairColors colors = HairColors::None);

//! Per-vertex RGB colours taken from each tuft's colour (mesh.tufts), named "Colors".
//! Vertices outside every tuft range get the default tuft colour.
vtkSmartPointer<vtkUnsignedCharArray> tuftColors(const tuft::HairMesh& mesh);

} // namespace tuft::vtk
