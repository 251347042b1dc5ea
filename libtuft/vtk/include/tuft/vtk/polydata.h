#pragma once
//! \file polydata.h
//! The swept hair as one vtkPolyData, the way F3D adds a mesh: validate the plain arrays
//! first, then convert. Triangles go into a 32-bit vtkCellArray in one SetData call (no
//! per-cell insertion), so a hairstyle of a million triangles converts in a few copies.

#include "tuft/mesh.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <string>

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

//! Per-vertex RGB colours taken from each tuft's colour (mesh.tufts), named "Colors".
//! Vertices outside every tuft range get the default tuft colour.
vtkSmartPointer<vtkUnsignedCharArray> tuftColors(const tuft::HairMesh& mesh);

} // namespace tuft::vtk
