#pragma once
// Internal to tuft_vtk: the checks readHeadFile (head_io.cpp) runs on a head file before VTK's
// reader reads it, one file per format (head_check_obj.cpp, head_check_ply.cpp,
// head_check_stl.cpp, head_check_vtp.cpp). VTK 9.1's readers trust their input: each check
// walks the file as its reader will and throws InvalidInput naming `path` and the reason for
// what would make the reader crash, write past its arrays or allocate without bound
// (docs/reliability.md). A file a check lets through may still be refused by the reader.

#include <string>

namespace tuft::vtk::detail {

//! OBJ: every v, vt and vn line holds finite numbers, every index of every f, l and p line
//! names an existing vertex, texture coordinate or normal, and no line outside a comment holds
//! a control character.
void checkObj(const std::string& path);

//! PLY: the header is one vtkPLYReader reads safely (known lines and types, one format line,
//! "vertex" and "face" before any other element) and the data hold every element it declares,
//! every face index naming an existing vertex.
void checkPly(const std::string& path);

//! STL: a binary file has exactly the size its triangle count gives; any other is ASCII text
//! starting with "solid".
void checkStl(const std::string& path);

//! VTP: no element declares more than 20 million points or cells, and no compression header
//! claims more blocks, or larger ones, than the file can hold.
void checkVtp(const std::string& path);

} // namespace tuft::vtk::detail
