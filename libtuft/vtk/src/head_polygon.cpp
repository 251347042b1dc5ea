// The triangles of a head's faces, as the VTK path made them before OBJ and PLY heads were read
// here (vtkTriangleFilter on the reader's polygons): a face of three corners as it is, a
// larger one by vtkPolygon's ear cut, its corners given in double precision.

#include "head_check.h"

#include <vtkPoints.h>

namespace tuft::vtk::detail {

PolygonTriangulator::PolygonTriangulator() {
  // The ear cut measures the polygon from these points: in double precision, so that a head far
  // from the origin is cut as it is (a float polygon there can be degenerate).
  polygon_->GetPoints()->SetDataTypeToDouble();
}

PolygonTriangulator::~PolygonTriangulator() = default;

void PolygonTriangulator::append(const std::vector<Vec3>& vertices, const std::uint32_t* corners,
                                 std::size_t count,
                                 std::vector<std::array<std::uint32_t, 3>>& triangles) {
  if (count == 3) {
    triangles.push_back({corners[0], corners[1], corners[2]});
    return;
  }
  const auto n = static_cast<vtkIdType>(count);
  polygon_->GetPointIds()->SetNumberOfIds(n);
  polygon_->GetPoints()->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) {
    const Vec3& p = vertices[corners[i]];
    polygon_->GetPointIds()->SetId(i, corners[i]);
    polygon_->GetPoints()->SetPoint(i, p.x, p.y, p.z);
  }
  // Local indices, three a triangle (vtkTriangleFilter does the same).
  polygon_->Triangulate(triangleIds_);
  const vtkIdType ids = triangleIds_->GetNumberOfIds();
  const auto corner = [&](vtkIdType k) {
    return corners[static_cast<std::size_t>(triangleIds_->GetId(k))];
  };
  for (vtkIdType t = 0; t + 2 < ids; t += 3)
    triangles.push_back({corner(t), corner(t + 1), corner(t + 2)});
}

} // namespace tuft::vtk::detail
