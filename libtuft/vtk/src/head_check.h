#pragma once
// Internal to tuft_vtk: what readHeadFile (head_io.cpp) runs on a head file, one file per
// format. OBJ and PLY are read here, in double precision, straight into a HeadMesh
// (head_read_obj.cpp, head_read_ply.cpp); STL and VTP are checked (head_check_stl.cpp,
// head_check_vtp.cpp) before VTK's reader reads them. VTK 9.1's readers trust their input: each
// check walks the file as its reader will and throws InvalidInput naming `path` and the reason
// for what would make the reader crash, write past its arrays or allocate without bound
// (docs/reliability.md). A file a check lets through may still be refused by the reader.

#include "tuft/head.h"

#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolygon.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tuft::vtk::detail {

//! OBJ, read in double precision: the v lines (their first three numbers) and the f lines
//! (the vertex index of each corner; negative indices count back from the line; texture and
//! normal indices are checked but not used), polygons triangulated by PolygonTriangulator; l,
//! p, vt, vn and every other line are not part of the head. Refused: a v, vt or vn line without
//! finite numbers, an index of an f, l or p line naming no vertex, texture coordinate or
//! normal, a line outside a comment holding a control character, an f line of fewer than 3
//! corners, and more v or f lines than kMaxHeadElements (counted before anything is stored).
tuft::HeadMesh readObj(const std::string& path);

//! PLY (ascii, binary_little_endian, binary_big_endian), read in double precision: x, y, z of
//! "vertex" as the type the header gives them (a float is a float, a double a double), the
//! vertex_indices (or vertex_index) list of "face" of any count and index type, polygons
//! triangulated by PolygonTriangulator; every other property and element is read past. The
//! file is streamed, so a head takes the memory of its HeadMesh and a buffer of the file
//! (docs/reliability.md, "Limits"). Refused: a header with unknown lines or types, two format
//! lines, "vertex" or "face" declared twice or after another element; from the header alone,
//! before anything is stored, more vertices or faces than kMaxHeadElements or more elements
//! than the bytes after the header can hold; in the data, an element the file ends inside, a
//! face index naming no vertex, a face of fewer than 3 or more than kMaxPlyFaceCorners corners.
tuft::HeadMesh readPly(const std::string& path);

//! The most corners of one PLY face: ear-cutting a polygon costs the square of its corners,
//! and a head's faces are triangles and quads.
constexpr double kMaxPlyFaceCorners = 255;

//! Triangulates the faces of a head as vtkTriangleFilter does: a triangle as it is, a larger
//! polygon by vtkPolygon's ear cut on its corners' positions (no triangle at all when the
//! polygon is degenerate). One per reader, so that the polygon is made once.
class PolygonTriangulator {
public:
  PolygonTriangulator();
  ~PolygonTriangulator();
  PolygonTriangulator(const PolygonTriangulator&) = delete;
  PolygonTriangulator& operator=(const PolygonTriangulator&) = delete;

  //! Appends the triangles of the face whose `count` corners index `vertices` to `triangles`.
  void append(const std::vector<Vec3>& vertices, const std::uint32_t* corners, std::size_t count,
              std::vector<std::array<std::uint32_t, 3>>& triangles);

private:
  vtkNew<vtkPolygon> polygon_;
  vtkNew<vtkIdList> triangleIds_;
};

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
