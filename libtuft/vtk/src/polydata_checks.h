#pragma once
//! \file polydata_checks.h
//! The checks of a hair mesh that the conversions of polydata.h share (polydata_checks.cpp).

#include "tuft/mesh.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace tuft::vtk::detail {

//! InvalidInput "<source>: <what> has <actual> entries, expected <expected>" when they differ.
void requireSize(std::size_t actual, std::size_t expected, const char* what,
                 const std::string& source);

//! Whether any of the n floats is an infinity or a NaN (a plain pass, SSE2 where there is).
bool anyNotFinite(const float* v, std::size_t n);

//! Whether any of the n indices is `limit` or more.
bool anyAtLeast(const std::uint32_t* v, std::size_t n, std::size_t limit);

//! What validateHairMesh checks of one tuft: its range lies inside the arrays, its positions
//! are finite and its triangles use vertices of the mesh.
void validateTuftRange(const HairMesh& mesh, std::size_t index, const std::string& source);

//! One entry per vertex in every per-vertex array, whole triangles, one tuft id per triangle.
void requireArraySizes(const HairMesh& mesh, const std::string& source);

} // namespace tuft::vtk::detail
