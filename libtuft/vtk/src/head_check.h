#pragma once
// Internal to tuft_vtk: the checks readHeadFile (head_io.cpp) runs on a head file before VTK's
// reader reads it, one file per format (head_check_obj.cpp, head_check_ply.cpp,
// head_check_stl.cpp, head_check_vtp.cpp). VTK 9.1's readers trust their input: each check
// walks the file as its reader will and throws InvalidInput naming `path` and the reason for
// what would make the reader crash, write past its arrays or allocate without bound
// (docs/reliability.md). A file a check lets through may still be refused by the reader.

#include <cstddef>
#include <string>

namespace tuft::vtk::detail {

//! OBJ: every v, vt and vn line holds finite numbers, every index of every f, l and p line
//! names an existing vertex, texture coordinate or normal, no line outside a comment holds
//! a control character, and no more v or f lines than kMaxHeadElements.
void checkObj(const std::string& path);

//! PLY: the header is one vtkPLYReader reads safely (known lines and types, one format line,
//! "vertex" and "face" before any other element) and the data hold every element it declares,
//! every face index naming an existing vertex; from the header alone, before the data are
//! read, no more vertices or faces than kMaxHeadElements and no more elements than the bytes
//! after the header can hold.
void checkPly(const std::string& path);

//! STL: a binary file has exactly the size its triangle count gives, at most kMaxHeadElements
//! triangles; any other is ASCII text starting with "solid".
void checkStl(const std::string& path);

//! VTP: the XML within the limits below (checkVtpXml), no element declaring more than 20
//! million points or cells, no data array larger than the data the file holds for it or than
//! kMaxVtpArrayBytes (all of them together: kMaxVtpTotalBytes), and no compression header
//! claiming more blocks, or larger ones, than the file can hold.
void checkVtp(const std::string& path);

//! The most points or cells (vertices, faces, triangles) a head file may declare, in any
//! format; checked from the header's counts before the reader allocates for them. Far beyond
//! any head (the default one has 19 010 points), and small enough that the arrays the readers
//! allocate for it fit in memory (docs/reliability.md, "Limits").
constexpr double kMaxHeadElements = 20e6;

// The limits of a .vtp head's XML (docs/reliability.md, "Readers"); a head file needs a
// handful of elements five levels deep with a few short attributes each.
constexpr int kMaxVtpDepth = 32;                               //!< elements open at once
constexpr std::size_t kMaxVtpElements = 10000;                 //!< elements in the file
constexpr std::size_t kMaxVtpAttributes = 64;                  //!< attributes of one element
constexpr std::size_t kMaxVtpAttributeBytes = 4096;            //!< one attribute value
constexpr std::size_t kMaxVtpMarkupBytes = 65536;              //!< one tag, comment or declaration
constexpr int kMaxVtpComponents = 1024;                        //!< NumberOfComponents of an array
constexpr double kMaxVtpArrayBytes = 1024.0 * 1024 * 1024;     //!< one array as read
constexpr double kMaxVtpTotalBytes = 2.0 * 1024 * 1024 * 1024; //!< all arrays as read

//! The XML of a .vtp file (`data`, its bytes) as VTK's parser would see it, in one streaming
//! expat pass that stops at the first limit exceeded: nesting depth, element count,
//! attributes per element and their length, the length of every tag, comment and
//! declaration (also of one a syntax error ends), and no document type declaration. A syntax
//! error within the limits is left for the reader to report. Throws InvalidInput naming
//! `path` and the line.
void checkVtpXml(const std::string& path, const std::string& data);

} // namespace tuft::vtk::detail
